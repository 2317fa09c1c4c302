"""Posing: forward kinematics, LBS and DQS against closed-form expectations."""

import numpy as np
import pytest

from rigkit.core import InputError, Mesh, Skeleton
from rigkit.io import read_dmat, read_mesh, read_tgf
from rigkit.core.transforms import axis_angle_quat, matrix_to_quat, quat_mul, quat_to_matrix
from rigkit.skinning.deform import dqs, forward_kinematics, lbs, pose_vertices, posed_joints, read_pose
from tests.conftest import DATA

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])


def cylinder(n_around=32, n_along=60, length=2.0, radius=0.25):
    """Closed cylinder along x from 0 to length, capped with a centre vertex per end."""
    t = np.linspace(0, 2 * np.pi, n_around, endpoint=False)
    xs = np.linspace(0, length, n_along)
    ring = np.stack([np.zeros_like(t), radius * np.cos(t), radius * np.sin(t)], 1)
    V = np.concatenate([ring + [x, 0, 0] for x in xs] + [[[0, 0, 0]], [[length, 0, 0]]])
    F = []
    for i in range(n_along - 1):
        for j in range(n_around):
            a, b = i * n_around + j, i * n_around + (j + 1) % n_around
            c, d = a + n_around, b + n_around
            F += [[a, c, b], [b, c, d]]
    c0, c1 = len(V) - 2, len(V) - 1
    last = (n_along - 1) * n_around
    for j in range(n_around):
        F.append([c0, j, (j + 1) % n_around])
        F.append([c1, last + (j + 1) % n_around, last + j])
    return Mesh(V, np.asarray(F))


def volume(V, F):
    return np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6.0


def test_quaternion_matrix_round_trip():
    rng = np.random.default_rng(0)
    q = axis_angle_quat(rng.normal(size=(200, 3)), rng.uniform(0, 2 * np.pi, 200))
    R = quat_to_matrix(q)
    assert np.allclose(np.einsum("bij,bkj->bik", R, R), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(R), 1.0)
    q2 = matrix_to_quat(R)
    assert np.allclose(np.abs(np.einsum("bi,bi->b", q, q2)), 1.0, atol=1e-12)
    # composition agrees with matrix product
    assert np.allclose(quat_to_matrix(quat_mul(q[:100], q[100:])), R[:100] @ R[100:], atol=1e-12)


def test_rest_pose_reproduces_mesh_exactly():
    mesh = read_mesh(DATA / "rigs/arm/arm.obj")
    skel = read_tgf(DATA / "rigs/arm/arm.tgf")
    W = read_dmat(DATA / "rigs/arm/arm-weights.dmat")
    rest = np.tile(IDENTITY, (skel.n_bones, 1))
    for method in ("lbs", "dqs"):
        assert np.abs(pose_vertices(mesh.V, W, skel, rest, method) - mesh.V).max() < 1e-12


def test_single_bone_binding_moves_rigidly():
    mesh = read_mesh(DATA / "rigs/arm/arm.obj")
    skel = read_tgf(DATA / "rigs/arm/arm.tgf")
    W = np.zeros((mesh.n_vertices, skel.n_bones))
    W[:, 2] = 1.0
    rng = np.random.default_rng(1)
    q = axis_angle_quat(rng.normal(size=(skel.n_bones, 3)), rng.uniform(0.2, 1.5, skel.n_bones))
    R, T = forward_kinematics(skel, q)
    for method in (lbs, dqs):
        V2 = method(mesh.V, W, R, T)
        assert np.allclose(V2, mesh.V @ R[2].T + T[2], atol=1e-10)
        # rigid: all pairwise distances kept
        i = rng.integers(0, mesh.n_vertices, (500, 2))
        d0 = np.linalg.norm(mesh.V[i[:, 0]] - mesh.V[i[:, 1]], axis=1)
        d1 = np.linalg.norm(V2[i[:, 0]] - V2[i[:, 1]], axis=1)
        assert np.allclose(d0, d1, atol=1e-10)


def test_forward_kinematics_keeps_joints_connected():
    skel = read_tgf(DATA / "rigs/hand/hand.tgf")
    q = read_pose(DATA / "rigs/hand/hand-pose.dmat", skel.n_bones)
    R, T = forward_kinematics(skel, q)
    tree = skel.tree
    C = skel.C
    for e in range(skel.n_bones):
        p = tree.P[e]
        if p >= 0:  # the child's start joint is where the parent puts it
            head = R[e] @ C[tree.BE[e, 0]] + T[e]
            assert np.allclose(head, R[p] @ C[tree.BE[e, 0]] + T[p], atol=1e-12)
    # bone lengths are preserved
    C2 = posed_joints(skel, R, T)
    L0 = np.linalg.norm(C[tree.BE[:, 1]] - C[tree.BE[:, 0]], axis=1)
    L1 = np.linalg.norm(C2[tree.BE[:, 1]] - C2[tree.BE[:, 0]], axis=1)
    assert np.allclose(L0, L1)
    assert not np.allclose(C2, C)  # the pose actually moves the hand


def test_dqs_keeps_twisted_cylinder_volume_better_than_lbs():
    mesh = cylinder()
    skel = Skeleton(np.array([[0.0, 0, 0], [1.0, 0, 0], [2.0, 0, 0]]), np.array([[0, 1], [1, 2]]))
    x = mesh.V[:, 0]
    w1 = np.clip((x - 0.7) / 0.6, 0, 1)  # smooth blend across the joint at x = 1
    W = np.stack([1 - w1, w1], 1)
    q = np.stack([IDENTITY, axis_angle_quat([1.0, 0, 0], np.radians(150))])
    R, T = forward_kinematics(skel, q)
    v0 = volume(mesh.V, mesh.F)
    loss_lbs = 1 - volume(lbs(mesh.V, W, R, T), mesh.F) / v0
    loss_dqs = 1 - volume(dqs(mesh.V, W, R, T), mesh.F) / v0
    # candy wrapper: LBS collapses the twisted section, DQS keeps it
    assert loss_lbs > 0.15
    assert abs(loss_dqs) < 0.02
    assert abs(loss_dqs) * 10 < loss_lbs


def test_pose_errors():
    skel = read_tgf(DATA / "rigs/arm/arm.tgf")
    with pytest.raises(InputError, match="zero length"):
        forward_kinematics(skel, np.zeros((4, 4)))
    with pytest.raises(InputError, match="NaN"):
        forward_kinematics(skel, np.full((4, 4), np.nan))
    with pytest.raises(InputError, match="3 rotations for 4 bones"):
        forward_kinematics(skel, np.tile(IDENTITY, (3, 1)))
    with pytest.raises(InputError, match="expected 4 x 4 bones"):
        read_pose(DATA / "rigs/hand/hand-pose.dmat", 4)
