import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rigkit.core.errors import InputError
from rigkit.face.align import apply_transform, invert_transform, procrustes


def test_recovers_known_rotation_translation_and_scale():
    rng = np.random.default_rng(0)
    X = rng.normal(size=(50, 3))
    R0 = Rotation.random(random_state=3).as_matrix()
    t0 = np.array([1.0, -2.0, 0.5])
    R, t, s = procrustes(X, X @ R0.T + t0)
    assert np.allclose(R, R0, atol=1e-12) and np.allclose(t, t0, atol=1e-12) and s == 1.0
    R, t, s = procrustes(X, 2.5 * X @ R0.T + t0, scale=True)
    assert np.allclose(R, R0, atol=1e-12) and np.allclose(t, t0, atol=1e-12) and np.isclose(s, 2.5)
    # inverse maps back
    Ri, ti, si = invert_transform(R, t, s)
    assert np.allclose(apply_transform(apply_transform(X, R, t, s), Ri, ti, si), X)


def test_reflection_guard_returns_the_best_proper_rotation():
    rng = np.random.default_rng(1)
    X = rng.normal(size=(40, 3)) * [3.0, 2.0, 0.3]  # flattish cloud
    M = np.diag([1.0, 1.0, -1.0])  # mirror: the best orthogonal map is a reflection
    R0 = Rotation.random(random_state=5).as_matrix()
    Y = X @ (R0 @ M).T
    R, t, _ = procrustes(X, Y)
    assert np.isclose(np.linalg.det(R), 1.0)
    # same optimum as scipy's proper-rotation alignment of the centred clouds
    Xc, Yc = X - X.mean(0), Y - Y.mean(0)
    ref, _ = Rotation.align_vectors(Yc, Xc)
    cost = lambda Q: np.sum((Xc @ Q.T - Yc) ** 2)  # noqa: E731
    assert np.isclose(cost(R), cost(ref.as_matrix()), rtol=1e-10)
    # the unguarded SVD answer would be the reflection R0 M, which fits better but is improper
    assert cost(R0 @ M) < cost(R) and np.isclose(np.linalg.det(R0 @ M), -1.0)


def test_batch_matches_single_and_weights_select_points():
    rng = np.random.default_rng(2)
    X = rng.normal(size=(3, 30, 3))
    Rs = Rotation.random(3, random_state=4).as_matrix()
    Y = np.einsum("bij,bnj->bni", Rs, X) + rng.normal(size=(3, 1, 3))
    Y[:, :5] += 10.0  # outliers that weights zero out
    w = np.ones(30)
    w[:5] = 0
    R, t, s = procrustes(X, Y, weights=w)
    for b in range(3):
        Rb, tb, _ = procrustes(X[b, 5:], Y[b, 5:])
        assert np.allclose(R[b], Rb) and np.allclose(t[b], tb) and np.allclose(R[b], Rs[b])


def test_bad_input():
    with pytest.raises(InputError):
        procrustes(np.zeros((2, 3)), np.zeros((2, 3)))
    with pytest.raises(InputError):
        procrustes(np.zeros((5, 3)), np.zeros((6, 3)))
