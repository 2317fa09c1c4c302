"""End-to-end: a real modeling session in Debian's chromium (playwright-core, real mouse events).

One browser run (``e2e.mjs``) draws a 300-point stroke, poses a joint, draws a
second part, drags it onto the first (merge), cuts, splits and collapses a
bone, moves a joint, undoes and redoes, exports the GLB, saves, clears and
reloads the session and imports the exported GLB. Each test below checks one
step, through the page and through the HTTP API of the same session. The page
is the test build of the front end (``web/src/testing.js``: the shipped code
plus the ``window.rigkit`` hooks the script reads), served from a temporary
folder; the shipped bundle has no hooks (``test_shipped_bundle_has_no_test_hooks``).
Screenshots of every step are left in the test's output folder and copied to
``docs/screenshots/`` when ``RIGKIT_SCREENSHOTS=1``.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess

import numpy as np
import pytest

from rigkit.web import STATIC_DIR
from tests.web.conftest import PLAYWRIGHT, ROOT, LiveServer, build_test_front_end, require_browser

SCRIPT = ROOT / "tests" / "web" / "e2e.mjs"


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    """Run the browser session once; yields (results, out_dir, server)."""
    node, chromium = require_browser()
    out = tmp_path_factory.mktemp("web_e2e")
    front_end = build_test_front_end(node, tmp_path_factory.mktemp("web_test_build"))
    server = LiveServer(static_dir=front_end)
    env = dict(os.environ, RIGKIT_URL=server.url, OUT_DIR=str(out), PLAYWRIGHT_CORE=str(PLAYWRIGHT), CHROMIUM=chromium)
    try:
        proc = subprocess.run([node, str(SCRIPT)], env=env, cwd=ROOT, capture_output=True, text=True, timeout=240)
        res_file = out / "results.json"
        if not res_file.is_file():
            pytest.fail(f"browser script wrote no results (exit {proc.returncode}): {proc.stderr[-3000:]}")
        results = json.loads(res_file.read_text())
        results["stderr"] = proc.stderr[-3000:]
        if os.environ.get("RIGKIT_SCREENSHOTS") == "1":
            dest = ROOT / "docs" / "screenshots"
            dest.mkdir(parents=True, exist_ok=True)
            for png in sorted(out.glob("*.png")):
                shutil.copyfile(png, dest / png.name)
        print(f"\nbrowser screenshots in {out}")
        yield results, out, server
    finally:
        server.close()


def step(results, name):
    rec = results["steps"].get(name)
    assert rec is not None, f"step {name} did not run; stderr: {results.get('stderr')}"
    assert rec["ok"], f"step {name} failed: {rec.get('error')}\nconsole: {results['console'][-10:]}"
    assert rec.get("screenshot"), f"no screenshot for step {name}"
    return rec


def api_model(server, sid, posed=False):
    status, _, st = server.json("GET", "/api/model" + ("?posed=1" if posed else ""), sid=sid)
    assert status == 200
    return st


def test_page_opens_with_webgl(session):
    results, _, _ = session
    rec = step(results, "open")
    assert rec["webgl"], "no WebGL in the browser"
    assert rec["model"]["mesh"] is None
    assert not [c for c in results["console"] if c.startswith("pageerror")], results["console"]


def test_draw_adds_closed_rigged_part(session):
    results, _, server = session
    rec = step(results, "draw")
    m = rec["model"]
    assert m["mesh"]["closed"] and m["mesh"]["manifold"], m
    assert m["bones"] >= 1 and m["parts"] == 1, m
    # from outside the browser, through the API with the browser's session id: the session's
    # (final) model is closed and its skeleton is a forest (joints = bones + components)
    st = api_model(server, m["session"])
    assert st["mesh"]["closed"] and st["mesh"]["manifold"]
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    sk = st["skeleton"]
    BE = np.asarray(sk["bones"])
    nj = len(sk["joints"])
    k, _ = connected_components(coo_matrix((np.ones(len(BE)), (BE[:, 0], BE[:, 1])), shape=(nj, nj)), directed=False)
    assert nj == len(BE) + k


def test_part_drawn_fast_enough(session):
    """Release -> part drawn for 300-point strokes (printed, not asserted; the goal is < 300 ms)."""
    results, _, _ = session
    first = step(results, "draw")["timing"]
    rep = step(results, "draw_repeat")["times"]
    times = [first["total_ms"]] + rep
    print(f"\n300-point stroke, mouse release -> new part drawn: {', '.join(f'{t:.0f}' for t in times)} ms "
          f"(median {np.median(times):.0f} ms; library {first['server_ms']:.0f} ms, request {first['fetch_ms']:.0f} ms; "
          f"goal < 300 ms)")
    assert first["points"] == 300


def test_pose_moves_vertices(session):
    results, _, server = session
    rec = step(results, "pose")
    # world units: the canvas spans [-1, 1] along its longer side
    assert rec["browser_max_displacement"] > 0.05, rec  # the skinned mesh followed the drag in the browser
    m = rec["model"]
    assert m["posed_max_displacement"] > 0.05, m  # and the server holds the same pose:
    # the browser's skinning (4 strongest influences, as on the GPU) agrees with the library's LBS
    assert abs(m["posed_max_displacement"] - rec["browser_max_displacement"]) < 0.02 * m["posed_max_displacement"]
    q = np.asarray(rec["pose"], dtype=float)
    assert np.allclose(np.linalg.norm(q, axis=1), 1, atol=1e-5)
    assert np.abs(q[rec["bone"], :3]).max() > 0.1  # the dragged bone rotated


def test_weights_heatmap(session):
    results, _, _ = session
    assert step(results, "weights")["colored"]


def test_merge_joins_two_parts(session):
    results, _, _ = session
    two = step(results, "second_part")["model"]
    assert two["parts"] == 2 and two["mesh"]["closed"], two
    rec = step(results, "merge")
    assert rec["preview"] and rec["preview"]["visible"], "no snap preview while dragging"
    m = rec["model"]
    assert m["mesh"]["closed"] and m["mesh"]["manifold"], m
    assert m["parts"] == 1, m
    assert m["joints"] == m["bones"] + 1, "merged skeleton is not one tree"


def test_cut_keeps_model_closed(session):
    results, _, _ = session
    rec = step(results, "cut")
    before = rec["before"]
    m = rec["model"]
    assert m["mesh"]["closed"] and m["mesh"]["manifold"], m
    assert m["mesh"]["n_vertices"] != before["mesh"]["n_vertices"], "the cut changed nothing"
    assert rec["overlay_ink"] == 0, "the cut line was left on the page"


def test_edit_skeleton(session):
    results, _, _ = session
    rec = step(results, "edit")
    assert rec["selected"] == rec["longest_bone"], rec
    assert rec["afterSplit"] == rec["bonesBefore"] + 1, rec
    assert rec["afterCollapse"] == rec["afterSplit"] - 1, rec
    assert not np.allclose(rec["moved_from"], rec["moved_to"]), "joint did not move"


def test_undo_redo(session):
    results, _, _ = session
    rec = step(results, "undo_redo")
    assert rec["undone"]["rev"] > rec["before"]["rev"]
    assert rec["redone"]["mesh"] == rec["before"]["mesh"] and rec["redone"]["bones"] == rec["before"]["bones"]
    assert rec["undone"]["can_redo"] and not rec["redone"]["can_redo"]


def test_exported_glb_validates(session, gltf_validate):
    results, out, _ = session
    step(results, "export")  # the export step ran and recorded its result
    report = gltf_validate(out / "model.glb")
    assert report["numErrors"] == 0, report["errors"]
    from rigkit.io.gltf import read_glb

    g = read_glb(out / "model.glb")
    assert len(g.bone_names) >= 1 and g.W is not None
    assert np.allclose(g.W.sum(axis=1), 1, atol=1e-5)


def test_save_clear_load(session):
    results, _, _ = session
    rec = step(results, "save_load")
    assert rec["cleared"]["mesh"] is None
    assert rec["dialogs"] and "Clear" in rec["dialogs"][0]  # Clear asked first ...
    assert rec["unclear"]["mesh"] == rec["saved"]["mesh"]  # ... and Undo brought the model back
    assert rec["loaded"]["mesh"] == rec["saved"]["mesh"], rec
    assert rec["loaded"]["bones"] == rec["saved"]["bones"]


def test_import_glb(session):
    results, _, _ = session
    rec = step(results, "import")
    m = rec["model"]
    assert m["mesh"]["closed"] and m["bones"] >= 1, m
    step(results, "view")


def test_autosave_restores_work_the_server_forgot(session):
    """With the cookie gone (an expired session, a restarted server), reloading the page restores the autosave."""
    results, _, _ = session
    rec = step(results, "restore")
    assert "restored" in rec["status"]
    assert rec["after"]["mesh"] is not None and rec["after"]["mesh"] == rec["before"]["mesh"], rec


def test_an_operation_for_an_expired_session_restores_and_says_so(session):
    """Undo sent with a session id the server has freed: refused (409), the autosave replayed, the user told."""
    results, _, _ = session
    rec = step(results, "expired_op")
    assert "expired" in rec["status"] and "restored" in rec["status"] and "not applied" in rec["status"], rec["status"]
    assert rec["after"]["mesh"] == rec["before"]["mesh"] and rec["after"]["session"] != "freed-long-ago"


def test_shipped_bundle_has_no_test_hooks(session):
    """The bundle ``rigkit serve`` ships is built from main.js alone; only the test build has the hooks."""
    _, _, server = session
    assert "skinnedPositions" in (server.static_dir / "app.js").read_text()  # the test build the page ran
    shipped = STATIC_DIR / "app.js"
    assert shipped.is_file(), "the shipped front end is not built (`npm run build` in web/)"
    js = shipped.read_text()
    for hook in ("skinnedPositions", "snapPreview", "canvasOrigin", "partPage", "jointPage"):
        assert hook not in js, f"the shipped bundle contains the test hook {hook}"
    assert "add_part" in js and "getCoalescedEvents" in js  # it is the studio all the same
