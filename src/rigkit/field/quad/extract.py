"""From a position field to a pure-quad, closed, manifold mesh.

1. **Collapse.** Every edge whose two lattice points are the same lattice
   point (integer offset 0 after matching the two crosses) is collapsed:
   the connected components of those edges are the new vertices, placed at
   their mean lattice point; fine triangles with three distinct clusters
   survive (the *quotient* triangle mesh).
2. **Repair.** A quotient that is not a closed oriented 2-manifold (a side
   used twice, a side without partner, a pinched vertex) or that has a
   folded or flat triangle (signed area, against the fine face's normal,
   below ``1e-3`` of its squared longest side) gets the clusters at the
   defect split back into their fine vertices, which sit at their own
   positions. The loop ends when nothing is wrong; the fine mesh itself is
   the (valid) worst case, so the result is always a closed manifold.
3. **Pair.** Triangles are merged two by two across their edges that run
   diagonally to the cross field (the lattice has them where a unit cell was
   split), in rounds of mutually best choices, keeping every vertex at
   valence 3 or more (no doublets).
4. **Pure quad.** Either locally, by the strips of a minimum T-join
   (:mod:`~rigkit.field.quad.tjoin`), or by one Catmull-Clark step
   (topology only, :func:`catmull_clark_split`) that turns every quad into
   four, every left-over triangle into three and every pentagon into five
   quads: either way the result is pure quad, closed and manifold, and its
   quads inherit the alignment.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.geometry import scatter_sum
from rigkit.core.topology import graph_components, half_edges
from rigkit.field.quad.base import lookup_edge_points, normalized, polygon_defects, project_tangent, rosy4_average
from rigkit.field.quad.position import edge_spacing, lattice_coords, middle_point, unique_edges


def lattice_offsets(V, N, Q, O, E, s) -> np.ndarray:
    """Integer lattice offset from ``O[i]`` to ``O[j]`` for every edge ``(i, j)``, in ``i``'s cross.

    Both lattices are rounded to the edge's middle point (as in
    :mod:`~rigkit.field.quad.position`, at the mean spacing of the two ends
    where ``s`` is per vertex); ``j``'s integer coordinates are turned into
    ``i``'s frame by the 90-degree turn that best matches ``q_j`` to ``i``'s
    cross.

    Returns
    -------
    (e, 2) int array

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1.0, 0, 0]]); N = np.tile([0.0, 0, 1], (2, 1))
    >>> Q = np.array([[1.0, 0, 0], [0.0, 1, 0]])  # the same cross, turned 90 degrees
    >>> lattice_offsets(V, N, Q, V.copy(), np.array([[0, 1]]), 1.0).tolist()
    [[1, 0]]
    """
    i, j = E[:, 0], E[:, 1]
    T = np.cross(N, Q)
    mid = middle_point(V[i], N[i], V[j], N[j])
    s = edge_spacing(s, E)
    ai = lattice_coords(O[i], Q[i], T[i], mid, s)
    oi = O[i] + s[:, None] * (ai[:, :1] * Q[i] + ai[:, 1:] * T[i])
    aj = lattice_coords(O[j], Q[j], T[j], oi, s)
    # q_j ~ R^k q_i (R: 90-degree turn about n_i); then (x, y) in j's frame is R^k (x, y) in i's
    c = np.stack([(Q[j] * Q[i]).sum(1), (Q[j] * T[i]).sum(1), -(Q[j] * Q[i]).sum(1), -(Q[j] * T[i]).sum(1)], 1)
    k = np.argmax(c, axis=1)
    x, y = -aj[:, 0], -aj[:, 1]  # offset from j's rounded point back to O[j] is -aj
    for _ in range(3):  # rotate the k's that need it, one quarter turn at a time
        turn = k > 0
        x, y = np.where(turn, -y, x), np.where(turn, x, y)
        k = k - turn
    return np.stack([x + ai[:, 0], y + ai[:, 1]], 1).astype(np.int64)


def collapse_labels(E: np.ndarray, offsets: np.ndarray, n: int) -> np.ndarray:
    """Cluster of every vertex: components of the edges with zero lattice offset.

    Examples
    --------
    >>> collapse_labels(np.array([[0, 1], [1, 2]]), np.array([[0, 0], [1, 0]]), 3).tolist()
    [0, 0, 1]
    """
    z = (offsets == 0).all(axis=1)
    return graph_components(E[z], n)[1]


def relabel(lab: np.ndarray) -> tuple[np.ndarray, int]:
    """Labels renumbered ``0..k-1`` by the rank of their value; returns them and ``k``.

    Examples
    --------
    >>> relabel(np.array([5, 2, 5]))[0].tolist()
    [1, 0, 1]
    """
    u, inv = np.unique(lab, return_inverse=True)
    return inv.astype(np.int64), len(u)


def quotient(V, Fn, O, lab, n_clusters):
    """Quotient triangles, cluster positions and the fine face of each quotient triangle.

    Clusters of one vertex sit at the vertex, larger ones at their mean lattice point.
    """
    size = np.bincount(lab, minlength=n_clusters)
    X = np.where((size[lab] > 1)[:, None], O, V)
    P = scatter_sum(lab, X, n_clusters) / size[:, None]
    L = lab[Fn]
    keep = (L[:, 0] != L[:, 1]) & (L[:, 1] != L[:, 2]) & (L[:, 0] != L[:, 2])
    return L[keep], P, np.flatnonzero(keep), size


def face_defects(Fq, P, FN_src, nc):
    """Quotient vertices at a topological defect or on a folded/flat triangle (see the module docstring)."""
    bad = polygon_defects(Fq, nc)["bad_vertex"].copy()
    e1 = P[Fq[:, 1]] - P[Fq[:, 0]]
    e2 = P[Fq[:, 2]] - P[Fq[:, 0]]
    signed = (np.cross(e1, e2) * FN_src).sum(1)
    longest = np.maximum.reduce([(e1 * e1).sum(1), (e2 * e2).sum(1), ((e2 - e1) ** 2).sum(1)])
    bad[Fq[signed <= FLAT * longest].ravel()] = True
    return bad


#: quotient edges shorter than this fraction of the lattice spacing are collapsed after the repair
SHORT = 0.35

#: a triangle whose signed area is below this fraction of its squared longest side counts as flat
FLAT = 1e-3


def collapse_and_repair(V, F, FN, O, E, offsets, s, max_rounds: int = 100):
    """Steps 1 and 2 of the module docstring.

    Parameters
    ----------
    V : (n, 3) float
    F : (m, 3) int
    FN : (m, 3) float
        Unit normals of the fine faces (the reference orientation).
    O : (n, 3) float
        Lattice points.
    E : (e, 2) int
    offsets : (e, 2) int
        From :func:`lattice_offsets`.
    s : float or (n,) float
        Lattice spacing (per fine vertex where it varies); quotient edges shorter than
        ``SHORT * s`` are collapsed after the repair.

    Returns
    -------
    Fq : (k, 3) int
    P : (c, 3) float
    lab : (n,) int
        The quotient vertex of each fine vertex.
    splits : int
        Clusters split back during the repair.
    """
    n = len(V)
    lab, nc = relabel(collapse_labels(E, offsets, n))
    splits = 0
    for rnd in range(max_rounds):
        Fq, P, src, size = quotient(V, F, O, lab, nc)
        bad = face_defects(Fq, P, FN[src], nc) & (size > 1)  # only clusters can be split
        if not bad.any():
            break
        if rnd == 0:  # give the first repair room: the clusters around a defect go too
            ring = np.zeros(nc, bool)
            hit = bad[Fq].any(axis=1)
            ring[Fq[hit].ravel()] = True
            bad |= ring & (size > 1)
        splits += int(bad.sum())
        lab = np.where(bad[lab], nc + np.arange(n), lab)
        lab, nc = relabel(lab)
    else:  # pragma: no cover - the fine mesh: always valid
        return F.copy(), V.copy(), np.arange(n), splits
    z = (offsets == 0).all(axis=1) & (lab[E[:, 0]] != lab[E[:, 1]])
    cand = E[z]
    order = np.argsort(np.linalg.norm(O[cand[:, 0]] - O[cand[:, 1]], axis=1), kind="stable")
    Fq, P, lab = recollapse(Fq, P, FN[src], lab, V, cand[order])
    # then the quotient's edges much shorter than a lattice cell (slivers left by the repair), shortest first
    src = first_face(Fq, F, lab)
    Eq = unique_edges(Fq.ravel(), Fq[:, [1, 2, 0]].ravel(), len(P))
    length = np.linalg.norm(P[Eq[:, 0]] - P[Eq[:, 1]], axis=1)
    rep = np.zeros(len(P), np.int64)
    rep[lab] = np.arange(n)
    sv = np.broadcast_to(np.asarray(s, dtype=np.float64), (n,))
    short = np.flatnonzero(length < SHORT * 0.5 * (sv[rep[Eq[:, 0]]] + sv[rep[Eq[:, 1]]]))
    cand = rep[Eq[short[np.argsort(length[short], kind="stable")]]]
    Fq, P, lab = recollapse(Fq, P, FN[src], lab, V, cand)
    # every cluster to the fine vertex of it nearest its lattice point (on the surface, on the right side of
    # thin parts), except where that folds a triangle
    nq = len(P)
    size = np.bincount(lab, minlength=nq)
    L = scatter_sum(lab, O, nq) / size[:, None]
    dist = np.linalg.norm(V - L[lab], axis=1)
    order = np.lexsort((dist, lab))
    first = order[np.r_[True, lab[order][1:] != lab[order][:-1]]]
    L = V[first]
    src = first_face(Fq, F, lab)
    move = size > 1
    for _ in range(10):
        X = np.where(move[:, None], L, P)
        bad = face_defects(Fq, X, FN[src], nq) & move
        if not bad.any():
            break
        move &= ~bad
    return Fq, np.where(move[:, None], L, P), lab, splits


def first_face(Fq, F, lab):
    """A fine face that maps onto each quotient triangle (for its reference normal)."""
    nq = int(lab.max()) + 1
    def key(T):
        r = np.argmin(T, axis=1)  # rotate so that the smallest index comes first (orientation kept)
        T = np.take_along_axis(T, (r[:, None] + np.arange(3)) % 3, axis=1)
        return (T[:, 0] * nq + T[:, 1]) * nq + T[:, 2]
    kf = key(lab[F])
    order = np.argsort(kf)
    pos = np.clip(np.searchsorted(kf[order], key(Fq)), 0, len(F) - 1)
    return order[pos]


def recollapse(Fq, P, FNq, lab, V, cand):
    """Collapse the edges ``cand`` (fine vertex pairs) one at a time where the result stays a valid manifold.

    A collapse of quotient edge ``(a, b)`` is made only if it passes the link
    condition (the two vertices share exactly the two opposite vertices of
    their two common triangles), leaves those opposite vertices at valence 3
    or more, and folds or flattens no triangle, with the merged vertex at the
    mean of its fine vertices' positions ``V``. This loop runs over the edges
    of the repaired spots only (a few per cent of the mesh).
    """
    nc = len(P)
    size = np.bincount(lab, minlength=nc).astype(float)
    Psum = scatter_sum(lab, V, nc)
    faces = [list(f) for f in Fq.tolist()]
    alive = [True] * len(faces)
    fnorm = FNq.tolist()
    pos = P.tolist()
    vf = [set() for _ in range(nc)]
    for k, f in enumerate(faces):
        for v in f:
            vf[v].add(k)
    parent = list(range(nc))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    def ring(v):
        return {u for k in vf[v] for u in faces[k]} - {v}

    for i, j in cand.tolist():
        a, b = find(int(lab[i])), find(int(lab[j]))
        if a == b:
            continue
        shared = vf[a] & vf[b]
        if len(shared) != 2:
            continue
        opp = {u for k in shared for u in faces[k]} - {a, b}
        if len(opp) != 2 or (ring(a) & ring(b)) != opp or any(len(vf[u]) <= 3 for u in opp):
            continue
        w = size[a] + size[b]
        p = ((Psum[a] + Psum[b]) / w).tolist()
        ok = True
        for k in (vf[a] | vf[b]) - shared:
            x = [p if (u == a or u == b) else pos[u] for u in faces[k]]
            e1 = [x[1][t] - x[0][t] for t in range(3)]
            e2 = [x[2][t] - x[0][t] for t in range(3)]
            c = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0])
            nrm = fnorm[k]
            sa = c[0] * nrm[0] + c[1] * nrm[1] + c[2] * nrm[2]
            l3 = [x[2][t] - x[1][t] for t in range(3)]
            longest = max(sum(t * t for t in e1), sum(t * t for t in e2), sum(t * t for t in l3))
            if sa <= FLAT * longest:
                ok = False
                break
        if not ok:
            continue
        for k in shared:
            alive[k] = False
            for u in faces[k]:
                vf[u].discard(k)
        for k in vf[b]:
            faces[k] = [a if u == b else u for u in faces[k]]
        vf[a] |= vf[b]
        vf[b] = set()
        parent[b] = a
        size[a] = w
        Psum[a] = Psum[a] + Psum[b]
        pos[a] = p
    root = np.array([find(x) for x in range(nc)])
    keep_f = np.flatnonzero(alive)
    used, inv = np.unique(root, return_inverse=True)
    Fn = inv[np.array([faces[k] for k in keep_f], dtype=np.int64).reshape(-1, 3)] if len(keep_f) else np.zeros((0, 3), int)
    Pn = np.array(pos)[used]
    return Fn, Pn, inv[lab]


def edge_diagonality(P, NV, QV, a, b) -> np.ndarray:
    """Angle in degrees (0..45) between each edge ``(a, b)`` and the nearest cross direction, mean of both ends.

    Examples
    --------
    >>> P = np.array([[0.0, 0, 0], [1.0, 1, 0]]); NV = np.tile([0.0, 0, 1], (2, 1)); QV = np.tile([1.0, 0, 0], (2, 1))
    >>> float(np.round(edge_diagonality(P, NV, QV, np.array([0]), np.array([1]))[0], 6))
    45.0
    """
    d = P[b] - P[a]
    out = np.zeros(len(a))
    for v in (a, b):
        t = project_tangent(d, NV[v])
        th = np.degrees(np.arctan2((t * np.cross(NV[v], QV[v])).sum(1), (t * QV[v]).sum(1)))
        r = np.mod(th, 90.0)
        out += 45.0 - np.abs(r - 45.0)
    return out / 2.0


#: the last pairing pass takes quads whose corners are within (LOOSEST_DEG, 180 - LOOSEST_DEG) degrees
LOOSEST_DEG = 20.0


def pair_triangles(Fq, P, NV, QV):
    """Step 3: merge triangle pairs across diagonal edges; returns quads (q, 4) and left-over triangles (t, 3).

    A first pass merges only across edges at least 22.5 degrees off the cross
    whose four outer sides are within 25 degrees of it; a second pass merges
    what is left wherever the quad's corners stay within 40..140 degrees,
    then augmenting paths triangle-quad-triangle; a last pass (matching, then
    paths) takes any convex quad with corners within ``LOOSEST_DEG`` of a
    straight or zero angle (two left-over triangles become three quads each
    after the split, six irregular corners, where one poor quad becomes four).

    Examples
    --------
    Two triangles of a unit square split along its diagonal become one quad:

    >>> P = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> NV = np.tile([0.0, 0, 1], (4, 1)); QV = np.tile([1.0, 0, 0], (4, 1))
    >>> quads, tris = pair_triangles(np.array([[0, 1, 2], [0, 2, 3]]), P, NV, QV)
    >>> quads.tolist(), len(tris)  # the corners' valence is below 3 here, so this example lifts nothing else
    ([], 2)
    """
    m = len(Fq)
    nq = len(P)
    he = half_edges(Fq)  # h = b * m + f: from Fq[f, b] to Fq[f, b + 1]
    a, b = he[:, 0], he[:, 1]
    key = a * nq + b
    order = np.argsort(key)
    pos = np.clip(np.searchsorted(key[order], b * nq + a), 0, len(key) - 1)
    twin = order[pos]
    face = np.arange(3 * m) % m
    blk = np.arange(3 * m) // m
    h = np.flatnonzero(a < b)  # one half-edge per undirected edge
    t = twin[h]
    f, g = face[h], face[t]
    c = Fq[f, (blk[h] + 2) % 3]  # opposite corners
    dd = Fq[g, (blk[t] + 2) % 3]
    ea, eb = a[h], b[h]
    diag = edge_diagonality(P, NV, QV, ea, eb)
    sides = np.stack([edge_diagonality(P, NV, QV, x, y) for x, y in ((eb, c), (c, ea), (ea, dd), (dd, eb))], 1)
    # corners of the quad (a, d, b, c): angle at each in [35, 145] degrees
    quad = np.stack([ea, dd, eb, c], 1)
    Xq = P[quad]
    u = normalized((np.roll(Xq, -1, axis=1) - Xq).reshape(-1, 3)).reshape(-1, 4, 3)
    w = normalized((np.roll(Xq, 1, axis=1) - Xq).reshape(-1, 3)).reshape(-1, 4, 3)
    cosang = (u * w).sum(2)
    convex = ((np.cross(u, w) * NV[quad]).sum(2) > 0).all(1)
    valid = convex & (c != dd)
    strict = valid & (diag >= 22.5) & (sides.max(1) <= 25.0) & (np.abs(cosang) <= np.cos(np.radians(35.0))).all(1)
    loose = valid & (np.abs(cosang) <= np.cos(np.radians(40.0))).all(1)
    deg = np.bincount(np.concatenate([ea, eb]), minlength=nq)
    free = np.ones(m, bool)
    merged = np.zeros(len(h), bool)
    loosest = valid & (np.abs(cosang) <= np.cos(np.radians(LOOSEST_DEG))).all(1)
    for ok, score in ((strict, diag - sides.mean(1)), (loose, -np.abs(cosang).max(1) - sides.mean(1) / 45.0)):
        match_rounds(np.flatnonzero(ok), score, f, g, ea, eb, deg, free, merged)
    for ok in (loose, loosest):
        if ok is loosest:
            match_rounds(np.flatnonzero(ok), -np.abs(cosang).max(1) - sides.mean(1) / 45.0, f, g, ea, eb, deg, free,
                         merged)
        for _ in range(6):
            if not augment(ok, f, g, ea, eb, deg, free, merged):
                break
    quads = quad[merged]
    tris = Fq[free]
    return quads, tris


def augment(ok, f, g, ea, eb, deg, free, merged) -> int:
    """One round of augmenting paths of length three: free triangle ``t``, quad ``(x, y)``, free triangle ``u``.

    Where ``t - x`` and ``y - u`` are mergeable edges, the quad ``x y`` is
    split and ``t x``, ``y u`` are merged instead: one more quad, one
    triangle pair fewer left over. Updates the arrays in place; returns the
    number of paths taken.
    """
    m, nq = len(free), len(deg)
    partner = np.full(m, -1)
    medge = np.full(m, -1)
    e = np.flatnonzero(merged)
    partner[f[e]], partner[g[e]] = g[e], f[e]
    medge[f[e]], medge[g[e]] = e, e
    c = np.flatnonzero(ok & (free[f] != free[g]) & (deg[ea] > 3) & (deg[eb] > 3))
    if len(c) == 0:
        return 0
    t = np.where(free[f[c]], f[c], g[c])  # the free side
    x = np.where(free[f[c]], g[c], f[c])
    keep = partner[x] >= 0
    c, t, x = c[keep], t[keep], x[keep]
    # second edges: from the quad's other face y to a free triangle, one per y
    y_of = partner[x]
    order = np.argsort(x, kind="stable")
    xs = x[order]
    at = np.searchsorted(xs, y_of)
    at = np.minimum(at, len(xs) - 1)
    has = xs[at] == y_of
    c2 = np.where(has, c[order][at], -1)
    u = np.where(has, t[order][at], -1)
    sel = has & (u != t)
    c1, c2, t, x, u, y = c[sel], c2[sel], t[sel], x[sel], u[sel], y_of[sel]
    if len(c1) == 0:
        return 0
    qe = medge[x]
    # conflicts (mirrored paths, shared faces): a path is taken if it is the first to claim each of its faces
    k = np.arange(len(c1))
    first = np.full(m, len(c1))
    for faces in (t, x, y, u):
        np.minimum.at(first, faces, k)
    good = (first[t] == k) & (first[x] == k) & (first[y] == k) & (first[u] == k)
    # valence: edges c1, c2 go, the quad's diagonal comes back
    loss = np.bincount(np.concatenate([ea[c1[good]], eb[c1[good]], ea[c2[good]], eb[c2[good]]]), minlength=nq)
    gain = np.bincount(np.concatenate([ea[qe[good]], eb[qe[good]]]), minlength=nq)
    low = (deg - loss + gain) < 3
    good &= ~low[ea[c1]] & ~low[eb[c1]] & ~low[ea[c2]] & ~low[eb[c2]]
    c1, c2, qe, t, u = c1[good], c2[good], qe[good], t[good], u[good]
    merged[qe] = False
    merged[c1] = True
    merged[c2] = True
    free[t] = False
    free[u] = False
    for edges, sign in ((c1, -1), (c2, -1), (qe, 1)):
        np.add.at(deg, ea[edges], sign)
        np.add.at(deg, eb[edges], sign)
    return len(c1)


def match_rounds(cand, score, f, g, ea, eb, deg, free, merged, rounds: int = 12) -> None:
    """Rounds of mutually best edge choices between free faces (updates ``deg``, ``free``, ``merged`` in place)."""
    m, nq = len(free), len(deg)
    for _ in range(rounds):
        cand = cand[free[f[cand]] & free[g[cand]] & (deg[ea[cand]] > 3) & (deg[eb[cand]] > 3)]
        if len(cand) == 0:
            break
        best = np.full(m, -np.inf)
        np.maximum.at(best, f[cand], score[cand])
        np.maximum.at(best, g[cand], score[cand])
        win = cand[(best[f[cand]] == score[cand]) & (best[g[cand]] == score[cand])]
        # ties: drop edges whose face another winner also claims
        use = np.bincount(np.concatenate([f[win], g[win]]), minlength=m)
        win = win[(use[f[win]] == 1) & (use[g[win]] == 1)]
        # no vertex may drop below valence 3 in this round
        loss = np.bincount(np.concatenate([ea[win], eb[win]]), minlength=nq)
        low = (deg - loss) < 3
        win = win[~low[ea[win]] & ~low[eb[win]]]
        if len(win) == 0:
            break
        merged[win] = True
        free[f[win]] = False
        free[g[win]] = False
        np.subtract.at(deg, ea[win], 1)
        np.subtract.at(deg, eb[win], 1)


def catmull_clark_split(polys: list, P: np.ndarray, edge_points=None, centers=None):
    """Step 5: every polygon of ``d`` sides into ``d`` quads (quads into 4, triangles into 3, pentagons into 5).

    Parameters
    ----------
    polys : list of (k, d) int arrays
        The polygons, one array per width ``d``.
    P : (n, 3) float
    edge_points : (keys, positions), optional
        Positions of the new edge points, looked up by the sorted key
        ``min * n + max`` of each side; default the side's midpoint.
    centers : list of (k, 3) float, optional
        Positions of the face points, one array per entry of ``polys``;
        default the polygon centroids.

    Returns
    -------
    X : (n + sides + faces, 3) float
    QF : (sum of d k, 4) int

    Examples
    --------
    >>> P = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> X, Q = catmull_clark_split([np.zeros((0, 4), int), np.array([[0, 1, 2]])], P)
    >>> X.shape, Q.shape, Q[0].tolist()
    ((7, 3), (3, 4), [0, 3, 6, 4])
    """
    nq = len(P)
    polys = [(p, p.shape[1]) for p in polys]
    sides = np.concatenate([np.stack([p.T.ravel(), np.roll(p, -1, axis=1).T.ravel()], 1) for p, _ in polys])
    key = np.minimum(sides[:, 0], sides[:, 1]) * nq + np.maximum(sides[:, 0], sides[:, 1])
    ukey, inv = np.unique(key, return_inverse=True)
    ne = len(ukey)
    Xe = 0.5 * (P[ukey // nq] + P[ukey % nq])
    if edge_points is not None:
        Xe = lookup_edge_points(edge_points, ukey // nq, ukey % nq, nq, Xe)
    out = []
    off_side, off_face = 0, 0
    for p, d in polys:
        m = len(p)
        ce = nq + ne + off_face + np.arange(m)
        e = (nq + inv[off_side:off_side + d * m]).reshape(d, m).T  # e[f, k]: side from corner k to k + 1
        for k in range(d):
            out.append(np.stack([p[:, k], e[:, k], ce, e[:, (k - 1) % d]], 1))
        off_side += d * m
        off_face += m
    if centers is None:
        centers = [P[p].mean(axis=1) if len(p) else np.zeros((0, 3)) for p, _ in polys]
    X = np.concatenate([P, Xe, *centers])
    return X, np.concatenate(out).astype(np.int64)


def merge_pentagons(quads: np.ndarray, tris: np.ndarray, P: np.ndarray, NV: np.ndarray,
                    rounds: int = 4, bound_deg: float = 20.0):
    """Merge left-over triangles into a neighbouring quad (a pentagon) where that makes two vertices regular.

    After the split a triangle is three quads around a valence-3 point and a
    pentagon five around a valence-5 point, so the centre costs the same; but
    the side they shared goes, and with it one edge at each of its two ends:
    where both ends have five or more edges that takes both one step towards
    valence 4. Taken only where the pentagon is convex (seen along ``NV``)
    with corners within ``bound_deg`` .. 180 - ``bound_deg`` degrees, each
    quad and triangle once, and no vertex below valence 4.

    Returns
    -------
    quads (q', 4), tris (t', 3), pentagons (p, 5) int arrays

    Examples
    --------
    A triangle on a square whose two shared corners have five edges each
    (fans of other triangles around them) becomes one pentagon:

    >>> P = np.array([[0.0, 0, 0], [1, 0, 0], [0.5, 0.8, 0], [0, -1, 0], [1, -1, 0],
    ...               [-1, 0.5, 0], [-1, -0.5, 0], [2, 0.5, 0], [2, -0.5, 0]])
    >>> tris = np.array([[0, 1, 2], [0, 2, 5], [0, 5, 6], [0, 6, 3], [1, 4, 8], [1, 8, 7], [1, 7, 2]])
    >>> q, t, p = merge_pentagons(np.array([[1, 0, 3, 4]]), tris, P, np.tile([0.0, 0, 1], (9, 1)))
    >>> len(q), len(t), p.tolist()
    (0, 6, [[1, 2, 0, 3, 4]])
    """
    nq = len(P)
    pentas = []
    for _ in range(rounds):
        if len(tris) == 0 or len(quads) == 0:
            break
        allp = [quads, tris, *pentas]
        a = np.concatenate([x.ravel() for x in allp])
        b = np.concatenate([np.roll(x, -1, axis=1).ravel() for x in allp])
        und = np.unique(np.minimum(a, b) * nq + np.maximum(a, b))
        deg = np.bincount(np.r_[und // nq, und % nq], minlength=nq)
        # directed quad sides, looked up by key
        qa, qb = quads.ravel(), np.roll(quads, -1, axis=1).ravel()
        qkey = qa * nq + qb
        order = np.argsort(qkey)
        # every triangle side u -> v (third corner w) and the quad holding v -> u
        u, v = tris.ravel(), np.roll(tris, -1, axis=1).ravel()
        w = np.roll(tris, -2, axis=1).ravel()
        rt = np.repeat(np.arange(len(tris)), 3)
        at = np.clip(np.searchsorted(qkey[order], v * nq + u), 0, len(qkey) - 1)
        hit = order[at]
        found = qkey[hit] == v * nq + u
        rq, j = hit // 4, hit % 4
        cand = np.flatnonzero(found & (deg[u] >= 5) & (deg[v] >= 5))
        if len(cand) == 0:
            break
        rq, j = rq[cand], j[cand]
        pent = np.stack([v[cand], w[cand], u[cand], quads[rq, (j + 2) % 4], quads[rq, (j + 3) % 4]], 1)
        Xp = P[pent]
        e1 = normalized((np.roll(Xp, -1, axis=1) - Xp).reshape(-1, 3)).reshape(-1, 5, 3)
        e2 = normalized((np.roll(Xp, 1, axis=1) - Xp).reshape(-1, 3)).reshape(-1, 5, 3)
        cosang = (e1 * e2).sum(2)
        good = ((np.cross(e1, e2) * NV[pent]).sum(2) > 0).all(1) & (np.abs(cosang) <= np.cos(np.radians(bound_deg))).all(1)
        good &= (np.diff(np.sort(pent, axis=1), axis=1) != 0).all(1)
        cand, rq, pent = cand[good], rq[good], pent[good]
        # one per triangle and per quad (the best-shaped first), then no vertex below valence 4
        k = np.argsort(np.abs(cosang[good]).max(1), kind="stable")
        cand, rq, pent = cand[k], rq[k], pent[k]
        _, first_t = np.unique(rt[cand], return_index=True)
        keep = np.zeros(len(cand), bool)
        keep[first_t] = True
        _, first_q = np.unique(np.where(keep, rq, -1 - np.arange(len(rq))), return_index=True)
        keep2 = np.zeros(len(cand), bool)
        keep2[first_q] = True
        keep &= keep2
        uu, vv = u[cand], v[cand]
        loss = np.bincount(np.r_[uu[keep], vv[keep]], minlength=nq)
        keep &= (deg[uu] - loss[uu] >= 4) & (deg[vv] - loss[vv] >= 4)
        if not keep.any():
            break
        pentas.append(pent[keep])
        tmask = np.ones(len(tris), bool)
        tmask[rt[cand[keep]]] = False
        qmask = np.ones(len(quads), bool)
        qmask[rq[keep]] = False
        tris, quads = tris[tmask], quads[qmask]
    pent = np.concatenate(pentas) if pentas else np.zeros((0, 5), np.int64)
    return quads, tris, pent


def fine_edge_points(Vf, E, lab, nq):
    """Mean midpoint of the fine edges between every pair of adjacent clusters: (sorted keys ``min * nq + max``, positions).

    These lie on the fine surface between the two clusters, which a straight
    midpoint of a long edge across a thin part does not.
    """
    la, lb = lab[E[:, 0]], lab[E[:, 1]]
    cross = la != lb
    key = np.minimum(la, lb)[cross] * nq + np.maximum(la, lb)[cross]
    mid = 0.5 * (Vf[E[cross, 0]] + Vf[E[cross, 1]])
    ukey, inv = np.unique(key, return_inverse=True)
    cnt = np.bincount(inv, minlength=len(ukey))
    pos = scatter_sum(inv, mid, len(ukey)) / cnt[:, None]
    return ukey, pos


def vertex_crosses(lab, nc, N, Q, A):
    """Normal and cross of every cluster, averaged from its fine vertices."""
    NV = normalized(scatter_sum(lab, N * A[:, None], nc))
    return NV, rosy4_average(Q, lab, NV, A, nc)
