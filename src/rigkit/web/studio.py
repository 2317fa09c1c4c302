"""One browser session's model: validated requests become calls of the sketch library.

:class:`Studio` wraps a :class:`rigkit.sketch.model.RiggedModel`. Every
request is first checked by :mod:`rigkit.web.protocol` (types, sizes, ranges,
finiteness), and only then handed to the library; the library's own
:class:`~rigkit.core.errors.InputError` checks come second. A request that
fails either way leaves the model as it was (the library's operations are
transactional, imports and session files build a new model that replaces the
old one only when complete). Answers are :func:`rigkit.web.protocol.encode_state`.
Uploaded files are read from memory: nothing is written to disk.
"""

from __future__ import annotations

import io
import math
import threading
import time

import numpy as np

from rigkit.core.mesh import Mesh
from rigkit.core.rig import split_rig
from rigkit.io.gltf import read_glb, skeleton_from_glb
from rigkit.io.meshes import read_mesh
from rigkit.io.tgf import read_tgf
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.session import dumps_session, loads_session, replay
from rigkit.web.protocol import (
    MAX_COORD,
    MAX_FRAMES,
    MAX_SESSION_OPERATIONS,
    PageView,
    RequestError,
    b64,
    encode_state,
    parse_op,
)


def _import_notice(operations: list) -> str:
    """One sentence on what importing changed in the skeleton (``""`` when nothing), from the ops' timing records."""
    pieces = sum(op.get("connecting_bones", 0) for op in operations)
    dropped = sum(op.get("dropped_joints", 0) for op in operations)
    said = []
    if pieces:
        said.append(f"joined the skeleton's separate trees with {pieces} connecting bone{'s' * (pieces > 1)}")
    if dropped:
        said.append(f"dropped {dropped} joint{'s' * (dropped > 1)} on no bone (point handles)")
    return " and ".join(said)


def _named(data, name: str):
    """``data`` (bytes or text) as a file object called ``name``, so that errors name it."""
    f = io.BytesIO(data) if isinstance(data, bytes) else io.StringIO(data)
    f.name = name  # a name chosen here, never by the client
    return f


class Studio:
    """A session's model with a lock, validated operations and JSON state.

    Parameters
    ----------
    model_factory : callable, optional
        Makes an empty model (default: ``RiggedModel``, an 800 x 600 library
        canvas; the page's own canvas and camera are mapped onto it by
        :class:`~rigkit.web.protocol.PageView`).
    max_session_bytes : int, optional
        An import whose session file would be larger than this is refused, so
        that every session the studio saves can be loaded back (the server
        passes its ``max_upload``).
    """

    def __init__(self, model_factory=RiggedModel, max_session_bytes: int | None = None):
        self._factory = model_factory
        self.max_session_bytes = max_session_bytes
        self.model = model_factory()
        self.lock = threading.Lock()
        self.rev = 0
        self.last_op_ms = 0.0
        self.busy: str = ""

    # .................................................................. ops
    def apply(self, req) -> dict:
        """Validate one operation request and apply it; returns :meth:`state`.

        Raises :class:`~rigkit.core.errors.InputError` (model unchanged) on a bad request.
        """
        with self.lock:
            op, values = parse_op(req, {"parts": self.n_parts, "bones": self.n_bones, "joints": self.n_joints})
            self.busy = op
            t = time.perf_counter()
            handler = {"add_part": self._add_part, "cut": self._cut, "merge": self._merge,
                       "collapse_bone": self._collapse_bone, "split_bone": self._split_bone,
                       "move_joint": self._move_joint, "pose": self._pose, "undo": self._undo, "redo": self._redo,
                       "clear": self._clear, "delete_part": self._delete_part, "duplicate_part": self._duplicate_part,
                       "mirror_part": self._mirror_part, "key": self._key, "unkey": self._unkey}[op]  # one per protocol.OPERATIONS entry, its fields as arguments
            try:
                handler(**values)
            finally:
                self.busy = ""
            self.last_op_ms = 1e3 * (time.perf_counter() - t)
            self.rev += 1
            return self.state()

    def _add_part(self, stroke, view):
        pv = PageView(view, self.model.canvas)
        self.model.add_part(self._library_stroke(pv, stroke), view=pv.library_view)

    def _cut(self, stroke, view):
        pv = PageView(view, self.model.canvas)
        self.model.cut(self._library_stroke(pv, stroke), view=pv.library_view)

    @staticmethod
    def _library_stroke(pv: PageView, stroke) -> list:
        """A page stroke in library pixels, refused when the view puts it absurdly far out (a tiny view.scale)."""
        with np.errstate(over="ignore", invalid="ignore"):
            P = pv.to_library(stroke)
        if not np.isfinite(P).all() or np.abs(P).max() > MAX_COORD:
            raise RequestError(f"the stroke lies beyond {MAX_COORD:g} px of the model's canvas in this view "
                               "(is view.scale or view.target extreme?)", "view")
        return np.round(P, 3).tolist()

    def _merge(self, part, target, offset, snap, view):
        if part == target:
            raise RequestError("part and target must be different parts", "merge")
        kw = {}
        if offset is not None:
            pv = PageView(view, self.model.canvas)
            kw["offset"] = pv.offset_to_library(offset)
            kw["view"] = pv.library_view
        if snap is not None:
            kw["snap"] = self._local_snap(snap, part, target)
        self.model.merge(part, target, **kw)

    def _local_snap(self, snap: dict, part: int, target: int) -> dict:
        """Model joint indices -> the joints' indices in their parts (which must be ``part`` / ``target``)."""
        out = {}
        for key, p in (("joint", part), ("target_joint", target)):
            if key in snap:
                i, local = self.model.locate_joint(snap[key], f"snap.{key}")
                if i != p:
                    raise RequestError(f"snap.{key} {snap[key]} is not a joint of part {p}", "snap")
                out[key] = local
        return out

    def _collapse_bone(self, bone):
        self.model.collapse_bone(bone)

    def _split_bone(self, bone, t):
        self.model.split_bone(bone, 0.5 if t is None else t)

    def _move_joint(self, joint, position):
        self.model.move_joint(joint, position.tolist())

    def _pose(self, rotations):
        self.model.pose(rotations)

    def _undo(self):
        if not self.model.undo():
            raise RequestError("nothing to undo", "undo")

    def _redo(self):
        if not self.model.redo():
            raise RequestError("nothing to redo", "redo")

    def _clear(self):
        self.model.clear()  # undoable; nothing to do on an empty model

    def _delete_part(self, part):
        self.model.delete_part(part)

    def _duplicate_part(self, part, offset, view):
        kw = {}
        if offset is not None:
            pv = PageView(view, self.model.canvas)
            kw["offset"] = pv.offset_to_library(offset)
            kw["view"] = pv.library_view
        self.model.duplicate_part(part, **kw)

    def _mirror_part(self, part, view, copy):
        pv = PageView(view, self.model.canvas)
        self.model.mirror_part(part, view=pv.library_view, copy=True if copy is None else copy)

    def _key(self, time):
        self.model.key(time)

    def _unkey(self, time):
        self.model.unkey(time)

    @property
    def keys(self) -> list:
        return [float(t) for t in self.model.keys]

    # ............................................................... files
    def glb(self, posed: bool = False, animation: bool = True) -> bytes:
        """The model as GLB bytes (:meth:`RiggedModel.to_glb`): rest or current pose, with or without the animation."""
        with self.lock:
            if not self.n_parts:
                raise RequestError("the model is empty: draw a part first", "export")
            return self.model.to_glb(posed=posed, animation=animation)

    def obj(self) -> str:
        """The mesh in its current pose as OBJ text (:meth:`RiggedModel.to_obj`)."""
        with self.lock:
            if not self.n_parts:
                raise RequestError("the model is empty: draw a part first", "export")
            return self.model.to_obj(posed=True)  # no path: the OBJ text

    def animation(self, fps: float) -> dict:
        """The keyframed animation sampled at ``fps`` from 0 to the last key (:meth:`RiggedModel.pose_at`); reads only."""
        with self.lock:
            keys = self.keys
            if not keys or not self.n_bones:
                return {"keys": keys, "fps": fps, "frames": 0, "bones": self.n_bones, "poses": ""}
            n = min(MAX_FRAMES, int(math.floor(keys[-1] * fps + 1e-9)) + 1)
            Q = np.stack([self.model.pose_at(i / fps) for i in range(n)])  # per frame: a (bones, 4) slerp
            return {"keys": keys, "fps": fps, "frames": n, "bones": self.n_bones, "poses": b64(Q, "<f4")}

    def session_json(self) -> str:
        """The session file (canvas and operation log) as JSON text."""
        with self.lock:
            return dumps_session(self.model.to_session())

    def load_session(self, text: str) -> dict:
        """Replace the model by a replayed session file (JSON text); unchanged on error."""
        data = loads_session(text, "session file")
        ops = data.get("operations") if isinstance(data, dict) else None
        if isinstance(ops, list) and len(ops) > MAX_SESSION_OPERATIONS:
            raise RequestError(f"session file has {len(ops)} operations; at most {MAX_SESSION_OPERATIONS} are replayed",
                               "session")
        return self._replace(replay(data, source="session file"))  # a new model: the current one is untouched on error

    def import_glb(self, data: bytes) -> dict:
        """Replace the model by a skinned GLB (mesh, skin joints, weights)."""
        g = read_glb(_named(data, "import.glb"))
        mesh = Mesh(g.V, g.F, source="import.glb")
        if not len(g.bone_names):
            raise RequestError("the GLB has no skin: import an OBJ with a TGF skeleton instead", "import")
        skel = skeleton_from_glb(g.bone_heads, g.bone_parents, mesh, "import.glb", g.W, g.bone_tails)
        return self._import(mesh, skel, g.W)

    def import_obj_tgf(self, obj: str, tgf: str | None) -> dict:
        """Replace the model by an OBJ mesh and a TGF skeleton (bone heat weights)."""
        if not tgf:
            raise RequestError("an OBJ import needs its TGF skeleton too", "import")
        mesh = read_mesh(_named(obj, "import.obj"))
        skel = read_tgf(_named(tgf, "import.tgf"))
        return self._import(mesh, skel, None)

    def _import(self, mesh, skel, W) -> dict:
        new = self._factory()  # a new model: the current one is untouched on error
        for m, s, w in split_rig(mesh, skel, W):
            new.add_rig(m, s, w)
        if self.max_session_bytes is not None:
            size = len(dumps_session(new.to_session()).encode("utf-8"))
            if size > self.max_session_bytes:
                raise RequestError(
                    f"this import's session file would be {size / 1e6:.1f} MB, more than the {self.max_session_bytes / 1e6:.1f} MB "
                    "the studio loads back (max_upload); import a smaller mesh", "import")
        state = self._replace(new)
        notice = _import_notice(new.timings)  # the ops' records (stats() would also measure the whole mesh)
        if notice:
            state["notice"] = notice
        return state

    def _replace(self, model) -> dict:
        with self.lock:
            self.model = model
            self.rev += 1
            return self.state()

    # ............................................................... state
    @property
    def empty(self) -> bool:
        """The session holds no work: no parts and nothing to undo."""
        return not self.model.parts and not self.model.can_undo

    @property
    def n_parts(self) -> int:
        return len(self.model.parts)

    @property
    def n_bones(self) -> int:
        return int(sum(p.skeleton.n_bones for p in self.model.parts))

    @property
    def n_joints(self) -> int:
        return int(sum(p.skeleton.n_joints for p in self.model.parts))

    def state(self, posed: bool = False) -> dict:
        """The model as the wire's JSON (:func:`rigkit.web.protocol.encode_state`)."""
        return encode_state(self.model, self.rev, self.last_op_ms, posed)
