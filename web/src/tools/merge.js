// @ts-check
// Merge: drag a part onto another and drop it where it should attach. While dragging, the green ring shows where:
// the point of the other parts' skeleton nearest to one of the dragged part's joints (on a bone, or on a joint when
// one is within the session's snap radius, state.merge_snap). Release sends the drop (the offset and the view); the library attaches there,
// splitting the target bone at the drop point or snapping to the near joint.
import * as THREE from 'three';

/** screen pixels within which a dragged joint must come to another part's skeleton to attach there */
export const MERGE_REACH_PX = 140;

/**
 * @typedef {{part: number, start: THREE.Vector3, offset: THREE.Vector3, joints: number[],
 *   target: number, point: THREE.Vector3 | null, joint: number | null}} MergeDrag
 */

/**
 * The closest point of segment ab to p, as the fraction along it (2-D).
 * @param {number[]} p
 * @param {number[]} a
 * @param {number[]} b
 */
function along(p, a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  return Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / Math.max(dx * dx + dy * dy, 1e-9)));
}

/** @returns {import('../app.js').Tool & {preview(): null | {part: number, visible: boolean, joint: number | null, target: number | null}}} */
export function mergeTool() {
  /** @type {MergeDrag | null} */
  let drag = null;
  /** @param {import('../app.js').App} app */
  const reset = (app) => {
    drag = null;
    const rig = app.rig;
    rig.partPreview = null;
    rig.setPartDrag(-1);
    rig.snapMarker.visible = false;
    app.scene.requestRender();
  };
  return {
    name: 'merge',
    key: 'm',
    hint: 'Merge: drag a part onto another and drop it where it should attach (the green ring). Right-drag orbits.',
    down(app, px) {
      const rig = app.rig;
      const part = rig.pickPart(px);
      if (part >= 0 && (rig.state?.parts.length ?? 0) > 1) {
        drag = { part, start: app.scene.pixelToWorld(px[0], px[1]), offset: new THREE.Vector3(), joints: rig.partJoints(part),
          target: -1, point: null, joint: null };
        rig.partPreview = { joints: drag.joints, offset: drag.offset };
        rig.setPartDrag(part);
      } else if (part >= 0) app.ui.setStatus('merge: draw a second part first, then drag one onto the other', true);
    },
    move(app, e) {
      const dm = drag;
      if (!dm) return;
      const rig = app.rig, scene = app.scene, px = app.pointerPx(e), tree = rig.tree;
      dm.offset.copy(scene.pixelToWorld(px[0], px[1], dm.start).sub(dm.start));
      rig.setPartDrag(dm.part, dm.offset);
      // where it would attach: the other parts' bone (or joint) nearest on screen to one of the moved joints
      const P = rig.posedJoints(); // includes the offset for the dragged part's joints
      const S = P.map((p) => scene.worldToPixel(p));
      const mine = new Set(dm.joints);
      const snapPx = (rig.state?.merge_snap ?? 0) * scene.baseScale * scene.camera.zoom; // the session's snap radius, on screen (a drag needs a state)
      /** @type {{d: number, target: number, point: THREE.Vector3 | null, joint: number | null}} */
      let best = { d: MERGE_REACH_PX, target: -1, point: null, joint: null };
      for (const j of dm.joints) {
        (tree?.bones ?? []).forEach(([h, t]) => {
          if (mine.has(h) || mine.has(t)) return;
          const u = along(S[j], S[h], S[t]);
          const d = Math.hypot(S[h][0] + u * (S[t][0] - S[h][0]) - S[j][0], S[h][1] + u * (S[t][1] - S[h][1]) - S[j][1]);
          if (d >= best.d) return;
          const dh = Math.hypot(S[h][0] - S[j][0], S[h][1] - S[j][1]), dt = Math.hypot(S[t][0] - S[j][0], S[t][1] - S[j][1]);
          const near = Math.min(dh, dt) <= snapPx ? (dh <= dt ? h : t) : null;
          best = { d, target: rig.jointPart(h), joint: near, point: near !== null ? P[near].clone() : P[h].clone().lerp(P[t], u) };
        });
      }
      dm.target = best.target; dm.point = best.point; dm.joint = best.joint;
      const marker = rig.snapMarker;
      if (dm.point && dm.target >= 0 && dm.target !== dm.part) {
        marker.position.copy(dm.point);
        marker.quaternion.copy(scene.camera.quaternion);
        marker.visible = true;
      } else marker.visible = false;
      scene.requestRender();
    },
    cancel(app) {
      if (drag) reset(app);
    },
    async up(app) {
      const dm = drag;
      if (!dm) return;
      reset(app);
      if (dm.point && dm.target >= 0 && dm.target !== dm.part) {
        const o = dm.offset;
        const req = { op: 'merge', part: dm.part, target: dm.target, offset: [o.x, o.y, o.z], view: app.scene.currentView() };
        await app.runOp(req, 'Merging', performance.now());
      } else app.ui.setStatus('merge: drop the part on or near another part', true);
    },
    preview() {
      if (!drag) return null;
      return { part: drag.part, visible: drag.point !== null, joint: drag.joint, target: drag.target >= 0 ? drag.target : null };
    },
  };
}
