"""core.topology.fan_triangulate: the polygon fan, its owners, and what it refuses."""

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.core.topology import fan_triangulate


def test_fan_covers_each_polygon_with_consistent_orientation():
    rng = np.random.default_rng(0)
    polys = [rng.permutation(20)[: rng.integers(3, 8)] for _ in range(30)]
    F, owner = fan_triangulate(polys)
    sizes = np.array([len(p) for p in polys])
    # k-gon -> k-2 triangles, consecutive, each made of its polygon's vertices, all sharing the first one
    assert len(F) == (sizes - 2).sum() and np.array_equal(np.bincount(owner), sizes - 2)
    assert (np.diff(owner) >= 0).all()
    for j, p in enumerate(polys):
        T = F[owner == j]
        assert (T[:, 0] == p[0]).all() and set(T.ravel()) == set(p)
        # every polygon edge appears once, in the polygon's direction (the fan keeps the orientation)
        he = {(a, b) for t in T for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))}
        assert all((p[i], p[(i + 1) % len(p)]) in he for i in range(len(p)))


def test_array_of_quads_matches_the_list_form_and_a_planar_quad_keeps_its_area():
    Q = np.array([[0, 1, 2, 3], [1, 4, 5, 2]])
    Fa, oa = fan_triangulate(Q)
    Fl, ol = fan_triangulate([list(q) for q in Q])
    assert np.array_equal(Fa, Fl) and np.array_equal(oa, ol) and Fa.dtype == np.int64
    V = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [2, 0], [2, 1]], float)
    e1, e2 = V[Fa[:, 1]] - V[Fa[:, 0]], V[Fa[:, 2]] - V[Fa[:, 0]]
    area = 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    assert np.allclose(np.bincount(oa, area), [1.0, 1.0])  # unit squares, counter-clockwise


def test_degenerate_polygon_is_refused():
    with pytest.raises(InputError, match="polygon 1 has 2 vertices"):
        fan_triangulate([[0, 1, 2], [0, 1]])
