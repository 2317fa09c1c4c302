// @ts-check
// Edit: click a bone to select it (then collapse or split it from the toolbar); drag a joint to move it.

/** @returns {import('../app.js').Tool} */
export function editTool() {
  /** @type {{joint: number, moved: boolean} | null} */
  let drag = null;
  return {
    name: 'edit',
    key: 'e',
    hint: 'Edit: click a bone to select it (collapse / split), drag a joint to move it. Right-drag orbits.',
    down(app, px) {
      const rig = app.rig;
      const j = rig.nearestJoint(px);
      if (j >= 0) {
        drag = { joint: j, moved: false };
        rig.jointPreview = null;
      } else app.selectBone(rig.nearestBone(px));
    },
    move(app, e) {
      if (!drag) return;
      const rig = app.rig, px = app.pointerPx(e);
      const shown = rig.posedJoints()[drag.joint]; // the joint is dragged where it is shown (posed)
      rig.jointPreview = { joint: drag.joint, pos: app.scene.pixelToWorld(px[0], px[1], shown) };
      drag.moved = true;
      app.scene.requestRender();
    },
    cancel(app) {
      drag = null;
      app.rig.jointPreview = null;
      app.scene.requestRender();
    },
    async up(app) {
      if (!drag) return;
      const { joint, moved } = drag, rig = app.rig, pos = rig.jointPreview?.pos;
      drag = null;
      rig.jointPreview = null;
      if (moved && pos) { // the shown (posed) position back in the rest pose, where the library moves joints
        const rest = pos.clone().applyMatrix4(rig.jointSkin(joint).invert());
        await app.runOp({ op: 'move_joint', joint, position: [rest.x, rest.y, rest.z] }, 'Moving joint', performance.now());
      }
      app.scene.requestRender();
    },
  };
}
