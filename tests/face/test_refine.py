"""rigkit.face.refine: the per-vertex update, its cross-validation and the noise shrinkage, against references."""

import numpy as np

from rigkit.face.refine import (cross_validate, locality_weights, refine_offsets, scan_folds, selected_error,
                                shrink_to_noise)


def _problem(s, k, n, seed=0):
    rng = np.random.default_rng(seed)
    A = rng.uniform(size=(s, k)) * (rng.uniform(size=(s, k)) < 0.6)
    X = rng.normal(size=(k, n, 3))
    R = np.einsum("jk,knc->jnc", A, X)
    lam = rng.uniform(1.0, 50.0, size=(k, n))
    return A, R, X, lam


def _direct(A, R, lam, beta):
    """Reference: the k x k normal equations of every vertex, one at a time (loops; small sizes only)."""
    k, n = lam.shape
    out = np.zeros((k, n, 3))
    for v in range(n):
        M = A.T @ A + beta * np.diag(lam[:, v])
        out[:, v] = np.linalg.solve(M, A.T @ R[:, v])
    return out


def test_stacked_push_through_solve_matches_the_normal_equations():
    for s, k in ((4, 7), (9, 5)):  # fewer scans than shapes, and more
        A, R, _, lam = _problem(s, k, 23, seed=s)
        x = refine_offsets(A, R, lam, beta=0.3, chunk=5)
        assert np.allclose(x, _direct(A, R, lam, 0.3), atol=1e-10)
        x2, e0 = refine_offsets(A, R, lam, beta=0.3, chunk=7, noise_energy=True)
        assert np.allclose(x2, x, atol=1e-12)
        # e0 is the trace of the noise covariance: compare with the empirical energy of pure-noise updates
        rng = np.random.default_rng(1)
        emp = np.mean([np.einsum("knc,knc->k", *(2 * [refine_offsets(A, rng.normal(size=R.shape), lam, 0.3)]))
                       for _ in range(400)], axis=0)
        assert np.allclose(emp, e0, rtol=0.15)


def test_tiny_beta_recovers_the_change_and_infinite_locality_freezes_it():
    A, R, X, lam = _problem(12, 6, 30)
    assert np.abs(refine_offsets(A, R, lam, beta=1e-10) - X).max() < 1e-6
    lam[2] = np.inf  # shape 2 may not change anywhere, every shape may not change at vertex 5
    lam[:, 5] = np.inf
    x = refine_offsets(A, R, lam, beta=1e-3)
    assert np.abs(x[2]).max() == 0.0 and np.abs(x[:, 5]).max() == 0.0
    A[:, 3] = 0.0  # a shape no scan uses
    assert np.abs(refine_offsets(A, R, lam, beta=1e-3)[3]).max() == 0.0


def test_locality_is_invariant_to_units_and_shape_size():
    rng = np.random.default_rng(0)
    T = rng.normal(size=(3, 40, 3)) * np.array([0.01, 1.0, 100.0])[:, None, None]
    lam = locality_weights(T)
    assert np.allclose(locality_weights(T * np.array([7.0, 0.1, 3.0])[:, None, None]), lam)
    # largest where a shape does not move, smallest where it moves most, for every shape alike
    T[:, :5] = 0.0
    lam = locality_weights(T, kappa=0.1, theta=2.0)
    assert np.allclose(lam[:, :5], 100.0)
    assert np.allclose(lam.min(axis=1), (2 / 1.1) ** 2)


def test_cross_validation_matches_refitting_per_fold_and_finds_the_noise_level():
    rng = np.random.default_rng(3)
    A, R, X, lam = _problem(16, 5, 60, seed=3)
    Rn = R + 0.5 * rng.normal(size=R.shape)
    betas = np.geomspace(1e-3, 10, 9)
    cv = cross_validate(A, Rn, lam, betas, n_folds=4, chunk=17)
    # the eigen-decomposed errors equal refitting every fold at every beta
    ref = []
    for b in betas:
        e = 0.0
        for ho in scan_folds(16, 4):
            tr = np.setdiff1d(np.arange(16), ho)
            x = refine_offsets(A[tr], Rn[tr], lam, b)
            e += np.sum((Rn[ho] - np.einsum("jk,knc->jnc", A[ho], x)) ** 2)
        ref.append(e)
    assert np.allclose(cv["errors"], ref, rtol=1e-9)
    assert 0 < np.argmin(ref) < len(betas) - 1  # noise: neither no regularisation nor all of it
    # every shape here carries signal: refining each helps; all of them together equal the folds' error
    assert (cv["gains"] > 0).all()
    assert np.isclose(selected_error(A, Rn, cv["fold_updates"], np.ones(5, bool)), cv["errors"].min())
    assert np.isclose(selected_error(A, Rn, cv["fold_updates"], np.zeros(5, bool)), cv["baseline"])
    # residuals of pure noise: the most regularisation wins, and it barely changes the held-out fit
    cv0 = cross_validate(A, rng.normal(size=R.shape), lam, betas, n_folds=4)
    assert cv0["beta"] == betas[-1] and cv0["errors"].min() > 0.98 * cv0["baseline"]
    assert np.abs(cv0["gains"]).sum() < 0.02 * cv0["baseline"]


def test_shrinkage_removes_noise_sized_updates_only():
    A, R, X, lam = _problem(10, 4, 200, seed=5)
    rng = np.random.default_rng(0)
    noise = rng.normal(size=R.shape) * 0.1
    x, e0 = refine_offsets(A, noise, lam, 0.1, noise_energy=True)
    assert np.abs(shrink_to_noise(x, e0, 0.01)).max() < 0.3 * np.abs(x).max()
    x, e0 = refine_offsets(A, R + noise, lam, 1e-3, noise_energy=True)
    y = shrink_to_noise(x, e0, 0.01)
    assert np.linalg.norm(y - x) < 0.02 * np.linalg.norm(x)
