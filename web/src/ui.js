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
    /** what is running (for "wait" messages) */
    this.busyLabel = '';
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.toastTimer = undefined;
    /** @type {((ok: boolean) => void) | null} the open dialog's answer */
    this.answer = null;
    $('toast-close').addEventListener('click', () => this.hideToast());
    $('dialog-ok').addEventListener('click', () => this.closeDialog(true));
    $('dialog-cancel').addEventListener('click', () => this.closeDialog(false));
  }

  /**
   * Show a message to the user over the view (errors in red), hidden after a while or when closed.
   * @param {string} text
   * @param {boolean} [isError]
   */
  toast(text, isError = true) {
    const el = $('toast');
    $('toast-text').textContent = text;
    el.classList.toggle('error', isError);
    el.hidden = false;
    clearTimeout(this.toastTimer);
    this.toastTimer = setTimeout(() => this.hideToast(), isError ? 8000 : 3000);
  }

  hideToast() {
    $('toast').hidden = true;
  }

  /**
   * Ask a question in the page (not window.confirm, which blocks the page and its tests); resolves to the answer.
   * @param {string} text
   * @param {string} ok the confirming button's label
   * @returns {Promise<boolean>}
   */
  confirm(text, ok) {
    this.closeDialog(false);
    $('dialog-text').textContent = text;
    $('dialog-ok').textContent = ok;
    $('dialog').hidden = false;
    button('dialog-cancel').focus();
    return new Promise((resolve) => { this.answer = resolve; });
  }

  /** Whether a question is open. */
  get asking() {
    return this.answer !== null;
  }

  /** @param {boolean} ok */
  closeDialog(ok) {
    const answer = this.answer;
    this.answer = null;
    $('dialog').hidden = true;
    if (answer) answer(ok);
  }

  /** @param {boolean} [show] show or hide the help panel (default: toggle) */
  toggleHelp(show) {
    const el = $('help');
    el.hidden = show === undefined ? !el.hidden : !show;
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
    if (isError) {
      this.toast(text);
      this.events.dispatchEvent(new CustomEvent('error', { detail: text }));
    }
  }

  /**
   * Show the spinner and a running clock with `label`, or stop them (null).
   * @param {string | null} label
   */
  setBusy(label) {
    this.busy = !!label;
    this.busyLabel = label ?? '';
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
   * @param {number} [selectedPart]
   */
  update(st, selectedBone, selectedPart = -1) {
    button('undo').disabled = !st?.can_undo;
    button('redo').disabled = !st?.can_redo;
    const hasBone = selectedBone >= 0;
    button('collapse').disabled = !hasBone;
    button('split').disabled = !hasBone;
    for (const id of ['delete-part', 'duplicate-part', 'mirror-part']) button(id).disabled = selectedPart < 0;
    const empty = !st?.mesh;
    for (const id of ['export', 'export-posed', 'export-obj', 'key', 'frame']) button(id).disabled = empty;
    const m = st?.mesh;
    $('stats').textContent = st && m
      ? `${m.n_vertices} vertices · ${m.n_faces} faces · ${st.skeleton ? st.skeleton.bones.length : 0} bones · ${st.parts.length} part(s) · ${m.closed && m.manifold ? 'closed manifold' : 'OPEN'}`
      : 'empty model';
    $('part-label').textContent = selectedPart >= 0 ? `part ${selectedPart}` : 'no part';
  }

  /**
   * The timeline: its length, the time, the keys as ticks, the play button.
   * @param {number[]} keys seconds
   * @param {number} time
   * @param {boolean} playing
   */
  showTimeline(keys, time, playing) {
    const length = Math.max(4, Math.ceil((keys.at(-1) ?? 0) + 1));
    /** @type {HTMLInputElement} */ ($('time')).max = String(length);
    const ticks = $('key-ticks');
    ticks.replaceChildren(...keys.map((k) => {
      const t = document.createElement('span');
      t.className = 'tick';
      t.style.left = `${(100 * k) / length}%`;
      t.title = `key at ${k.toFixed(2)} s`;
      return t;
    }));
    button('play').textContent = playing ? 'Pause' : 'Play';
    button('play').disabled = keys.length < 2;
    this.showTime(keys, time);
  }

  /**
   * The time on the timeline (slider, label, Remove key), the keys unchanged: what playback updates each frame.
   * @param {number[]} keys seconds
   * @param {number} time
   */
  showTime(keys, time) {
    /** @type {HTMLInputElement} */ ($('time')).value = String(time);
    $('time-label').textContent = `${time.toFixed(2)} s · ${keys.length} key${keys.length === 1 ? '' : 's'}`;
    button('unkey').disabled = !keys.some((k) => Math.abs(k - time) < 0.03);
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
