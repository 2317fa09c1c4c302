// @ts-check
// Pose: drag a joint; the bone ending there turns to follow the pointer (live, on the GPU), release sends the pose.
import * as THREE from 'three';

/** @returns {import('../app.js').Tool} */
export function poseTool() {
  /** @type {{bone: number} | null} */
  let drag = null;
  return {
    name: 'pose',
    key: 'p',
    hint: 'Pose: drag a joint to rotate its bone. Right-drag orbits, wheel zooms.',
    down(app, px) {
      const rig = app.rig;
      const j = rig.nearestJoint(px);
      const b = rig.tree ? rig.tree.bones.findIndex((be) => be[1] === j) : -1;
      if (b >= 0) drag = { bone: b };
    },
    move(app, e) {
      if (!drag) return;
      const rig = app.rig, tree = rig.tree, quats = rig.quats, mesh = rig.mesh;
      if (!tree || !quats || !mesh) return;
      const px = app.pointerPx(e);
      const b = drag.bone;
      const [h, t] = tree.bones[b];
      const P = rig.posedJoints();
      const head = P[h], tip = P[t];
      const m = app.scene.pixelToWorld(px[0], px[1], tip);
      const u = tip.clone().sub(head), v = m.clone().sub(head);
      if (u.lengthSq() < 1e-12 || v.lengthSq() < 1e-12) return;
      const delta = new THREE.Quaternion().setFromUnitVectors(u.normalize(), v.normalize());
      const bone = rig.bones[b];
      const world = bone.getWorldQuaternion(new THREE.Quaternion());
      const parentWorld = /** @type {THREE.Object3D} */ (bone.parent).getWorldQuaternion(new THREE.Quaternion());
      const local = parentWorld.invert().multiply(delta).multiply(world).normalize();
      bone.quaternion.copy(local);
      quats[b] = [local.x, local.y, local.z, local.w];
      mesh.updateMatrixWorld(true);
      app.scene.requestRender();
    },
    cancel(app) {
      if (!drag) return;
      drag = null;
      const st = app.rig.state; // back to the server's pose
      if (st?.pose && app.rig.quats && st.pose.length === app.rig.quats.length) {
        app.rig.quats = st.pose.map((q) => q.slice());
        app.rig.applyPose();
      }
    },
    async up(app) {
      if (!drag) return;
      drag = null;
      await app.runOp({ op: 'pose', rotations: app.rig.quats }, 'Posing', performance.now(), 0, { keepView: true });
    },
  };
}
