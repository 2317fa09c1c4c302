"""Bone heat weights on synthetic meshes: symmetry, visibility fallback, errors."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from rigkit.core import InputError, Mesh, Skeleton
from rigkit.skinning import compute_weights, heat_weights
from rigkit.skinning.heat import heat_sources


def two_bone_cylinder(rings: int = 20, sides: int = 24, half_length: float = 1.0, radius: float = 0.25):
    """A closed cylinder along x, mirror-symmetric about x = 0 (triangulation included).

    Returns the mesh and ``mirror``: vertex ``mirror[i]`` is vertex ``i`` reflected in x.
    """
    xs = np.linspace(-half_length, half_length, 2 * rings + 1)
    th = 2 * np.pi * np.arange(sides) / sides
    ring = np.stack([np.zeros(sides), radius * np.cos(th), radius * np.sin(th)], 1)
    V = np.concatenate([ring + [x, 0, 0] for x in xs] + [[[-half_length, 0, 0]], [[half_length, 0, 0]]])
    nr = len(xs)
    idx = lambda k, j: k * sides + (j % sides)  # noqa: E731
    F = []
    for k in range(nr - 1):
        for j in range(sides):
            a, b, c, d = idx(k, j), idx(k, j + 1), idx(k + 1, j), idx(k + 1, j + 1)
            if k < rings:  # left half: one diagonal ...
                F += [[a, b, d], [a, d, c]]
            else:  # ... right half: its mirror image
                F += [[a, b, c], [b, d, c]]
    left, right = nr * sides, nr * sides + 1
    for j in range(sides):
        F.append([left, idx(0, j + 1), idx(0, j)])
        F.append([right, idx(nr - 1, j), idx(nr - 1, j + 1)])
    mesh = Mesh(V, np.asarray(F))
    mirror = np.concatenate([((nr - 1 - np.arange(nr))[:, None] * sides + np.arange(sides)).ravel(), [right, left]])
    return mesh, mirror


def test_cylinder_fixture_is_a_mirror_symmetric_closed_mesh():
    mesh, mirror = two_bone_cylinder()
    assert mesh.is_closed and mesh.is_edge_manifold
    np.testing.assert_allclose(mesh.V[mirror], mesh.V * [-1, 1, 1], atol=1e-15)
    # The reflected triangles are the same triangle set.
    key = lambda F: set(map(tuple, np.sort(F, axis=1)))  # noqa: E731
    assert key(mirror[mesh.F]) == key(mesh.F)


def test_heat_is_symmetric_about_the_joint():
    mesh, mirror = two_bone_cylinder()
    sk = Skeleton([[-0.9, 0, 0], [0, 0, 0], [0.9, 0, 0]], [[0, 1], [1, 2]])
    r = heat_weights(mesh, sk)
    W = r.W
    # Weights of mirrored vertices swap bones.
    np.testing.assert_allclose(W[mirror, 0], W[:, 1], atol=1e-8)
    np.testing.assert_allclose(W[mirror, 1], W[:, 0], atol=1e-8)
    # And they are not trivial: each end belongs to its bone, the middle ring is shared.
    assert W[mesh.V[:, 0] < -0.5, 0].min() > 0.9
    mid = np.abs(mesh.V[:, 0]) < 1e-12
    np.testing.assert_allclose(W[mid], 0.5, atol=1e-8)
    assert r.unreached_vertices == 0
    assert np.abs(W.sum(1) - 1).max() < 1e-12


def test_a_bone_less_island_is_bound_rigidly_to_its_nearest_bone_and_counted():
    a = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
    b = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
    # Turn B by an arbitrary rotation so no segment passes exactly through an
    # edge of A (ray-triangle tests are not watertight on exact edge hits).
    R = trimesh.transformations.rotation_matrix(0.37, [0.3, 0.5, 0.8])[:3, :3]
    V = np.vstack([a.vertices, b.vertices @ R.T + [3.0, 0.01, 0.02]])
    F = np.vstack([a.faces, b.faces + len(a.vertices)])
    mesh = Mesh(V, F)
    na = len(a.vertices)
    # Two bones inside sphere A only: sphere B's vertices see neither (the
    # segments leave A through its surface).
    sk = Skeleton([[-0.5, 0, 0], [0, 0, 0], [0.5, 0, 0]], [[0, 1], [1, 2]])
    attach, _, nearest = heat_sources(mesh, sk.C[sk.BE[:, 0]], sk.C[sk.BE[:, 1]])
    assert attach[na:].sum() == 0 and attach[:na].any(axis=1).mean() > 0.9
    r = heat_weights(mesh, sk)
    assert (r.rigid_islands, r.island_vertices) == (1, len(b.vertices))
    assert any("bound rigidly" in w for w in r.warnings)
    d = r.to_dict()
    assert (d["rigid_islands"], d["island_vertices"]) == (1, len(b.vertices))
    # Rigid: every vertex of B is weighted 1 on bone 1 (x in [0, 0.5], nearer to B).
    np.testing.assert_array_equal(r.W[na:], np.tile([0.0, 1.0], (len(b.vertices), 1)))
    # Sphere A is weighted by heat: both bones present, smoothly.
    assert 0.2 < r.W[:na, 0].mean() < 0.8
    assert np.abs(r.W.sum(1) - 1).max() < 1e-12 and r.W.min() >= 0 and r.W.max() <= 1


def test_skeleton_outside_the_mesh_is_an_input_error():
    mesh = Mesh(trimesh.creation.icosphere(subdivisions=2).vertices, trimesh.creation.icosphere(subdivisions=2).faces)
    sk = Skeleton([[5.0, 0, 0], [6.0, 0, 0]], [[0, 1]])
    with pytest.raises(InputError, match="no bone"):
        heat_weights(mesh, sk)


def test_point_handles_are_ignored_and_result_dict():
    mesh, _ = two_bone_cylinder(rings=6, sides=12)
    # Joint 3 is on no bone: a point handle; it gets no column.
    sk = Skeleton([[-0.9, 0, 0], [0, 0, 0], [0.9, 0, 0], [0.0, 0.1, 0.0]], [[0, 1], [1, 2]])
    r = compute_weights(mesh, sk, method="heat")
    assert r.W.shape == (mesh.n_vertices, 2)
    d = r.to_dict()
    for k in ("method", "time_s", "min_weight", "max_weight", "max_partition_error", "unreached_vertices"):
        assert k in d
    assert d["method"] == "heat" and d["max_partition_error"] < 1e-12
    assert 0.0 <= d["min_weight"] <= d["max_weight"] <= 1.0


def test_unknown_method_and_bad_parameter():
    mesh, _ = two_bone_cylinder(rings=4, sides=8)
    sk = Skeleton([[-0.9, 0, 0], [0.9, 0, 0]], [[0, 1]])
    with pytest.raises(InputError, match="unknown skinning method"):
        compute_weights(mesh, sk, method="magic")
    with pytest.raises(InputError, match="positive"):
        heat_weights(mesh, sk, c=-1.0)


def test_progress_callback_sees_the_stages():
    mesh, _ = two_bone_cylinder(rings=4, sides=8)
    sk = Skeleton([[-0.9, 0, 0], [0.9, 0, 0]], [[0, 1]])
    seen = []
    r = heat_weights(mesh, sk, progress=seen.append)
    assert seen == ["visibility", "laplacian", "factorize", "solve"]
    assert set(seen) <= set(r.timings)


def test_open_surface_is_accepted():
    """Bone heat needs no closed mesh: an open tube (the cylinder without caps) works."""
    mesh, mirror = two_bone_cylinder(rings=8, sides=16)
    n_side = mesh.n_vertices - 2
    keep = (mesh.F < n_side).all(axis=1)
    tube = Mesh(mesh.V[:n_side], mesh.F[keep])
    assert not tube.is_closed
    sk = Skeleton([[-0.9, 0, 0], [0, 0, 0], [0.9, 0, 0]], [[0, 1], [1, 2]])
    r = heat_weights(tube, sk)
    assert np.abs(r.W.sum(1) - 1).max() < 1e-12
    np.testing.assert_allclose(r.W[mirror[:n_side], 0], r.W[:, 1], atol=1e-8)


def test_vertex_on_no_face_gets_its_nearest_bone():
    mesh, _ = two_bone_cylinder(rings=6, sides=12)
    V = np.vstack([mesh.V, [[0.8, 0.0, 0.0]]])  # a stray point near bone 1
    stray = Mesh(V, mesh.F)
    sk = Skeleton([[-0.9, 0, 0], [0, 0, 0], [0.9, 0, 0]], [[0, 1], [1, 2]])
    r = heat_weights(stray, sk)
    np.testing.assert_allclose(r.W[-1], [0.0, 1.0])
    np.testing.assert_allclose(r.W[:-1], heat_weights(mesh, sk).W, atol=1e-12)
