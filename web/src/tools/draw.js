// @ts-check
// Draw: press, drag a closed outline, release: the server inflates it into a rigged part.
import { roundPt } from '../app.js';

/** @returns {import('../app.js').Tool} */
export function drawTool() {
  return {
    name: 'draw',
    key: 'd',
    hint: 'Draw: drag to draw a closed outline; release to add a part. Right-drag (two fingers) orbits, wheel (pinch) zooms.',
    queues: true,
    down(app, px) {
      app.overlay.start(px, 'outline');
    },
    move(app, e) {
      if (app.overlay.points) app.overlay.extend(app.coalescedPx(e));
    },
    cancel(app) {
      app.overlay.cancel();
    },
    async up(app) {
      const pts = app.overlay.finish();
      if (!pts) return;
      const t0 = performance.now();
      try {
        if (pts.length >= 3) {
          await app.runOp({ op: 'add_part', stroke: pts.map(roundPt), view: app.scene.currentView() }, 'Adding part', t0,
            pts.length);
        }
      } finally { if (!app.overlay.points) app.overlay.redraw(true); } // the outline stays until the part is drawn (or refused)
    },
  };
}
