// @ts-check
// The studio's shared state and commands: the scene, the rig view, the stroke
// overlay, the page's ui, the tools, and the one way an operation runs
// (request, rebuild, draw). main.js creates one App and sends the pointer
// events to its active tool.
import * as api from './api.js';
import { StrokeOverlay } from './overlay.js';
import { RigView } from './rig_view.js';
import { SceneView } from './scene.js';
import { $, Ui } from './ui.js';

/** @typedef {import('./api.js').State} State */
/** @typedef {import('./api.js').OpRequest} OpRequest */
/**
 * One tool of the toolbar: what a press, a drag and a release of the left button do in the 3-D view.
 * @typedef {object} Tool
 * @property {string} name the tool's `data-mode` in index.html
 * @property {string} key its keyboard shortcut
 * @property {string} hint the line shown over the view
 * @property {boolean} [leftOrbits] the left button orbits the camera (the tool gets no pointer events)
 * @property {boolean} [showsPose] the model is shown posed (else in its rest pose)
 * @property {(app: App, px: number[]) => void} down
 * @property {(app: App, e: PointerEvent) => void} move
 * @property {(app: App) => (Promise<void> | void)} up
 */
/** @typedef {{op: string, points: number, total_ms: number, server_ms: number, fetch_ms: number, rev: number}} OpTiming */

/**
 * A pixel rounded to 1/100 (what strokes send).
 * @param {number[]} p
 */
export const roundPt = (p) => [Math.round(p[0] * 100) / 100, Math.round(p[1] * 100) / 100];

/** The browser storage key of the autosaved session file (the server's session file, after every change). */
export const AUTOSAVE_KEY = 'rigkit-autosave';
/** Autosaves larger than this many characters are not kept (browser storage holds about 5 MB per site). */
export const AUTOSAVE_MAX = 4_000_000;

/**
 * Whether a session file's text has operations to replay.
 * @param {string | null} text
 */
const hasOperations = (text) => {
  if (!text) return false;
  try { return (JSON.parse(text).operations ?? []).length > 0; } catch (e) { return false; }
};

export class App {
  constructor() {
    this.ui = new Ui();
    /** fires 'op' (detail: an OpTiming) after every operation drawn, 'error' for every error shown */
    this.events = this.ui.events;
    this.scene = new SceneView(/** @type {HTMLCanvasElement} */ ($('view3d')), $('stage'));
    this.overlay = new StrokeOverlay(/** @type {HTMLCanvasElement} */ ($('overlay')));
    this.rig = new RigView(this.scene);
    /** @type {Map<string, Tool>} */
    this.tools = new Map();
    /** @type {Tool | null} */
    this.tool = null;
    /** operations sent and not yet drawn */
    this.inFlight = 0;
    /** the first state has arrived (or the server could not be reached) */
    this.ready = false;
    /** @type {ReturnType<typeof setTimeout> | undefined} the pending autosave */
    this.autosaveTimer = undefined;
  }

  /** Save the session file in the browser's storage soon (after the last of a burst of changes). */
  scheduleAutosave() {
    clearTimeout(this.autosaveTimer);
    this.autosaveTimer = setTimeout(() => this.autosave(), 400);
  }

  /** Save the session file in the browser's storage now (nothing when it is too large or storage is off). */
  async autosave() {
    try {
      const text = await (await api.saveSession()).text();
      if (text.length <= AUTOSAVE_MAX) localStorage.setItem(AUTOSAVE_KEY, text);
      else localStorage.removeItem(AUTOSAVE_KEY);
    } catch (e) { /* storage full or disabled, or the server is gone: the next change tries again */ }
  }

  /**
   * Replay the autosaved session into the server's (new, empty) session; true when there was one.
   * @param {string} why what happened, for the status line
   */
  async restoreAutosave(why) {
    let text = null;
    try { text = localStorage.getItem(AUTOSAVE_KEY); } catch (e) { /* storage disabled */ }
    if (!hasOperations(text)) {
      if (why) this.ui.setStatus(`${why}; there was no autosave in this browser to restore`, true);
      return false;
    }
    try {
      this.applyState(await this.ui.whileBusy('Restoring', () => api.loadSession(/** @type {string} */ (text))));
      this.ui.setStatus(`${why ? why + '; ' : ''}restored your work from this browser's autosave`);
      return true;
    } catch (err) {
      this.ui.setStatus(`could not restore the autosave: ${/** @type {Error} */ (err).message}`, true);
      return false;
    }
  }

  /** @param {Tool} tool */
  addTool(tool) {
    this.tools.set(tool.name, tool);
  }

  /**
   * Make a tool active (by name).
   * @param {string} name
   */
  setTool(name) {
    const tool = this.tools.get(name);
    if (!tool) return;
    this.tool = tool;
    this.overlay.cancel();
    this.ui.showTool(name, tool.hint);
    this.scene.setOrbitButtons(!!tool.leftOrbits);
    this.rig.showPose = !!tool.showsPose;
    this.rig.applyPose();
    this.scene.requestRender();
  }

  /**
   * A pointer event's position in canvas pixels.
   * @param {PointerEvent | MouseEvent} e
   */
  pointerPx(e) {
    const r = this.scene.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  /**
   * The positions of a move and the moves the browser coalesced into it (a fast pen's points).
   * @param {PointerEvent} e
   */
  coalescedPx(e) {
    const evs = e.getCoalescedEvents ? e.getCoalescedEvents() : [e];
    return (evs.length ? evs : [e]).map((ev) => this.pointerPx(ev));
  }

  resize() {
    this.scene.resize();
    this.overlay.resize(this.scene.size.w, this.scene.size.h);
  }

  /**
   * Show a new state from the server.
   * @param {State} st
   */
  applyState(st) {
    this.rig.setState(st);
    this.refreshUi();
  }

  refreshUi() {
    this.ui.update(this.rig.state, this.rig.selectedBone);
  }

  /**
   * Select a bone (-1: none): drawn in red, its weights shown by the heat map.
   * @param {number} b
   */
  selectBone(b) {
    this.rig.selectedBone = b;
    this.rig.updateHeatmap();
    this.refreshUi();
    this.scene.requestRender();
  }

  /**
   * One operation: request, rebuild, draw; records the time from `t0` (the release) to the drawn frame.
   * @param {OpRequest} req
   * @param {string} label shown while it runs
   * @param {number} t0
   * @param {number} [nPoints] stroke points sent (for the record)
   * @param {{keepView?: boolean}} [opts] keep the scene when the mesh did not change (a pose)
   * @returns {Promise<State | null>} the new state, null when the server refused
   */
  async runOp(req, label, t0, nPoints = 0, { keepView = false } = {}) {
    this.inFlight++;
    const rig = this.rig;
    try {
      const r = await this.ui.whileBusy(label, () => api.postOp(req));
      const tFetched = performance.now();
      /** @type {State} */
      const st = await r.json();
      if (!keepView || !rig.state || st.mesh?.n_vertices !== rig.state.mesh?.n_vertices) this.applyState(st);
      else { rig.state = st; this.refreshUi(); }
      this.scene.renderNow();
      await new Promise((res) => requestAnimationFrame(() => res(undefined)));
      const t1 = performance.now();
      /** @type {OpTiming} */
      const rec = { op: req.op, points: nPoints, total_ms: t1 - t0, server_ms: st.op_ms, fetch_ms: tFetched - t0, rev: st.rev };
      this.events.dispatchEvent(new CustomEvent('op', { detail: rec }));
      this.ui.setStatus(`${req.op.replace('_', ' ')}: done in ${rec.total_ms.toFixed(0)} ms (library ${st.op_ms.toFixed(0)} ms)`);
      this.scheduleAutosave();
      return st;
    } catch (err) {
      if (err instanceof api.ApiError && err.status === 409) { // the session expired: the server's model is gone
        api.takeExpired();
        const back = await this.restoreAutosave('your session had expired');
        if (back) this.ui.setStatus(`your session had expired and was restored from this browser's autosave; ${req.op.replace('_', ' ')} was not applied: do it again`, true);
        return null;
      }
      this.ui.setStatus(`${req.op.replace('_', ' ')} failed: ${/** @type {Error} */ (err).message}`, true);
      if (req.op === 'pose' && rig.state) this.applyState(rig.state); // back to the server's pose
      return null;
    } finally {
      this.inFlight--;
    }
  }

  /** @param {string} op undo, redo or clear */
  simpleOp(op) {
    const label = { undo: 'Undoing', redo: 'Redoing', clear: 'Clearing' }[op] ?? op;
    if (op === 'clear') {
      if (this.rig.state?.mesh && !window.confirm('Clear the whole model? (Undo brings it back.)')) return null;
      this.rig.selectedBone = -1;
    }
    return this.runOp({ op }, label, performance.now());
  }

  collapseSelected() {
    const b = this.rig.selectedBone;
    this.rig.selectedBone = -1;
    return this.runOp({ op: 'collapse_bone', bone: b }, 'Collapsing bone', performance.now());
  }

  splitSelected() {
    return this.runOp({ op: 'split_bone', bone: this.rig.selectedBone, t: 0.5 }, 'Splitting bone', performance.now());
  }

  /** Back to the rest pose. */
  resetPose() {
    const rig = this.rig;
    if (!rig.quats) return;
    rig.quats = rig.quats.map(() => [0, 0, 0, 1]);
    rig.applyPose();
    return this.runOp({ op: 'pose', rotations: rig.quats }, 'Posing', performance.now(), 0, { keepView: true });
  }

  /** @param {boolean} on colour the mesh by the selected bone's weight */
  showWeights(on) {
    const rig = this.rig;
    rig.heatmap = on;
    if (on && rig.selectedBone < 0 && rig.bones.length) rig.selectedBone = 0;
    rig.updateHeatmap();
    this.refreshUi();
  }

  async exportGlb() {
    try {
      const blob = await this.ui.whileBusy('Exporting GLB', api.exportGlb);
      this.ui.download(blob, 'rigkit-model.glb');
      this.ui.setStatus(`exported GLB (${(blob.size / 1024).toFixed(0)} KiB)`);
    } catch (err) { this.ui.setStatus(`export failed: ${/** @type {Error} */ (err).message}`, true); }
  }

  async saveSession() {
    try {
      this.ui.download(await this.ui.whileBusy('Saving session', api.saveSession), 'rigkit-session.json');
      this.ui.setStatus('session saved');
    } catch (err) { this.ui.setStatus(`save failed: ${/** @type {Error} */ (err).message}`, true); }
  }

  /** @param {File} file a session file */
  async loadSession(file) {
    try {
      const text = await file.text();
      this.applyState(await this.ui.whileBusy('Loading session', () => api.loadSession(text)));
      this.ui.setStatus(`loaded ${file.name}`);
      this.scheduleAutosave();
    } catch (err) { this.ui.setStatus(`load failed: ${/** @type {Error} */ (err).message}`, true); }
  }

  /** @param {File[]} files a .glb, or an .obj with an optional .tgf */
  async importFiles(files) {
    /** @param {string} ext */
    const by = (ext) => files.find((f) => f.name.toLowerCase().endsWith(ext));
    try {
      const glb = by('.glb'), obj = by('.obj'), tgf = by('.tgf');
      let st;
      if (glb) {
        const data = await glb.arrayBuffer();
        st = await this.ui.whileBusy('Importing GLB', () => api.importGlb(data));
      } else if (obj) {
        const objText = await obj.text(), tgfText = tgf ? await tgf.text() : undefined;
        st = await this.ui.whileBusy('Importing OBJ', () => api.importObj(objText, tgfText));
      } else throw new Error('choose a .glb file, or an .obj with an optional .tgf');
      this.applyState(st);
      this.ui.setStatus(`imported ${files.map((f) => f.name).join(' + ')}`);
      this.scheduleAutosave();
    } catch (err) { this.ui.setStatus(`import failed: ${/** @type {Error} */ (err).message}`, true); }
  }

  /** Lay out, compile the shaders and fetch the session's model. */
  async start() {
    this.resize();
    this.rig.warmShaders();
    try {
      const st = await api.getModel();
      this.applyState(st);
      const expired = api.takeExpired();
      let saved = null;
      try { saved = localStorage.getItem(AUTOSAVE_KEY); } catch (e) { /* storage disabled */ }
      // an empty model on the server but work in this browser's autosave: the session expired or the server restarted
      if (!st.mesh && hasOperations(saved)) await this.restoreAutosave(expired ? 'your session had expired' : 'the server had no model for this page');
      else if (expired && !st.mesh) this.ui.setStatus('your session had expired and this browser has no autosave of it: draw an outline', true);
      else this.ui.setStatus('ready: draw an outline');
      this.ready = true;
    } catch (err) {
      this.ui.setStatus(`cannot reach the server: ${/** @type {Error} */ (err).message}`, true);
      this.ready = true;
    }
  }
}
