"""rigkit.face.metrics: the blendshape error and the naive-copy baseline."""

import numpy as np
from scipy.spatial.transform import Rotation

from rigkit.face.metrics import blendshape_error, moving_vertices, naive_copy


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
