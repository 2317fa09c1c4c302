"""Posing: forward kinematics, linear blend skinning and dual quaternion skinning.

Conventions (libigl's): a pose gives one relative rotation per bone as a unit
quaternion ``(x, y, z, w)``, applied about the bone's start joint in the rest
frame and composed down the skeleton tree. Bone ``b``'s absolute transform
maps a rest point ``x`` to ``R[b] @ x + T[b]``.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.params import ParamError
from rigkit.core.skeleton import Skeleton
from rigkit.core.transforms import dual_quat_from_rigid, dual_quat_to_rigid, quat_normalize, quat_to_matrix
from rigkit.io.dmat import read_dmat

#: Names accepted by :func:`pose_vertices`.
DEFORMERS = ("lbs", "dqs")


def read_pose(path, n_bones: int) -> np.ndarray:
    """Read a pose DMAT (libigl's ``column_to_quats`` layout: 4*b values, x y z w per bone).

    Parameters
    ----------
    path : str or path-like
    n_bones : int
        Bones of the skeleton the pose is for.

    Returns
    -------
    (n_bones, 4) float array
        Unit quaternions ``(x, y, z, w)``, one relative rotation per bone.

    Raises
    ------
    InputError
        The file is not a DMAT of ``4 n_bones`` values, or holds a zero or
        non-finite quaternion.
    """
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
    """Joint positions after posing: each joint moves with the tree bone reaching it (roots stay).

    Parameters
    ----------
    skeleton : Skeleton
    R : (b, 3, 3) float array
    T : (b, 3) float array
        Bone transforms (:func:`forward_kinematics`).

    Returns
    -------
    (j, 3) float array
        Point handles (joints on no bone) stay where they are.
    """
    tree = skeleton.tree
    C = skeleton.C.copy()
    tips = tree.BE[:, 1]
    C[tips] = np.einsum("bij,bj->bi", R, skeleton.C[tips]) + T
    roots = tree.BE[tree.P < 0, 0]
    C[roots] = np.einsum("bij,bj->bi", R[tree.P < 0], skeleton.C[roots]) + T[tree.P < 0]
    return C


# ---------------------------------------------------------------------- skinning
def _check(V, W, R):
    V = np.asarray(V, dtype=np.float64)
    W = np.asarray(W, dtype=np.float64)
    if W.shape != (V.shape[0], R.shape[0]):
        raise InputError(f"weights have shape {W.shape}, expected ({V.shape[0]}, {R.shape[0]})")
    return V, W


def lbs(V, W, R, T) -> np.ndarray:
    """Linear blend skinning: ``v' = sum_b W[v, b] (R_b v + T_b)``.

    Parameters
    ----------
    V : (n, 3) float array
        Rest positions.
    W : (n, b) float array
        Weights, used as given (rows are expected to sum to 1).
    R : (b, 3, 3) float array
    T : (b, 3) float array
        Bone transforms (:func:`forward_kinematics`).

    Returns
    -------
    (n, 3) float array

    Notes
    -----
    The bones' affine maps are blended first (one (n, b) x (b, 12) product),
    then applied per vertex.
    """
    V, W = _check(V, W, R)
    A = np.concatenate([R.reshape(-1, 9), T], axis=1)  # (b, 12)
    M = W @ A  # (n, 12) blended affine per vertex
    return np.einsum("nij,nj->ni", M[:, :9].reshape(-1, 3, 3), V) + M[:, 9:]


def dqs(V, W, R, T) -> np.ndarray:
    """Dual quaternion skinning (Kavan et al. 2007).

    Parameters
    ----------
    V : (n, 3) float array
        Rest positions.
    W : (n, b) float array
        Weights.
    R : (b, 3, 3) float array
    T : (b, 3) float array
        Bone transforms (:func:`forward_kinematics`).

    Returns
    -------
    (n, 3) float array

    Notes
    -----
    Each bone's rigid transform becomes a unit dual quaternion
    (:func:`rigkit.core.transforms.dual_quat_from_rigid`); they are blended
    per vertex with the signs aligned to the vertex's strongest bone
    (shortest path), normalised, and applied. Rows of ``W`` that sum to zero
    leave the vertex at rest.
    """
    V, W = _check(V, W, R)
    q0, qe = dual_quat_from_rigid(R, T)  # (b, 4) real and dual parts
    pivot = q0[np.argmax(W, axis=1)]  # (n, 4)
    sign = np.where(pivot @ q0.T < 0, -1.0, 1.0)  # (n, b)
    Ws = W * sign
    b0 = Ws @ q0
    be = Ws @ qe
    norm = np.linalg.norm(b0, axis=1)
    ok = norm > 1e-12
    safe = np.where(ok, norm, 1.0)[:, None]
    b0, be = b0 / safe, be / safe
    Rv, tv = dual_quat_to_rigid(b0, be)
    out = np.einsum("nij,nj->ni", Rv, V) + tv
    out[~ok] = V[~ok]
    return out


def pose_vertices(V, W, skeleton: Skeleton, quats, deformer: str = "lbs") -> np.ndarray:
    """Forward kinematics, then LBS or DQS of vertices ``V``.

    Parameters
    ----------
    V : (n, 3) float array
    W : (n, b) float array
    skeleton : Skeleton
    quats : (b, 4) float array
        Relative bone rotations (see :func:`forward_kinematics`).
    deformer : {"lbs", "dqs"}
        :func:`lbs` or :func:`dqs`.

    Returns
    -------
    (n, 3) float array
    """
    if deformer not in DEFORMERS:
        raise ParamError("deformer", f"unknown deformer {deformer!r}; use 'lbs' or 'dqs'")
    R, T = forward_kinematics(skeleton, quats)
    return lbs(V, W, R, T) if deformer == "lbs" else dqs(V, W, R, T)
