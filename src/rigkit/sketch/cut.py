"""Cut a rigged part with a plane: split mesh, skeleton and weights; close each side with a patch.

The cutting plane contains the stroke's line and the view direction. Every
triangle crossing it is split (vertices closer than a tenth of the mean edge
length are first pushed off the plane, so no sliver appears); each side's
boundary loops lie in the plane and are closed by a constrained Delaunay
patch with interior points at the mesh's edge length ("good triangles").
The seam is smoothed with a few topological Laplacian steps. A bone
crossing the plane is split there (its piece on each side keeps its weight
column, its new end pulled a little inside); bones entirely on the other
side are removed and their weights handed to the nearest kept bone, so a
vertex that had no weight on removed bones keeps its row exactly; the
patch's weights are diffused from the loop (loop rows as hard constraints;
a local solve on the patch).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.geometry import mean_edge_length, winding_number
from rigkit.core.mesh import Mesh
from rigkit.core.skeleton import Skeleton
from rigkit.core.topology import edges, half_edges, is_closed_manifold
from rigkit.sketch.chordal_axis import orient_ccw, points_in_polygon
from rigkit.sketch.contour import signed_area
from rigkit.sketch.part import Canvas, Part, SketchParams
from rigkit.sketch.surface import grow_ring, smooth_vertices
from rigkit.sketch.weights import harmonic_fill


@dataclass(frozen=True)
class Plane:
    """A cutting plane: a point on it, its unit normal, and the stroke line's ends (world)."""

    origin: np.ndarray
    normal: np.ndarray
    a: np.ndarray  # stroke line ends (world)
    b: np.ndarray


def cutting_plane(stroke, canvas: Canvas, R) -> Plane:
    """The plane through the stroke's first and last points and the view direction."""
    P = np.asarray(stroke, dtype=np.float64)
    if len(P) < 2:
        raise InputError("a cut stroke needs at least two points", "cut stroke")
    X = canvas.to_world(P[[0, -1]], R)
    d = X[1] - X[0]
    if np.linalg.norm(d) < 1e-9:
        raise InputError("the cut stroke's ends coincide; draw a line across the part", "cut stroke")
    n = np.cross(d, R[:, 2])
    n /= np.linalg.norm(n)
    return Plane(origin=X[0], normal=n, a=X[0], b=X[1])


def _loops(F):
    """Boundary loops (lists of vertex ids, in half-edge order) of an open mesh."""
    he = half_edges(F)
    n = int(F.max()) + 1
    key = he[:, 0] * n + he[:, 1]
    rev = he[:, 1] * n + he[:, 0]
    bd = he[~np.isin(key, rev)]
    nxt = dict(zip(bd[:, 0].tolist(), bd[:, 1].tolist()))
    if len(nxt) != len(bd):
        raise InputError("the cut passes through a non-manifold spot; move the cut slightly", "cut stroke")
    loops, seen = [], set()
    for s in nxt:
        if s in seen:
            continue
        loop = [s]
        seen.add(s)
        c = nxt[s]
        while c != s:
            if c in seen or c not in nxt:
                raise InputError("the cut produced an open seam; move the cut slightly", "cut stroke")
            loop.append(c)
            seen.add(c)
            c = nxt[c]
        loops.append(loop)
    return loops


def _patch(V, F, loops, normal_out, h):
    """Close planar boundary loops with CDT patches; returns new V, F and the patch vertex mask."""
    import gpytoolbox as gpy

    e1 = np.cross(normal_out, [1.0, 0, 0])
    if np.linalg.norm(e1) < 0.1:
        e1 = np.cross(normal_out, [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(normal_out, e1)
    Vs, Fs = [V], [F]
    nv = len(V)
    polys = [np.stack([V[l] @ e1, V[l] @ e2], axis=1) for l in loops]
    for i, Pi in enumerate(polys):
        for j, Pj in enumerate(polys):
            if i != j and points_in_polygon(Pi[:1], Pj)[0]:
                raise InputError("the cut section has a hole (a ring-shaped section); cut elsewhere", "cut stroke")
    for loop, P2 in zip(loops, polys):
        k = len(loop)
        E = np.stack([np.arange(k), (np.arange(k) + 1) % k], axis=1)
        area = np.sqrt(3) / 4 * h * h
        try:
            U, T = gpy.triangulate_polygon(np.ascontiguousarray(P2), E, a=area, q=np.deg2rad(25), steiner=False)
        except Exception as exc:  # noqa: BLE001 - the CDT library raises generic errors
            raise InputError(f"the cut section could not be triangulated ({exc}); cut elsewhere", "cut stroke") from None
        U = np.asarray(U)
        T = np.asarray(T, dtype=np.int64)
        if len(U) < k or not np.allclose(U[:k], P2):
            raise InputError("the cut section could not be triangulated; cut elsewhere", "cut stroke")
        T = orient_ccw(U, T)
        if signed_area(P2) > 0:  # loop runs like the CCW faces: cap must run against it
            T = T[:, ::-1]
        ids = np.concatenate([np.asarray(loop), nv + np.arange(len(U) - k)])
        plane_c = V[loop].mean(axis=0)
        off = plane_c @ normal_out
        inner = U[k:]
        X = inner[:, :1] * e1 + inner[:, 1:2] * e2 + off * normal_out
        Vs.append(X)
        Fs.append(ids[T])
        nv += len(X)
    Vn = np.vstack(Vs)
    mask = np.zeros(len(Vn), bool)
    mask[len(V):] = True
    return Vn, np.vstack(Fs), mask


def cut_part(part: Part, plane: Plane, params: SketchParams):
    """Both pieces of ``part`` cut by ``plane`` (a tuple of two Parts), or None if the plane misses it.

    ``params.smoothing_factor`` is the number of smoothing iterations on the
    patch and the ring around it.
    """
    V0, F0 = part.mesh.V, part.mesh.F
    n = plane.normal
    s = (V0 - plane.origin) @ n
    if (s > 0).all() or (s < 0).all():
        return None
    E = edges(F0)
    h = mean_edge_length(V0, F0)
    # the crossing must lie within the stroke's extent (along its line)
    cross = E[(s[E[:, 0]] > 0) != (s[E[:, 1]] > 0)]
    mid = 0.5 * (V0[cross[:, 0]] + V0[cross[:, 1]])
    ab = plane.b - plane.a
    t = (mid - plane.a) @ ab / (ab @ ab)
    if not ((t >= 0) & (t <= 1)).any():
        return None
    tol = 0.1 * h
    V = V0.copy()
    near = np.abs(s) < tol
    push = np.where(s >= 0, tol, -tol) - s
    V[near] += push[near, None] * n
    s = np.where(near, np.where(s >= 0, tol, -tol), s)
    W0 = np.asarray(part.W)
    pos = s > 0
    cnt = pos[F0].sum(axis=1)
    split = (cnt == 1) | (cnt == 2)
    Fs = F0[split]
    # rotate so the lone vertex comes first
    lone_pos = cnt[split] == 1
    lone_k = np.where(lone_pos, np.argmax(pos[Fs], axis=1), np.argmin(pos[Fs], axis=1))
    r = np.arange(len(Fs))
    Fr = np.stack([Fs[r, lone_k], Fs[r, (lone_k + 1) % 3], Fs[r, (lone_k + 2) % 3]], axis=1)
    ekeys = np.concatenate([np.sort(Fr[:, [0, 1]], axis=1), np.sort(Fr[:, [0, 2]], axis=1)])
    uk, inv = np.unique(ekeys[:, 0] * len(V) + ekeys[:, 1], return_inverse=True)
    ea, eb = uk // len(V), uk % len(V)
    tt = s[ea] / (s[ea] - s[eb])
    Pn = V[ea] + tt[:, None] * (V[eb] - V[ea])
    Wn = W0[ea] + tt[:, None] * (W0[eb] - W0[ea])
    nv = len(V)
    pab = nv + inv[: len(Fr)]
    pac = nv + inv[len(Fr) :]
    a, b, c = Fr[:, 0], Fr[:, 1], Fr[:, 2]
    tri_lone = np.stack([a, pab, pac], axis=1)
    tri_pair = np.vstack([np.stack([pab, b, c], axis=1), np.stack([pab, c, pac], axis=1)])
    lone_is_pos = np.concatenate([lone_pos])
    pos_faces = [F0[cnt == 3], tri_lone[lone_is_pos], tri_pair[np.concatenate([~lone_is_pos, ~lone_is_pos])]]
    neg_faces = [F0[cnt == 0], tri_lone[~lone_is_pos], tri_pair[np.concatenate([lone_is_pos, lone_is_pos])]]
    Vall = np.vstack([V, Pn])
    Wall = np.vstack([W0, Wn])
    pieces = []
    for sign, faces in ((1.0, pos_faces), (-1.0, neg_faces)):
        Fside = np.vstack(faces)
        used = np.unique(Fside)
        remap = np.full(len(Vall), -1)
        remap[used] = np.arange(len(used))
        Vp, Fp, Wp = Vall[used], remap[Fside], Wall[used]
        loops = _loops(Fp)
        Vq, Fq, patch = _patch(Vp, Fp, loops, -sign * n, h)
        Wq = np.vstack([Wp, np.zeros((patch.sum(), Wp.shape[1]))])
        loopmask = np.zeros(len(Vq), bool)
        loopmask[np.concatenate(loops)] = True
        C, BE, cols, moved_from = _split_skeleton(part.skeleton, plane, sign, Vq, Fq, h)
        # weights: drop removed columns into the nearest kept bone, then fill the patch
        Wk = Wq[:, cols].copy()
        for old, new in moved_from.items():
            Wk[:, new] += Wq[:, old]
        Wk = harmonic_fill(Vq, Fq, Wk, patch)
        move = grow_ring(Fq, patch | loopmask) if params.smoothing_factor > 0 else patch
        Vq = smooth_vertices(Vq, Fq, move, params.smoothing_factor)
        if not is_closed_manifold(Fq):
            raise InputError("the cut did not give closed pieces; move the cut slightly", "cut stroke")
        mesh = Mesh(Vq, Fq, check_degenerate=False)
        skel = Skeleton(C, BE)
        pieces.append(Part(mesh=mesh, skeleton=skel, W=Wk, outline=None, view=part.view))
    return tuple(pieces)


def _split_skeleton(sk, plane, sign, V, F, h):
    """Bones of one side; returns C, BE, kept old columns, and {removed column: kept column index}."""
    C, BE = sk.C.copy(), sk.BE
    sj = sign * ((C - plane.origin) @ plane.normal)
    # joints on (or within half an edge of) the plane belong to both sides: move
    # each into this side, half way through the piece's local thickness
    on = np.abs(sj) <= 0.5 * h
    if on.any():
        sv = sign * ((V - plane.origin) @ plane.normal)
        Vp = V - np.outer(sv * sign, plane.normal)
        for k in np.flatnonzero(on):
            cp = C[k] - sj[k] * sign * plane.normal
            near = np.linalg.norm(Vp - cp, axis=1) < 2.0 * h
            if near.any():
                depth = 0.5 * float(sv[near].max())
                C[k] = cp + depth * sign * plane.normal
                sj[k] = depth
    inside = sj > 0
    keep_b = inside[BE].all(axis=1)
    cross_b = inside[BE].any(axis=1) & ~keep_b
    newC = [C[i] for i in range(len(C))]
    bones, cols = [], []
    for b in np.flatnonzero(keep_b | cross_b):
        i, j = BE[b]
        if cross_b[b]:
            if not inside[i]:
                i, j = j, i
            t = sj[i] / (sj[i] - sj[j])
            x = C[i] + t * (C[j] - C[i])
            L = np.linalg.norm(x - C[i])
            back = min(0.3 * L, 1.5 * h)
            x = x + (C[i] - x) / max(L, 1e-300) * back
            newC.append(x)
            j = len(newC) - 1
        bones.append((i, j))
        cols.append(int(b))
    if not bones:
        Q = V - V.mean(0)
        _, _, Vt = np.linalg.svd(Q, full_matrices=False)
        u = Vt[0]
        ext = np.ptp(Q @ u)
        cen = V.mean(0)
        for f in (0.3, 0.15, 0.05):
            ends = np.array([cen - f * ext * u, cen + f * ext * u])
            if (winding_number(V, F, ends) > 0.5).all():
                break
        else:
            raise InputError("a piece of the cut is too thin to hold a bone; cut elsewhere", "cut stroke")
        return ends, np.array([[0, 1]]), [0], {b: 0 for b in range(1, sk.n_bones)}
    used = sorted({k for e in bones for k in e})
    remap = {k: i for i, k in enumerate(used)}
    Cn = np.array([newC[k] for k in used])
    BEn = np.array([[remap[a], remap[b]] for a, b in bones], dtype=np.int64)
    # removed bones hand their weight to the nearest kept bone (by midpoint distance)
    mids_old = 0.5 * (C[BE[:, 0]] + C[BE[:, 1]])
    mids_new = 0.5 * (Cn[BEn[:, 0]] + Cn[BEn[:, 1]])
    moved = {}
    for b in range(len(BE)):
        if b in cols:
            continue
        moved[b] = int(np.argmin(np.linalg.norm(mids_new - mids_old[b], axis=1)))
    return Cn, BEn, cols, moved
