"""Core types: validation at construction, topology reports, spanning trees."""

import numpy as np
import pytest

from rigkit.core import InputError, Mesh, Rig, Skeleton
from rigkit.core.geometry import winding_number
from rigkit.core.operators import cotmatrix, massmatrix
from rigkit.core.solvers import SingularSystemError, factorize, solve_constrained
from rigkit.io import read_mesh, read_tgf
from tests.conftest import DATA

TET_V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
TET_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def test_closed_tetrahedron_reports():
    m = Mesh(TET_V, TET_F)
    assert m.is_closed and m.is_edge_manifold
    assert m.euler_characteristic == 2
    assert len(m.edges) == 6
    m.require_closed_manifold("test")
    assert np.isclose(m.face_areas.sum(), 1.5 + np.sqrt(3) / 2)


def test_open_mesh_names_boundary():
    m = Mesh(TET_V, TET_F[:3])
    assert not m.is_closed
    assert len(m.boundary_edges) == 3
    with pytest.raises(InputError, match="3 boundary edges"):
        m.require_closed_manifold("BBW")


def test_nonmanifold_edge_detected():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]])
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    m = Mesh(V, F)
    assert not m.is_edge_manifold
    with pytest.raises(InputError, match="more than two faces"):
        m.require_closed_manifold("field")


@pytest.mark.parametrize(
    "V,F,msg",
    [
        (np.array([[0.0, 0, 0], [1, 0, 0], [np.nan, 1, 0]]), [[0, 1, 2]], "non-finite"),
        (TET_V, [[0, 1, 7]], "out of range"),
        (TET_V, [[0, 1, 1]], "repeats a vertex"),
        (np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]]), [[0, 1, 2]], "zero area"),
        (TET_V, [[0, 1, 2], [1, 2, 0]], "duplicate"),
        (np.zeros((0, 3)), [[0, 1, 2]], "no vertices"),
        (TET_V, np.zeros((0, 3), int), "no faces"),
    ],
)
def test_mesh_validation(V, F, msg):
    with pytest.raises(InputError, match=msg):
        Mesh(V, F, source="bad.obj")


def test_error_names_source():
    with pytest.raises(InputError) as exc:
        Mesh(TET_V, [[0, 1, 9]], source="model.obj")
    assert str(exc.value).startswith("model.obj:")


def test_skeleton_validation_and_point_handles():
    C = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [5, 5, 5]])
    s = Skeleton(C, [[0, 1], [1, 2]])
    assert list(s.point_handles) == [3]
    with pytest.raises(InputError, match="only 4 joints"):
        Skeleton(C, [[0, 4]])
    with pytest.raises(InputError, match="zero length"):
        Skeleton(np.array([[0.0, 0, 0], [0, 0, 0]]), [[0, 1]])
    with pytest.raises(InputError, match="itself"):
        Skeleton(C, [[1, 1]])


def test_spanning_tree_of_cycle_and_forest():
    # a square loop 0-1-2-3-0 plus a tail 2-4, and a separate bone 5-6
    C = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 2, 0], [5, 0, 0], [6, 0, 0]])
    BE = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [2, 4], [6, 5]])
    t = Skeleton(C, BE).tree
    assert len(t.root_joints) == 2
    assert len(t.cycle_bones) == 1
    pos = {int(e): i for i, e in enumerate(t.order)}
    assert sorted(pos) == list(range(6))
    for e in range(6):  # parents come first and connect at the start joint
        p = t.P[e]
        if p >= 0:
            assert pos[p] < pos[e]
            assert t.BE[p, 1] == t.BE[e, 0]
        else:
            assert t.BE[e, 0] in t.root_joints
    assert sorted(t.root_joints) == [0, 6]  # 6 starts a bone and ends none; the loop takes its first joint
    assert list(t.flipped) == [False, False, True, True, False, False]  # loop bones point away from root 0


def test_rig_checks_weight_shape():
    m = Mesh(TET_V, TET_F)
    s = Skeleton(np.array([[0.1, 0.1, 0.1], [0.2, 0.2, 0.2]]), [[0, 1]])
    with pytest.raises(InputError, match=r"expected \(4, 1\)"):
        Rig(m, s, np.ones((3, 1)))
    r = Rig(m, s, np.ones((4, 1)))
    idx, w = r.top_influences(4)
    assert idx.shape == (4, 1) and np.allclose(w, 1)


def test_cotmatrix_matches_libigl_and_kills_linear_functions():
    import igl

    mesh = read_mesh(DATA / "rigs/arm/arm.obj")
    L = cotmatrix(mesh.V, mesh.F)
    assert abs(L - igl.cotmatrix(mesh.V, mesh.F)).max() < 1e-10
    assert np.abs(L @ np.ones(mesh.n_vertices)).max() < 1e-10
    M = massmatrix(mesh.V, mesh.F)
    assert np.isclose(M.diagonal().sum(), mesh.face_areas.sum())


def test_winding_number_inside_outside():
    mesh = read_mesh(DATA / "rigs/arm/arm.obj")
    skel = read_tgf(DATA / "rigs/arm/arm.tgf")
    w = winding_number(mesh.V, mesh.F, np.vstack([skel.C, mesh.V.max(0) + 1]))
    assert np.allclose(w[:-1], 1, atol=1e-3) and abs(w[-1]) < 1e-3


def test_solvers_factor_reuse_and_errors():
    import scipy.sparse as sp

    mesh = read_mesh(DATA / "rigs/arm/arm.obj")
    L = cotmatrix(mesh.V, mesh.F)
    A = -L + sp.eye(mesh.n_vertices) * 1e-3
    B = np.random.default_rng(0).normal(size=(mesh.n_vertices, 5))
    for backend in ("cholmod", "superlu"):
        X = factorize(A, backend=backend).solve(B)
        assert np.abs(A @ X - B).max() < 1e-8
    with pytest.raises(SingularSystemError):
        factorize(-L + 0 * sp.eye(mesh.n_vertices), backend="cholmod")  # singular Laplacian
    # harmonic interpolation with two fixed vertices stays within the bounds
    X = solve_constrained(-L, None, np.array([0, 100]), np.array([[0.0], [1.0]]))
    assert X.min() >= -1e-12 and X.max() <= 1 + 1e-12


def test_sample_bones_divides_each_bone_evenly():
    C = np.array([[0.0, 0, 0], [3, 0, 0], [3, 4, 0], [9, 9, 9]])
    sk = Skeleton(C, [[0, 1], [1, 2], [2, 0]])
    P, bone = sk.sample_bones([3, 4, 1])
    assert bone.tolist() == [0, 0, 1, 1, 1]  # k - 1 interior points per bone, none for one segment
    A, B = C[sk.BE[bone, 0]], C[sk.BE[bone, 1]]
    t = np.linalg.norm(P - A, axis=1) / np.linalg.norm(B - A, axis=1)
    np.testing.assert_allclose(t, [1 / 3, 2 / 3, 0.25, 0.5, 0.75], atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(P - A, axis=1) + np.linalg.norm(B - P, axis=1),
                               np.linalg.norm(B - A, axis=1), atol=1e-12)  # on the segment
    assert sk.sample_bones(2)[0].shape == (3, 3)  # one count for all bones
    with pytest.raises(InputError, match="at least 1 segment"):
        sk.sample_bones([2, 0, 2])
