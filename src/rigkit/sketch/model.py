"""``RiggedModel``: an always-rigged model built from sketched strokes, with an undoable operation log.

The model holds a tuple of :class:`~rigkit.sketch.part.Part` objects, a
pose and keyframes. Every editing method (``add_part``, ``add_rig``, ``cut``,
``merge``, ``collapse_bone``, ``split_bone``, ``move_joint``, ``delete_part``,
``duplicate_part``, ``mirror_part``, ``pose``, ``key``, ``unkey``) validates its
input, computes the new parts with the functions of the modules below it
(:mod:`~rigkit.sketch.build`, :mod:`~rigkit.sketch.cut`,
:mod:`~rigkit.sketch.merge`, :mod:`~rigkit.sketch.skeleton_edit`) and records
itself as a session-file operation object; :meth:`RiggedModel.apply` applies
such an object through the dispatch table :data:`OPERATIONS`. Reading and
writing session files is :mod:`rigkit.sketch.session`, which sits above this
module. Coordinates and views: :mod:`rigkit.sketch.part`.

Editing keeps the pose: each operation states, for every bone of its result,
the bone it continues (``-1`` for a new one), and :meth:`RiggedModel._commit`
carries the pose and every key through that map
(:func:`rigkit.sketch.animation.carry`).
"""

from __future__ import annotations

import io
import time
from dataclasses import dataclass

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.geometry import point_segment_distances
from rigkit.core.mesh import Mesh
from rigkit.core.rig import Rig
from rigkit.core.skeleton import Skeleton
from rigkit.core.transforms import quat_normalize
from rigkit.io.gltf import write_glb
from rigkit.io.meshes import write_mesh
from rigkit.skinning.deform import dqs, forward_kinematics, lbs, posed_joints
from rigkit.sketch.animation import IDENTITY, carry, check_time, pose_at
from rigkit.sketch.build import build_part, import_rig_arrays, import_rig_part
from rigkit.sketch.cut import cut_part, cutting_plane, rest_plane
from rigkit.sketch.merge import merge_parts
from rigkit.sketch.metrics import mean_laplacian, silhouette_iou
from rigkit.sketch.part import Canvas, SketchParams, mirrored_part, moved_part, view_rotation
from rigkit.sketch.skeleton_edit import collapse_bone, move_joint, split_bone

_now = time.perf_counter

#: the version of the session-file format that :meth:`RiggedModel.to_session` writes
SESSION_VERSION = 1


@dataclass(frozen=True, eq=False)
class _State:
    parts: tuple
    pose: np.ndarray | None = None  # (b, 4) quaternions of the combined skeleton
    keys: tuple = ()  # ((time, (b, 4) pose), ...) sorted by time


class RiggedModel:
    """A sketched model that is always fully rigged (mesh, skeleton tree, weights).

    Every editing method validates its input and either applies the
    operation completely or raises :class:`InputError` leaving the model
    unchanged. Each applied operation is recorded (as its session-file JSON
    object, :attr:`operations`) so that :meth:`undo` and :meth:`redo` work on
    the operation log and :func:`rigkit.sketch.session.save_session` /
    :func:`~rigkit.sketch.session.load_session` can write and replay it.

    Parameters
    ----------
    canvas : (width, height)
        Canvas size in pixels.
    params : SketchParams
    """

    def __init__(self, canvas=(800, 600), params: SketchParams = SketchParams()):
        try:
            w, h = (float(canvas[0]), float(canvas[1]))
        except (TypeError, ValueError, IndexError):
            raise InputError("canvas must be [width, height]", "canvas") from None
        if not (np.isfinite(w) and np.isfinite(h) and w > 0 and h > 0):
            raise InputError(f"canvas must have positive size, got {canvas!r}", "canvas")
        self.canvas = Canvas(w, h)
        self.params = params
        self._state = _State(parts=())
        self._ops: list[dict] = []
        self._undo: list[tuple[_State, dict]] = []
        self._redo: list[tuple[_State, dict]] = []
        self.timings: list[dict] = []

    # ------------------------------------------------------------ accessors
    @property
    def parts(self) -> tuple:
        return self._state.parts

    @property
    def operations(self) -> list[dict]:
        """The applied operations (session-file objects), oldest first."""
        return [dict(op) for op in self._ops]

    @property
    def can_undo(self) -> bool:
        """Whether :meth:`undo` has an operation to undo."""
        return bool(self._undo)

    @property
    def can_redo(self) -> bool:
        """Whether :meth:`redo` has an undone operation to redo."""
        return bool(self._redo)

    def _combined(self):
        parts = self.parts
        if not parts:
            raise InputError("the model is empty: add a part first")
        Vs, Fs, Cs, BEs, Ws = [], [], [], [], []
        nv = nj = 0
        nb_total = sum(p.skeleton.n_bones for p in parts)
        boff = 0
        for p in parts:
            Vs.append(p.mesh.V)
            Fs.append(p.mesh.F + nv)
            Cs.append(p.skeleton.C)
            BEs.append(p.skeleton.BE + nj)
            Wp = np.zeros((p.mesh.n_vertices, nb_total))
            Wp[:, boff : boff + p.skeleton.n_bones] = p.W
            Ws.append(Wp)
            nv += p.mesh.n_vertices
            nj += p.skeleton.n_joints
            boff += p.skeleton.n_bones
        return np.vstack(Vs), np.vstack(Fs), np.vstack(Cs), np.vstack(BEs), np.vstack(Ws)

    @property
    def rig(self) -> Rig:
        """All parts as one rig: meshes, skeletons (one tree per part) and weights side by side, in part order."""
        V, F, C, BE, W = self._combined()
        return Rig(Mesh(V, F, check_degenerate=False), Skeleton(C, BE), W)

    @property
    def mesh(self) -> Mesh:
        """The parts' meshes as one mesh (vertices of part 0 first)."""
        V, F, *_ = self._combined()
        return Mesh(V, F, check_degenerate=False)

    @property
    def skeleton(self) -> Skeleton:
        """The parts' skeletons as one skeleton (global joint and bone indices)."""
        _, _, C, BE, _ = self._combined()
        return Skeleton(C, BE)

    @property
    def W(self) -> np.ndarray:
        """The combined weights (vertices, bones); zero between different parts."""
        return self._combined()[4]

    def locate_bone(self, bone: int, source="bone"):
        """(part index, local bone index) of a global bone index."""
        return self._locate("bone", bone, [p.skeleton.n_bones for p in self.parts], source)

    def locate_joint(self, joint: int, source="joint"):
        """(part index, local joint index) of a global joint index."""
        return self._locate("joint", joint, [p.skeleton.n_joints for p in self.parts], source)

    @staticmethod
    def _locate(kind: str, index, sizes: list, source):
        k = _index(index, kind, source)
        off = 0
        for i, size in enumerate(sizes):
            if off <= k < off + size:
                return i, k - off
            off += size
        raise InputError(f"{kind} {index} does not exist (the model has {off} {kind}s)", source)

    def _part_index(self, part, source):
        i = _index(part, "part", source)
        if not 0 <= i < len(self.parts):
            raise InputError(f"part {part} does not exist (the model has {len(self.parts)} parts)", source)
        return i

    def _bone_offsets(self) -> np.ndarray:
        """Global index of each part's first bone, and the total (len(parts) + 1,)."""
        return np.concatenate([[0], np.cumsum([p.skeleton.n_bones for p in self.parts], dtype=np.int64)]).astype(np.int64)

    def _part_bones(self, i) -> np.ndarray:
        off = self._bone_offsets()
        return np.arange(off[i], off[i + 1])

    # --------------------------------------------------------- op plumbing
    def _commit(self, op: dict, parts: tuple, pose=None, seconds: float = 0.0, src=None, flip=None, normal=None,
                keys=None):
        """Apply a new state. ``src`` (old global bone of each new bone, -1 new) carries the pose and keys over."""
        if len(parts) > self.params.max_parts:
            raise InputError(f"{op['op']} would make {len(parts)} parts, more than the limit of "
                             f"{self.params.max_parts} (max_parts)", op["op"])
        if keys is None:
            keys = self._state.keys
        if src is not None:
            pose = carry(self.current_pose(), src, flip, normal)
            keys = tuple((t, carry(Q, src, flip, normal)) for t, Q in keys)
        elif pose is None:
            pose = self._state.pose
        if not parts:
            pose, keys = None, ()
        self._undo.append((self._state, op))
        del self._undo[: max(0, len(self._undo) - self.params.max_undo)]  # older states can no longer be undone
        self._redo.clear()
        self._state = _State(parts=tuple(parts), pose=pose, keys=tuple(keys))
        self._ops.append(op)
        self.timings.append({"op": op["op"], "seconds": seconds})

    def undo(self) -> bool:
        """Undo the last operation; returns False when there is nothing to undo."""
        if not self._undo:
            return False
        prev, op = self._undo.pop()
        self._redo.append((self._state, op))
        self._state = prev
        self._ops.pop()
        return True

    def redo(self) -> bool:
        """Redo the last undone operation; returns False when there is nothing to redo."""
        if not self._redo:
            return False
        nxt, op = self._redo.pop()
        self._undo.append((self._state, op))
        self._state = nxt
        self._ops.append(op)
        return True

    # ------------------------------------------------------------ editing
    def add_part(self, stroke, view=None) -> int:
        """Add a rigged part inflated from a closed stroke; returns its part index."""
        t = time.perf_counter()
        stroke_list = _stroke_list(stroke, "add_part stroke")
        part = build_part(stroke_list, self.canvas, view, self.params, source="add_part stroke")
        op = {"op": "add_part", "stroke": stroke_list}
        if view is not None:
            op["view"] = view
        self._commit(op, self.parts + (part,), seconds=time.perf_counter() - t, src=self._src_append(part))
        return len(self.parts) - 1

    def _src_append(self, part) -> np.ndarray:
        """Bone sources of the current bones followed by a new part's (new bones)."""
        b = int(self._bone_offsets()[-1])
        return np.concatenate([np.arange(b), np.full(part.skeleton.n_bones, -1)])

    def add_rig(self, mesh, skeleton, W=None) -> int:
        """Import an existing rigged mesh as one more part; returns its part index.

        Parameters
        ----------
        mesh : Mesh
            A closed, edge-manifold triangle mesh in world coordinates (the
            model's world: the canvas spans ``[-1, 1]`` along its longer side).
            Only its vertices and triangles are kept.
        skeleton : Skeleton
            At least one bone and no cycle. A forest is joined into one tree
            and point handles are dropped (:func:`~rigkit.sketch.build.join_forest`;
            the counts are in this operation's entry of ``stats()["operations"]``).
        W : (n, b) array, optional
            Skinning weights, one column per bone of ``skeleton``. Negative
            entries are set to 0 and rows renormalised to sum 1; a row with no
            positive weight is an error. Without ``W``, bone heat weights
            (:func:`rigkit.skinning.heat.heat_weights`) are computed.

        Returns
        -------
        int
            The new part's index.

        Raises
        ------
        InputError
            Open or non-manifold mesh, a skeleton without bones or with a cycle, weights of
            the wrong shape, non-finite or with an all-zero row. The model is
            unchanged.

        Notes
        -----
        Recorded as the session operation ``{"op": "import_rig", "V", "F",
        "C", "BE", "W"}`` (full-precision numbers; ``W`` is the weights as
        given or as computed, before normalisation), so replaying a saved
        session rebuilds the part bit for bit without recomputing weights.
        """
        t = time.perf_counter()
        part, op, report = import_rig_part(mesh, skeleton, W)
        self._commit(op, self.parts + (part,), seconds=time.perf_counter() - t, src=self._src_append(part))
        self.timings[-1].update(report)  # what join_forest did, in stats()["operations"]
        return len(self.parts) - 1

    def cut(self, stroke, view=None, keep: str = "both") -> list[int]:
        """Cut what the stroke crosses, as displayed (posed).

        The plane through the stroke's first and last points and the view
        direction meets each part's surface in closed loops; only the loops
        that the segment between those points reaches are cut, so the rest of
        the model stays bit for bit. A posed part is cut in the rest space of
        the bone that dominates where the stroke crosses it.

        Parameters
        ----------
        stroke : [[x, y], [x, y], ...]
            Canvas points; the segment from the first to the last point cuts.
        view : dict or None
        keep : {"both", "larger", "smaller"}
            Keep both pieces as parts (default), or only one of them.

        Returns
        -------
        The indices of the parts that were cut (before the cut).
        """
        t = time.perf_counter()
        if keep not in ("both", "larger", "smaller"):
            raise InputError(f"keep must be 'both', 'larger' or 'smaller', got {keep!r}", "cut")
        stroke_list = _stroke_list(stroke, "cut stroke")
        R = view_rotation(view, "cut view")
        plane = cutting_plane(stroke_list, self.canvas, R)
        new_parts = []
        hit = []
        src = []
        off = self._bone_offsets()
        Q = self.current_pose()
        for i, p in enumerate(self.parts):
            Qi = Q[off[i] : off[i + 1]]
            if (Qi == IDENTITY).all():  # unposed: the stroke is in rest space already
                res = cut_part(p, plane, self.params)
            else:  # drawn over the posed part: cut in the rest space of the bone it crosses
                Rb, Tb = forward_kinematics(p.skeleton, Qi)
                rest = rest_plane(p, plane, lbs(p.mesh.V, p.W, Rb, Tb), Rb, Tb)
                res = None if rest is None else cut_part(p, rest, self.params)
            if res is None:
                new_parts.append(p)
                src.append(np.arange(off[i], off[i + 1]))
                continue
            pieces, sources = res
            hit.append(i)
            if keep != "both":
                vol = [_volume(q.mesh) for q in pieces]
                k = int(np.argmax(vol)) if keep == "larger" else int(np.argmin(vol))
                pieces, sources = [pieces[k]], [sources[k]]
            new_parts.extend(pieces)
            src.extend(np.where(s_ >= 0, s_ + off[i], -1) for s_ in sources)
        if not hit:
            raise InputError("the cut misses the model: its line crosses no part", "cut stroke")
        op = {"op": "cut", "stroke": stroke_list}
        if view is not None:
            op["view"] = view
        if keep != "both":
            op["keep"] = keep
        self._commit(op, tuple(new_parts), seconds=time.perf_counter() - t, src=np.concatenate(src))
        return hit

    def merge(self, part: int, target: int, snap=None, offset=None, view=None) -> int:
        """Merge part ``part`` into part ``target``.

        Parameters
        ----------
        part, target : int
            Part indices (distinct).
        snap : dict, optional
            ``{"joint": j}`` and/or ``{"target_joint": k}`` (joint indices local
            to each part): which joint of ``part`` snaps onto which joint of
            ``target``. Without ``target_joint``, the joint of ``part``
            closest to the target's bones (or ``j``) joins the closest point of
            the closest target bone, which is split there, unless a target
            joint is within ``params.merge_snap_px`` of it (then that joint).
            The dropped part is taken as displayed: over a posed target it is
            mapped into the rest space of the target bone it lands on.
        offset : [dx, dy], optional
            Move ``part`` by this many canvas pixels (in ``view``) before merging.
        view : dict, optional

        Returns
        -------
        The index of the merged part (it replaces ``target``; ``part`` is removed).
        """
        t = time.perf_counter()
        i = self._part_index(part, "merge part")
        j = self._part_index(target, "merge target")
        if i == j:
            raise InputError("cannot merge a part with itself", "merge")
        shift = np.zeros(3) if offset is None else self._canvas_shift(offset, view, "merge")
        if snap is not None and not isinstance(snap, dict):
            raise InputError("snap must be an object like {\"joint\": 0, \"target_joint\": 3}", "merge snap")
        moved = self._dropped_in_rest(i, j, shift)
        merged, msrc = merge_parts(moved, self.parts[j], snap or {}, self.params, snap_radius=self.merge_snap_radius)
        parts = [p for k, p in enumerate(self.parts) if k not in (i, j)]
        idx = j if j < i else j - 1
        parts.insert(idx, merged)
        off = self._bone_offsets()
        glob = np.concatenate([self._part_bones(j), self._part_bones(i)])  # merge_parts' bones: target's, then part's
        merged_src = np.where(msrc >= 0, glob[np.maximum(msrc, 0)], -1)
        src = [np.arange(off[k], off[k + 1]) for k in range(len(self.parts)) if k not in (i, j)]
        src.insert(idx, merged_src)
        op = {"op": "merge", "part": i, "target": j}
        if snap:
            op["snap"] = dict(snap)
        if offset is not None:
            op["offset"] = [float(x) for x in np.asarray(offset, dtype=float).reshape(-1)]
        if view is not None:
            op["view"] = view
        self._commit(op, tuple(parts), seconds=time.perf_counter() - t, src=np.concatenate(src))
        return idx

    def _dropped_in_rest(self, i: int, j: int, shift):
        """Part ``i`` moved by ``shift`` as displayed, then into the rest space of the target ``j``'s bone it is on.

        The target is displayed posed; the dropped part is mapped back by the
        inverse transform of the target bone closest to its joints (posed),
        so it joins where it was dropped on the posed model.
        """
        off = self._bone_offsets()
        Q = self.current_pose()
        A, B = self.parts[j], self.parts[i]
        QA = Q[off[j] : off[j + 1]]
        if (QA == IDENTITY).all():
            return moved_part(B, shift)
        RA, TA = forward_kinematics(A.skeleton, QA)
        JA = posed_joints(A.skeleton, RA, TA)
        RB, TB = forward_kinematics(B.skeleton, Q[off[i] : off[i + 1]])
        JB = posed_joints(B.skeleton, RB, TB) + shift
        BE = A.skeleton.BE
        D = point_segment_distances(JB, JA[BE[:, 0]], JA[BE[:, 1]])[0]
        e = int(np.unravel_index(np.argmin(D), D.shape)[1])
        Rt = RA[e].T
        return moved_part(B, Rt @ (shift - TA[e]), R=Rt)

    def _replace_part(self, i, new_part, op, t, local_src=None):
        """Replace part ``i``; ``local_src``: the old local bone of each of its new bones (-1 new; default same)."""
        parts = list(self.parts)
        parts[i] = new_part
        off = self._bone_offsets()
        if local_src is None:
            local_src = np.arange(new_part.skeleton.n_bones)
        local_src = np.asarray(local_src, dtype=np.int64)
        src = np.concatenate([np.arange(off[i]), np.where(local_src >= 0, local_src + off[i], -1),
                              np.arange(off[i + 1], off[-1])])
        self._commit(op, tuple(parts), seconds=time.perf_counter() - t, src=src)

    def collapse_bone(self, bone: int) -> None:
        """Collapse a bone into its midpoint (its two joints become one); global weights."""
        t = time.perf_counter()
        i, b = self.locate_bone(bone, "collapse_bone")
        p = self.parts[i]
        keep = np.flatnonzero(np.arange(p.skeleton.n_bones) != b)  # collapse_edges keeps the other bones in order
        self._replace_part(i, collapse_bone(p, b), {"op": "collapse_bone", "bone": int(bone)}, t, keep)

    def split_bone(self, bone: int, t: float = 0.5) -> None:
        """Split a bone at fraction ``t`` of its length (a new joint); global weights."""
        t0 = time.perf_counter()
        i, b = self.locate_bone(bone, "split_bone")
        try:
            tt = float(t)
        except (TypeError, ValueError):
            raise InputError("t must be a number in (0, 1)", "split_bone") from None
        if not (0.0 < tt < 1.0):
            raise InputError(f"t must be in (0, 1), got {t!r}", "split_bone")
        op = {"op": "split_bone", "bone": int(bone)}
        if tt != 0.5:
            op["t"] = tt
        sk = self.parts[i].skeleton
        # the half nearer the root (the one rotating about the old bone's pivot) keeps the rotation, the other
        # half is identity, so the posed bone is unchanged; the new half is appended last
        src = np.concatenate([np.arange(sk.n_bones), [-1]])
        if sk.tree.flipped[b]:
            src[b], src[-1] = -1, b
        self._replace_part(i, split_bone(self.parts[i], b, tt), op, t0, src)

    def move_joint(self, joint: int, position, view=None) -> None:
        """Move a joint to a canvas position ``[x, y]`` (in ``view``, keeping its depth) or a world ``[x, y, z]``."""
        t0 = time.perf_counter()
        i, j = self.locate_joint(joint, "move_joint")
        try:
            pos = np.asarray(position, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise InputError("position must be [x, y] canvas pixels or [x, y, z] world", "move_joint") from None
        if pos.size not in (2, 3) or not np.isfinite(pos).all():
            raise InputError("position must be [x, y] canvas pixels or [x, y, z] world", "move_joint")
        p = self.parts[i]
        if pos.size == 2:
            R = view_rotation(view, "move_joint view")
            cur = p.skeleton.C[j]
            depth = float(cur @ R[:, 2])
            world = self.canvas.to_world(pos[None], R)[0] + depth * R[:, 2]
        else:
            world = pos
        op = {"op": "move_joint", "joint": int(joint), "position": [float(x) for x in pos]}
        if view is not None:
            op["view"] = view
        self._replace_part(i, move_joint(p, j, world), op, t0)

    def clear(self) -> bool:
        """Remove every part (undoable); returns False (and records nothing) when the model is already empty."""
        if not self.parts:
            return False
        self._commit({"op": "clear"}, ())
        return True

    def delete_part(self, part: int) -> None:
        """Remove a part (undoable); the other parts keep their pose and keys. Indices after it shift down."""
        t = time.perf_counter()
        i = self._part_index(part, "delete_part")
        off = self._bone_offsets()
        parts = self.parts[:i] + self.parts[i + 1:]
        src = np.concatenate([np.arange(off[i]), np.arange(off[i + 1], off[-1])])
        self._commit({"op": "delete_part", "part": i}, parts, seconds=time.perf_counter() - t, src=src)

    @property
    def merge_snap_radius(self) -> float:
        """World units within which a merge drop snaps to an existing joint (``SketchParams.merge_snap_px``)."""
        return self.params.merge_snap_px * self.canvas.px_scale / self.canvas.S

    def _canvas_shift(self, offset, view, op: str) -> np.ndarray:
        """World translation of ``[dx, dy]`` canvas pixels in ``view`` (errors name ``op``'s offset or view)."""
        source = f"{op} offset"
        try:
            off = np.asarray(offset, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise InputError("offset must be [dx, dy] canvas pixels", source) from None
        if off.size != 2 or not np.isfinite(off).all() or np.abs(off).max() > 1e6:
            raise InputError("offset must be [dx, dy] finite canvas pixels", source)
        R = view_rotation(view, f"{op} view")
        return R @ np.array([off[0], -off[1], 0.0]) / self.canvas.S

    def duplicate_part(self, part: int, offset=None, view=None) -> int:
        """Append a copy of a part, moved by ``offset`` canvas pixels (in ``view``); the copy keeps the pose.

        Returns the copy's index (the last part).
        """
        t = time.perf_counter()
        i = self._part_index(part, "duplicate_part")
        p = self.parts[i]
        shift = np.zeros(3) if offset is None else self._canvas_shift(offset, view, "duplicate_part")
        copy = moved_part(p, shift)
        op = {"op": "duplicate_part", "part": i}
        if offset is not None:
            op["offset"] = [float(x) for x in np.asarray(offset, dtype=float).reshape(-1)]
        if view is not None:
            op["view"] = view
        src = np.concatenate([np.arange(self._bone_offsets()[-1]), self._part_bones(i)])
        self._commit(op, self.parts + (copy,), seconds=time.perf_counter() - t, src=src)
        return len(self.parts) - 1

    def mirror_part(self, part: int, view=None, copy: bool = True) -> int:
        """Mirror a part about the view's vertical plane through the canvas centre (the world origin).

        ``copy=True`` appends the mirrored copy (the original stays; returns
        the copy's index, the last part); ``copy=False`` mirrors the part in
        place (returns its index). Triangles stay outward (their winding is
        flipped); the rotations of the mirrored bones are reflected too, so
        the mirrored part shows the mirrored pose.
        """
        t = time.perf_counter()
        i = self._part_index(part, "mirror_part")
        if not isinstance(copy, (bool, np.bool_)):
            raise InputError(f"copy must be true or false, got {copy!r}", "mirror_part")
        R = view_rotation(view, "mirror_part view")
        normal = R[:, 0]  # the camera's x axis: the plane holds the view's up and viewing directions
        mirrored = mirrored_part(self.parts[i], normal)
        op = {"op": "mirror_part", "part": i}
        if view is not None:
            op["view"] = view
        if not copy:
            op["copy"] = False
        b = int(self._bone_offsets()[-1])
        mine = self._part_bones(i)
        if copy:
            parts = self.parts + (mirrored,)
            src = np.concatenate([np.arange(b), mine])
            flip = np.arange(len(src)) >= b
            idx = len(parts) - 1
        else:
            parts = self.parts[:i] + (mirrored,) + self.parts[i + 1:]
            src = np.arange(b)
            flip = np.isin(src, mine)
            idx = i
        self._commit(op, parts, seconds=time.perf_counter() - t, src=src, flip=flip, normal=normal)
        return idx

    # ---------------------------------------------------------- animation
    @property
    def keys(self) -> list[float]:
        """The key times (seconds), sorted."""
        return [t for t, _ in self._state.keys]

    def key(self, time: float) -> None:
        """Store the current pose as the key at ``time`` seconds (replacing a key at the same time); undoable."""
        t0 = _now()
        t = check_time(time, "key")
        if not self.parts:
            raise InputError("the model is empty: add a part first", "key")
        keys = [k for k in self._state.keys if k[0] != t] + [(t, self.current_pose())]
        keys.sort(key=lambda k: k[0])
        self._commit({"op": "key", "time": t}, self.parts, seconds=_now() - t0, keys=tuple(keys))

    def unkey(self, time: float) -> None:
        """Remove the key at ``time`` seconds (an :class:`InputError` when there is none); undoable."""
        t0 = _now()
        t = check_time(time, "unkey")
        if t not in self.keys:
            raise InputError(f"there is no key at {t:g} s (keys: {', '.join(f'{k:g}' for k in self.keys) or 'none'})",
                             "unkey")
        keys = tuple(k for k in self._state.keys if k[0] != t)
        self._commit({"op": "unkey", "time": t}, self.parts, seconds=_now() - t0, keys=keys)

    def pose_at(self, time: float) -> np.ndarray:
        """The pose (b, 4) at ``time`` seconds: per-bone slerp between the neighbouring keys, clamped outside.

        Without keys it is the current pose. Pose the model with it by
        ``model.pose(model.pose_at(t), record=False)``.
        """
        t = check_time(time, "pose_at")
        keys = self._state.keys
        return pose_at(keys, t, None if keys else self.current_pose())  # the current pose only when it is the answer

    # ------------------------------------------------------------- posing
    def pose(self, rotations, method: str = "lbs", record: bool = True) -> np.ndarray:
        """Pose the model and return the posed vertices (n, 3) of the combined mesh.

        Parameters
        ----------
        rotations : (b, 4) array, or dict / list of ``[bone, [x, y, z, w]]``
            Relative bone rotations (unit quaternions, libigl convention:
            about the bone's start joint, composed down the tree). Bones not
            named keep their current rotation.
        method : {"lbs", "dqs"}
        record : bool
            Record the pose as an operation (undoable, saved).
        """
        t = time.perf_counter()
        Q = self._pose_array(rotations)
        V = self._posed(Q, method)
        if record:
            # the bones whose rotation changes (the others keep theirs on replay too)
            changed = np.flatnonzero((Q != self.current_pose()).any(axis=1))
            op = {"op": "pose", "rotations": [[int(b), [float(x) for x in Q[b]]] for b in changed]}
            if method != "lbs":
                op["method"] = method
            self._commit(op, self.parts, pose=Q, seconds=time.perf_counter() - t)
        return V

    def _pose_array(self, rotations) -> np.ndarray:
        b = sum(p.skeleton.n_bones for p in self.parts)
        if b == 0:
            raise InputError("the model is empty: add a part first", "pose")
        Q = self.current_pose().copy()
        if isinstance(rotations, dict):
            items = list(rotations.items())
        elif isinstance(rotations, np.ndarray) and rotations.ndim == 2:
            if rotations.shape != (b, 4):
                raise InputError(f"pose must be ({b}, 4) quaternions, got {rotations.shape}", "pose")
            return quat_normalize(rotations, "pose")
        else:
            try:
                items = [(r[0], r[1]) for r in rotations]
            except (TypeError, IndexError, KeyError):
                raise InputError("rotations must be a list of [bone, [x, y, z, w]]", "pose") from None
        for bone, q in items:
            try:
                k = _index(bone, "bone", "pose")
                qq = np.asarray(q, dtype=np.float64).reshape(1, 4)
            except (TypeError, ValueError):
                raise InputError("rotations must be a list of [bone, [x, y, z, w]]", "pose") from None
            if not 0 <= k < b:
                raise InputError(f"bone {bone} does not exist (the model has {b} bones)", "pose")
            Q[k] = quat_normalize(qq, "pose")[0]
        return Q

    def current_pose(self) -> np.ndarray:
        """The pose (b, 4): one relative rotation ``(x, y, z, w)`` per global bone (identity when unposed)."""
        b = sum(p.skeleton.n_bones for p in self.parts)
        Q = self._state.pose
        if Q is None or len(Q) != b:
            Q = np.tile([0.0, 0.0, 0.0, 1.0], (b, 1))
        return np.array(Q)

    def _posed(self, Q, method="lbs"):
        if method not in ("lbs", "dqs"):
            raise InputError(f"unknown skinning method {method!r}; use 'lbs' or 'dqs'", "pose")
        out = []
        off = 0
        for p in self.parts:
            b = p.skeleton.n_bones
            R, T = forward_kinematics(p.skeleton, Q[off : off + b])
            out.append((lbs if method == "lbs" else dqs)(p.mesh.V, p.W, R, T))
            off += b
        return np.vstack(out)

    def posed_vertices(self, method: str = "lbs") -> np.ndarray:
        """Vertices (n, 3) of the combined mesh in the current pose (``"lbs"`` or ``"dqs"``)."""
        return self._posed(self.current_pose(), method)

    def posed_joints(self) -> np.ndarray:
        """Joints (k, 3) of the combined skeleton in the current pose (each moves with the bone reaching it)."""
        Q = self.current_pose()
        out = []
        off = 0
        for p in self.parts:
            b = p.skeleton.n_bones
            R, T = forward_kinematics(p.skeleton, Q[off : off + b])
            out.append(posed_joints(p.skeleton, R, T))
            off += b
        return np.vstack(out) if out else np.zeros((0, 3))

    # ------------------------------------------------------------- replay
    def apply(self, op: dict, source="operation"):
        """Apply one session-file operation object (see docs/sketch.md and :data:`OPERATIONS`).

        The object is checked first (a known ``"op"``, its required fields,
        no unknown field); errors name ``source``. Returns what the editing
        method returns.
        """
        if not isinstance(op, dict) or "op" not in op:
            raise InputError('an operation must be an object with an "op" field', source)
        name = op["op"]
        if name not in OPERATIONS:
            raise InputError(f"unknown operation {name!r}; expected one of {', '.join(OPERATIONS)}", source)
        required, optional, run = OPERATIONS[name]
        missing = required - op.keys()
        if missing:
            raise InputError(f"{name} needs field(s) {', '.join(sorted(missing))}", source)
        extra = op.keys() - required - optional - {"op"}
        if extra:
            raise InputError(f"{name} has unknown field(s) {', '.join(sorted(extra))}", source)
        try:
            return run(self, op)
        except InputError as err:
            raise InputError(err.reason if err.source is None else str(err), source) from None

    # --------------------------------------------------------------- I/O
    def to_session(self) -> dict:
        """The session object (version, canvas, operation log) that replays into this model."""
        return {"version": SESSION_VERSION, "canvas": [self.canvas.width, self.canvas.height], "operations": self.operations}

    def to_glb(self, path=None, posed: bool = False, animation: bool = True):
        """Write the rigged model as a binary glTF (mesh, skin, weights); returns the bytes if ``path`` is None.

        Parameters
        ----------
        path : str, Path or binary file object, optional
            Output file (written atomically) or open file
            (:func:`rigkit.io.gltf.write_glb`); ``None`` returns the GLB bytes.
        posed : bool
            ``False``: the rest pose. ``True``: the current pose baked in: the
            mesh is :meth:`posed_vertices` (LBS) and the joints are
            :meth:`posed_joints`, so the file's rest pose is the posed model
            (same weights).
        animation : bool
            With keys (:meth:`key`) and ``posed=False``: one glTF animation,
            one ``LINEAR`` rotation channel per animated bone node, the key
            times in seconds (a glTF node's rotation is local to its parent,
            which for ``write_glb``'s layout is exactly our relative bone
            rotation). A posed file has no animation (its rest pose is
            already posed).
        """
        rig = self.rig
        mesh, skel = rig.mesh, rig.skeleton
        anim = None
        if posed:
            mesh = Mesh(self.posed_vertices(), mesh.F, check_degenerate=False)
            skel = Skeleton(self.posed_joints(), skel.BE)
        elif animation and self._state.keys:
            anim = ([t for t, _ in self._state.keys], np.array([Q for _, Q in self._state.keys]))
        if path is None:
            buf = io.BytesIO()
            write_glb(buf, mesh, skeleton=skel, W=rig.W, animation=anim)
            return buf.getvalue()
        write_glb(path, mesh, skeleton=skel, W=rig.W, animation=anim)
        return None

    def to_obj(self, path=None, posed: bool = True):
        """Write the combined mesh as OBJ (atomically), in the current pose (LBS) or ``posed=False`` at rest.

        Returns the OBJ text if ``path`` is None.
        """
        mesh = self.mesh
        V = self.posed_vertices() if posed else mesh.V
        if path is None:
            buf = io.StringIO()
            write_mesh(buf, mesh, V, format="obj")
            return buf.getvalue()
        write_mesh(path, mesh, V, format="obj")
        return None

    def to_dict(self, weights: bool = True) -> dict:
        """JSON-serialisable snapshot: per part vertices, faces, joints, bones (and weights)."""
        out = {"canvas": [self.canvas.width, self.canvas.height], "parts": []}
        for p in self.parts:
            d = {
                "V": p.mesh.V.round(6).tolist(),
                "F": p.mesh.F.tolist(),
                "C": p.skeleton.C.round(6).tolist(),
                "BE": p.skeleton.BE.tolist(),
            }
            if weights:
                d["W"] = p.W.round(6).tolist()
            out["parts"].append(d)
        out["pose"] = self.current_pose().tolist() if self.parts else []
        return out

    def stats(self) -> dict:
        """Final-model numbers: vertices, faces, bones, closed, manifold, iou, laplacian, per-op times."""
        parts = self.parts
        if not parts:
            return {"vertices": 0, "faces": 0, "bones": 0, "parts": 0, "operations": self.timings}
        ious = [silhouette_iou(p.mesh.V, p.mesh.F, p.outline, p.view) for p in parts if p.outline is not None]
        return {
            "parts": len(parts),
            "vertices": int(sum(p.mesh.n_vertices for p in parts)),
            "faces": int(sum(p.mesh.n_faces for p in parts)),
            "bones": int(sum(p.skeleton.n_bones for p in parts)),
            "closed": bool(all(p.mesh.is_closed for p in parts)),
            "manifold": bool(all(p.mesh.is_edge_manifold for p in parts)),
            "iou": float(np.mean(ious)) if ious else None,
            "laplacian": float(np.mean([mean_laplacian(p.mesh.V, p.mesh.F) for p in parts])),
            "operations": [dict(t) for t in self.timings],
        }


def _index(x, kind: str, source) -> int:
    """A JSON integer index (not a string, a boolean or a float), or :class:`InputError`."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, np.integer)):
        raise InputError(f"{kind} must be an integer, got {x!r}", source)
    return int(x)


def _stroke_list(stroke, source):
    try:
        arr = np.asarray(stroke, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError("stroke must be a list of [x, y] number pairs", source) from None
    if arr.ndim != 2 or arr.shape[1] != 2 or not np.isfinite(arr).all():
        raise InputError(f"stroke must be a list of finite [x, y] pairs, got shape {arr.shape}", source)
    return [[float(x), float(y)] for x, y in arr]


def _volume(mesh: Mesh) -> float:
    V, F = mesh.V, mesh.F
    return float(np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6.0)


#: The session-file operations: name -> (required fields, optional fields, how to apply one to a model).
#: The table of docs/sketch.md; :meth:`RiggedModel.apply` validates and dispatches through it.
OPERATIONS = {
    "add_part": ({"stroke"}, {"view"}, lambda m, op: m.add_part(op["stroke"], view=op.get("view"))),
    "cut": ({"stroke"}, {"view", "keep"}, lambda m, op: m.cut(op["stroke"], view=op.get("view"), keep=op.get("keep", "both"))),
    "merge": ({"part", "target"}, {"offset", "snap", "view"},
              lambda m, op: m.merge(op["part"], op["target"], snap=op.get("snap"), offset=op.get("offset"), view=op.get("view"))),
    "collapse_bone": ({"bone"}, set(), lambda m, op: m.collapse_bone(op["bone"])),
    "split_bone": ({"bone"}, {"t"}, lambda m, op: m.split_bone(op["bone"], op.get("t", 0.5))),
    "move_joint": ({"joint", "position"}, {"view"}, lambda m, op: m.move_joint(op["joint"], op["position"], view=op.get("view"))),
    "pose": ({"rotations"}, {"method"}, lambda m, op: m.pose(op["rotations"], method=op.get("method", "lbs"))),
    "import_rig": ({"V", "F", "C", "BE"}, {"W"}, lambda m, op: m.add_rig(*import_rig_arrays(op))),
    "clear": (set(), set(), lambda m, _op: m.clear()),
    "delete_part": ({"part"}, set(), lambda m, op: m.delete_part(op["part"])),
    "duplicate_part": ({"part"}, {"offset", "view"},
                       lambda m, op: m.duplicate_part(op["part"], offset=op.get("offset"), view=op.get("view"))),
    "mirror_part": ({"part"}, {"view", "copy"},
                    lambda m, op: m.mirror_part(op["part"], view=op.get("view"), copy=op.get("copy", True))),
    "key": ({"time"}, set(), lambda m, op: m.key(op["time"])),
    "unkey": ({"time"}, set(), lambda m, op: m.unkey(op["time"])),
}
