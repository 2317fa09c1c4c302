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
    const pos = rig.rest, px = [];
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
};
app.events.addEventListener('op', (e) => hooks.timings.push(/** @type {CustomEvent<OpTiming>} */ (e).detail));
app.events.addEventListener('error', (e) => hooks.errors.push(/** @type {CustomEvent<string>} */ (e).detail));
/** @type {any} */ (window).rigkit = hooks;
