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
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from rigkit.web import STATIC_DIR
from tests.web.conftest import PLAYWRIGHT, ROOT, LiveServer, build_test_front_end, require_browser

SCRIPT = ROOT / "tests" / "web" / "e2e.mjs"


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    """Run the browser session once; yields (results, out_dir, server)."""
    node, chromium = require_browser()
    out = Path(os.environ["RIGKIT_E2E_OUT"]) if os.environ.get("RIGKIT_E2E_OUT") else tmp_path_factory.mktemp("web_e2e")
    out.mkdir(parents=True, exist_ok=True)
    front_end = build_test_front_end(node, tmp_path_factory.mktemp("web_test_build"))
    server = LiveServer(static_dir=front_end)
    env = dict(os.environ, RIGKIT_URL=server.url, OUT_DIR=str(out), PLAYWRIGHT_CORE=str(PLAYWRIGHT), CHROMIUM=chromium)
    try:
        proc = subprocess.run([node, str(SCRIPT)], env=env, cwd=ROOT, capture_output=True, text=True, timeout=480)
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
    assert rec["dialogs"] and "new, empty model" in rec["dialogs"][0]  # New asked first (in the page) ...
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
    for hook in ("skinnedPositions", "snapPreview", "canvasOrigin", "partPage", "jointPage", "takeMoveToFrame",
                 "shownPose"):
        assert hook not in js, f"the shipped bundle contains the test hook {hook}"
    assert "add_part" in js and "getCoalescedEvents" in js  # it is the studio all the same
    assert "mirror_part" in js and "/api/animation" in js


# ---------------------------------------------------------------- issue 12: the studio as artists use it
def inside(framing, margin=2.0):
    """The shown model's page box lies inside the canvas's."""
    m, c = framing["model"], framing["canvas"]
    return m is not None and m[0] >= c[0] - margin and m[1] >= c[1] - margin and m[2] <= c[2] + margin and m[3] <= c[3] + margin


def test_new_asks_and_is_undoable(session):
    rec = step(session[0], "new_confirm")
    assert rec["before"]["mesh"] is not None
    assert rec["cancelled"]["mesh"] == rec["before"]["mesh"] and rec["ops_after_cancel"] == 0  # Cancel: nothing sent
    assert rec["cleared"]["mesh"] is None  # OK: cleared ...
    assert rec["camera"]["zoom"] == 1 and rec["camera"]["view"]["target"] == [0, 0, 0]  # ... and the camera reset
    assert rec["undone"]["mesh"] == rec["before"]["mesh"]  # Undo brought the model back


def test_five_part_creature_merged_where_dropped(session):
    rec = step(session[0], "creature")
    assert [d["op"] for d in rec["draws"]] == ["add_part"] * 5
    assert [m["parts"] for m in rec["merges"]] == [4, 3, 2, 1]
    m = rec["model"]
    assert m["parts"] == 1 and m["mesh"]["closed"] and m["mesh"]["manifold"] and m["joints"] == m["bones"] + 1, m
    for merge in rec["merges"]:
        assert merge["preview"] and merge["preview"]["visible"], merge
    # each part attached where it was dropped: a joint of the merged skeleton within 30 px of the drop point
    # (the library splits the target bone there; the legs were dropped under the body's middle)
    print("\ndrop point -> nearest joint after merge:", ", ".join(f"{m['attached_px']:.0f} px" for m in rec["merges"]))
    assert max(m["attached_px"] for m in rec["merges"]) < 30, [m["attached_px"] for m in rec["merges"]]


def test_pose_survives_adding_a_part(session):
    rec = step(session[0], "pose_kept")
    assert rec["rotated"] > 0.1, rec["pose_before"]  # a leg was posed
    assert rec["drawn"]["op"] == "add_part"
    # the new part is appended: every old vertex is shown where it was (posed), and the old bones keep their rotations
    assert rec["old_vertices_moved"] < 1e-4, rec["old_vertices_moved"]
    assert np.allclose(rec["pose_after"], rec["pose_before"], atol=1e-6)


def test_a_cut_across_the_tail_separates_it(session):
    rec = step(session[0], "cut_tail")
    assert rec["model"]["parts"] == rec["before"]["parts"] + 1 and rec["model"]["mesh"]["closed"], rec


def test_select_duplicate_mirror_delete(session):
    rec = step(session[0], "select_ops")
    n = rec["before"]["parts"]
    assert rec["selected"] == n - 1
    assert rec["duplicated"]["parts"] == n + 1 and rec["mirrored"]["parts"] == n + 2
    assert rec["mirrored"]["mesh"]["n_vertices"] == rec["before"]["mesh"]["n_vertices"] + 2 * (
        rec["duplicated"]["mesh"]["n_vertices"] - rec["before"]["mesh"]["n_vertices"])  # copies of the same part
    assert rec["mirrored"]["mesh"]["closed"] and rec["mirrored"]["mesh"]["manifold"]
    assert rec["selected_after_mirror"] == n + 1  # the new copy is selected; the Delete key removes it
    assert rec["deleted"]["parts"] == n + 1 and rec["undone"]["parts"] == n + 2
    assert rec["tail_deleted"]["parts"] == n + 1  # the toolbar's Delete removed the loose tail
    for op in ("duplicate_part", "mirror_part", "delete_part"):
        assert op in rec["log"], rec["log"]  # in the session log


def test_keyframes_play_and_export_the_animation(session, gltf_validate):
    rec = step(session[0], "keyframes")
    assert rec["keys"] == [0.0, 1.0, 2.0]
    assert all(s["playing"] for s in rec["samples"]) and not rec["paused"]
    times = [s["time"] for s in rec["samples"]]
    assert len(set(round(t, 2) for t in times)) == len(times), times  # the clock ran
    poses = [np.asarray(s["pose"]) for s in rec["samples"]]
    assert max(np.abs(poses[i] - poses[0]).max() for i in range(1, len(poses))) > 0.05  # the pose shown changed ...
    first = [np.asarray(s["first"]) for s in rec["samples"]]
    assert max(np.abs(first[i] - first[0]).max() for i in range(1, len(first))) > 1e-3  # ... and so did the mesh
    for op in ("key", "pose"):
        assert op in rec["log"]
    assert rec["log"].count("key") == 3
    # the animated GLB validates and carries one animation with rotation channels; the posed exports are there too
    report = gltf_validate(rec["files"]["#export"])
    assert report["numErrors"] == 0, report["errors"]
    gltf = _glb_json(rec["files"]["#export"])
    assert len(gltf.get("animations", [])) == 1, gltf.get("animations")
    channels = gltf["animations"][0]["channels"]
    assert channels and all(c["target"]["path"] == "rotation" for c in channels)
    assert gltf_validate(rec["files"]["#export-posed"])["numErrors"] == 0
    text = open(rec["files"]["#export-obj"]).read()
    assert text.count("\nv ") + text.startswith("v ") > 100 and "\nf " in text


def _glb_json(path) -> dict:
    import struct

    data = open(path, "rb").read()
    n, kind = struct.unpack_from("<II", data, 12)
    assert kind == 0x4E4F534A  # JSON
    return json.loads(data[20:20 + n])


def test_touch_one_finger_draws_two_fingers_orbit_and_zoom(session):
    rec = step(session[0], "touch")
    assert rec["drawn"]["op"] == "add_part" and rec["afterDraw"]["parts"] == 1
    assert rec["view1"]["quat"] == rec["view0"]["quat"] and rec["view1"]["scale"] == rec["view0"]["scale"]  # no orbit
    pinch = rec["afterPinch"]
    assert pinch["ops"] == 0 and pinch["errors"] == 0 and pinch["model"] == rec["afterDraw"]  # nothing submitted
    assert pinch["view"]["scale"] > 1.2 * rec["view1"]["scale"]  # fingers apart: zoomed in
    two = rec["afterTwo"]
    assert two["partial"] > 3 and two["stroke"] == 0  # a stroke was under way, the second finger dropped it
    assert two["ops"] == 0 and two["errors"] == 0 and two["model"] == rec["afterDraw"]


def test_framing_after_import_load_and_the_f_key(session):
    results = session[0]
    imp = step(results, "import")
    assert not inside(imp["framing_before"]), imp["framing_before"]  # zoomed away before the import ...
    assert inside(imp["framing"]), imp["framing"]  # ... and the imported model framed
    assert inside(step(results, "save_load")["framing"])
    rec = step(results, "framing")
    assert not inside(rec["away"]) and inside(rec["framed"]), rec
    m, c = rec["framed"]["model"], rec["framed"]["canvas"]
    assert max((m[2] - m[0]) / (c[2] - c[0]), (m[3] - m[1]) / (c[3] - c[1])) > 0.5  # and fills the view


def test_keys_escape_redo_errors_help_and_queued_strokes(session):
    rec = step(session[0], "keys_and_errors")
    assert rec["escaped"]["ops"] == 0 and rec["escaped"]["stroke"] == 0  # Escape dropped the stroke
    assert rec["undone"]["rev"] > rec["before"]["rev"] and rec["redone"]["mesh"] == rec["before"]["mesh"]
    assert rec["redone"]["can_undo"] and not rec["redone"]["can_redo"]  # Ctrl+Shift+Z redid (not undid)
    assert rec["toast"]["shown"] and "failed" in rec["toast"]["text"], rec["toast"]
    assert not re.search(r"Error\b|Traceback|\.py\b", rec["toast"]["text"]), rec["toast"]
    assert rec["helpOpen"] and rec["helpClosed"]
    w = rec["weightsPick"]
    assert w["mode"] == "draw" and w["selected"] == w["bone"] and w["ops"] == 0, w  # a bone picked in Draw mode
    q = rec["queued"]
    assert q["errors"] == 0 and q["parts_after"] == q["parts_before"] + 2, q  # neither stroke was dropped


def test_phone_sized_viewport(session):
    rec = step(session[0], "phone")
    assert rec["width"] == 390 and rec["height"] == 844
    assert rec["toolbar"] <= 0.12 * rec["height"], rec
    px = rec["pixels"]
    assert px["dpr"] == 3 and px["buffer"][0] >= 2 * px["css"][0] - 1, px  # the canvas uses the pixel ratio (capped at 2)
    assert rec["menu"]["exportVisible"]  # the collapsed tools are behind the menu button


def test_timings_table(session):
    """The README's studio timings, from this run (printed; the goals are not asserted: machines differ)."""
    results = session[0]
    draws = [d["total_ms"] for d in step(results, "creature")["draws"]]
    merges = [m["timing"]["total_ms"] for m in step(results, "creature")["merges"]]
    cuts = [step(results, "cut")["timing"]["total_ms"], step(results, "cut_tail")["timing"]["total_ms"]]
    frames = step(results, "pose_kept")["move_to_frame_ms"]
    poses = [step(results, "pose")["timing"]["total_ms"], step(results, "pose_kept")["pose_timing"]["total_ms"]]
    rows = [("stroke to part (release -> part drawn)", draws), ("cut (release -> drawn)", cuts),
            ("merge (drop -> drawn)", merges), ("pose drag frame (pointer move -> frame drawn)", frames),
            ("pose release -> pose stored", poses)]
    print("\n| step | median ms | max ms | n |\n|---|---|---|---|")
    for name, xs in rows:
        assert xs, name
        print(f"| {name} | {np.median(xs):.0f} | {max(xs):.0f} | {len(xs)} |")
