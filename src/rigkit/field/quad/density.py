"""Local lattice spacing: finer where the surface is thin (fingers, toes, ears, tails).

A lattice of spacing ``s`` cannot wrap a tube whose circumference holds
fewer than three or four of its cells: the extraction merges the tube's
sides and the quads cut the part off (the armadillo's toes and fingers at
2.5k-5k quads). The thickness measure is the radius of the largest ball
inside the surface that touches it at the vertex (the shrinking-ball
method of Ma et al. 2012, on the vertices): on a tube of radius ``R`` it is
``R`` (the circumferential curvature), on a plate of thickness ``t`` it is
``t / 2``, and on a body much thicker than a cell it is capped.

The spacing factor is ``f = clip(per_radius * r / s, min_factor, 1)``:
``per_radius`` (``QuadParams.thin_parts``, 2.4) keeps about three cells around a tube
(``2 pi r / (2.4 r)``) down to :data:`MIN_FACTOR`; then ``log f`` is averaged over about a cell so the
spacing changes gradually (the position field's neighbours must round to
compatible lattices).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

#: Smallest spacing factor: the thinnest part gets cells at most this much smaller than the rest.
MIN_FACTOR = 0.25


def inscribed_radius(V: np.ndarray, N: np.ndarray, cap: float, iterations: int = 30) -> np.ndarray:
    """Radius of the largest empty ball inside the surface touching each vertex, capped at ``cap``.

    Shrinking balls: start with radius ``cap`` on the inward normal; while
    another vertex ``q`` lies inside the ball, shrink it to the ball through
    ``q`` that still touches the vertex tangentially,
    ``r = |q - p|^2 / (2 n . (q - p))``, ``n`` the inward normal.

    Parameters
    ----------
    V : (n, 3) float
        Surface vertices.
    N : (n, 3) float
        Outward unit normals.
    cap : float
        Largest radius looked for (a vertex whose ball of this radius is empty gets ``cap``).
    iterations : int

    Returns
    -------
    (n,) float

    Examples
    --------
    Points on a cylinder of radius 0.5 (normals outward): the balls are the cylinder's radius.

    >>> t, z = np.meshgrid(np.linspace(0, 2 * np.pi, 40, endpoint=False), np.linspace(-2, 2, 41))
    >>> V = np.c_[0.5 * np.cos(t.ravel()), 0.5 * np.sin(t.ravel()), z.ravel()]
    >>> N = np.c_[np.cos(t.ravel()), np.sin(t.ravel()), np.zeros(t.size)]
    >>> r = inscribed_radius(V, N, cap=3.0)
    >>> bool(np.allclose(r, 0.5, atol=0.02))
    True
    """
    tree = cKDTree(V)
    n_in = -np.asarray(N, dtype=np.float64)
    r = np.full(len(V), float(cap))
    todo = np.arange(len(V))
    for _ in range(iterations):
        if todo.size == 0:
            break
        p, nn = V[todo], n_in[todo]
        c = p + nn * r[todo, None]
        d, k = tree.query(c, k=2)
        # the nearest vertex other than the ball's own
        own = k[:, 0] == todo
        q_idx = np.where(own, k[:, 1], k[:, 0])
        dq = np.where(own, d[:, 1], d[:, 0])
        inside = dq < r[todo] * (1.0 - 1e-6)
        todo, q_idx = todo[inside], q_idx[inside]
        if todo.size == 0:
            break
        pq = V[q_idx] - V[todo]
        along = (pq * n_in[todo]).sum(1)
        shrunk = (pq * pq).sum(1) / np.maximum(2.0 * along, 1e-300)
        # a vertex behind the tangent plane (along <= 0) cannot be inside a ball on the inward side
        shrunk = np.where(along > 0, shrunk, r[todo])
        stuck = shrunk >= r[todo] * (1.0 - 1e-9)
        r[todo] = np.minimum(shrunk, r[todo])
        todo = todo[~stuck]
    return r


def spacing_factor(radius: np.ndarray, s: float, E: np.ndarray, A: np.ndarray, passes: int,
                   per_radius: float, min_factor: float = MIN_FACTOR) -> np.ndarray:
    """Per-vertex factor (``min_factor``..1) on the lattice spacing ``s``, smoothed over ``passes`` neighbour averages.

    Parameters
    ----------
    radius : (n,) float
        :func:`inscribed_radius` of each vertex.
    s : float
        The uniform lattice spacing.
    E : (e, 2) int
        Undirected edges.
    A : (n,) float
        Vertex areas (weights of the averaging).
    passes : int
        Jacobi passes of area-weighted averaging of ``log f`` over each vertex and its neighbours.
    per_radius : float
        Lattice cells allowed per inscribed radius (``f = per_radius * radius / s``, clipped).

    Returns
    -------
    (n,) float

    Examples
    --------
    >>> E = np.array([[0, 1], [1, 2]])
    >>> spacing_factor(np.array([10.0, 10.0, 10.0]), 1.0, E, np.ones(3), 2, 1.6).tolist()
    [1.0, 1.0, 1.0]
    >>> f = spacing_factor(np.array([10.0, 0.1, 10.0]), 1.0, E, np.ones(3), 0, 1.6)
    >>> [round(x, 2) for x in f.tolist()]
    [1.0, 0.25, 1.0]
    """
    g = np.log(np.clip(per_radius * np.asarray(radius) / float(s), min_factor, 1.0))
    n = len(g)
    i = np.concatenate([E[:, 0], E[:, 1], np.arange(n)])
    j = np.concatenate([E[:, 1], E[:, 0], np.arange(n)])
    w = A[j]
    den = np.maximum(np.bincount(i, weights=w, minlength=n), 1e-300)  # a zero-area spot gets f = 1, not NaN
    for _ in range(passes):
        g = np.bincount(i, weights=w * g[j], minlength=n) / den
    return np.exp(g)
