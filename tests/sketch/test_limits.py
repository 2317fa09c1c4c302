"""Bounded work per stroke and per model (issue 13 #1), strict indices, undoable clear, hostile session files."""

from __future__ import annotations

import json
import time
import tracemalloc

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.sketch.contour import segments_cross
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.part import SketchParams
from rigkit.sketch.session import dumps_session, load_session, replay
from tests.sketch.conftest import SHAPES, stroke_of


def brute_force_crossings(P):
    """Every pair of non-adjacent edges, tested (the old n²/2 method), as the reference."""
    n = len(P)
    A, B = P, np.roll(P, -1, axis=0)
    out = []
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue
            a, b, c, d = A[i], B[i], A[j], B[j]

            def o(p, q, r):
                return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

            o1, o2, o3, o4 = o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b)
            if o1 == 0 and o2 == 0:
                hit = bool(np.all((np.minimum(a, b) <= np.maximum(c, d)) & (np.minimum(c, d) <= np.maximum(a, b))))
            else:
                hit = o1 * o2 <= 0 and o3 * o4 <= 0
            if hit:
                out.append([i, j])
    return out


@pytest.mark.parametrize("name", SHAPES)
def test_crossings_match_all_pairs_on_real_strokes(name):
    P = np.asarray(stroke_of(name), dtype=float)
    assert segments_cross(P).tolist() == brute_force_crossings(P)


def test_crossings_match_all_pairs_on_random_polygons():
    rng = np.random.default_rng(7)
    for k in range(60):
        P = rng.random((int(rng.integers(4, 40)), 2))
        if k % 3 == 0:
            P = P.round(1)  # collinear and touching edges
        assert segments_cross(P).tolist() == brute_force_crossings(P), k


def test_crossing_test_of_a_long_outline_is_bounded():
    """20000 points: n²/2 = 2e8 pairs (over 3 GB of index arrays) for the old test; the sweep needs a few MB."""
    t = np.linspace(0, 2 * np.pi, 20000, endpoint=False)
    P = np.c_[np.cos(t), np.sin(t)]
    P[5000] = [0.0, -1.5]  # one spike crosses the far side
    tracemalloc.start()
    pairs = segments_cross(P)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert len(pairs) > 0 and peak < 100e6, peak


@pytest.mark.parametrize("scale, limit", [(60, "max_outline_points"), (6, "max_part_faces")])
def test_oversized_strokes_are_refused_before_any_work(scale, limit):
    """The real animal stroke blown up: refused at once with the limit's name; the model is unchanged."""
    m = RiggedModel()
    m.add_part(stroke_of("worm"))
    before = m.operations
    P = np.asarray(stroke_of("animal"))
    big = ((P - P.mean(0)) * scale + P.mean(0)).tolist()
    t = time.perf_counter()
    with pytest.raises(InputError, match=limit):
        m.add_part(big)
    assert time.perf_counter() - t < 5.0
    assert m.operations == before and len(m.parts) == 1


def test_limits_are_parameters():
    P = np.asarray(stroke_of("animal"))
    big = ((P - P.mean(0)) * 3 + P.mean(0)).tolist()  # about 9 times the animal's area
    small = SketchParams(max_part_faces=20_000)
    with pytest.raises(InputError, match="max_part_faces"):
        RiggedModel(params=small).add_part(big)
    m = RiggedModel(params=SketchParams(max_parts=2))
    m.add_part(stroke_of("worm"))
    m.add_part(stroke_of("star"))
    with pytest.raises(InputError, match="max_parts"):
        m.add_part(stroke_of("hand"))
    assert len(m.parts) == 2


def test_undo_depth_is_bounded_and_the_log_is_kept():
    m = RiggedModel(params=SketchParams(max_undo=2))
    for name in ("worm", "star", "hand"):
        m.add_part(stroke_of(name))
    assert m.undo() and m.undo() and not m.undo()
    assert len(m.parts) == 1 and [op["op"] for op in m.operations] == ["add_part"]
    assert m.redo() and m.redo() and len(m.operations) == 3


def test_clear_is_undoable_and_replays():
    m = RiggedModel()
    m.add_part(stroke_of("worm"))
    V = m.mesh.V.copy()
    assert m.clear() and not m.parts
    assert not m.clear()  # nothing more to clear: nothing recorded
    assert m.undo() and np.array_equal(m.mesh.V, V)
    m.redo()
    again = replay(json.loads(dumps_session(m.to_session())))
    assert not again.parts and again.undo() and np.array_equal(again.mesh.V, V)


@pytest.mark.parametrize("op, match", [
    ({"op": "merge", "part": "0", "target": 1}, "integer"),
    ({"op": "merge", "part": 0, "target": True}, "integer"),
    ({"op": "merge", "part": 0.0, "target": 1}, "integer"),
    ({"op": "collapse_bone", "bone": "1"}, "integer"),
    ({"op": "move_joint", "joint": False, "position": [0, 0, 0]}, "integer"),
    ({"op": "add_part", "stroke": [[300, 300], [500, 260], [520, 340], [310, 350]], "view": {"quat": [0, 0, 1]}}, "quat"),
    ({"op": "add_part", "stroke": [[300, 300], [500, 260], [520, 340], [310, 350]], "view": {"quat": ["a"] * 4}}, "quat"),
    ({"op": "add_part", "stroke": [[1e300, 0], [0, 1e300], [-1e300, 0]]}, "coordinates"),
    ({"op": "split_bone", "bone": 0, "t": 1e-300}, "too close to an end"),
])
def test_session_operations_are_checked_strictly(op, match):
    m = RiggedModel()
    m.add_part(stroke_of("worm"))
    m.add_part(stroke_of("star"))
    before = m.operations
    with pytest.raises(InputError, match=match):
        m.apply(op)
    assert m.operations == before


def test_a_huge_view_quaternion_is_normalised():
    m = RiggedModel()
    m.add_part(stroke_of("worm"), view={"quat": [0, 1e300, 0, 1e300]})  # a 180-degree-free 90-degree yaw
    assert np.isfinite(m.mesh.V).all()


def test_session_files_not_utf8_or_nested_are_input_errors(tmp_path):
    f = tmp_path / "latin1.json"
    f.write_bytes('{"version": 1, "operations": [{"op": "caf\xe9"}]}'.encode("latin-1"))
    with pytest.raises(InputError, match="latin1.json"):
        load_session(f)
    f = tmp_path / "deep.json"
    f.write_text('{"version": 1, "operations": ' + "[" * 100_000 + "]" * 100_000 + "}")
    with pytest.raises(InputError, match="nested too deeply"):
        load_session(f)


def test_imported_weights_are_saved_sparse_and_replay_exactly():
    """A real rig's heat weights are mostly zero: the session stores the non-zero entries, bit for bit."""
    from rigkit.io import read_mesh, read_tgf
    from tests.conftest import EXAMPLES

    m = RiggedModel()
    m.add_rig(read_mesh(EXAMPLES / "creature.obj"), read_tgf(EXAMPLES / "creature.tgf"))
    data = m.to_session()
    W = data["operations"][0]["W"]
    assert isinstance(W, dict) and len(W["values"]) < 0.3 * W["shape"][0] * W["shape"][1]
    again = replay(json.loads(dumps_session(data)))
    assert np.array_equal(again.W, m.W) and np.array_equal(again.mesh.V, m.mesh.V)
    for bad in ({"shape": [2, 2], "rows": [5], "cols": [0], "values": [1.0]},
                {"shape": [2, 2], "rows": [0], "cols": [0]},
                {"shape": [10**6, 10**6], "rows": [], "cols": [], "values": []},
                {"shape": [2, True], "rows": [], "cols": [], "values": []}):
        op = dict(data["operations"][0], W=bad)
        with pytest.raises(InputError, match="import_rig W"):
            RiggedModel().apply(op)
