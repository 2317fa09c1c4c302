// @ts-check
// rigkit studio: the browser side of `rigkit serve`.
//
// The server owns the model (one per browser session) and answers every
// operation with the new state (docs/web-api.md). This page draws it with
// three.js (scene.js, rig_view.js), strokes on a 2-D overlay (overlay.js),
// and gives the pointer to the active tool (tools/*.js): each tool has
// down / move / up / cancel handlers, and this module only dispatches to them.
import { App } from './app.js';
import { cutTool } from './tools/cut.js';
import { drawTool } from './tools/draw.js';
import { editTool } from './tools/edit.js';
import { mergeTool } from './tools/merge.js';
import { poseTool } from './tools/pose.js';
import { selectTool } from './tools/select.js';
import { viewTool } from './tools/view.js';
import { $, button } from './ui.js';

export const app = new App();
for (const tool of [drawTool(), cutTool(), mergeTool(), poseTool(), selectTool(), editTool(), viewTool()]) app.addTool(tool);

// ----------------------------------------------------------- the pointer
// A gesture (press, drags, release of one pointer) belongs to the tool it started in. Touch: one finger (or a
// pen) is the tool's; a second finger cancels the gesture under way (it never submits) and the two orbit and
// pinch-zoom (OrbitControls); no new gesture starts until every finger is up.
/** @type {{tool: import('./app.js').Tool, id: number, at: number[], moved: number} | null} */
let gesture = null;
/** @type {Set<number>} touch points down on the canvas */
const touches = new Set();
let multiTouch = false;
const canvas = app.scene.canvas;

/** @param {string} why */
function cancelGesture(why) {
  if (!gesture) return;
  const g = gesture;
  gesture = null;
  g.tool.cancel(app);
  if (why) app.ui.setStatus(why);
}

canvas.addEventListener('pointerdown', (e) => {
  if (e.pointerType === 'touch') {
    touches.add(e.pointerId);
    if (touches.size > 1) { multiTouch = true; cancelGesture('two fingers: orbit and zoom (the stroke was dropped)'); return; }
  }
  const tool = app.tool;
  if (e.button !== 0 || !tool || tool.leftOrbits || gesture || multiTouch || app.ui.asking) return;
  if (app.inFlight && !tool.queues) { // a pose or a drag needs the model as it will be: wait for the answer
    app.ui.setStatus(`wait a moment: ${app.ui.busyLabel || 'an operation'} is still running`, true);
    return;
  }
  app.stop();
  canvas.setPointerCapture(e.pointerId);
  const at = app.pointerPx(e);
  gesture = { tool, id: e.pointerId, at, moved: 0 };
  tool.down(app, at);
});
canvas.addEventListener('pointermove', (e) => {
  if (!gesture || e.pointerId !== gesture.id) return;
  const p = app.pointerPx(e);
  gesture.moved = Math.max(gesture.moved, Math.hypot(p[0] - gesture.at[0], p[1] - gesture.at[1]));
  gesture.tool.move(app, e);
});
/** @param {PointerEvent} e */
async function release(e) {
  if (e.pointerType === 'touch') {
    touches.delete(e.pointerId);
    if (!touches.size) multiTouch = false;
  }
  if (!gesture || e.pointerId !== gesture.id) return;
  const g = gesture;
  gesture = null;
  if (e.type === 'pointercancel') { g.tool.cancel(app); return; }
  // with Weights on, a click (no drag) near a bone picks it for the heat map, in any mode
  if (g.moved < 5 && app.ui.weightsShown) {
    const b = app.rig.nearestBone(g.at);
    if (b >= 0) { g.tool.cancel(app); app.selectBone(b); return; }
  }
  await g.tool.up(app);
}
canvas.addEventListener('pointerup', release);
canvas.addEventListener('pointercancel', release);

// ------------------------------------------------------------- toolbar
document.querySelectorAll('#modes button').forEach((b) => {
  b.addEventListener('click', () => app.setTool(/** @type {HTMLElement} */ (b).dataset.mode ?? ''));
});
button('undo').addEventListener('click', () => app.simpleOp('undo'));
button('redo').addEventListener('click', () => app.simpleOp('redo'));
button('clear').addEventListener('click', () => app.newModel());
button('frame').addEventListener('click', () => app.frame());
button('delete-part').addEventListener('click', () => app.deletePart());
button('duplicate-part').addEventListener('click', () => app.duplicatePart());
button('mirror-part').addEventListener('click', () => app.mirrorPart());
button('collapse').addEventListener('click', () => app.collapseSelected());
button('split').addEventListener('click', () => app.splitSelected());
button('reset-pose').addEventListener('click', () => app.resetPose());
button('export').addEventListener('click', () => app.exportGlb());
button('export-posed').addEventListener('click', () => app.exportGlb({ posed: true }));
button('export-obj').addEventListener('click', () => app.exportObj());
button('save').addEventListener('click', () => app.saveSession());
button('help-button').addEventListener('click', () => app.ui.toggleHelp());
button('help-close').addEventListener('click', () => app.ui.toggleHelp(false));
button('menu').addEventListener('click', () => {
  const open = document.body.classList.toggle('menu-open');
  button('menu').setAttribute('aria-expanded', String(open));
});
button('key').addEventListener('click', () => app.keyPose());
button('unkey').addEventListener('click', () => app.unkeyHere());
button('play').addEventListener('click', () => app.togglePlay());
const slider = /** @type {HTMLInputElement} */ ($('time'));
slider.addEventListener('input', () => { app.stop(); app.scrub(Number(slider.value)); });
const weights = /** @type {HTMLInputElement} */ ($('weights'));
weights.addEventListener('change', () => app.showWeights(weights.checked));
const load = /** @type {HTMLInputElement} */ ($('load'));
load.addEventListener('change', () => {
  const f = load.files?.[0];
  load.value = '';
  if (f) app.loadSession(f);
});
const imp = /** @type {HTMLInputElement} */ ($('import'));
imp.addEventListener('change', () => {
  const files = [...(imp.files ?? [])];
  imp.value = '';
  app.importFiles(files);
});

// ---------------------------------------------------------------- keys
/** @param {string} id */
const press = (id) => { const b = button(id); if (!b.disabled) b.click(); };
window.addEventListener('keydown', (e) => {
  const target = /** @type {HTMLElement} */ (e.target);
  if (target.tagName === 'INPUT' && /** @type {HTMLInputElement} */ (target).type !== 'range') return;
  if (e.key === 'Escape') {
    if (app.ui.asking) app.ui.closeDialog(false);
    else if (gesture) cancelGesture('stroke cancelled');
    else app.ui.toggleHelp(false);
    return;
  }
  if (app.ui.asking) {
    if (e.key === 'Enter') { e.preventDefault(); app.ui.closeDialog(true); }
    return;
  }
  const key = e.key.toLowerCase();
  if ((e.ctrlKey || e.metaKey) && (key === 'z' || key === 'y')) {
    e.preventDefault();
    press(key === 'y' || e.shiftKey ? 'redo' : 'undo');
    return;
  }
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  if (e.key === '?') { app.ui.toggleHelp(); return; }
  if (e.key === 'Delete' || e.key === 'Backspace') { e.preventDefault(); press('delete-part'); return; }
  if (key === 'f') { press('frame'); return; }
  if (key === 'k') { press('key'); return; }
  if (e.key === ' ' && target.tagName !== 'BUTTON') { e.preventDefault(); press('play'); return; }
  for (const tool of app.tools.values()) if (tool.key === key) app.setTool(tool.name);
});
window.addEventListener('resize', () => app.resize());
new ResizeObserver(() => app.resize()).observe($('stage')); // the menu opening or the timeline wrapping

app.setTool('draw');
app.start();
