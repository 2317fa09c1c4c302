// @ts-check
// The browser tests' hooks (tests/web/e2e.mjs): the studio of main.js plus
// `window.rigkit`, which reports the operations' timings and errors and maps
// joints and parts to page coordinates for real mouse events. Only the test
// build (`node scripts/build.mjs --test DIR`) has this module: the shipped
// bundle is main.js alone.
import * as THREE from 'three';
import { app } from './main.js';

/** @typedef {import('./app.js').OpTiming} OpTiming */

const merge = /** @type {ReturnType<typeof import('./tools/merge.js').mergeTool>} */ (app.tools.get('merge'));
const rig = app.rig, scene = app.scene;

/** @param {number[]} px */
const page = (px) => {
  const r = scene.canvas.getBoundingClientRect();
  return [px[0] + r.left, px[1] + r.top];
};

const hooks = {
  /** @type {OpTiming[]} one per operation drawn */
  timings: [],
  /** @type {string[]} every error shown */
  errors: [],
  get ready() { return app.ready; },
  get busy() { return app.ui.busy; },
  get ops() { return app.inFlight; },
  get state() { return rig.state; },
  get mode() { return app.tool?.name; },
  /** @param {string} m */
  setMode: (m) => app.setTool(m),
  view: () => scene.currentView(),
  /** page coordinates of a joint, for real mouse events @param {number} j */
  jointPage: (j) => page(scene.worldToPixel(rig.posedJoints()[j])),
  canvasOrigin: () => page([0, 0]),
  /**
   * A page pixel that shows the part: its projected centroid, else points between the centroid and its vertices.
   * @param {number} part
   */
  partPage(part) {
    const pos = hooks.skinnedPositions(), px = [];
    for (let i = 0; i < rig.partAttr.length; i++) {
      if (Math.round(rig.partAttr[i]) === part) px.push(scene.worldToPixel(new THREE.Vector3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])));
    }
    if (!px.length) return null;
    const c = [px.reduce((s, p) => s + p[0], 0) / px.length, px.reduce((s, p) => s + p[1], 0) / px.length];
    const tries = [c, ...px.map((p) => [(p[0] + c[0]) / 2, (p[1] + c[1]) / 2])];
    const hit = tries.find((p) => rig.pickPart(p) === part);
    return hit ? page(hit) : null;
  },
  /** vertex positions as skinned by the current bone matrices (the same maths the GPU runs) */
  skinnedPositions() {
    const mesh = rig.mesh;
    if (!mesh) return [];
    const v = new THREE.Vector3(), out = new Float32Array(rig.rest.length);
    for (let i = 0; i < out.length / 3; i++) {
      v.fromBufferAttribute(/** @type {THREE.BufferAttribute} */ (mesh.geometry.attributes.position), i);
      if (mesh instanceof THREE.SkinnedMesh) mesh.applyBoneTransform(i, v);
      out[3 * i] = v.x; out[3 * i + 1] = v.y; out[3 * i + 2] = v.z;
    }
    return Array.from(out);
  },
  /** @param {number} part */
  partJoints: (part) => rig.partJoints(part),
  strokeLength: () => app.overlay.length,
  selectedBone: () => rig.selectedBone,
  snapPreview: () => merge.preview(),
  /** @param {number} b */
  selectBone: (b) => app.selectBone(b),
  selectedPart: () => rig.selectedPart,
  /** the rotations shown (one [x, y, z, w] per bone) */
  shownPose: () => rig.quats,
  get time() { return app.time; },
  get playing() { return app.playing; },
  get zoom() { return scene.camera.zoom; },
  /** the shown (posed) model's bounding box on the page, and the canvas's: {model: [x0, y0, x1, y1], canvas: [...]} */
  framing() {
    const box = rig.shownBox();
    const r = scene.canvas.getBoundingClientRect();
    if (!box) return { model: null, canvas: [r.left, r.top, r.right, r.bottom] };
    const xs = [], ys = [];
    for (let k = 0; k < 8; k++) {
      const c = new THREE.Vector3(k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y, k & 4 ? box.max.z : box.min.z);
      const [x, y] = page(scene.worldToPixel(c));
      xs.push(x); ys.push(y);
    }
    return { model: [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)], canvas: [r.left, r.top, r.right, r.bottom] };
  },
  /** the WebGL canvas's drawing buffer against its CSS size (device pixel ratio) */
  pixels: () => ({ buffer: [scene.canvas.width, scene.canvas.height], css: [scene.canvas.clientWidth, scene.canvas.clientHeight],
    dpr: window.devicePixelRatio }),
};
// pointer move -> the next frame drawn (the pose drag's frame time): the move's timestamp, the frame's end
/** @type {number[]} */
const moveToFrame = [];
/** @type {number | null} */
let pendingMove = null;
const renderNow = scene.renderNow.bind(scene);
scene.renderNow = () => {
  renderNow();
  if (pendingMove !== null) { moveToFrame.push(performance.now() - pendingMove); pendingMove = null; }
};
scene.canvas.addEventListener('pointermove', (e) => { if (pendingMove === null) pendingMove = e.timeStamp; }, { capture: true });
Object.assign(hooks, {
  /** pointer move -> frame drawn, ms, since the last call (emptied) */
  takeMoveToFrame: () => moveToFrame.splice(0),
});
app.events.addEventListener('op', (e) => hooks.timings.push(/** @type {CustomEvent<OpTiming>} */ (e).detail));
app.events.addEventListener('error', (e) => hooks.errors.push(/** @type {CustomEvent<string>} */ (e).detail));
/** @type {any} */ (window).rigkit = hooks;
