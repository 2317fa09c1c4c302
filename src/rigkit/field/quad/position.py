"""The position field: per vertex, the lattice point of a quad grid that follows the cross field.

Instant Meshes' extrinsic 4-PoSy formulation (Jakob et al. 2015): vertex
``i`` (position ``v_i``, normal ``n_i``, cross ``q_i``, ``t_i = n_i x q_i``)
stores ``o_i``, the point of its local lattice ``o_i + s (a q_i + b t_i)``
(integers ``a, b``) nearest ``v_i``. Smoothing makes neighbouring lattices
agree: across an edge ``(i, j)`` both lattices are rounded to the point
nearest the edge's "middle" point, the difference ``o_j' - o_i'`` is the
disagreement, and every vertex moves by the mean disagreement with its
neighbours. The cross is invariant under 90-degree turns, so no matching is
needed for positions.

Differences from Instant Meshes: the orientation is not solved but given
(the rig-guided field); the sweeps are vectorised Jacobi (damped by counting
the vertex itself) instead of coloured Gauss-Seidel; the hierarchy is a
connectivity-respecting voxel clustering (a coarse vertex is a connected set
of fine vertices in one grid cell), solved coarse to fine.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rigkit.core.geometry import scatter_sum
from rigkit.core.topology import graph_components
from rigkit.field.quad.base import normalized, project_tangent, rosy4_average


@dataclass(frozen=True, eq=False)
class Level:
    """One level of the hierarchy: points, normals, crosses, area weights, undirected edges."""

    V: np.ndarray
    N: np.ndarray
    Q: np.ndarray
    A: np.ndarray
    E: np.ndarray


def unique_edges(i: np.ndarray, j: np.ndarray, n: int) -> np.ndarray:
    """Undirected edges ``(min, max)`` among the pairs ``(i, j)``, without self loops and duplicates.

    Examples
    --------
    >>> unique_edges(np.array([0, 1, 2, 2]), np.array([1, 0, 2, 0]), 3).tolist()
    [[0, 1], [0, 2]]
    """
    a, b = np.minimum(i, j), np.maximum(i, j)
    keep = a != b
    key = np.unique(a[keep] * n + b[keep])
    return np.stack([key // n, key % n], axis=1)


def build_hierarchy(fine: Level, min_vertices: int = 100) -> tuple[list[Level], list[np.ndarray]]:
    """Coarsen ``fine`` by connected voxel clusters until fewer than ``min_vertices`` remain.

    Returns
    -------
    levels : list of Level
        ``levels[0]`` is ``fine``.
    parents : list of (n_l,) int arrays
        ``parents[l][k]`` is the vertex of level ``l + 1`` that vertex ``k`` of level ``l`` belongs to.

    Examples
    --------
    A strip of 6 points in a row coarsens into fewer points:

    >>> V = np.c_[np.arange(6.0), np.zeros(6), np.zeros(6)]
    >>> N = np.tile([0.0, 0, 1], (6, 1)); Q = np.tile([1.0, 0, 0], (6, 1))
    >>> E = np.c_[np.arange(5), np.arange(1, 6)]
    >>> levels, parents = build_hierarchy(Level(V, N, Q, np.ones(6), E), min_vertices=3)
    >>> [len(lv.V) for lv in levels][-1] < 6
    True
    """
    levels, parents = [fine], []
    lv = fine
    cell = 2.0 * float(np.linalg.norm(lv.V[lv.E[:, 0]] - lv.V[lv.E[:, 1]], axis=1).mean()) if len(lv.E) else 1.0
    while len(lv.V) > min_vertices and len(lv.E):
        n = len(lv.V)
        key = np.floor((lv.V - lv.V.min(0)) / cell).astype(np.int64)
        key = (key[:, 0] * 1_000_003 + key[:, 1]) * 1_000_033 + key[:, 2]
        same = key[lv.E[:, 0]] == key[lv.E[:, 1]]
        Es = lv.E[same]
        nc, lab = graph_components(Es, n)
        cell *= 2.0
        if nc > 0.8 * n:  # too little reduction at this cell size: try a bigger cell
            if nc == n and cell > 1e6:
                break
            continue
        A = np.bincount(lab, weights=lv.A, minlength=nc)
        Vc = scatter_sum(lab, lv.V * lv.A[:, None], nc) / A[:, None]
        Nc = normalized(scatter_sum(lab, lv.N * lv.A[:, None], nc))
        Qc = rosy4_average(lv.Q, lab, Nc, lv.A, nc)
        Ec = unique_edges(lab[lv.E[:, 0]], lab[lv.E[:, 1]], nc)
        lv = Level(Vc, Nc, Qc, A, Ec)
        levels.append(lv)
        parents.append(lab)
    return levels, parents


def middle_point(p0, n0, p1, n1) -> np.ndarray:
    """The point nearest both ``p0`` and ``p1`` on the two tangent planes (row-wise; Instant Meshes' formula).

    Examples
    --------
    >>> middle_point(np.array([[0.0, 0, 0]]), np.array([[0.0, 0, 1]]),
    ...              np.array([[2.0, 0, 0]]), np.array([[0.0, 0, 1]])).tolist()
    [[1.0, 0.0, 0.0]]
    """
    n0p0 = (n0 * p0).sum(1)
    n0p1 = (n0 * p1).sum(1)
    n1p0 = (n1 * p0).sum(1)
    n1p1 = (n1 * p1).sum(1)
    n0n1 = (n0 * n1).sum(1)
    denom = 1.0 / (1.0 - n0n1 * n0n1 + 1e-4)
    l0 = 2.0 * (n0p1 - n0p0 - n0n1 * (n1p0 - n1p1)) * denom
    l1 = 2.0 * (n1p0 - n1p1 - n0n1 * (n0p1 - n0p0)) * denom
    return 0.5 * (p0 + p1) - 0.25 * (n0 * l0[:, None] + n1 * l1[:, None])


def lattice_round(O, Q, T, P, s) -> np.ndarray:
    """The point of each lattice ``O + s (a Q + b T)`` nearest ``P`` (row-wise, integers ``a, b`` by rounding).

    ``s`` is one spacing or one per row.

    Examples
    --------
    >>> lattice_round(np.zeros((1, 3)), np.array([[1.0, 0, 0]]), np.array([[0.0, 1, 0]]),
    ...               np.array([[1.4, -0.6, 0]]), 1.0).tolist()
    [[1.0, -1.0, 0.0]]
    """
    s = np.asarray(s, dtype=np.float64)
    ab = lattice_coords(O, Q, T, P, s)
    return O + (s[:, None] if s.ndim else s) * (ab[:, :1] * Q + ab[:, 1:] * T)


def lattice_coords(O, Q, T, P, s) -> np.ndarray:
    """Integer coordinates ``(a, b)`` (as floats) of the point of each lattice ``O + s (a Q + b T)`` nearest ``P``.

    Examples
    --------
    >>> lattice_coords(np.zeros((1, 3)), np.array([[1.0, 0, 0]]), np.array([[0.0, 1, 0]]),
    ...                np.array([[1.4, -0.6, 0]]), 1.0).tolist()
    [[1.0, -1.0]]
    """
    d = P - O
    return np.stack([np.rint((Q * d).sum(1) / s), np.rint((T * d).sum(1) / s)], 1)


def edge_spacing(s, E: np.ndarray) -> np.ndarray:
    """Lattice spacing of every edge: ``s`` itself, or the mean of its two ends' where ``s`` is per vertex.

    Examples
    --------
    >>> edge_spacing(2.0, np.array([[0, 1]])).tolist(), edge_spacing(np.array([1.0, 3.0]), np.array([[0, 1]])).tolist()
    ([2.0], [2.0])
    """
    s = np.asarray(s, dtype=np.float64)
    return np.full(len(E), float(s)) if s.ndim == 0 else 0.5 * (s[E[:, 0]] + s[E[:, 1]])


def smooth_positions(lv: Level, O: np.ndarray, s, iterations: int) -> np.ndarray:
    """``iterations`` damped Jacobi sweeps of the position field on one level.

    Parameters
    ----------
    lv : Level
    O : (n, 3) float
        Current lattice points (one per vertex, near the vertex).
    s : float or (n,) float
        Lattice spacing, one or per vertex (an edge's two lattices are
        compared at the mean of its ends' spacings).
    iterations : int

    Returns
    -------
    (n, 3) float
        The smoothed lattice points, each the lattice point nearest its vertex.

    Examples
    --------
    Two neighbours in a plane with lattices offset by half a cell agree after smoothing:

    >>> V = np.array([[0.0, 0, 0], [0.3, 0, 0]]); N = np.tile([0.0, 0, 1], (2, 1))
    >>> Q = np.tile([1.0, 0, 0], (2, 1)); lv = Level(V, N, Q, np.ones(2), np.array([[0, 1]]))
    >>> O = smooth_positions(lv, np.array([[0.0, 0, 0], [0.5, 0, 0]]), 1.0, 20)
    >>> bool(np.linalg.norm(O[0] - O[1]) < 1e-3)
    True
    """
    V, N, Q = lv.V, lv.N, lv.Q
    T = np.cross(N, Q)
    n = len(V)
    i = np.concatenate([lv.E[:, 0], lv.E[:, 1]])
    j = np.concatenate([lv.E[:, 1], lv.E[:, 0]])
    mid = middle_point(V[i], N[i], V[j], N[j])
    deg = np.bincount(i, minlength=n).astype(np.float64) + 1.0
    Qi, Ti, Qj, Tj = Q[i], T[i], Q[j], T[j]
    se = edge_spacing(s, np.stack([i, j], 1))
    for _ in range(iterations):
        oi = lattice_round(O[i], Qi, Ti, mid, se)
        oj = lattice_round(O[j], Qj, Tj, oi, se)
        d = oj - oi
        acc = scatter_sum(i, d, n)
        O = O + acc / deg[:, None]
        O = V + project_tangent(O - V, N)
        O = lattice_round(O, Q, T, V, s)
    return O


def position_field(levels: list[Level], parents: list[np.ndarray], s, iterations: int) -> np.ndarray:
    """Solve the position field coarse to fine over the hierarchy; returns the finest level's lattice points.

    ``s`` is the lattice spacing: one number, or one per vertex of the finest
    level (a coarse vertex gets its fine vertices' area-weighted mean).

    Examples
    --------
    >>> V = np.c_[np.arange(8.0) * 0.25, np.zeros(8), np.zeros(8)]
    >>> N = np.tile([0.0, 0, 1], (8, 1)); Q = np.tile([1.0, 0, 0], (8, 1))
    >>> lv = Level(V, N, Q, np.ones(8), np.c_[np.arange(7), np.arange(1, 8)])
    >>> levels, parents = build_hierarchy(lv, min_vertices=3)
    >>> O = position_field(levels, parents, 1.0, 30)
    >>> int(len(np.unique(np.round(O[:, 0], 6))))  # 8 points 0.25 apart on a unit lattice
    2
    """
    spacing = [np.asarray(s, dtype=np.float64)]
    for lvl, lab in enumerate(parents):  # per-vertex spacing carried up the hierarchy
        if spacing[-1].ndim == 0:
            spacing.append(spacing[-1])
        else:
            A, Ac = levels[lvl].A, levels[lvl + 1].A
            spacing.append(np.bincount(lab, weights=A * spacing[-1], minlength=len(Ac)) / Ac)
    top = levels[-1]
    O = top.V.copy()
    O = smooth_positions(top, O, spacing[-1], iterations * 2)
    for lvl in range(len(levels) - 2, -1, -1):
        lv = levels[lvl]
        O = O[parents[lvl]]
        O = lv.V + project_tangent(O - lv.V, lv.N)
        T = np.cross(lv.N, lv.Q)
        O = lattice_round(O, lv.Q, T, lv.V, spacing[lvl])
        O = smooth_positions(lv, O, spacing[lvl], iterations)
    return O
