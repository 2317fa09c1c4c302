"""Rigid (and similarity) alignment of point sets: orthogonal Procrustes with a reflection guard."""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError


def procrustes(X, Y, weights=None, scale: bool = False):
    """Best rotation (and optionally uniform scale) and translation mapping ``X`` onto ``Y``.

    Minimises ``sum_i w_i || s R x_i + t - y_i ||^2`` over rotations ``R``
    (``det R = +1``), translations ``t`` and, if ``scale``, ``s > 0``.

    Parameters
    ----------
    X, Y : (n, 3) float arrays, or (b, n, 3) for a batch of independent problems
        Corresponding points.
    weights : (n,) float array, optional
        Non-negative weights (default all ones).
    scale : bool
        Also fit a uniform scale.

    Returns
    -------
    R : (3, 3) or (b, 3, 3)
    t : (3,) or (b, 3)
    s : float or (b,) array (1 when ``scale`` is False)

    Notes
    -----
    Kabsch/Umeyama: SVD of the weighted cross-covariance ``U S V^T``;
    ``R = U diag(1, 1, d) V^T`` with ``d = sign(det(U V^T))`` so that a
    reflection is never returned, even when the best orthogonal map is one.
    """
    X = np.asarray(X, dtype=np.float64)
    Y = np.asarray(Y, dtype=np.float64)
    single = X.ndim == 2
    if single:
        X, Y = X[None], Y[None]
    if X.shape != Y.shape or X.shape[-1] != 3:
        raise InputError(f"procrustes needs matching (n, 3) point sets, got {X.shape} and {Y.shape}")
    n = X.shape[1]
    w = np.ones(n) if weights is None else np.asarray(weights, dtype=np.float64)
    if w.shape != (n,) or (w < 0).any() or w.sum() <= 0:
        raise InputError("procrustes weights must be n non-negative numbers, not all zero")
    if (w > 0).sum() < 3:
        raise InputError("procrustes needs at least 3 points with positive weight")
    w = w / w.sum()
    mx = np.einsum("i,bij->bj", w, X)
    my = np.einsum("i,bij->bj", w, Y)
    Xc = X - mx[:, None]
    Yc = Y - my[:, None]
    H = np.einsum("i,bij,bik->bjk", w, Yc, Xc)  # cross-covariance, Y against X
    U, S, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(U @ Vt))
    d[d == 0] = 1.0
    D = np.ones((len(X), 3))
    D[:, 2] = d
    R = (U * D[:, None, :]) @ Vt
    if scale:
        varx = np.einsum("i,bij,bij->b", w, Xc, Xc)
        s = (S * D).sum(axis=1) / np.maximum(varx, np.finfo(float).tiny)
    else:
        s = np.ones(len(X))
    t = my - s[:, None] * np.einsum("bjk,bk->bj", R, mx)
    if single:
        return R[0], t[0], float(s[0])
    return R, t, s


def apply_transform(V, R, t, s=1.0):
    """``s R v + t`` for every row of ``V`` (n, 3); batched if ``R`` is (b, 3, 3) and ``V`` (b, n, 3)."""
    V = np.asarray(V, dtype=np.float64)
    R = np.asarray(R)
    if R.ndim == 3:
        s = np.broadcast_to(np.asarray(s, dtype=np.float64), (len(R),))
        return s[:, None, None] * np.einsum("bij,bnj->bni", R, V) + np.asarray(t)[:, None, :]
    return s * V @ R.T + t


def invert_transform(R, t, s=1.0):
    """Inverse of ``v -> s R v + t``: returns ``(R^T, -R^T t / s, 1 / s)``."""
    R = np.asarray(R)
    if R.ndim == 3:
        s = np.broadcast_to(np.asarray(s, dtype=np.float64), (len(R),))
        Rt = np.transpose(R, (0, 2, 1))
        return Rt, -np.einsum("bij,bj->bi", Rt, t) / s[:, None], 1.0 / s
    return R.T, -R.T @ t / s, 1.0 / s
