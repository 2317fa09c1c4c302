"""Skeleton from the chordal axis: pruning, cylindrical Douglas-Peucker, contraction.

The chordal axis of a simple polygon is a tree (the dual graph of a polygon
triangulation is one). It is simplified in three steps, all measured against
the local radius ``R`` (half the chord length):

1. **prune**: a leaf branch is removed when the inscribed circle at its tip
   lies inside the circle of another axis node (grown by ``prune``): it adds
   no protrusion (bumps of the outline, and the spurious branches of round
   ends), or when it is a spur (its length plus its tip radius is below
   ``spur`` times the radius where it starts: square corners); repeated,
   leaves first, until stable;
2. **cylindrical Douglas-Peucker**: along each branch, interior nodes are
   dropped while the branch stays within ``dp`` times the local radius of the
   straight bone replacing it;
3. **contract**: bones shorter than ``contract`` times the local radius are
   collapsed into their higher-degree end (a leaf bone is dropped instead).

The result is one tree whose joints are axis nodes (inside the outline).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rigkit.core.params import Params
from rigkit.sketch.chordal_axis import ChordalAxis, distance_to_polygon, points_in_polygon
from rigkit.sketch.part import check_skeleton_thresholds


@dataclass(frozen=True)
class SkeletonParams(Params):
    """Simplification thresholds, as multiples of the local radius (``prune``, ``dp`` > 0; ``spur``, ``contract`` >= 0)."""

    prune: float = 1.1
    spur: float = 2.0
    dp: float = 0.5
    contract: float = 1.0

    def validate(self) -> None:
        check_skeleton_thresholds(self.prune, self.spur, self.dp, self.contract)


def _adjacency(n, E):
    adj = [set() for _ in range(n)]
    for a, b in E:
        adj[a].add(b)
        adj[b].add(a)
    return adj


def _chains(adj, alive):
    """Maximal paths between nodes of degree != 2 (lists of node indices)."""
    deg = {i: len(adj[i]) for i in alive}
    ends = [i for i in alive if deg[i] != 2]
    chains = []
    seen_edges = set()
    for s in ends:
        for nb in adj[s]:
            if (s, nb) in seen_edges:
                continue
            path = [s, nb]
            seen_edges.add((s, nb))
            seen_edges.add((nb, s))
            prev, cur = s, nb
            while deg[cur] == 2:
                nxt = next(iter(adj[cur] - {prev}))
                seen_edges.add((cur, nxt))
                seen_edges.add((nxt, cur))
                prev, cur = cur, nxt
                path.append(cur)
            chains.append(path)
    return chains


def _length(X, path):
    return float(np.sum(np.linalg.norm(np.diff(X[path], axis=0), axis=1)))


def _dp(X, R, path, factor):
    """Cylindrical Douglas-Peucker: indices into ``path`` to keep."""
    keep = {0, len(path) - 1}
    stack = [(0, len(path) - 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2:
            continue
        a, b = X[path[i]], X[path[j]]
        pts = X[path[i + 1 : j]]
        ab = b - a
        L2 = float(ab @ ab)
        t = np.clip((pts - a) @ ab / L2, 0, 1) if L2 > 0 else np.zeros(len(pts))
        dist = np.linalg.norm(pts - (a + t[:, None] * ab), axis=1)
        rloc = R[path[i + 1 : j]]
        excess = dist / np.maximum(factor * rloc, 1e-12)
        k = int(np.argmax(excess))
        if excess[k] > 1.0:
            m = i + 1 + k
            keep.add(m)
            stack.append((i, m))
            stack.append((m, j))
    return sorted(keep)


def skeleton_from_axis(axis: ChordalAxis, params: SkeletonParams = SkeletonParams()):
    """Joints (k, 2) and bones (b, 2) of the simplified chordal axis.

    Bones are oriented away from the root joint, the centre of the tree
    (the joint minimising the longest path to a leaf). Always returns at
    least one bone.
    """
    X = axis.X
    # local radius: distance to the outline (for junctions more faithful than half chords)
    R = np.maximum(distance_to_polygon(X, axis.P), 1e-9)
    n = len(X)
    adj = _adjacency(n, axis.E.tolist())
    alive = set(range(n))
    # 1. prune leaf branches whose tip circle lies inside another node's circle
    changed = True
    while changed and len(alive) > 2:
        changed = False
        chains = _chains(adj, alive)
        leafch = []
        for c in chains:
            la, lb = len(adj[c[0]]) == 1, len(adj[c[-1]]) == 1
            if la != lb:
                leafch.append(c[::-1] if la else c)
        if not leafch:
            break
        idx = np.fromiter(alive, dtype=np.int64)
        cand = []
        for c in leafch:
            tip = c[-1]
            inchain = np.isin(idx, c[1:])
            others = idx[~inchain]
            if len(others) == 0:
                continue
            cover = np.linalg.norm(X[others] - X[tip], axis=1) + R[tip] - params.prune * R[others]
            spur = _length(X, c) + R[tip] < params.spur * R[c[0]]
            if cover.min() < 0 or spur:
                cand.append((_length(X, c), c))
        cand.sort(key=lambda t: t[0])
        pruned_at: dict = {}
        for L, c in cand:
            base = c[0]
            k = pruned_at.get(base, 0)
            if len(adj[base]) - 1 < 1 or len(adj[base]) < 2:
                continue  # the base keeps at least one other branch
            for v in c[1:]:
                for w in list(adj[v]):
                    adj[w].discard(v)
                adj[v].clear()
                alive.discard(v)
            pruned_at[base] = k + 1
            changed = True
    # 2. cylindrical Douglas-Peucker along chains
    alive_list = sorted(alive)
    if len(alive_list) == 1:
        return _single_bone(axis, alive_list[0])
    chains = _chains(adj, alive)
    bones = []
    brad = {}  # bone -> largest radius along the piece of axis it replaces
    for c in chains:
        keep = _dp(X, R, c, params.dp)
        for k0, k1 in zip(keep[:-1], keep[1:]):
            e = (c[k0], c[k1])
            bones.append(e)
            brad[frozenset(e)] = float(R[c[k0 : k1 + 1]].max())
    # 3. contract short bones
    bones = [tuple(b) for b in bones]
    blocked = set()
    while True:
        deg = {}
        for a, b in bones:
            deg[a] = deg.get(a, 0) + 1
            deg[b] = deg.get(b, 0) + 1
        best = None
        for k, (a, b) in enumerate(bones):
            L = float(np.linalg.norm(X[a] - X[b]))
            r = brad.get(frozenset((a, b)), max(R[a], R[b]))
            if L < params.contract * r and len(bones) > 1 and frozenset((a, b)) not in blocked:
                if best is None or L < best[0]:
                    best = (L, k)
        if best is None:
            break
        a, b = bones[best[1]]
        if deg[a] == 1 or deg[b] == 1:  # leaf bone: drop the leaf joint
            leaf, keepj = (a, b) if deg[a] == 1 else (b, a)
        else:  # internal: keep the higher-degree joint
            keepj, leaf = (a, b) if deg[a] >= deg[b] else (b, a)
        rr = brad.get(frozenset((a, b)), 0.0)
        nb = []
        for u, v in bones:
            if {u, v} == {a, b}:
                continue
            e = (keepj if u == leaf else u, keepj if v == leaf else v)
            brad[frozenset(e)] = max(brad.get(frozenset((u, v)), 0.0), rr if leaf in (u, v) else 0.0)
            nb.append(e)
        changed_bones = [e for e in nb if keepj in e]
        if changed_bones and not _inside(X, np.array(changed_bones), axis.P):
            blocked.add(frozenset((a, b)))  # contracting would push a bone out of the outline
            continue
        bones = nb
    used = sorted({j for e in bones for j in e})
    remap = {j: i for i, j in enumerate(used)}
    C = X[used]
    BE = np.array([[remap[a], remap[b]] for a, b in bones], dtype=np.int64)
    # joints must lie inside the outline (they do for axis nodes; safety net)
    inside = points_in_polygon(C, axis.P)
    if not inside.all():
        C = C.copy()
        C[~inside] = X[used][~inside]
    return C, orient_from_centre(C, BE)


def _inside(X, E, P, samples: int = 8) -> bool:
    t = np.linspace(0.0, 1.0, samples)[None, :, None]
    pts = X[E[:, 0]][:, None] + t * (X[E[:, 1]] - X[E[:, 0]])[:, None]
    return bool(points_in_polygon(pts.reshape(-1, 2), P).all())


def _single_bone(axis: ChordalAxis, node: int):
    """One bone through an axis node along the outline's principal direction."""
    P = axis.P
    c = axis.X[node]
    Q = P - P.mean(0)
    _, _, Vt = np.linalg.svd(Q, full_matrices=False)
    u = Vt[0]
    proj = Q @ u
    half = 0.35 * (proj.max() - proj.min())
    for scale in (1.0, 0.6, 0.3, 0.1):
        ends = np.array([c - scale * half * u, c + scale * half * u])
        if points_in_polygon(ends, P).all():
            break
    return ends, np.array([[0, 1]], dtype=np.int64)


def orient_from_centre(C, BE):
    """Orient bones away from the tree's centre joint (breadth-first)."""
    k = len(C)
    adj = _adjacency(k, BE.tolist())
    leaves = [i for i in range(k) if len(adj[i]) <= 1]
    # centre: repeatedly strip leaves
    deg = [len(a) for a in adj]
    remaining = k
    layer = leaves
    removed = [False] * k
    while remaining > 2:
        nxt = []
        for v in layer:
            removed[v] = True
            remaining -= 1
            for w in adj[v]:
                if not removed[w]:
                    deg[w] -= 1
                    if deg[w] == 1:
                        nxt.append(w)
        if not nxt:
            break
        layer = nxt
    centre = [i for i in range(k) if not removed[i]]
    root = max(centre, key=lambda i: len(adj[i])) if centre else 0
    order = [root]
    seen = {root}
    out = []
    q = 0
    while q < len(order):
        a = order[q]
        q += 1
        for b in sorted(adj[a]):
            if b not in seen:
                seen.add(b)
                order.append(b)
                out.append((a, b))
    return np.array(out, dtype=np.int64).reshape(-1, 2)
