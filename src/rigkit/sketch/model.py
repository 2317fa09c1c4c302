"""``RiggedModel``: an always-rigged model built from sketched strokes.

Coordinates
-----------
Strokes are canvas pixels ``(x, y)`` with y pointing down. A view is a camera
orientation (orthographic); the default front view looks along world ``-z``
with canvas right = world ``+x`` and canvas up = world ``+y``. A canvas point
maps to the camera plane through the world origin as

``u = (x - width / 2) / S``, ``v = -(y - height / 2) / S``, ``S = max(width, height) / 2``,

and to the world as ``R @ (u, v, 0)`` with ``R`` the view's world-from-camera
rotation (identity for the front view). So the front view maps canvas
``(x, y)`` to world ``((x - w/2)/S, -(y - h/2)/S, 0)``: the canvas spans
``[-1, 1]`` along its longer side. Inflated parts are symmetric about that
plane (depth along the view direction).

Parameters in pixels (isodistance 10, remeshing length 10) are *reference
pixels* of a 800 x 600 canvas (diagonal 1000) and scale with the canvas
diagonal.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.skeleton import Skeleton

SESSION_VERSION = 1
REFERENCE_DIAGONAL = 1000.0


@dataclass(frozen=True)
class SketchParams:
    """Parameters of part creation and editing (RigMesh's defaults, reference pixels).

    Attributes
    ----------
    isodistance : float
        Arc length between resampled stroke points (10 px).
    laplacian_iterations, laplacian_rate : int, float
        Topological Laplacian smoothing of the chordal axis and of the lifted
        surface (10 iterations, rate 0.5).
    smoothing_factor : int
        Smoothing iterations of the inflated heights (away from the rim) and
        near a cut or merge seam (5).
    remesh_iterations : int
        Botsch-Kobbelt isotropic remeshing iterations (3), used when
        ``remesher == "botsch"``.
    remesh_length : float
        Target edge length (10 px).
    remesher : str
        ``"profile"`` (default): the interior samples are laid out at the
        remeshing length on the lifted surface (profile warp plus relaxation
        with exact re-projection), which gives near-isotropic triangles in a
        few milliseconds; ``"botsch"``: in addition run ``remesh_botsch``
        (slower: about 0.2 s for 5k faces).
    prune, spur, dp, contract : float
        Skeleton simplification thresholds (multiples of the local radius,
        see :mod:`rigkit.sketch.skeletonize`).
    """

    isodistance: float = 10.0
    laplacian_iterations: int = 10
    laplacian_rate: float = 0.5
    smoothing_factor: int = 5
    remesh_iterations: int = 3
    remesh_length: float = 10.0
    remesher: str = "profile"
    prune: float = 1.1
    spur: float = 2.0
    dp: float = 0.5
    contract: float = 1.0


# ----------------------------------------------------------------------- views
def view_rotation(view, source="view") -> np.ndarray:
    """World-from-camera rotation (3, 3) of a view.

    ``view`` is ``None`` (front), ``{"quat": [x, y, z, w]}`` (camera
    orientation, as three.js' ``camera.quaternion``) or ``{"yaw": deg,
    "pitch": deg}`` (orbit about world ``y``, then about the camera's ``x``).
    """
    if view is None:
        return np.eye(3)
    if not isinstance(view, dict):
        raise InputError("view must be an object with 'quat' or 'yaw'/'pitch'", source)
    if "quat" in view:
        from rigkit.skinning.deform import quat_normalize, quat_to_matrix

        q = quat_normalize(np.asarray([view["quat"]], dtype=np.float64).reshape(1, 4), source)
        return quat_to_matrix(q)[0]
    try:
        yaw = np.deg2rad(float(view.get("yaw", 0.0)))
        pitch = np.deg2rad(float(view.get("pitch", 0.0)))
    except (TypeError, ValueError):
        raise InputError("view yaw/pitch must be numbers (degrees)", source) from None
    if not (np.isfinite(yaw) and np.isfinite(pitch)):
        raise InputError("view yaw/pitch must be finite", source)
    cy, sy, cp, sp_ = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rx = np.array([[1, 0, 0], [0, cp, -sp_], [0, sp_, cp]])
    return Ry @ Rx


@dataclass(frozen=True)
class Canvas:
    """Canvas size and the pixel <-> world mapping."""

    width: float = 800.0
    height: float = 600.0

    @property
    def S(self) -> float:
        return max(self.width, self.height) / 2.0

    @property
    def px_scale(self) -> float:
        """Canvas pixels per reference pixel."""
        return float(np.hypot(self.width, self.height)) / REFERENCE_DIAGONAL

    def to_camera(self, P) -> np.ndarray:
        """Canvas points (n, 2) -> camera-plane points (n, 2) in canvas pixels, y up, centred."""
        P = np.asarray(P, dtype=np.float64)
        return np.stack([P[:, 0] - self.width / 2.0, -(P[:, 1] - self.height / 2.0)], axis=1)

    def to_world(self, P, R=None) -> np.ndarray:
        Q = self.to_camera(P) / self.S
        X = np.column_stack([Q, np.zeros(len(Q))])
        return X if R is None else X @ R.T


# ----------------------------------------------------------------------- parts
@dataclass(frozen=True, eq=False)
class Part:
    """One rigged piece of the model.

    Attributes
    ----------
    mesh : Mesh
        Closed manifold genus-0 surface (world coordinates).
    skeleton : Skeleton
        A tree of bones inside the mesh.
    W : (n, b) float array
        Weights, rows summing to one.
    outline : (k, 3) float array or None
        The stroke polygon in world coordinates (for the IoU), while the part
        is as it was drawn (dropped by cut and merge).
    view : (3, 3) float array
        The view it was drawn in.
    """

    mesh: Mesh
    skeleton: Skeleton
    W: np.ndarray
    outline: np.ndarray | None = None
    view: np.ndarray = field(default_factory=lambda: np.eye(3))

    def __post_init__(self):
        from rigkit.core.rig import check_weights

        W = check_weights(self.W, self.mesh.n_vertices, self.skeleton.n_bones)
        W.setflags(write=False)
        object.__setattr__(self, "W", W)


def _weights(V, F, C, BE):
    """Bone heat (the core's :func:`rigkit.skinning.heat.heat_weights`), tiny weights pruned."""
    from rigkit.skinning.heat import heat_weights
    from rigkit.sketch.weights import prune

    res = heat_weights(Mesh(V, F, check_degenerate=False), Skeleton(C, BE))
    return prune(np.asarray(res.W))


def build_part(stroke, canvas: Canvas, view=None, params: SketchParams = SketchParams(), source="stroke", timings=None):
    """A rigged part from a closed stroke (canvas pixels).

    Parameters
    ----------
    stroke : (n, 2) array-like
        Closed stroke in canvas pixels, y down.
    canvas : Canvas
    view : dict or None
        View the stroke was drawn in (see :func:`view_rotation`).
    params : SketchParams
    source : str
        Name used in error messages.
    timings : dict, optional
        Filled with per-stage seconds.

    Returns
    -------
    Part
    """
    from rigkit.sketch.chordal_axis import chordal_axis
    from rigkit.sketch.contour import parse_stroke, prepare_outline
    from rigkit.sketch.inflate import InflateParams, inflate
    from rigkit.sketch.skeletonize import SkeletonParams, skeleton_from_axis

    t = {} if timings is None else timings
    t0 = time.perf_counter()
    R = view_rotation(view, f"{source} view")
    P = parse_stroke(stroke, source)
    k = canvas.px_scale
    spacing = params.isodistance * k
    outline = prepare_outline(canvas.to_camera(P), spacing, source)
    t1 = time.perf_counter()
    axis = chordal_axis(outline.P, params.laplacian_iterations, params.laplacian_rate)
    t2 = time.perf_counter()
    ip = InflateParams(
        laplacian_iterations=params.laplacian_iterations,
        laplacian_rate=params.laplacian_rate,
        height_smoothing=params.smoothing_factor,
        remesh_iterations=params.remesh_iterations if params.remesher == "botsch" else 0,
        remesh_length=params.remesh_length,
    )
    V, F = inflate(axis, spacing * params.remesh_length / params.isodistance, ip, scale=k)
    t3 = time.perf_counter()
    C2, BE = skeleton_from_axis(axis, SkeletonParams(params.prune, params.spur, params.dp, params.contract))
    S = canvas.S
    V = (V / S) @ R.T
    C = np.column_stack([C2 / S, np.zeros(len(C2))]) @ R.T
    from rigkit.sketch.inflate import _closed_manifold

    if not _closed_manifold(F, len(V)):  # cannot happen by construction; never hand out a broken part
        raise RuntimeError("inflation produced a surface that is not closed and manifold")
    mesh = Mesh(V, F, source=source)
    skel = Skeleton(C, BE)
    t4 = time.perf_counter()
    W = _weights(mesh.V, mesh.F, skel.C, skel.BE)
    if (np.bincount(np.argmax(W, axis=1), minlength=skel.n_bones) < 3).any():
        from rigkit.sketch.skeleton_edit import drop_idle_bones

        C2, BE2, W = drop_idle_bones(mesh.V, mesh.F, skel.C, skel.BE, W, weights=_weights)
        skel = Skeleton(C2, BE2)
    t5 = time.perf_counter()
    t.update(outline=t1 - t0, chordal_axis=t2 - t1, inflate=t3 - t2, skeleton=t4 - t3, weights=t5 - t4)
    raw = np.column_stack([outline.raw / S, np.zeros(len(outline.raw))]) @ R.T
    return Part(mesh=mesh, skeleton=skel, W=W, outline=raw, view=R)


# ----------------------------------------------------------------------- model
@dataclass(frozen=True, eq=False)
class _State:
    parts: tuple
    pose: np.ndarray | None = None  # (b, 4) quaternions of the combined skeleton


class RiggedModel:
    """A sketched model that is always fully rigged (mesh, skeleton tree, weights).

    Every editing method validates its input and either applies the
    operation completely or raises :class:`InputError` leaving the model
    unchanged. Each applied operation is recorded (as its session-file JSON
    object) so that :meth:`undo`, :meth:`redo`, :meth:`save` and
    :meth:`load` work on the operation log.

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
    def mesh(self) -> Mesh:
        V, F, *_ = self._combined()
        return Mesh(V, F, check_degenerate=False)

    @property
    def skeleton(self) -> Skeleton:
        _, _, C, BE, _ = self._combined()
        return Skeleton(C, BE)

    @property
    def W(self) -> np.ndarray:
        return self._combined()[4]

    def locate_bone(self, bone: int, source="bone"):
        """(part index, local bone index) of a global bone index."""
        return self._locate("bone", bone, [p.skeleton.n_bones for p in self.parts], source)

    def locate_joint(self, joint: int, source="joint"):
        """(part index, local joint index) of a global joint index."""
        return self._locate("joint", joint, [p.skeleton.n_joints for p in self.parts], source)

    @staticmethod
    def _locate(kind: str, index, sizes: list, source):
        try:
            k = int(index)
        except (TypeError, ValueError):
            raise InputError(f"{kind} must be an integer, got {index!r}", source) from None
        off = 0
        for i, size in enumerate(sizes):
            if off <= k < off + size:
                return i, k - off
            off += size
        raise InputError(f"{kind} {index} does not exist (the model has {off} {kind}s)", source)

    def _part_index(self, part, source):
        try:
            i = int(part)
        except (TypeError, ValueError):
            raise InputError(f"part must be an integer, got {part!r}", source) from None
        if not 0 <= i < len(self.parts):
            raise InputError(f"part {part} does not exist (the model has {len(self.parts)} parts)", source)
        return i

    # --------------------------------------------------------- op plumbing
    def _commit(self, op: dict, parts: tuple, pose=None, seconds: float = 0.0):
        self._undo.append((self._state, op))
        self._redo.clear()
        self._state = _State(parts=tuple(parts), pose=pose)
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
        self._commit(op, self.parts + (part,), seconds=time.perf_counter() - t)
        return len(self.parts) - 1

    def add_rig(self, mesh, skeleton, W=None) -> int:
        """Import an existing rigged mesh as one more part; returns its part index.

        Parameters
        ----------
        mesh : Mesh
            A closed, edge-manifold triangle mesh in world coordinates (the
            model's world: the canvas spans ``[-1, 1]`` along its longer side).
            Only its vertices and triangles are kept.
        skeleton : Skeleton
            A tree: at least one bone, connected, no cycles, no point handles.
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
            Open or non-manifold mesh, a skeleton that is not a tree, weights of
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
        part, op = import_rig_part(mesh, skeleton, W)
        self._commit(op, self.parts + (part,), seconds=time.perf_counter() - t)
        return len(self.parts) - 1

    def cut(self, stroke, view=None, keep: str = "both") -> list[int]:
        """Cut parts with the plane through a stroke line, extruded along the view direction.

        Parameters
        ----------
        stroke : [[x, y], [x, y], ...]
            Canvas points; the line through the first and last point cuts.
        view : dict or None
        keep : {"both", "larger", "smaller"}
            Keep both pieces as parts (default), or only one of them.

        Returns
        -------
        The indices of the parts that were cut (before the cut).
        """
        from rigkit.sketch.cut import cut_part, cutting_plane

        t = time.perf_counter()
        if keep not in ("both", "larger", "smaller"):
            raise InputError(f"keep must be 'both', 'larger' or 'smaller', got {keep!r}", "cut")
        stroke_list = _stroke_list(stroke, "cut stroke")
        R = view_rotation(view, "cut view")
        plane = cutting_plane(stroke_list, self.canvas, R)
        new_parts = []
        hit = []
        for i, p in enumerate(self.parts):
            pieces = cut_part(p, plane, self.params, self.canvas)
            if pieces is None:
                new_parts.append(p)
                continue
            hit.append(i)
            if keep == "both":
                new_parts.extend(pieces)
            else:
                vol = [_volume(q.mesh) for q in pieces]
                k = int(np.argmax(vol)) if keep == "larger" else int(np.argmin(vol))
                new_parts.append(pieces[k])
        if not hit:
            raise InputError("the cut misses the model: its line crosses no part", "cut stroke")
        op = {"op": "cut", "stroke": stroke_list}
        if view is not None:
            op["view"] = view
        if keep != "both":
            op["keep"] = keep
        self._commit(op, tuple(new_parts), seconds=time.perf_counter() - t)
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
            ``target``. Missing entries are chosen automatically (the closest
            pair; a point inside a target bone splits that bone).
        offset : [dx, dy], optional
            Move ``part`` by this many canvas pixels (in ``view``) before merging.
        view : dict, optional

        Returns
        -------
        The index of the merged part (it replaces ``target``; ``part`` is removed).
        """
        from rigkit.sketch.merge import merge_parts

        t = time.perf_counter()
        i = self._part_index(part, "merge part")
        j = self._part_index(target, "merge target")
        if i == j:
            raise InputError("cannot merge a part with itself", "merge")
        shift = np.zeros(3)
        if offset is not None:
            try:
                off = np.asarray(offset, dtype=np.float64).reshape(-1)
            except (TypeError, ValueError):
                raise InputError("offset must be [dx, dy] canvas pixels", "merge offset") from None
            if off.size != 2 or not np.isfinite(off).all():
                raise InputError("offset must be [dx, dy] canvas pixels", "merge offset")
            R = view_rotation(view, "merge view")
            shift = R @ np.array([off[0], -off[1], 0.0]) / self.canvas.S
        if snap is not None and not isinstance(snap, dict):
            raise InputError("snap must be an object like {\"joint\": 0, \"target_joint\": 3}", "merge snap")
        merged = merge_parts(self.parts[i], self.parts[j], shift, snap or {}, self.params, self.canvas)
        parts = [p for k, p in enumerate(self.parts) if k not in (i, j)]
        idx = j if j < i else j - 1
        parts.insert(idx, merged)
        op = {"op": "merge", "part": i, "target": j}
        if snap:
            op["snap"] = dict(snap)
        if offset is not None:
            op["offset"] = [float(x) for x in np.asarray(offset, dtype=float).reshape(-1)]
        if view is not None:
            op["view"] = view
        self._commit(op, tuple(parts), seconds=time.perf_counter() - t)
        return idx

    def _replace_part(self, i, new_part, op, t):
        parts = list(self.parts)
        parts[i] = new_part
        self._commit(op, tuple(parts), seconds=time.perf_counter() - t)

    def collapse_bone(self, bone: int) -> None:
        """Collapse a bone into its midpoint (its two joints become one); global weights."""
        from rigkit.sketch.skeleton_edit import collapse_bone

        t = time.perf_counter()
        i, b = self.locate_bone(bone, "collapse_bone")
        p = self.parts[i]
        self._replace_part(i, collapse_bone(p, b), {"op": "collapse_bone", "bone": int(bone)}, t)

    def split_bone(self, bone: int, t: float = 0.5) -> None:
        """Split a bone at fraction ``t`` of its length (a new joint); global weights."""
        from rigkit.sketch.skeleton_edit import split_bone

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
        self._replace_part(i, split_bone(self.parts[i], b, tt), op, t0)

    def move_joint(self, joint: int, position, view=None) -> None:
        """Move a joint to a canvas position ``[x, y]`` (in ``view``, keeping its depth) or a world ``[x, y, z]``."""
        from rigkit.sketch.skeleton_edit import move_joint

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
            op = {"op": "pose", "rotations": [[int(b), [float(x) for x in Q[b]]] for b in range(len(Q)) if not np.allclose(Q[b], [0, 0, 0, 1])]}
            if method != "lbs":
                op["method"] = method
            self._commit(op, self.parts, pose=Q, seconds=time.perf_counter() - t)
        return V

    def _pose_array(self, rotations) -> np.ndarray:
        from rigkit.skinning.deform import quat_normalize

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
                k = int(bone)
                qq = np.asarray(q, dtype=np.float64).reshape(1, 4)
            except (TypeError, ValueError):
                raise InputError("rotations must be a list of [bone, [x, y, z, w]]", "pose") from None
            if not 0 <= k < b:
                raise InputError(f"bone {bone} does not exist (the model has {b} bones)", "pose")
            Q[k] = quat_normalize(qq, "pose")[0]
        return Q

    def current_pose(self) -> np.ndarray:
        b = sum(p.skeleton.n_bones for p in self.parts)
        Q = self._state.pose
        if Q is None or len(Q) != b:
            Q = np.tile([0.0, 0.0, 0.0, 1.0], (b, 1))
        return np.array(Q)

    def _posed(self, Q, method="lbs"):
        from rigkit.skinning.deform import dqs, forward_kinematics, lbs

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
        return self._posed(self.current_pose(), method)

    # ------------------------------------------------------------- replay
    def apply(self, op: dict, source="operation"):
        """Apply one session-file operation object (see docs/sketch.md)."""
        from rigkit.sketch.session import apply_operation

        return apply_operation(self, op, source)

    # --------------------------------------------------------------- I/O
    def to_session(self) -> dict:
        return {"version": SESSION_VERSION, "canvas": [self.canvas.width, self.canvas.height], "operations": self.operations}

    def save(self, path) -> None:
        """Write the session (canvas and operation log) as JSON, atomically."""
        from rigkit.io.atomic import write_text_atomic
        from rigkit.sketch.session import dumps_session

        write_text_atomic(path, dumps_session(self.to_session()))

    @classmethod
    def load(cls, path, params: SketchParams = SketchParams()) -> "RiggedModel":
        """Replay a session file (see :func:`rigkit.sketch.session.load_session`)."""
        from rigkit.sketch.session import load_session

        return load_session(path, params)

    def to_glb(self, path=None, posed: bool = False):
        """Write the rigged model as a binary glTF (mesh, skin, weights); returns the bytes if ``path`` is None."""
        from rigkit.io.gltf import write_glb

        V, F, C, BE, W = self._combined()
        mesh = Mesh(V, F, check_degenerate=False)
        skel = Skeleton(C, BE)
        if path is None:
            import tempfile
            from pathlib import Path

            with tempfile.TemporaryDirectory() as d:
                p = Path(d) / "model.glb"
                write_glb(p, mesh, skeleton=skel, W=W)
                return p.read_bytes()
        write_glb(path, mesh, skeleton=skel, W=W)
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
        from rigkit.sketch.metrics import mean_laplacian, silhouette_iou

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


def import_rig_part(mesh, skeleton, W=None, source="import_rig"):
    """Validate an imported rig; returns ``(Part, operation)`` (see :meth:`RiggedModel.add_rig`)."""
    from rigkit.core.rig import check_weights

    if not isinstance(mesh, Mesh):
        raise InputError(f"add_rig needs a rigkit Mesh, got {type(mesh).__name__}", source)
    if not isinstance(skeleton, Skeleton):
        raise InputError(f"add_rig needs a rigkit Skeleton, got {type(skeleton).__name__}", source)
    mesh.require_closed_manifold(f"{source} mesh")
    mesh = Mesh(mesh.V, mesh.F, source=mesh.source or source)  # triangles only, as replay rebuilds it
    if skeleton.n_bones == 0:
        raise InputError("the imported skeleton has no bones", source)
    tree = skeleton.tree
    if len(tree.cycle_bones):
        raise InputError(f"the imported skeleton has a cycle (bone {int(tree.cycle_bones[0])}); a part's skeleton must be a tree",
                         source)
    if len(tree.root_joints) != 1:
        raise InputError(f"the imported skeleton has {len(tree.root_joints)} separate pieces; a part's skeleton must be one tree",
                         source)
    if len(skeleton.point_handles):
        raise InputError(f"the imported skeleton has point handles (joints {skeleton.point_handles.tolist()[:5]} are on no bone)",
                         source)
    skeleton = Skeleton(skeleton.C, skeleton.BE, skeleton.names, source=skeleton.source)
    if W is None:
        from rigkit.skinning.heat import heat_weights

        W = heat_weights(mesh, skeleton).W
    Wraw = check_weights(W, mesh.n_vertices, skeleton.n_bones, f"{source} weights").copy()
    Wn = np.clip(Wraw, 0.0, None)
    s = Wn.sum(axis=1, keepdims=True)
    if (s <= 0).any():
        k = int(np.argmax(s[:, 0] <= 0))
        raise InputError(f"vertex {k} has no positive weight (rows must have a positive sum)", f"{source} weights")
    part = Part(mesh=mesh, skeleton=skeleton, W=Wn / s)
    op = {"op": "import_rig", "V": mesh.V.tolist(), "F": mesh.F.tolist(), "C": skeleton.C.tolist(),
          "BE": skeleton.BE.tolist(), "W": Wraw.tolist()}
    return part, op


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


def part_with(part: Part, **kw) -> Part:
    return replace(part, **kw)
