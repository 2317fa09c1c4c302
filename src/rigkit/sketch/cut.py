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
from rigkit.core.topology import graph_components, half_edges, is_closed_manifold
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


def _crossing_loops(V, F, s, plane: Plane):
    """The loops where the plane crosses the surface, and which of them the stroke's extent reaches.

    Returns ``(faces, label, selected)``: the indices of the crossing faces,
    the loop of each (crossing faces joined through the crossing edges they
    share; on a closed surface each such strip is one closed loop of the
    level set) and the loops with a crossing point within the stroke, i.e.
    whose projection on the stroke's line falls between its ends.
    """
    pos = s >= 0
    cnt = pos[F].sum(axis=1)
    faces = np.flatnonzero((cnt == 1) | (cnt == 2))
    if len(faces) == 0:
        return faces, np.zeros(0, np.int64), np.zeros(0, np.int64)
    Fc = F[faces]
    a = Fc.reshape(-1)
    b = Fc[:, [1, 2, 0]].reshape(-1)
    crossing = pos[a] != pos[b]
    lo, hi = np.minimum(a, b)[crossing], np.maximum(a, b)[crossing]
    owner = np.repeat(np.arange(len(faces)), 3)[crossing]
    uk, inv = np.unique(lo * len(V) + hi, return_inverse=True)
    nf = len(faces)
    _, lab = graph_components(np.stack([owner, nf + inv], axis=1), nf + len(uk))
    label = np.unique(lab[:nf], return_inverse=True)[1]
    ea, eb = uk // len(V), uk % len(V)
    t = s[ea] / (s[ea] - s[eb])
    X = V[ea] + t[:, None] * (V[eb] - V[ea])
    ab = plane.b - plane.a
    u = (X - plane.a) @ ab / (ab @ ab)
    edge_loop = np.zeros(len(uk), np.int64)
    edge_loop[inv] = label[owner]
    selected = np.unique(edge_loop[(u >= 0) & (u <= 1)])
    return faces, label, selected


def rest_plane(part: Part, plane: Plane, V_posed, R, T):
    """A plane drawn over the posed part, in the rest space of the bone dominating where the stroke crosses.

    ``V_posed`` are the part's posed vertices and ``R, T`` its bone
    transforms (:func:`rigkit.skinning.deform.forward_kinematics`). The
    crossing loops the stroke reaches are found on the posed surface; the bone
    with the most weight on their triangles maps the plane back (its inverse
    transform). Returns None when the stroke misses the posed part.
    """
    s = (V_posed - plane.origin) @ plane.normal
    faces, label, selected = _crossing_loops(V_posed, part.mesh.F, s, plane)
    if len(selected) == 0:
        return None
    vs = np.unique(part.mesh.F[faces[np.isin(label, selected)]])
    b = int(np.argmax(np.asarray(part.W)[vs].sum(axis=0)))
    Rt = R[b].T
    return Plane(origin=Rt @ (plane.origin - T[b]), normal=Rt @ plane.normal, a=Rt @ (plane.a - T[b]),
                 b=Rt @ (plane.b - T[b]))


def cut_part(part: Part, plane: Plane, params: SketchParams):
    """The pieces of ``part`` cut where the stroke crosses it, or None if the stroke misses it.

    Only the loops of the plane-surface intersection that the stroke's extent
    reaches are cut (a stroke across one leg leaves another leg that the
    infinite plane would also cross untouched); the surface falls apart into
    one piece more than there are such loops. Every vertex of a piece away
    from the cut (not on a split triangle, the patch or the ring around it)
    keeps its position exactly, and its weights too unless it had weight on
    a removed bone. ``params.smoothing_factor`` is the number of smoothing
    iterations on the patch and the ring around it.

    Returns
    -------
    (pieces, sources) or None
        ``pieces``: Parts, those on the side of the plane's normal first;
        ``sources[k]``: for each bone of piece ``k``, the bone of ``part`` it
        continues (``-1`` for a new bone).
    """
    V0, F0 = part.mesh.V, part.mesh.F
    n = plane.normal
    s = (V0 - plane.origin) @ n
    faces, label, selected = _crossing_loops(V0, F0, s, plane)
    if len(selected) == 0:
        return None
    h = mean_edge_length(V0, F0)
    sel = np.zeros(len(F0), bool)
    sel[faces[np.isin(label, selected)]] = True
    tol = 0.1 * h
    V = V0.copy()
    touched = np.zeros(len(V0), bool)
    touched[F0[sel].ravel()] = True
    near = touched & (np.abs(s) < tol)
    s = np.where(near, np.where(s >= 0, tol, -tol), s)  # the same side as before, off the plane
    V[near] += (s[near] - ((V0[near] - plane.origin) @ n))[:, None] * n
    W0 = np.asarray(part.W)
    pos = s > 0
    cnt = pos[F0].sum(axis=1)
    Fs = F0[sel]
    lone_pos = cnt[sel] == 1
    # rotate so the lone vertex comes first
    lone_k = np.where(lone_pos, np.argmax(pos[Fs], axis=1), np.argmin(pos[Fs], axis=1))
    r = np.arange(len(Fs))
    Fr = np.stack([Fs[r, lone_k], Fs[r, (lone_k + 1) % 3], Fs[r, (lone_k + 2) % 3]], axis=1)
    ekeys = np.concatenate([np.sort(Fr[:, [0, 1]], axis=1), np.sort(Fr[:, [0, 2]], axis=1)])
    uk, inv = np.unique(ekeys[:, 0] * len(V) + ekeys[:, 1], return_inverse=True)
    ea, eb = uk // len(V), uk % len(V)
    tt = s[ea] / (s[ea] - s[eb])
    Pn = V[ea] + tt[:, None] * (V[eb] - V[ea])
    Wn = W0[ea] + tt[:, None] * (W0[eb] - W0[ea])
    nv, nu = len(V), len(uk)
    # each cut point has one copy per side, so the two sides of a cut loop come apart
    lone_copy = np.where(lone_pos, 0, nu)[:, None] + nv  # the copy on the lone vertex's side
    pair_copy = np.where(lone_pos, nu, 0)[:, None] + nv
    pab, pac = inv[: len(Fr)][:, None], inv[len(Fr):][:, None]
    a, b, c = Fr[:, :1], Fr[:, 1:2], Fr[:, 2:3]
    tri_lone = np.hstack([a, lone_copy + pab, lone_copy + pac])
    tri_pair = np.vstack([np.hstack([pair_copy + pab, b, c]), np.hstack([pair_copy + pab, c, pair_copy + pac])])
    Fall = np.vstack([F0[~sel], tri_lone, tri_pair])
    Vall = np.vstack([V, Pn, Pn])
    Wall = np.vstack([W0, Wn, Wn])
    _, comp = graph_components(np.vstack([Fall[:, [0, 1]], Fall[:, [1, 2]]]), len(Vall))
    fcomp = comp[Fall[:, 0]]
    # the pieces: those bordering their cuts from the normal's side first, then by their first vertex
    ids = np.unique(fcomp)
    has_neg = np.bincount(fcomp, weights=(Fall >= nv + nu).any(axis=1), minlength=len(comp)) > 0
    first_vertex = np.unique(comp, return_index=True)[1]  # components are numbered by their first vertex
    order = sorted(ids.tolist(), key=lambda k: (bool(has_neg[k]), int(first_vertex[k])))
    e1 = (plane.b - plane.a) / np.linalg.norm(plane.b - plane.a)
    e2 = np.cross(n, e1)
    pieces, sources = [], []
    for k in order:
        Fside = Fall[fcomp == k]
        used = np.unique(Fside)
        remap = np.full(len(Vall), -1)
        remap[used] = np.arange(len(used))
        Vq, Fq, Wp = Vall[used], remap[Fside], Wall[used]
        patch = np.zeros(len(Vq), bool)
        loopmask = np.zeros(len(Vq), bool)
        sections = []  # (side sign, loop polygon in plane coordinates)
        all_loops = _loops(Fq)
        for sign in (1.0, -1.0):
            copy_lo = nv if sign > 0 else nv + nu
            loops = [lp for lp in all_loops if copy_lo <= used[lp[0]] < copy_lo + nu]
            if not loops:
                continue
            for lp in loops:
                loopmask[lp] = True
                sections.append((sign, np.stack([Vq[lp] @ e1, Vq[lp] @ e2], axis=1)))
            nq = len(Vq)
            Vq, Fq, _ = _patch(Vq, Fq, loops, -sign * n, h)
            patch = np.concatenate([patch, np.ones(len(Vq) - nq, bool)])
            loopmask = np.concatenate([loopmask, np.zeros(len(Vq) - nq, bool)])
        Wq = np.vstack([Wp, np.zeros((patch.sum(), Wp.shape[1]))])
        C, BE, cols, moved_from, src = _piece_skeleton(part.skeleton, plane, sections, Vq, Fq, h)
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
        pieces.append(Part(mesh=mesh, skeleton=Skeleton(C, BE), W=Wk, outline=None, view=part.view))
        sources.append(np.asarray(src, dtype=np.int64))
    return pieces, sources


def _piece_skeleton(sk, plane, sections, V, F, h):
    """The bones of one piece; returns C, BE, kept old columns, {removed column: kept column}, bone sources.

    A joint belongs to the piece when the piece's closed surface holds it;
    a joint on the cut (within half an edge of the plane, inside one of the
    piece's cut sections) belongs to the pieces on both sides and is moved
    into each, half way through its local thickness. A bone from a joint of
    the piece through one of its cut sections is split there (its new end
    pulled a little inside); bones of no piece's joint are removed. When the
    kept bones are not one tree, the largest tree is kept.
    """
    C = sk.C.copy()
    BE = sk.BE
    n = plane.normal
    e1 = (plane.b - plane.a) / np.linalg.norm(plane.b - plane.a)
    e2 = np.cross(n, e1)
    sj = (C - plane.origin) @ n
    cj = np.stack([C @ e1, C @ e2], axis=1)

    def in_section(q2, sign=None):
        return any((sign is None or sg == sign) and points_in_polygon(q2[None], poly)[0] for sg, poly in sections)

    inside = winding_number(V, F, C) > 0.5
    on = np.abs(sj) <= 0.5 * h
    if on.any():
        sv = (V - plane.origin) @ n
        Vp = V - np.outer(sv, n)
        for k in np.flatnonzero(on):
            side = [sg for sg, poly in sections if points_in_polygon(cj[k][None], poly)[0]]
            if not side:
                on[k] = False
                continue
            sign = side[0]
            cp = C[k] - sj[k] * n
            close = (np.linalg.norm(Vp - cp, axis=1) < 2.0 * h) & (sign * sv > 0)
            if close.any():
                depth = 0.5 * float((sign * sv[close]).max())
                C[k] = cp + depth * sign * n
                sj[k] = sign * depth
                inside[k] = True
    bones, cols = [], []
    newC = list(C)
    for b in range(len(BE)):
        i, j = BE[b]
        if inside[i] and inside[j]:
            bones.append((i, j))
            cols.append(b)
            continue
        if inside[j] and not inside[i]:
            i, j = j, i
        if not inside[i] or np.sign(sj[i]) == np.sign(sj[j]):
            continue
        t = sj[i] / (sj[i] - sj[j])
        x = C[i] + t * (C[j] - C[i])
        if not in_section(np.array([x @ e1, x @ e2]), np.sign(sj[i])):
            continue
        L = np.linalg.norm(x - C[i])
        back = min(0.3 * L, 1.5 * h)
        newC.append(x + (C[i] - x) / max(L, 1e-300) * back)
        bones.append((i, len(newC) - 1))
        cols.append(b)
    if bones:
        E = np.array(bones)
        _, lab = graph_components(E, len(newC))
        big = np.bincount(lab[E[:, 0]]).argmax()
        keep = lab[E[:, 0]] == big
        bones = [e for e, k in zip(bones, keep) if k]
        cols = [c for c, k in zip(cols, keep) if k]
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
        return ends, np.array([[0, 1]]), [0], {b: 0 for b in range(1, sk.n_bones)}, [-1]
    used = sorted({k for e in bones for k in e})
    remap = {k: i for i, k in enumerate(used)}
    Cn = np.array([newC[k] for k in used])
    BEn = np.array([[remap[a], remap[b]] for a, b in bones], dtype=np.int64)
    # removed bones hand their weight to the nearest kept bone (by midpoint distance)
    mids_old = 0.5 * (sk.C[BE[:, 0]] + sk.C[BE[:, 1]])
    mids_new = 0.5 * (Cn[BEn[:, 0]] + Cn[BEn[:, 1]])
    moved = {b: int(np.argmin(np.linalg.norm(mids_new - mids_old[b], axis=1))) for b in range(len(BE)) if b not in cols}
    return Cn, BEn, cols, moved, cols


