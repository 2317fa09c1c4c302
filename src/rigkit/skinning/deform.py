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
from rigkit.core.transforms import axis_angle_quat, matrix_to_quat, quat_mul, quat_normalize, quat_to_matrix  # noqa: F401 (transitional re-export; callers move to core.transforms)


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
