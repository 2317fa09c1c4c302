"""Bounded biharmonic weights: pipeline, reference agreement with libigl, bad input."""

from __future__ import annotations

import igl
import numpy as np
import pytest
import trimesh

from rigkit.core import InputError, Mesh, Skeleton
from rigkit.io import read_mesh, read_tgf
from rigkit.skinning import bbw_solve, bbw_weights, compute_weights, tetrahedralize_with_bones
from rigkit.core.geometry import winding_number


def _decimated(path, faces):
    m = read_mesh(path)
    U, G, _, _ = igl.decimate(m.V, m.F, faces)
    return Mesh(U, G, source=f"{path} (decimated)")


@pytest.fixture(scope="module")
def small_arm(data_dir):
    return _decimated(data_dir / "rigs/arm/arm.obj", 1500), read_tgf(data_dir / "rigs/arm/arm.tgf")


def test_tet_mesh_keeps_surface_and_control_points(small_arm):
    mesh, sk = small_arm
    TV, TT, b, bc, _ = tetrahedralize_with_bones(mesh, sk)
    n = mesh.n_vertices
    assert np.array_equal(TV[:n], mesh.V)  # surface vertices first, bit for bit
    assert np.unique(TT).size == len(TV)  # every vertex is used
    # Tets positively oriented or consistently negative: all volumes non-zero.
    a, b1, c, d = (TV[TT[:, k]] for k in range(4))
    vol = np.einsum("ij,ij->i", b1 - a, np.cross(c - a, d - a)) / 6
    assert (np.abs(vol) > 0).all()
    # Boundary faces of the tet mesh are exactly the input triangles (switch Y).
    faces = np.sort(np.concatenate([TT[:, [0, 1, 2]], TT[:, [0, 1, 3]], TT[:, [0, 2, 3]], TT[:, [1, 2, 3]]]), axis=1)
    u, cnt = np.unique(faces, axis=0, return_counts=True)
    assert set(map(tuple, u[cnt == 1])) == set(map(tuple, np.sort(mesh.F, axis=1)))
    # Constrained vertices lie on their bone and are one-hot.
    assert (bc.sum(1) == 1).all() and set(np.unique(bc)) <= {0.0, 1.0}
    A, B = sk.C[sk.BE[:, 0]], sk.C[sk.BE[:, 1]]
    j = np.argmax(bc, 1)
    p = TV[b]
    t = np.einsum("ij,ij->i", p - A[j], B[j] - A[j]) / np.einsum("ij,ij->i", B[j] - A[j], B[j] - A[j])
    np.testing.assert_allclose(A[j] + t[:, None] * (B[j] - A[j]), p, atol=1e-12)
    assert (b >= n).all()


def test_solver_agrees_with_libigl_bbw(small_arm):
    mesh, sk = small_arm
    TV, TT, b, bc, _ = tetrahedralize_with_bones(mesh, sk)
    W, stats = bbw_solve(TV, TT, b, bc)
    assert stats["converged"]
    Wi = np.asarray(igl.bbw(TV, TT, b, bc))
    assert np.abs(W - Wi).max() < 1e-4
    assert W.min() >= 0 and W.max() <= 1
    np.testing.assert_array_equal(W[b], bc)
    # Per-bone BBW is only nearly a partition of unity before normalisation
    # (the bounds act on each bone separately); bbw_weights then scales rows.
    assert np.abs(W.sum(1) - 1).max() < 1e-3


def test_worker_processes_give_the_weights_of_the_serial_solver(small_arm):
    mesh, sk = small_arm
    TV, TT, b, bc, _ = tetrahedralize_with_bones(mesh, sk)
    W1, s1 = bbw_solve(TV, TT, b, bc, workers=1)
    W2, s2 = bbw_solve(TV, TT, b, bc, workers=2)
    # Same steps; only BLAS summation order (1 thread vs 2) may differ.
    assert s1["iterations"] == s2["iterations"]
    np.testing.assert_allclose(W2, W1, atol=1e-9)


def test_early_stop_stays_close_to_the_fully_converged_weights(small_arm):
    mesh, sk = small_arm
    TV, TT, b, bc, _ = tetrahedralize_with_bones(mesh, sk)
    W0, s0 = bbw_solve(TV, TT, b, bc, xtol=0.0, workers=1)
    W1, s1 = bbw_solve(TV, TT, b, bc, workers=1)  # default xtol
    assert s0["converged"] and s1["converged"]
    assert sum(s1["iterations"]) <= sum(s0["iterations"])
    assert np.abs(W1 - W0).max() < 1e-4


def test_weights_are_a_partition_of_unity(small_arm):
    mesh, sk = small_arm
    r = compute_weights(mesh, sk, method="bbw")
    assert r.method == "bbw" and r.W.shape == (mesh.n_vertices, sk.n_bones)
    assert np.abs(r.W.sum(1) - 1).max() < 1e-12
    assert r.W.min() >= 0 and r.W.max() <= 1
    assert set(np.argmax(r.W, 1)) == set(range(sk.n_bones))
    assert r.timings["tetrahedralize"] > 0 and r.timings["solve"] > 0
    assert r.info["tet_vertices"] > mesh.n_vertices
    d = r.to_dict()
    assert d["max_partition_error"] < 1e-12 and d["unreached_vertices"] == 0


def test_open_mesh_is_rejected_naming_the_boundary():
    s = trimesh.creation.icosphere(subdivisions=2)
    mesh = Mesh(s.vertices, s.faces[:-3], source="open.obj")
    sk = Skeleton([[-0.5, 0, 0], [0.5, 0, 0]], [[0, 1]])
    with pytest.raises(InputError, match="boundary") as e:
        bbw_weights(mesh, sk)
    assert "open.obj" in str(e.value) and "BBW" in str(e.value)


def test_bone_outside_the_mesh_is_an_input_error():
    s = trimesh.creation.icosphere(subdivisions=2)
    mesh = Mesh(s.vertices, s.faces)
    sk = Skeleton([[-0.5, 0, 0], [0.5, 0, 0], [3.0, 0, 0], [4.0, 0, 0]], [[0, 1], [2, 3]])
    with pytest.raises(InputError, match="bone 1 lies outside the mesh"):
        bbw_weights(mesh, sk)


def test_joint_outside_the_mesh_warns_and_weights_stay_valid(data_dir):
    # The elephant's joints 6 and 19 (0-based) are outside its surface.
    mesh = _decimated(data_dir / "rigs/elephant/elephant.obj", 2000)
    sk = read_tgf(data_dir / "rigs/elephant/elephant.tgf")
    assert (winding_number(mesh.V, mesh.F, sk.C[[6, 19]]) < 0.5).all()
    r = bbw_weights(mesh, sk)
    outside = [w for w in r.warnings if "outside the mesh" in w]
    assert outside and "6" in outside[0] and "19" in outside[0]
    assert np.abs(r.W.sum(1) - 1).max() < 1e-12
    assert r.W.min() >= 0 and r.W.max() <= 1 and np.isfinite(r.W).all()


def test_skeleton_entirely_outside_is_an_input_error():
    s = trimesh.creation.icosphere(subdivisions=2)
    mesh = Mesh(s.vertices, s.faces)
    sk = Skeleton([[3.0, 0, 0], [4.0, 0, 0]], [[0, 1]])
    with pytest.raises(InputError, match="no bone of the skeleton lies inside"):
        bbw_weights(mesh, sk)


def test_tail_truncation_keeps_the_fully_converged_weights(small_arm):
    """Fixing the near-zero tail of the free weights only shrinks the systems: the KKT test still decides the end."""
    mesh, sk = small_arm
    TV, TT, b, bc, _ = tetrahedralize_with_bones(mesh, sk)
    W0, s0 = bbw_solve(TV, TT, b, bc, xtol=0.0, tail=0.0, workers=1)
    W1, s1 = bbw_solve(TV, TT, b, bc, xtol=0.0, tail=1e-4, workers=1)  # a tail 100x the default
    assert s0["converged"] and s1["converged"]
    assert np.abs(W1 - W0).max() < 1e-5


def test_kkt_residual_measures_how_far_from_optimal(small_arm):
    mesh, sk = small_arm
    TV, TT, b, bc, _ = tetrahedralize_with_bones(mesh, sk)
    W, s = bbw_solve(TV, TT, b, bc, xtol=0.0, workers=1)
    assert len(s["kkt_residual"]) == sk.n_bones and max(s["kkt_residual"]) < 1e-5
    _, s2 = bbw_solve(TV, TT, b, bc, xtol=0.0, max_iter=1, workers=1)  # one step: not optimal yet
    assert not s2["converged"] and max(s2["kkt_residual"]) > 100 * max(s["kkt_residual"])
