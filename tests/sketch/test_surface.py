"""The shared surface operations of inflation, cut and merge (rigkit.sketch.surface)."""

from __future__ import annotations

import numpy as np

from rigkit.core.topology import vertex_adjacency
from rigkit.sketch.surface import grow_ring, smooth_vertices, uniform_average
from tests.sketch.conftest import built_model


def test_uniform_average_is_the_neighbour_mean():
    m = built_model("worm").parts[0].mesh
    A = uniform_average(m.F, m.n_vertices)
    np.testing.assert_allclose(np.asarray(A.sum(axis=1)).ravel(), 1.0)
    adj = vertex_adjacency(m.F, m.n_vertices).tolil().rows
    i = 17
    np.testing.assert_allclose((A @ m.V)[i], m.V[adj[i]].mean(axis=0), atol=1e-15)


def test_grow_ring_adds_exactly_the_neighbours():
    m = built_model("worm").parts[0].mesh
    mask = np.zeros(m.n_vertices, bool)
    mask[[3, 400]] = True
    before = mask.copy()
    grown = grow_ring(m.F, mask)
    adj = vertex_adjacency(m.F, m.n_vertices)
    expect = mask | (adj @ mask.astype(float) > 0)
    np.testing.assert_array_equal(grown, expect)
    np.testing.assert_array_equal(mask, before)  # the input is not modified


def test_smooth_vertices_moves_only_the_masked_vertices_and_reduces_the_laplacian():
    m = built_model("star").parts[0].mesh
    rng = np.random.default_rng(0)
    V = m.V + 0.002 * rng.standard_normal(m.V.shape)
    move = np.zeros(m.n_vertices, bool)
    move[: m.n_vertices // 2] = True
    A = uniform_average(m.F, m.n_vertices)
    S = smooth_vertices(V, m.F, move, 5)
    np.testing.assert_array_equal(S[~move], V[~move])
    lap = lambda X: np.linalg.norm((A @ X - X)[move], axis=1).mean()  # noqa: E731
    assert lap(S) < 0.5 * lap(V)
    assert smooth_vertices(V, m.F, move, 0) is V
