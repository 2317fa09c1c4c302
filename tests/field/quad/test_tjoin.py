"""The T-join that makes a quad-dominant mesh pure quad: strips, the matching, and the cut mesh's validity."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from rigkit.field.quad.base import polygon_defects
from rigkit.field.quad.tjoin import min_tjoin, polygon_half_edges, pure_quads, trace_strips


def cube_grid(n: int):
    """A closed quad mesh of the cube [0, n]^3 surface, n x n quads a side, counter-clockwise seen from outside."""
    pts, quads = {}, []

    def vid(p):
        return pts.setdefault(tuple(int(c) for c in p), len(pts))

    for axis in range(3):
        for side in (0, n):
            u, v = (axis + 1) % 3, (axis + 2) % 3
            for i in range(n):
                for j in range(n):
                    corners = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = np.zeros(3)
                        p[axis], p[u], p[v] = side, i + di, j + dj
                        corners.append(vid(p))
                    quads.append(corners if side == n else corners[::-1])
    P = np.array(sorted(pts, key=pts.get), float)
    return P, np.array(quads)


def collapse_edges(P, quads, edges):
    """Collapse grid edges (a, b) into a; the two quads on each become triangles (odd faces a vertex apart)."""
    Q = quads.copy()
    for a, b in edges:
        Q[Q == b] = a
    tris = []
    keep = []
    for f in Q:
        u = [x for k, x in enumerate(f) if x != f[k - 1]]
        (tris if len(u) == 3 else keep).append(u)
    return [np.array(keep), np.array(tris)], P


def odd_degrees(he, ends, chosen):
    odd = np.flatnonzero(he["face_width"] % 2 == 1)
    deg = np.bincount(he["face"][ends[chosen].ravel()], minlength=len(he["face_width"]))
    return deg[odd]


#: edges to collapse (grid points of the 4x4 cube): three apart (six triangles), and two across each other
#: (four triangles; their strips cross, so a quad is cut in four around a centre and a triangle takes three cuts)
CUTS = {"apart": [((1, 1, 4), (2, 1, 4)), ((3, 3, 4), (3, 2, 4)), ((4, 1, 1), (4, 1, 2))],
        "crossing": [((1, 1, 4), (2, 1, 4)), ((2, 3, 4), (2, 2, 4))]}


@pytest.mark.parametrize("case", sorted(CUTS))
def test_collapsed_cube_becomes_pure_quad_with_the_cheapest_strips(case):
    P, quads = cube_grid(4)
    key = {tuple(p): i for i, p in enumerate(P.astype(int).tolist())}
    polys, P = collapse_edges(P, quads, [(key[a], key[b]) for a, b in CUTS[case]])
    n_odd = 2 * len(CUTS[case])
    assert len(polys[1]) == n_odd
    n = len(P)
    he = polygon_half_edges(polys, n)
    ends, length, strip, edge = trace_strips(he)
    fa, fb = he["face"][ends[:, 0]], he["face"][ends[:, 1]]
    odd = np.flatnonzero(he["face_width"] % 2 == 1)
    node = np.full(len(he["face_width"]), -1)
    node[odd] = np.arange(len(odd))
    w = length + 1.0
    chosen = min_tjoin(len(odd), node[fa], node[fb], w)
    assert (odd_degrees(he, ends, chosen) % 2 == 1).all()
    # brute force over every set of strips: the smallest weight in which every odd face has odd degree
    best = np.inf
    for k in range(len(w) + 1):
        for sub in itertools.combinations(range(len(w)), k):
            c = np.zeros(len(w), bool)
            c[list(sub)] = True
            if (odd_degrees(he, ends, c) % 2 == 1).all():
                best = min(best, w[c].sum())
    assert w[chosen].sum() == best
    # and the cut mesh: pure quad, closed, manifold, the sphere's Euler characteristic, no doublet
    X, QF, info = pure_quads(polys, P)
    used = np.unique(QF)
    d = polygon_defects(QF, len(X))
    assert d["open_edges"] == d["duplicate_edges"] == d["pinched_vertices"] == 0
    edges = np.unique(np.sort(np.stack([QF.ravel(), np.roll(QF, -1, 1).ravel()], 1), 1), axis=0)
    assert len(used) - len(edges) + len(QF) == 2
    assert np.bincount(edges.ravel())[used].min() >= 3
    assert info["strip_quads"] == length[chosen].sum() and info["odd_faces"] == n_odd
    # every crossing adds a quad, a quad crossed twice one more (its centre); a triangle with one cut is one
    # quad, with three cuts three around a centre
    cuts = odd_degrees(he, ends, chosen)
    crossed_twice = len(X) - len(P) - info["edge_points"] - (cuts == 3).sum()
    assert len(QF) == len(polys[0]) + info["strip_quads"] + crossed_twice + np.where(cuts == 1, 1, 3).sum()
    if case == "crossing":
        assert crossed_twice > 0


def test_min_tjoin_matches_brute_force_on_random_graphs():
    rng = np.random.default_rng(3)
    for _ in range(25):
        n = int(rng.choice([4, 6, 8]))
        # a random connected multigraph: a spanning path in random order plus extra edges
        perm = rng.permutation(n)
        u = list(perm[:-1])
        v = list(perm[1:])
        for _ in range(int(rng.integers(2, 7))):
            a, b = rng.choice(n, 2, replace=False)
            u.append(a)
            v.append(b)
        u, v = np.array(u), np.array(v)
        w = rng.integers(1, 10, len(u)).astype(float)
        chosen = min_tjoin(n, u, v, w)
        deg = np.bincount(np.r_[u[chosen], v[chosen]], minlength=n)
        assert (deg % 2 == 1).all()
        best = min(w[list(c)].sum() for k in range(len(u) + 1) for c in itertools.combinations(range(len(u)), k)
                   if (np.bincount(np.r_[u[list(c)], v[list(c)]], minlength=n) % 2 == 1).all())
        assert w[chosen].sum() == best
