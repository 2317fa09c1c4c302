"""Posing: forward kinematics, linear blend skinning and dual quaternion skinning.

Conventions (libigl's): a pose gives one relative rotation per bone as a unit
quaternion ``(x, y, z, w)``, applied about the bone's start joint in the rest
frame and composed down the skeleton tree. Bone ``b``'s absolute transform
maps a rest point ``x`` to ``R[b] @ x + T[b]``.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.skeleton import Skeleton


# ------------------------------------------------------------------ quaternions
def quat_normalize(Q, source=None) -> np.ndarray:
    """Unit quaternions ``(x, y, z, w)``; zero or non-finite ones are an error."""
    Q = np.asarray(Q, dtype=np.float64)
    if Q.ndim != 2 or Q.shape[1] != 4:
        raise InputError(f"quaternions must be (b, 4), got {Q.shape}", source)
    if not np.isfinite(Q).all():
        raise InputError("pose contains NaN or infinite values", source)
    n = np.linalg.norm(Q, axis=1, keepdims=True)
    if (n < 1e-12).any():
        raise InputError(f"quaternion {int(np.argmin(n))} has zero length", source)
    return Q / n


def quat_to_matrix(Q) -> np.ndarray:
    """Rotation matrices (b, 3, 3) of unit quaternions ``(x, y, z, w)``."""
    x, y, z, w = np.moveaxis(np.asarray(Q, dtype=np.float64), -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )


def matrix_to_quat(R) -> np.ndarray:
    """Unit quaternions ``(x, y, z, w)`` of rotation matrices (b, 3, 3) (Shepperd's method)."""
    R = np.asarray(R, dtype=np.float64)
    tr = np.trace(R, axis1=-2, axis2=-1)
    diag = np.diagonal(R, axis1=-2, axis2=-1)
    # candidates: 4*w^2, 4*x^2, 4*y^2, 4*z^2 (one of them is at least 1)
    cand = np.stack([1 + tr, 1 + 2 * diag[..., 0] - tr, 1 + 2 * diag[..., 1] - tr, 1 + 2 * diag[..., 2] - tr], -1)
    k = np.argmax(cand, axis=-1)
    s = np.sqrt(np.maximum(np.take_along_axis(cand, k[..., None], -1)[..., 0], 1e-300))
    q = np.empty(R.shape[:-2] + (4,))
    r = lambda i, j: R[..., i, j]  # noqa: E731
    # w largest
    qw = np.stack([r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1), s * s], -1) / (2 * s)[..., None]
    qx = np.stack([s * s, r(0, 1) + r(1, 0), r(0, 2) + r(2, 0), r(2, 1) - r(1, 2)], -1) / (2 * s)[..., None]
    qy = np.stack([r(0, 1) + r(1, 0), s * s, r(1, 2) + r(2, 1), r(0, 2) - r(2, 0)], -1) / (2 * s)[..., None]
    qz = np.stack([r(0, 2) + r(2, 0), r(1, 2) + r(2, 1), s * s, r(1, 0) - r(0, 1)], -1) / (2 * s)[..., None]
    for idx, cand_q in enumerate((qw, qx, qy, qz)):
        sel = k == idx
        q[sel] = cand_q[sel]
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def quat_mul(a, b) -> np.ndarray:
    """Hamilton product of quaternions ``(x, y, z, w)`` (broadcasting)."""
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        -1,
    )


def axis_angle_quat(axis, angle) -> np.ndarray:
    """Quaternion ``(x, y, z, w)`` rotating by ``angle`` radians about ``axis``."""
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    half = 0.5 * np.asarray(angle, dtype=np.float64)
    return np.concatenate([axis * np.sin(half)[..., None], np.cos(half)[..., None]], -1)


def read_pose(path, n_bones: int) -> np.ndarray:
    """Read a pose DMAT (libigl's ``column_to_quats`` layout: 4*b values, x y z w per bone)."""
    from rigkit.io.dmat import read_dmat

    A = read_dmat(path)
    if A.size != 4 * n_bones:
        raise InputError(f"pose has {A.size} values, expected 4 x {n_bones} bones = {4 * n_bones}", path)
    return quat_normalize(A.reshape(-1, order="F").reshape(n_bones, 4), path)


# ------------------------------------------------------------ forward kinematics
def forward_kinematics(skeleton: Skeleton, quats) -> tuple[np.ndarray, np.ndarray]:
    """Absolute bone transforms from relative rotations.

    Parameters
    ----------
    skeleton : Skeleton
    quats : (b, 4) array
        Relative rotation of each bone, ``(x, y, z, w)``, about its start joint
        (the start of ``skeleton.tree.BE``), in the rest frame.

    Returns
    -------
    R : (b, 3, 3) array
    T : (b, 3) array
        Bone ``b`` maps a rest point ``x`` to ``R[b] @ x + T[b]``.

    Notes
    -----
    ``R_b = R_p dR_b`` and ``T_b = T_p + R_p r_b - R_b r_b`` with ``p`` the
    parent bone and ``r_b`` the start joint, so a child bone's start joint
    follows its parent exactly.
    """
    tree = skeleton.tree
    b = skeleton.n_bones
    Q = quat_normalize(quats)
    if Q.shape[0] != b:
        raise InputError(f"pose has {Q.shape[0]} rotations for {b} bones")
    dR = quat_to_matrix(Q)
    R = np.empty((b, 3, 3))
    T = np.empty((b, 3))
    heads = skeleton.C[tree.BE[:, 0]]
    for e in tree.order:
        p = tree.P[e]
        r = heads[e]
        if p < 0:
            R[e] = dR[e]
            T[e] = r - dR[e] @ r
        else:
            R[e] = R[p] @ dR[e]
            T[e] = T[p] + R[p] @ r - R[e] @ r
    return R, T


def posed_joints(skeleton: Skeleton, R, T) -> np.ndarray:
    """Joint positions after posing: each joint moves with the tree bone reaching it (roots stay)."""
    tree = skeleton.tree
    C = skeleton.C.copy()
    tips = tree.BE[:, 1]
    C[tips] = np.einsum("bij,bj->bi", R, skeleton.C[tips]) + T
    roots = tree.BE[tree.P < 0, 0]
    C[roots] = np.einsum("bij,bj->bi", R[tree.P < 0], skeleton.C[roots]) + T[tree.P < 0]
    return C


# ---------------------------------------------------------------------- skinning
def _check(V, W, R, T):
    V = np.asarray(V, dtype=np.float64)
    W = np.asarray(W, dtype=np.float64)
    if W.shape != (V.shape[0], R.shape[0]):
        raise InputError(f"weights have shape {W.shape}, expected ({V.shape[0]}, {R.shape[0]})")
    return V, W


def lbs(V, W, R, T) -> np.ndarray:
    """Linear blend skinning: ``v' = sum_b W[v, b] (R_b v + T_b)``.

    Weights are used as given (rows are expected to sum to 1).
    """
    V, W = _check(V, W, R, T)
    A = np.concatenate([R.reshape(-1, 9), T], axis=1)  # (b, 12)
    M = W @ A  # (n, 12) blended affine per vertex
    return np.einsum("nij,nj->ni", M[:, :9].reshape(-1, 3, 3), V) + M[:, 9:]


def dqs(V, W, R, T) -> np.ndarray:
    """Dual quaternion skinning (Kavan et al. 2007).

    Each bone's rigid transform becomes a unit dual quaternion; they are
    blended per vertex with the signs aligned to the vertex's strongest bone
    (shortest path), normalised, and applied. Rows of ``W`` that sum to zero
    leave the vertex at rest.
    """
    V, W = _check(V, W, R, T)
    q0 = matrix_to_quat(R)  # (b, 4) real part
    t = np.concatenate([T, np.zeros((len(T), 1))], axis=1)
    qe = 0.5 * quat_mul(t, q0)  # dual part
    pivot = q0[np.argmax(W, axis=1)]  # (n, 4)
    sign = np.where(pivot @ q0.T < 0, -1.0, 1.0)  # (n, b)
    Ws = W * sign
    b0 = Ws @ q0
    be = Ws @ qe
    norm = np.linalg.norm(b0, axis=1)
    ok = norm > 1e-12
    safe = np.where(ok, norm, 1.0)[:, None]
    b0, be = b0 / safe, be / safe
    Rv = quat_to_matrix(b0)
    # translation: 2 * be * conj(b0)
    conj = b0 * np.array([-1.0, -1.0, -1.0, 1.0])
    tv = 2.0 * quat_mul(be, conj)[:, :3]
    out = np.einsum("nij,nj->ni", Rv, V) + tv
    out[~ok] = V[~ok]
    return out


def pose_vertices(V, W, skeleton: Skeleton, quats, method: str = "lbs") -> np.ndarray:
    """Forward kinematics then LBS or DQS of vertices ``V``."""
    R, T = forward_kinematics(skeleton, quats)
    if method == "lbs":
        return lbs(V, W, R, T)
    if method == "dqs":
        return dqs(V, W, R, T)
    raise InputError(f"unknown skinning method {method!r}; use 'lbs' or 'dqs'")
