import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.face.weights import add_extras, fit_weights, scan_sparseness


@pytest.fixture(scope="module")
def shapes(ict):
    return ict.rig.deltas[::3]  # 18 shapes, strongly correlated (jaw, mouth...)


def test_recovers_the_weights_of_an_exact_mix(shapes):
    rng = np.random.default_rng(0)
    k = len(shapes)
    W = rng.uniform(0, 1, (5, k)) * (rng.uniform(size=(5, k)) < 0.4)
    Y = np.tensordot(W, shapes, axes=(1, 0))
    assert np.abs(fit_weights(shapes, Y) - W).max() < 1e-4  # clarabel interior point
    assert np.abs(fit_weights(shapes, Y, solver="lsq_linear") - W).max() < 1e-7


def test_bounds_sparseness_and_closeness(shapes):
    k = len(shapes)
    # 1.5 x one shape: the bound clips that weight at 1; the result satisfies the KKT conditions
    Y = 1.5 * shapes[2]
    W = fit_weights(shapes, Y[None])
    assert np.isclose(W[0, 2], 1.0, atol=1e-6)
    assert (W >= 0).all() and (W <= 1).all()
    B = shapes.reshape(k, -1)
    grad = B @ (W[0] @ B - Y.ravel()) / np.einsum("ij,ij->i", B, B)  # scaled gradient of the fit
    w = W[0]
    inner = (w > 1e-6) & (w < 1 - 1e-6)
    assert np.abs(grad[inner]).max() < 1e-5
    assert (grad[w <= 1e-6] > -1e-5).all() and (grad[w >= 1 - 1e-6] < 1e-5).all()
    # sparseness lowers the total weight of a noisy mix; zero sparseness fits it better
    rng = np.random.default_rng(1)
    Y = 0.5 * shapes[3] + 0.3 * shapes[7] + 0.01 * rng.normal(size=shapes[0].shape)
    W0 = fit_weights(shapes, Y[None])
    W1 = fit_weights(shapes, Y[None], sparseness=0.05)
    assert W1.sum() < W0.sum()
    assert np.count_nonzero(W1 > 1e-4) <= np.count_nonzero(W0 > 1e-4)
    # closeness pulls guessed weights towards the guess, leaves the others alone
    G = np.full((1, k), np.nan)
    G[0, 3] = 0.9
    Wc = fit_weights(shapes, Y[None], closeness=100.0, guesses=G)
    assert abs(Wc[0, 3] - 0.9) < abs(W0[0, 3] - 0.9) and abs(Wc[0, 3] - 0.9) < 0.01


def test_bad_input(shapes):
    with pytest.raises(InputError):
        fit_weights(shapes, np.zeros((1, 10, 3)))
    with pytest.raises(InputError):
        fit_weights(shapes, shapes[:1], sparseness=0.1, solver="lsq_linear")
    with pytest.raises(InputError):
        fit_weights(shapes, shapes[:1], closeness=1.0, guesses=np.zeros((2, 2)))


def test_refit_removes_the_l1_shrinkage_and_support_holds_zeros(shapes):
    k = len(shapes)
    W = np.zeros((2, k))
    W[0, [1, 5]] = [0.7, 0.5]
    W[1, [2]] = 0.8
    Y = np.tensordot(W, shapes, axes=(1, 0))
    shrunk = fit_weights(shapes, Y, sparseness=0.1)
    assert np.abs(shrunk - W).max() > 0.02  # the L1 term biases the active weights down
    relaxed = fit_weights(shapes, Y, sparseness=0.1, refit=True)
    assert np.abs(relaxed - W).max() < 1e-4
    # a support keeps the other weights at zero and equals the fit on those shapes alone
    support = np.zeros((2, k), bool)
    support[:, [1, 2, 5, 7]] = True
    Ys = Y + 0.3 * shapes[0]  # shape 0 would explain this, but it is not allowed
    Ws = fit_weights(shapes, Ys, support=support)
    assert (Ws[:, ~support[0]] == 0).all()
    assert np.allclose(Ws[:, support[0]], fit_weights(shapes[support[0]], Ys), atol=1e-6)


def test_extras_enter_only_when_large_and_do_not_depend_on_scale_or_units(shapes):
    rng = np.random.default_rng(4)
    k = len(shapes)
    W = np.zeros((3, k))
    W[:, 2] = 0.8  # every scan was asked for shape 2
    W[0, 9] = 0.6  # scan 0 also shows much of shape 9, scan 1 a trace of it
    W[1, 9] = 0.03
    Y = np.tensordot(W, shapes, axes=(1, 0)) + 0.002 * rng.normal(size=(3, *shapes.shape[1:]))
    support = np.zeros((3, k), bool)
    support[:, 2] = True
    out = add_extras(shapes, Y, support)
    assert out[0, 9] and out[0].sum() <= 3 and out[1].sum() == 1 and out[2].sum() == 1
    scaled = shapes * rng.uniform(0.5, 2.0, size=(k, 1, 1))  # w B = (w g)(B / g): the same scans
    assert np.array_equal(add_extras(scaled, Y, support), out)
    assert np.array_equal(add_extras(100 * shapes, 100 * Y, support), out)
    # L1 per unit of offset: a rescaled shape fits with the rescaled weight and is selected the same way
    g = np.ones(k)
    g[9] = 2.0
    W1 = fit_weights(shapes, Y, scan_sparseness(shapes, Y, 0.05), refit=True)
    W2 = fit_weights(shapes * g[:, None, None], Y, scan_sparseness(shapes * g[:, None, None], Y, 0.05), refit=True)
    assert np.allclose(W1, W2 * g, atol=1e-3) and np.array_equal(W1 > 0, W2 > 0)
