// @ts-check
// The studio's shared state and commands: the scene, the rig view, the stroke
// overlay, the page's ui, the tools, and the one way an operation runs
// (request, rebuild, draw). main.js creates one App and sends the pointer
// events to its active tool.
import * as THREE from 'three';
import * as api from './api.js';
import { decode } from './api.js';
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
 * @property {boolean} [queues] a gesture may start while a request runs: its operation waits its turn (strokes)
 * @property {(app: App, px: number[]) => void} down
 * @property {(app: App, e: PointerEvent) => void} move
 * @property {(app: App) => (Promise<void> | void)} up
 * @property {(app: App) => void} cancel drop the gesture under way (Escape, a second finger, a click that picked a bone)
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

/** Frames per second of the timeline's playback (the server samples the keys at this rate). */
export const FPS = 30;

/**
 * What to tell the user when `what` failed: the server's own message (it names the field or the file), or a plain
 * sentence for a server bug or a lost connection; never exception text.
 * @param {string} what
 * @param {unknown} err
 */
export function humanError(what, err) {
  if (err instanceof api.ApiError) {
    if (err.status >= 500) return `${what} failed: something went wrong in the server; your model is unchanged`;
    if (err.status === 413) return `${what} failed: ${err.message || 'the file or request is too large'}`;
    return `${what} failed: ${err.message}`;
  }
  if (err instanceof TypeError) return `${what} failed: the studio's server cannot be reached (is \`rigkit serve\` still running?)`;
  return `${what} failed: ${err instanceof Error ? err.message : String(err)}`;
}

/**
 * The pose at time `t` from sampled frames (per-bone normalised lerp between the two nearest frames).
 * @param {{fps: number, frames: number, bones: number, Q: Float32Array}} a
 * @param {number} t
 * @returns {number[][]}
 */
export function sampleAnimation(a, t) {
  const f = Math.max(0, Math.min(a.frames - 1, t * a.fps));
  const i0 = Math.floor(f), i1 = Math.min(a.frames - 1, i0 + 1), u = f - i0;
  const out = [];
  for (let b = 0; b < a.bones; b++) {
    const p = 4 * (i0 * a.bones + b), q = 4 * (i1 * a.bones + b);
    let dot = 0;
    for (let k = 0; k < 4; k++) dot += a.Q[p + k] * a.Q[q + k];
    const sgn = dot < 0 ? -1 : 1;
    const r = [0, 1, 2, 3].map((k) => (1 - u) * a.Q[p + k] + u * sgn * a.Q[q + k]);
    const n = Math.hypot(...r) || 1;
    out.push(r.map((x) => x / n));
  }
  return out;
}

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
    /** @type {Promise<unknown>} the operations run one after another: a stroke released while one runs waits */
    this.queue = Promise.resolve();
    /** the timeline's time (s) */
    this.time = 0;
    this.playing = false;
    /** @type {{rev: number, fps: number, frames: number, bones: number, Q: Float32Array} | null} the sampled animation */
    this.anim = null;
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
      this.frame();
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
    this.overlay.resize(this.scene.size.w, this.scene.size.h, this.scene.pixelRatio);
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
    this.ui.update(this.rig.state, this.rig.selectedBone, this.rig.selectedPart);
    this.ui.showTimeline(this.rig.state?.keys ?? [], this.time, this.playing);
  }

  /**
   * Select a part (-1: none): tinted, the target of Delete, Duplicate and Mirror.
   * @param {number} part
   */
  selectPart(part) {
    this.rig.setSelectedPart(part);
    this.refreshUi();
  }

  /** Frame the model as shown (posed); the front view when it is empty. */
  frame() {
    const box = this.rig.shownBox();
    if (box) this.scene.frame(box);
    else this.scene.resetCamera();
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
  runOp(req, label, t0, nPoints = 0, opts = {}) {
    this.inFlight++;
    this.stop();
    const run = this.queue.then(() => this.sendOp(req, label, t0, nPoints, opts));
    this.queue = run.catch(() => null);
    return run;
  }

  /**
   * The request of `runOp`, when its turn comes.
   * @param {OpRequest} req
   * @param {string} label
   * @param {number} t0
   * @param {number} nPoints
   * @param {{keepView?: boolean}} opts
   * @returns {Promise<State | null>}
   */
  async sendOp(req, label, t0, nPoints, { keepView = false }) {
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
      this.ui.setStatus(humanError(req.op.replace('_', ' '), err), true);
      if (req.op === 'pose' && rig.state) this.applyState(rig.state); // back to the server's pose
      return null;
    } finally {
      this.inFlight--;
    }
  }

  /** @param {string} op undo or redo */
  simpleOp(op) {
    const label = { undo: 'Undoing', redo: 'Redoing' }[op] ?? op;
    return this.runOp({ op }, label, performance.now());
  }

  /** New: asks first (in the page), then clears the model (undoable) and resets the camera. */
  async newModel() {
    if (this.rig.state?.mesh
        && !await this.ui.confirm('Start a new, empty model? The current one goes away (Undo brings it back).', 'New model')) {
      this.ui.setStatus('New cancelled: the model is unchanged');
      return null;
    }
    this.rig.selectedBone = -1;
    this.selectPart(-1);
    this.time = 0;
    const st = await this.runOp({ op: 'clear' }, 'Clearing', performance.now());
    this.scene.resetCamera();
    return st;
  }

  /** Delete the selected part. */
  deletePart() {
    const part = this.rig.selectedPart;
    if (part < 0) { this.ui.setStatus('select a part first (Select mode, then click a part)', true); return null; }
    this.selectPart(-1);
    return this.runOp({ op: 'delete_part', part }, 'Deleting part', performance.now());
  }

  /** A copy of the selected part beside it (in the view's plane), selected. */
  async duplicatePart() {
    const part = this.rig.selectedPart;
    if (part < 0) { this.ui.setStatus('select a part first (Select mode, then click a part)', true); return null; }
    const cam = this.scene.camera;
    cam.updateMatrixWorld();
    const right = new THREE.Vector3().setFromMatrixColumn(cam.matrixWorld, 0).multiplyScalar(0.25 * this.rig.diag);
    const st = await this.runOp({ op: 'duplicate_part', part, offset: [right.x, right.y, right.z], view: this.scene.currentView() },
      'Duplicating part', performance.now());
    if (st) this.selectPart(st.parts.length - 1);
    return st;
  }

  /** A mirrored copy of the selected part (about the view's vertical plane through the world origin), selected. */
  async mirrorPart() {
    const part = this.rig.selectedPart;
    if (part < 0) { this.ui.setStatus('select a part first (Select mode, then click a part)', true); return null; }
    const st = await this.runOp({ op: 'mirror_part', part, copy: true, view: this.scene.currentView() }, 'Mirroring part',
      performance.now());
    if (st) this.selectPart(st.parts.length - 1);
    return st;
  }

  // ............................................................ animation
  /** Key the pose shown at the timeline's time (the pose shown is sent first when it is not the server's). */
  async keyPose() {
    const rig = this.rig, st = rig.state;
    if (!st?.mesh || !rig.quats) { this.ui.setStatus('draw a part before keying a pose', true); return null; }
    const same = st.pose && st.pose.length === rig.quats.length
      && st.pose.every((q, b) => q.every((x, k) => Math.abs(x - /** @type {number[][]} */ (rig.quats)[b][k]) < 1e-6));
    if (!same) await this.runOp({ op: 'pose', rotations: rig.quats }, 'Posing', performance.now(), 0, { keepView: true });
    const time = Math.round(this.time * 1000) / 1000;
    return this.runOp({ op: 'key', time }, 'Keying', performance.now(), 0, { keepView: true });
  }

  /** Remove the key at the timeline's time. */
  unkeyHere() {
    const k = (this.rig.state?.keys ?? []).find((t) => Math.abs(t - this.time) < 0.03);
    if (k === undefined) { this.ui.setStatus('no key at this time: move the timeline onto a key (the diamonds)', true); return null; }
    return this.runOp({ op: 'unkey', time: k }, 'Removing key', performance.now(), 0, { keepView: true });
  }

  /** The sampled animation of the current model (fetched again after a change). */
  async animation() {
    const st = this.rig.state;
    if (!st) return null;
    if (this.anim && this.anim.rev === st.rev) return this.anim;
    const a = await api.getAnimation(FPS);
    this.anim = { rev: st.rev, fps: a.fps, frames: a.frames, bones: a.bones, Q: a.frames ? decode(a.poses, Float32Array) : new Float32Array(0) };
    return this.anim;
  }

  /**
   * Show the pose at time `t` (never recorded: the server's pose changes only by posing or keying).
   * @param {number} t
   */
  async scrub(t) {
    this.time = t;
    this.refreshUi();
    if (!(this.rig.state?.keys ?? []).length) return;
    try {
      const a = await this.animation();
      if (a && a.frames && a.bones === this.rig.bones.length && this.time === t) this.showFrame(a, t);
    } catch (err) { this.ui.setStatus(humanError('showing the animation', err), true); }
  }

  /**
   * @param {{fps: number, frames: number, bones: number, Q: Float32Array}} a
   * @param {number} t
   */
  showFrame(a, t) {
    this.rig.quats = sampleAnimation(a, t);
    this.rig.applyPose();
  }

  /** Play or pause the keyframed animation (it loops from 0 to the last key). */
  async togglePlay() {
    if (this.playing) { this.stop(); return; }
    const keys = this.rig.state?.keys ?? [];
    if (keys.length < 2) { this.ui.setStatus('key at least two poses at different times to play an animation', true); return; }
    let a;
    try { a = await this.animation(); } catch (err) { this.ui.setStatus(humanError('playing', err), true); return; }
    if (!a || !a.frames || a.bones !== this.rig.bones.length) return;
    const end = keys[keys.length - 1], anim = a;
    if (this.time >= end) this.time = 0;
    this.playing = true;
    this.refreshUi();
    let last = performance.now();
    /** @param {number} now */
    const tick = (now) => {
      if (!this.playing) return;
      this.time += (now - last) / 1000;
      last = now;
      if (this.time > end) this.time = 0;
      this.showFrame(anim, this.time);
      this.ui.showTime(keys, this.time); // the keys and the buttons do not change while playing
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  /** Pause the playback (the pose shown stays). */
  stop() {
    if (!this.playing) return;
    this.playing = false;
    this.refreshUi();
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

  /**
   * Download the GLB: in the rest pose with the animation, or in the current pose.
   * @param {{posed?: boolean}} [opts]
   */
  async exportGlb({ posed = false } = {}) {
    try {
      const blob = await this.ui.whileBusy('Exporting GLB', () => api.exportGlb({ posed, animation: !posed }));
      this.ui.download(blob, posed ? 'rigkit-model-posed.glb' : 'rigkit-model.glb');
      this.ui.setStatus(`exported GLB${posed ? ' in the current pose' : ''} (${(blob.size / 1024).toFixed(0)} KiB)`);
    } catch (err) { this.ui.setStatus(humanError('export', err), true); }
  }

  /** Download the mesh in its current pose as OBJ. */
  async exportObj() {
    try {
      const blob = await this.ui.whileBusy('Exporting OBJ', api.exportObj);
      this.ui.download(blob, 'rigkit-model-posed.obj');
      this.ui.setStatus(`exported the posed OBJ (${(blob.size / 1024).toFixed(0)} KiB)`);
    } catch (err) { this.ui.setStatus(humanError('export', err), true); }
  }

  async saveSession() {
    try {
      this.ui.download(await this.ui.whileBusy('Saving session', api.saveSession), 'rigkit-session.json');
      this.ui.setStatus('session saved');
    } catch (err) { this.ui.setStatus(humanError('save', err), true); }
  }

  /** @param {File} file a session file */
  async loadSession(file) {
    try {
      const text = await file.text();
      this.applyState(await this.ui.whileBusy('Loading session', () => api.loadSession(text)));
      this.frame();
      this.ui.setStatus(`loaded ${file.name}`);
      this.scheduleAutosave();
    } catch (err) { this.ui.setStatus(humanError('load', err), true); }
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
      this.frame();
      this.ui.setStatus(`imported ${files.map((f) => f.name).join(' + ')}${st.notice ? `: ${st.notice}` : ''}`);
      this.scheduleAutosave();
    } catch (err) { this.ui.setStatus(humanError('import', err), true); }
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
      this.ui.setStatus(humanError('opening the studio', err), true);
      this.ready = true;
    }
  }
}
