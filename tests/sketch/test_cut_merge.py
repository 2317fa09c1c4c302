"""Cut and merge keep the model closed, manifold, a tree, a partition of unity; weights change only near the seam."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree

from rigkit.core.geometry import point_segment_distances, winding_number
from rigkit.sketch.metrics import self_intersections
from rigkit.sketch.model import RiggedModel
from tests.sketch.conftest import capsule_stroke, stroke_of


def check_part(p):
    m = p.mesh
    assert m.is_closed and m.is_edge_manifold and m.euler_characteristic == 2
    assert len(self_intersections(m.V, m.F)) == 0
    sk = p.skeleton
    assert sk.n_joints == sk.n_bones + 1 and len(sk.tree.cycle_bones) == 0 and len(sk.tree.root_joints) == 1
    assert (winding_number(m.V, m.F, sk.C) > 0.5).all()
    assert p.W.min() >= 0
    np.testing.assert_allclose(p.W.sum(axis=1), 1.0, atol=1e-9)


def rows_by_position(before_V, after_V):
    """Pairs of rows of vertices that did not move (matched by exact position)."""
    d, idx = cKDTree(before_V).query(after_V)
    same = d < 1e-12
    return np.flatnonzero(same), idx[same]


@pytest.fixture(scope="module")
def worm_cut():
    m = RiggedModel((800, 600))
    m.add_part(stroke_of("worm"))
    before = m.parts[0]
    m.cut([[400, 100], [400, 500]])
    return before, m


def test_cut_gives_two_valid_parts(worm_cut):
    before, m = worm_cut
    assert len(m.parts) == 2
    for p in m.parts:
        check_part(p)
    # the pieces lie on either side of the plane x = 0 (canvas x = 400)
    xs = sorted(float(p.mesh.V[:, 0].mean()) for p in m.parts)
    assert xs[0] < 0 < xs[1]
    assert sum(p.skeleton.n_bones for p in m.parts) >= before.skeleton.n_bones


def original_bone_of(before, p):
    """For each bone of piece ``p``, the bone of ``before`` it lies on (both ends on that segment)."""
    C0, BE0 = before.skeleton.C, before.skeleton.BE
    D = point_segment_distances(p.skeleton.C, C0[BE0[:, 0]], C0[BE0[:, 1]])[0]  # (joints, old bones)
    return np.array([int(np.argmin(D[a] + D[b])) for a, b in p.skeleton.BE])


def test_cut_changes_weights_only_near_the_seam(worm_cut):
    """Rows without weight on the removed bones are kept exactly; the rest only gain the removed mass."""
    before, m = worm_cut
    for p in m.parts:
        cols = original_bone_of(before, p)
        removed = np.setdiff1d(np.arange(before.skeleton.n_bones), cols)
        ia, ib = rows_by_position(before.mesh.V, p.mesh.V)
        W0 = before.W[ib]
        Wn = p.W[ia]
        untouched = W0[:, removed].sum(axis=1) == 0
        far = np.abs(p.mesh.V[ia, 0]) > 0.6  # 240 canvas px from the cut plane x = 0 (the worm spans 600 px)
        assert far.sum() > 50
        assert untouched[far].all()
        np.testing.assert_allclose(Wn[untouched], W0[untouched][:, cols], atol=1e-12)
        # rows that had weight on removed bones: the kept entries never decrease, the total stays 1
        touched = ~untouched
        assert (Wn[touched] >= W0[touched][:, cols] - 1e-12).all()
        # and every changed row is within that distance of the seam
        changed = np.abs(Wn - W0[:, cols]).max(axis=1) > 1e-6
        assert (np.abs(p.mesh.V[ia[changed], 0]) <= 0.6).all()


def test_cut_keep_larger_and_view():
    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((200, 300), (600, 300), 50))
    m.cut([[500, 100], [500, 500]], keep="larger")
    assert len(m.parts) == 1
    check_part(m.parts[0])
    assert m.parts[0].mesh.V[:, 0].max() < (500 - 400) / 400 + 0.02
    # a cut seen from above (pitch -90: looking down the world y axis) slices along z
    m2 = RiggedModel((800, 600))
    m2.add_part(capsule_stroke((200, 300), (600, 300), 50))
    m2.cut([[100, 300], [700, 300]], view={"yaw": 0, "pitch": -90}, keep="larger")
    V = m2.parts[0].mesh.V
    check_part(m2.parts[0])
    assert min(abs(V[:, 2].max()), abs(V[:, 2].min())) < 0.02  # one half in depth removed


@pytest.fixture(scope="module")
def merged():
    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((150, 300), (450, 300), 45))
    m.add_part(capsule_stroke((480, 300), (650, 200), 30))
    A, B = m.parts
    m.merge(1, 0)
    return A, B, m


def test_merge_gives_one_valid_part(merged):
    A, B, m = merged
    assert len(m.parts) == 1
    p = m.parts[0]
    check_part(p)
    assert p.skeleton.n_bones == A.skeleton.n_bones + B.skeleton.n_bones
    assert p.skeleton.n_joints == A.skeleton.n_joints + B.skeleton.n_joints - 1


def test_merge_changes_weights_only_near_the_seam(merged):
    A, B, m = merged
    p = m.parts[0]
    bA = A.skeleton.n_bones
    ia, ib = rows_by_position(A.mesh.V, p.mesh.V)
    seam_x = (450 - 400) / 400
    far = p.mesh.V[ia, 0] < seam_x - 0.3
    assert far.sum() > 100
    np.testing.assert_allclose(p.W[ia[far], :bA], A.W[ib[far]], atol=1e-6)
    assert np.abs(p.W[ia[far], bA:]).max() <= 1e-6
    # near the seam the weights did change (the new bones reach there)
    near = np.abs(p.mesh.V[:, 0] - seam_x) < 0.05
    assert p.W[near, bA:].max() > 0.1
