// @ts-check
// Merge: drag a part onto another; it snaps to the other parts' joint nearest to one of its joints (the green
// ring), and release joins the two there.
import * as THREE from 'three';

/**
 * @typedef {{part: number, start: THREE.Vector3, offset: THREE.Vector3, joints: number[],
 *   snap: {joint: number, from: number, target: number} | null, snapOffset: THREE.Vector3}} MergeDrag
 */

/** @returns {import('../app.js').Tool & {preview(): null | {part: number, visible: boolean, joint: number | null, target: number | null}}} */
export function mergeTool() {
  /** @type {MergeDrag | null} */
  let drag = null;
  return {
    name: 'merge',
    key: 'm',
    hint: 'Merge: drag a part onto another; release over the green snap marker. Right-drag orbits.',
    down(app, px) {
      const rig = app.rig;
      const part = rig.pickPart(px);
      if (part >= 0 && (rig.state?.parts.length ?? 0) > 1) {
        drag = { part, start: app.scene.pixelToWorld(px[0], px[1]), offset: new THREE.Vector3(), joints: rig.partJoints(part),
          snap: null, snapOffset: new THREE.Vector3() };
        rig.partPreview = { joints: drag.joints, offset: drag.offset };
        rig.setPartDrag(part);
      }
    },
    move(app, e) {
      const dm = drag;
      if (!dm) return;
      const rig = app.rig, px = app.pointerPx(e);
      dm.offset.copy(app.scene.pixelToWorld(px[0], px[1], dm.start).sub(dm.start));
      rig.setPartDrag(dm.part, dm.offset);
      // snap preview: the other parts' joint nearest to any moved joint of this part
      const P = rig.posedJoints(); // includes the offset for the dragged part's joints
      const mine = new Set(dm.joints);
      /** @type {{joint: number, from: number} | null} */
      let best = null;
      let bd = 0.15 * rig.diag;
      for (const j of dm.joints) {
        for (let k = 0; k < P.length; k++) {
          if (mine.has(k)) continue;
          const d = P[j].distanceTo(P[k]);
          if (d < bd) { bd = d; best = { joint: k, from: j }; }
        }
      }
      if (best) {
        const target = rig.jointPart(best.joint);
        dm.snap = target >= 0 && target !== dm.part ? { ...best, target } : null;
      } else dm.snap = null;
      const marker = rig.snapMarker;
      if (dm.snap) {
        // snapped offset: the dragged joint lands exactly on the target joint
        dm.snapOffset = rig.C[dm.snap.joint].clone().sub(rig.C[dm.snap.from]);
        marker.position.copy(P[dm.snap.joint]);
        marker.quaternion.copy(app.scene.camera.quaternion);
        marker.visible = true;
      } else marker.visible = false;
      app.scene.requestRender();
    },
    async up(app) {
      const dm = drag;
      if (!dm) return;
      drag = null;
      const rig = app.rig;
      rig.partPreview = null;
      rig.setPartDrag(-1);
      rig.snapMarker.visible = false;
      app.scene.requestRender();
      if (dm.snap) {
        const o = dm.snapOffset;
        const req = { op: 'merge', part: dm.part, target: dm.snap.target, offset: [o.x, o.y, o.z],
          snap: { joint: dm.snap.from, target_joint: dm.snap.joint }, view: app.scene.currentView() };
        await app.runOp(req, 'Merging', performance.now());
      } else app.ui.setStatus('merge: release the part over another part (no snap target)', true);
    },
    preview() {
      if (!drag) return null;
      return { part: drag.part, visible: drag.snap !== null, joint: drag.snap?.joint ?? null, target: drag.snap?.target ?? null };
    },
  };
}
