import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rigkit.core.errors import InputError
from rigkit.face.pipeline import default_anchors
from rigkit.face.synthetic import (
    blendshape_error,
    expression_units,
    make_synthetic_actor,
    moving_vertices,
    naive_copy,
    unit_regions,
)
from rigkit.face.transfer import deformation_transfer


def test_units_and_regions_of_the_toy(toy):
    g = toy.rig
    units = expression_units(g.names)
    assert [[g.names[i] for i in u] for u in units] == [["browUp_L", "browUp_R"], ["smile_L", "smile_R"],
                                                        ["jawOpen"], ["pucker"]]
    assert unit_regions(g, units).tolist() == [True, False, False, False]  # only the brows are upper face


def test_expression_scans_are_capture_session_like(toy):
    g = toy.rig
    a = make_synthetic_actor(toy, seed=7, n_scans=10, n_holdout=5, active=3)
    req = a.requested > 0
    W = a.weights
    assert req.shape == W.shape and (W[req] > 0).all()
    # requested expressions at strong weights, at most `active` shapes, every unit performed in some scan
    assert W[req].min() >= 0.6 * 0.85 - 1e-12 and W.max() <= 1.0
    assert req.sum(1).max() <= 3 and req.sum(1).min() >= 1
    for u in expression_units(g.names):
        assert req[:, u].any()
    # anything else is a weak unintended co-activation, at most one per scan
    extra = (W > 0) & ~req
    assert extra.sum(1).max() <= 1 and ((W[extra] >= 0.05) & (W[extra] <= 0.2)).all()
    # the identity and the true shapes of a seed do not depend on the kind of scans
    b = make_synthetic_actor(toy, seed=7, n_scans=10, n_holdout=5, active=3, kind="mixes")
    assert np.array_equal(a.neutral, b.neutral) and np.array_equal(a.true_deltas, b.true_deltas)
    assert ((b.weights > 0).sum(1) == 3).all()
    with pytest.raises(InputError, match="kind"):
        make_synthetic_actor(toy, kind="nope")


def test_actor_changes_are_orthogonal_local_and_sized(toy):
    g = toy.rig
    a = make_synthetic_actor(toy, seed=3, n_scans=4, n_holdout=0, change=0.3)
    T, _ = deformation_transfer(g.neutral, g.deltas, a.neutral, g.F, fixed=default_anchors(g))
    C = a.true_deltas - T
    for i in range(g.n_shapes):
        assert abs(np.sum(C[i] * T[i])) < 1e-10 * np.sum(T[i] * T[i])  # no pure rescaling
        assert np.isclose(np.linalg.norm(C[i]), 0.3 * np.linalg.norm(T[i]))
        still = np.linalg.norm(T[i], axis=1) == 0
        assert np.abs(C[i][still]).max() == 0.0  # changes only where the shape moves


def test_blendshape_error_closed_forms(toy):
    g = toy.rig
    D = g.deltas
    assert np.isclose(blendshape_error(1.5 * D, D), 0.5)
    E = D.copy()
    E[0] *= 2.0
    assert np.isclose(blendshape_error(E, D, shapes=[0]), 1.0) and blendshape_error(E, D, shapes=[1, 2]) == 0.0
    assert np.isclose(blendshape_error(E, D), np.linalg.norm(D[0]) / np.linalg.norm(D))
    # vertices that no true shape moves do not count
    v = moving_vertices(D)
    still = np.setdiff1d(np.arange(g.n_vertices), v)
    assert len(still) > 0
    F = D.copy()
    F[:, still] += 1.0
    assert blendshape_error(F, D) == 0.0 and blendshape_error(F, D, vertices=np.arange(g.n_vertices)) > 1.0


def test_naive_copy_is_in_the_actor_frame(toy):
    g = toy.rig
    R = Rotation.from_rotvec([0.2, -0.4, 0.1]).as_matrix()
    assert np.allclose(naive_copy(g, 2.0 * g.neutral @ R.T + 3.0), g.deltas @ R.T)
