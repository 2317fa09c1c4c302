"""Region handles for BBW: a thicker handle for a deep bone that would dominate nowhere (issue 16).

BBW constrains each bone's *segment*. A bone that lies deep inside a thick
body, in a chain of short bones (the elephant's spine: bones 5-8 long, 10-17
below the back), then reaches the surface only as one of six to eight blended
influences and is the strongest influence on no vertex (``igl.bbw`` gives the
same: it is the formulation, not the solver). Jacobson et al.'s BBW allows
region handles; :func:`grow_deep_handles` gives such a bone one: a
**capsule** of tet vertices around the middle of the bone, constrained to it
(1 for it, 0 for the others) as its segment is, its radius grown in steps of
a fraction of the bone's depth until the bone dominates some of the surface
nearest to it. The capsule (:func:`capsule_vertices`)

- holds only interior tet vertices whose nearest bone is this one, and only
  around the middle of the bone (closest point at ``CAPSULE_MIDDLE`` of its
  length from either joint or farther), so the bend at the joints stays as
  smooth as before;
- has a radius of ``scale * 4 t (1 - t) * depth(t)`` around the point at
  parameter ``t``, where ``depth`` is that point's distance to the surface:
  it tapers towards the joints and keeps at least ``1 - scale`` of the depth
  from the surface;
- never takes a vertex within ``CAPSULE_SURFACE_GAP`` mean edge lengths of
  the surface (weight 1 on the surface would be a visible seam).

Only bones that dominate nowhere after the plain solve get one, so the
weights of a rig on which every bone already dominates are unchanged, and
there it costs nothing. When capsules are added, a bone's QP is solved again
only if its weight is non-zero at some new capsule vertex: for any other bone
the new constraints (weight 0 there) hold already, and a strictly convex QP's
minimiser that satisfies extra constraints stays the minimiser.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rigkit.core.geometry import mean_edge_length, point_segment_distances
from rigkit.core.mesh import Mesh
from rigkit.skinning.result import normalize_rows

#: Capsule radius growth per round, as a fraction of the bone's local depth (distance to the surface).
CAPSULE_STEP = 0.25
#: The largest capsule radius, as a fraction of the local depth.
CAPSULE_MAX = 0.75
#: Capsule vertices project onto the bone at least this fraction of its length from either joint.
CAPSULE_MIDDLE = 0.1
#: Capsule vertices lie at least this many mean surface edge lengths from the surface.
CAPSULE_SURFACE_GAP = 2.0
#: A bone with a capsule grows it until it dominates this fraction of the surface vertices nearest to it (at least one).
CAPSULE_TARGET = 0.25


@dataclass(frozen=True)
class TetBoneGeometry:
    """Where each tet vertex lies relative to its nearest bone and to the surface.

    Attributes
    ----------
    bone : (N,) int array
        Nearest bone of each tet vertex.
    dist : (N,) float array
        Distance to that bone.
    t : (N,) float array
        Parameter in [0, 1] of the closest point on that bone.
    depth : (N,) float array
        Distance from that closest point to the surface.
    clearance : (N,) float array
        Distance from the tet vertex to the surface.
    gap : float
        The least clearance of a capsule vertex (``CAPSULE_SURFACE_GAP`` mean edge lengths).
    """

    bone: np.ndarray
    dist: np.ndarray
    t: np.ndarray
    depth: np.ndarray
    clearance: np.ndarray
    gap: float


def tet_bone_geometry(TV: np.ndarray, mesh: Mesh, A: np.ndarray, B: np.ndarray) -> TetBoneGeometry:
    """Nearest bone, distances and depths of the tet vertices ``TV`` inside the closed ``mesh``.

    ``A``, ``B`` (b, 3) are the bones' end points. Two AABB distance queries
    against the surface (libigl) and one vertex-to-bone distance table.
    """
    import igl  # deferred: importing libigl costs ~0.3 s, and only the weight methods need it

    D, T = point_segment_distances(TV, A, B)
    bone = np.argmin(D, axis=1)
    rows = np.arange(len(TV))
    t = T[rows, bone]
    P = A[bone] + t[:, None] * (B[bone] - A[bone])
    tree = igl.AABB()
    tree.init(mesh.V, mesh.F)
    sq = lambda X: np.asarray(tree.squared_distance(mesh.V, mesh.F, np.ascontiguousarray(X))[0]).ravel()  # noqa: E731
    return TetBoneGeometry(bone=bone, dist=D[rows, bone], t=t, depth=np.sqrt(sq(P)), clearance=np.sqrt(sq(TV)),
                           gap=CAPSULE_SURFACE_GAP * mean_edge_length(mesh.V, mesh.F))


def capsule_vertices(geo: TetBoneGeometry, scale: np.ndarray, candidates: np.ndarray) -> np.ndarray:
    """Mask of the tet vertices in the capsules of radius ``scale[bone] * 4 t (1 - t) * depth``.

    Parameters
    ----------
    geo : TetBoneGeometry
    scale : (b,) float array
        Each bone's capsule scale (0: none).
    candidates : (N,) bool array
        Tet vertices that may be constrained (not surface vertices, not
        already constrained).

    Returns
    -------
    (N,) bool array
        Vertices whose nearest bone ``j`` has ``scale[j] > 0``, whose closest
        point on it lies in the middle of the bone (``CAPSULE_MIDDLE <= t <=
        1 - CAPSULE_MIDDLE``), within the capsule's radius, and at least
        ``geo.gap`` from the surface.

    Examples
    --------
    One bone along x at depth 10; a vertex near its middle is taken, one
    near a joint, one too far out and one near the surface are not:

    >>> geo = TetBoneGeometry(bone=np.zeros(4, int), dist=np.array([1.0, 0.5, 4, 1]), t=np.array([0.5, 0.05, 0.5, 0.5]),
    ...                       depth=np.full(4, 10.0), clearance=np.array([9.0, 9.5, 6, 1]), gap=2.0)
    >>> capsule_vertices(geo, np.array([0.25]), np.ones(4, bool)).tolist()
    [True, False, False, False]
    """
    s = scale[geo.bone]
    t = geo.t
    return (
        candidates
        & (s > 0)
        & (t >= CAPSULE_MIDDLE)
        & (t <= 1.0 - CAPSULE_MIDDLE)
        & (geo.dist <= s * 4.0 * t * (1.0 - t) * geo.depth)
        & (geo.clearance >= geo.gap)
    )


def dominated_counts(W: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """Vertices on which each bone is the strongest influence, after :func:`normalize_rows`.

    Examples
    --------
    >>> dominated_counts(np.array([[0.2, 0.8, 0.0], [0.6, 0.4, 0.0], [0.1, 0.9, 0.0]]), np.zeros(3, int)).tolist()
    [1, 2, 0]
    """
    Ws, _ = normalize_rows(W, fallback)
    return np.bincount(np.argmax(Ws, axis=1), minlength=W.shape[1])


def grow_deep_handles(solve, estimate, W, b, bc, geometry, usable: np.ndarray, fallback: np.ndarray, progress=None):
    """Give every bone with a handle that dominates nowhere a capsule, grown until it dominates.

    Parameters
    ----------
    solve : callable(b, bc) -> (W, stats)
        The BBW solve on the tet mesh for constrained vertices ``b`` with
        values ``bc`` (any subset of the bones' columns).
    estimate : callable(b, bc) -> W
        A cheap stand-in for ``solve``: the unconstrained biharmonic weights
        (one factorisation for all bones). Between two solves, a capsule
        keeps growing while these say its bone is still short of its
        target, so that most rounds cost one factorisation instead of a
        bounded solve.
    W : (N, m) float array
        Weights of the plain solve for ``b``, ``bc``.
    b, bc : constrained tet vertices and their one-hot rows
    geometry : callable() -> TetBoneGeometry
        Called once, only if some bone needs a capsule.
    usable : (N,) bool array
        Tet vertices that may join a capsule (interior, not constrained, in
        a part of the tet mesh that is solved).
    fallback : (n,) int array
        Each surface vertex's nearest bone (for rows with no weight); the
        surface vertices are the first ``n`` tet vertices.
    progress : callable(str), optional

    Returns
    -------
    W : (N, m) float array
    report : dict
        ``capsule_bones`` {bone: {"scale", "vertices", "dominates"}} (empty
        when every bone dominated), ``capsule_vertices`` (all bones), ``capsule_rounds`` (bounded solves),
        ``capsule_estimates`` (extra unconstrained estimates), ``capsule_resolved`` (bone solves repeated), ``still_nowhere`` (bones with a handle that
        still dominate no vertex).
    """
    m, n = bc.shape[1], len(fallback)
    handled = (bc > 0).any(axis=0)
    nearest = np.bincount(fallback, minlength=m)
    need = np.maximum(1, np.ceil(CAPSULE_TARGET * nearest)).astype(int)
    scale = np.zeros(m)
    in_capsule = np.zeros(len(usable), bool)
    rounds = resolved = estimates = 0
    geo = None
    dom = dominated_counts(W[:n], fallback)
    while True:
        short = handled & np.where(scale > 0, dom < need, dom == 0)
        grow = short & (scale < CAPSULE_MAX - 1e-9)
        if not grow.any():
            break
        if geo is None:
            geo = geometry()
        scale[grow] = np.minimum(scale[grow] + CAPSULE_STEP, CAPSULE_MAX)
        rounds += 1
        while True:
            sel = capsule_vertices(geo, scale, usable)
            idx = np.flatnonzero(sel & ~in_capsule)
            est = dominated_counts(estimate(np.concatenate([b, idx]), np.vstack([bc, np.eye(m)[geo.bone[idx]]]))[:n], fallback)
            more = (scale > 0) & (est < need) & (scale < CAPSULE_MAX - 1e-9)
            if not more.any():
                break
            scale[more] = np.minimum(scale[more] + CAPSULE_STEP, CAPSULE_MAX)
            estimates += 1
        new = sel & ~in_capsule
        if not new.any():
            continue
        in_capsule = sel
        idx = np.flatnonzero(new)
        # Only the bones with weight at a new capsule vertex (and the capsules' own) move.
        redo = np.flatnonzero((W[idx] > 0).any(axis=0) | np.isin(np.arange(m), geo.bone[idx]))
        b = np.concatenate([b, idx])
        bc = np.vstack([bc, np.eye(m)[geo.bone[idx]]])
        if progress is not None:
            progress(f"capsules round {rounds}: {idx.size} tet vertices, {redo.size} bones again")
        Wr, _ = solve(b, bc[:, redo])
        W = W.copy()
        W[:, redo] = Wr
        resolved += redo.size
        dom = dominated_counts(W[:n], fallback)
    bones = {int(j): {"scale": float(scale[j]), "vertices": int((in_capsule & (geo.bone == j)).sum()), "dominates": int(dom[j])}
             for j in np.flatnonzero(scale > 0)} if geo is not None else {}
    report = {"capsule_bones": bones, "capsule_vertices": int(in_capsule.sum()), "capsule_rounds": rounds, "capsule_estimates": estimates, "capsule_resolved": resolved,
              "still_nowhere": [int(j) for j in np.flatnonzero(handled & (dom == 0))]}
    return W, report


def capsule_warnings(report: dict) -> list:
    """One line per bone that got a capsule handle (:func:`grow_deep_handles`), and per bone still dominating nowhere.

    Examples
    --------
    >>> capsule_warnings({"capsule_bones": {3: {"scale": 0.25, "vertices": 7, "dominates": 96}}, "still_nowhere": []})
    ['bone 3 dominated no vertex (deep inside the mesh): its handle is a capsule of 7 tet vertices (radius 0.25 of its depth); it now dominates 96 vertices']
    """
    out = [
        f"bone {j} dominated no vertex (deep inside the mesh): its handle is a capsule of {c['vertices']} tet vertices "
        f"(radius {c['scale']:g} of its depth); it now dominates {c['dominates']} vertices"
        for j, c in report["capsule_bones"].items()
    ]
    if report["still_nowhere"]:
        out.append("bone(s) " + ", ".join(map(str, report["still_nowhere"])) + " still dominate no vertex with the largest capsule handle")
    return out
