"""Valence clean-up of a closed pure-quad mesh by edge rotations (fewer irregular vertices, same quads).

The two quads ``A = (u, v, a2, a3)`` and ``B = (v, u, b2, b3)`` beside the
edge ``u v`` form the hexagon ``(v, a2, a3, u, b2, b3)`` (counter-clockwise).
Its other two diagonals split it into two quads as well:

* ``a2 b2``: quads ``(a2, a3, u, b2)`` and ``(b2, b3, v, a2)``;
* ``a3 b3``: quads ``(a3, u, b2, b3)`` and ``(b3, v, a2, a3)``.

Either rotation takes one edge off ``u`` and ``v`` and gives one to the
diagonal's two ends. A rotation is a candidate when it lowers the
irregularity ``sum |valence - 4|`` (e.g. two valence-5 ends and two valence-3
gainers: -4), leaves no vertex below valence 3, does not create an edge that
exists already, and folds neither new quad: every corner's scaled Jacobian,
measured against the reference normals at its corners
(:func:`~rigkit.field.quad.metrics.corner_measures`), stays above
``min(floor, the two old quads' smallest)`` and above 0. Candidates are
ranked by the irregularity they remove, then by how much they lower the
mean corner deviation of the two quads; each round applies a set of them
whose hexagons share no vertex (each takes it where it ranks first among
the candidates touching any of its six vertices), until none is left. Then
moves that only shift the irregularity (gain 0) are tried where a rotation
after them lowers it; the moves no such rotation used are undone. On the
split (Catmull-Clark) output a valence-4 edge point sits between any two
irregular vertices, so only these two-step moves apply there.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.geometry import scatter_sum
from rigkit.field.quad.base import normalized
from rigkit.field.quad.metrics import corner_measures

#: the new quads' smallest scaled Jacobian must stay above min(this, the old quads' smallest)
SJ_FLOOR = 0.1


def irregularity(QF: np.ndarray, n: int) -> int:
    """``sum |valence - 4|`` over the used vertices of a closed quad mesh (valence = quads around a vertex).

    Examples
    --------
    >>> cube = np.array([[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]])
    >>> irregularity(cube, 8)
    8
    """
    val = np.bincount(np.asarray(QF).ravel(), minlength=n)
    return int(np.abs(val[val > 0] - 4).sum())


def rotation_candidates(X, QF, VN, floor: float = SJ_FLOOR, min_gain: int = 1) -> dict:
    """Every admissible edge rotation of the closed quad mesh ``(X, QF)``, with its gain and new quads.

    Parameters
    ----------
    X : (n, 3) float
    QF : (q, 4) int
        Closed, oriented, edge-manifold pure-quad mesh.
    VN : (n, 3) float
        Unit reference normals at the vertices (the input surface's).
    floor : float
    min_gain : int
        Least irregularity a candidate removes (0: also the moves that shift it).

    Returns
    -------
    dict
        ``fa``, ``fb`` (k,) the two quads, ``new`` (k, 2, 4) their
        replacements, ``hexagon`` (k, 6) vertices, ``gain`` (k,) irregularity
        removed (>= ``min_gain``), ``angle_gain`` (k,) mean corner deviation removed (deg).

    Examples
    --------
    See :func:`rotate_edges`.
    """
    QF = np.asarray(QF, dtype=np.int64)
    n = len(X)
    a = QF.ravel()
    b = np.roll(QF, -1, axis=1).ravel()
    key = np.minimum(a, b) * n + np.maximum(a, b)
    order = np.argsort(key, kind="stable")
    ks = key[order]
    if len(ks) % 2 or np.any(ks[0::2] != ks[1::2]) or np.any(ks[2::2] == ks[1:-1:2]):
        raise ValueError("edge rotations need a closed, edge-manifold quad mesh (every edge in two quads)")
    h1, h2 = order[0::2], order[1::2]  # each edge has exactly two half-edges
    ekeys = key[h1]
    ok = b[h1] == a[h2]  # oriented: the two half-edges run opposite ways
    h1, h2 = h1[ok], h2[ok]
    fa, ka = h1 // 4, h1 % 4
    fb, kb = h2 // 4, h2 % 4
    A = QF[fa[:, None], (ka[:, None] + np.arange(4)) % 4]  # (u, v, a2, a3)
    B = QF[fb[:, None], (kb[:, None] + np.arange(4)) % 4]  # (v, u, b2, b3)
    H = np.stack([A[:, 1], A[:, 2], A[:, 3], A[:, 0], B[:, 2], B[:, 3]], 1)  # v a2 a3 u b2 b3
    Hs = np.sort(H, axis=1)
    distinct = (fa != fb) & np.all(Hs[:, 1:] != Hs[:, :-1], axis=1)
    val = np.bincount(QF.ravel(), minlength=n)

    def cost(x):
        return np.abs(x - 4)

    u, v = H[:, 3], H[:, 0]
    lose = cost(val[u] - 1) - cost(val[u]) + cost(val[v] - 1) - cost(val[v])
    k = len(H)
    # the cheap tests first, per rotation: corners are measured only where they pass
    rotations = []
    for p, r in ((1, 4), (2, 5)):  # diagonal H[p] H[p+3]
        N1 = H[:, [p, p + 1, p + 2, p + 3]]
        N2 = H[:, [p + 3, (p + 4) % 6, (p + 5) % 6, p]]
        x, y = H[:, p], H[:, r]
        gain = -(lose + cost(val[x] + 1) - cost(val[x]) + cost(val[y] + 1) - cost(val[y]))
        dk = np.minimum(x, y) * n + np.maximum(x, y)
        pos = np.clip(np.searchsorted(ekeys, dk), 0, len(ekeys) - 1)
        fresh = ekeys[pos] != dk
        cheap = distinct & fresh & (val[u] >= 4) & (val[v] >= 4) & (gain >= min_gain)
        rotations.append((cheap, gain, N1, N2))
    rows = np.flatnonzero(rotations[0][0] | rotations[1][0])
    old = np.concatenate([A[rows], B[rows]])
    ang0, sj0 = corner_measures(X, old, normalized(VN[old].sum(1)))
    kr = len(rows)
    dev0 = np.zeros(k)
    dev0[rows] = 0.5 * (np.abs(ang0[:kr] - 90).mean(1) + np.abs(ang0[kr:] - 90).mean(1))
    lim = np.zeros(k)
    lim[rows] = np.maximum(np.minimum(floor, np.minimum(sj0[:kr].min(1), sj0[kr:].min(1))), 1e-3)
    out = []
    for cheap, gain, N1, N2 in rotations:
        at = np.flatnonzero(cheap)
        ka = len(at)
        new = np.concatenate([N1[at], N2[at]])
        ang, sj = corner_measures(X, new, normalized(VN[new].sum(1)))
        good = np.zeros(k, bool)
        good[at] = np.minimum(sj[:ka].min(1), sj[ka:].min(1)) > lim[at]
        dev = np.zeros(k)
        dev[at] = 0.5 * (np.abs(ang[:ka] - 90).mean(1) + np.abs(ang[ka:] - 90).mean(1))
        out.append((good, gain, dev0 - dev, np.stack([N1, N2], 1)))
    (g1, gain1, d1, n1), (g2, gain2, d2, n2) = out
    # the better of the two rotations per edge: more irregularity removed, then better corners
    second = g2 & (~g1 | (gain2 > gain1) | ((gain2 == gain1) & (d2 > d1)))
    sel = np.flatnonzero(g1 | g2)
    new = np.where(second[:, None, None], n2, n1)
    return {"fa": fa[sel], "fb": fb[sel], "new": new[sel], "hexagon": H[sel],
            "gain": np.where(second, gain2, gain1)[sel], "angle_gain": np.where(second, d2, d1)[sel]}


def independent(c: dict, n: int, rng) -> dict:
    """The candidates of :func:`rotation_candidates` that rank first among all whose hexagon shares a vertex with theirs.

    Rank: irregularity removed, then corner deviation removed, then a random
    tie-break; no two of the chosen hexagons share a vertex.
    """
    k = len(c["gain"])
    rank = np.empty(k)
    rank[np.lexsort((rng.random(k), c["angle_gain"], c["gain"]))] = np.arange(k)
    best = np.full(n, -1.0)
    np.maximum.at(best, c["hexagon"].ravel(), np.repeat(rank, 6))
    take = np.all(best[c["hexagon"]] == rank[:, None], axis=1)
    return {key: v[take] for key, v in c.items()}


def apply(QF: np.ndarray, c: dict) -> np.ndarray:
    """``QF`` with the (vertex-disjoint) rotations ``c`` applied in place."""
    QF[c["fa"]] = c["new"][:, 0]
    QF[c["fb"]] = c["new"][:, 1]
    return QF


def rotate_edges(X, QF, VN=None, rounds: int = 20, floor: float = SJ_FLOOR) -> tuple[np.ndarray, int]:
    """Greedy edge rotations on a closed pure-quad mesh until none lowers the irregularity (or ``rounds``).

    Parameters
    ----------
    X : (n, 3) float
    QF : (q, 4) int
        Closed, oriented, edge-manifold quads.
    VN : (n, 3) float, optional
        Unit reference normals at the vertices (the input surface's normals
        there); by default the quad mesh's own (sum of the corner normals).
    rounds : int
    floor : float
        Scaled-Jacobian floor of the new quads (see the module docstring).

    Returns
    -------
    QF : (q, 4) int
        The same number of quads, closed, manifold, with no vertex below valence 3.
    rotations : int
        Edges rotated.

    Examples
    --------
    A cube is all valence 3: no rotation lowers its irregularity (the tests
    have a mesh where one does).

    >>> X = np.array([[x, y, z] for x in (0., 1.) for y in (0., 1.) for z in (0., 1.)])
    >>> cube = np.array([[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]])
    >>> QF, rotated = rotate_edges(X, cube)
    >>> rotated, bool((QF == cube).all())
    (0, True)
    """
    QF = np.array(QF, dtype=np.int64)
    n = len(X)
    if VN is None:
        Xq = X[QF]
        c = np.cross(np.roll(Xq, -1, axis=1) - Xq, np.roll(Xq, 1, axis=1) - Xq).sum(1)
        VN = normalized(scatter_sum(QF, np.repeat(c, 4, axis=0), n))
    rng = np.random.default_rng(0)
    total = 0
    for _ in range(rounds):
        c = independent(rotation_candidates(X, QF, VN, floor), n, rng)
        if len(c["gain"]) == 0:
            # no rotation lowers the irregularity: try moves that shift it (gain 0) where a second
            # rotation then lowers it, keeping only the moves that a second rotation used
            z = independent(rotation_candidates(X, QF, VN, floor, min_gain=0), n, rng)
            if len(z["gain"]) == 0:
                break
            trial = apply(QF.copy(), z)
            c = independent(rotation_candidates(X, trial, VN, floor), n, rng)
            if len(c["gain"]) == 0:
                break
            used = np.zeros(n, bool)
            used[c["hexagon"].ravel()] = True
            keep = used[z["hexagon"]].any(axis=1)
            QF = apply(QF, {k: v[keep] for k, v in z.items()})
            total += int(keep.sum())
        QF = apply(QF, c)
        total += len(c["gain"])
    return QF, total
