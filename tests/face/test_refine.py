import numpy as np

from rigkit.face.refine import prior_weights, refine_gradients


def _problem(s, k, m, seed=0):
    rng = np.random.default_rng(seed)
    A = rng.uniform(size=(s, k))
    Dtrue = rng.normal(size=(k, m, 3, 3))
    G = np.einsum("jk,kmab->jmab", A, Dtrue)
    Dstar = Dtrue + 0.3 * rng.normal(size=Dtrue.shape)
    return A, G, Dtrue, Dstar


def _direct(A, G, Dstar, beta, kappa, theta):
    """Reference: one dense solve per triangle and gradient entry (loops; small sizes only)."""
    k, m = Dstar.shape[:2]
    w = beta * prior_weights(Dstar, kappa, theta)
    out = np.empty_like(Dstar)
    for t in range(m):
        M = A.T @ A + np.diag(w[:, t])
        rhs = A.T @ G[:, t].reshape(len(A), 9) + w[:, t, None] * Dstar[:, t].reshape(k, 9)
        out[:, t] = np.linalg.solve(M, rhs).reshape(k, 3, 3)
    return out


def test_batched_solves_match_a_per_triangle_reference():
    for s, k in ((4, 7), (9, 5)):  # Woodbury path (s < k) and direct path
        A, G, _, Dstar = _problem(s, k, 23, seed=s)
        D = refine_gradients(A, G, Dstar, beta=0.3, kappa=0.1, theta=2.0, chunk=5)
        assert np.allclose(D, _direct(A, G, Dstar, 0.3, 0.1, 2.0), atol=1e-10)


def test_exact_data_with_tiny_beta_recovers_true_gradients():
    A, G, Dtrue, Dstar = _problem(12, 6, 30)
    D = refine_gradients(A, G, Dstar, beta=1e-9)
    assert np.abs(D - Dtrue).max() < 1e-6
    # a large beta returns the prior
    D = refine_gradients(A, G, Dstar, beta=1e9)
    assert np.abs(D - Dstar).max() < 1e-6


def test_fixed_shapes_keep_the_prior_and_their_share_is_removed():
    A, G, Dtrue, Dstar = _problem(12, 6, 10)
    free = np.array([True, False, True, True, False, True])
    Dstar[~free] = Dtrue[~free]  # the kept shapes are right
    D = refine_gradients(A, G, Dstar, beta=1e-9, free=free)
    assert np.array_equal(D[~free], Dstar[~free])
    assert np.abs(D - Dtrue).max() < 1e-6


def test_prior_weights_formula():
    D = np.zeros((2, 3, 3, 3))
    D[1, 0] = np.eye(3)  # Frobenius norm sqrt(3)
    w = prior_weights(D, kappa=0.1, theta=2.0)
    assert np.isclose(w[0, 0], 100.0)
    n = np.sqrt(3)
    assert np.isclose(w[1, 0], ((1 + n) / (0.1 + n)) ** 2)
