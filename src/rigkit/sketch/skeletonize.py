"""Skeleton from the chordal axis: pruning, cylindrical Douglas-Peucker, contraction.

The chordal axis of a simple polygon is a tree (the dual graph of a polygon
triangulation is one). It is simplified in three steps, all measured against
the local radius ``R`` (half the chord length):

1. **prune**: leaf branches shorter than ``prune`` times the radius where they
   join the rest are removed (bumps of the outline), repeated until stable
   (breadth-first over the branches);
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

from rigkit.sketch.chordal_axis import ChordalAxis, distance_to_polygon, points_in_polygon


@dataclass(frozen=True)
class SkeletonParams:
    """Simplification thresholds, as multiples of the local radius."""

    prune: float = 1.5
    dp: float = 0.5
    contract: float = 1.0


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
    # 1. prune short leaf branches
    changed = True
    while changed and len(alive) > 2:
        changed = False
        chains = _chains(adj, alive)
        leafch = [c for c in chains if (len(adj[c[0]]) == 1) != (len(adj[c[-1]]) == 1)]
        cand = []
        for c in leafch:
            if len(adj[c[0]]) == 1:
                c = c[::-1]
            base = c[0]
            L = _length(X, c) + R[c[-1]]
            if L < params.prune * R[base]:
                cand.append((L, c))
        cand.sort(key=lambda t: t[0])
        removed_at = set()
        for L, c in cand:
            base = c[0]
            if base in removed_at or len(adj[base]) < 3:
                continue  # one branch per junction per round keeps the junction meaningful
            for v in c[1:]:
                for w in list(adj[v]):
                    adj[w].discard(v)
                adj[v].clear()
                alive.discard(v)
            removed_at.add(base)
            changed = True
    # 2. cylindrical Douglas-Peucker along chains
    alive_list = sorted(alive)
    if len(alive_list) == 1:
        return _single_bone(axis, alive_list[0])
    chains = _chains(adj, alive)
    nodes = set()
    bones = []
    for c in chains:
        keep = _dp(X, R, c, params.dp)
        kept = [c[k] for k in keep]
        nodes.update(kept)
        bones.extend(zip(kept[:-1], kept[1:]))
    # 3. contract short bones
    bones = [tuple(b) for b in bones]
    while True:
        deg = {}
        for a, b in bones:
            deg[a] = deg.get(a, 0) + 1
            deg[b] = deg.get(b, 0) + 1
        best = None
        for k, (a, b) in enumerate(bones):
            L = float(np.linalg.norm(X[a] - X[b]))
            r = max(R[a], R[b])
            if L < params.contract * r and len(bones) > 1:
                if best is None or L < best[0]:
                    best = (L, k)
        if best is None:
            break
        a, b = bones[best[1]]
        if deg[a] == 1 or deg[b] == 1:  # leaf bone: drop the leaf joint
            leaf, keepj = (a, b) if deg[a] == 1 else (b, a)
        else:  # internal: keep the higher-degree joint
            keepj, leaf = (a, b) if deg[a] >= deg[b] else (b, a)
        bones = [(keepj if u == leaf else u, keepj if v == leaf else v) for (u, v) in bones if {u, v} != {a, b}]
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
