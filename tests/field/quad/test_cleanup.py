"""Valence clean-up by edge rotations (:mod:`rigkit.field.quad.cleanup`)."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core.params import ParamError
from rigkit.field import compute_rig_field
from rigkit.field.quad import QuadParams, quad_mesh
from rigkit.field.quad.base import polygon_defects
from rigkit.field.quad.cleanup import irregularity, rotate_edges
from rigkit.field.quad.metrics import corner_measures
from rigkit.io import read_dmat, read_mesh, read_tgf
from tests.field.quad.test_quad_mesh import check_valid
from tests.field.quad.test_tjoin import cube_grid


def edge_keys(QF, n):
    a, b = QF.ravel(), np.roll(QF, -1, axis=1).ravel()
    return set((np.minimum(a, b) * n + np.maximum(a, b)).tolist())


def rotated_cube(end_y=(0.8, 2.2)):
    """A 4x4-per-side cube grid with the edge (2,1)-(2,2) of its top face rotated to (1,1)-(3,2).

    The edge's ends drop to valence 3, the new diagonal's ends rise to 5: 4
    irregular vertices beside the cube's 8 corners. The ends sit at
    ``y = end_y`` (outward, so that every quad stays convex).
    """
    X, QF = cube_grid(4)
    vid = {tuple(p): i for i, p in enumerate(X.astype(int).tolist())}
    p = {k: vid[(x, y, 4)] for k, (x, y) in {"a": (1, 1), "u": (2, 1), "b": (3, 1), "c": (1, 2), "v": (2, 2),
                                              "d": (3, 2)}.items()}
    old = [{p["a"], p["u"], p["v"], p["c"]}, {p["u"], p["b"], p["d"], p["v"]}]
    rows = [i for i, q in enumerate(QF.tolist()) if set(q) in old]
    QF[rows[0]] = [p["a"], p["u"], p["b"], p["d"]]  # counter-clockwise seen from +z
    QF[rows[1]] = [p["d"], p["v"], p["c"], p["a"]]
    X[p["u"], 1], X[p["v"], 1] = end_y
    return X, QF, p


def test_one_rotation_removes_the_four_irregular_vertices_it_made():
    X, QF, p = rotated_cube()
    n = len(X)
    val = np.bincount(QF.ravel(), minlength=n)
    assert np.count_nonzero(val != 4) == 12 and irregularity(QF, n) == 12
    assert corner_measures(X, QF)[1].min() > 0  # the hand-made mesh is valid
    QF2, rotated = rotate_edges(X, QF)
    val2 = np.bincount(QF2.ravel(), minlength=n)
    assert rotated == 1
    assert np.count_nonzero(val2 != 4) == 8 and irregularity(QF2, n) == 8  # only the cube's corners
    assert min(p["u"], p["v"]) * n + max(p["u"], p["v"]) in edge_keys(QF2, n)  # the edge is back
    d = polygon_defects(QF2, n)
    assert d["open_edges"] == d["duplicate_edges"] == d["pinched_vertices"] == 0
    assert len(QF2) == len(QF) and corner_measures(X, QF2)[1].min() > 0
    assert rotate_edges(X, QF2)[1] == 0  # nothing left that lowers the irregularity


def test_a_rotation_that_would_fold_a_quad_is_not_taken():
    # the end u pushed past v: the rotation back would make the quad (a, u, v, c) fold over itself
    X, QF, p = rotated_cube(end_y=(2.4, 2.2))
    X[p["u"], 0] = 2.0
    QF2, rotated = rotate_edges(X, QF)
    assert rotated == 0 and np.array_equal(QF2, QF)


def test_an_open_quad_mesh_is_refused():
    X, QF = cube_grid(2)
    with pytest.raises(ValueError, match="closed"):
        rotate_edges(X, QF[1:])


def test_valence_cleanup_is_validated():
    with pytest.raises(ParamError, match="valence_cleanup"):
        QuadParams(valence_cleanup=-1).validate()


@pytest.fixture(scope="module")
def arm_field(data_dir):
    d = data_dir / "rigs" / "arm"
    mesh, skel = read_mesh(d / "arm.obj"), read_tgf(d / "arm.tgf")
    return mesh, compute_rig_field(mesh, skel, W=read_dmat(d / "arm-weights.dmat"))


@pytest.mark.parametrize("how", ["tjoin", "split"])
def test_cleanup_on_the_arm_keeps_every_guarantee_and_lowers_the_irregularity(arm_field, how):
    # on the split no single rotation lowers the irregularity (a valence-4 edge point sits between any
    # two irregular vertices): what it removes there comes from the two-step moves
    mesh, field = arm_field
    off = quad_mesh(mesh, field.raw, QuadParams(faces=2500, pure_quad=how, valence_cleanup=0))
    on = quad_mesh(mesh, field.raw, QuadParams(faces=2500, pure_quad=how, valence_cleanup=20))
    check_valid(on, 2500)  # closed, manifold, pure quad, none inverted, no valence 2
    assert len(on.QF) == len(off.QF)  # the same extraction, the same quads
    assert irregularity(on.QF, len(on.V)) < irregularity(off.QF, len(off.V))
    assert on.stats["irregular_vertices"] <= off.stats["irregular_vertices"]
    assert "cleanup" in on.timings and "cleanup" not in off.timings
