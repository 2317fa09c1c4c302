"""One browser session's model: request validation and compact state updates.

:class:`Studio` wraps a :class:`rigkit.sketch.model.RiggedModel`. Every
request the server receives is first checked here, field by field (types,
sizes, ranges, finiteness), and only then handed to the library; the library's
own :class:`~rigkit.core.errors.InputError` checks come second. A request that
fails either way leaves the model as it was (the library's operations are
transactional; this module also never mutates anything before validation).

Arrays go to the browser as base64 strings of little-endian typed arrays
(``Float32Array`` positions, ``Uint32Array`` triangles, ``Uint16Array`` /
``Float32Array`` skin influences, 4 per vertex), which three.js uses directly
for a GPU-skinned ``SkinnedMesh``.
"""

from __future__ import annotations

import base64
import json
import math
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

from rigkit.core.errors import InputError

#: most points accepted in one stroke
MAX_STROKE_POINTS = 5000
#: largest canvas side, in pixels
MAX_CANVAS = 8192
#: largest coordinate accepted anywhere (pixels or model units)
MAX_COORD = 1e6
#: the model operations a client may request through ``POST /api/op``
OPS = ("add_part", "cut", "merge", "collapse_bone", "split_bone", "move_joint", "pose", "undo", "redo", "clear")


# ----------------------------------------------------------------- validation
class RequestError(InputError):
    """A request that is malformed before it reaches the library (HTTP 400/422)."""


def _num(x, name: str) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise RequestError(f"{name} must be a number", name)
    v = float(x)
    if not math.isfinite(v) or abs(v) > MAX_COORD:
        raise RequestError(f"{name} must be a finite number of magnitude at most {MAX_COORD:g}", name)
    return v


def _int(x, name: str, lo: int, hi: int) -> int:
    if isinstance(x, bool) or not isinstance(x, int):
        raise RequestError(f"{name} must be an integer", name)
    if not lo <= x <= hi:
        raise RequestError(f"{name} must be in {lo}..{hi}, got {x}", name)
    return int(x)


def _vec(x, name: str, n: int) -> np.ndarray:
    if not isinstance(x, (list, tuple)) or len(x) != n:
        raise RequestError(f"{name} must be a list of {n} numbers", name)
    return np.array([_num(v, f"{name}[{i}]") for i, v in enumerate(x)])


def points(x, name: str = "stroke", min_n: int = 2, max_n: int = MAX_STROKE_POINTS) -> np.ndarray:
    """A list of ``[x, y]`` number pairs as an (n, 2) array, or :class:`RequestError`."""
    if not isinstance(x, list):
        raise RequestError(f"{name} must be a list of [x, y] points", name)
    if not min_n <= len(x) <= max_n:
        raise RequestError(f"{name} must have {min_n}..{max_n} points, got {len(x)}", name)
    for i, p in enumerate(x):
        if (not isinstance(p, (list, tuple)) or len(p) != 2
                or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in p)):
            raise RequestError(f"{name}[{i}] must be a pair of numbers [x, y]", name)
    P = np.asarray(x, dtype=np.float64)
    if not np.isfinite(P).all() or np.abs(P).max() > MAX_COORD:
        raise RequestError(f"{name} has non-finite or huge coordinates", name)
    return P


def view(x) -> dict | None:
    """The camera a stroke was drawn in (see :func:`view_frame`), checked; None for the default front view.

    Fields: ``canvas`` ``[w, h]`` pixels; ``eye``, ``target``, ``up`` 3-vectors;
    ``scale`` pixels per model unit (orthographic camera).
    """
    if x is None:
        return None
    if not isinstance(x, dict):
        raise RequestError("view must be an object", "view")
    unknown = set(x) - {"canvas", "eye", "target", "up", "scale"}
    if unknown:
        raise RequestError(f"view has unknown fields {sorted(unknown)}", "view")
    out = {}
    if "canvas" in x:
        c = _vec(x["canvas"], "view.canvas", 2)
        if not ((1 <= c) & (c <= MAX_CANVAS)).all():
            raise RequestError(f"view.canvas sides must be in 1..{MAX_CANVAS}", "view.canvas")
        out["canvas"] = c
    for k in ("eye", "target", "up"):
        if k in x:
            out[k] = _vec(x[k], f"view.{k}", 3)
    if "scale" in x:
        s = _num(x["scale"], "view.scale")
        if not s > 0:
            raise RequestError("view.scale must be positive", "view.scale")
        out["scale"] = s
    return out


def _fields(req: dict, allowed: set, op: str):
    extra = set(req) - allowed - {"op"}
    if extra:
        raise RequestError(f"{op}: unknown fields {sorted(extra)}", op)


def _b64(a, dtype) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype=dtype).tobytes()).decode("ascii")


# --------------------------------------------------------------------- studio
class Studio:
    """A session's model with a lock, validated operations and JSON state.

    Parameters
    ----------
    model_factory : callable, optional
        Makes an empty model (default: ``rigkit.sketch.model.RiggedModel()``).
    """

    def __init__(self, model_factory=None):
        if model_factory is None:
            from rigkit.sketch.model import RiggedModel

            model_factory = RiggedModel
        self._factory = model_factory
        self.model = model_factory()
        self.lock = threading.Lock()
        self.rev = 0
        self.last_op_ms = 0.0
        self.busy: str = ""

    # .................................................................. ops
    def apply(self, req) -> dict:
        """Validate one operation request and apply it; returns :meth:`state`.

        Raises :class:`InputError` (model unchanged) on a bad request.
        """
        if not isinstance(req, dict):
            raise RequestError("request body must be a JSON object", "body")
        op = req.get("op")
        if op not in OPS:
            raise RequestError(f"op must be one of {', '.join(OPS)}; got {op!r}", "op")
        call = getattr(self, f"_op_{op}")
        with self.lock:
            self.busy = op
            t = time.perf_counter()
            try:
                call(req)
            finally:
                self.busy = ""
            self.last_op_ms = 1e3 * (time.perf_counter() - t)
            self.rev += 1
            return self.state()

    def _op_add_part(self, req):
        _fields(req, {"stroke", "view"}, "add_part")
        P = points(req.get("stroke"), "stroke", 3)
        self.model.add_part(P.tolist(), view=view(req.get("view")))

    def _op_cut(self, req):
        _fields(req, {"stroke", "view"}, "cut")
        P = points(req.get("stroke"), "stroke", 2)
        self.model.cut(P.tolist(), view=view(req.get("view")))

    def _op_merge(self, req):
        _fields(req, {"part", "target", "offset", "snap"}, "merge")
        n = max(self.n_parts - 1, 0)
        part = _int(req.get("part"), "part", 0, n)
        target = _int(req.get("target"), "target", 0, n)
        kw = {}
        if req.get("offset") is not None:
            kw["offset"] = _vec(req["offset"], "offset", 3).tolist()
        if req.get("snap") is not None:
            kw["snap"] = _snap(req["snap"])
        self.model.merge(part, target, **kw)

    def _op_collapse_bone(self, req):
        _fields(req, {"bone"}, "collapse_bone")
        self.model.collapse_bone(_int(req.get("bone"), "bone", 0, max(self.n_bones - 1, 0)))

    def _op_split_bone(self, req):
        _fields(req, {"bone", "t"}, "split_bone")
        bone = _int(req.get("bone"), "bone", 0, max(self.n_bones - 1, 0))
        t = 0.5 if req.get("t") is None else _num(req["t"], "t")
        if not 0.0 < t < 1.0:
            raise RequestError("t must be strictly between 0 and 1", "t")
        self.model.split_bone(bone, t)

    def _op_move_joint(self, req):
        _fields(req, {"joint", "position"}, "move_joint")
        j = _int(req.get("joint"), "joint", 0, max(self.n_joints - 1, 0))
        self.model.move_joint(j, _vec(req.get("position"), "position", 3).tolist())

    def _op_pose(self, req):
        _fields(req, {"rotations"}, "pose")
        self.model.pose(self.rotations(req.get("rotations")))

    def _op_undo(self, req):
        _fields(req, set(), "undo")
        if not self.model.undo():
            raise RequestError("nothing to undo", "undo")

    def _op_redo(self, req):
        _fields(req, set(), "redo")
        if not self.model.redo():
            raise RequestError("nothing to redo", "redo")

    def _op_clear(self, req):
        _fields(req, set(), "clear")
        self.model = self._factory()

    def rotations(self, x) -> np.ndarray:
        """Per-bone unit quaternions ``(x, y, z, w)``, checked against the model's bone count."""
        b = self.n_bones
        if not isinstance(x, list) or len(x) != b:
            raise RequestError(f"rotations must be a list of {b} quaternions [x, y, z, w]", "rotations")
        Q = np.array([_vec(q, f"rotations[{i}]", 4) for i, q in enumerate(x)]).reshape(b, 4)
        norm = np.linalg.norm(Q, axis=1) if b else np.zeros(0)
        if b and (norm < 1e-6).any():
            raise RequestError("rotations must be non-zero quaternions", "rotations")
        return Q / norm[:, None] if b else Q

    # ............................................................... files
    def glb(self) -> bytes:
        with self.lock:
            if self.mesh is None:
                raise RequestError("the model is empty: draw a part first", "export")
            return self.model.to_glb()

    def session_json(self) -> str:
        with self.lock, tempfile.TemporaryDirectory(prefix="rigkit-web-") as d:
            path = Path(d) / "session.json"  # a name chosen here, never by the client
            self.model.save(path)
            return path.read_text()

    def load_session(self, text: str) -> dict:
        """Replace the model by a saved session (JSON text); unchanged on error."""
        try:
            json.loads(text)
        except ValueError as exc:
            raise RequestError(f"session file is not valid JSON ({exc})", "session") from None
        with tempfile.TemporaryDirectory(prefix="rigkit-web-") as d:
            path = Path(d) / "session.json"
            path.write_text(text)
            new = _load_model(self._factory, path)
        with self.lock:
            self.model = new
            self.rev += 1
            return self.state()

    def import_glb(self, data: bytes) -> dict:
        from rigkit.io.gltf import read_glb

        with tempfile.TemporaryDirectory(prefix="rigkit-web-") as d:
            path = Path(d) / "import.glb"
            path.write_bytes(data)
            g = read_glb(path)
        from rigkit.core.mesh import Mesh
        from rigkit.core.skeleton import Skeleton

        mesh = Mesh(g.V, g.F, source="import.glb")
        skel = None
        if len(g.bone_names):
            skel = _skeleton_from_heads(g.bone_heads, g.bone_parents, mesh, g.bone_names)
        return self._import(mesh, skel)

    def import_obj_tgf(self, obj: str, tgf: str | None) -> dict:
        from rigkit.io import read_mesh, read_tgf

        with tempfile.TemporaryDirectory(prefix="rigkit-web-") as d:
            p = Path(d) / "import.obj"
            p.write_text(obj)
            mesh = read_mesh(p)
            skel = None
            if tgf:
                q = Path(d) / "import.tgf"
                q.write_text(tgf)
                skel = read_tgf(q)
        return self._import(mesh, skel)

    def _import(self, mesh, skel) -> dict:
        new = self._factory()
        if not hasattr(new, "import_rig"):
            raise RequestError("this version of the sketch library cannot import meshes", "import")
        new.import_rig(mesh, skel)
        with self.lock:
            self.model = new
            self.rev += 1
            return self.state()

    # ............................................................... state
    @property
    def mesh(self):
        return getattr(self.model, "mesh", None)

    @property
    def skeleton(self):
        return getattr(self.model, "skeleton", None)

    @property
    def n_bones(self) -> int:
        s = self.skeleton
        return 0 if s is None else s.n_bones

    @property
    def n_joints(self) -> int:
        s = self.skeleton
        return 0 if s is None else s.n_joints

    @property
    def n_parts(self) -> int:
        return len(getattr(self.model, "parts", ()) or ())

    def state(self, posed: bool = False) -> dict:
        """The model as compact JSON (see the module doc); ``posed`` adds posed positions."""
        m = self.model
        out = {
            "rev": self.rev,
            "op_ms": round(self.last_op_ms, 2),
            "can_undo": bool(_call(m, "can_undo", False)),
            "can_redo": bool(_call(m, "can_redo", False)),
            "mesh": None,
            "skeleton": None,
            "skin": None,
            "parts": [],
            "pose": None,
        }
        mesh = self.mesh
        if mesh is None:
            return out
        out["mesh"] = {
            "n_vertices": mesh.n_vertices,
            "n_faces": mesh.n_faces,
            "closed": bool(mesh.is_closed),
            "manifold": bool(mesh.is_edge_manifold),
            "position": _b64(mesh.V, "<f4"),
            "index": _b64(mesh.F, "<u4"),
        }
        labels = getattr(m, "vertex_part", None)
        if labels is not None:
            out["mesh"]["part"] = _b64(np.asarray(labels), "<u2")
        out["parts"] = _parts(m)
        skel = self.skeleton
        W = getattr(m, "W", None)
        if skel is not None and skel.n_bones:
            tree = skel.tree
            out["skeleton"] = {
                "joints": np.round(skel.C, 6).tolist(),
                "bones": tree.BE.tolist(),
                "parents": tree.P.tolist(),
                "names": list(skel.names),
            }
            if W is not None:
                from rigkit.io.gltf import skin_influences

                idx, w, _ = skin_influences(mesh, skel, W)
                out["skin"] = {"index": _b64(idx, "<u2"), "weight": _b64(w, "<f4")}
            Q = getattr(m, "rotations", None)
            if Q is not None:
                out["pose"] = np.asarray(Q, dtype=float).round(7).tolist()
            if posed:
                out["posed_position"] = _b64(self.posed_vertices(), "<f4")
        return out

    def posed_vertices(self) -> np.ndarray:
        """The mesh posed by the current rotations (what the browser shows, on the CPU)."""
        m = self.model
        f = getattr(m, "posed_vertices", None)
        if callable(f):
            return np.asarray(f())
        from rigkit.skinning.deform import pose_vertices

        return pose_vertices(m.mesh.V, m.W, m.skeleton, m.rotations, method="lbs")


def _call(obj, name, default):
    v = getattr(obj, name, default)
    return v() if callable(v) else v


def _parts(m) -> list:
    parts = getattr(m, "parts", None) or []
    out = []
    for i, p in enumerate(parts):
        d = {"id": i}
        for k in ("name", "bones", "joints"):
            v = getattr(p, k, None) if not isinstance(p, dict) else p.get(k)
            if v is not None:
                d[k] = np.asarray(v).tolist() if not isinstance(v, str) else v
        out.append(d)
    return out


def _snap(x):
    if isinstance(x, dict):
        allowed = {"joint", "bone", "t"}
        if set(x) - allowed:
            raise RequestError(f"snap has unknown fields {sorted(set(x) - allowed)}", "snap")
        out = {}
        if "joint" in x:
            out["joint"] = _int(x["joint"], "snap.joint", 0, 1 << 20)
        if "bone" in x:
            out["bone"] = _int(x["bone"], "snap.bone", 0, 1 << 20)
        if "t" in x:
            out["t"] = _num(x["t"], "snap.t")
        return out
    if isinstance(x, bool):
        return x
    raise RequestError("snap must be an object like {\"joint\": 3} or a boolean", "snap")


def _load_model(factory, path):
    cls = factory if isinstance(factory, type) else type(factory())
    load = getattr(cls, "load", None)
    if load is None:
        raise RequestError("this version of the sketch library cannot load sessions", "session")
    return load(path)


def _skeleton_from_heads(heads, parents, mesh, names):
    """A joint/bone skeleton from a glTF skin: one bone per parent-child node pair, tips for leaves."""
    from rigkit.core.skeleton import Skeleton

    heads = np.asarray(heads, dtype=np.float64)
    parents = np.asarray(parents, dtype=np.int64)
    b = len(heads)
    BE = [(int(p), i) for i, p in enumerate(parents) if p >= 0]
    C = list(heads)
    has_child = np.zeros(b, bool)
    has_child[parents[parents >= 0]] = True
    for i in np.flatnonzero(~has_child):  # leaf nodes: a bone towards the farthest vertex they would pull
        d = mesh.V - heads[i]
        tip = heads[i] + 0.5 * d[np.argmax(np.einsum("ij,ij->i", d, d))]
        C.append(tip)
        BE.append((int(i), len(C) - 1))
    return Skeleton(np.asarray(C), np.asarray(BE, dtype=np.int64).reshape(-1, 2), source="import.glb")
