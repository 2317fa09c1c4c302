"""RiggedModel: undo/redo, save/load, posing, parameters, progress, and bad input leaving the model unchanged."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.core.params import ParamError
from rigkit.core.rig import Rig
from rigkit.core.transforms import axis_angle_quat
from rigkit.sketch.build import BUILD_STAGES, build_part
from rigkit.sketch.inflate import InflateParams
from rigkit.sketch.model import OPERATIONS, RiggedModel
from rigkit.sketch.part import Canvas, SketchParams
from rigkit.sketch.session import load_session, replay, save_session
from rigkit.sketch.skeletonize import SkeletonParams
from tests.sketch.conftest import capsule_stroke


@pytest.fixture(scope="module")
def two_parts():
    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((200, 300), (450, 300), 40))
    m.add_part(capsule_stroke((600, 150), (700, 150), 30))
    return m


def snapshot(m):
    return [(p.mesh.V.copy(), p.mesh.F.copy(), p.skeleton.C.copy(), p.W.copy()) for p in m.parts], m.operations


def same(a, b):
    (pa, oa), (pb, ob) = a, b
    return oa == ob and len(pa) == len(pb) and all(
        all(np.array_equal(x, y) for x, y in zip(u, v)) for u, v in zip(pa, pb)
    )


def test_front_view_mapping(two_parts):
    """Canvas (x, y) maps to world ((x - w/2)/S, -(y - h/2)/S, 0) with S = max(w, h)/2."""
    C = two_parts.parts[0].skeleton.C
    assert np.abs(C[:, 2]).max() < 1e-12
    assert np.abs(C[:, 1]).max() < 0.02  # the capsule's axis is canvas y = 300 -> world y = 0
    assert C[:, 0].min() < (250 - 400) / 400 and C[:, 0].max() > (400 - 400) / 400


def test_undo_redo(two_parts):
    m = two_parts
    before = snapshot(m)
    assert m.undo() and len(m.parts) == 1
    assert m.redo() and len(m.parts) == 2
    assert same(before, snapshot(m))
    assert not m.redo()


def test_save_load_round_trip(tmp_path, two_parts):
    path = tmp_path / "s.json"
    save_session(two_parts, path)
    data = json.loads(path.read_text())
    assert data["version"] == 1 and data["canvas"] == [800.0, 600.0]
    assert [op["op"] for op in data["operations"]] == ["add_part", "add_part"]
    m2 = load_session(path)
    assert same(snapshot(two_parts), snapshot(m2))


def test_pose_moves_vertices_and_identity_is_rest(two_parts):
    m = two_parts
    V0 = np.vstack([p.mesh.V for p in m.parts])
    b = m.parts[0].skeleton.n_bones + m.parts[1].skeleton.n_bones
    Vi = m.pose(np.tile([0.0, 0, 0, 1], (b, 1)), record=False)
    np.testing.assert_allclose(Vi, V0, atol=1e-12)
    q = axis_angle_quat(np.array([[0.0, 0.0, 1.0]]), np.array([0.6]))[0]
    Vp = m.pose([[0, q.tolist()]], record=False)
    moved = np.linalg.norm(Vp - V0, axis=1)
    assert moved.max() > 0.01
    n0 = m.parts[0].mesh.n_vertices
    np.testing.assert_allclose(Vp[n0:], V0[n0:], atol=1e-12)  # the other part does not move
    Vd = m.pose([[0, q.tolist()]], method="dqs", record=False)
    assert np.isfinite(Vd).all()


BAD_STROKES = [
    ("open", [[100, 100], [200, 120], [300, 100], [400, 130]], "open"),
    ("two points", [[100, 100], [200, 200], [100, 100]], "distinct"),
    ("non-finite", [[0, 0], [1, float("nan")], [2, 0]], "finite"),
    ("not pairs", [[1, 2, 3], [4, 5, 6], [7, 8, 9]], "pairs"),
]


@pytest.mark.parametrize("name,stroke,msg", BAD_STROKES, ids=[b[0] for b in BAD_STROKES])
def test_bad_strokes_are_refused_and_model_unchanged(two_parts, name, stroke, msg):
    before = snapshot(two_parts)
    with pytest.raises(InputError, match=msg):
        two_parts.add_part(stroke)
    assert same(before, snapshot(two_parts))


def test_figure_eight_is_repaired_into_one_closed_part():
    m = RiggedModel((800, 600))
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    m.add_part(np.stack([400 + 150 * np.sin(t), 300 + 100 * np.sin(2 * t)], 1))
    mesh = m.parts[0].mesh
    assert mesh.is_closed and mesh.is_edge_manifold and mesh.euler_characteristic == 2


def test_bad_operations_leave_model_unchanged(two_parts):
    m = two_parts
    before = snapshot(m)
    with pytest.raises(InputError, match="misses"):
        m.cut([[100, 550], [700, 560]])
    with pytest.raises(InputError, match="do not touch"):
        m.merge(1, 0)
    with pytest.raises(InputError, match="does not exist"):
        m.split_bone(999)
    with pytest.raises(InputError, match="leave the mesh"):
        m.move_joint(0, [5.0, 5.0, 5.0])
    with pytest.raises(InputError, match="itself"):
        m.merge(0, 0)
    with pytest.raises(InputError):
        m.pose([[0, [0, 0, 0, 0]]])
    assert same(before, snapshot(m))


def test_bad_session_files(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text('{"version": 1, "operations": [')
    with pytest.raises(InputError, match="malformed JSON"):
        load_session(p)
    p.write_text(json.dumps({"version": 2, "canvas": [800, 600], "operations": []}))
    with pytest.raises(InputError, match="version"):
        load_session(p)
    with pytest.raises(InputError, match="unknown operation"):
        replay({"version": 1, "canvas": [800, 600], "operations": [{"op": "explode"}]})
    with pytest.raises(InputError, match="operation 0"):
        replay({"version": 1, "canvas": [800, 600], "operations": [{"op": "add_part", "stroke": [[0, 0]]}]})
    with pytest.raises(InputError, match="unknown field"):
        replay({"version": 1, "canvas": [800, 600], "operations": [{"op": "add_part", "stroke": [], "colour": 1}]})


def test_to_dict_is_json(two_parts):
    d = two_parts.to_dict()
    s = json.dumps(d)
    assert len(d["parts"]) == 2 and "W" in d["parts"][0]
    assert json.loads(s)["parts"][1]["BE"] == two_parts.parts[1].skeleton.BE.tolist()


def test_skeleton_editing_keeps_a_valid_rig():
    from tests.sketch.test_cut_merge import check_part

    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((150, 300), (650, 300), 45))
    sk0 = m.parts[0].skeleton
    b0 = sk0.n_bones
    a, c = sk0.BE[0]
    m.split_bone(0, t=0.3)
    sk = m.parts[0].skeleton
    assert sk.n_bones == b0 + 1
    np.testing.assert_allclose(sk.C[-1], sk0.C[a] + 0.3 * (sk0.C[c] - sk0.C[a]), atol=1e-12)
    check_part(m.parts[0])
    m.collapse_bone(0)
    assert m.parts[0].skeleton.n_bones == b0
    check_part(m.parts[0])
    j = int(m.parts[0].skeleton.BE[0, 1])
    old = m.parts[0].skeleton.C[j].copy()
    x, y = old[0] * 400 + 400, 300 - old[1] * 400  # the joint's canvas position (front view)
    dx = 20.0 if x < 400 else -20.0  # 20 px towards the middle, 10 px down
    m.move_joint(j, [x + dx, y + 10])
    np.testing.assert_allclose(m.parts[0].skeleton.C[j], old + [dx / 400, -0.025, 0.0], atol=1e-12)
    check_part(m.parts[0])
    assert [op["op"] for op in m.operations] == ["add_part", "split_bone", "collapse_bone", "move_joint"]


def test_can_undo_and_can_redo_follow_the_stack():
    m = RiggedModel((800, 600))
    assert not m.can_undo and not m.can_redo
    m.add_part(capsule_stroke((200, 300), (450, 300), 40))
    assert m.can_undo and not m.can_redo
    m.undo()
    assert not m.can_undo and m.can_redo
    m.redo()
    assert m.can_undo and not m.can_redo
    m.undo()
    m.add_part(capsule_stroke((200, 300), (450, 300), 40))  # a new operation drops the redo stack
    assert m.can_undo and not m.can_redo


@pytest.mark.parametrize("cls,name,value", [
    (SketchParams, "isodistance", 0.0), (SketchParams, "laplacian_iterations", -1),
    (SketchParams, "laplacian_rate", 1.5), (SketchParams, "smoothing_factor", 2.5),
    (SketchParams, "remesh_length", -10.0), (SketchParams, "remesher", "loop"),
    (SketchParams, "prune", 0.0), (SketchParams, "contract", -1.0),
    (InflateParams, "height_smoothing", -2), (InflateParams, "laplacian_rate", -0.1),
    (SkeletonParams, "dp", 0.0), (SkeletonParams, "spur", -1.0),
])
def test_bad_parameters_name_the_parameter(cls, name, value):
    with pytest.raises(ParamError) as err:
        cls(**{name: value})
    assert err.value.param == name


def test_params_are_frozen_and_round_trip():
    p = SketchParams(remesher="botsch", isodistance=8)
    assert SketchParams.from_dict(p.to_dict()) == p and p.isodistance == 8.0
    with pytest.raises(AttributeError):
        p.isodistance = 5.0  # frozen


def test_progress_names_the_stages_of_a_part_and_the_operations_of_a_session():
    seen = []
    part = build_part(capsule_stroke((200, 300), (450, 300), 40), Canvas(), progress=seen.append)
    assert tuple(seen) == BUILD_STAGES
    assert isinstance(part, Rig) and not part.W.flags.writeable
    seen.clear()
    stroke = capsule_stroke((200, 300), (450, 300), 40)
    replay({"version": 1, "canvas": [800, 600], "operations": [{"op": "add_part", "stroke": stroke},
                                                               {"op": "split_bone", "bone": 0}]}, progress=seen.append)
    assert seen == ["operation 1/2 (add_part)", "operation 2/2 (split_bone)"]


def test_every_operation_is_dispatched_and_documented():
    """The dispatch table of RiggedModel.apply and the table of docs/sketch.md list the same operations."""
    doc = (Path(__file__).resolve().parents[2] / "docs" / "sketch.md").read_text()
    documented = set(re.findall(r"^\| `(\w+)` \|", doc, flags=re.M))
    assert documented == set(OPERATIONS)
    m = RiggedModel((800, 600))
    with pytest.raises(InputError, match="needs field"):
        m.apply({"op": "merge", "part": 0})
    assert m.apply({"op": "add_part", "stroke": capsule_stroke((200, 300), (450, 300), 40)}) == 0
    assert [op["op"] for op in m.operations] == ["add_part"]
