"""Bone heat skinning weights (Baran & Popovic 2007), with Blender's rules.

Every vertex is attached to the bone nearest to it if that bone is visible
from it (the segment from the vertex to the bone's closest point stays inside
the mesh); the weights of bone ``j`` are the steady state of heat diffusion
over the surface with that attachment as a source:

.. math:: (-\\Delta + H)\\, w_j = H\\, p_j, \\qquad H_{ii} = c / d_i^2,

where ``d_i`` is the distance from vertex ``i`` to its nearest bone and
``p_j`` is 1 where bone ``j`` is that bone. All bones share one matrix, so it
is factorised once.

The scaling of the Laplacian, the distance and the attachment rule follow the
two implementations of the method (Pinocchio's ``attachment.cpp`` and
Blender's ``meshlaplacian.cc``), not the bare formula; see :func:`heat_weights`
and ``docs/skinning.md``.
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
from rigkit.core.topology import is_closed_manifold
from rigkit.skinning.params import TIE_RATIO
from rigkit.skinning.result import SkinningResult, check_skeleton, normalize_rows, outward_faces, rigid_islands

#: Blender's ``heat_limit_weight``: solved weights below ``WEIGHT_LIMIT_END`` are dropped, and those up to
#: ``WEIGHT_LIMIT_START`` are ramped linearly from 0 to it, before the rows are scaled to sum 1.
WEIGHT_LIMIT_END, WEIGHT_LIMIT_START = 0.025, 0.05

#: Factor between the vertex area that scales Blender's Laplacian and Meyer et al.'s mixed Voronoi area
#: (see :func:`heat_weights`, Notes).
AREA_FACTOR = 4.0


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


def normal_weighted_distances(V: np.ndarray, N: np.ndarray, A: np.ndarray, B: np.ndarray):
    """Vertex-to-bone distances, lengthened where the bone is not behind the vertex (Blender's rule).

    Parameters
    ----------
    V, N : (n, 3) vertices and unit vertex normals
    A, B : (b, 3) bone end points

    Returns
    -------
    D : (n, b) Euclidean distances to the segments
    T : (n, b) segment parameters of the closest points
    Dn : (n, b) ``D / (0.5 (cos + 1.001))``, with ``cos`` the cosine between
        the vertex normal and the direction from the closest bone point to the
        vertex: unchanged for a bone straight under the surface, doubled for
        one to the side, 2000 times longer for one in front of it.
    """
    D, T = point_segment_distances(V, A, B)
    Pc = A[None, :, :] + T[:, :, None] * (B - A)[None, :, :]
    cos = np.einsum("ijk,ik->ij", V[:, None, :] - Pc, N) / np.maximum(D, 1e-300)
    return D, T, D / (0.5 * (cos + 1.001))


def heat_sources(
    mesh: Mesh,
    A: np.ndarray,
    B: np.ndarray,
    *,
    F: np.ndarray | None = None,
    skip: float | None = None,
    tie_ratio: float = TIE_RATIO,
    usable: np.ndarray | None = None,
    tree=None,
):
    """Per vertex, the bones it is attached to: the nearest, if visible.

    Parameters
    ----------
    mesh : Mesh
    A, B : (b, 3) bone end points
    F : (m, 3) int array, optional
        Faces to use instead of ``mesh.F`` (e.g. reoriented outward).
    skip : float, optional
        Surface crossings closer than this to the vertex itself are ignored,
        so the faces around a vertex never hide a bone from it (default:
        a tenth of the mean edge length).
    tie_ratio : float
        Bones no further than ``tie_ratio`` times the nearest one are
        candidates too.
    usable : (b,) bool array, optional
        Bones that may be attached (default all).
    tree : igl.AABB, optional
        A tree already built on ``(mesh.V, F)``.

    Returns
    -------
    attach : (n, b) bool array
        Visible bones among the nearest (none where the nearest is hidden).
    dist : (n,) float array
        Distance to the nearest bone (:func:`normal_weighted_distances`).
    nearest : (n,) int array
        The nearest usable bone, visible or not.

    Notes
    -----
    Blender's rule (``heat_set_H``): the nearest bone is taken over *all*
    bones by the normal-weighted distance, and only then tested for
    visibility; a vertex whose nearest bone is hidden gets no heat source and
    its weights diffuse in from its neighbours. Pinocchio takes the nearest
    *visible* bone instead; with it, a torso vertex attaches to a leg bone it
    happens to see rather than to the spine under it, and on the elephant 8
    of 24 bones dominated no vertex. Rays are cast from the bone point
    towards the vertex; the segment must cross no face and arrive from the
    inner side of the surface (``(v - p) . n_v > 0``).
    """
    import igl  # deferred: importing libigl costs ~0.3 s, and only the weight methods need it

    V = mesh.V
    F = mesh.F if F is None else F
    n, b = V.shape[0], A.shape[0]
    if skip is None:
        skip = 0.1 * mean_edge_length(V, F)
    N = vertex_normals(V, F)
    if tree is None:
        tree = igl.AABB()
        tree.init(V, F)
    _, T, Dn = normal_weighted_distances(V, N, A, B)
    if usable is not None:
        Dn = np.where(usable[None, :], Dn, np.inf)
    nearest = np.argmin(Dn, axis=1)
    dist = Dn[np.arange(n), nearest]
    ri, ci = np.nonzero(Dn <= tie_ratio * dist[:, None])
    src = A[ci] + T[ri, ci][:, None] * (B[ci] - A[ci])
    ok = _from_inside(src, V[ri], N[ri]) & ~segments_blocked(V, F, tree, src, V[ri], skip)
    attach = np.zeros((n, b), bool)
    attach[ri[ok], ci[ok]] = True
    return attach, dist, nearest


def heat_weights(
    mesh: Mesh,
    skeleton: Skeleton,
    *,
    c: float = 1.0,
    tie_ratio: float = TIE_RATIO,
    skip: float | None = None,
    fallback: str = "diffuse",
    weight_limit: bool = True,
    progress=None,
) -> SkinningResult:
    """Bone heat skinning weights (Pinocchio, Baran & Popovic 2007), as Blender computes them.

    Parameters
    ----------
    mesh : Mesh
        Triangle surface, edge-manifold and consistently oriented; it need
        not be closed. A closed mesh whose faces point inward (negative
        volume) is used with its orientation reversed, with a warning. Unless
        it is closed (:func:`rigkit.core.topology.is_closed_manifold`) there
        is no inside test: every bone may be seen.
    skeleton : Skeleton
        Bones ``skeleton.BE``; point handles (joints on no bone) are ignored.
    c : float
        Heat weight: ``H_ii = c / d_i^2`` (Pinocchio and Blender use 1).
    tie_ratio : float
        Bones within this factor of the nearest distance share the source.
    skip : float, optional
        Surface crossings closer than this to a vertex do not hide a bone
        from it (default: a tenth of the mean edge length).
    fallback : {"diffuse", "nearest"}
        Vertices whose nearest bone is hidden: no heat source, so their
        weights diffuse in from their neighbours (default, Blender's and
        Pinocchio's choice), or attach them to that bone anyway.
    weight_limit : bool
        Apply Blender's ``heat_limit_weight`` to the solution (drop weights
        below 0.025, ramp those up to 0.05) before scaling the rows.
    progress : callable(str), optional
        Called with each stage's name as it starts.

    Returns
    -------
    SkinningResult
        ``W`` (n, b) with rows summing to 1 (to 1e-12) and values in [0, 1];
        ``unreached_vertices`` counts vertices whose nearest bone is hidden
        (diffused, or attached anyway with ``fallback="nearest"``);
        ``rigid_islands`` / ``island_vertices`` count connected parts where
        no vertex has a source, each bound rigidly to its nearest bone.

    Raises
    ------
    InputError
        A non-manifold or inconsistently oriented mesh, or no bone inside it.

    Notes
    -----
    The system is ``(-L + 4 A H) w = 4 A H p`` with ``L`` the cotangent matrix
    and ``A`` the mixed Voronoi areas (Meyer et al.), which is Blender's: its
    Laplacian row ``i`` is the cotangent edge weight divided by the number of
    faces on the edge (a half on a manifold edge, so libigl's ``L``) times
    ``0.5 / varea_i``, where ``varea`` is twice Meyer's mixed area; that is
    ``L / (4 A)``, to which ``H`` is added. Pinocchio's ``attachment.cpp``
    has ``2 (-L + A_ring H)`` with ``A_ring`` the full one-ring area, three
    times the barycentric mass. The paper's ``-Delta + H`` with Meyer's
    ``Delta = A^{-1} L`` is ``-L + A H``: a quarter (a third) of the heat the
    implementations use, which made the weights diffuse. ``d_i`` is the
    normal-weighted distance of :func:`normal_weighted_distances`, and
    attachment follows :func:`heat_sources`.
    """
    check_skeleton(skeleton, "bone heat")
    if fallback not in ("diffuse", "nearest"):
        raise ParamError("fallback", f"fallback must be 'diffuse' or 'nearest', got {fallback!r}")
    if not c > 0 or not np.isfinite(c):
        raise ParamError("c", f"heat weight c must be a positive number, got {c}")
    nm = mesh.nonmanifold_edges
    if len(nm):
        a, b = nm[0]
        raise InputError(
            f"bone heat needs an edge-manifold mesh; {len(nm)} edges have more than two faces (first: vertices {a}-{b})",
            mesh.source,
        )
    if not mesh.is_consistently_oriented:
        raise InputError("bone heat needs consistently oriented faces; some edges are used twice in the same direction", mesh.source)
    st = Stages(progress)
    V = mesh.V
    F, flipped = outward_faces(mesh)
    BE = skeleton.BE
    A, B = skeleton.C[BE[:, 0]], skeleton.C[BE[:, 1]]
    warnings: list[str] = []
    if flipped:
        warnings.append("the mesh is inside out (its faces point inward); its orientation was reversed for the weights")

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
    attach, dist, nearest = heat_sources(mesh, A, B, F=F, skip=skip, tie_ratio=tie_ratio, usable=usable, tree=tree)
    unreached = ~attach.any(axis=1)
    if fallback == "nearest":
        attach[np.flatnonzero(unreached), nearest[unreached]] = True
    # Connected parts where no vertex has a source (a bone-less island, a
    # vertex on no face) would make the system singular: bound rigidly.
    island, island_bone, n_islands = rigid_islands(F, mesh.n_vertices, attach.any(axis=1), V, A, B, usable)
    n_island = int(island.sum())
    n_unreached = int((unreached & ~island).sum())
    if n_unreached:
        how = "attached to it anyway" if fallback == "nearest" else "weighted by diffusion from their neighbours"
        warnings.append(f"{n_unreached} vertices cannot see their nearest bone; they are {how}")
    if n_islands:
        warnings.append(
            f"{n_islands} connected part(s) ({n_island} vertices) see no bone; each is bound rigidly to its nearest bone"
        )

    st.start("laplacian")
    L = cotmatrix(V, F)
    area = AREA_FACTOR * massmatrix(V, F, kind="voronoi").diagonal()
    floor = 1e-6 * mesh.bbox_diagonal
    k = attach.sum(axis=1)
    MH = area * c * k / np.maximum(dist, floor) ** 2  # Blender: H = (number of sources) c / d^2
    P = attach / np.maximum(k, 1)[:, None]
    MH[island] = 1.0
    P[island] = 0.0
    P[np.flatnonzero(island), island_bone[island]] = 1.0
    Amat = (-L + sp.diags(MH)).tocsc()

    st.start("factorize")
    fac = factorize(Amat, what="bone heat system")
    st.start("solve")
    W = fac.solve(MH[:, None] * P)
    W = W.reshape(mesh.n_vertices, -1)
    raw = float(np.abs(W.sum(axis=1) - 1.0).max()) if W.size else 0.0
    if weight_limit:
        ramp = (W - WEIGHT_LIMIT_END) / (WEIGHT_LIMIT_START - WEIGHT_LIMIT_END) * WEIGHT_LIMIT_START
        W = np.where(W < WEIGHT_LIMIT_END, 0.0, np.where(W < WEIGHT_LIMIT_START, ramp, W))
    W, n_dead = normalize_rows(W, np.where(island, island_bone, nearest))
    timings = st.finish()
    info = {"vertices": mesh.n_vertices, "bones": skeleton.n_bones, "rows_without_heat": n_dead}
    return SkinningResult(
        W=W, method="heat", unreached_vertices=n_unreached, rigid_islands=n_islands, island_vertices=n_island,
        raw_partition_error=raw, warnings=warnings, timings=timings, info=info,
    )
