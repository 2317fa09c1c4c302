"""The example session (part, second part, merge, cut, split bone, pose): replay, round trip, GLB, command."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rigkit.io.gltf import read_glb
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.session import load_session, save_session
from tests.conftest import EXAMPLES
from tests.sketch.test_cut_merge import check_part

SESSION = EXAMPLES / "sketches" / "session.json"


@pytest.fixture(scope="module")
def model():
    return load_session(SESSION)


def test_session_replays_to_a_valid_posed_model(model):
    ops = [op["op"] for op in model.operations]
    assert ops == ["add_part", "add_part", "merge", "cut", "split_bone", "pose"]
    assert len(model.parts) == 1
    check_part(model.parts[0])
    Vp = model.posed_vertices()
    assert np.abs(Vp - model.parts[0].mesh.V).max() > 1e-3  # the pose is applied


def test_session_round_trips(tmp_path, model):
    path = tmp_path / "again.json"
    save_session(model, path)
    again = load_session(path)
    assert again.operations == model.operations
    a, b = model.parts[0], again.parts[0]
    np.testing.assert_array_equal(a.mesh.F, b.mesh.F)
    np.testing.assert_allclose(a.mesh.V, b.mesh.V, atol=1e-12)
    np.testing.assert_allclose(a.W, b.W, atol=1e-12)
    np.testing.assert_allclose(again.current_pose(), model.current_pose())


def test_glb_validates(tmp_path, model, gltf_validate):
    path = tmp_path / "model.glb"
    model.to_glb(path)
    report = gltf_validate(path)
    assert report["numErrors"] == 0, report


def test_every_example_session_replays():
    for path in sorted((EXAMPLES / "sketches").glob("*.json")):
        m = load_session(path)
        assert m.parts, path


def test_command(tmp_path, gltf_validate):
    from rigkit.cli.main import main

    out, png, stats = tmp_path / "m.glb", tmp_path / "m.png", tmp_path / "s.json"
    rc = main(["sketch", str(SESSION), "-o", str(out), "--png", str(png), "--json", str(stats), "--quiet"])
    assert rc == 0
    assert gltf_validate(out)["numErrors"] == 0
    assert png.stat().st_size > 10_000
    s = json.loads(stats.read_text())
    for key in ("vertices", "faces", "bones", "closed", "manifold", "iou", "laplacian", "operations"):
        assert key in s
    assert s["closed"] and s["manifold"]
    assert [o["op"] for o in s["operations"]] == ["add_part", "add_part", "merge", "cut", "split_bone", "pose"]
    assert all(o["seconds"] >= 0 for o in s["operations"])


def test_command_bad_input(tmp_path, capsys):
    from rigkit.cli.main import main

    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"version": 7, "canvas": [800, 600], "operations": []}))
    out = tmp_path / "m.glb"
    assert main(["sketch", str(bad), "-o", str(out), "--quiet"]) == 2
    assert "version" in capsys.readouterr().err
    assert not out.exists()


def test_two_part_glb_validates(tmp_path, gltf_validate):
    from tests.sketch.conftest import stroke_of

    m = RiggedModel((800, 600))
    m.add_part(stroke_of("worm"))
    m.cut([[400, 100], [400, 500]])  # keep both: two parts, two skeleton trees
    assert len(m.parts) == 2
    path = tmp_path / "two.glb"
    m.to_glb(path)
    assert gltf_validate(path)["numErrors"] == 0


def test_posed_glb_bakes_the_pose(model):
    """``to_glb(posed=True)``: the file's mesh is the posed mesh and its bones start at the posed joints."""
    rest, posed = read_glb(model.to_glb()), read_glb(model.to_glb(posed=True))
    np.testing.assert_allclose(rest.V, model.parts[0].mesh.V, atol=1e-6)
    np.testing.assert_allclose(posed.V, model.posed_vertices(), atol=1e-6)
    assert np.abs(posed.V - rest.V).max() > 1e-3
    heads = model.posed_joints()[model.skeleton.tree.BE[:, 0]]
    np.testing.assert_allclose(posed.bone_heads, heads, atol=1e-6)
    np.testing.assert_allclose(posed.W, rest.W)
    np.testing.assert_array_equal(posed.F, rest.F)
