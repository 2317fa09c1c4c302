// @ts-check
// Cut: drag a straight line across a part; release cuts along it (through the view direction).
import { roundPt } from '../app.js';

/** @returns {import('../app.js').Tool} */
export function cutTool() {
  return {
    name: 'cut',
    key: 'c',
    hint: 'Cut: drag a line across a part; only what it crosses is cut. Right-drag orbits, wheel zooms.',
    queues: true,
    down(app, px) {
      app.overlay.start(px, 'line');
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
      app.overlay.redraw(true);
      const a = pts[0], b = pts[pts.length - 1];
      if (Math.hypot(b[0] - a[0], b[1] - a[1]) > 4) {
        await app.runOp({ op: 'cut', stroke: [roundPt(a), roundPt(b)], view: app.scene.currentView() }, 'Cutting', t0, 2);
      }
    },
  };
}
