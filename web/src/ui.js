// @ts-check
// The page around the 3-D view: the toolbar's buttons, the hint line and the
// status bar (messages, the busy spinner, the model's numbers).

/** @typedef {import('./api.js').State} State */

/**
 * The element with this id (the page has all of them: see index.html).
 * @template {HTMLElement} [T=HTMLElement]
 * @param {string} id
 * @returns {T}
 */
export function $(id) {
  const el = document.getElementById(id);
  if (!el) throw new Error(`the page has no #${id}`);
  return /** @type {T} */ (el);
}

/**
 * The button with this id.
 * @param {string} id
 * @returns {HTMLButtonElement}
 */
export const button = (id) => /** @type {HTMLButtonElement} */ ($(id));

export class Ui {
  constructor() {
    /** fires 'error' (detail: the message) for every error shown */
    this.events = new EventTarget();
    /** a request is running (the pointer tools wait) */
    this.busy = false;
    /** @type {ReturnType<typeof setInterval> | undefined} */
    this.busyTimer = undefined;
  }

  /**
   * Show a message in the status bar.
   * @param {string} text
   * @param {boolean} [isError]
   */
  setStatus(text, isError = false) {
    const el = $('status');
    el.textContent = text;
    el.classList.toggle('error', isError);
    if (isError) this.events.dispatchEvent(new CustomEvent('error', { detail: text }));
  }

  /**
   * Show the spinner and a running clock with `label`, or stop them (null).
   * @param {string | null} label
   */
  setBusy(label) {
    this.busy = !!label;
    document.body.classList.toggle('busy', !!label);
    clearInterval(this.busyTimer);
    if (label) {
      const t0 = performance.now();
      this.setStatus(`${label}…`);
      this.busyTimer = setInterval(() => this.setStatus(`${label}… ${((performance.now() - t0) / 1000).toFixed(1)} s`), 250);
    }
  }

  /**
   * Run `fn` with the busy indicator showing `label`.
   * @template T
   * @param {string} label
   * @param {() => Promise<T>} fn
   * @returns {Promise<T>}
   */
  async whileBusy(label, fn) {
    this.setBusy(label);
    try {
      return await fn();
    } finally {
      this.setBusy(null);
    }
  }

  /**
   * Mark the active tool's button and show its hint.
   * @param {string} name
   * @param {string} hint
   */
  showTool(name, hint) {
    document.querySelectorAll('#modes button').forEach((b) => {
      b.classList.toggle('active', /** @type {HTMLElement} */ (b).dataset.mode === name);
    });
    $('hint').textContent = hint;
  }

  /**
   * Enable the buttons that apply and show the model's numbers.
   * @param {State | null} st
   * @param {number} selectedBone
   */
  update(st, selectedBone) {
    button('undo').disabled = !st?.can_undo;
    button('redo').disabled = !st?.can_redo;
    const hasBone = selectedBone >= 0;
    button('collapse').disabled = !hasBone;
    button('split').disabled = !hasBone;
    const m = st?.mesh;
    $('stats').textContent = st && m
      ? `${m.n_vertices} vertices · ${m.n_faces} faces · ${st.skeleton ? st.skeleton.bones.length : 0} bones · ${st.parts.length} part(s) · ${m.closed && m.manifold ? 'closed manifold' : 'OPEN'}`
      : 'empty model';
  }

  /** Whether the weights check box is on. */
  get weightsShown() {
    return /** @type {HTMLInputElement} */ ($('weights')).checked;
  }

  /**
   * Start a download of `blob` named `name`.
   * @param {Blob} blob
   * @param {string} name
   */
  download(blob, name) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    document.body.appendChild(a);
    a.click();
    setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
  }
}
