"""Skeleton type: joints and bone segments, with a spanning-tree view for posing."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from rigkit.core.errors import InputError


@dataclass(frozen=True)
class SkeletonTree:
    """A spanning-tree view of a skeleton's bones.

    Attributes
    ----------
    BE : (b, 2) int array
        Bones oriented away from their component's root joint (bone ``i`` here
        is bone ``i`` of the skeleton, possibly reversed: see ``flipped``).
    P : (b,) int array
        Parent bone of each bone, -1 for bones leaving a root joint.
    order : (b,) int array
        Bones in an order where every parent comes before its children.
    flipped : (b,) bool array
        Bones whose direction had to be reversed to point away from the root.
    cycle_bones : (k,) int array
        Bones that close a cycle; they still get a parent (the tree bone
        reaching their start joint) so every bone can be posed.
    root_joints : (r,) int array
        One root joint per connected component.

    Examples
    --------
    A chain 0-1-2 given with its second bone reversed:

    >>> t = Skeleton([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1], [2, 1]]).tree
    >>> t.BE.tolist(), t.P.tolist(), t.flipped.tolist(), t.root_joints.tolist()
    ([[0, 1], [1, 2]], [-1, 0], [False, True], [0])
    """

    BE: np.ndarray
    P: np.ndarray
    order: np.ndarray
    flipped: np.ndarray
    cycle_bones: np.ndarray
    root_joints: np.ndarray


@dataclass(frozen=True, eq=False)
class Skeleton:
    """Joints ``C`` and bones ``BE`` (pairs of joint indices).

    Parameters
    ----------
    C : (j, 3) float array
        Joint positions.
    BE : (b, 2) int array
        Bone edges as joint index pairs. The skeleton may be a forest or
        contain cycles.
    names : tuple of str, optional
        One name per bone (default ``bone0``, ``bone1``, ...).
    source : str, optional
        File name used in error messages.

    Notes
    -----
    Joints not on any bone are *point handles* (libigl's TGF convention).
    Construction raises :class:`InputError` for non-finite joints, bones
    naming missing joints, bones joining a joint to itself and zero-length
    bones.

    Examples
    --------
    Two bones and a point handle (joint 3):

    >>> sk = Skeleton([[0.0, 0, 0], [1, 0, 0], [1, 2, 0], [5, 5, 5]], [[0, 1], [1, 2]])
    >>> sk.n_joints, sk.n_bones, sk.names, sk.point_handles.tolist()
    (4, 2, ('bone0', 'bone1'), [3])
    >>> sk.bone_lengths.tolist()
    [1.0, 2.0]
    >>> Skeleton([[0.0, 0, 0]], [[0, 1]], source="rig.tgf")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: rig.tgf: bone 0 names joint 1, but there are only 1 joints
    """

    C: np.ndarray
    BE: np.ndarray
    names: tuple | None = None
    source: str | None = None

    def __post_init__(self):
        src = self.source
        C = np.asarray(self.C, dtype=np.float64)
        if C.ndim != 2 or C.shape[1] != 3 or C.shape[0] == 0:
            raise InputError(f"joint array must be (j, 3) with j > 0, got {C.shape}", src)
        if not np.isfinite(C).all():
            raise InputError("joints have non-finite coordinates", src)
        BE = np.asarray(self.BE)
        if BE.size == 0:
            BE = np.zeros((0, 2), dtype=np.int64)
        if BE.ndim != 2 or BE.shape[1] != 2:
            raise InputError(f"bone array must be (b, 2), got {BE.shape}", src)
        BE = BE.astype(np.int64)
        bad = (BE < 0) | (BE >= C.shape[0])
        if bad.any():
            row = int(np.argmax(bad.any(axis=1)))
            raise InputError(
                f"bone {row} names joint {int(BE[row][bad[row]][0])}, but there are only {C.shape[0]} joints",
                src,
            )
        if (BE[:, 0] == BE[:, 1]).any():
            raise InputError(f"bone {int(np.argmax(BE[:, 0] == BE[:, 1]))} joins a joint to itself", src)
        length = np.linalg.norm(C[BE[:, 1]] - C[BE[:, 0]], axis=1)
        scale = float(np.linalg.norm(C.max(0) - C.min(0))) or 1.0
        if (length <= 1e-12 * scale).any():
            raise InputError(f"bone {int(np.argmax(length <= 1e-12 * scale))} has zero length", src)
        names = self.names
        if names is None:
            names = tuple(f"bone{i}" for i in range(BE.shape[0]))
        names = tuple(str(n) for n in names)
        if len(names) != BE.shape[0]:
            raise InputError(f"{len(names)} bone names for {BE.shape[0]} bones", src)
        C.setflags(write=False)
        BE.setflags(write=False)
        object.__setattr__(self, "C", C)
        object.__setattr__(self, "BE", BE)
        object.__setattr__(self, "names", names)

    @property
    def n_joints(self) -> int:
        """Number of joints ``j``."""
        return int(self.C.shape[0])

    @property
    def n_bones(self) -> int:
        """Number of bones ``b``."""
        return int(self.BE.shape[0])

    @property
    def point_handles(self) -> np.ndarray:
        """Joints that are on no bone."""
        on_bone = np.zeros(self.n_joints, bool)
        on_bone[self.BE.ravel()] = True
        return np.flatnonzero(~on_bone)

    @property
    def bone_lengths(self) -> np.ndarray:
        """Bone lengths (b,)."""
        return np.linalg.norm(self.C[self.BE[:, 1]] - self.C[self.BE[:, 0]], axis=1)

    @cached_property
    def tree(self) -> SkeletonTree:
        """Spanning-tree view (see :class:`SkeletonTree`)."""
        b, j = self.n_bones, self.n_joints
        BE = self.BE
        adj: list[list[int]] = [[] for _ in range(j)]
        for e, (a, c) in enumerate(BE.tolist()):
            adj[a].append(e)
            adj[c].append(e)
        is_end = np.zeros(j, bool)
        is_end[BE[:, 1]] = True
        on_bone = np.zeros(j, bool)
        on_bone[BE.ravel()] = True
        # Candidate roots: joints that start bones but end none, then any joint.
        candidates = [int(x) for x in np.flatnonzero(on_bone & ~is_end)] + [
            int(x) for x in np.flatnonzero(on_bone)
        ]
        depth = np.full(j, -1)
        reach = np.full(j, -1)  # tree bone through which a joint was reached
        P = np.full(b, -1, dtype=np.int64)
        oriented = BE.copy()
        used = np.zeros(b, bool)
        order: list[int] = []
        roots: list[int] = []
        for r in candidates:
            if depth[r] >= 0:
                continue
            roots.append(r)
            depth[r] = 0
            queue = deque([r])
            while queue:
                a = queue.popleft()
                for e in adj[a]:
                    if used[e]:
                        continue
                    other = BE[e, 1] if BE[e, 0] == a else BE[e, 0]
                    if depth[other] >= 0 and depth[other] < depth[a]:
                        continue  # handled from the other side
                    used[e] = True
                    oriented[e] = (a, other)
                    P[e] = reach[a]
                    order.append(e)
                    if depth[other] < 0:
                        depth[other] = depth[a] + 1
                        reach[other] = e
                        queue.append(other)
        tree_edge = np.zeros(b, bool)
        tree_edge[reach[reach >= 0]] = True
        return SkeletonTree(
            BE=oriented,
            P=P,
            order=np.asarray(order, dtype=np.int64),
            flipped=(oriented[:, 0] != BE[:, 0]),
            cycle_bones=np.flatnonzero(~tree_edge),
            root_joints=np.asarray(roots, dtype=np.int64),
        )

    def sample_bones(self, segments) -> tuple[np.ndarray, np.ndarray]:
        """Interior points dividing every bone into equal segments.

        Parameters
        ----------
        segments : int or (b,) int array
            Segments per bone (at least 1); bone ``j`` gets the
            ``segments[j] - 1`` points at ``t = i / segments[j]``,
            ``i = 1 .. segments[j] - 1``, of ``C[BE[j, 0]] + t (C[BE[j, 1]] - C[BE[j, 0]])``.
            The joints themselves are not included.

        Returns
        -------
        points : (k, 3) float array
            Bone by bone, from the bone's first joint to its second.
        bone : (k,) int array
            The bone each point lies on.

        Examples
        --------
        >>> sk = Skeleton([[0.0, 0, 0], [4, 0, 0], [4, 2, 0]], [[0, 1], [1, 2]])
        >>> P, bone = sk.sample_bones([4, 2])
        >>> P.tolist(), bone.tolist()
        ([[1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [3.0, 0.0, 0.0], [4.0, 1.0, 0.0]], [0, 0, 0, 1])
        """
        n = np.broadcast_to(np.asarray(segments, dtype=np.int64), (self.n_bones,))
        if (n < 1).any():
            raise InputError(f"bone {int(np.argmax(n < 1))} needs at least 1 segment, got {int(n.min())}", "segments")
        t = np.concatenate([np.arange(1, k) / k for k in n] + [np.zeros(0)])
        bone = np.repeat(np.arange(self.n_bones), n - 1)
        return self.C[self.BE[bone, 0]] + t[:, None] * (self.C[self.BE[bone, 1]] - self.C[self.BE[bone, 0]]), bone
