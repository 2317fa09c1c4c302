"""Gradient-space refinement of blendshapes from weighted scans (Example-Based Facial Rigging).

Li, Weise and Pauly (2010) fit, per triangle, the deformation gradients of all
blendshapes at once to the gradients of the scans given their weights, with a
pull towards the prior (transferred) gradients:

``min_{D_1..D_k}  sum_j ||G_j - sum_i a_ji D_i||_F^2 + beta sum_i w_i ||D_i - D*_i||_F^2``,
``w_i = ((1 + ||D*_i||_F) / (kappa + ||D*_i||_F))^theta``,

so shapes are held near the prior where the prior barely deforms the triangle
(``w`` large) and free to follow the data where it does. ``D`` are *delta*
gradients (gradient minus identity); ``G_j`` the delta gradients of scan ``j``.
Each triangle is a ``k x k`` linear system with 9 right-hand sides (one per
gradient entry); all triangles are solved together in stacked batches.
"""

from __future__ import annotations

import numpy as np


def prior_weights(Dstar, kappa: float, theta: float) -> np.ndarray:
    """EBFR prior weights ``((1 + |D*|) / (kappa + |D*|))^theta`` per shape and triangle, (k, m)."""
    nrm = np.linalg.norm(np.asarray(Dstar).reshape(*np.shape(Dstar)[:2], 9), axis=2)
    return ((1.0 + nrm) / (kappa + nrm)) ** theta


def refine_gradients(weights, G, Dstar, beta: float = 0.5, kappa: float = 0.1, theta: float = 2.0,
                     free=None, chunk: int = 512) -> np.ndarray:
    """Per-triangle optimal blendshape gradients given scan weights.

    Parameters
    ----------
    weights : (s, k) float array
        Blendshape weights ``a_ji`` of each scan.
    G : (s, m, 3, 3) float array
        Delta gradients of the (aligned) scans.
    Dstar : (k, m, 3, 3) float array
        Prior delta gradients (the transferred blendshapes).
    beta, kappa, theta : float
        Regularisation weight and EBFR prior-weight constants.
    free : (k,) bool array, optional
        Shapes to optimise (default all); the others keep ``Dstar`` and their
        contribution is moved to the right-hand side.
    chunk : int
        Triangles per stacked solve (memory ``chunk * k^2`` floats).

    Returns
    -------
    D : (k, m, 3, 3) float array
        Refined delta gradients (equal to ``Dstar`` for shapes not free).

    Notes
    -----
    When there are fewer scans than free shapes the ``k x k`` systems
    ``(a^T a + beta diag(w_t))`` are solved through the Woodbury identity with
    ``s x s`` systems instead, which gives the same result for fewer flops.
    """
    A = np.asarray(weights, dtype=np.float64)
    s, k = A.shape
    Dstar = np.asarray(Dstar, dtype=np.float64)
    m = Dstar.shape[1]
    free = np.ones(k, bool) if free is None else np.asarray(free, bool)
    D = Dstar.copy()
    fi = np.nonzero(free)[0]
    if len(fi) == 0 or s == 0:
        return D
    Gm = np.asarray(G, dtype=np.float64).reshape(s, m, 9)
    fixed = np.nonzero(~free)[0]
    Ds9 = Dstar.reshape(k, m, 9)
    if len(fixed):
        Gm = Gm - np.einsum("jk,kmc->jmc", A[:, fixed], Ds9[fixed])
    Af = A[:, fi]  # (s, kf)
    kf = len(fi)
    W = beta * prior_weights(Dstar[fi], kappa, theta)  # (kf, m)
    P = Af.T @ Af  # (kf, kf)
    X = np.empty((kf, m, 9))
    woodbury = s < kf
    Gt = np.transpose(Gm, (1, 0, 2))  # (m, s, 9)
    Dt = np.transpose(Ds9[fi], (1, 0, 2))  # (m, kf, 9)
    for a in range(0, m, chunk):
        b = min(m, a + chunk)
        w = W[:, a:b].T  # (c, kf)
        # right-hand sides: a^T G_t + w_t D*_t, (c, kf, 9)
        rhs = Af.T @ Gt[a:b] + w[:, :, None] * Dt[a:b]
        if woodbury:
            # (diag(w) + a^T a)^-1 r = y - winv * a^T (I + a winv a^T)^-1 a y,  y = winv * r
            winv = 1.0 / w  # (c, kf)
            y = winv[:, :, None] * rhs
            S = (Af[None] * winv[:, None, :]) @ Af.T  # (c, s, s)
            S[:, np.arange(s), np.arange(s)] += 1.0
            z = np.linalg.solve(S, Af @ y)
            X[:, a:b] = np.transpose(y - winv[:, :, None] * (Af.T @ z), (1, 0, 2))
        else:
            M = np.broadcast_to(P, (b - a, kf, kf)).copy()
            M[:, np.arange(kf), np.arange(kf)] += w
            X[:, a:b] = np.transpose(np.linalg.solve(M, rhs), (1, 0, 2))
    D[fi] = X.reshape(kf, m, 3, 3)
    return D
