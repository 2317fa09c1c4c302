"""Refinement of blendshapes from weighted scans: a per-vertex locality prior, cross-validated, never worse.

Given the scans' weights ``a_ji`` and their residuals ``R_j`` under the
transferred (prior) shapes, every shape's change ``x_i`` from its prior solves,
per vertex,

``min_x  sum_j ||R_jv - sum_i a_ji x_iv||^2 + beta sum_i lam_iv ||x_iv||^2``,
``lam_iv = ((1 + r_iv) / (kappa + r_iv))^theta``,  ``r_iv = |T_iv| / max_u |T_iu|``,

so a shape changes where it moves (relative to its own largest offset: the
prior does not depend on the units or the shape's size, unlike EBFR's absolute
gradient norms) and stays put where it is still. ``beta`` is chosen by K-fold
cross-validation over the scans (:func:`cross_validate`), which also says, per
shape, whether refining it lowers the held-out fit; updates no larger than
the measurement noise would give are shrunk away (:func:`shrink_to_noise`).
Every vertex is an ``s x s`` system (push-through identity), stacked in batches.
"""

from __future__ import annotations

import numpy as np


def locality_weights(T, kappa: float = 0.1, theta: float = 2.0) -> np.ndarray:
    """Per-shape normalised locality ``((1 + r) / (kappa + r))^theta``, ``r = |T_iv| / max_v |T_iv|``, (k, n).

    EBFR's prior weights with each shape's offsets measured against that
    shape's own largest offset, so the weights do not depend on the model's
    units or on how large a shape is: 1/kappa^theta where the shape does not
    move, ``(2 / (1 + kappa))^theta`` where it moves most.

    Examples
    --------
    >>> T = np.zeros((1, 3, 3)); T[0, 1, 0] = 5.0; T[0, 2, 0] = 2.5
    >>> np.round(locality_weights(T), 2)
    array([[100.  ,   3.31,   6.25]])
    >>> bool(np.allclose(locality_weights(1000 * T), locality_weights(T)))
    True
    """
    nrm = np.linalg.norm(np.asarray(T, dtype=np.float64), axis=2)  # (k, n)
    top = nrm.max(axis=1, keepdims=True)
    r = nrm / np.where(top > 0, top, 1.0)
    return ((1.0 + r) / (kappa + r)) ** theta


def refine_offsets(weights, R, lam, beta: float, chunk: int = 2048, noise_energy: bool = False):
    """Per-vertex ridge update of all blendshapes from scan residuals, pulled towards zero by a locality prior.

    Solves, for every vertex ``v`` independently,

    ``min_x sum_j ||R_jv - sum_i a_ji x_iv||^2 + beta sum_i lam_iv ||x_iv||^2``

    (``x`` the change of each shape from its prior, ``R_j`` scan ``j``'s
    residual under the prior shapes), through the push-through identity
    ``x_v = L_v A^T (beta I + A L_v A^T)^-1 R_v`` with ``L_v = diag(1 / lam_v)``:
    one ``s x s`` system per vertex.

    Parameters
    ----------
    weights : (s, k) float array
        Blendshape weights ``a_ji`` of the scans.
    R : (s, n, 3) float array
        Residuals of the scans under the prior shapes.
    lam : (k, n) float array
        Locality weights (``inf``: the shape may not change at that vertex).
    beta : float
        Regularisation weight (> 0).
    chunk : int
        Vertices per stacked solve.

    noise_energy : bool
        Also return, per shape, the expected ``||x_i||^2`` when the residuals
        are pure noise of unit variance per coordinate (the trace of the
        update's noise covariance), for :func:`shrink_to_noise`.

    Returns
    -------
    x : (k, n, 3) float array
        Zero for a shape no scan uses and wherever ``lam`` is infinite.
    e0 : (k,) float array
        Only with ``noise_energy``.

    Examples
    --------
    >>> A = np.array([[1.0, 0.0], [0.5, 0.5]])
    >>> R = np.einsum("jk,knc->jnc", A, np.ones((2, 4, 3)))
    >>> x = refine_offsets(A, R, np.ones((2, 4)), beta=1e-9)
    >>> bool(np.allclose(x, 1.0))
    True
    >>> A[:, 1] = 0.0  # no scan uses shape 1: it does not change
    >>> float(np.abs(refine_offsets(A, R, np.ones((2, 4)), 0.1)[1]).max())
    0.0
    """
    A = np.asarray(weights, dtype=np.float64)
    R = np.asarray(R, dtype=np.float64)
    s, k = A.shape
    n = R.shape[1]
    Linv = 1.0 / np.asarray(lam, dtype=np.float64)  # (k, n); 0 where lam is inf
    X = np.zeros((k, n, 3))
    e0 = np.zeros(k)
    Rt = np.transpose(R, (1, 0, 2))  # (n, s, 3)
    for a in range(0, n, chunk):
        b = min(n, a + chunk)
        Li = Linv[:, a:b].T  # (c, k)
        S = (A[None] * Li[:, None, :]) @ A.T  # (c, s, s)
        S[:, np.arange(s), np.arange(s)] += beta
        if noise_energy:  # the map R_v -> x_v is L A^T S^-1; its squared Frobenius norm per shape is e0
            Si = np.linalg.inv(S)  # (c, s, s), symmetric
            X[:, a:b] = np.transpose(Li[:, :, None] * (A.T @ (Si @ Rt[a:b])), (1, 0, 2))
            SA = Si @ A  # (c, s, k)
            e0 += 3.0 * np.einsum("ck,csk->k", Li ** 2, SA * SA)
            continue
        z = np.linalg.solve(S, Rt[a:b])  # (c, s, 3)
        X[:, a:b] = np.transpose(Li[:, :, None] * (A.T @ z), (1, 0, 2))
    return (X, e0) if noise_energy else X


def shrink_to_noise(x, e0, noise_var: float) -> np.ndarray:
    """Positive-part James-Stein shrinkage of each shape's update against the energy noise alone would give.

    ``x_i <- x_i max(0, 1 - noise_var e0_i / ||x_i||^2)``: an update no larger
    than what noise of variance ``noise_var`` would produce through the same
    solve vanishes; a large one is barely changed.

    Examples
    --------
    >>> x = np.ones((2, 4, 3)); x[1] *= 0.1
    >>> y = shrink_to_noise(x, np.array([12.0, 12.0]), 0.1)
    >>> float(y[0, 0, 0]), float(y[1, 0, 0])
    (0.9, 0.0)
    """
    x = np.asarray(x, dtype=np.float64)
    nrm = np.einsum("knc,knc->k", x, x)
    f = np.clip(1.0 - noise_var * np.asarray(e0) / np.maximum(nrm, 1e-300), 0.0, 1.0)
    return x * f[:, None, None]


def scan_folds(s: int, n_folds: int) -> list[np.ndarray]:
    """``n_folds`` interleaved folds of ``s`` scans (scan ``j`` in fold ``j % n_folds``): held-out index arrays."""
    n_folds = max(2, min(int(n_folds), s))
    return [np.arange(f, s, n_folds) for f in range(n_folds)]


def cross_validate(weights, R, lam, betas, n_folds: int = 4, chunk: int = 2048, vertices=None) -> dict:
    """K-fold cross-validation over scans of :func:`refine_offsets`: the held-out fit per ``beta`` and per shape.

    For each fold the shapes are refined on the other scans and the held-out
    scans' residuals ``R_h - A_h x`` are measured, with their weights fixed.
    All ``betas`` cost one eigendecomposition per vertex and fold:
    ``(beta I + A L A^T)^-1 = U diag(1 / (beta + e)) U^T``. With ``vertices``
    (an index array) only those vertices are measured (the problem is
    separable per vertex, so a subset gives an unbiased estimate for less work).

    Returns
    -------
    dict
        ``betas``; ``errors`` (b,) held-out squared residual per beta;
        ``baseline`` the held-out squared residual of the prior (no change);
        ``beta`` the best beta; ``gains`` (k,) how much refining each shape
        (alone, the others refined) lowers the held-out squared residual at
        that beta, summed over the folds (> 0: refining it helps);
        ``fold_updates`` the folds' updates at the best beta (on ``vertices``
        if given: use :func:`selected_error` with ``R[:, vertices]``).
    """
    A = np.asarray(weights, dtype=np.float64)
    R = np.asarray(R, dtype=np.float64)
    lam = np.asarray(lam, dtype=np.float64)
    if vertices is not None:
        R, lam = R[:, vertices], lam[:, vertices]
    betas = np.asarray(betas, dtype=np.float64)
    s, k = A.shape
    n = R.shape[1]
    Linv = 1.0 / lam
    folds = scan_folds(s, n_folds)
    errors = np.zeros(len(betas))
    baseline = float(np.sum(R ** 2))
    Rt = np.transpose(R, (1, 0, 2))
    for ho in folds:
        tr = np.setdiff1d(np.arange(s), ho)
        At, Ah = A[tr], A[ho]
        for a in range(0, n, chunk):
            b = min(n, a + chunk)
            Li = Linv[:, a:b].T  # (c, k)
            ALi = At[None] * Li[:, None, :]  # (c, st, k)
            e, U = np.linalg.eigh(ALi @ At.T)  # (c, st), (c, st, st)
            H = (Ah[None] * Li[:, None, :]) @ At.T  # (c, sh, st)
            HU = H @ U
            UR = np.transpose(U, (0, 2, 1)) @ Rt[a:b][:, tr]  # (c, st, 3)
            Rh = Rt[a:b][:, ho]  # (c, sh, 3)
            for q, beta in enumerate(betas):
                pred = HU @ (UR / (beta + e)[:, :, None])
                errors[q] += float(np.sum((Rh - pred) ** 2))
    best = int(np.argmin(errors))
    gains = np.zeros(k)
    updates = []
    for ho in folds:
        tr = np.setdiff1d(np.arange(s), ho)
        x = refine_offsets(A[tr], R[tr], lam, betas[best], chunk)
        r = R[ho] - np.einsum("jk,knc->jnc", A[ho], x)
        # the held-out error with shape i back at the prior minus the error with it refined
        gains += 2 * np.einsum("jk,jnc,knc->k", A[ho], r, x) + (A[ho] ** 2).sum(0) * np.einsum("knc,knc->k", x, x)
        updates.append((ho, x))
    return dict(betas=betas, errors=errors, baseline=baseline, beta=float(betas[best]), gains=gains,
                fold_updates=updates)


def selected_error(weights, R, fold_updates, selected) -> float:
    """Held-out squared residual of the folds' updates with only the ``selected`` shapes (bool (k,)) refined."""
    A = np.asarray(weights, dtype=np.float64)
    sel = np.asarray(selected, dtype=np.float64)
    return float(sum(np.sum((R[ho] - np.einsum("jk,knc->jnc", A[ho] * sel, x)) ** 2) for ho, x in fold_updates))


def anchor_to_guesses(deltas, weights, guesses, strength: float = 1.0, movable=None):
    """Fix each shape's scale (``w B = (w g)(B / g)``) by a session's guessed weights.

    Scans alone cannot tell a shape's overall scale from its weights; a guess
    of 1 means "the full expression". Shape ``i`` is scaled by
    ``c_i = (sum_j w_ji G_ji / sum_j G_ji^2)^strength`` over the scans with a
    guess ``G_ji > 0`` and a fitted weight ``w_ji > 0``, and its weights by
    ``1 / c_i``, so every scan's fit is unchanged: ``strength`` 1 puts the
    fitted weights on the guesses (on average, least squares), 0 keeps the
    scale the scans were fitted at (the transferred shape's).

    Parameters
    ----------
    deltas : (k, n, 3) float array
    weights : (s, k) float array
    guesses : (s, k) float array
        NaN where a scan has no guess.
    strength : float
        In [0, 1]: how far the actor performed the guessed expressions.
    movable : (k,) bool array, optional
        Shapes that may be rescaled (default all).

    Returns
    -------
    deltas (k, n, 3), weights (s, k), scales (k,)

    Examples
    --------
    >>> B = np.ones((2, 4, 3)); W = np.array([[0.8, 0.0], [0.6, 0.3]])
    >>> G = np.array([[1.0, np.nan], [1.0, np.nan]])
    >>> D, W2, c = anchor_to_guesses(B, W, G)
    >>> c.tolist(), W2[:, 0].round(3).tolist(), bool(np.allclose(W2 @ D[:, 0], W @ B[:, 0]))
    ([0.7, 1.0], [1.143, 0.857], True)
    """
    D = np.asarray(deltas, dtype=np.float64)
    W = np.asarray(weights, dtype=np.float64)
    G = np.asarray(guesses, dtype=np.float64)
    use = np.isfinite(G) & (G > 0) & (W > 0)
    Gz = np.where(use, G, 0.0)
    num, den = np.sum(W * Gz, axis=0), np.sum(Gz * Gz, axis=0)
    c = np.where(den > 0, num / np.where(den > 0, den, 1.0), 1.0)
    c = np.where(c > 0, c, 1.0) ** float(strength)
    if movable is not None:
        c = np.where(np.asarray(movable, bool), c, 1.0)
    return D * c[:, None, None], W / c, c
