// @ts-check
// The three.js scene: renderer, lights, grid, the orthographic camera and its
// orbit controls, and the mapping between canvas pixels and the world.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/** @typedef {import('./api.js').View} View */

export class SceneView {
  /**
   * @param {HTMLCanvasElement} canvas the WebGL canvas (it receives the pointer events)
   * @param {HTMLElement} stage the element whose size the canvas takes
   */
  constructor(canvas, stage) {
    this.canvas = canvas;
    this.stage = stage;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
    // sharp on high-density screens (phones: 2-3); capped at 2, which is sharp enough and keeps the fill rate sane
    this.pixelRatio = Math.min(2, window.devicePixelRatio || 1);
    this.renderer.setPixelRatio(this.pixelRatio);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x262b31);
    this.scene.add(new THREE.HemisphereLight(0xdde6f0, 0x40362e, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, 2, 3);
    this.scene.add(sun);
    this.grid = new THREE.GridHelper(1, 10, 0x4b5561, 0x363d46);
    const gm = /** @type {THREE.Material} */ (this.grid.material);
    gm.transparent = true;
    gm.opacity = 0.6;
    this.scene.add(this.grid);
    // Orthographic camera: a stroke's pixels map linearly onto the plane through
    // the orbit target facing the camera, at `scale` pixels per model unit.
    this.camera = new THREE.OrthographicCamera(-1, 1, 1, -1, -1e4, 1e4);
    this.camera.position.set(0, 0, 5);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.target.set(0, 0, 0);
    // touch: one finger (or a pen) belongs to the active tool, two fingers orbit and pinch-zoom
    this.controls.touches = { ONE: /** @type {THREE.TOUCH} */ (-1), TWO: THREE.TOUCH.DOLLY_ROTATE };
    /** pixels per model unit at zoom 1 (set from the canvas at the first layout) */
    this.baseScale = 1;
    this.size = { w: 1, h: 1 };
    this.laidOut = false;
    this.renderQueued = false;
    /** @type {(() => void)[]} called before every frame (e.g. to move the skeleton) */
    this.beforeRender = [];
    this.controls.addEventListener('change', () => this.requestRender());
  }

  /** Fit the renderer and camera to the stage. */
  resize() {
    const r = this.stage.getBoundingClientRect();
    this.size = { w: Math.max(1, Math.round(r.width)), h: Math.max(1, Math.round(r.height)) };
    const { w, h } = this.size;
    this.renderer.setSize(w, h, false);
    // as in the library: the canvas spans [-1, 1] world units along its longer
    // side (as first laid out; later resizes keep the scale)
    if (!this.laidOut) {
      this.baseScale = Math.max(w, h) / 2;
      this.laidOut = true;
      this.grid.scale.setScalar(2);
      this.grid.position.y = -h / 2 / this.baseScale;
    }
    const s = this.baseScale, cam = this.camera;
    cam.left = -w / 2 / s; cam.right = w / 2 / s;
    cam.top = h / 2 / s; cam.bottom = -h / 2 / s;
    cam.updateProjectionMatrix();
    this.requestRender();
  }

  /** Draw at the next animation frame (once, however often it is asked for). */
  requestRender() {
    if (this.renderQueued) return;
    this.renderQueued = true;
    requestAnimationFrame(() => { this.renderQueued = false; this.renderNow(); });
  }

  renderNow() {
    for (const f of this.beforeRender) f();
    this.renderer.render(this.scene, this.camera);
  }

  /**
   * The camera as the server's `view` field takes it.
   * @returns {View}
   */
  currentView() {
    this.camera.updateMatrixWorld();
    /** @param {number} x */
    const r = (x) => Math.round(x * 1e9) / 1e9;
    const q = this.camera.quaternion, t = this.controls.target;
    return { canvas: [this.size.w, this.size.h], quat: [q.x, q.y, q.z, q.w].map(r), target: [t.x, t.y, t.z].map(r),
      scale: r(this.baseScale * this.camera.zoom) };
  }

  /**
   * Canvas pixel -> point on the plane through `through` facing the camera.
   * @param {number} px
   * @param {number} py
   * @param {THREE.Vector3} [through]
   */
  pixelToWorld(px, py, through = this.controls.target) {
    const { w, h } = this.size;
    const ndc = new THREE.Vector3((px / w) * 2 - 1, -(py / h) * 2 + 1, 0);
    ndc.unproject(this.camera);
    const dir = new THREE.Vector3();
    this.camera.getWorldDirection(dir);
    const t = through.clone().sub(ndc).dot(dir);
    return ndc.addScaledVector(dir, t);
  }

  /**
   * World point -> canvas pixel `[x, y]`.
   * @param {THREE.Vector3} v
   * @returns {[number, number]}
   */
  worldToPixel(v) {
    const p = v.clone().project(this.camera);
    return [(p.x + 1) / 2 * this.size.w, (1 - p.y) / 2 * this.size.h];
  }

  /**
   * Canvas pixel -> normalised device coordinates (for ray casts).
   * @param {number[]} px
   */
  ndc(px) {
    return new THREE.Vector2((px[0] / this.size.w) * 2 - 1, -(px[1] / this.size.h) * 2 + 1);
  }

  /**
   * Which mouse buttons orbit: the left one (and one finger) too when `leftOrbits` (the view tool).
   * @param {boolean} leftOrbits
   */
  setOrbitButtons(leftOrbits) {
    this.controls.mouseButtons = leftOrbits
      ? { LEFT: THREE.MOUSE.ROTATE, MIDDLE: THREE.MOUSE.DOLLY, RIGHT: THREE.MOUSE.PAN }
      : { LEFT: /** @type {THREE.MOUSE} */ (-1), MIDDLE: THREE.MOUSE.DOLLY, RIGHT: THREE.MOUSE.ROTATE };
    this.controls.touches = { ONE: leftOrbits ? THREE.TOUCH.ROTATE : /** @type {THREE.TOUCH} */ (-1), TWO: THREE.TOUCH.DOLLY_ROTATE };
  }

  /** The camera as at start: the front view of the library's canvas, zoom 1. */
  resetCamera() {
    this.controls.target.set(0, 0, 0);
    this.camera.position.set(0, 0, 5);
    this.camera.up.set(0, 1, 0);
    this.camera.zoom = 1;
    this.camera.lookAt(0, 0, 0);
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }

  /**
   * Centre the view on a box and zoom so that it fills about 80 % of the canvas (the view direction is kept).
   * @param {THREE.Box3} box world units
   */
  frame(box) {
    if (box.isEmpty()) return;
    const cam = this.camera, centre = box.getCenter(new THREE.Vector3());
    cam.updateMatrixWorld();
    // the box's extent on the screen's axes, from its 8 corners
    const right = new THREE.Vector3().setFromMatrixColumn(cam.matrixWorld, 0);
    const up = new THREE.Vector3().setFromMatrixColumn(cam.matrixWorld, 1);
    let wx = 0, wy = 0;
    for (let k = 0; k < 8; k++) {
      const c = new THREE.Vector3(k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y, k & 4 ? box.max.z : box.min.z).sub(centre);
      wx = Math.max(wx, Math.abs(c.dot(right))); wy = Math.max(wy, Math.abs(c.dot(up)));
    }
    const { w, h } = this.size;
    const zoom = 0.8 * Math.min(w / 2 / Math.max(wx, 1e-6), h / 2 / Math.max(wy, 1e-6)) / this.baseScale;
    const eye = cam.position.clone().sub(this.controls.target);
    this.controls.target.copy(centre);
    cam.position.copy(centre).add(eye);
    cam.zoom = Math.min(50, Math.max(0.02, zoom));
    cam.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }
}
