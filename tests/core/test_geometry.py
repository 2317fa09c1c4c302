"""core.geometry: edge lengths, areas, point-segment distances and winding numbers against independent computations."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from rigkit.core.geometry import face_areas, mean_edge_length, point_segment_distances, winding_number
from rigkit.core.transforms import axis_angle_quat, quat_to_matrix


def cube():
    b = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
    return np.asarray(b.vertices), np.asarray(b.faces, dtype=np.int64)


def test_mean_edge_length_counts_every_face_edge():
    s = trimesh.creation.icosphere(subdivisions=1)
    V, F = np.asarray(s.vertices), np.asarray(s.faces)
    lengths = [np.linalg.norm(V[f[(k + 1) % 3]] - V[f[k]]) for f in F for k in range(3)]
    assert mean_edge_length(V, F) == pytest.approx(np.mean(lengths), rel=1e-14)
    # Scaling scales it; it does not depend on the vertex order within a face.
    assert mean_edge_length(3 * V, F) == pytest.approx(3 * mean_edge_length(V, F), rel=1e-14)
    assert mean_edge_length(V, np.roll(F, 1, axis=1)) == pytest.approx(mean_edge_length(V, F), rel=1e-14)


def test_face_areas_sum_to_the_surface_area_and_ignore_rotations():
    V, F = cube()
    A = face_areas(V, F)
    assert A.shape == (len(F),) and A.sum() == pytest.approx(24.0, rel=1e-14)
    R = quat_to_matrix(axis_angle_quat([1.0, 2, 3], 0.7))
    np.testing.assert_allclose(face_areas(V @ R.T + 5, F), A, rtol=1e-12)


def test_point_segment_distances_match_brute_force():
    rng = np.random.default_rng(1)
    P = rng.normal(size=(40, 3))
    A = rng.normal(size=(6, 3))
    B = A + rng.normal(size=(6, 3))
    B[5] = A[5]  # a zero-length segment is its point
    D, T = point_segment_distances(P, A, B)
    assert D.shape == T.shape == (40, 6)
    assert (T >= 0).all() and (T <= 1).all()
    s = np.linspace(0.0, 1.0, 20001)
    for j in range(6):
        pts = A[j] + s[:, None] * (B[j] - A[j])  # the segment, densely sampled
        brute = np.linalg.norm(P[:, None, :] - pts[None], axis=2)
        np.testing.assert_allclose(D[:, j], brute.min(axis=1), atol=2e-4 * np.linalg.norm(B[j] - A[j]) + 1e-12)
        closest = A[j] + T[:, j, None] * (B[j] - A[j])
        np.testing.assert_allclose(np.linalg.norm(P - closest, axis=1), D[:, j], atol=1e-9)
    np.testing.assert_allclose(D[:, 5], np.linalg.norm(P - A[5], axis=1), atol=1e-9)


def test_winding_number_of_a_closed_cube_is_one_inside_and_zero_outside():
    V, F = cube()
    inside = np.array([[0.0, 0, 0], [0.9, -0.9, 0.5], [0.999999, 0, 0]])  # the last one 1e-6 from a face
    outside = np.array([[3.0, 0, 0], [1.000001, 0, 0], [0, 0, -5]])
    np.testing.assert_allclose(winding_number(V, F, inside), 1.0, atol=1e-9)
    np.testing.assert_allclose(winding_number(V, F, outside), 0.0, atol=1e-9)
    # Reversed orientation flips the sign.
    np.testing.assert_allclose(winding_number(V, F[:, ::-1], inside), -1.0, atol=1e-9)
    assert winding_number(V, F, np.zeros((0, 3))).shape == (0,)
    assert winding_number(V, F, [0.0, 0, 0]).shape == (1,)  # one point


def test_winding_number_of_an_open_hemisphere_at_its_centre_is_one_half():
    s = trimesh.creation.icosphere(subdivisions=4)
    V, F = np.asarray(s.vertices), np.asarray(s.faces)
    # Faces entirely in z >= 0: an open hemisphere of the unit sphere (its
    # rim is a polygon slightly above z = 0).
    upper = F[(V[F][:, :, 2] >= -1e-12).all(axis=1)]
    w = winding_number(V, upper, [[0.0, 0, 0]])[0]
    assert 0.45 < w < 0.5  # half the sphere's solid angle, minus the sliver under the rim
    assert winding_number(V, upper, [[0.0, 0, 0.5]])[0] > w  # more of it covers a point higher up
