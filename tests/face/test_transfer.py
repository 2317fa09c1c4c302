import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rigkit.face.pipeline import default_anchors
from rigkit.face.transfer import GradientOperator, deformation_transfer, shape_gradients


@pytest.fixture(scope="module")
def ict12(ict):
    g = ict.rig
    sel = np.arange(0, g.n_shapes, 4)  # 14 of the 53 shapes keep the test quick; the system is the same
    return g, g.deltas[sel], default_anchors(g)


def test_transfer_onto_itself_returns_the_generic_deltas(ict12):
    g, D, anchors = ict12
    out, _ = deformation_transfer(g.neutral, D, g.neutral, g.F, fixed=anchors)
    assert np.linalg.norm(out - D) / np.linalg.norm(D) < 1e-8


def test_transfer_onto_moved_scaled_copy_returns_moved_scaled_deltas(ict12):
    g, D, anchors = ict12
    R = Rotation.from_rotvec([0.3, -1.1, 0.7]).as_matrix()
    s, t = 1.8, np.array([5.0, -3.0, 20.0])
    out, _ = deformation_transfer(g.neutral, D, s * g.neutral @ R.T + t, g.F, fixed=anchors)
    expect = s * D @ R.T
    assert np.linalg.norm(out - expect) / np.linalg.norm(expect) < 1e-8


def test_transfer_onto_another_identity_is_not_a_copy(ict):
    # a different face gets different (but similar) offsets: the transfer is not the identity map
    g = ict.rig
    N = g.neutral + 1.5 * ict.identity_deltas[0]
    out, _ = deformation_transfer(g.neutral, g.deltas[[26]], N, g.F, fixed=default_anchors(g))
    rel = np.linalg.norm(out - g.deltas[[26]]) / np.linalg.norm(g.deltas[[26]])
    assert 1e-3 < rel < 0.5


def test_operator_round_trip_rigid_gradient_and_stationary(toy):
    g = toy.rig
    fixed = np.arange(0, g.n_vertices, 7)
    op = GradientOperator(g.neutral, g.F, fixed=fixed)
    rng = np.random.default_rng(0)
    X = rng.normal(size=(2, op.n + op.m, 3))
    X[:, fixed] = 0
    # the normal equations reproduce any offsets that honour the constraints
    assert np.allclose(op.solve(op.apply(X), full=True), X, atol=1e-9)
    # a rotated copy has delta gradient R - I on every triangle
    R = Rotation.from_rotvec([0.2, 0.1, -0.3]).as_matrix()
    G = op.gradients(g.neutral @ R.T + 1.0)
    assert np.allclose(G, R - np.eye(3), atol=1e-12)
    # stationary vertices stay put in a transfer
    out, _ = deformation_transfer(g.neutral, g.deltas, g.neutral * 1.1, g.F, operator=op)
    assert np.abs(out[:, fixed]).max() == 0.0
    assert np.allclose(shape_gradients(g.neutral, g.neutral + g.deltas, g.F), op.gradients(g.neutral + g.deltas))
