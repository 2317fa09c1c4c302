"""core.transforms: quaternion and dual quaternion identities on random rotations."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core import InputError
from rigkit.core.transforms import (
    axis_angle_quat,
    dual_quat_from_rigid,
    dual_quat_to_rigid,
    matrix_to_quat,
    quat_conj,
    quat_mul,
    quat_normalize,
    quat_to_matrix,
)


@pytest.fixture(scope="module")
def quats():
    rng = np.random.default_rng(3)
    Q = quat_normalize(rng.normal(size=(500, 4)))
    # Include the awkward ones: half turns (w = 0) about each axis, the identity.
    return np.vstack([Q, [[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]])


def test_quat_to_matrix_gives_rotations(quats):
    R = quat_to_matrix(quats)
    np.testing.assert_allclose(R @ np.swapaxes(R, 1, 2), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-12)


def test_matrix_to_quat_round_trip_up_to_sign(quats):
    Q2 = matrix_to_quat(quat_to_matrix(quats))
    np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", Q2, quats)), 1.0, atol=1e-12)
    np.testing.assert_allclose(quat_to_matrix(Q2), quat_to_matrix(quats), atol=1e-12)


def test_quat_mul_composes_rotations_and_conj_inverts(quats):
    a, b = quats[:250], quats[250:500]
    np.testing.assert_allclose(quat_to_matrix(quat_mul(a, b)), quat_to_matrix(a) @ quat_to_matrix(b), atol=1e-12)
    np.testing.assert_allclose(quat_mul(a, quat_conj(a)), np.tile([0.0, 0, 0, 1], (250, 1)), atol=1e-12)
    # Rotating a vector p is q (p, 0) conj(q).
    p = np.concatenate([np.random.default_rng(4).normal(size=(250, 3)), np.zeros((250, 1))], axis=1)
    rotated = quat_mul(quat_mul(a, p), quat_conj(a))[:, :3]
    np.testing.assert_allclose(rotated, np.einsum("bij,bj->bi", quat_to_matrix(a), p[:, :3]), atol=1e-12)


def test_axis_angle_quarter_turns():
    R = quat_to_matrix(axis_angle_quat(np.eye(3), np.full(3, np.pi / 2)))
    np.testing.assert_allclose(R[0] @ [0, 1, 0], [0, 0, 1], atol=1e-15)  # about x: y -> z
    np.testing.assert_allclose(R[1] @ [0, 0, 1], [1, 0, 0], atol=1e-15)  # about y: z -> x
    np.testing.assert_allclose(R[2] @ [1, 0, 0], [0, 1, 0], atol=1e-15)  # about z: x -> y
    # Four quarter turns are the identity (as a rotation: q = -1).
    q = axis_angle_quat([1.0, 1, 0], np.pi / 2)
    q4 = quat_mul(quat_mul(q, q), quat_mul(q, q))
    np.testing.assert_allclose(q4, [0, 0, 0, -1], atol=1e-15)


def test_dual_quaternions_apply_the_rigid_transform(quats):
    rng = np.random.default_rng(5)
    R = quat_to_matrix(quats)
    T = rng.normal(size=(len(R), 3))
    q0, qe = dual_quat_from_rigid(R, T)
    np.testing.assert_allclose(np.einsum("ij,ij->i", q0, qe), 0.0, atol=1e-12)  # unit dual quaternion
    R2, T2 = dual_quat_to_rigid(q0, qe)
    np.testing.assert_allclose(R2, R, atol=1e-12)
    np.testing.assert_allclose(T2, T, atol=1e-12)
    # -q is the same transform.
    R3, T3 = dual_quat_to_rigid(-q0, -qe)
    np.testing.assert_allclose(R3, R, atol=1e-12)
    np.testing.assert_allclose(T3, T, atol=1e-12)


def test_quat_normalize_refuses_bad_quaternions():
    np.testing.assert_allclose(np.linalg.norm(quat_normalize([[1.0, 2, 3, 4]]), axis=1), 1.0)
    with pytest.raises(InputError, match="zero length"):
        quat_normalize([[0.0, 0, 0, 1], [0, 0, 0, 0]], "pose.dmat")
    with pytest.raises(InputError, match="NaN"):
        quat_normalize([[np.nan, 0, 0, 1]])
    with pytest.raises(InputError, match=r"\(b, 4\)"):
        quat_normalize([1.0, 0, 0, 0])
