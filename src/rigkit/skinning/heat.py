"""Pinocchio's bone heat skinning weights (Baran & Popovic 2007).

Every vertex is attached to the nearest bone it can "see" (the segment from
the vertex to the bone's closest point stays inside the mesh); the weights of
bone ``j`` are the steady state of heat diffusion over the surface with that
attachment as a source:

.. math:: (-\\Delta + H)\\, w_j = H\\, p_j, \\qquad H_{ii} = c / d_i^2,

where ``d_i`` is the distance from vertex ``i`` to its nearest visible bone and
``p_j`` is 1 where bone ``j`` is that bone. All bones share one matrix, so it
is factorised once.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from rigkit.core.errors import InputError
from rigkit.core.geometry import mean_edge_length, point_segment_distances
from rigkit.core.mesh import Mesh
from rigkit.core.operators import cotmatrix, massmatrix, vertex_normals
from rigkit.core.params import ParamError
from rigkit.core.progress import Stages
from rigkit.core.skeleton import Skeleton
from rigkit.core.solvers import factorize
from rigkit.core.topology import connected_components, is_closed_manifold
from rigkit.skinning.result import SkinningResult, check_skeleton, normalize_rows

#: Pinocchio counts every visible bone within this factor of the nearest one.
TIE_RATIO = 1.0001


def _from_inside(src: np.ndarray, dst: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Whether the segment ``src -> dst`` arrives at the surface point ``dst`` from inside."""
    return np.einsum("ij,ij->i", dst - src, normal) > 0


#: Fixed, irrational-ish directions for the ray-parity inside test.
_PARITY_DIRS = np.array([[0.5773, 0.5774, 0.5773], [-0.8017, 0.2672, 0.5345], [0.1961, -0.9806, 0.0123]])


def inside_by_parity(tree, V: np.ndarray, F: np.ndarray, P: np.ndarray) -> np.ndarray:
    """Whether points ``P`` are inside the surface: majority of three ray-parity tests.

    Cheap for tens of points (joints, bone midpoints) with a built ``igl.AABB``.
    """
    P = np.ascontiguousarray(np.atleast_2d(P), dtype=np.float64)
    votes = np.zeros(len(P), int)
    for d in _PARITY_DIRS:
        hits = tree.intersect_ray(V, F, P, np.ascontiguousarray(np.repeat(d[None], len(P), 0)))
        votes += np.array([len(h) % 2 for h in hits], int)
    return votes >= 2


def segments_blocked(V: np.ndarray, F: np.ndarray, tree, starts: np.ndarray, ends: np.ndarray, skip: np.ndarray | float = 0.0) -> np.ndarray:
    """Which segments ``starts[k] -> ends[k]`` cross the surface ``(V, F)``.

    Parameters
    ----------
    V, F : the triangle mesh
    tree : igl.AABB initialised on ``(V, F)``
    starts, ends : (k, 3) float arrays
    skip : float or (k,) float array
        Hits closer than this distance to ``ends`` are ignored.

    Returns
    -------
    (k,) bool array: True where a triangle is hit before ``ends``.

    Notes
    -----
    One batched ray cast; a hit counts when its ray parameter is below
    ``1 - skip / |ends - starts|``.
    """
    if len(starts) == 0:
        return np.zeros(0, bool)
    d = np.ascontiguousarray(ends - starts)
    length = np.linalg.norm(d, axis=1)
    limit = 1.0 - np.asarray(skip) / np.maximum(length, 1e-300)
    fid, t, _ = tree.intersect_ray_first(V, F, np.ascontiguousarray(starts), d, min_t=1.0)
    fid = np.asarray(fid)
    t = np.asarray(t)
    return (fid >= 0) & (np.nan_to_num(t, nan=np.inf) < limit)


def visible_nearest_bones(
    mesh: Mesh,
    A: np.ndarray,
    B: np.ndarray,
    *,
    skip: float | None = None,
    tie_ratio: float = TIE_RATIO,
    usable: np.ndarray | None = None,
    tree=None,
):
    """Per vertex, the nearest bone visible from it (and its ties).

    Parameters
    ----------
    mesh : Mesh
    A, B : (b, 3) bone end points
    skip : float, optional
        Surface crossings closer than this to the vertex itself are ignored,
        so the faces around a vertex never hide a bone from it (default:
        a tenth of the mean edge length).
    tie_ratio : float
        Visible bones no further than ``tie_ratio`` times the nearest visible
        one are attached too (Pinocchio uses 1.0001).
    usable : (b,) bool array, optional
        Bones that may be seen (default all); others are never candidates.
    tree : igl.AABB, optional
        A tree already built on the mesh.

    Returns
    -------
    attach : (n, b) bool array
        Bones each vertex is attached to (at least one per vertex).
    dist : (n,) float array
        Distance to the attached bone(s).
    unreached : (n,) bool array
        Vertices that see no bone; they are attached to the nearest bone
        regardless of visibility.

    Notes
    -----
    Rays are cast from the bone point towards the vertex, so the only
    crossings near the vertex (its own faces) come last and are cut off by
    ``skip``. A segment that crosses no face lies inside the mesh exactly
    when it reaches the vertex from the inner side of the surface
    (``(v - p) . n_v > 0``); bone points outside the mesh (joints outside)
    are thereby never seen from outside. Candidates are tested nearest first, one batched ray cast per
    rank, only for vertices that have not yet found a visible bone.
    """
    import igl  # deferred: importing libigl costs ~0.3 s, and only the weight methods need it

    V, F = mesh.V, mesh.F
    n, b = V.shape[0], A.shape[0]
    D, T = point_segment_distances(V, A, B)
    if skip is None:
        skip = 0.1 * mean_edge_length(V, F)
    N = vertex_normals(V, F)
    if tree is None:
        tree = igl.AABB()
        tree.init(V, F)
    Dc = D if usable is None else np.where(usable[None, :], D, np.inf)
    order = np.argsort(Dc, axis=1, kind="stable")
    n_usable = b if usable is None else int(usable.sum())
    tested = np.zeros((n, b), bool)
    visible = np.zeros((n, b), bool)
    found = np.zeros(n, bool)
    for k in range(n_usable):  # rounds over candidate rank; each round is one batched ray cast
        rows = np.flatnonzero(~found)
        if rows.size == 0:
            break
        cols = order[rows, k]
        src = A[cols] + T[rows, cols][:, None] * (B[cols] - A[cols])
        ok = _from_inside(src, V[rows], N[rows]) & ~segments_blocked(V, F, tree, src, V[rows], skip)
        tested[rows, cols] = True
        visible[rows[ok], cols[ok]] = True
        found[rows[ok]] = True
    unreached = ~found
    dmin = np.where(visible, D, np.inf).min(axis=1)
    dmin[unreached] = Dc[unreached].min(axis=1)
    # Ties (Pinocchio's 1.0001 rule): other visible bones about as near.
    near = (Dc <= tie_ratio * dmin[:, None]) & ~tested & found[:, None]
    ri, ci = np.nonzero(near)
    if ri.size:
        src = A[ci] + T[ri, ci][:, None] * (B[ci] - A[ci])
        ok = _from_inside(src, V[ri], N[ri]) & ~segments_blocked(V, F, tree, src, V[ri], skip)
        visible[ri[ok], ci[ok]] = True
    attach = visible & (D <= tie_ratio * dmin[:, None])
    nearest = np.argmin(Dc, axis=1)
    attach[np.flatnonzero(unreached), nearest[unreached]] = True
    return attach, dmin, unreached


def heat_weights(
    mesh: Mesh,
    skeleton: Skeleton,
    *,
    c: float = 1.0,
    tie_ratio: float = TIE_RATIO,
    skip: float | None = None,
    fallback: str = "nearest",
    progress=None,
) -> SkinningResult:
    """Bone heat skinning weights (Pinocchio, Baran & Popovic 2007).

    Parameters
    ----------
    mesh : Mesh
        Triangle surface; need not be closed. Unless it is closed,
        edge-manifold and consistently oriented
        (:func:`rigkit.core.topology.is_closed_manifold`) there is no inside
        test: every bone may be seen, visibility only counts the faces that
        exist, and the side a segment arrives from is judged by the vertex
        normal.
    skeleton : Skeleton
        Bones ``skeleton.BE``; point handles (joints on no bone) are ignored.
    c : float
        Heat weight: ``H_ii = c / d_i^2`` (Pinocchio uses 1).
    tie_ratio : float
        Visible bones within this factor of the nearest visible distance are
        attached as well, sharing the source equally.
    fallback : {"nearest", "diffuse"}
        Vertices that see no bone: attach them to the nearest bone anyway
        (default), or give them no heat source so their weights diffuse in
        from their neighbours (Blender's choice; a connected part where no
        vertex sees a bone still uses the nearest bone).
    skip : float, optional
        Surface crossings closer than this to a vertex do not hide a bone
        from it (default: a tenth of the mean edge length).
    progress : callable(str), optional
        Called with each stage's name as it starts.

    Returns
    -------
    SkinningResult
        ``W`` (n, b) with rows summing to 1 (to 1e-12) and values in [0, 1];
        ``unreached_vertices`` counts vertices that see no bone and were
        attached to the nearest bone instead.

    Notes
    -----
    The surface Laplacian is used in its mass-normalised form
    ``Delta = M^{-1} L`` (``L`` the cotangent matrix, ``M`` the lumped
    barycentric mass matrix), as Pinocchio does; multiplying the system by
    ``M`` gives the symmetric positive definite ``(-L + M H) w = M H p``,
    solved for all bones with one Cholesky factorisation. The solution is
    clipped to [0, 1] and each row scaled to sum 1.
    """
    check_skeleton(skeleton, "bone heat")
    if fallback not in ("diffuse", "nearest"):
        raise ParamError("fallback", f"fallback must be 'diffuse' or 'nearest', got {fallback!r}")
    if not c > 0 or not np.isfinite(c):
        raise ParamError("c", f"heat weight c must be a positive number, got {c}")
    st = Stages(progress)
    V, F = mesh.V, mesh.F
    BE = skeleton.BE
    A, B = skeleton.C[BE[:, 0]], skeleton.C[BE[:, 1]]
    warnings: list[str] = []

    st.start("visibility")
    import igl  # deferred: importing libigl costs ~0.3 s, and only the weight methods need it

    tree = igl.AABB()
    tree.init(V, F)
    used = np.unique(BE)
    if is_closed_manifold(F):
        inside = inside_by_parity(tree, V, F, np.vstack([0.5 * (A + B), skeleton.C[used]]))
    else:  # an open surface has no inside: every bone may be seen
        inside = np.ones(len(BE) + len(used), bool)
    joint_in = np.zeros(skeleton.n_joints, bool)
    joint_in[used] = inside[len(BE) :]
    usable = inside[: len(BE)] | joint_in[BE[:, 0]] | joint_in[BE[:, 1]]
    if not usable.any():
        raise InputError("no bone of the skeleton lies inside the mesh", skeleton.source)
    out_j = used[~joint_in[used]]
    if out_j.size:
        warnings.append(
            f"{out_j.size} joint(s) lie outside the mesh: {', '.join(str(int(j)) for j in out_j[:10])} (0-based)"
        )
    if not usable.all():
        warnings.append(f"{int((~usable).sum())} bone(s) lie entirely outside the mesh and get no vertices")
    attach, dist, unreached = visible_nearest_bones(
        mesh, A, B, skip=skip, tie_ratio=tie_ratio, usable=usable, tree=tree
    )
    n_unreached = int(unreached.sum())
    if n_unreached:
        how = "attached to the nearest bone" if fallback == "nearest" else "weighted by diffusion from their neighbours"
        warnings.append(f"{n_unreached} vertices see no bone; they are {how}")

    st.start("laplacian")
    L = cotmatrix(V, F)
    m = massmatrix(V, F).diagonal()
    floor = 1e-6 * mesh.bbox_diagonal
    H = c / np.maximum(dist, floor) ** 2
    if fallback == "diffuse" and unreached.any():
        # No heat source at unseen vertices; their weights come from their
        # neighbours, except in a connected part where no vertex sees a bone.
        _, comp = connected_components(F, mesh.n_vertices)
        seen_comp = np.zeros(comp.max() + 1, bool)
        seen_comp[comp[~unreached]] = True
        H[unreached & seen_comp[comp]] = 0.0
    MH = m * H
    # Vertices on no face (massless, no Laplacian row) simply take their source.
    loose = np.bincount(F.ravel(), minlength=mesh.n_vertices) == 0
    MH[loose] = 1.0
    Amat = (-L + sp.diags(MH)).tocsc()
    P = attach / attach.sum(axis=1, keepdims=True)

    st.start("factorize")
    fac = factorize(Amat, what="bone heat system")
    st.start("solve")
    W = fac.solve(MH[:, None] * P)
    W = W.reshape(mesh.n_vertices, -1)
    W, n_dead = normalize_rows(W, np.argmax(P, axis=1))
    timings = st.finish()
    info = {"vertices": mesh.n_vertices, "bones": skeleton.n_bones, "rows_without_heat": n_dead}
    return SkinningResult(W=W, method="heat", unreached_vertices=n_unreached, warnings=warnings, timings=timings, info=info)
