"""The pose survives editing; delete, duplicate and mirror are undoable and round-trip through session files."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.core.transforms import axis_angle_quat
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.session import dumps_session, loads_session, replay
from tests.sketch.conftest import capsule_stroke

BODY = capsule_stroke((180, 300), (620, 300), 50)
LEG = capsule_stroke((420, 330), (420, 520), 28)
TAIL = capsule_stroke((640, 120), (760, 120), 30)


def _q(angle, axis=(0, 0, 1.0)):
    return axis_angle_quat(list(axis), angle).tolist()


def _posed_model():
    m = RiggedModel((800, 600))
    m.add_part(BODY)
    m.split_bone(0)
    m.add_part(LEG)
    m.pose([[0, _q(0.3)], [1, _q(-0.5)], [2, _q(0.4, (1, 0, 0))]])
    return m


def _bone_rotation(m, part, local):
    off = sum(p.skeleton.n_bones for p in m.parts[:part])
    return m.current_pose()[off + local]


def test_pose_survives_add_part_split_and_new_ops():
    m = _posed_model()
    before = m.current_pose()
    m.add_part(TAIL)
    np.testing.assert_array_equal(m.current_pose()[: len(before)], before)
    np.testing.assert_array_equal(m.current_pose()[len(before):], [[0, 0, 0, 1.0]] * m.parts[2].skeleton.n_bones)
    # split: the posed shape of the bones does not change
    J0 = m.posed_joints()
    n0 = m.parts[0].skeleton.n_joints
    m.split_bone(1)  # part 0's second bone; the new joint is appended to part 0's joints
    J1 = m.posed_joints()
    np.testing.assert_allclose(J1[:n0], J0[:n0], atol=1e-12)  # old joints stay where they were posed
    np.testing.assert_allclose(J1[n0 + 1:], J0[n0:], atol=1e-12)
    m.undo()
    pose = m.current_pose()
    k = m.duplicate_part(1, offset=[40, 0])
    nb1 = m.parts[1].skeleton.n_bones
    np.testing.assert_array_equal(m.current_pose()[-nb1:], pose[2 : 2 + nb1])
    Pd = m.pose(m.current_pose(), record=False)
    off = sum(p.mesh.n_vertices for p in m.parts[:k])
    off1 = m.parts[0].mesh.n_vertices
    n1 = m.parts[1].mesh.n_vertices
    shift = np.array([40 / 400, 0, 0])
    np.testing.assert_allclose(Pd[off:off + n1], Pd[off1:off1 + n1] + shift, atol=1e-12)  # the copy is posed too
    m.delete_part(2)  # the tail
    np.testing.assert_array_equal(m.current_pose(), np.vstack([pose[:2 + nb1], pose[2:2 + nb1]]))


def test_mirror_reflects_shape_and_pose():
    m = _posed_model()
    i = m.mirror_part(1)
    assert i == 2
    a, b = m.parts[1], m.parts[2]
    M = np.diag([-1.0, 1, 1])
    np.testing.assert_allclose(b.mesh.V, a.mesh.V @ M)
    np.testing.assert_array_equal(b.mesh.F, a.mesh.F[:, ::-1])
    vol = lambda p: np.einsum("ij,ij->i", p.mesh.V[p.mesh.F[:, 0]],  # noqa: E731
                              np.cross(p.mesh.V[p.mesh.F[:, 1]], p.mesh.V[p.mesh.F[:, 2]])).sum()
    assert vol(b) > 0 and np.isclose(vol(a), vol(b))  # still outward
    P = m.posed_vertices()
    na = a.mesh.n_vertices
    o1 = m.parts[0].mesh.n_vertices
    np.testing.assert_allclose(P[o1 + na:], P[o1:o1 + na] @ M, atol=1e-12)  # the posed copy is the mirrored pose
    m.mirror_part(0, copy=False)
    np.testing.assert_allclose(m.parts[0].skeleton.C, _posed_model().parts[0].skeleton.C @ M)
    with pytest.raises(InputError):
        m.mirror_part(0, copy="yes")


def test_delete_duplicate_mirror_round_trip_and_undo():
    m = _posed_model()
    m.duplicate_part(1, offset=[-120, 10], view={"yaw": 0, "pitch": 0})
    m.mirror_part(2, view={"yaw": 30})
    m.mirror_part(0, copy=False)
    m.delete_part(1)
    ops = [op["op"] for op in m.operations]
    assert ops[-4:] == ["duplicate_part", "mirror_part", "mirror_part", "delete_part"]
    again = replay(loads_session(dumps_session(m.to_session())))
    assert len(again.parts) == len(m.parts) == 3
    np.testing.assert_array_equal(again.mesh.V, m.mesh.V)
    np.testing.assert_array_equal(again.mesh.F, m.mesh.F)
    np.testing.assert_array_equal(again.W, m.W)
    np.testing.assert_array_equal(again.current_pose(), m.current_pose())
    for _ in range(4):
        m.undo()
    ref = _posed_model()
    np.testing.assert_array_equal(m.mesh.V, ref.mesh.V)
    np.testing.assert_array_equal(m.current_pose(), ref.current_pose())
    with pytest.raises(InputError, match="does not exist"):
        m.delete_part(5)
    with pytest.raises(InputError):
        m.duplicate_part(0, offset=[1, float("nan")])


def test_pose_survives_cut_and_merge():
    m = _posed_model()
    rot_leg = _bone_rotation(m, 1, 0).copy()
    body_pose = m.current_pose()[:2].copy()
    m.merge(1, 0)
    # every bone of the merged part keeps the rotation it had (target's bones first, then the leg's)
    np.testing.assert_array_equal(m.current_pose()[:2], body_pose)
    np.testing.assert_array_equal(m.current_pose()[-1], rot_leg)
    m.undo()
    m.cut([[580, 200], [580, 400]])  # near the right end of the body (the leg is far): its bones cross or stay
    assert len(m.parts) == 3
    # the leg (now the last part) was not cut: its rotation is unchanged
    np.testing.assert_array_equal(m.current_pose()[-1], rot_leg)
    # the body pieces keep the body bones' rotations
    rots = {tuple(q) for q in np.round(m.current_pose()[:-1], 12)}
    assert {tuple(q) for q in np.round(body_pose, 12)} <= rots | {(0.0, 0.0, 0.0, 1.0)}
    assert any(tuple(q) in rots for q in np.round(body_pose, 12))


def _to_px(X):
    return np.column_stack([X[:, 0] * 400 + 400, 300 - X[:, 1] * 400])


def test_cut_is_drawn_over_the_posed_model():
    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((200, 300), (600, 300), 40))
    sk = m.parts[0].skeleton
    assert sk.n_bones == 1
    m.pose([[0, _q(np.pi / 2)]])  # the capsule now stands up from its root joint
    J = _to_px(m.posed_joints())
    root, tip = J[sk.tree.BE[0, 0]], J[sk.tree.BE[0, 1]]
    mid = 0.5 * (root + tip)
    d = (tip - root) / np.linalg.norm(tip - root)
    perp = np.array([-d[1], d[0]])
    m.cut([(mid - 120 * perp).tolist(), (mid + 120 * perp).tolist()])
    assert len(m.parts) == 2
    # in the rest shape the cut is across the middle of the bone, not where the stroke lies at rest
    Cr = _to_px(sk.C)
    rest_mid = 0.5 * (Cr[0] + Cr[1])
    xs = sorted([_to_px(p.mesh.V)[:, 0].min(), _to_px(p.mesh.V)[:, 0].max()] for p in m.parts)
    assert abs(xs[0][1] - rest_mid[0]) < 10 and abs(xs[1][0] - rest_mid[0]) < 10
    # both pieces keep the rotation: the posed pieces are where the posed capsule was cut
    P = _to_px(m.posed_vertices())
    side = (P - mid) @ d
    assert (np.abs(side) > 3).mean() > 0.9


def test_merge_drops_onto_the_posed_target():
    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((200, 300), (600, 300), 45))
    sk = m.parts[0].skeleton
    m.pose([[0, _q(np.pi / 2)]])
    J = _to_px(m.posed_joints())
    root, tip = J[sk.tree.BE[0, 0]], J[sk.tree.BE[0, 1]]
    mid = 0.5 * (root + tip)
    # a horizontal leg drawn sticking out of the middle of the (posed, upright) body
    leg = capsule_stroke(mid + [10, 0], mid + [160, 0], 22)
    m.add_part(leg)
    shown = _to_px(m.posed_vertices()[m.parts[0].mesh.n_vertices:])
    far = shown[np.argmax(shown[:, 0])]
    k = m.merge(1, 0)
    P = _to_px(m.posed_vertices())
    got = P[np.argmax(P[:, 0])]
    assert np.linalg.norm(got - far) < 12, (got, far)  # the leg stays where it was dropped on the posed body
    assert m.parts[k].skeleton.n_bones == 3  # joined at the middle of the body bone, which was split
