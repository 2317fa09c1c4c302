"""Skeleton editing of a part: collapse a bone, split a bone, move a joint (then global weights)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.geometry import winding_number
from rigkit.core.skeleton import Skeleton
from rigkit.sketch.part import Part, part_weights


def _reweighted(part: Part, C, BE) -> Part:
    skel = Skeleton(C, BE)
    W = part_weights(part.mesh.V, part.mesh.F, skel.C, skel.BE)
    return replace(part, skeleton=skel, W=W)


def collapse_edges(C, BE, b):
    """Joints and bones with bone ``b`` collapsed into its midpoint."""
    a, c = BE[b]
    C = C.copy()
    C[a] = 0.5 * (C[a] + C[c])
    keep = np.ones(len(BE), bool)
    keep[b] = False
    BE = BE[keep].copy()
    BE[BE == c] = a
    remap = np.arange(len(C))
    remap[c + 1 :] -= 1
    C = np.delete(C, c, axis=0)
    return C, remap[BE]


def split_edge(C, BE, b, t: float):
    """Joints and bones with bone ``b`` split at fraction ``t`` by a new joint (last), the far half a new bone (last).

    Returns ``(C, BE, j)``, ``j`` the new joint.
    """
    a, c = BE[b]
    C = np.vstack([C, C[a] + t * (C[c] - C[a])])
    j = len(C) - 1
    BE = BE.copy()
    BE[b] = (a, j)
    return C, np.vstack([BE, [[j, c]]]), j


def collapse_bone(part: Part, b: int) -> Part:
    """The part with bone ``b`` collapsed (its joints merged at the midpoint), weights recomputed."""
    sk = part.skeleton
    if sk.n_bones < 2:
        raise InputError("cannot collapse the only bone of a part", "collapse_bone")
    C, BE = collapse_edges(sk.C, sk.BE, b)
    return _reweighted(part, C, BE)


def split_bone(part: Part, b: int, t: float = 0.5) -> Part:
    """The part with bone ``b`` split at fraction ``t`` by a new joint, weights recomputed."""
    sk = part.skeleton
    a, c = sk.BE[b]
    if min(t, 1.0 - t) * float(np.linalg.norm(sk.C[c] - sk.C[a])) < 1e-6:
        raise InputError(f"t = {t:g} is too close to an end of the bone: a piece would have no length", "split_bone")
    C, BE, _ = split_edge(sk.C, sk.BE, b, t)
    return _reweighted(part, C, BE)


def move_joint(part: Part, j: int, position) -> Part:
    """The part with joint ``j`` moved to ``position`` (world), which must stay inside the mesh."""
    sk = part.skeleton
    pos = np.asarray(position, dtype=np.float64).reshape(3)
    if winding_number(part.mesh.V, part.mesh.F, pos[None])[0] < 0.5:
        raise InputError("the joint would leave the mesh; move it to a point inside the part", "move_joint")
    C = sk.C.copy()
    C[j] = pos
    L = np.linalg.norm(C[sk.BE[:, 0]] - C[sk.BE[:, 1]], axis=1)
    if (L < 1e-9).any():
        raise InputError("the move would give a bone zero length", "move_joint")
    return _reweighted(part, C, sk.BE)


def drop_idle_bones(V, F, C, BE, W, min_vertices: int = 3):
    """Collapse bones that dominate fewer than ``min_vertices`` vertices, then recompute ``W``.

    Returns ``(C, BE, W)``, ``W`` from :func:`rigkit.sketch.part.part_weights`.
    Stops when every bone dominates enough vertices or one bone is left.
    """
    for _ in range(8):
        dom = np.bincount(np.argmax(W, axis=1), minlength=len(BE))
        idle = np.flatnonzero(dom < min_vertices)
        if len(idle) == 0 or len(BE) < 2:
            break
        # collapse the idle bone with the fewest dominated vertices; a leaf bone loses its leaf joint
        b = int(idle[np.argmin(dom[idle])])
        deg = np.bincount(BE.ravel(), minlength=len(C))
        a, c = BE[b]
        if deg[c] == 1 or deg[a] == 1:
            leaf = c if deg[c] == 1 else a
            keep = np.ones(len(BE), bool)
            keep[b] = False
            BE = BE[keep]
            remap = np.arange(len(C))
            remap[leaf + 1 :] -= 1
            C = np.delete(C, leaf, axis=0)
            BE = remap[BE]
        else:
            C, BE = collapse_edges(C, BE, b)
        W = part_weights(V, F, C, BE)
    return C, BE, W
