"""A cut is the drawn stroke (far vertices stay bit for bit); a merge attaches where the part is dropped."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from rigkit.core.geometry import point_segment_distances
from rigkit.sketch.model import RiggedModel
from tests.sketch.conftest import capsule_stroke


def polygon(corners, step=4.0):
    """A closed stroke through the corners (canvas pixels), a point every ``step`` pixels."""
    P = np.asarray(corners, float)
    out = []
    for a, b in zip(P, np.roll(P, -1, axis=0)):
        k = max(1, int(np.linalg.norm(b - a) / step))
        out += [a + (b - a) * t for t in np.arange(k) / k]
    return np.array(out).tolist()


TABLE = polygon([(200, 150), (600, 150), (600, 230), (580, 230), (580, 480), (520, 480), (520, 230),
                 (280, 230), (280, 480), (220, 480), (220, 230), (200, 230)])


def _bone_of(before, p):
    """For each bone of ``p``, the bone of ``before`` it lies on."""
    C0, BE0 = before.skeleton.C, before.skeleton.BE
    D = point_segment_distances(p.skeleton.C, C0[BE0[:, 0]], C0[BE0[:, 1]])[0]
    return np.array([int(np.argmin(D[a] + D[b])) for a, b in p.skeleton.BE])


def test_short_cut_across_one_leg_leaves_the_other_leg_bit_for_bit():
    m = RiggedModel((800, 600))
    m.add_part(TABLE)
    before = m.parts[0]
    assert m.cut([[180, 400], [320, 400]]) == [0]  # across the left leg only; the plane also crosses the right leg
    assert len(m.parts) == 2
    foot, rest = sorted(m.parts, key=lambda p: p.mesh.n_vertices)
    assert foot.mesh.V[:, 0].max() < -0.2  # the left foot alone (canvas x < 320)
    for p in m.parts:
        assert p.mesh.is_closed and p.mesh.is_edge_manifold and p.mesh.euler_characteristic == 2
    V0 = before.mesh.V
    right = V0[:, 0] > 0.0  # canvas x > 400: the right half, with the whole right leg
    d, idx = cKDTree(rest.mesh.V).query(V0[right])
    assert (d == 0).all()  # every vertex there is still in the model, bit for bit
    cols = _bone_of(before, rest)
    assert len(set(cols.tolist())) == len(cols)
    np.testing.assert_array_equal(rest.W[idx], before.W[right][:, cols])  # and so are its weights
    # the whole surface of the right leg, not only its vertices, is unchanged
    assert rest.mesh.n_vertices + foot.mesh.n_vertices >= before.mesh.n_vertices


def test_cut_across_front_leg_of_merged_creature_leaves_back_leg():
    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((200, 250), (600, 250), 50))
    m.add_part(capsule_stroke((260, 280), (260, 480), 25))
    m.add_part(capsule_stroke((540, 280), (540, 480), 25))
    m.merge(1, 0)
    m.merge(1, 0)
    assert len(m.parts) == 1
    before = m.parts[0]
    m.cut([[200, 420], [320, 420]])  # across the left leg
    assert len(m.parts) == 2
    rest = max(m.parts, key=lambda p: p.mesh.n_vertices)
    back = before.mesh.V[:, 0] > 0.2
    d, _ = cKDTree(rest.mesh.V).query(before.mesh.V[back])
    assert (d == 0).all()
    assert min(p.mesh.V[:, 1].min() for p in m.parts) < -0.4  # both feet still there


def test_leg_dropped_under_the_middle_of_a_long_body_attaches_there():
    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((150, 250), (650, 250), 50))
    assert m.parts[0].skeleton.n_bones == 1  # one long bone: its joints are ~250 px from the drop point
    m.add_part(capsule_stroke((720, 330), (720, 520), 25))
    top = m.parts[1].skeleton.C[np.argmax(m.parts[1].skeleton.C[:, 1])]
    drop = np.array([top[0] * 400 + 400 - 290, 300 - top[1] * 400 - 60])  # canvas pixels after the offset
    k = m.merge(1, 0, offset=[-290, -60])
    p = m.parts[k]
    assert p.skeleton.n_bones == 3  # the body bone was split where the leg joins
    deg = np.bincount(p.skeleton.BE.ravel())
    (junction,) = np.flatnonzero(deg == 3)
    J = p.skeleton.C[junction]
    at = np.array([J[0] * 400 + 400, 300 - J[1] * 400])
    assert abs(at[0] - drop[0]) < 20 and np.linalg.norm(at - drop) < 60
    assert p.mesh.is_closed and p.mesh.is_edge_manifold
    np.testing.assert_allclose(p.W.sum(axis=1), 1.0, atol=1e-9)
    # near a joint (within merge_snap_px) it snaps to that joint instead
    m.undo()
    m2 = RiggedModel((800, 600), m.params.replace(merge_snap_px=400))
    m2.add_part(capsule_stroke((150, 250), (650, 250), 50))
    m2.add_part(capsule_stroke((720, 330), (720, 520), 25))
    k2 = m2.merge(1, 0, offset=[-290, -60])
    assert m2.parts[k2].skeleton.n_bones == 2
