// @ts-check
// rigkit studio: the browser side of `rigkit serve`.
//
// The server owns the model (one per browser session) and answers every
// operation with the new state (docs/web-api.md). This page draws it with
// three.js (scene.js, rig_view.js), strokes on a 2-D overlay (overlay.js),
// and gives the pointer to the active tool (tools/*.js): each tool has
// down / move / up handlers, and this module only dispatches to them.
import { App } from './app.js';
import { cutTool } from './tools/cut.js';
import { drawTool } from './tools/draw.js';
import { editTool } from './tools/edit.js';
import { mergeTool } from './tools/merge.js';
import { poseTool } from './tools/pose.js';
import { viewTool } from './tools/view.js';
import { $, button } from './ui.js';

export const app = new App();
for (const tool of [drawTool(), cutTool(), mergeTool(), poseTool(), editTool(), viewTool()]) app.addTool(tool);

// ----------------------------------------------------------- the pointer
// A gesture (press, drags, release) belongs to the tool it started in.
/** @type {import('./app.js').Tool | null} */
let gesture = null;
const canvas = app.scene.canvas;
canvas.addEventListener('pointerdown', (e) => {
  const tool = app.tool;
  if (e.button !== 0 || !tool || tool.leftOrbits || app.ui.busy) return;
  canvas.setPointerCapture(e.pointerId);
  gesture = tool;
  tool.down(app, app.pointerPx(e));
});
canvas.addEventListener('pointermove', (e) => gesture?.move(app, e));
canvas.addEventListener('pointerup', async (e) => {
  if (e.button !== 0 || !gesture) return;
  const tool = gesture;
  gesture = null;
  await tool.up(app);
});

// ------------------------------------------------------------- toolbar
document.querySelectorAll('#modes button').forEach((b) => {
  b.addEventListener('click', () => app.setTool(/** @type {HTMLElement} */ (b).dataset.mode ?? ''));
});
button('undo').addEventListener('click', () => app.simpleOp('undo'));
button('redo').addEventListener('click', () => app.simpleOp('redo'));
button('clear').addEventListener('click', () => app.simpleOp('clear'));
button('collapse').addEventListener('click', () => app.collapseSelected());
button('split').addEventListener('click', () => app.splitSelected());
button('reset-pose').addEventListener('click', () => app.resetPose());
button('export').addEventListener('click', () => app.exportGlb());
button('save').addEventListener('click', () => app.saveSession());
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
window.addEventListener('keydown', (e) => {
  if (/** @type {HTMLElement} */ (e.target).tagName === 'INPUT') return;
  const key = e.key.toLowerCase();
  if ((e.ctrlKey || e.metaKey) && (key === 'z' || key === 'y')) {
    e.preventDefault();
    const b = button(key === 'z' ? 'undo' : 'redo');
    if (!b.disabled) b.click();
    return;
  }
  if (e.ctrlKey || e.metaKey) return;
  for (const tool of app.tools.values()) if (tool.key === key) app.setTool(tool.name);
});
window.addEventListener('resize', () => app.resize());

app.setTool('draw');
app.start();
