// @ts-check
// The model on screen: the mesh as a GPU-skinned SkinnedMesh (so posing is
// live), the skeleton's joints and bones drawn on top, the weights heat map,
// and the picking that the tools use (nearest joint, nearest bone, part
// under the pointer).
import * as THREE from 'three';
import { decode } from './api.js';

/** @typedef {import('./api.js').State} State */
/** @typedef {import('./api.js').SkeletonState} SkeletonState */
/** @typedef {import('./scene.js').SceneView} SceneView */

const REST = [0, 0, 0, 1];

export class RigView {
  /** @param {SceneView} view */
  constructor(view) {
    this.view = view;
    /** @type {State | null} the last state from the server */
    this.state = null;
    /** @type {THREE.Mesh | THREE.SkinnedMesh | null} */
    this.mesh = null;
    /** @type {THREE.Bone[]} */
    this.bones = [];
    /** @type {THREE.Vector3[]} rest joint positions */
    this.C = [];
    /** @type {SkeletonState | null} */
    this.tree = null;
    /** @type {Float32Array} rest vertex positions */
    this.rest = new Float32Array(0);
    /** @type {Float32Array} the part of each vertex */
    this.partAttr = new Float32Array(0);
    this.diag = 1;
    /** @type {THREE.Mesh[]} */
    this.jointMeshes = [];
    /** @type {THREE.LineSegments | null} */
    this.boneLines = null;
    /** @type {number[][] | null} the pose being shown: one [x, y, z, w] per bone */
    this.quats = null;
    this.selectedBone = -1;
    /** the selected part (-1: none), tinted blue */
    this.selectedPart = -1;
    /** colour the mesh by the selected bone's weight */
    this.heatmap = false;
    /** @type {{joint: number, pos: THREE.Vector3} | null} a joint drawn where it is being dragged */
    this.jointPreview = null;
    /** @type {{joints: number[], offset: THREE.Vector3} | null} joints drawn moved with a dragged part */
    this.partPreview = null;

    this.material = new THREE.MeshStandardMaterial({ color: 0xd9b38c, roughness: 0.65, metalness: 0.0, flatShading: false });
    // a part being dragged (merge) moves on the GPU: its posed vertices get `dragOffset`; the selected part is tinted
    this.dragUniforms = { dragPart: { value: -1 }, dragOffset: { value: new THREE.Vector3() }, selPart: { value: -1 } };
    this.material.onBeforeCompile = (shader) => {
      Object.assign(shader.uniforms, this.dragUniforms);
      shader.vertexShader = shader.vertexShader
        .replace('#include <common>', '#include <common>\nattribute float partId;\nuniform float dragPart;\nuniform vec3 dragOffset;\nuniform float selPart;\nvarying float vSel;')
        .replace('#include <skinning_vertex>', '#include <skinning_vertex>\nif (abs(partId - dragPart) < 0.5) transformed += dragOffset;\nvSel = abs(partId - selPart) < 0.5 ? 1.0 : 0.0;');
      shader.fragmentShader = shader.fragmentShader
        .replace('#include <common>', '#include <common>\nvarying float vSel;')
        .replace('#include <color_fragment>', '#include <color_fragment>\ndiffuseColor.rgb = mix(diffuseColor.rgb, vec3(0.35, 0.6, 1.0), 0.5 * vSel);');
    };
    this.jointGeo = new THREE.SphereGeometry(1, 12, 8);
    this.jointMat = new THREE.MeshBasicMaterial({ color: 0xffe066, depthTest: false, transparent: true });
    this.boneMat = new THREE.LineBasicMaterial({ color: 0x7fd4ff, depthTest: false, transparent: true });
    this.boneSelMat = new THREE.LineBasicMaterial({ color: 0xff5d5d, depthTest: false, transparent: true });
    this.snapMarker = new THREE.Mesh(new THREE.RingGeometry(1, 1.6, 24),
      new THREE.MeshBasicMaterial({ color: 0x66ff99, depthTest: false, side: THREE.DoubleSide }));
    this.snapMarker.visible = false;
    this.snapMarker.renderOrder = 12;
    this.modelGroup = new THREE.Group();
    this.skelGroup = new THREE.Group();
    view.scene.add(this.snapMarker, this.modelGroup, this.skelGroup);
    this.raycaster = new THREE.Raycaster();
    view.beforeRender.push(() => this.updateSkeleton());
  }

  clear() {
    for (const o of [...this.modelGroup.children]) {
      this.modelGroup.remove(o);
      /** @type {THREE.Mesh} */ (o).geometry?.dispose?.();
    }
    for (const o of [...this.skelGroup.children]) {
      this.skelGroup.remove(o);
      const g = /** @type {THREE.Mesh} */ (o).geometry;
      if (g !== this.jointGeo) g?.dispose?.();
    }
    this.mesh = null; this.bones = []; this.jointMeshes = []; this.boneLines = null; this.tree = null; this.quats = null;
  }

  /**
   * Rebuild the mesh and skeleton from a state.
   * @param {State} st
   */
  setState(st) {
    this.state = st;
    this.clear();
    const ms = st.mesh;
    if (!ms) { this.view.requestRender(); return; }
    const pos = decode(ms.position, Float32Array);
    const idx = decode(ms.index, Uint32Array);
    const n = pos.length / 3;
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    geo.setIndex(new THREE.BufferAttribute(idx, 1));
    geo.computeVertexNormals();
    const part = ms.part ? Float32Array.from(decode(ms.part, Uint16Array)) : new Float32Array(n);
    geo.setAttribute('partId', new THREE.BufferAttribute(part, 1));
    this.partAttr = part;
    this.rest = pos;
    geo.computeBoundingBox();
    this.diag = /** @type {THREE.Box3} */ (geo.boundingBox).getSize(new THREE.Vector3()).length() || 1;
    const sk = st.skeleton;
    /** @type {THREE.Mesh | THREE.SkinnedMesh} */
    let mesh;
    if (sk && st.skin) {
      geo.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(decode(st.skin.index, Uint16Array), 4));
      geo.setAttribute('skinWeight', new THREE.Float32BufferAttribute(decode(st.skin.weight, Float32Array), 4));
      const skinned = new THREE.SkinnedMesh(geo, this.material);
      mesh = skinned;
      const C = sk.joints.map((c) => new THREE.Vector3(c[0], c[1], c[2]));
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
      for (let b = 0; b < nb; b++) (sk.parents[b] >= 0 ? bones[sk.parents[b]] : skinned).add(bones[b]);
      skinned.updateMatrixWorld(true);
      skinned.bind(new THREE.Skeleton(bones, inverses), new THREE.Matrix4());
      this.bones = bones;
      this.C = C;
      this.tree = sk;
      this.quats = (st.pose && st.pose.length === nb) ? st.pose.map((q) => q.slice()) : bones.map(() => REST.slice());
      // joints and bones drawn on top of the mesh
      this.jointMeshes = C.map((c, j) => {
        const s = new THREE.Mesh(this.jointGeo, this.jointMat);
        s.renderOrder = 11; s.userData.joint = j;
        this.skelGroup.add(s);
        return s;
      });
      const lg = new THREE.BufferGeometry();
      lg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(nb * 6), 3));
      this.boneLines = new THREE.LineSegments(lg, this.boneMat);
      this.boneLines.renderOrder = 10;
      this.boneLines.frustumCulled = false;
      this.skelGroup.add(this.boneLines);
      if (this.selectedBone >= nb) this.selectedBone = -1;
      if (this.selectedPart >= st.parts.length) this.setSelectedPart(-1);
    } else {
      mesh = new THREE.Mesh(geo, this.material);
    }
    mesh.frustumCulled = false;
    this.modelGroup.add(mesh);
    this.mesh = mesh;
    this.snapMarker.scale.setScalar(0.02 * this.diag);
    this.applyPose();
    this.updateHeatmap();
    this.view.requestRender();
  }

  /** Show the rotations of `quats` (the model is always shown in its current pose, in every mode). */
  applyPose() {
    if (!this.bones.length || !this.mesh || !this.quats) return;
    const quats = this.quats;
    this.bones.forEach((bone, b) => {
      const q = quats[b];
      bone.quaternion.set(q[0], q[1], q[2], q[3]);
    });
    this.mesh.updateMatrixWorld(true);
    this.view.requestRender();
  }

  /**
   * Skinning matrix of bone `b` (rest -> posed).
   * @param {number} b
   */
  boneSkin(b) {
    const mesh = /** @type {THREE.SkinnedMesh} */ (this.mesh);
    this.bones[b].updateWorldMatrix(true, false);
    return new THREE.Matrix4().multiplyMatrices(this.bones[b].matrixWorld, mesh.skeleton.boneInverses[b]);
  }

  /**
   * Posed joint positions: each tip moves with its bone, roots with their first bone; a dragged part's joints
   * move with it.
   * @returns {THREE.Vector3[]}
   */
  posedJoints() {
    const tree = this.tree;
    if (!tree) return [];
    const out = this.C.map((c) => c.clone());
    const done = new Array(out.length).fill(false);
    tree.bones.forEach(([h, t], b) => {
      const S = this.boneSkin(b);
      out[t] = this.C[t].clone().applyMatrix4(S); done[t] = true;
      if (!done[h] && tree.parents[b] < 0) { out[h] = this.C[h].clone().applyMatrix4(S); done[h] = true; }
    });
    const pp = this.partPreview;
    if (pp) for (const j of pp.joints) out[j].add(pp.offset);
    return out;
  }

  /**
   * The skinning matrix that moves joint `j` from its rest position to where it is shown (as `posedJoints` does).
   * @param {number} j
   */
  jointSkin(j) {
    const bones = this.tree?.bones ?? [];
    let b = bones.findIndex(([, t]) => t === j);
    if (b < 0) b = bones.findIndex(([h], k) => h === j && /** @type {SkeletonState} */ (this.tree).parents[k] < 0);
    return b < 0 ? new THREE.Matrix4() : this.boneSkin(b);
  }

  /** Move the joint spheres and bone lines to the posed joints (before every frame). */
  updateSkeleton() {
    const lines = this.boneLines, tree = this.tree;
    if (!lines || !tree) return;
    const P = this.posedJoints();
    if (this.jointPreview) P[this.jointPreview.joint] = this.jointPreview.pos.clone();
    // joints 5 screen pixels in radius at any zoom and model size
    const r = 5 / (this.view.baseScale * this.view.camera.zoom);
    P.forEach((p, j) => { this.jointMeshes[j].position.copy(p); this.jointMeshes[j].scale.setScalar(r); });
    const a = /** @type {THREE.BufferAttribute} */ (lines.geometry.attributes.position);
    tree.bones.forEach(([h, t], b) => { a.setXYZ(2 * b, P[h].x, P[h].y, P[h].z); a.setXYZ(2 * b + 1, P[t].x, P[t].y, P[t].z); });
    a.needsUpdate = true;
    // the selected bone in red, as an extra line
    this.skelGroup.children.filter((o) => o.userData.sel).forEach((o) => {
      this.skelGroup.remove(o);
      /** @type {THREE.Line} */ (o).geometry.dispose();
    });
    if (this.selectedBone >= 0) {
      const [h, t] = tree.bones[this.selectedBone];
      const g = new THREE.BufferGeometry().setFromPoints([P[h], P[t]]);
      const l = new THREE.Line(g, this.boneSelMat); l.userData.sel = true; l.renderOrder = 12;
      this.skelGroup.add(l);
    }
  }

  /** Colour the mesh by the selected bone's weight when `heatmap` is on. */
  updateHeatmap() {
    if (!this.mesh) return;
    const material = this.material;
    const on = this.heatmap && this.selectedBone >= 0 && !!this.state?.skin;
    const geo = this.mesh.geometry;
    if (on) {
      const si = geo.attributes.skinIndex.array, sw = geo.attributes.skinWeight.array;
      const n = si.length / 4, col = new Float32Array(3 * n), c = new THREE.Color();
      for (let i = 0; i < n; i++) {
        let w = 0;
        for (let k = 0; k < 4; k++) if (si[4 * i + k] === this.selectedBone) w += sw[4 * i + k];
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
    if (material.userData.colored !== on) { // a shader variant change: recompile only then
      material.userData.colored = on;
      material.needsUpdate = true;
    }
    this.view.requestRender();
  }

  /**
   * The joint nearest to a canvas pixel, within `maxDist` pixels (-1 for none).
   * @param {number[]} px
   */
  nearestJoint(px, maxDist = 14) {
    let best = -1, bd = maxDist;
    this.posedJoints().forEach((p, j) => {
      const [x, y] = this.view.worldToPixel(p);
      const d = Math.hypot(x - px[0], y - px[1]);
      if (d < bd) { bd = d; best = j; }
    });
    return best;
  }

  /**
   * The bone nearest to a canvas pixel on screen, within `maxDist` pixels (-1 for none).
   * @param {number[]} px
   */
  nearestBone(px, maxDist = 10) {
    const P = this.posedJoints().map((p) => this.view.worldToPixel(p));
    let best = -1, bd = maxDist;
    (this.tree?.bones ?? []).forEach(([h, t], b) => {
      const [ax, ay] = P[h], [bx, by] = P[t];
      const dx = bx - ax, dy = by - ay;
      const s = Math.max(0, Math.min(1, ((px[0] - ax) * dx + (px[1] - ay) * dy) / Math.max(dx * dx + dy * dy, 1e-9)));
      const d = Math.hypot(ax + s * dx - px[0], ay + s * dy - px[1]);
      if (d < bd) { bd = d; best = b; }
    });
    return best;
  }

  /**
   * The part under a canvas pixel (-1 for none).
   * @param {number[]} px
   */
  pickPart(px) {
    if (!this.mesh) return -1;
    this.raycaster.setFromCamera(this.view.ndc(px), this.view.camera);
    const hit = this.raycaster.intersectObject(this.mesh, false)[0];
    if (!hit || !hit.face) return -1;
    return Math.round(this.partAttr[hit.face.a]);
  }

  /**
   * The model joint indices of a part.
   * @param {number} part
   * @returns {number[]}
   */
  partJoints(part) {
    const st = this.state, tree = this.tree;
    const p = st?.parts[part];
    if (p && p.joints) return p.joints;
    if (!tree || !st?.skin || !this.mesh) return [];
    // joints of bones that dominate the part's vertices
    const si = this.mesh.geometry.attributes.skinIndex.array;
    const bones = new Set();
    for (let i = 0; i < this.partAttr.length; i++) if (Math.round(this.partAttr[i]) === part) bones.add(si[4 * i]);
    /** @type {Set<number>} */
    const js = new Set();
    bones.forEach((b) => { js.add(tree.bones[b][0]); js.add(tree.bones[b][1]); });
    return [...js];
  }

  /**
   * The part a model joint belongs to (-1 for none).
   * @param {number} j
   */
  jointPart(j) {
    const parts = this.state?.parts ?? [];
    for (let i = 0; i < parts.length; i++) if ((parts[i].joints ?? this.partJoints(i)).includes(j)) return i;
    return -1;
  }

  /**
   * Tint a part as selected (-1: none).
   * @param {number} part
   */
  setSelectedPart(part) {
    this.selectedPart = part;
    this.dragUniforms.selPart.value = part;
    this.view.requestRender();
  }

  /**
   * The bounding box of the model as shown (posed), in world units; null when empty.
   * @returns {THREE.Box3 | null}
   */
  shownBox() {
    const mesh = this.mesh;
    if (!mesh) return null;
    const box = new THREE.Box3();
    const v = new THREE.Vector3(), pos = /** @type {THREE.BufferAttribute} */ (mesh.geometry.attributes.position);
    const skinned = mesh instanceof THREE.SkinnedMesh;
    const step = Math.max(1, Math.floor(pos.count / 4000)); // a sample is enough to frame
    for (let i = 0; i < pos.count; i += step) {
      v.fromBufferAttribute(pos, i);
      if (skinned) /** @type {THREE.SkinnedMesh} */ (mesh).applyBoneTransform(i, v);
      box.expandByPoint(v);
    }
    return box;
  }

  /**
   * Move a part on the GPU while it is dragged (-1: none).
   * @param {number} part
   * @param {THREE.Vector3} [offset]
   */
  setPartDrag(part, offset) {
    this.dragUniforms.dragPart.value = part;
    if (offset) this.dragUniforms.dragOffset.value.copy(offset);
    else this.dragUniforms.dragOffset.value.set(0, 0, 0);
  }

  /** Compile the shaders once (a tiny skinned mesh, a joint, a bone line), so the first part drawn does not wait. */
  warmShaders() {
    const { scene } = this.view;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array([0, 0, 0, 0.01, 0, 0, 0, 0.01, 0]), 3));
    g.setAttribute('normal', new THREE.BufferAttribute(new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]), 3));
    g.setAttribute('partId', new THREE.BufferAttribute(new Float32Array(3), 1));
    g.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(new Uint16Array(12), 4));
    g.setAttribute('skinWeight', new THREE.Float32BufferAttribute(new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]), 4));
    const m = new THREE.SkinnedMesh(g, this.material);
    const bone = new THREE.Bone();
    m.add(bone);
    m.bind(new THREE.Skeleton([bone]), new THREE.Matrix4());
    const j = new THREE.Mesh(this.jointGeo, this.jointMat);
    const lg = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(0.01, 0, 0)]);
    const l = new THREE.LineSegments(lg, this.boneMat);
    const tmp = [m, j, l];
    tmp.forEach((o) => scene.add(o));
    this.view.renderer.render(scene, this.view.camera);
    tmp.forEach((o) => scene.remove(o));
    g.dispose(); lg.dispose(); m.skeleton.dispose();
  }
}
