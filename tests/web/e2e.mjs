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
  // across the longest bone as shown (the model is shown posed, and a cut is drawn over what is shown)
  const skC = await H(() => window.rigkit.state.skeleton);
  let across = null;
  for (const [h, t] of skC.bones) {
    const a = await H((j) => window.rigkit.jointPage(j), h), c = await H((j) => window.rigkit.jointPage(j), t);
    const L = Math.hypot(c[0] - a[0], c[1] - a[1]);
    if (!across || L > across.L) across = { L, a, c };
  }
  const { a: ja, c: jc, L: jl } = across;
  const mid = [ja[0] + 0.3 * (jc[0] - ja[0]), ja[1] + 0.3 * (jc[1] - ja[1])], nx = -(jc[1] - ja[1]) / jl, ny = (jc[0] - ja[0]) / jl;
  await drag([mid[0] - 130 * nx, mid[1] - 130 * ny], [mid[0] + 130 * nx, mid[1] + 130 * ny], 20);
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
  // collapse one of the two halves: the bone (as shown now) whose middle is nearest the split point
  const skS = await H(() => window.rigkit.state.skeleton);
  let half = null;
  for (let b = 0; b < skS.bones.length; b++) {
    const a = await H((j) => window.rigkit.jointPage(j), skS.bones[b][0]);
    const c = await H((j) => window.rigkit.jointPage(j), skS.bones[b][1]);
    const mid = [(a[0] + c[0]) / 2, (a[1] + c[1]) / 2];
    const d = Math.hypot(mid[0] - best.mid[0], mid[1] - best.mid[1]);
    if (!half || d < half.d) half = { d, mid };
  }
  await page.mouse.click(half.mid[0], half.mid[1]);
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
  await page.waitForSelector('#dialog:not([hidden])', { timeout: 5000 }); // New asks first, in the page
  results.dialogs.push(await H(() => document.getElementById('dialog-text').textContent));
  await click('#dialog-ok');
  await waitOp(before);
  const cleared = await apiModel();
  const beforeUndo = await mark();
  await click('#undo'); // Clear is undoable
  await waitOp(beforeUndo);
  const unclear = await apiModel();
  const beforeClear = await mark();
  await click('#clear');
  await click('#dialog-ok');
  await waitOp(beforeClear);
  await page.setInputFiles('#load', file);
  await page.waitForFunction(() => /loaded|failed/.test(document.getElementById('status').textContent), null, { timeout: 30000 });
  const status = await H(() => document.getElementById('status').textContent);
  if (!status.startsWith('loaded')) throw new Error(status);
  return { file, saved: m0, cleared, unclear, dialogs: results.dialogs.slice(), loaded: await apiModel(),
    framing: await H(() => window.rigkit.framing()) };
});

await step('import', async () => {
  const [ox, oy] = await origin();
  for (let k = 0; k < 6; k++) await page.mouse.wheel(0, -400); // zoomed far in, over a corner: the model leaves the view
  await page.mouse.move(ox + 20, oy + 20);
  for (let k = 0; k < 4; k++) await page.mouse.wheel(0, -400);
  await page.waitForTimeout(100);
  const framingBefore = await H(() => window.rigkit.framing());
  await page.setInputFiles('#import', path.join(OUT, 'model.glb'));
  await page.waitForFunction(() => /imported|failed/.test(document.getElementById('status').textContent), null, { timeout: 30000 });
  const status = await H(() => document.getElementById('status').textContent);
  if (!status.startsWith('imported')) throw new Error(status);
  return { model: await apiModel(), framing_before: framingBefore, framing: await H(() => window.rigkit.framing()) };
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
  // not 'ready': the page says it before the restore begins (a race that failed under load)
  await page.waitForFunction(() => /restored|failed|could not/.test(document.getElementById('status').textContent), null, { timeout: 60000 });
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

// ------------------------------------------------------- as artists use it (issue 12)
const ops = () => H(() => window.rigkit.timings.length);
/** click a button that sends one operation; the model after it */
async function clickOp(selector) {
  const before = await mark();
  await click(selector);
  await waitOp(before);
  return apiModel();
}
const apiSession = () => H(async () => (await (await fetch('/api/session.json')).json()).operations.map((o) => o.op));
/** New through its dialog; `answer` clicks OK (true) or Cancel (false) */
async function newModel(answer) {
  const before = await mark();
  await click('#clear');
  await page.waitForSelector('#dialog:not([hidden])', { timeout: 5000 });
  await click(answer ? '#dialog-ok' : '#dialog-cancel');
  if (answer) await waitOp(before);
  else await page.waitForTimeout(150);
}
async function drawPart(pts) {
  await click('button[data-mode=draw]');
  const before = await mark();
  await drawStroke(pts);
  return waitOp(before);
}
const inside = (f, margin = 0) => f.model && f.model[0] >= f.canvas[0] - margin && f.model[1] >= f.canvas[1] - margin
  && f.model[2] <= f.canvas[2] + margin && f.model[3] <= f.canvas[3] + margin;

await step('new_confirm', async () => {
  const m0 = await apiModel();
  const n0 = await ops();
  await newModel(false);
  const cancelled = await apiModel();
  const afterCancel = await ops();
  await newModel(true);
  const cleared = await apiModel();
  const camera = await H(() => ({ zoom: window.rigkit.zoom, view: window.rigkit.view() }));
  const undone = await clickOp('#undo');
  await newModel(true);
  return { before: m0, cancelled, ops_after_cancel: afterCancel - n0, cleared, camera, undone, final: await apiModel() };
});

// the point of part `target`'s skeleton (as shown) under page x, nearest to page y: where a leg should attach
async function boneAt(target, x, y) {
  return H(([t, px, py]) => {
    const st = window.rigkit.state, bones = st.skeleton.bones, mine = new Set(st.parts[t].joints);
    let best = null;
    for (const [h, k] of bones) {
      if (!mine.has(h) || !mine.has(k)) continue;
      const a = window.rigkit.jointPage(h), c = window.rigkit.jointPage(k);
      for (let i = 0; i <= 200; i++) {
        const p = [a[0] + (c[0] - a[0]) * i / 200, a[1] + (c[1] - a[1]) * i / 200];
        const d = Math.abs(p[0] - px) + 0.01 * Math.abs(p[1] - py);
        if (!best || d < best.d) best = { d, p };
      }
    }
    return best && best.p;
  }, [target, x, y]);
}
// drag part `part` so that its joint nearest `toward` lands on `at` (page px); returns the joint's page position
async function dropPart(part, at) {
  const joints = await H((p) => window.rigkit.partJoints(p).map((j) => ({ j, p: window.rigkit.jointPage(j) })), part);
  let best = null;
  for (const q of joints) { const d = Math.hypot(q.p[0] - at[0], q.p[1] - at[1]); if (!best || d < best.d) best = { d, ...q }; }
  const start = await H((p) => window.rigkit.partPage(p), part);
  if (!start) throw new Error(`no visible point on part ${part}`);
  const end = [start[0] + at[0] - best.p[0], start[1] + at[1] - best.p[1]];
  const before = await mark();
  await drag(start, end, 12);
  const preview = await H(() => window.rigkit.snapPreview());
  await page.mouse.up();
  const timing = await waitOp(before);
  return { preview, timing };
}
// the page distance from `at` to the nearest joint of the (merged) skeleton
const nearestJointTo = (at) => H((p) => {
  const n = window.rigkit.state.skeleton.joints.length;
  let d = Infinity;
  for (let j = 0; j < n; j++) { const q = window.rigkit.jointPage(j); d = Math.min(d, Math.hypot(q[0] - p[0], q[1] - p[1])); }
  return d;
}, at);

await step('creature', async () => { // body, head, two legs, tail: drawn, each merged where it is dropped
  const cx = W * 0.45, cy = Hh * 0.42;
  const draws = [];
  draws.push(await drawPart(blob(cx, cy, 170, 48, 220))); // body
  draws.push(await drawPart(blob(cx + 250, cy - 70, 48, 42, 160))); // head, up and right
  draws.push(await drawPart(blob(cx - 70, cy + 150, 20, 62, 150))); // a leg under the body's middle-left
  draws.push(await drawPart(blob(cx + 80, cy + 150, 20, 62, 150))); // a leg under the body's middle-right
  draws.push(await drawPart(blob(cx - 260, cy - 40, 75, 14, 150))); // tail, left
  const [ox, oy] = await origin();
  await click('button[data-mode=merge]');
  const merges = [];
  // the head onto the body's right end, the legs under the middle, the tail onto the left end
  const targets = [[cx + 160, cy - 10], [cx - 70, cy + 10], [cx + 80, cy + 10], [cx - 160, cy]];
  for (const [tx, ty] of targets) {
    const at = await boneAt(0, ox + tx, oy + ty);
    const r = await dropPart(1, at);
    merges.push({ ...r, at, attached_px: await nearestJointTo(at), parts: (await apiModel()).parts });
  }
  return { draws, merges, model: await apiModel() };
});

// the bone whose tip is lowest on the page (a foot): {b, h, t, p: the tip's page position}
async function lowestTip() {
  const st = await H(() => window.rigkit.state);
  let foot = null;
  for (let b = 0; b < st.skeleton.bones.length; b++) {
    const [h, t] = st.skeleton.bones[b];
    const p = await H((j) => window.rigkit.jointPage(j), t);
    if (!foot || p[1] > foot.p[1]) foot = { b, h, t, p };
  }
  return foot;
}

await step('pose_kept', async () => { // pose a leg, then add another part: the pose stays, as shown
  await click('button[data-mode=pose]');
  const foot = await lowestTip();
  const hp = await H((j) => window.rigkit.jointPage(j), foot.h);
  const dx = foot.p[0] - hp[0], dy = foot.p[1] - hp[1], c = Math.cos(0.7), s = Math.sin(0.7);
  await H(() => window.rigkit.takeMoveToFrame());
  const before = await mark();
  await drag(foot.p, [hp[0] + c * dx - s * dy, hp[1] + s * dx + c * dy], 15);
  const moveToFrame = await H(() => window.rigkit.takeMoveToFrame());
  await page.mouse.up();
  const poseTiming = await waitOp(before);
  const posedBefore = await H(() => window.rigkit.skinnedPositions());
  const poseBefore = await H(() => window.rigkit.state.pose);
  const drawn = await drawPart(blob(W * 0.85, Hh * 0.2, 30, 30, 120)); // a new part, away from the creature
  const posedAfter = await H(() => window.rigkit.skinnedPositions());
  const poseAfter = await H(() => window.rigkit.state.pose);
  let moved = 0;
  for (let i = 0; i < posedBefore.length; i++) moved = Math.max(moved, Math.abs(posedAfter[i] - posedBefore[i]));
  let rotated = 0;
  for (const q of poseBefore) rotated = Math.max(rotated, Math.hypot(q[0], q[1], q[2]));
  return { bone: foot.b, pose_timing: poseTiming, move_to_frame_ms: moveToFrame, drawn, rotated, old_vertices: posedBefore.length / 3,
    old_vertices_moved: moved, pose_before: poseBefore, pose_after: poseAfter.slice(0, poseBefore.length) };
});

await step('cut_tail', async () => { // a short cut across the tail: the tail becomes its own part, then is deleted
  const m0 = await apiModel();
  await click('button[data-mode=cut]');
  const [ox, oy] = await origin();
  const x = W * 0.45 - 215, y = Hh * 0.42 - 40;
  const before = await mark();
  await drag([ox + x, oy + y - 40], [ox + x + 4, oy + y + 40], 10);
  await page.mouse.up();
  const timing = await waitOp(before);
  return { before: m0, timing, model: await apiModel() };
});

await step('select_ops', async () => { // select the last part; duplicate, mirror, delete (key and button); undo
  await click('button[data-mode=select]');
  const m0 = await apiModel();
  const last = m0.parts - 1;
  const at = await H((p) => window.rigkit.partPage(p), last);
  if (!at) throw new Error('no visible point on the last part');
  await page.mouse.click(at[0], at[1]);
  const selected = await H(() => window.rigkit.selectedPart());
  const duplicated = await clickOp('#duplicate-part');
  const mirrored = await clickOp('#mirror-part');
  const selectedAfterMirror = await H(() => window.rigkit.selectedPart());
  let b = await mark();
  await page.keyboard.press('Delete');
  await waitOp(b);
  const deleted = await apiModel();
  const undone = await clickOp('#undo');
  // the loose tail goes: select it and press the toolbar's Delete
  const at2 = await H((p) => window.rigkit.partPage(p), last);
  await page.mouse.click(at2[0], at2[1]);
  b = await mark();
  await click('#delete-part');
  await waitOp(b);
  return { before: m0, selected, duplicated, mirrored, selected_after_mirror: selectedAfterMirror, deleted, undone,
    tail_deleted: await apiModel(), log: await apiSession() };
});

await step('keyframes', async () => { // three keys, play: the shown pose changes over time; export the animation
  await click('button[data-mode=pose]');
  const foot = await lowestTip();
  const keyAt = async (time, angle) => {
    await page.fill('#time', String(time));
    if (angle) {
      const tp = await H((j) => window.rigkit.jointPage(j), foot.t), hp = await H((j) => window.rigkit.jointPage(j), foot.h);
      const dx = tp[0] - hp[0], dy = tp[1] - hp[1], c = Math.cos(angle), s = Math.sin(angle);
      const b0 = await mark();
      await drag(tp, [hp[0] + c * dx - s * dy, hp[1] + s * dx + c * dy], 8);
      await page.mouse.up();
      await waitOp(b0);
    }
    const b1 = await mark();
    await page.keyboard.press('k');
    await waitOp(b1);
  };
  await keyAt(0, 0);
  await keyAt(1, 0.8);
  await keyAt(2, -1.4);
  const keys = await H(() => window.rigkit.state.keys);
  // scrub to 0.5: the pose shown is between the first two keys
  await page.fill('#time', '0.5');
  await page.waitForTimeout(300);
  const scrubbed = await H(() => window.rigkit.shownPose());
  await page.fill('#time', '0');
  await click('#play');
  const samples = [];
  for (let k = 0; k < 4; k++) {
    await page.waitForTimeout(350);
    samples.push(await H(() => ({ time: window.rigkit.time, playing: window.rigkit.playing, pose: window.rigkit.shownPose(),
      first: window.rigkit.skinnedPositions().slice(0, 3 * 400) })));
  }
  await click('#play'); // pause
  const paused = await H(() => window.rigkit.playing);
  const files = {};
  for (const [id, name] of [['#export', 'animated.glb'], ['#export-posed', 'posed.glb'], ['#export-obj', 'posed.obj']]) {
    const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), click(id)]);
    files[id] = path.join(OUT, name);
    await dl.saveAs(files[id]);
  }
  return { bone: foot.b, keys, scrubbed, samples, paused, files, log: await apiSession() };
});

await step('touch', async () => { // one finger draws (no orbit); a pinch zooms and submits nothing; two fingers cancel
  await newModel(true);
  await click('button[data-mode=draw]');
  const cdp = await ctx.newCDPSession(page);
  const [ox, oy] = await origin();
  const touch = (type, pts) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: pts.map(([x, y], id) => ({ x: ox + x, y: oy + y, id })) });
  const view0 = await H(() => window.rigkit.view());
  const pts = blob(W * 0.5, Hh * 0.5, 140, 60, 60);
  let before = await mark();
  await touch('touchStart', [pts[0]]);
  for (const p of pts.slice(1)) await touch('touchMove', [p]);
  await touch('touchEnd', []);
  const drawn = await waitOp(before);
  const view1 = await H(() => window.rigkit.view());
  const afterDraw = await apiModel();
  // pinch: two fingers apart
  before = await mark();
  const c = [W * 0.5, Hh * 0.5];
  await touch('touchStart', [[c[0] - 40, c[1]], [c[0] + 40, c[1]]]);
  for (let k = 1; k <= 10; k++) await touch('touchMove', [[c[0] - 40 - 12 * k, c[1]], [c[0] + 40 + 12 * k, c[1]]]);
  await touch('touchEnd', []);
  await page.waitForTimeout(400);
  const afterPinch = { ops: (await mark()).t - before.t, errors: (await mark()).e - before.e, view: await H(() => window.rigkit.view()), model: await apiModel() };
  // a stroke begun with one finger, then a second finger lands: the stroke is dropped
  before = await mark();
  await touch('touchStart', [[200, 200]]);
  for (let k = 1; k <= 8; k++) await touch('touchMove', [[200 + 10 * k, 200 + 4 * k]]);
  const partial = await H(() => window.rigkit.strokeLength());
  await touch('touchStart', [[280, 232], [400, 300]]);
  for (let k = 1; k <= 5; k++) await touch('touchMove', [[280 + 5 * k, 232], [400 - 5 * k, 300]]);
  await touch('touchEnd', []);
  await page.waitForTimeout(400);
  const afterTwo = { ops: (await mark()).t - before.t, errors: (await mark()).e - before.e, partial, stroke: await H(() => window.rigkit.strokeLength()),
    model: await apiModel() };
  await cdp.detach();
  return { view0, view1, drawn, afterDraw, afterPinch, afterTwo };
});

await step('framing', async () => { // the F key frames the model after zooming away from it
  const [ox, oy] = await origin();
  await page.mouse.move(ox + 10, oy + 10);
  for (let k = 0; k < 8; k++) await page.mouse.wheel(0, -400);
  await page.waitForTimeout(100);
  const away = await H(() => window.rigkit.framing());
  await page.keyboard.press('f');
  await page.waitForTimeout(100);
  return { away, framed: await H(() => window.rigkit.framing()) };
});

await step('keys_and_errors', async () => { // Escape cancels a stroke; Ctrl+Shift+Z redoes; an error is shown in the page
  await click('button[data-mode=draw]');
  const [ox, oy] = await origin();
  let before = await mark();
  await page.mouse.move(ox + 100, oy + 100);
  await page.mouse.down();
  for (let k = 1; k < 20; k++) await page.mouse.move(ox + 100 + 8 * k, oy + 100 + 3 * Math.sin(k));
  await page.keyboard.press('Escape');
  await page.mouse.up();
  await page.waitForTimeout(200);
  const escaped = { ops: (await mark()).t - before.t, stroke: await H(() => window.rigkit.strokeLength()) };
  const m0 = await apiModel();
  before = await mark();
  await page.keyboard.press('Control+z');
  await waitOp(before);
  const undone = await apiModel();
  before = await mark();
  await page.keyboard.press('Control+Shift+Z');
  await waitOp(before);
  const redone = await apiModel();
  // a cut that misses the model: refused, and said so over the view
  await click('button[data-mode=cut]');
  before = await mark();
  await drag([ox + 8, oy + Hh - 60], [ox + 12, oy + Hh - 10], 5);
  await page.mouse.up();
  await page.waitForFunction((b) => window.rigkit.errors.length > b.e || window.rigkit.timings.length > b.t, before, { timeout: 20000 });
  await click('button[data-mode=draw]');
  const toast = await H(() => ({ shown: !document.getElementById('toast').hidden, text: document.getElementById('toast-text').textContent }));
  // help: the ? key opens it, Escape closes it
  await page.keyboard.press('?');
  const helpOpen = await H(() => !document.getElementById('help').hidden);
  await page.keyboard.press('Escape');
  const helpClosed = await H(() => document.getElementById('help').hidden);
  // with Weights on, a click on a bone picks it for the heat map in any mode (here Draw), and draws nothing
  await page.check('#weights');
  const skW = await H(() => window.rigkit.state.skeleton);
  const last = skW.bones.length - 1;
  const wa = await H((j) => window.rigkit.jointPage(j), skW.bones[last][0]), wc = await H((j) => window.rigkit.jointPage(j), skW.bones[last][1]);
  before = await mark();
  await page.mouse.click((wa[0] + wc[0]) / 2, (wa[1] + wc[1]) / 2);
  await page.waitForTimeout(200);
  const weightsPick = { bone: last, selected: await H(() => window.rigkit.selectedBone()), ops: (await mark()).t - before.t, mode: await H(() => window.rigkit.mode) };
  await page.uncheck('#weights');
  // a stroke released while another operation runs waits its turn (both become parts)
  before = await mark();
  const n0 = (await apiModel()).parts;
  await drawStroke(blob(W * 0.22, Hh * 0.3, 130, 80, 80)); // (large enough at the framed zoom)
  await drawStroke(blob(W * 0.78, Hh * 0.7, 130, 80, 80));
  await page.waitForFunction((b) => window.rigkit.timings.length + window.rigkit.errors.length >= b.t + b.e + 2 && window.rigkit.ops === 0, before, { timeout: 30000 });
  const queued = { parts_before: n0, parts_after: (await apiModel()).parts, errors: (await mark()).e - before.e };
  return { escaped, before: m0, undone, redone, toast, helpOpen, helpClosed, weightsPick, queued };
});

await step('phone', async () => { // 390 x 844 at 3 device pixels per CSS pixel: a slim toolbar, a sharp canvas
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM, headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking'] });
  const phoneCtx = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true });
  const phone = await phoneCtx.newPage();
  await phone.goto(URL_);
  await phone.waitForFunction(() => window.rigkit && window.rigkit.ready, null, { timeout: 30000 });
  const m = await phone.evaluate(() => ({ toolbar: document.getElementById('toolbar').getBoundingClientRect().height, height: window.innerHeight,
    width: window.innerWidth, pixels: window.rigkit.pixels() }));
  await phone.screenshot({ path: path.join(OUT, 'phone.png') });
  await phone.click('#menu');
  const menu = await phone.evaluate(() => ({ exportVisible: !!document.getElementById('export').offsetParent }));
  await browser.close();
  return { ...m, menu };
});

save();
await ctx.close();
fs.rmSync(profile, { recursive: true, force: true });
