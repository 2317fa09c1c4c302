"""``RiggedModel.add_rig``: imported rigs are parts like any other (save/load, undo, cut, merge, pose)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.skeleton import Skeleton
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.session import load_session, save_session
from tests.sketch.conftest import capsule_stroke, stroke_of
from tests.sketch.test_cut_merge import check_part


@pytest.fixture(scope="module")
def worm_part():
    """A sketched part, to be re-imported without its weights."""
    m = RiggedModel((800, 600))
    m.add_part(stroke_of("worm"))
    return m.parts[0]


def _same_parts(a: RiggedModel, b: RiggedModel):
    assert len(a.parts) == len(b.parts)
    for p, q in zip(a.parts, b.parts):
        np.testing.assert_array_equal(p.mesh.V, q.mesh.V)
        np.testing.assert_array_equal(p.mesh.F, q.mesh.F)
        np.testing.assert_array_equal(p.skeleton.C, q.skeleton.C)
        np.testing.assert_array_equal(p.skeleton.BE, q.skeleton.BE)
        np.testing.assert_array_equal(p.W, q.W)


def test_arm_with_weights_round_trips_bit_for_bit(tmp_path, arm):
    mesh, skel, W = arm
    m = RiggedModel()
    assert m.add_rig(mesh, skel, W) == 0
    p = m.parts[0]
    np.testing.assert_array_equal(p.mesh.V, mesh.V)
    np.testing.assert_array_equal(p.mesh.F, mesh.F)
    ref = np.clip(W, 0, None)
    np.testing.assert_allclose(p.W, ref / ref.sum(1, keepdims=True), rtol=0, atol=1e-15)
    np.testing.assert_allclose(p.W.sum(axis=1), 1.0, atol=1e-12)
    assert m.operations[0]["op"] == "import_rig"
    path = tmp_path / "arm.json"
    save_session(m, path)
    data = json.loads(path.read_text())
    assert data["version"] == 1 and [o["op"] for o in data["operations"]] == ["import_rig"]
    again = load_session(path)
    _same_parts(m, again)
    assert again.operations == m.operations
    # posing the imported arm: rotating a leaf bone moves its vertices only
    leaf = int(np.setdiff1d(np.arange(skel.n_bones), skel.tree.P)[0])
    q = np.tile([0.0, 0.0, 0.0, 1.0], (skel.n_bones, 1))
    q[leaf] = [0.0, 0.0, np.sin(0.3), np.cos(0.3)]
    V = m.pose(q)
    moved = np.linalg.norm(V - mesh.V, axis=1)
    assert moved[p.W[:, leaf] > 0.5].max() > 1e-2
    assert moved[p.W[:, leaf] < 1e-6].max() < 1e-5


def test_heat_weights_when_none_and_undo_redo(worm_part):
    m = RiggedModel()
    m.add_part(capsule_stroke((150, 100), (350, 100), 30))
    before = m.operations
    i = m.add_rig(worm_part.mesh, worm_part.skeleton)
    assert i == 1 and len(m.parts) == 2
    p = m.parts[1]
    check_part(p)
    # bone heat on the same mesh and skeleton: every bone dominates some vertices
    assert np.all(np.bincount(np.argmax(p.W, axis=1), minlength=p.skeleton.n_bones) > 0)
    assert m.undo() and m.operations == before and len(m.parts) == 1
    assert m.redo() and len(m.parts) == 2 and m.parts[1] is p


def test_cut_merge_pose_on_an_imported_part_replay(tmp_path, worm_part):
    m = RiggedModel()
    m.add_rig(worm_part.mesh, worm_part.skeleton)
    m.cut([[400, 100], [400, 500]])
    assert len(m.parts) == 2
    for p in m.parts:
        check_part(p)
    xs = sorted(float(p.mesh.V[:, 0].mean()) for p in m.parts)
    assert xs[0] < 0 < xs[1]
    # a sketched part overlapping the right piece, merged into it
    right = int(np.argmax([p.mesh.V[:, 0].mean() for p in m.parts]))
    hi = m.parts[right].mesh.V
    top = hi[np.argmax(hi[:, 1])]
    cx, cy = 400 + top[0] * 400, 300 - top[1] * 400  # canvas pixels of the piece's highest point
    m.add_part(capsule_stroke((cx, cy + 5), (cx + 40, cy - 120), 25))
    nb = sum(p.skeleton.n_bones for p in m.parts)
    k = m.merge(2, right)
    check_part(m.parts[k])
    assert len(m.parts) == 2 and sum(p.skeleton.n_bones for p in m.parts) >= nb
    V0 = m.mesh.V
    q = np.tile([0.0, 0.0, 0.0, 1.0], (nb, 1))
    q[0] = [np.sin(0.25), 0.0, 0.0, np.cos(0.25)]
    V = m.pose(q)
    assert np.abs(V - V0).max() > 1e-3
    path = tmp_path / "s.json"
    save_session(m, path)
    again = load_session(path)
    assert [o["op"] for o in again.operations] == ["import_rig", "cut", "add_part", "merge", "pose"]
    _same_parts(m, again)
    np.testing.assert_array_equal(again.posed_vertices(), m.posed_vertices())


def test_command_replays_a_session_with_an_import(tmp_path, worm_part, gltf_validate):
    from rigkit.cli.main import main

    m = RiggedModel()
    m.add_rig(worm_part.mesh, worm_part.skeleton)
    m.split_bone(0)
    session = tmp_path / "s.json"
    save_session(m, session)
    out = tmp_path / "m.glb"
    assert main(["sketch", str(session), "-o", str(out), "--quiet"]) == 0
    assert gltf_validate(out)["numErrors"] == 0
    # a hand-written import without weights: heat weights on replay
    data = json.loads(session.read_text())
    del data["operations"][0]["W"]
    session.write_text(json.dumps(data))
    again = load_session(session)
    check_part(again.parts[0])


def _unchanged(m, ops, parts):
    assert m.operations == ops and m.parts == parts


def test_bad_imports_leave_the_model_unchanged(worm_part, arm):
    mesh, skel, W = worm_part.mesh, worm_part.skeleton, worm_part.W
    m = RiggedModel()
    m.add_part(capsule_stroke((150, 100), (350, 100), 30))
    ops, parts = m.operations, m.parts
    open_mesh = Mesh(mesh.V, mesh.F[1:])
    with pytest.raises(InputError, match="closed|boundary"):
        m.add_rig(open_mesh, skel)
    _unchanged(m, ops, parts)
    with pytest.raises(InputError, match="shape"):
        m.add_rig(mesh, skel, W[:, :-1] if skel.n_bones > 1 else np.ones((mesh.n_vertices, 2)))
    with pytest.raises(InputError, match="shape"):
        m.add_rig(mesh, skel, W[:-1])
    Wz = W.copy()
    Wz[7] = 0.0
    with pytest.raises(InputError, match="vertex 7"):
        m.add_rig(mesh, skel, Wz)
    Wn = W.copy()
    Wn[3, 0] = np.nan
    with pytest.raises(InputError, match="NaN"):
        m.add_rig(mesh, skel, Wn)
    _unchanged(m, ops, parts)
    # skeletons that cannot be made one tree (a forest is joined: tests/sketch/test_forest_import.py)
    C = np.array([[0.0, 0, 0], [0.2, 0, 0], [0.2, 0.2, 0], [0.5, 0.5, 0]])
    for BE, what in (([[0, 1], [1, 2], [2, 0]], "cycle"), ([], "no bones")):
        with pytest.raises(InputError, match=what):
            m.add_rig(mesh, Skeleton(C, BE))
    with pytest.raises(InputError, match="Mesh"):
        m.add_rig(mesh.V, skel)
    _unchanged(m, ops, parts)


def test_malformed_import_operations_are_refused():
    good = {"op": "import_rig", "V": [[0, 0, 0]], "F": [[0, 0, 0]], "C": [[0, 0, 0], [1, 0, 0]], "BE": [[0, 1]]}
    cases = [
        ({**good, "V": "nope"}, "V"),
        ({**good, "F": [[0, 1]]}, "F"),
        ({**good, "F": [[0.5, 1, 2]]}, "integers"),
        ({**good, "C": [[0, 0, float("nan")]]}, "non-finite"),
        ({**good, "extra": 1}, "unknown field"),
        ({k: v for k, v in good.items() if k != "BE"}, "BE"),
    ]
    for op, what in cases:
        m = RiggedModel()
        with pytest.raises(InputError, match=what):
            m.apply(op, "op 0")
        assert m.operations == [] and m.parts == ()
