"""Pure quads from a quad-dominant mesh, locally: a minimum T-join of quad strips between its odd faces.

An odd-sided face (a left-over triangle, a pentagon) cannot be cut into
quads; an even one can. A new point on an edge changes the side count of
the two faces beside it by one, and to keep a quad a quad it must be cut in
two across to a point on its opposite edge, which passes the point on
through the quad strip until it reaches an odd face. So every side of an odd
face starts a **strip** (the quads crossed from it, straight across, to a
side of another odd face; every edge lies on exactly one strip), and a set
of strips gives every face an even side count exactly when every odd face is
the end of an odd number of them: a T-join in the graph whose nodes are the
odd faces and whose edges are the strips. The cheapest one (weight: the
points a strip adds, quads crossed + 1) is found the classical way:
shortest paths between the odd faces in that graph, a minimum-weight perfect
matching of the odd faces on those distances (networkx's blossom algorithm,
on each face's nearest candidates, more where that leaves a face unmatched),
and the symmetric difference of the matched paths.

Then every quad on a chosen strip is cut in two (in four, with a centre
point, where two strips cross it), and every odd face, now a ``2m``-gon, is
split: a 4-gon is one quad; a 6-gon into two quads by the diagonal, or three
around a centre, whichever gives the better corners; larger ones into ``m``
quads around a centre point (joined to every other corner, the better of
the two ways). The result is pure quad, closed and manifold, with the
quad-dominant mesh's vertices kept. Where a strip of no quads joins two
triangles that both become one quad, its point is a doublet (valence 2):
the two quads are merged back (:func:`dissolve_doublets`). Not checked
here: two odd faces that share two opposite corners and both take the
diagonal between them (never seen on the benchmark meshes; the pipeline's
validity statistics would show it as a duplicate edge).
"""

from __future__ import annotations

import networkx as nx
import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from rigkit.field.quad.base import lookup_edge_points
from rigkit.field.quad.metrics import corner_measures

#: matching candidates per odd face (its nearest odd faces by strip distance); doubled while a face is left unmatched
NEAREST = 12


def polygon_half_edges(polys: list, n: int) -> dict:
    """Half-edges of a mixed polygon mesh (``polys``: one (k, d) array per width ``d``).

    Returns a dict of arrays over the half-edges ``h`` (faces numbered in
    the order of ``polys``, each face's sides in order, side ``k`` from
    corner ``k`` to ``k + 1``): ``face``, ``side``, ``width`` (of its face),
    ``a``, ``b`` (its ends), ``twin`` (-1 where there is none), ``edge`` (an
    undirected edge number) and per face ``start`` (its first half-edge) and
    ``width``.

    Examples
    --------
    >>> he = polygon_half_edges([np.array([[0, 1, 2, 3]]), np.array([[1, 0, 4]])], 5)
    >>> he["twin"].tolist(), int(he["edge"].max()) + 1  # one side shared, 6 edges
    ([4, -1, -1, -1, 0, -1, -1], 6)
    """
    widths = np.concatenate([np.full(len(p), p.shape[1]) for p in polys]).astype(np.int64)
    start = np.r_[0, np.cumsum(widths)[:-1]].astype(np.int64)
    a = np.concatenate([p.ravel() for p in polys]).astype(np.int64)
    b = np.concatenate([np.roll(p, -1, axis=1).ravel() for p in polys]).astype(np.int64)
    face = np.repeat(np.arange(len(widths)), widths)
    side = np.arange(len(a)) - start[face]
    key = a * n + b
    order = np.argsort(key, kind="stable")
    pos = np.clip(np.searchsorted(key[order], b * n + a), 0, max(len(a) - 1, 0))
    twin = np.where(key[order][pos] == b * n + a, order[pos], -1) if len(a) else np.zeros(0, np.int64)
    _, edge = np.unique(np.minimum(a, b) * n + np.maximum(a, b), return_inverse=True)
    return {"face": face, "side": side, "width": widths[face], "a": a, "b": b, "twin": twin,
            "edge": edge.ravel(), "start": start, "face_width": widths}


def trace_strips(he: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Every strip between two odd faces: its two end half-edges, its length in quads, and its edges.

    Starts at every side of every odd face and walks across quads (in
    through one side, out through the opposite one) until an odd face is
    reached; each strip is kept once (from its end with the smaller
    half-edge number) and strips from an odd face back to itself are
    dropped (they never help a T-join).

    Returns
    -------
    ends : (s, 2) int
        The two end half-edges (each in an odd face).
    length : (s,) int
        Quads crossed.
    strip, edge : (k,) int
        Strip ``strip[i]`` marks undirected edge ``edge[i]`` (its ``length + 1`` edges).
    """
    face, side, width, twin, start = he["face"], he["side"], he["width"], he["twin"], he["start"]
    h0 = np.flatnonzero(width % 2 == 1)
    cur = twin[h0]
    length = np.zeros(len(h0), np.int64)
    rec_s, rec_e = [np.arange(len(h0))], [he["edge"][h0]]
    active = np.flatnonzero((cur >= 0) & (width[cur] == 4))
    for _ in range(len(face)):
        if len(active) == 0:
            break
        c = cur[active]
        out = start[face[c]] + (side[c] + 2) % 4
        rec_s.append(active)
        rec_e.append(he["edge"][out])
        length[active] += 1
        cur[active] = twin[out]
        active = active[(cur[active] >= 0) & (width[cur[active]] == 4)]
    keep = (h0 < cur) & (face[h0] != face[cur])  # cur < 0: an open side (not on a closed mesh)
    idx = np.cumsum(keep) - 1
    rs, re = np.concatenate(rec_s), np.concatenate(rec_e)
    sel = keep[rs]
    return np.stack([h0[keep], cur[keep]], 1), length[keep], idx[rs[sel]], re[sel]


def min_tjoin(n_nodes: int, u: np.ndarray, v: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Minimum-weight set of graph edges in which every node has odd degree.

    Parameters
    ----------
    n_nodes : int
        Nodes ``0..n_nodes-1``; each connected component must hold an even number of them.
    u, v : (e,) int
        Edge ends (parallel edges allowed; no loops).
    w : (e,) float
        Positive weights.

    Returns
    -------
    (e,) bool
        The chosen edges.

    Examples
    --------
    A square 0-1-2-3 with a heavy side 1-2 and a diagonal 0-2: every node
    needs odd degree; {01, 23} (weight 2) beats {12, 03} (6) and any set
    with the diagonal:

    >>> u, v = np.array([0, 1, 2, 3, 0]), np.array([1, 2, 3, 0, 2])
    >>> min_tjoin(4, u, v, np.array([1.0, 5.0, 1.0, 1.0, 1.5])).tolist()
    [True, False, True, False, False]
    """
    chosen = np.zeros(len(u), bool)
    if n_nodes == 0:
        return chosen
    # the lightest of parallel edges
    lo, hi = np.minimum(u, v), np.maximum(u, v)
    order = np.lexsort((w, hi, lo))
    first = order[np.r_[True, (lo[order][1:] != lo[order][:-1]) | (hi[order][1:] != hi[order][:-1])]]
    G = sp.coo_matrix((w[first], (lo[first], hi[first])), shape=(n_nodes, n_nodes)).tocsr()
    eid = sp.coo_matrix((first + 1.0, (lo[first], hi[first])), shape=(n_nodes, n_nodes)).tocsr()
    D, pred = dijkstra(G, directed=False, return_predecessors=True)
    pairs = perfect_matching(D)
    # walk every matched pair's shortest path back from its second node, all pairs at once
    src, cur = pairs[:, 0], pairs[:, 1].copy()
    toggles = []
    while len(cur):
        p = pred[src, cur]
        a, b = np.minimum(p, cur), np.maximum(p, cur)
        toggles.append(np.asarray(eid[a, b]).ravel().astype(np.int64) - 1)
        cur, src = p[p != src], src[p != src]
    if toggles:
        t = np.concatenate(toggles)
        chosen[np.flatnonzero(np.bincount(t, minlength=len(u)) % 2)] = True
    return chosen


def perfect_matching(D: np.ndarray) -> np.ndarray:
    """Minimum-weight perfect matching of the nodes on the distance matrix ``D`` (inf: not connected); (k, 2) pairs.

    Blossom (networkx, maximum cardinality first) on each node's
    :data:`NEAREST` nearest, the candidate count doubled until every node is
    matched (the whole component at the end).

    Examples
    --------
    >>> D = np.array([[0, 1, 3, 3], [1, 0, 3, 9], [3, 3, 0, 1], [3, 9, 1, 0.0]])
    >>> sorted(map(sorted, perfect_matching(D).tolist()))
    [[0, 1], [2, 3]]
    """
    n = len(D)
    k = NEAREST
    big = float(np.max(D[np.isfinite(D)], initial=0.0)) + 1.0
    Dm = np.where(np.eye(n, dtype=bool), np.inf, D)
    while True:
        kk = min(k, n - 1)
        near = np.argpartition(Dm, kk - 1, axis=1)[:, :kk] if kk < n - 1 else np.tile(np.arange(n), (n, 1))
        i = np.repeat(np.arange(n), near.shape[1])
        j = near.ravel()
        finite = np.isfinite(Dm[i, j])
        ok, back = (i < j) & finite, (i > j) & finite
        a = np.r_[i[ok], j[back]]
        b = np.r_[j[ok], i[back]]
        g = nx.Graph()
        g.add_nodes_from(range(n))
        g.add_weighted_edges_from(zip(a.tolist(), b.tolist(), (big - D[a, b]).tolist()))
        m = nx.max_weight_matching(g, maxcardinality=True)
        if 2 * len(m) == n or kk >= n - 1:
            return np.array(sorted(m), dtype=np.int64).reshape(-1, 2)
        k *= 2


def pure_quads(polys: list, P: np.ndarray, edge_points=None, centers=None) -> tuple[np.ndarray, np.ndarray, dict]:
    """The pure-quad mesh of the closed, manifold polygon mesh ``polys`` (see the module docstring).

    Parameters
    ----------
    polys : list of (k, d) int arrays
        The faces, one array per width ``d`` (4 for quads, odd widths 3 and 5).
    P : (n, 3) float
    edge_points : (keys, positions), optional
        Positions of the points put on the edges, looked up by the sorted key
        ``min * n + max`` of each edge; default the edge's midpoint.
    centers : list of (k, 3) float, optional
        A centre point per face, one array per entry of ``polys`` (used where
        a quad is crossed twice or an odd face is split around a centre);
        default the polygon centroids.

    Returns
    -------
    X : (n', 3) float
        ``P``, then the edge points, then the centre points used (the point
        of a dissolved doublet is left on no face).
    QF : (q, 4) int
    info : dict
        ``odd_faces``, ``strips`` (chosen), ``strip_quads`` (quads they
        cross), ``edge_points``, ``doublets`` (merged, :func:`dissolve_doublets`).

    Examples
    --------
    Two triangles on either side of a square strip of three quads: the strip
    between them is cut (three quads become six) and each triangle, now a
    4-gon, is one quad:

    >>> P = np.array([[x, y, 0.0] for y in (0, 1) for x in range(4)] + [[-0.5, 0.5, 0], [3.5, 0.5, 0]])
    >>> quads = np.array([[0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6]])
    >>> X, QF, info = pure_quads([quads, np.array([[4, 8, 0], [3, 9, 7]])], P)
    >>> len(QF), info["strips"], info["strip_quads"]
    (8, 1, 3)
    """
    n = len(P)
    he = polygon_half_edges(polys, n)
    ends, length, strip, edge = trace_strips(he)
    odd = np.flatnonzero(he["face_width"] % 2 == 1)
    node = np.full(len(he["face_width"]), -1)
    node[odd] = np.arange(len(odd))
    fa, fb = node[he["face"][ends[:, 0]]], node[he["face"][ends[:, 1]]]
    chosen = min_tjoin(len(odd), fa, fb, length + 1.0)
    n_edges = int(he["edge"].max()) + 1 if len(he["edge"]) else 0
    marked = np.zeros(n_edges, bool)
    marked[edge[chosen[strip]]] = True
    # the new edge points: one per marked edge
    mid = np.full(n_edges, -1)
    me = np.flatnonzero(marked)
    mid[me] = n + np.arange(len(me))
    rep = np.zeros(n_edges, np.int64)
    rep[he["edge"]] = np.arange(len(he["edge"]))
    ea, eb = he["a"][rep[me]], he["b"][rep[me]]
    Xe = 0.5 * (P[ea] + P[eb])
    if edge_points is not None and len(me):
        Xe = lookup_edge_points(edge_points, ea, eb, n, Xe)
    if centers is None:
        centers = [P[p].mean(axis=1) if len(p) else np.zeros((0, 3)) for p in polys]
    X = [P, Xe]
    n_x = n + len(me)
    # the edges after the cut (for the diagonals' duplicate check): unmarked edges, and marked ones in two halves
    ne = len(me)
    keep = ~marked[he["edge"]]
    ka, kb = np.r_[he["a"][keep], ea, eb], np.r_[he["b"][keep], mid[me], mid[me]]
    edge_keys = np.unique(np.minimum(ka, kb) * (n + ne) + np.maximum(ka, kb))
    out = []
    off = 0
    for p, C in zip(polys, centers):
        d = p.shape[1]
        m_side = mid[he["edge"][he["start"][off:off + len(p)][:, None] + np.arange(d)]] if len(p) else np.zeros((0, d), int)
        off += len(p)
        if d == 4:
            quads, cen = split_quads(p, m_side, n_x)
        else:
            quads, cen = split_even_polygons(p, m_side, np.concatenate(X), C, n_x, edge_keys, n + ne)
        out.append(quads)
        X.append(C[cen])
        n_x += len(cen)
    QF = np.concatenate(out).astype(np.int64) if out else np.zeros((0, 4), np.int64)
    QF, doublets = dissolve_doublets(QF, n_x)
    info = {"odd_faces": len(odd), "strips": int(chosen.sum()), "strip_quads": int(length[chosen].sum()),
            "edge_points": len(me), "doublets": doublets}
    return np.concatenate(X), QF, info


def dissolve_doublets(QF: np.ndarray, n: int, rounds: int = 20) -> tuple[np.ndarray, int]:
    """Merge the two quads around every valence-2 vertex into one (repeated: a merge can make another).

    Around a doublet ``m`` the quads are ``(m, b, c, a)`` and ``(m, a, d, b)``;
    they become ``(a, d, b, c)`` and ``m`` is left on no face. Arises where
    a strip of no quads joins two odd faces that both become one quad.
    Returns the quads and the number of merges.

    Examples
    --------
    >>> QF = np.array([[4, 1, 2, 0], [4, 0, 3, 1]])  # two quads folded around vertex 4
    >>> dissolve_doublets(QF, 5)[0].tolist()
    [[0, 3, 1, 2]]
    """
    merged = 0
    for _ in range(rounds):
        a, b = QF.ravel(), np.roll(QF, -1, axis=1).ravel()
        und = np.unique(np.minimum(a, b) * n + np.maximum(a, b))
        deg = np.bincount(np.r_[und // n, und % n], minlength=n)
        hit = np.flatnonzero(deg[a] == 2)  # corners at a doublet
        if len(hit) == 0:
            break
        m = a[hit]
        order = np.argsort(m, kind="stable")
        hit, m = hit[order], m[order]
        pair = np.flatnonzero(np.r_[m[1:] == m[:-1], False])
        f1, f2 = hit[pair] // 4, hit[pair + 1] // 4
        k1, k2 = hit[pair] % 4, hit[pair + 1] % 4
        q1 = np.take_along_axis(QF[f1], (k1[:, None] + np.arange(4)) % 4, axis=1)  # (m, b, c, a)
        q2 = np.take_along_axis(QF[f2], (k2[:, None] + np.arange(4)) % 4, axis=1)  # (m, a, d, b)
        ok = (q1[:, 3] == q2[:, 1]) & (q1[:, 1] == q2[:, 3]) & (q1[:, 2] != q2[:, 2]) & (f1 != f2)
        # one merge per quad per round
        f1, f2, q1, q2 = f1[ok], f2[ok], q1[ok], q2[ok]
        k = np.arange(len(f1))
        first = np.full(len(QF), len(f1))
        np.minimum.at(first, np.r_[f1, f2], np.r_[k, k])
        ok = (first[f1] == k) & (first[f2] == k)
        if not ok.any():
            break
        QF = QF.copy()
        QF[f1[ok]] = np.stack([q1[ok, 3], q2[ok, 2], q1[ok, 1], q1[ok, 2]], 1)
        keep = np.ones(len(QF), bool)
        keep[f2[ok]] = False
        QF = QF[keep]
        merged += int(ok.sum())
    return QF, merged


def split_quads(p: np.ndarray, m: np.ndarray, n_x: int) -> tuple[np.ndarray, np.ndarray]:
    """Quads ``p`` with edge points ``m`` (-1: none) on sides 0/2, 1/3, both or none: 1, 2 or 4 quads each.

    Returns the quads and the faces whose centre point (numbered ``n_x``, ``n_x + 1`` ... in that order) they use.
    """
    has = m >= 0
    out = [p[~has.any(axis=1)]]
    for r in (0, 1):  # cut across sides r and r + 2
        sel = has[:, r] & has[:, r + 2] & ~has[:, 1 - r] & ~has[:, 3 - r]
        c = np.roll(p[sel], -r, axis=1)
        mm = np.roll(m[sel], -r, axis=1)
        out += [np.stack([c[:, 0], mm[:, 0], mm[:, 2], c[:, 3]], 1), np.stack([mm[:, 0], c[:, 1], c[:, 2], mm[:, 2]], 1)]
    four = np.flatnonzero(has.all(axis=1))
    x = n_x + np.arange(len(four))
    c, mm = p[four], m[four]
    out += [np.stack([c[:, k], mm[:, k], x, mm[:, (k - 1) % 4]], 1) for k in range(4)]
    return np.concatenate(out), four


def split_even_polygons(p, m, X, C, n_x, edge_keys, key_n):
    """Odd faces ``p`` (k, d) with edge points ``m`` on an odd number of sides each: their quads (module docstring).

    ``X`` holds the corner and edge point positions, ``C`` (k, 3) each face's
    centre point, ``edge_keys`` the sorted keys ``min * key_n + max`` of the
    mesh's edges (a diagonal must not be one of them). Returns the quads and
    the faces whose centre point they use (numbered ``n_x``, ``n_x + 1`` ...
    in that order).
    """
    k, d = p.shape
    has = m >= 0
    code = (has * (1 << np.arange(d))).sum(1)
    nx_ = len(X)
    out, cen_faces = [], []
    n_cen = 0
    for c in np.unique(code):
        f = np.flatnonzero(code == c)
        cols = []
        for s in range(d):
            cols.append(p[f, s])
            if c >> s & 1:
                cols.append(m[f, s])
        R = np.stack(cols, 1)  # the 2m-gon, in order
        w = R.shape[1]
        if w == 4:
            out.append(R)
            continue
        # candidates: around the centre (-1), joined to the even or the odd corners; a hexagon also by a diagonal
        built = [np.stack([np.stack([R[:, (2 * j + par + t) % w] for t in range(3)] + [np.full(len(f), -1)], 1)
                           for j in range(w // 2)], 1) for par in (0, 1)]
        if w == 6:
            built += [np.stack([R[:, [i, i + 1, i + 2, i + 3]], R[:, [i + 3, (i + 4) % 6, (i + 5) % 6, i]]], 1)
                      for i in range(3)]
        Y = np.concatenate([X, C[f]])
        score = []
        for j, q in enumerate(built):
            qq = np.where(q < 0, nx_ + np.arange(len(f))[:, None, None], q)
            cost = corner_cost(Y, qq.reshape(-1, 4)).reshape(len(f), -1).mean(axis=1)
            if j >= 2:  # a diagonal that is already an edge would be a duplicate
                a, b = q[:, 0, 0], q[:, 0, 3]
                key = np.minimum(a, b) * key_n + np.maximum(a, b)
                at = np.clip(np.searchsorted(edge_keys, key), 0, len(edge_keys) - 1)
                cost = np.where(edge_keys[at] == key, np.inf, cost)
            score.append(cost)
        best = np.argmin(np.stack(score, 1), axis=1)
        for j, q in enumerate(built):
            sel = best == j
            if not sel.any():
                continue
            q = q[sel]
            if j < 2:
                ids = n_x + n_cen + np.arange(len(q))
                q = np.where(q < 0, ids[:, None, None], q)
                cen_faces.append(f[sel])
                n_cen += len(q)
            out.append(q.reshape(-1, 4))
    cen = np.concatenate(cen_faces) if cen_faces else np.zeros(0, np.int64)
    return (np.concatenate(out) if out else np.zeros((0, 4), np.int64)), cen


def corner_cost(X: np.ndarray, Q: np.ndarray) -> np.ndarray:
    """Mean |corner angle - 90| in degrees of each quad ``Q`` over ``X``.

    Examples
    --------
    >>> X = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 1, 0]])
    >>> corner_cost(X, np.array([[0, 1, 2, 3], [0, 1, 4, 3]])).round(1).tolist()
    [0.0, 22.5]
    """
    return np.abs(corner_measures(X, Q)[0] - 90.0).mean(axis=1)
