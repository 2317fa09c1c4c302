// rigkit studio: the browser side of `rigkit serve`.
//
// The server owns the model (one per browser session) and answers every
// operation with the new state: positions, triangles, skeleton and the 4
// strongest skin influences per vertex, as base64 typed arrays. This page draws
// it with three.js: a GPU-skinned SkinnedMesh (so posing is live), the
// skeleton as joints and bones on top, strokes on a 2-D overlay.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// ------------------------------------------------------------------ helpers
const $ = (id) => document.getElementById(id);
const b64 = (s, Type) => {
  const bin = atob(s);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
};

const hooks = { timings: [], errors: [], state: null, busy: false, ops: 0 };
window.rigkit = hooks; // read by the browser tests

function setStatus(text, isError = false) {
  const el = $('status');
  el.textContent = text;
  el.classList.toggle('error', isError);
  if (isError) hooks.errors.push(text);
}

let busyTimer = null;
function setBusy(label) {
  hooks.busy = !!label;
  document.body.classList.toggle('busy', !!label);
  clearInterval(busyTimer);
  if (label) {
    const t0 = performance.now();
    setStatus(`${label}…`);
    busyTimer = setInterval(() => setStatus(`${label}… ${((performance.now() - t0) / 1000).toFixed(1)} s`), 250);
  }
}

async function api(path, { method = 'GET', json, body, label } = {}) {
  const opts = { method, credentials: 'same-origin', headers: {} };
  if (json !== undefined) {
    opts.body = JSON.stringify(json);
    opts.headers['Content-Type'] = 'application/json';
  } else if (body !== undefined) {
    opts.body = body;
    opts.headers['Content-Type'] = 'application/octet-stream';
  }
  if (label) setBusy(label);
  try {
    const r = await fetch(path, opts);
    if (!r.ok) {
      let msg = `${r.status} ${r.statusText}`;
      try { msg = (await r.json()).error || msg; } catch (e) { /* not JSON */ }
      throw new Error(msg);
    }
    return r;
  } finally {
    if (label) setBusy(null);
  }
}

// ------------------------------------------------------------------- scene
const canvas = $('view3d');
const overlay = $('overlay');
const octx = overlay.getContext('2d', { willReadFrequently: true }); // a CPU canvas: cheap to composite with a software GL
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
renderer.setPixelRatio(1);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x262b31);
scene.add(new THREE.HemisphereLight(0xdde6f0, 0x40362e, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(1, 2, 3);
scene.add(sun);
const grid = new THREE.GridHelper(1, 10, 0x4b5561, 0x363d46);
grid.material.transparent = true;
grid.material.opacity = 0.6;
scene.add(grid);

// Orthographic camera: a stroke's pixels map linearly onto the plane through
// the orbit target facing the camera, at `scale` pixels per model unit.
const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, -1e4, 1e4);
camera.position.set(0, 0, 5);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;
controls.target.set(0, 0, 0);
let baseScale = 1; // pixels per model unit at zoom 1 (set from the canvas: see resize)
let size = { w: 1, h: 1 };

function resize() {
  const r = $('stage').getBoundingClientRect();
  size = { w: Math.max(1, Math.round(r.width)), h: Math.max(1, Math.round(r.height)) };
  renderer.setSize(size.w, size.h, false);
  overlay.width = size.w;
  overlay.height = size.h;
  // as in the library: the canvas spans [-1, 1] world units along its longer
  // side (as first laid out; later resizes keep the scale)
  if (!resize.done) {
    baseScale = Math.max(size.w, size.h) / 2;
    resize.done = true;
    grid.scale.setScalar(2);
    grid.position.y = -size.h / 2 / baseScale;
  }
  const s = baseScale;
  camera.left = -size.w / 2 / s; camera.right = size.w / 2 / s;
  camera.top = size.h / 2 / s; camera.bottom = -size.h / 2 / s;
  camera.updateProjectionMatrix();
  requestRender();
}

let renderQueued = false;
function requestRender() {
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(() => { renderQueued = false; renderNow(); });
}
function renderNow() {
  updateSkeletonVisual();
  renderer.render(scene, camera);
}
controls.addEventListener('change', requestRender);

function currentView() {
  camera.updateMatrixWorld();
  const r = (x) => Math.round(x * 1e9) / 1e9;
  const q = camera.quaternion, t = controls.target;
  return { canvas: [size.w, size.h], quat: [q.x, q.y, q.z, q.w].map(r), target: [t.x, t.y, t.z].map(r),
    scale: r(baseScale * camera.zoom) };
}
// canvas pixel -> point on the plane through `through` facing the camera
function pixelToWorld(px, py, through = controls.target) {
  const ndc = new THREE.Vector3((px / size.w) * 2 - 1, -(py / size.h) * 2 + 1, 0);
  ndc.unproject(camera);
  const dir = new THREE.Vector3();
  camera.getWorldDirection(dir);
  const t = through.clone().sub(ndc).dot(dir);
  return ndc.addScaledVector(dir, t);
}
function worldToPixel(v) {
  const p = v.clone().project(camera);
  return [(p.x + 1) / 2 * size.w, (1 - p.y) / 2 * size.h];
}

// -------------------------------------------------------------------- model
const M = {
  state: null, mesh: null, bones: [], boneHeads: [], tree: null, rest: null,
  jointMeshes: [], boneLines: null, quats: null, selectedBone: -1, partAttr: null,
};
const material = new THREE.MeshStandardMaterial({ color: 0xd9b38c, roughness: 0.65, metalness: 0.0, flatShading: false });
const dragUniforms = { dragPart: { value: -1 }, dragOffset: { value: new THREE.Vector3() } };
material.onBeforeCompile = (shader) => {
  Object.assign(shader.uniforms, dragUniforms);
  shader.vertexShader = shader.vertexShader
    .replace('#include <common>', '#include <common>\nattribute float partId;\nuniform float dragPart;\nuniform vec3 dragOffset;')
    .replace('#include <begin_vertex>', '#include <begin_vertex>\nif (abs(partId - dragPart) < 0.5) transformed += dragOffset;');
};
const jointGeo = new THREE.SphereGeometry(1, 12, 8);
const jointMat = new THREE.MeshBasicMaterial({ color: 0xffe066, depthTest: false, transparent: true });
const jointSelMat = new THREE.MeshBasicMaterial({ color: 0xff5d5d, depthTest: false, transparent: true });
const boneMat = new THREE.LineBasicMaterial({ color: 0x7fd4ff, depthTest: false, transparent: true });
const boneSelMat = new THREE.LineBasicMaterial({ color: 0xff5d5d, depthTest: false, transparent: true });
const snapMarker = new THREE.Mesh(new THREE.RingGeometry(1, 1.6, 24), new THREE.MeshBasicMaterial({ color: 0x66ff99, depthTest: false, side: THREE.DoubleSide }));
snapMarker.visible = false;
snapMarker.renderOrder = 12;
scene.add(snapMarker);
const modelGroup = new THREE.Group();
scene.add(modelGroup);
const skelGroup = new THREE.Group();
scene.add(skelGroup);

function clearModel() {
  for (const o of [...modelGroup.children]) { modelGroup.remove(o); o.geometry?.dispose?.(); }
  for (const o of [...skelGroup.children]) { skelGroup.remove(o); if (o.geometry !== jointGeo) o.geometry?.dispose?.(); }
  M.mesh = null; M.bones = []; M.jointMeshes = []; M.boneLines = null; M.tree = null; M.quats = null;
}

function applyState(st) {
  hooks.state = st;
  M.state = st;
  clearModel();
  const ms = st.mesh;
  if (!ms) { updateUi(); requestRender(); return; }
  const pos = b64(ms.position, Float32Array);
  const idx = b64(ms.index, Uint32Array);
  const n = pos.length / 3;
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geo.setIndex(new THREE.BufferAttribute(idx, 1));
  geo.computeVertexNormals();
  const part = ms.part ? Float32Array.from(b64(ms.part, Uint16Array)) : new Float32Array(n);
  geo.setAttribute('partId', new THREE.BufferAttribute(part, 1));
  M.partAttr = part;
  M.rest = pos;
  M.diag = (() => { geo.computeBoundingBox(); return geo.boundingBox.getSize(new THREE.Vector3()).length() || 1; })();
  const sk = st.skeleton;
  let mesh;
  if (sk && st.skin) {
    geo.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(b64(st.skin.index, Uint16Array), 4));
    geo.setAttribute('skinWeight', new THREE.Float32BufferAttribute(b64(st.skin.weight, Float32Array), 4));
    mesh = new THREE.SkinnedMesh(geo, material);
    const C = sk.joints.map((c) => new THREE.Vector3(...c));
    const nb = sk.bones.length;
    const bones = Array.from({ length: nb }, () => new THREE.Bone());
    const inverses = [];
    for (let b = 0; b < nb; b++) {
      const head = C[sk.bones[b][0]];
      const p = sk.parents[b];
      bones[b].name = sk.names?.[b] ?? `bone${b}`;
      bones[b].position.copy(p >= 0 ? head.clone().sub(C[sk.bones[p][0]]) : head);
      inverses.push(new THREE.Matrix4().makeTranslation(-head.x, -head.y, -head.z));
    }
    for (let b = 0; b < nb; b++) (sk.parents[b] >= 0 ? bones[sk.parents[b]] : mesh).add(bones[b]);
    mesh.updateMatrixWorld(true);
    mesh.bind(new THREE.Skeleton(bones, inverses), new THREE.Matrix4());
    M.bones = bones;
    M.C = C;
    M.tree = sk;
    M.quats = (st.pose && st.pose.length === nb) ? st.pose.map((q) => q.slice()) : bones.map(() => [0, 0, 0, 1]);
    // joints and bones drawn on top of the mesh
    const r = 0.012 * M.diag;
    M.jointMeshes = C.map((c, j) => {
      const s = new THREE.Mesh(jointGeo, jointMat);
      s.scale.setScalar(r); s.renderOrder = 11; s.userData.joint = j;
      skelGroup.add(s);
      return s;
    });
    const lg = new THREE.BufferGeometry();
    lg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(nb * 6), 3));
    M.boneLines = new THREE.LineSegments(lg, boneMat);
    M.boneLines.renderOrder = 10;
    M.boneLines.frustumCulled = false;
    skelGroup.add(M.boneLines);
    if (M.selectedBone >= nb) M.selectedBone = -1;
  } else {
    mesh = new THREE.Mesh(geo, material);
  }
  mesh.frustumCulled = false;
  modelGroup.add(mesh);
  M.mesh = mesh;
  snapMarker.scale.setScalar(0.02 * M.diag);
  applyPoseVisibility();
  updateHeatmap();
  updateUi();
  requestRender();
}

// rotations shown: the pose in pose/view mode, the rest pose while editing
function applyPoseVisibility() {
  if (!M.bones.length) return;
  const showPose = mode === 'pose' || mode === 'view';
  M.bones.forEach((bone, b) => {
    const q = showPose ? M.quats[b] : [0, 0, 0, 1];
    bone.quaternion.set(q[0], q[1], q[2], q[3]);
  });
  M.mesh.updateMatrixWorld(true);
  requestRender();
}

// skinning matrix of bone b (rest -> posed)
function boneSkin(b) {
  M.bones[b].updateWorldMatrix(true, false);
  return new THREE.Matrix4().multiplyMatrices(M.bones[b].matrixWorld, M.mesh.skeleton.boneInverses[b]);
}
// posed joint positions (each tip moves with its bone; roots with their first bone)
function posedJoints() {
  if (!M.tree) return [];
  const out = M.C.map((c) => c.clone());
  const done = new Array(out.length).fill(false);
  M.tree.bones.forEach(([h, t], b) => {
    const S = boneSkin(b);
    out[t] = M.C[t].clone().applyMatrix4(S); done[t] = true;
    if (!done[h] && M.tree.parents[b] < 0) { out[h] = M.C[h].clone().applyMatrix4(S); done[h] = true; }
  });
  if (dragMerge) for (const j of dragMerge.joints) out[j].add(dragMerge.offset);
  return out;
}
function updateSkeletonVisual() {
  if (!M.boneLines) return;
  const P = posedJoints();
  if (dragJoint) P[dragJoint.joint] = dragJoint.pos.clone();
  P.forEach((p, j) => M.jointMeshes[j].position.copy(p));
  const a = M.boneLines.geometry.attributes.position;
  M.tree.bones.forEach(([h, t], b) => { a.setXYZ(2 * b, P[h].x, P[h].y, P[h].z); a.setXYZ(2 * b + 1, P[t].x, P[t].y, P[t].z); });
  a.needsUpdate = true;
  // the selected bone in red, as an extra line
  skelGroup.children.filter((o) => o.userData.sel).forEach((o) => { skelGroup.remove(o); o.geometry.dispose(); });
  if (M.selectedBone >= 0) {
    const [h, t] = M.tree.bones[M.selectedBone];
    const g = new THREE.BufferGeometry().setFromPoints([P[h], P[t]]);
    const l = new THREE.Line(g, boneSelMat); l.userData.sel = true; l.renderOrder = 12;
    skelGroup.add(l);
  }
}

function updateHeatmap() {
  if (!M.mesh) return;
  const on = $('weights').checked && M.selectedBone >= 0 && M.state.skin;
  const geo = M.mesh.geometry;
  if (on) {
    const si = geo.attributes.skinIndex.array, sw = geo.attributes.skinWeight.array;
    const n = si.length / 4, col = new Float32Array(3 * n), c = new THREE.Color();
    for (let i = 0; i < n; i++) {
      let w = 0;
      for (let k = 0; k < 4; k++) if (si[4 * i + k] === M.selectedBone) w += sw[4 * i + k];
      c.setHSL((1 - Math.min(1, w)) * 0.66, 0.9, 0.5);
      col[3 * i] = c.r; col[3 * i + 1] = c.g; col[3 * i + 2] = c.b;
    }
    geo.setAttribute('color', new THREE.BufferAttribute(col, 3));
    material.vertexColors = true;
    material.color.set(0xffffff);
  } else {
    material.vertexColors = false;
    material.color.set(0xd9b38c);
  }
  if (material.userData.colored !== !!on) { // a shader variant change: recompile only then
    material.userData.colored = !!on;
    material.needsUpdate = true;
  }
  requestRender();
}

function updateUi() {
  const st = M.state;
  $('undo').disabled = !st?.can_undo;
  $('redo').disabled = !st?.can_redo;
  const hasBone = M.selectedBone >= 0;
  $('collapse').disabled = !hasBone;
  $('split').disabled = !hasBone;
  const m = st?.mesh;
  $('stats').textContent = m
    ? `${m.n_vertices} vertices · ${m.n_faces} faces · ${st.skeleton ? st.skeleton.bones.length : 0} bones · ${st.parts.length} part(s) · ${m.closed && m.manifold ? 'closed manifold' : 'OPEN'}`
    : 'empty model';
}

// ------------------------------------------------------------------- modes
let mode = 'draw';
const HINTS = {
  draw: 'Draw: drag to draw a closed outline; release to add a part. Right-drag orbits, wheel zooms.',
  cut: 'Cut: drag a line across a part. Right-drag orbits, wheel zooms.',
  merge: 'Merge: drag a part onto another; release over the green snap marker. Right-drag orbits.',
  pose: 'Pose: drag a joint to rotate its bone. Right-drag orbits, wheel zooms.',
  edit: 'Edit: click a bone to select it (collapse / split), drag a joint to move it. Right-drag orbits.',
  view: 'View: left-drag orbits, wheel zooms, right-drag pans.',
};
function setMode(m) {
  mode = m;
  stroke = null;
  drawOverlay(true);
  hooks.mode = m;
  document.querySelectorAll('#modes button').forEach((b) => b.classList.toggle('active', b.dataset.mode === m));
  controls.mouseButtons = m === 'view'
    ? { LEFT: THREE.MOUSE.ROTATE, MIDDLE: THREE.MOUSE.DOLLY, RIGHT: THREE.MOUSE.PAN }
    : { LEFT: -1, MIDDLE: THREE.MOUSE.DOLLY, RIGHT: THREE.MOUSE.ROTATE };
  $('hint').textContent = HINTS[m];
  applyPoseVisibility();
  requestRender();
}
document.querySelectorAll('#modes button').forEach((b) => b.addEventListener('click', () => setMode(b.dataset.mode)));

// ------------------------------------------------------------ interaction
let stroke = null; // pixels while drawing
let dragJoint = null; // edit mode: {joint, pos}
let dragPose = null; // pose mode: {bone}
let dragMerge = null; // merge mode: {part, start, offset, joints, snap}

function pointerPx(e) {
  const r = canvas.getBoundingClientRect();
  return [e.clientX - r.left, e.clientY - r.top];
}
// The stroke is painted once per frame from the current state (so a stale
// stroke can never stay on screen), incrementally while drawing (only the new
// segments: a small repainted area keeps compositing cheap).
let drawnUpTo = 0, overlayQueued = false, inked = false;
// resetting the bitmap (not clearRect, which headless software canvases have been seen to skip)
function clearOverlay() {
  if (inked) { overlay.width = overlay.width; inked = false; }
  drawnUpTo = 0;
}
function drawOverlay(final = false) {
  if (final) clearOverlay();
  if (overlayQueued) return;
  overlayQueued = true;
  requestAnimationFrame(paintOverlay);
}
function paintOverlay() {
  overlayQueued = false;
  if (!stroke) { clearOverlay(); return; }
  inked = true;
  octx.strokeStyle = mode === 'cut' ? '#ff6b6b' : '#7fd4ff';
  octx.lineWidth = 2;
  octx.lineCap = 'round';
  if (mode === 'cut') { // a straight line from the press point
    const a = stroke[0], b = stroke[stroke.length - 1];
    overlay.width = overlay.width;
    octx.strokeStyle = '#ff6b6b'; octx.lineWidth = 2; octx.lineCap = 'round';
    octx.beginPath(); octx.moveTo(a[0], a[1]); octx.lineTo(b[0], b[1]); octx.stroke();
    return;
  }
  if (stroke.length < 2 || drawnUpTo >= stroke.length - 1) return;
  octx.beginPath();
  octx.moveTo(stroke[drawnUpTo][0], stroke[drawnUpTo][1]);
  for (let i = drawnUpTo + 1; i < stroke.length; i++) octx.lineTo(stroke[i][0], stroke[i][1]);
  octx.stroke();
  drawnUpTo = stroke.length - 1;
}
function nearestJoint(px, maxDist = 14) {
  let best = -1, bd = maxDist;
  posedJoints().forEach((p, j) => {
    const [x, y] = worldToPixel(p);
    const d = Math.hypot(x - px[0], y - px[1]);
    if (d < bd) { bd = d; best = j; }
  });
  return best;
}
function nearestBone(px, maxDist = 10) {
  const P = posedJoints().map(worldToPixel);
  let best = -1, bd = maxDist;
  (M.tree?.bones ?? []).forEach(([h, t], b) => {
    const [ax, ay] = P[h], [bx, by] = P[t];
    const dx = bx - ax, dy = by - ay;
    const s = Math.max(0, Math.min(1, ((px[0] - ax) * dx + (px[1] - ay) * dy) / Math.max(dx * dx + dy * dy, 1e-9)));
    const d = Math.hypot(ax + s * dx - px[0], ay + s * dy - px[1]);
    if (d < bd) { bd = d; best = b; }
  });
  return best;
}
const raycaster = new THREE.Raycaster();
function pickPart(px) {
  if (!M.mesh) return -1;
  raycaster.setFromCamera(new THREE.Vector2((px[0] / size.w) * 2 - 1, -(px[1] / size.h) * 2 + 1), camera);
  const hit = raycaster.intersectObject(M.mesh, false)[0];
  if (!hit) return -1;
  return Math.round(M.partAttr[hit.face.a]);
}
function partJoints(part) {
  const p = M.state.parts[part];
  if (p && p.joints) return p.joints;
  if (!M.tree || !M.state.skin) return [];
  // joints of bones that dominate the part's vertices
  const si = M.mesh.geometry.attributes.skinIndex.array;
  const bones = new Set();
  for (let i = 0; i < M.partAttr.length; i++) if (Math.round(M.partAttr[i]) === part) bones.add(si[4 * i]);
  const js = new Set();
  bones.forEach((b) => { js.add(M.tree.bones[b][0]); js.add(M.tree.bones[b][1]); });
  return [...js];
}

canvas.addEventListener('pointerdown', (e) => {
  if (e.button !== 0 || mode === 'view' || hooks.busy) return;
  const px = pointerPx(e);
  canvas.setPointerCapture(e.pointerId);
  if (mode === 'draw' || mode === 'cut') {
    stroke = [px];
    drawOverlay(true);
  } else if (mode === 'pose') {
    const j = nearestJoint(px);
    const b = M.tree ? M.tree.bones.findIndex((be) => be[1] === j) : -1;
    if (b >= 0) dragPose = { bone: b };
  } else if (mode === 'edit') {
    const j = nearestJoint(px);
    if (j >= 0) dragJoint = { joint: j, pos: M.C[j].clone(), moved: false };
    else { M.selectedBone = nearestBone(px); updateHeatmap(); updateUi(); requestRender(); }
  } else if (mode === 'merge') {
    const part = pickPart(px);
    if (part >= 0 && M.state.parts.length > 1) {
      dragMerge = { part, start: pixelToWorld(px[0], px[1]), offset: new THREE.Vector3(), joints: partJoints(part), snap: null };
      dragUniforms.dragPart.value = part;
    }
  }
});

canvas.addEventListener('pointermove', (e) => {
  if (!(stroke || dragJoint || dragPose || dragMerge)) return;
  const evs = e.getCoalescedEvents ? e.getCoalescedEvents() : [e];
  if (stroke) {
    for (const ev of (evs.length ? evs : [e])) stroke.push(pointerPx(ev));
    drawOverlay();
    return;
  }
  const px = pointerPx(e);
  if (dragPose) poseDrag(dragPose.bone, px);
  if (dragJoint) { dragJoint.pos = pixelToWorld(px[0], px[1], M.C[dragJoint.joint]); dragJoint.moved = true; requestRender(); }
  if (dragMerge) mergeDrag(px);
});

canvas.addEventListener('pointerup', async (e) => {
  if (e.button !== 0) return;
  if (stroke) {
    const pts = stroke; stroke = null;
    hooks.lastStroke = pts.length;
    const t0 = performance.now();
    if (mode === 'draw') {
      try {
        if (pts.length >= 3) await runOp({ op: 'add_part', stroke: pts.map(roundPt), view: currentView() }, 'Adding part', t0, pts.length);
      } finally { if (!stroke) drawOverlay(true); } // the outline stays until the part is drawn (or refused)
    } else if (mode === 'cut') {
      drawOverlay(true);
      const a = pts[0], b = pts[pts.length - 1];
      if (Math.hypot(b[0] - a[0], b[1] - a[1]) > 4) await runOp({ op: 'cut', stroke: [roundPt(a), roundPt(b)], view: currentView() }, 'Cutting', t0, 2);
    }
  } else if (dragPose) {
    dragPose = null;
    await runOp({ op: 'pose', rotations: M.quats }, 'Posing', performance.now(), 0, { keepView: true });
  } else if (dragJoint) {
    const { joint, pos, moved } = dragJoint; dragJoint = null;
    if (moved) await runOp({ op: 'move_joint', joint, position: [pos.x, pos.y, pos.z] }, 'Moving joint', performance.now());
    requestRender();
  } else if (dragMerge) {
    const dm = dragMerge; dragMerge = null;
    dragUniforms.dragPart.value = -1; dragUniforms.dragOffset.value.set(0, 0, 0);
    snapMarker.visible = false;
    requestRender();
    if (dm.snap) {
      const req = { op: 'merge', part: dm.part, target: dm.snap.target, offset: [dm.snapOffset.x, dm.snapOffset.y, dm.snapOffset.z], snap: { joint: dm.snap.from, target_joint: dm.snap.joint }, view: currentView() };
      await runOp(req, 'Merging', performance.now());
    } else setStatus('merge: release the part over another part (no snap target)', true);
  }
});
const roundPt = (p) => [Math.round(p[0] * 100) / 100, Math.round(p[1] * 100) / 100];

function poseDrag(b, px) {
  const [h, t] = M.tree.bones[b];
  const P = posedJoints();
  const head = P[h], tip = P[t];
  const m = pixelToWorld(px[0], px[1], tip);
  const u = tip.clone().sub(head), v = m.clone().sub(head);
  if (u.lengthSq() < 1e-12 || v.lengthSq() < 1e-12) return;
  const delta = new THREE.Quaternion().setFromUnitVectors(u.normalize(), v.normalize());
  const bone = M.bones[b];
  const world = bone.getWorldQuaternion(new THREE.Quaternion());
  const parentWorld = bone.parent.getWorldQuaternion(new THREE.Quaternion());
  const local = parentWorld.invert().multiply(delta).multiply(world).normalize();
  bone.quaternion.copy(local);
  M.quats[b] = [local.x, local.y, local.z, local.w];
  M.mesh.updateMatrixWorld(true);
  requestRender();
}

function mergeDrag(px) {
  const dm = dragMerge;
  dm.offset = pixelToWorld(px[0], px[1], dm.start).sub(dm.start);
  dragUniforms.dragOffset.value.copy(dm.offset);
  // snap preview: the other parts' joint nearest to any moved joint of this part
  const P = posedJoints(); // includes the offset for the dragged part's joints
  const mine = new Set(dm.joints);
  let best = null, bd = 0.15 * M.diag;
  for (const j of dm.joints) {
    for (let k = 0; k < P.length; k++) {
      if (mine.has(k)) continue;
      const d = P[j].distanceTo(P[k]);
      if (d < bd) { bd = d; best = { joint: k, from: j }; }
    }
  }
  if (best) {
    const target = jointPart(best.joint);
    best.target = target;
    dm.snap = target >= 0 && target !== dm.part ? best : null;
  } else dm.snap = null;
  if (dm.snap) {
    // snapped offset: the dragged joint lands exactly on the target joint
    dm.snapOffset = M.C[dm.snap.joint].clone().sub(M.C[dm.snap.from]);
    snapMarker.position.copy(P[dm.snap.joint]);
    snapMarker.quaternion.copy(camera.quaternion);
    snapMarker.visible = true;
  } else snapMarker.visible = false;
  requestRender();
}
function jointPart(j) {
  const parts = M.state.parts;
  for (let i = 0; i < parts.length; i++) if ((parts[i].joints ?? partJoints(i)).includes(j)) return i;
  return -1;
}

// one operation: request, rebuild, draw; records release->drawn time
async function runOp(req, label, t0, nPoints = 0, { keepView = false } = {}) {
  hooks.ops++;
  try {
    const r = await api('/api/op', { method: 'POST', json: req, label });
    const tFetched = performance.now();
    const st = await r.json();
    if (!keepView || !M.state || st.mesh?.n_vertices !== M.state.mesh?.n_vertices) applyState(st);
    else { hooks.state = st; M.state = st; updateUi(); }
    renderNow();
    await new Promise((res) => requestAnimationFrame(() => res()));
    const t1 = performance.now();
    const rec = { op: req.op, points: nPoints, total_ms: t1 - t0, server_ms: st.op_ms, fetch_ms: tFetched - t0, rev: st.rev };
    hooks.timings.push(rec);
    setStatus(`${req.op.replace('_', ' ')}: done in ${rec.total_ms.toFixed(0)} ms (library ${st.op_ms.toFixed(0)} ms)`);
    return st;
  } catch (err) {
    setStatus(`${req.op.replace('_', ' ')} failed: ${err.message}`, true);
    if (req.op === 'pose' && M.state) applyState(M.state); // back to the server's pose
    return null;
  } finally {
    hooks.ops--;
  }
}

// ------------------------------------------------------------------ buttons
$('undo').addEventListener('click', () => runOp({ op: 'undo' }, 'Undoing', performance.now()));
$('redo').addEventListener('click', () => runOp({ op: 'redo' }, 'Redoing', performance.now()));
$('clear').addEventListener('click', () => { M.selectedBone = -1; runOp({ op: 'clear' }, 'Clearing', performance.now()); });
$('collapse').addEventListener('click', () => {
  const b = M.selectedBone; M.selectedBone = -1;
  runOp({ op: 'collapse_bone', bone: b }, 'Collapsing bone', performance.now());
});
$('split').addEventListener('click', () => runOp({ op: 'split_bone', bone: M.selectedBone, t: 0.5 }, 'Splitting bone', performance.now()));
$('reset-pose').addEventListener('click', () => {
  if (!M.quats) return;
  M.quats = M.quats.map(() => [0, 0, 0, 1]);
  applyPoseVisibility();
  runOp({ op: 'pose', rotations: M.quats }, 'Posing', performance.now(), 0, { keepView: true });
});
$('weights').addEventListener('change', () => {
  if ($('weights').checked && M.selectedBone < 0 && M.bones.length) M.selectedBone = 0;
  updateHeatmap(); updateUi();
});

function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}
$('export').addEventListener('click', async () => {
  try {
    const r = await api('/api/export.glb', { label: 'Exporting GLB' });
    const blob = await r.blob();
    download(blob, 'rigkit-model.glb');
    setStatus(`exported GLB (${(blob.size / 1024).toFixed(0)} KiB)`);
  } catch (err) { setStatus(`export failed: ${err.message}`, true); }
});
$('save').addEventListener('click', async () => {
  try {
    const r = await api('/api/session.json', { label: 'Saving session' });
    download(await r.blob(), 'rigkit-session.json');
    setStatus('session saved');
  } catch (err) { setStatus(`save failed: ${err.message}`, true); }
});
$('load').addEventListener('change', async (e) => {
  const f = e.target.files[0];
  e.target.value = '';
  if (!f) return;
  try {
    const r = await api('/api/session.json', { method: 'POST', body: await f.text(), label: 'Loading session' });
    applyState(await r.json());
    setStatus(`loaded ${f.name}`);
  } catch (err) { setStatus(`load failed: ${err.message}`, true); }
});
$('import').addEventListener('change', async (e) => {
  const files = [...e.target.files];
  e.target.value = '';
  const by = (ext) => files.find((f) => f.name.toLowerCase().endsWith(ext));
  try {
    let r;
    if (by('.glb')) r = await api('/api/import?format=glb', { method: 'POST', body: await by('.glb').arrayBuffer(), label: 'Importing GLB' });
    else if (by('.obj')) {
      const json = { obj: await by('.obj').text() };
      if (by('.tgf')) json.tgf = await by('.tgf').text();
      r = await api('/api/import?format=obj', { method: 'POST', json, label: 'Importing OBJ' });
    } else throw new Error('choose a .glb file, or an .obj with an optional .tgf');
    applyState(await r.json());
    setStatus(`imported ${files.map((f) => f.name).join(' + ')}`);
  } catch (err) { setStatus(`import failed: ${err.message}`, true); }
});
window.addEventListener('keydown', (e) => {
  if (e.target.tagName === 'INPUT') return;
  if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'z') { e.preventDefault(); if (!$('undo').disabled) $('undo').click(); return; }
  if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'y') { e.preventDefault(); if (!$('redo').disabled) $('redo').click(); return; }
  const m = { d: 'draw', c: 'cut', m: 'merge', p: 'pose', e: 'edit', v: 'view' }[e.key.toLowerCase()];
  if (m && !e.ctrlKey && !e.metaKey) setMode(m);
});

// ------------------------------------------------------- hooks for the tests
Object.assign(hooks, {
  setMode,
  view: currentView,
  // page coordinates of a joint / a bone's middle / a point on a part, for real mouse events
  jointPage(j) { const r = canvas.getBoundingClientRect(); const [x, y] = worldToPixel(posedJoints()[j]); return [x + r.left, y + r.top]; },
  canvasOrigin() { const r = canvas.getBoundingClientRect(); return [r.left, r.top]; },
  partPage(part) {
    // a pixel that shows the part: its projected centroid, else points between the centroid and its vertices
    const r = canvas.getBoundingClientRect();
    const pos = M.rest, px = [];
    for (let i = 0; i < M.partAttr.length; i++) {
      if (Math.round(M.partAttr[i]) === part) px.push(worldToPixel(new THREE.Vector3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])));
    }
    if (!px.length) return null;
    const c = [px.reduce((s, p) => s + p[0], 0) / px.length, px.reduce((s, p) => s + p[1], 0) / px.length];
    const tries = [c, ...px.map((p) => [(p[0] + c[0]) / 2, (p[1] + c[1]) / 2])];
    const hit = tries.find((p) => pickPart(p) === part);
    return hit ? [hit[0] + r.left, hit[1] + r.top] : null;
  },
  // vertex positions as skinned by the current bone matrices (the same maths the GPU runs)
  skinnedPositions() {
    if (!M.mesh) return [];
    const v = new THREE.Vector3(), out = new Float32Array(M.rest.length);
    for (let i = 0; i < out.length / 3; i++) {
      v.fromBufferAttribute(M.mesh.geometry.attributes.position, i);
      if (M.mesh.isSkinnedMesh) M.mesh.applyBoneTransform(i, v);
      out[3 * i] = v.x; out[3 * i + 1] = v.y; out[3 * i + 2] = v.z;
    }
    return Array.from(out);
  },
  partJoints,
  strokeLength: () => (stroke ? stroke.length : 0),
  selectedBone: () => M.selectedBone,
  snapPreview: () => (dragMerge ? { part: dragMerge.part, visible: snapMarker.visible, joint: dragMerge.snap?.joint ?? null, target: dragMerge.snap?.target ?? null } : null),
  selectBone(b) { M.selectedBone = b; updateHeatmap(); updateUi(); requestRender(); },
});

// Compile the shaders once at start-up (a tiny skinned mesh, a joint, a bone
// line), so the first part drawn does not wait for shader compilation.
function warmShaders() {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array([0, 0, 0, 0.01, 0, 0, 0, 0.01, 0]), 3));
  g.setAttribute('normal', new THREE.BufferAttribute(new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]), 3));
  g.setAttribute('partId', new THREE.BufferAttribute(new Float32Array(3), 1));
  g.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(new Uint16Array(12), 4));
  g.setAttribute('skinWeight', new THREE.Float32BufferAttribute(new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]), 4));
  const m = new THREE.SkinnedMesh(g, material);
  const bone = new THREE.Bone();
  m.add(bone);
  m.bind(new THREE.Skeleton([bone]), new THREE.Matrix4());
  const j = new THREE.Mesh(jointGeo, jointMat);
  const lg = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(0.01, 0, 0)]);
  const l = new THREE.LineSegments(lg, boneMat);
  const tmp = [m, j, l];
  tmp.forEach((o) => scene.add(o));
  renderer.render(scene, camera);
  tmp.forEach((o) => scene.remove(o));
  g.dispose(); lg.dispose(); m.skeleton.dispose();
}

// ------------------------------------------------------------------ start
window.addEventListener('resize', resize);
resize();
warmShaders();
setMode('draw');
api('/api/model').then((r) => r.json()).then((st) => { applyState(st); hooks.ready = true; setStatus('ready: draw an outline'); })
  .catch((err) => { setStatus(`cannot reach the server: ${err.message}`, true); hooks.ready = true; });
