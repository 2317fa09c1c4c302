"""Merge two rigged parts: snap skeletons, unite meshes, stitch, smooth and reweight locally.

The moved part is translated so that one of its joints lands on a joint of
the target (the closest pair unless ``snap`` names them). The two meshes
are united with an exact mesh boolean (``manifold3d``): the triangles of
each mesh inside the other are removed and the two boundary loops are
stitched along their exact intersection curve, which is the robust form of
the loop pairing and stitching step; the weights travel with the vertices
as interpolated vertex properties. The seam is smoothed locally
(topological Laplacian on a few rings), the skeletons are joined at the
snapped joint (one tree), and the weights are recomputed by bone heat only
on the vertices near the seam and only with the bones near it; every
other vertex keeps its weights exactly.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from rigkit.core.errors import InputError
from rigkit.core.geometry import mean_edge_length, point_segment_distances
from rigkit.core.mesh import Mesh
from rigkit.core.skeleton import Skeleton
from rigkit.core.topology import is_closed_manifold
from rigkit.sketch.part import Part, SketchParams
from rigkit.sketch.skeleton_edit import split_edge
from rigkit.sketch.surface import grow_ring, smooth_vertices
from rigkit.sketch.weights import local_heat


def _manifold(V, F, props=None):
    import manifold3d as m3d

    X = V if props is None else np.hstack([V, props])
    return m3d.Manifold(m3d.Mesh64(vert_properties=np.array(X, dtype=np.float64, order="C"), tri_verts=np.array(F, dtype=np.uint64, order="C")))


def _split_target(A: Part, WA, e: int, t: float):
    """Target joints, bones and weights with bone ``e`` split at ``t`` (new joint last, new bone last).

    The new bone (the far half) takes bone ``e``'s weight of the vertices
    beyond ``t`` along it, blended over a fifth of the bone around ``t``;
    rows keep their sums.
    """
    C, BE = A.skeleton.C, A.skeleton.BE
    a, c = BE[e]
    C2, BE2, j = split_edge(C, BE, e, t)
    d = C[c] - C[a]
    u = (A.mesh.V - C[a]) @ d / (d @ d)
    f = np.clip((u - t) / 0.2 + 0.5, 0.0, 1.0)
    W2 = np.insert(WA, A.skeleton.n_bones, 0.0, axis=1)
    W2[:, A.skeleton.n_bones] = WA[:, e] * f
    W2[:, e] = WA[:, e] * (1.0 - f)
    return C2, BE2, W2, j


def merge_parts(part: Part, target: Part, snap: dict, params: SketchParams, rings: int = 4,
                snap_radius: float = 0.0):
    """The union of ``part`` (snapped from where it is) and ``target`` as one rigged Part.

    Parameters
    ----------
    part, target : Part
        ``part`` where the user dropped it (world coordinates).
    snap : dict
        ``{"joint": j, "target_joint": k}``, either or both missing (the
        closest pair is chosen).
    params : SketchParams
        ``smoothing_factor`` smoothing iterations on the seam.
    rings : int
        The weights are re-solved on the vertices within this many rings of the seam.
    snap_radius : float
        When ``snap`` names no target joint: the attaching joint of ``part``
        (the one closest to the target's bones) joins the closest point of
        the closest target bone, which is split there, unless a target joint
        is within ``snap_radius`` (world units) of that point: then it snaps
        to that joint.

    Returns
    -------
    (Part, sources)
        The merged part (the target's bones first, then the new bone of a
        split, then ``part``'s) and, for each of its bones, the bone it
        continues: ``k < b_target`` the target's bone ``k``, ``b_target + k``
        the part's bone ``k``, ``-1`` new.
    """
    A, B = target, part
    CA, CB = A.skeleton.C, B.skeleton.C
    VB = B.mesh.V
    bA, bB = A.skeleton.n_bones, B.skeleton.n_bones
    WA = np.hstack([A.W, np.zeros((A.mesh.n_vertices, bB))])
    WB = np.hstack([np.zeros((B.mesh.n_vertices, bA)), B.W])
    # touching test at the user's placement: the surfaces come within an edge length
    gap = float(cKDTree(A.mesh.V).query(VB, k=1)[0].min())
    if gap > max(mean_edge_length(A.mesh.V, A.mesh.F), mean_edge_length(VB, B.mesh.F)):
        raise InputError(
            f"the parts do not touch (closest gap {gap:.3g}); move one onto the other before merging", "merge"
        )
    # snap joints
    jb = snap.get("joint")
    ka = snap.get("target_joint")
    for name, val, n in (("joint", jb, len(CB)), ("target_joint", ka, len(CA))):
        if val is not None and (not isinstance(val, int) or isinstance(val, bool) or not 0 <= val < n):
            raise InputError(f"snap {name} must be a joint index in [0, {n})", "merge snap")
    D = np.linalg.norm(CB[:, None, :] - CA[None, :, :], axis=2)
    BEA = A.skeleton.BE
    srcA = np.arange(bA)
    if ka is None:
        # the attaching joint: the one of ``part`` closest to the target's bones; join the closest bone point
        Dseg, Tseg = point_segment_distances(CB, CA[BEA[:, 0]], CA[BEA[:, 1]])[:2]
        if jb is None:
            jb = int(np.argmin(Dseg.min(axis=1)))
        e = int(np.argmin(Dseg[jb]))
        t = float(Tseg[jb, e])
        x = CA[BEA[e, 0]] + t * (CA[BEA[e, 1]] - CA[BEA[e, 0]])
        dj = np.linalg.norm(CA - x, axis=1)
        L = float(np.linalg.norm(CA[BEA[e, 1]] - CA[BEA[e, 0]]))
        if dj.min() <= snap_radius or min(t, 1.0 - t) * L < 1e-6:
            ka = int(np.argmin(dj))
        else:
            CA, BEA, WA, ka = _split_target(A, WA, e, t)
            srcA = np.concatenate([srcA, [-1]])
            if A.skeleton.tree.flipped[e]:  # the half nearer the root keeps the rotation
                srcA[e], srcA[-1] = -1, e
            WB = np.hstack([np.zeros((B.mesh.n_vertices, 1)), WB])
    elif jb is None:
        jb = int(np.argmin(D[:, ka]))
    jb, ka = int(jb), int(ka)
    mA = _manifold(A.mesh.V, A.mesh.F, WA)
    mB = _manifold(VB, B.mesh.F, WB)
    move = CA[ka] - CB[jb]
    CB = CB + move
    VB = VB + move
    U = mA + mB.translate(tuple(float(x) for x in move))
    if U.num_vert() == 0 or len(U.decompose()) != 1:
        raise InputError("the snapped parts do not overlap; move one onto the other before merging", "merge")
    out = U.to_mesh64()
    X = np.asarray(out.vert_properties, dtype=np.float64)
    V, W = X[:, :3].copy(), X[:, 3:].copy()
    F = np.asarray(out.tri_verts, dtype=np.int64)
    # property vertices that share a position (along the seam) are one vertex; average their weights
    mf = np.asarray(out.merge_from_vert, dtype=np.int64)
    mt = np.asarray(out.merge_to_vert, dtype=np.int64)
    if len(mf):
        to = np.arange(len(V))
        to[mf] = mt
        W[mt] = 0.5 * (W[mt] + W[mf])
        keep = np.ones(len(V), bool)
        keep[mf] = False
        newid = np.cumsum(keep) - 1
        F = newid[to[F]]
        V, W = V[keep], W[keep]
    W = np.clip(W, 0, None)
    W /= np.maximum(W.sum(axis=1, keepdims=True), 1e-300)
    # seam = vertices that are in neither input
    orig = np.vstack([A.mesh.V, VB])
    d, _ = cKDTree(orig).query(V)
    seam = d > 1e-9 * A.mesh.bbox_diagonal
    region = seam.copy()
    for _ in range(rings):
        region = grow_ring(F, region)
    smooth = grow_ring(F, grow_ring(F, seam))
    V = smooth_vertices(V, F, smooth, params.smoothing_factor)
    # joined skeleton: B's joint jb becomes A's joint ka
    keepB = np.arange(len(CB)) != jb
    remapB = np.full(len(CB), -1)
    remapB[keepB] = len(CA) + np.arange(keepB.sum())
    remapB[jb] = ka
    C = np.vstack([CA, CB[keepB]])
    BE = np.vstack([BEA, remapB[B.skeleton.BE]])
    skel = Skeleton(C, BE)
    # local heat with the bones near the seam
    Ds = point_segment_distances(V[seam], C[BE[:, 0]], C[BE[:, 1]])[0] if seam.any() else np.zeros((0, len(BE)))
    near = set(np.flatnonzero(np.any(BE == ka, axis=1)).tolist())
    if len(Ds):
        reach = 2.0 * np.max(Ds.min(axis=1))
        near |= set(np.flatnonzero(Ds.min(axis=0) <= reach).tolist())
    W = local_heat(V, F, W, region, C, BE, sorted(near))
    if not is_closed_manifold(F):
        raise InputError("the merge did not give a closed manifold mesh; move the part slightly", "merge")
    mesh = Mesh(V, F, check_degenerate=False)
    return Part(mesh=mesh, skeleton=skel, W=W, outline=None, view=A.view), np.concatenate([srcA, bA + np.arange(bB)])
