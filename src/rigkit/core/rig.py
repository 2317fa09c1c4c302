"""A mesh bound to a skeleton by per-vertex weights."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.skeleton import Skeleton
from rigkit.core.topology import connected_components, graph_components


def check_weights(W, n_vertices: int, n_bones: int, source=None) -> np.ndarray:
    """Check skinning weights' shape and values.

    Parameters
    ----------
    W : (n, b) array-like
        One row per vertex, one column per bone.
    n_vertices, n_bones : int
        The expected shape.
    source : str, optional
        File or argument named in errors.

    Returns
    -------
    (n, b) float64 array

    Raises
    ------
    InputError
        Wrong shape, or NaN or infinite values.

    Examples
    --------
    >>> check_weights([[1, 0], [0.5, 0.5]], 2, 2).tolist()
    [[1.0, 0.0], [0.5, 0.5]]
    >>> check_weights(np.ones((3, 2)), 2, 2, "w.dmat")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: w.dmat: weights have shape (3, 2), expected (2, 2) = (vertices, bones)
    """
    W = np.asarray(W, dtype=np.float64)
    if W.ndim != 2 or W.shape != (n_vertices, n_bones):
        raise InputError(
            f"weights have shape {W.shape}, expected ({n_vertices}, {n_bones}) "
            f"= (vertices, bones)",
            source,
        )
    if not np.isfinite(W).all():
        raise InputError("weights contain NaN or infinite values", source)
    return W


@dataclass(frozen=True, eq=False)
class Rig:
    """``mesh`` skinned to ``skeleton`` with weights ``W`` (n_vertices, n_bones).

    Parameters
    ----------
    mesh : Mesh
    skeleton : Skeleton
    W : (n, b) float array
        Checked by :func:`check_weights` and stored read-only.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> sk = Skeleton([[0.1, 0.1, 0.1], [0.3, 0.1, 0.1], [0.1, 0.3, 0.1]], [[0, 1], [0, 2]])
    >>> rig = Rig(Mesh(V, F), sk, [[0.5, 0.5], [1, 0], [0, 1], [0.5, 0.5]])
    >>> rig.W.shape, rig.W.flags.writeable
    ((4, 2), False)
    """

    mesh: Mesh
    skeleton: Skeleton
    W: np.ndarray

    def __post_init__(self):
        W = check_weights(self.W, self.mesh.n_vertices, self.skeleton.n_bones)
        W.setflags(write=False)
        object.__setattr__(self, "W", W)

    def top_influences(self, k: int = 4) -> tuple[np.ndarray, np.ndarray]:
        """The ``k`` strongest bones per vertex and their weights renormalised to sum 1.

        Parameters
        ----------
        k : int
            Influences kept per vertex (at most the number of bones).

        Returns
        -------
        idx : (n, k) int array
            Bones by decreasing weight (ties: lower index first).
        w : (n, k) float array
            Their weights, clipped at 0 and scaled to sum 1; a vertex with no
            positive weight gets weight 1 on its first bone.

        Examples
        --------
        >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
        >>> sk = Skeleton([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], [[0, 1], [0, 2], [0, 3]])
        >>> rig = Rig(Mesh(V, [[0, 1, 2]]), sk, [[0.2, 0.6, 0.2], [1, 0, 0], [0, 0, 0]])
        >>> idx, w = rig.top_influences(2)
        >>> idx.tolist(), np.round(w, 12).tolist()
        ([[1, 0], [0, 1], [0, 1]], [[0.75, 0.25], [1.0, 0.0], [1.0, 0.0]])
        """
        W = np.clip(self.W, 0.0, None)
        k = min(k, W.shape[1])
        idx = np.argsort(-W, axis=1, kind="stable")[:, :k]
        w = np.take_along_axis(W, idx, axis=1)
        s = w.sum(axis=1, keepdims=True)
        w = np.where(s > 0, w / np.where(s > 0, s, 1.0), np.eye(1, k).repeat(len(w), 0))
        return idx, w


def split_rig(mesh: Mesh, skeleton: Skeleton, W=None) -> list[tuple[Mesh, Skeleton, np.ndarray | None]]:
    """Split a rig whose skeleton is a forest into one rig per tree (a model exported with several parts).

    Parameters
    ----------
    mesh : Mesh
    skeleton : Skeleton
    W : (n, b) array, optional
        Skinning weights, one column per bone.

    Returns
    -------
    list of (Mesh, Skeleton, W or None)
        One entry per skeleton tree, in the order of the trees' first joint:
        the mesh pieces (edge-connected components) it owns, its bones (in
        their original order, joints renumbered) and the matching rows and
        columns of ``W``. The input itself, as the only entry, when the
        skeleton is one tree (isolated joints do not count), has a cycle or no
        bones, or when some tree would get no piece of the mesh.

    Notes
    -----
    A piece of the mesh goes to the tree carrying most of its weight (the
    sum over its vertices of the positive weights of the tree's bones);
    without weights, to the tree with the joint nearest to the piece's
    centroid.

    Examples
    --------
    Two tetrahedra, each with a bone of its own:

    >>> tet = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    >>> T = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> mesh = Mesh(np.vstack([tet, tet + 5]), np.vstack([T, T + 4]))
    >>> sk = Skeleton([[0.2, 0.2, 0.2], [0.3, 0.3, 0.3], [5.2, 5.2, 5.2], [5.3, 5.3, 5.3]], [[0, 1], [2, 3]])
    >>> parts = split_rig(mesh, sk)
    >>> [(m.n_vertices, s.BE.tolist(), w) for m, s, w in parts]
    [(4, [[0, 1]], None), (4, [[0, 1]], None)]
    >>> float(parts[1][0].V.min()), parts[1][1].C[0].tolist()
    (5.0, [5.2, 5.2, 5.2])
    """
    BE = skeleton.BE
    nj = skeleton.n_joints
    if skeleton.n_bones == 0:
        return [(mesh, skeleton, W)]
    k, joint_tree = graph_components(BE, nj)
    used = np.zeros(nj, bool)
    used[BE.ravel()] = True
    if k - int((~used).sum()) <= 1 or len(skeleton.tree.cycle_bones):
        return [(mesh, skeleton, W)]
    bone_tree = joint_tree[BE[:, 0]]
    trees = np.unique(bone_tree)
    F, n = mesh.F, mesh.n_vertices
    _, vert_piece = connected_components(F, n)
    pieces = np.unique(vert_piece)
    if W is not None:
        Wt = np.zeros((n, len(trees)))
        for c, t in enumerate(trees):
            Wt[:, c] = np.clip(np.asarray(W)[:, bone_tree == t], 0, None).sum(axis=1)
        mass = np.zeros((len(pieces), len(trees)))
        np.add.at(mass, vert_piece, Wt)
        owner = trees[np.argmax(mass, axis=1)]
    else:
        cent = np.zeros((len(pieces), 3))
        np.add.at(cent, vert_piece, mesh.V)
        cent /= np.bincount(vert_piece)[:, None]
        d = np.linalg.norm(cent[:, None] - skeleton.C[None, used], axis=2)
        owner = joint_tree[np.flatnonzero(used)[np.argmin(d, axis=1)]]
    if set(owner.tolist()) != set(trees.tolist()):
        return [(mesh, skeleton, W)]
    out = []
    for t in trees:
        vkeep = np.isin(vert_piece, pieces[owner == t])
        vmap = np.cumsum(vkeep) - 1
        fkeep = vkeep[F[:, 0]]
        bkeep = bone_tree == t
        jkeep = np.zeros(nj, bool)
        jkeep[BE[bkeep].ravel()] = True
        jmap = np.cumsum(jkeep) - 1
        m = Mesh(mesh.V[vkeep], vmap[F[fkeep]], source=mesh.source)
        s = Skeleton(skeleton.C[jkeep], jmap[BE[bkeep]], [nm for nm, b in zip(skeleton.names, bkeep) if b],
                     skeleton.source)
        out.append((m, s, None if W is None else np.asarray(W)[vkeep][:, bkeep]))
    return out
