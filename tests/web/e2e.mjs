// End-to-end session in Debian's chromium, driven by playwright-core with real
// mouse events. Run by tests/web/test_browser.py:
//   RIGKIT_URL=http://127.0.0.1:PORT OUT_DIR=DIR PLAYWRIGHT_CORE=web/node_modules/playwright-core \
//   CHROMIUM=/usr/bin/chromium node tests/web/e2e.mjs
// Writes DIR/results.json (one entry per step, written after every step) and
// one screenshot per step, DIR/NN-step.png. Steps never stop the run: a failed
// step records its error and the next one goes on. The page must be the test
// build of the front end (`node web/scripts/build.mjs --test DIR`, which adds
// web/src/testing.js): the `window.rigkit` hooks read here are not shipped.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const URL_ = process.env.RIGKIT_URL;
const OUT = process.env.OUT_DIR;
const { chromium } = await import(pathToFileURL(path.join(process.env.PLAYWRIGHT_CORE, 'index.mjs')).href);

const results = { steps: {}, order: [], console: [] };
const save = () => fs.writeFileSync(path.join(OUT, 'results.json'), JSON.stringify(results, null, 1));
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'rigkit-chromium-'));
const ctx = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM,
  headless: true,
  viewport: { width: 1280, height: 800 },
  acceptDownloads: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic', '--disable-extensions'],
});
const page = ctx.pages()[0] ?? await ctx.newPage();
page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') results.console.push(`${m.type()}: ${m.text()}`); });
page.on('pageerror', (e) => results.console.push(`pageerror: ${e.message}`));
results.dialogs = [];
page.on('dialog', (d) => { results.dialogs.push(d.message()); d.accept(); }); // Clear asks first

let shot = 0;
async function step(name, fn) {
  const rec = { ok: false };
  results.steps[name] = rec;
  results.order.push(name);
  const t = Date.now();
  try {
    Object.assign(rec, await fn() ?? {});
    rec.ok = true;
  } catch (err) {
    rec.error = String(err && err.stack || err);
  }
  rec.seconds = (Date.now() - t) / 1000;
  try {
    shot += 1;
    const file = `${String(shot).padStart(2, '0')}-${name}.png`;
    await page.screenshot({ path: path.join(OUT, file) });
    rec.screenshot = file;
  } catch (err) { rec.screenshot_error = String(err); }
  save();
  return rec;
}

const H = (fn, ...a) => page.evaluate(fn, ...a);
// the model as the API reports it for this browser session (same cookie)
const apiModel = () => H(async () => {
  const r = await fetch('/api/model?posed=1');
  const st = await r.json();
  const dec = (s) => { const b = atob(s); const u = new Uint8Array(b.length); for (let i = 0; i < b.length; i++) u[i] = b.charCodeAt(i); return new Float32Array(u.buffer); };
  let moved = 0;
  if (st.mesh && st.posed_position) {
    const a = dec(st.mesh.position), p = dec(st.posed_position);
    for (let i = 0; i < a.length; i += 3) moved = Math.max(moved, Math.hypot(a[i] - p[i], a[i + 1] - p[i + 1], a[i + 2] - p[i + 2]));
  }
  return { session: r.headers.get('X-Rigkit-Session'), rev: st.rev, mesh: st.mesh && { n_vertices: st.mesh.n_vertices, n_faces: st.mesh.n_faces, closed: st.mesh.closed, manifold: st.mesh.manifold },
    bones: st.skeleton ? st.skeleton.bones.length : 0, joints: st.skeleton ? st.skeleton.joints.length : 0, parts: st.parts.length, posed_max_displacement: moved,
    can_undo: st.can_undo, can_redo: st.can_redo };
});
// wait for the page to finish one more operation; returns its timing (throws the page's error)
async function waitOp(before) {
  await page.waitForFunction((b) => !window.rigkit.busy && window.rigkit.ops === 0
    && (window.rigkit.timings.length > b.t || window.rigkit.errors.length > b.e), before, { timeout: 20000 });
  const r = await H(() => ({ t: window.rigkit.timings.at(-1), e: window.rigkit.errors.at(-1), nt: window.rigkit.timings.length, ne: window.rigkit.errors.length }));
  if (r.ne > before.e) throw new Error(`page reported: ${r.e}`);
  return r.t;
}
const mark = () => H(() => ({ t: window.rigkit.timings.length, e: window.rigkit.errors.length }));
const origin = () => H(() => window.rigkit.canvasOrigin());
const click = (sel) => page.click(sel);

async function drawStroke(pts) {
  const [ox, oy] = await origin();
  await page.mouse.move(ox + pts[0][0], oy + pts[0][1]);
  await page.mouse.down();
  // real input events, dispatched back to back: the browser coalesces the
  // moves between frames and the page reads them all (getCoalescedEvents),
  // as it does for a fast pen; awaiting each move would wait for a software-
  // composited frame per point
  await Promise.all(pts.slice(1).map((p) => page.mouse.move(ox + p[0], oy + p[1])));
  const got = await H(() => window.rigkit.strokeLength());
  await page.mouse.up();
  return got;
}
async function drag(from, to, steps = 12) {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(from[0] + (to[0] - from[0]) * i / steps, from[1] + (to[1] - from[1]) * i / steps);
}

// outlines in canvas pixels
const canvasSize = async () => H(() => window.rigkit.view().canvas);
function worm(cx, cy, n = 300) { // a long, slightly wavy body
  const pts = [];
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    const x = 210 * Math.cos(t);
    const y = 55 * Math.sin(t) * (1 - 0.25 * Math.cos(t)) + 18 * Math.sin(Math.PI * x / 210);
    pts.push([cx + x, cy + y]);
  }
  return pts;
}
function blob(cx, cy, rx, ry, n = 200) {
  return Array.from({ length: n }, (_, i) => { const t = (2 * Math.PI * i) / n; return [cx + rx * Math.cos(t), cy + ry * Math.sin(t)]; });
}

// ---------------------------------------------------------------- session
await step('open', async () => {
  await page.goto(URL_);
  await page.waitForFunction(() => window.rigkit && window.rigkit.ready, null, { timeout: 30000 });
  const webgl = await H(() => { const g = document.createElement('canvas').getContext('webgl2'); return g ? g.getParameter(g.RENDERER) : null; });
  return { webgl, model: await apiModel(), title: await page.title() };
});

let W = 0, Hh = 0;
await step('draw', async () => {
  [W, Hh] = await canvasSize();
  await click('button[data-mode=draw]');
  const before = await mark();
  await drawStroke(worm(W * 0.42, Hh * 0.55, 300));
  const timing = await waitOp(before);
  return { timing, model: await apiModel() };
});

await step('draw_repeat', async () => { // two more 300-point strokes for the timing: undone afterwards
  const times = [];
  for (let k = 0; k < 2; k++) {
    const before = await mark();
    await drawStroke(worm(W * 0.42, Hh * 0.55, 300).map(([x, y]) => [x, y - 5 * (k + 1)]));
    times.push((await waitOp(before)).total_ms);
    const b2 = await mark();
    await click('#undo');
    await waitOp(b2);
  }
  return { times, model: await apiModel() };
});

function leafTip(sk) { // the tip joint farthest (in bones) from the root
  const depth = sk.parents.map(() => 0);
  sk.parents.forEach((p, b) => { let d = 0, q = p; while (q >= 0) { d++; q = sk.parents[q]; } depth[b] = d; });
  let best = 0;
  depth.forEach((d, b) => { if (d > depth[best] || (d === depth[best] && b > best)) best = b; });
  return { bone: best, joint: sk.bones[best][1], head: sk.bones[best][0] };
}

await step('second_part', async () => {
  await click('button[data-mode=draw]');
  const before = await mark();
  await drawStroke(blob(W * 0.42 + 330, Hh * 0.55 - 120, 38, 80, 200));
  const timing = await waitOp(before);
  return { timing, model: await apiModel() };
});

await step('merge', async () => {
  await click('button[data-mode=merge]');
  const st = await H(() => window.rigkit.state);
  if (st.parts.length < 2) throw new Error(`need 2 parts, have ${st.parts.length}`);
  const pj = await H(() => [window.rigkit.partJoints(0), window.rigkit.partJoints(1)]);
  // part 1's joint nearest part 0's joints, and that joint of part 0 (on screen)
  const pos = async (j) => H((k) => window.rigkit.jointPage(k), j);
  let best = null;
  for (const a of pj[1]) for (const b of pj[0]) {
    const pa = await pos(a), pb = await pos(b);
    const d = Math.hypot(pa[0] - pb[0], pa[1] - pb[1]);
    if (!best || d < best.d) best = { from: a, to: b, pa, pb, d };
  }
  const start = await H(() => window.rigkit.partPage(1));
  if (!start) throw new Error('no visible point on part 1');
  const end = [start[0] + best.pb[0] - best.pa[0], start[1] + best.pb[1] - best.pa[1]];
  const before = await mark();
  await drag(start, end, 15);
  const preview = await H(() => window.rigkit.snapPreview());
  shot += 1;
  await page.screenshot({ path: path.join(OUT, `${String(shot).padStart(2, '0')}-merge_preview.png`) });
  await page.mouse.up();
  const timing = await waitOp(before);
  return { preview, timing, model: await apiModel() };
});

await step('pose', async () => {
  await click('button[data-mode=pose]');
  const sk = await H(() => window.rigkit.state.skeleton);
  const { bone, joint, head } = leafTip(sk);
  const restPos = await H(() => window.rigkit.skinnedPositions());
  const jp = await H((j) => window.rigkit.jointPage(j), joint);
  const hp = await H((j) => window.rigkit.jointPage(j), head);
  // drag the tip a quarter turn around its head, on screen
  const dx = jp[0] - hp[0], dy = jp[1] - hp[1], c = Math.cos(Math.PI / 3), s = Math.sin(Math.PI / 3);
  const before = await mark();
  await drag(jp, [hp[0] + c * dx + s * dy, hp[1] - s * dx + c * dy], 15); // 60 degrees, counter-clockwise on screen
  await page.mouse.up();
  const timing = await waitOp(before);
  const posed = await H(() => window.rigkit.skinnedPositions());
  let gpuMoved = 0;
  for (let i = 0; i < posed.length; i += 3) gpuMoved = Math.max(gpuMoved, Math.hypot(posed[i] - restPos[i], posed[i + 1] - restPos[i + 1], posed[i + 2] - restPos[i + 2]));
  const quats = await H(() => window.rigkit.state.pose);
  return { bone, joint, timing, browser_max_displacement: gpuMoved, pose: quats, model: await apiModel() };
});

await step('weights', async () => {
  await H(() => window.rigkit.selectBone(window.rigkit.state.skeleton.bones.length - 1));
  await page.check('#weights');
  await page.waitForTimeout(100);
  return { colored: await H(() => !!document.querySelector('#weights').checked) };
});

await step('cut', async () => {
  await page.uncheck('#weights');
  const modelBefore = await apiModel();
  await click('button[data-mode=cut]');
  const before = await mark();
  const [ox, oy] = await origin();
  const x = W * 0.42 - 150;
  await drag([ox + x, oy + Hh * 0.55 - 130], [ox + x + 10, oy + Hh * 0.55 + 130], 20);
  await page.mouse.up();
  const timing = await waitOp(before);
  const ink = await H(() => { const c = document.getElementById('overlay'); const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; let n = 0; for (let i = 3; i < d.length; i += 4) if (d[i]) n++; return n; });
  return { timing, before: modelBefore, model: await apiModel(), overlay_ink: ink };
});

await step('edit', async () => {
  await click('button[data-mode=edit]');
  const bonesBefore = (await apiModel()).bones;
  // select the longest bone on screen by clicking its middle
  const sk = await H(() => window.rigkit.state.skeleton);
  let best = null;
  for (let b = 0; b < sk.bones.length; b++) {
    const a = await H((j) => window.rigkit.jointPage(j), sk.bones[b][0]);
    const c = await H((j) => window.rigkit.jointPage(j), sk.bones[b][1]);
    const L = Math.hypot(a[0] - c[0], a[1] - c[1]);
    if (!best || L > best.L) best = { b, L, mid: [(a[0] + c[0]) / 2, (a[1] + c[1]) / 2] };
  }
  await page.mouse.click(best.mid[0], best.mid[1]);
  const selected = await H(() => window.rigkit.selectedBone());
  let before = await mark();
  await click('#split');
  await waitOp(before);
  const afterSplit = (await apiModel()).bones;
  // collapse the bone now under the same spot
  await page.mouse.click(best.mid[0] + 0.2 * (best.L / 2), best.mid[1]);
  const selected2 = await H(() => window.rigkit.selectedBone());
  before = await mark();
  await click('#collapse');
  await waitOp(before);
  const afterCollapse = (await apiModel()).bones;
  // move a leaf joint a little
  const sk2 = await H(() => window.rigkit.state.skeleton);
  const { joint } = leafTip(sk2);
  const jp = await H((j) => window.rigkit.jointPage(j), joint);
  const c0 = sk2.joints[joint];
  before = await mark();
  await drag(jp, [jp[0] + 12, jp[1] - 8], 6);
  await page.mouse.up();
  await waitOp(before);
  const c1 = (await H(() => window.rigkit.state.skeleton)).joints[joint];
  return { longest_bone: best.b, selected, selected2, bonesBefore, afterSplit, afterCollapse, joint, moved_from: c0, moved_to: c1 };
});

await step('undo_redo', async () => {
  const m0 = await apiModel();
  let before = await mark();
  await click('#undo');
  await waitOp(before);
  const m1 = await apiModel();
  before = await mark();
  await click('#redo');
  await waitOp(before);
  const m2 = await apiModel();
  return { before: m0, undone: m1, redone: m2 };
});

await step('export', async () => {
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), click('#export')]);
  const file = path.join(OUT, 'model.glb');
  await dl.saveAs(file);
  return { file, bytes: fs.statSync(file).size };
});

await step('save_load', async () => {
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), click('#save')]);
  const file = path.join(OUT, 'session.json');
  await dl.saveAs(file);
  const m0 = await apiModel();
  const before = await mark();
  await click('#clear');
  await waitOp(before);
  const cleared = await apiModel();
  const beforeUndo = await mark();
  await click('#undo'); // Clear is undoable
  await waitOp(beforeUndo);
  const unclear = await apiModel();
  const beforeClear = await mark();
  await click('#clear');
  await waitOp(beforeClear);
  await page.setInputFiles('#load', file);
  await page.waitForFunction(() => /loaded|failed/.test(document.getElementById('status').textContent), null, { timeout: 30000 });
  const status = await H(() => document.getElementById('status').textContent);
  if (!status.startsWith('loaded')) throw new Error(status);
  return { file, saved: m0, cleared, unclear, dialogs: results.dialogs.slice(), loaded: await apiModel() };
});

await step('import', async () => {
  await page.setInputFiles('#import', path.join(OUT, 'model.glb'));
  await page.waitForFunction(() => /imported|failed/.test(document.getElementById('status').textContent), null, { timeout: 30000 });
  const status = await H(() => document.getElementById('status').textContent);
  if (!status.startsWith('imported')) throw new Error(status);
  return { model: await apiModel() };
});

await step('view', async () => { // orbit with real mouse events, then show the posed model from an angle
  await click('button[data-mode=view]');
  const [ox, oy] = await origin();
  await drag([ox + W / 2, oy + Hh / 2], [ox + W / 2 + 120, oy + Hh / 2 - 60], 10);
  await page.mouse.up();
  await page.mouse.wheel(0, -200);
  await page.waitForTimeout(150);
  return { view: await H(() => window.rigkit.view()) };
});

results.timings = await H(() => window.rigkit.timings).catch(() => []);

await step('restore', async () => { // the server forgets this browser (expiry, restart): the autosave brings the work back
  const m0 = await apiModel();
  await page.waitForFunction(() => {
    const t = localStorage.getItem('rigkit-autosave');
    return t && JSON.parse(t).operations.length > 0;
  }, null, { timeout: 30000 });
  await ctx.clearCookies();
  await page.reload();
  await page.waitForFunction(() => /restored|ready|failed|could not/.test(document.getElementById('status').textContent), null, { timeout: 60000 });
  const status = await H(() => document.getElementById('status').textContent);
  if (!status.includes('restored')) throw new Error(status);
  return { status, before: m0, after: await apiModel() };
});

await step('expired_op', async () => { // an operation sent for a session the server freed: 409, restored, said so
  const m0 = await apiModel();
  await page.waitForTimeout(600); // the autosave after the restore
  await ctx.addCookies([{ name: 'rigkit_session', value: 'freed-long-ago', url: URL_ }]);
  await click('#undo');
  await page.waitForFunction(() => /expired/.test(document.getElementById('status').textContent), null, { timeout: 60000 });
  await page.waitForFunction(() => !document.body.classList.contains('busy'), null, { timeout: 60000 });
  const status = await H(() => document.getElementById('status').textContent);
  return { status, before: m0, after: await apiModel() };
});
save();
await ctx.close();
fs.rmSync(profile, { recursive: true, force: true });
