"""Blendshape weights of scans: a bounded QP with sparseness and closeness to guesses."""

from __future__ import annotations

import warnings

import numpy as np
from scipy.optimize import minimize

from rigkit.core.errors import InputError


def weight_qp_terms(deltas, offsets, sparseness=0.0, closeness=0.0, guesses=None):
    """The dense QP ``min 1/2 w^T P w + q^T w`` for each scan (``P`` shared or one per scan).

    See :func:`fit_weights` for the parameters. Returns ``P`` (k, k) or (s, k, k), ``q`` (s, k).
    """
    B = np.asarray(deltas, dtype=np.float64)
    k = len(B)
    Bm = B.reshape(k, -1)  # (k, 3n)
    Y = np.asarray(offsets, dtype=np.float64).reshape(len(offsets), -1)  # (s, 3n)
    H = Bm @ Bm.T
    size = np.diag(H).copy()  # squared size of each blendshape
    size = np.maximum(size, 1e-12 * (size.max() or 1.0))
    q = -(Y @ Bm.T) + np.broadcast_to(np.asarray(sparseness, dtype=np.float64), (len(Y), k)) * size
    P = H + 1e-12 * np.diag(size)
    if guesses is not None and closeness > 0:
        G = np.asarray(guesses, dtype=np.float64)
        mask = np.isfinite(G)
        # the closeness term differs per scan (which weights have guesses), so P does too
        Ps = np.broadcast_to(P, (len(Y), k, k)).copy()
        idx = np.arange(k)
        Ps[:, idx, idx] += closeness * size * mask
        q = q - closeness * size * np.where(mask, G, 0.0)
        return Ps, q
    return P, q


def fit_weights(deltas, offsets, sparseness: float = 0.0, closeness: float = 0.0, guesses=None,
                lower: float = 0.0, upper: float = 1.0, solver: str = "clarabel", refit: bool = False,
                support_tol: float = 0.02, support=None) -> np.ndarray:
    """Blendshape weights that best explain each scan, within ``[lower, upper]``.

    For every scan ``j`` solves the QP

    ``min_w ||sum_i w_i B_i - Y_j||^2 + 2 s sum_i c_i w_i + c_g sum_{i guessed} c_i (w_i - g_ji)^2``,
    ``lower <= w <= upper``,

    where ``c_i = ||B_i||^2`` (the squared size of blendshape ``i``) makes
    ``s`` (sparseness) and ``c_g`` (closeness) independent of the units, of the
    mesh size and of how large each blendshape is. With ``w >= 0`` the L1
    sparseness term is linear. The QP is solved in the variables
    ``u_i = sqrt(c_i) w_i`` (unit-diagonal Hessian) for accuracy.

    Parameters
    ----------
    deltas : (k, n, 3) float array
        Blendshape offsets ``B_i``.
    offsets : (s, n, 3) float array
        Aligned scans minus the neutral, ``Y_j``.
    sparseness : float or (s, k) float array
        Weight of the L1 term (0: none); an array gives each scan's shapes
        their own (e.g. 0 for the shapes a session asked for, more for the
        others).
    closeness : float
        Weight of the pull towards ``guesses``.
    guesses : (s, k) float array, optional
        Initial guesses; NaN where a scan has no guess for a blendshape.
    lower, upper : float
        Bounds on every weight.
    solver : {"clarabel", "lsq_linear"}
        ``clarabel`` (through qpsolvers) handles every term; scipy's
        ``lsq_linear`` (bounded least squares) only works without sparseness.
    refit : bool
        Relaxed L1: use the sparse solution only to pick each scan's active
        shapes (weights above ``support_tol``), then solve the same QP again
        without the sparseness term with the other weights held at zero. The
        L1 term shrinks every active weight by about ``sparseness``; the refit
        removes that bias, so a strong sparseness can reject spurious shapes
        without making the kept weights too small.
    support_tol : float
        Weight above which a shape counts as active (``refit``).
    support : (s, k) bool array, optional
        Shapes each scan may use; the others are held at zero (e.g. the
        shapes named in a scan's guesses, as in EBFR's per-pose weight vectors).

    Returns
    -------
    W : (s, k) float array
    """
    B = np.asarray(deltas, dtype=np.float64)
    Y = np.asarray(offsets, dtype=np.float64)
    if Y.ndim == 2:
        Y = Y[None]
    if Y.shape[1:] != B.shape[1:]:
        raise InputError(f"scans have shape {Y.shape[1:]}, blendshapes {B.shape[1:]}")
    k, s = len(B), len(Y)
    if k == 0:
        return np.zeros((s, 0))
    if guesses is not None:
        guesses = np.asarray(guesses, dtype=np.float64)
        if guesses.shape != (s, k):
            raise InputError(f"weight guesses must be ({s}, {k}), got {guesses.shape}")
    sparseness = np.asarray(sparseness, dtype=np.float64)
    if sparseness.ndim and sparseness.shape != (s, k):
        raise InputError(f"sparseness must be a number or ({s}, {k}), got {sparseness.shape}")
    if support is not None:
        support = np.broadcast_to(np.asarray(support, dtype=bool), (s, k))
        if not support.all():
            return _on_supports(B, Y, support, sparseness, closeness, guesses, lower, upper, solver, refit,
                                support_tol)
    if refit and (sparseness > 0).any():
        W = fit_weights(B, Y, sparseness, closeness, guesses, lower, upper, solver)
        return _on_supports(B, Y, W > max(support_tol, lower), 0.0, closeness, guesses, lower, upper, solver)
    P, q = weight_qp_terms(B, Y, sparseness, closeness, guesses)
    d = np.sqrt(np.maximum(np.einsum("ij,ij->i", B.reshape(k, -1), B.reshape(k, -1)), 1e-300))
    d = np.maximum(d, 1e-6 * d.max())
    P = P / d[:, None] / d[None, :]  # unit-diagonal problem in u = d * w
    q = q / d
    lb, ub = float(lower) * d, float(upper) * d
    W = np.empty((s, k))
    if solver == "lsq_linear":
        if sparseness.any():
            raise InputError("solver lsq_linear cannot handle a sparseness term; use clarabel")
        from scipy.optimize import lsq_linear

        for j in range(s):
            Pj = P if P.ndim == 2 else P[j]
            # P = L L^T, q = -L b  ->  ||L^T w - b||^2 has the same minimiser
            L = np.linalg.cholesky(Pj)
            b = -np.linalg.solve(L, q[j])
            W[j] = lsq_linear(L.T, b, bounds=(lb, ub), method="bvls").x / d
        return np.clip(W, lower, upper)
    if solver != "clarabel":
        raise InputError(f"unknown weight solver {solver!r}; use clarabel or lsq_linear")
    import scipy.sparse as sp
    from qpsolvers import solve_qp

    Psp = sp.csc_matrix(P) if P.ndim == 2 else None
    for j in range(s):
        Pj = Psp if Psp is not None else sp.csc_matrix(P[j])
        u = None
        for tol in (1e-10, None):  # tight first; clarabel's defaults if that stalls
            opts = {} if tol is None else dict(tol_gap_abs=tol, tol_gap_rel=tol, tol_feas=tol)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                u = solve_qp(Pj, q[j], lb=lb, ub=ub, solver="clarabel", **opts)
            if u is not None and np.isfinite(u).all():
                break
        if u is None or not np.isfinite(u).all():
            u = _bounded_quadratic(P if P.ndim == 2 else P[j], q[j], lb, ub)
        W[j] = u / d
    return np.clip(W, lower, upper)


def scan_sparseness(deltas, offsets, sparseness: float) -> np.ndarray:
    """L1 weights (s, k) for :func:`fit_weights` that charge every shape the same per unit of offset it explains.

    ``sparseness * ||Y_j|| / ||B_i||``: the L1 term becomes
    ``sparseness ||Y_j|| sum_i ||B_i|| w_i``, the lasso on unit-size shapes
    relative to the scan's size. A shape enters a scan when its direction
    explains enough of the scan, whatever its size, and scaling a shape
    (``w B = (w g)(B / g)``, the ambiguity scans cannot resolve) changes
    neither which shapes are selected nor the fit; the per-shape form
    (``sparseness`` alone, ``c_i = ||B_i||^2``) charges large shapes more per
    unit of offset.

    Examples
    --------
    >>> B = np.zeros((2, 1, 3)); B[0, 0, 0] = 1.0; B[1, 0, 1] = 2.0
    >>> np.round(scan_sparseness(B, 3 * B[:1], 0.1), 6).tolist()
    [[0.3, 0.15]]
    """
    B = np.asarray(deltas, dtype=np.float64)
    Y = np.asarray(offsets, dtype=np.float64)
    d = np.linalg.norm(B.reshape(len(B), -1), axis=1)
    y = np.linalg.norm(Y.reshape(len(Y), -1), axis=1)
    return sparseness * y[:, None] / np.maximum(d, 1e-12 * (d.max() if d.size else 1.0) + 1e-300)[None, :]


def add_extras(deltas, offsets, support, min_gain: float = 0.5, min_size: float = 0.3, max_extra: int = 2) -> np.ndarray:
    """Add to each scan's support the unrequested shapes that are a large part of what it shows.

    An actor asked for one expression may also perform some of another (a
    jaw that opens while it moves sideways); the requested shapes would then
    absorb it. Greedy forward selection per scan: with the shapes in
    ``support`` fitted by least squares, the shape outside it whose joint fit
    (positive weight) removes the largest fraction of the scan's remaining
    squared residual enters if that fraction is at least ``min_gain`` and its
    offset (weight times shape) is at least ``min_size`` times that of the
    requested shapes together; at most ``max_extra`` per scan. The size test
    keeps a requested shape's own actor-specific change (a fraction of that
    shape, which another shape may mimic) from being handed to another shape.
    Both tests are ratios within the scan, so they depend neither on the
    units nor on the shapes' sizes, nor on a shape's scale (``w B = (w g)(B / g)``).

    Parameters
    ----------
    deltas : (k, n, 3) float array
    offsets : (s, n, 3) float array
    support : (s, k) bool array
        Each scan's requested shapes (a row with none is left as it is).
    min_gain, min_size, max_extra : float, float, int

    Returns
    -------
    (s, k) bool array
        ``support`` with the extra shapes added.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> B = rng.normal(size=(3, 50, 3))
    >>> Y = np.stack([B[0] + 0.8 * B[2], B[0] + 0.2 * B[2]]) + 0.1 * rng.normal(size=(2, 50, 3))
    >>> add_extras(B, Y, np.array([[True, False, False]] * 2)).astype(int).tolist()  # 0.2 B_2 is too small
    [[1, 0, 1], [1, 0, 0]]
    """
    B = np.asarray(deltas, dtype=np.float64)
    k = len(B)
    Bm = B.reshape(k, -1)
    Y = np.asarray(offsets, dtype=np.float64).reshape(len(offsets), -1)
    H = Bm @ Bm.T
    H = H + 1e-12 * (np.trace(H) / max(k, 1) + 1e-300) * np.eye(k)
    b = Y @ Bm.T  # (s, k)
    yy = np.einsum("ij,ij->i", Y, Y)
    out = np.array(support, dtype=bool, copy=True)
    for j in range(len(Y)):
        S0 = np.nonzero(out[j])[0]
        if len(S0) == 0:
            continue
        S = S0
        for _ in range(max_extra):
            e0 = yy[j] - b[j, S] @ np.linalg.solve(H[np.ix_(S, S)], b[j, S])
            best, gain = -1, min_gain * e0
            for i in np.nonzero(~out[j])[0]:  # candidates (a loop over shapes, each a small dense solve)
                Si = np.append(S, i)
                wi = np.linalg.solve(H[np.ix_(Si, Si)], b[j, Si])
                g = e0 - (yy[j] - b[j, Si] @ wi)
                req = wi[: len(S0)] @ H[np.ix_(S0, S0)] @ wi[: len(S0)]  # the requested shapes' offset, squared
                if wi[-1] > 0 and g >= gain and wi[-1] ** 2 * H[i, i] >= min_size ** 2 * req:
                    best, gain = i, g
            if best < 0:
                break
            out[j, best] = True
            S = np.append(S, best)  # the requested shapes first
    return out


def _on_supports(B, Y, support, sparseness, closeness, guesses, lower, upper, solver, refit=False,
                 support_tol=0.02) -> np.ndarray:
    """:func:`fit_weights` with the weights outside ``support`` (s, k) held at zero: one QP per distinct support."""
    s, k = support.shape
    out = np.zeros((s, k))
    for pattern in np.unique(support, axis=0):
        rows = np.nonzero((support == pattern).all(axis=1))[0]
        idx = np.nonzero(pattern)[0]
        if len(idx):
            g = None if guesses is None else guesses[np.ix_(rows, idx)]
            sp_ = sparseness if np.ndim(sparseness) == 0 else np.asarray(sparseness)[np.ix_(rows, idx)]
            out[np.ix_(rows, idx)] = fit_weights(B[idx], Y[rows], sp_, closeness, g, lower, upper, solver,
                                                 refit=refit, support_tol=support_tol)
    return np.clip(out, lower, upper)


def _bounded_quadratic(P, q, lb, ub) -> np.ndarray:
    """Fallback for a convex box-constrained QP the interior-point solver did not finish: L-BFGS-B."""
    res = minimize(lambda u: (0.5 * u @ P @ u + q @ u, P @ u + q), np.clip(np.zeros(len(q)), lb, ub),
                   jac=True, method="L-BFGS-B", bounds=list(zip(lb, ub)),
                   options=dict(maxiter=10000, ftol=1e-15, gtol=1e-12))
    if not np.isfinite(res.x).all():
        raise InputError("weight QP failed (non-finite solution)")
    return res.x
