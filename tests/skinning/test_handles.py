"""Capsule handles for deep bones (rigkit.skinning.handles): where they may constrain, and when they run."""

from __future__ import annotations

import igl
import numpy as np
import pytest

from rigkit.core.geometry import mean_edge_length, point_segment_distances
from rigkit.io import read_mesh, read_tgf
from rigkit.skinning.bbw import tetrahedralize_with_bones
from rigkit.skinning.handles import (
    CAPSULE_MAX,
    CAPSULE_MIDDLE,
    CAPSULE_SURFACE_GAP,
    capsule_vertices,
    grow_deep_handles,
    tet_bone_geometry,
)


@pytest.fixture(scope="module")
def elephant_tets(data_dir):
    mesh = read_mesh(data_dir / "rigs/elephant/elephant.obj")
    sk = read_tgf(data_dir / "rigs/elephant/elephant.tgf")
    TV, TT, b, bc, _ = tetrahedralize_with_bones(mesh, sk)
    A, B = sk.C[sk.BE[:, 0]], sk.C[sk.BE[:, 1]]
    return mesh, TV, b, bc, A, B


def test_capsules_stay_away_from_joints_and_surface(elephant_tets):
    """Even at the largest scale on every bone at once, a capsule vertex is an interior, unconstrained
    tet vertex nearest to its bone, projects onto the middle of the bone (not within CAPSULE_MIDDLE of its
    length of either joint) and keeps 2 edge lengths and a quarter of the local depth from the surface."""
    mesh, TV, b, bc, A, B = elephant_tets
    n = mesh.n_vertices
    usable = np.ones(len(TV), bool)
    usable[:n] = False
    usable[b] = False
    geo = tet_bone_geometry(TV, mesh, A, B)
    sel = capsule_vertices(geo, np.full(len(A), CAPSULE_MAX), usable)
    idx = np.flatnonzero(sel)
    assert idx.size > 50  # the elephant's interior has room for capsules
    assert (idx >= n).all() and not np.isin(idx, b).any()
    # Independent checks of the geometry.
    D, T = point_segment_distances(TV[idx], A, B)
    j = geo.bone[idx]
    rows = np.arange(idx.size)
    assert (D[rows, j] <= D.min(axis=1) + 1e-12).all()
    L = np.linalg.norm(B - A, axis=1)[j]
    for end in (A, B):
        assert (np.linalg.norm(TV[idx] - end[j], axis=1) >= CAPSULE_MIDDLE * L - 1e-9).all()
    tree = igl.AABB()
    tree.init(mesh.V, mesh.F)
    clearance = np.sqrt(np.asarray(tree.squared_distance(mesh.V, mesh.F, TV[idx])[0]).ravel())
    assert clearance.min() >= CAPSULE_SURFACE_GAP * mean_edge_length(mesh.V, mesh.F)
    P = A[j] + T[rows, j][:, None] * (B[j] - A[j])
    depth = np.sqrt(np.asarray(tree.squared_distance(mesh.V, mesh.F, P)[0]).ravel())
    assert (clearance >= (1 - CAPSULE_MAX) * depth - 1e-9).all()
    t = T[rows, j]
    assert (D[rows, j] <= CAPSULE_MAX * 4 * t * (1 - t) * depth + 1e-9).all()  # tapers to 0 at the joints
    # No scale, no capsule; a bone without scale gets no vertex.
    assert not capsule_vertices(geo, np.zeros(len(A)), usable).any()
    one = np.zeros(len(A))
    one[1] = CAPSULE_MAX
    assert set(geo.bone[capsule_vertices(geo, one, usable)].tolist()) == {1}


def test_no_capsule_when_every_bone_dominates():
    """Nothing is solved again and the weights come back as they were."""
    W = np.array([[0.9, 0.1], [0.2, 0.8], [0.5, 0.5]])

    def fail(*_):
        raise AssertionError("solved again")

    out, report = grow_deep_handles(fail, fail, W, np.array([0, 1]), np.eye(2), fail, np.ones(3, bool), np.array([0, 1]))
    assert out is W
    assert report["capsule_bones"] == {} and report["capsule_rounds"] == 0 and report["still_nowhere"] == []
