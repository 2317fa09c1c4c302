"""Chordal axis, inflation and skeleton checked against closed forms and invariants."""

from __future__ import annotations

import numpy as np

from rigkit.sketch.chordal_axis import CAP, JUNCTION, PIPE, chordal_axis, constrained_delaunay, points_in_polygon
from rigkit.sketch.contour import prepare_outline, resample_closed, segments_cross, signed_area
from rigkit.sketch.inflate import InflateParams, inflate
from rigkit.sketch.skeletonize import skeleton_from_axis


def rectangle(w=400.0, h=60.0, spacing=10.0):
    P = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]])
    return resample_closed(P, spacing)


def test_resample_is_isodistance():
    t = np.linspace(0, 2 * np.pi, 1000, endpoint=False)
    P = np.stack([100 * np.cos(t), 100 * np.sin(t)], 1)
    Q = resample_closed(P, 10.0)
    seg = np.linalg.norm(np.diff(np.vstack([Q, Q[:1]]), axis=0), axis=1)
    assert abs(len(Q) - 2 * np.pi * 100 / 10) <= 1
    assert seg.std() / seg.mean() < 1e-3


def test_cdt_counts_and_classification():
    P = rectangle()
    n = len(P)
    T = constrained_delaunay(P)
    assert len(T) == n - 2  # a triangulated simple polygon
    ax = chordal_axis(P)
    assert len(ax.chords) == n - 3
    assert ax.kind.sum() == 2 * len(ax.chords)  # each chord borders two triangles
    assert set(np.unique(ax.kind)) <= {CAP, PIPE, JUNCTION}
    # the chordal axis is a tree
    assert len(ax.E) == len(ax.X) - 1
    # pipes dominate a long rectangle, and its axis lies on the midline
    assert (ax.kind == PIPE).sum() > 0.8 * len(T)
    mid = np.abs(ax.X[:, 0]) < 150
    assert np.abs(ax.X[mid, 1]).max() < 3.0


def test_pipe_cross_section_is_a_circle():
    """Across a pipe of half-width R the surface is the circle of radius R around the axis."""
    P = rectangle(400, 60)
    ax = chordal_axis(P)
    V, F = inflate(ax, 10.0, InflateParams(remesh_iterations=0))
    mid = np.abs(V[:, 0]) < 100
    r = np.hypot(V[mid, 1], V[mid, 2])
    assert np.abs(r - 30.0).max() < 0.05 * 30.0
    assert abs(V[:, 2].max() - 30.0) < 1.5


def test_skeleton_of_rectangle_is_its_midline():
    ax = chordal_axis(rectangle(400, 60))
    C, BE = skeleton_from_axis(ax)
    assert len(BE) <= 3  # nearly straight: Douglas-Peucker keeps few joints
    assert np.abs(C[:, 1]).max() < 3.0
    assert np.ptp(C[:, 0]) > 300


def test_self_crossing_overshoot_is_repaired():
    t = np.linspace(0, 2 * np.pi * 1.05, 300)  # the pen goes past the start
    P = np.stack([200 * np.cos(t), 100 * np.sin(t) * (1 + 0.1 * t)], 1)
    o = prepare_outline(P, 10.0)
    assert len(segments_cross(o.P)) == 0 and signed_area(o.P) > 0
    assert points_in_polygon(np.zeros((1, 2)), o.P)[0]


def test_figure_eight_outline_is_repaired():
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    P = np.stack([150 * np.sin(t), 100 * np.sin(2 * t)], 1)
    o = prepare_outline(P, 10.0)
    assert o.repaired == "self-intersections"
    assert len(segments_cross(o.P)) == 0
    assert abs(signed_area(o.P)) > 0.9 * 2 * abs(signed_area(P[:100]))  # both lobes kept


def test_self_intersection_check_finds_overlaps():
    from rigkit.sketch.metrics import self_intersections
    from tests.sketch.conftest import built_model

    m = built_model("star").parts[0].mesh
    V, F = m.V, m.F
    assert len(self_intersections(V, F)) == 0
    V2 = np.vstack([V, V + np.array([0.05, 0.0, 0.0])])
    F2 = np.vstack([F, F + len(V)])
    assert len(self_intersections(V2, F2)) > 10


def test_part_drawn_in_a_side_view_faces_that_camera():
    from rigkit.sketch.model import RiggedModel
    from tests.sketch.conftest import capsule_stroke

    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((200, 300), (600, 300), 50), view={"yaw": 90})
    V = m.parts[0].mesh.V
    # yaw 90: camera right = world -z, so the capsule's length runs along z and its depth along x
    ext = np.ptp(V, axis=0)
    assert ext[2] > 0.9 and ext[0] < 0.3 and abs(ext[0] - ext[1]) < 0.05
    C = m.parts[0].skeleton.C
    assert np.abs(C[:, 0]).max() < 1e-9
