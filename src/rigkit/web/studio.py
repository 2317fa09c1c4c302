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
#: most operations replayed from an uploaded session file
MAX_SESSION_OPERATIONS = 1000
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
    """The camera a stroke was drawn in, checked; None means the default front view.

    Fields (all optional): ``canvas`` ``[w, h]`` pixels of the page's canvas;
    ``quat`` ``[x, y, z, w]`` the camera orientation (three.js
    ``camera.quaternion``; identity looks along world -z); ``target``
    ``[x, y, z]`` the world point at the canvas centre; ``scale`` canvas pixels
    per world unit (orthographic camera).
    """
    if x is None:
        return None
    if not isinstance(x, dict):
        raise RequestError("view must be an object", "view")
    unknown = set(x) - {"canvas", "quat", "target", "scale"}
    if unknown:
        raise RequestError(f"view has unknown fields {sorted(unknown)}", "view")
    out = {}
    if "canvas" in x:
        c = _vec(x["canvas"], "view.canvas", 2)
        if not ((1 <= c) & (c <= MAX_CANVAS)).all():
            raise RequestError(f"view.canvas sides must be in 1..{MAX_CANVAS}", "view.canvas")
        out["canvas"] = c
    if "quat" in x:
        q = _vec(x["quat"], "view.quat", 4)
        n = float(np.linalg.norm(q))
        if not n > 1e-6:
            raise RequestError("view.quat must be a non-zero quaternion", "view.quat")
        out["quat"] = q / n
    if "target" in x:
        out["target"] = _vec(x["target"], "view.target", 3)
    if "scale" in x:
        sc = _num(x["scale"], "view.scale")
        if not sc > 0:
            raise RequestError("view.scale must be positive", "view.scale")
        out["scale"] = sc
    return out


def _fields(req: dict, allowed: set, op: str):
    extra = set(req) - allowed - {"op"}
    if extra:
        raise RequestError(f"{op}: unknown fields {sorted(extra)}", op)


def _b64(a, dtype) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype=dtype).tobytes()).decode("ascii")


# ----------------------------------------------------------------- views
def _rotation(q) -> np.ndarray:
    from rigkit.skinning.deform import quat_to_matrix

    return quat_to_matrix(np.asarray(q, dtype=np.float64).reshape(1, 4))[0]


class PageView:
    """Maps the page's canvas pixels (any zoom, pan, orbit) to the library's canvas pixels.

    The library's canvas (``RiggedModel.canvas``, fixed per model) maps a pixel
    to the camera plane through the world origin, ``S = max(w, h) / 2`` pixels
    per world unit. The page's orthographic camera may be zoomed and panned:
    a page pixel is first placed in the world (on the plane through
    ``view.target`` facing the camera), then expressed in the library's pixels
    of the same camera orientation. Depth along the view direction is dropped,
    exactly as the library's projection does.
    """

    def __init__(self, v: dict | None, canvas):
        v = v or {}
        self.q = v.get("quat")
        self.R = np.eye(3) if self.q is None else _rotation(self.q)
        self.page = v.get("canvas", np.array([canvas.width, canvas.height], dtype=float))
        self.scale = float(v.get("scale", canvas.S))
        self.target = v.get("target", np.zeros(3))
        self.canvas = canvas

    @property
    def library_view(self) -> dict | None:
        """The view as the library takes it (None for the front view)."""
        if self.q is None or np.allclose(self.R, np.eye(3), atol=1e-9):
            return None
        return {"quat": [round(float(x), 9) for x in self.q]}

    def to_library(self, P: np.ndarray) -> np.ndarray:
        """(n, 2) page pixels -> (n, 2) library canvas pixels."""
        right, up = self.R[:, 0], self.R[:, 1]
        u = (P[:, 0] - self.page[0] / 2) / self.scale + float(self.target @ right)
        v = (self.page[1] / 2 - P[:, 1]) / self.scale + float(self.target @ up)
        c = self.canvas
        return np.stack([u * c.S + c.width / 2, c.height / 2 - v * c.S], axis=1)

    def offset_to_library(self, d: np.ndarray) -> list:
        """A world displacement -> ``[dx, dy]`` library canvas pixels in this view (its in-plane part)."""
        c = self.canvas
        return [float(d @ self.R[:, 0]) * c.S, -float(d @ self.R[:, 1]) * c.S]


# ---------------------------------------------------------------- studio
class Studio:
    """A session's model with a lock, validated operations and JSON state.

    Parameters
    ----------
    model_factory : callable, optional
        Makes an empty model (default: ``rigkit.sketch.model.RiggedModel()``,
        an 800 x 600 library canvas; the page's own canvas and camera are
        mapped onto it by :class:`PageView`).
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
        self._redo_depth = 0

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
            if op == "undo":
                self._redo_depth += 1
            elif op == "redo":
                self._redo_depth -= 1
            else:
                self._redo_depth = 0
            self.rev += 1
            return self.state()

    def _view(self, req) -> PageView:
        return PageView(view(req.get("view")), self.model.canvas)

    def _op_add_part(self, req):
        _fields(req, {"stroke", "view"}, "add_part")
        P = points(req.get("stroke"), "stroke", 3)
        pv = self._view(req)
        Q = np.round(pv.to_library(P), 3)
        self.model.add_part(Q.tolist(), view=pv.library_view)

    def _op_cut(self, req):
        _fields(req, {"stroke", "view"}, "cut")
        P = points(req.get("stroke"), "stroke", 2)
        pv = self._view(req)
        self.model.cut(np.round(pv.to_library(P), 3).tolist(), view=pv.library_view)

    def _op_merge(self, req):
        _fields(req, {"part", "target", "offset", "snap", "view"}, "merge")
        n = max(self.n_parts - 1, 0)
        part = _int(req.get("part"), "part", 0, n)
        target = _int(req.get("target"), "target", 0, n)
        if part == target:
            raise RequestError("part and target must be different parts", "merge")
        kw = {}
        pv = self._view(req)
        if req.get("offset") is not None:
            kw["offset"] = pv.offset_to_library(_vec(req["offset"], "offset", 3))
            kw["view"] = pv.library_view
        if req.get("snap") is not None:
            kw["snap"] = self._snap(req["snap"], part, target)
        self.model.merge(part, target, **kw)

    def _snap(self, x, part, target) -> dict:
        """``{"joint": j, "target_joint": k}`` with global joint indices -> local to each part."""
        if not isinstance(x, dict) or set(x) - {"joint", "target_joint"}:
            raise RequestError('snap must be {"joint": j, "target_joint": k} (model joint indices)', "snap")
        out = {}
        for key, p in (("joint", part), ("target_joint", target)):
            if key in x:
                j = _int(x[key], f"snap.{key}", 0, max(self.n_joints - 1, 0))
                i, local = self.model.locate_joint(j, f"snap.{key}")
                if i != p:
                    raise RequestError(f"snap.{key} {j} is not a joint of part {p}", "snap")
                out[key] = local
        return out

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
        if b == 0:
            raise RequestError("the model has no bones to pose: draw a part first", "rotations")
        if not isinstance(x, list) or len(x) != b:
            raise RequestError(f"rotations must be a list of {b} quaternions [x, y, z, w]", "rotations")
        Q = np.array([_vec(q, f"rotations[{i}]", 4) for i, q in enumerate(x)]).reshape(b, 4)
        norm = np.linalg.norm(Q, axis=1)
        if (norm < 1e-6).any():
            raise RequestError("rotations must be non-zero quaternions", "rotations")
        return Q / norm[:, None]

    # ............................................................... files
    def glb(self) -> bytes:
        with self.lock:
            if not self.n_parts:
                raise RequestError("the model is empty: draw a part first", "export")
            return self.model.to_glb()

    def session_json(self) -> str:
        """The session file (canvas and operation log) as JSON text."""
        with self.lock:
            from rigkit.sketch.session import dumps_session

            return dumps_session(self.model.to_session())

    def load_session(self, text: str) -> dict:
        """Replace the model by a replayed session file (JSON text); unchanged on error."""
        try:
            data = json.loads(text)
        except ValueError as exc:
            raise RequestError(f"session file is not valid JSON ({exc})", "session") from None
        ops = data.get("operations") if isinstance(data, dict) else None
        if isinstance(ops, list) and len(ops) > MAX_SESSION_OPERATIONS:
            raise RequestError(f"session file has {len(ops)} operations; at most {MAX_SESSION_OPERATIONS} are replayed",
                               "session")
        new = replay_session(data)  # a new model: the current one is untouched on error
        with self.lock:
            self.model = new
            self._redo_depth = 0
            self.rev += 1
            return self.state()

    def import_glb(self, data: bytes) -> dict:
        """Replace the model by a skinned GLB (mesh, skin joints, weights)."""
        from rigkit.io.gltf import read_glb

        with tempfile.TemporaryDirectory(prefix="rigkit-web-") as d:
            path = Path(d) / "import.glb"  # a name chosen here, never by the client
            path.write_bytes(data)
            g = read_glb(path)
        from rigkit.core.mesh import Mesh

        mesh = Mesh(g.V, g.F, source="import.glb")
        if not len(g.bone_names):
            raise RequestError("the GLB has no skin: import an OBJ with a TGF skeleton instead", "import")
        skel = skeleton_from_glb(g.bone_heads, g.bone_parents, mesh, "import.glb", g.W, g.bone_tails)
        return self._import(mesh, skel, g.W)

    def import_obj_tgf(self, obj: str, tgf: str | None) -> dict:
        """Replace the model by an OBJ mesh and a TGF skeleton (bone heat weights)."""
        from rigkit.io import read_mesh, read_tgf

        if not tgf:
            raise RequestError("an OBJ import needs its TGF skeleton too", "import")
        with tempfile.TemporaryDirectory(prefix="rigkit-web-") as d:
            p = Path(d) / "import.obj"  # names chosen here, never by the client
            p.write_text(obj)
            mesh = read_mesh(p)
            q = Path(d) / "import.tgf"
            q.write_text(tgf)
            skel = read_tgf(q)
        return self._import(mesh, skel, None)

    def _import(self, mesh, skel, W) -> dict:
        new = self._factory()  # a new model: the current one is untouched on error
        for m, s, w in split_rig(mesh, skel, W):
            new.add_rig(m, s, w)
        with self.lock:
            self.model = new
            self._redo_depth = 0
            self.rev += 1
            return self.state()

    # ............................................................... state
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
        """The model as compact JSON (see the module doc); ``posed`` adds the CPU-posed positions."""
        m = self.model
        parts = m.parts
        out = {
            "rev": self.rev,
            "op_ms": round(self.last_op_ms, 2),
            "can_undo": len(m.operations) > 0,
            "can_redo": self._redo_depth > 0,
            "mesh": None,
            "skeleton": None,
            "skin": None,
            "parts": [],
            "pose": None,
        }
        if not parts:
            return out
        mesh, skel, W = m.mesh, m.skeleton, m.W
        nv = [p.mesh.n_vertices for p in parts]
        nj = [p.skeleton.n_joints for p in parts]
        nb = [p.skeleton.n_bones for p in parts]
        jo, bo = np.concatenate([[0], np.cumsum(nj)]), np.concatenate([[0], np.cumsum(nb)])
        out["mesh"] = {
            "n_vertices": mesh.n_vertices,
            "n_faces": mesh.n_faces,
            "closed": bool(all(p.mesh.is_closed for p in parts)),
            "manifold": bool(all(p.mesh.is_edge_manifold for p in parts)),
            "position": _b64(mesh.V, "<f4"),
            "index": _b64(mesh.F, "<u4"),
            "part": _b64(np.repeat(np.arange(len(parts)), nv), "<u2"),
        }
        out["parts"] = [
            {"id": i, "vertices": nv[i], "joints": list(range(int(jo[i]), int(jo[i + 1]))),
             "bones": list(range(int(bo[i]), int(bo[i + 1])))}
            for i in range(len(parts))
        ]
        tree = skel.tree
        out["skeleton"] = {
            "joints": np.round(skel.C, 6).tolist(),
            "bones": tree.BE.tolist(),
            "parents": tree.P.tolist(),
            "names": list(skel.names),
        }
        from rigkit.io.gltf import skin_influences

        idx, w, _ = skin_influences(mesh, skel, W)
        out["skin"] = {"index": _b64(idx, "<u2"), "weight": _b64(w, "<f4")}
        out["pose"] = np.asarray(m.current_pose(), dtype=float).round(7).tolist()
        if posed:
            out["posed_position"] = _b64(m.posed_vertices(), "<f4")
        return out


def skeleton_from_glb(heads, parents, mesh, source, W=None, tails=None):
    """The skeleton of a glTF skin: one bone per skin joint node, from its head to its tail.

    Parameters
    ----------
    heads, parents : (b, 3), (b,) arrays
        :attr:`rigkit.io.gltf.GlbData.bone_heads` / ``bone_parents``.
    mesh : Mesh
        The skinned mesh (for tail estimates).
    source : str
        Name used in error messages.
    W : (n, b) array, optional
        The file's weights (for tail estimates).
    tails : (b, 3) array, optional
        The bones' end points (:attr:`~rigkit.io.gltf.GlbData.bone_tails`,
        exact for files written by :func:`rigkit.io.gltf.write_glb`). Without
        them, a bone ends at its first child's head and a leaf bone's tip is
        estimated (:func:`rigkit.io.gltf.estimate_bone_tails`).

    Returns
    -------
    Skeleton
        Bones in the skin's order (so the file's weights apply unchanged);
        heads and tails closer than ``1e-9`` of the mesh's diagonal are one
        joint, numbered in order of first appearance.
    """
    from rigkit.core.skeleton import Skeleton
    from rigkit.io.gltf import estimate_bone_tails

    heads = np.asarray(heads, dtype=np.float64).reshape(-1, 3)
    b = len(heads)
    if tails is None:
        tails = estimate_bone_tails(heads, parents, mesh.V, W)
    tails = np.asarray(tails, dtype=np.float64).reshape(b, 3)
    tol = 1e-9 * max(mesh.bbox_diagonal, 1e-300)
    P = np.empty((2 * b, 3))
    P[0::2], P[1::2] = heads, tails
    # coincident points (within tol, transitively) are one joint
    from scipy.spatial import cKDTree

    pairs = cKDTree(P).query_pairs(tol, output_type="ndarray") if b else np.zeros((0, 2), int)
    label = np.arange(2 * b)
    if len(pairs):
        from scipy.sparse import coo_matrix
        from scipy.sparse.csgraph import connected_components

        A = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(2 * b, 2 * b))
        label = connected_components(A, directed=False)[1]
    _, first, inv = np.unique(label, return_index=True, return_inverse=True)
    order = np.argsort(first)  # joints numbered by first appearance
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    C = P[first[order]]
    BE = rank[inv].reshape(b, 2)
    return Skeleton(C, BE, source=source)


def split_rig(mesh, skeleton, W=None):
    """Split a rig whose skeleton is a forest into one rig per tree (a model exported with several parts).

    Each connected piece of the mesh goes to the skeleton tree carrying most
    of its weight (without weights: the tree with the joint nearest to the
    piece's centroid). Returns ``[(mesh, skeleton, W), ...]``, the input
    itself when the skeleton is one tree or the pieces cannot be matched one
    tree each (:meth:`RiggedModel.add_rig` then explains what is wrong).
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    from rigkit.core.mesh import Mesh
    from rigkit.core.skeleton import Skeleton

    BE = skeleton.BE
    nj = skeleton.n_joints
    if skeleton.n_bones == 0:
        return [(mesh, skeleton, W)]
    A = coo_matrix((np.ones(len(BE)), (BE[:, 0], BE[:, 1])), shape=(nj, nj))
    k, joint_tree = connected_components(A, directed=False)
    used = np.zeros(nj, bool)
    used[BE.ravel()] = True
    if k - int((~used).sum()) <= 1 or len(skeleton.tree.cycle_bones):
        return [(mesh, skeleton, W)]
    bone_tree = joint_tree[BE[:, 0]]
    trees = np.unique(bone_tree)
    F, n = mesh.F, mesh.n_vertices
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]]])
    _, vert_piece = connected_components(coo_matrix((np.ones(len(E)), (E[:, 0], E[:, 1])), shape=(n, n)), directed=False)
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
        s = Skeleton(skeleton.C[jkeep], jmap[BE[bkeep]], [nm for nm, b in zip(skeleton.names, bkeep) if b], skeleton.source)
        out.append((m, s, None if W is None else np.asarray(W)[vkeep][:, bkeep]))
    return out


def replay_session(data):
    """A new model replayed from a session object (:func:`rigkit.sketch.session.replay`)."""
    from rigkit.sketch.session import replay

    return replay(data, source="session file")
