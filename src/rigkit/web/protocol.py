"""The studio's wire protocol: endpoints, operations, limits, errors, the state's JSON, and request validation.

This module is the one source of truth for what goes over the wire between
the browser and ``rigkit serve``: the server builds its routes from
:data:`ENDPOINTS`, the studio validates every operation against
:data:`OPERATIONS` (:func:`parse_op`) and answers with :func:`encode_state`,
and ``docs/web-api.md`` documents the same tables (a test checks that the
page and these structures agree).

Arrays go to the browser as base64 strings of little-endian typed arrays
(``Float32Array`` positions, ``Uint32Array`` triangles, ``Uint16Array`` /
``Float32Array`` skin influences, 4 per vertex), which three.js uses directly
for a GPU-skinned ``SkinnedMesh``.

Validation checks every field (types, sizes, ranges, finiteness) before the
library sees it and raises :class:`RequestError` (an
:class:`~rigkit.core.errors.InputError`, answered with HTTP 400) naming the
field; nothing is changed by a request that fails.
"""

from __future__ import annotations

import base64
import math
from dataclasses import dataclass

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.transforms import quat_to_matrix
from rigkit.io.gltf import skin_influences

# ----------------------------------------------------------------- limits
#: most points accepted in one stroke
MAX_STROKE_POINTS = 5000
#: largest canvas side, in pixels
MAX_CANVAS = 8192
#: largest coordinate accepted anywhere (pixels or model units)
MAX_COORD = 1e6
#: most operations replayed from an uploaded session file
MAX_SESSION_OPERATIONS = 1000
#: latest key time accepted, in seconds
MAX_TIME = 3600.0
#: most frames one ``GET /api/animation`` answer samples
MAX_FRAMES = 1200
#: bytes accepted in an ordinary request body (default of ``create_app(max_body=...)``)
MAX_BODY = 1 << 20
#: bytes accepted for imports and session files (default of ``create_app(max_upload=...)``)
MAX_UPLOAD = 32 << 20
#: sessions held at once; a new one beyond this is refused with 503 (default of ``max_sessions``)
MAX_SESSIONS = 64
#: seconds a session may stay idle before it is freed (default of ``idle_timeout``)
IDLE_TIMEOUT = 1800.0
#: sessions one client address may hold; beyond, its own longest-idle session is freed (``max_sessions_per_client``)
MAX_SESSIONS_PER_CLIENT = 16
#: a session used within this many seconds is never freed to make room for another (``min_idle``)
MIN_IDLE = 60.0
#: the host names (``Host`` header, without port) the studio answers to by default (``allowed_hosts``)
LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")

#: every limit by the name ``docs/web-api.md`` gives it
LIMITS = {
    "max_body": MAX_BODY,
    "max_upload": MAX_UPLOAD,
    "max_sessions": MAX_SESSIONS,
    "idle_timeout": IDLE_TIMEOUT,
    "max_stroke_points": MAX_STROKE_POINTS,
    "max_canvas": MAX_CANVAS,
    "max_coord": MAX_COORD,
    "max_session_operations": MAX_SESSION_OPERATIONS,
    "max_sessions_per_client": MAX_SESSIONS_PER_CLIENT,
    "min_idle": MIN_IDLE,
    "max_time": MAX_TIME,
    "max_frames": MAX_FRAMES,
}

# --------------------------------------------------------------- sessions
#: the cookie that names a session (HttpOnly, SameSite=Strict, set when a session is created)
COOKIE = "rigkit_session"
#: the header that names a session, in requests and in every answer
HEADER = "X-Rigkit-Session"
#: set (to ``1``) on an answer to a request that named a session the server no longer has
EXPIRED_HEADER = "X-Rigkit-Session-Expired"
#: the error of an operation sent for a session the server no longer has (409)
EXPIRED_MESSAGE = ("your session expired (no request for longer than the idle timeout) or the server restarted: "
                   "the model it held is gone; a new session has started")


# -------------------------------------------------------------- endpoints
@dataclass(frozen=True)
class Endpoint:
    """One HTTP endpoint of the studio.

    Attributes
    ----------
    name : str
        The server's handler for it.
    method, path : str
        ``path`` may carry a query (``/api/import?format=glb``); the route is
        the part before ``?``.
    body : str
        What the request body is (``""`` for none).
    answer : str
        What a successful answer is (as ``docs/web-api.md`` says it).
    upload : bool
        The body counts against ``max_upload`` instead of ``max_body``.
    session : bool
        The endpoint belongs to a session (sets the cookie and header).
    """

    name: str
    method: str
    path: str
    body: str
    answer: str
    upload: bool = False
    session: bool = True

    @property
    def route(self) -> str:
        return self.path.split("?", 1)[0]


ENDPOINTS = (
    Endpoint("index", "GET", "/", "", "the front end's page (text/html); 503 when it is not built", session=False),
    Endpoint("static", "GET", "/static/{file}", "", "the front end's built files (app.js, style.css, index.html)",
             session=False),
    Endpoint("health", "GET", "/api/health", "", '{"ok": true, "sessions": int, "static": bool} (no session)',
             session=False),
    Endpoint("model", "GET", "/api/model", "", "the state (below); with ?posed=1 also posed_position"),
    Endpoint("status", "GET", "/api/status", "", '{"busy": str, "rev": int, "sessions": int}: the operation running, if any'),
    Endpoint("op", "POST", "/api/op", "an operation (JSON, below)", "the new state"),
    Endpoint("export", "GET", "/api/export.glb", "",
             "the rigged model as binary glTF (model/gltf-binary, a download): in its rest pose with the keyframes' "
             "animation; ?posed=1 in the current pose, ?animation=0 without the animation"),
    Endpoint("export_obj", "GET", "/api/export.obj", "", "the mesh in its current pose as OBJ text (a download)"),
    Endpoint("animation", "GET", "/api/animation?fps=30", "",
             '{"keys": [s], "fps": f, "frames": n, "bones": b, "poses": base64 Float32Array (n, b, 4)}: '
             "the pose at frame i / fps, i < n, from 0 to the last key (never recorded)"),
    Endpoint("session_get", "GET", "/api/session.json", "",
             "the session file: canvas and operation log (application/json, a download)"),
    Endpoint("session_post", "POST", "/api/session.json", "a session file (JSON text, UTF-8)",
             "the new state: the model replayed from the file", upload=True),
    Endpoint("import", "POST", "/api/import?format=glb", "a skinned GLB file (raw bytes)",
             "the new state: one part per skeleton tree", upload=True),
    Endpoint("import", "POST", "/api/import?format=obj", '{"obj": str, "tgf": str}: OBJ and TGF text',
             "the new state: the mesh with bone heat weights", upload=True),
)
#: paths whose bodies count against ``max_upload``
UPLOAD_ROUTES = tuple(sorted({e.route for e in ENDPOINTS if e.upload}))

#: HTTP status codes the studio answers with, and when; errors carry ``{"error": message}``
STATUS_CODES = {
    200: "success",
    400: "a malformed request or input the library refuses (the model is unchanged)",
    403: "another site: a foreign Host, a foreign Origin, or Sec-Fetch-Site other than same-origin/none on /api/",
    404: "no such path",
    405: "a method the path does not take",
    409: "an operation for a session that expired (a new, empty session has started)",
    413: "a request body over max_body (max_upload for uploads), or one that needs more memory than the server has",
    415: "a POST whose Content-Type is not application/json, application/octet-stream or model/gltf-binary",
    500: "a bug in the server or library (the model is unchanged; no details in the answer)",
    503: "every session in use within min_idle seconds (max_sessions), or GET / before the front end is built",
}


# -------------------------------------------------------------- operations
@dataclass(frozen=True)
class Field:
    """One field of an operation request.

    Attributes
    ----------
    name : str
    kind : str
        A key of :data:`FIELD_KINDS`: how the value is checked.
    required : bool
    """

    name: str
    kind: str
    required: bool = True


#: what each kind of field must be
FIELD_KINDS = {
    "outline": f"list of 3..{MAX_STROKE_POINTS} [x, y] page pixels (a closed outline)",
    "line": f"list of 2..{MAX_STROKE_POINTS} [x, y] page pixels (first and last are used)",
    "view": "the camera the stroke was drawn in: {canvas, quat, target, scale}, each optional",
    "part": "integer, a part index of the model",
    "bone": "integer, a bone index of the model",
    "joint": "integer, a joint index of the model",
    "vec3": "[x, y, z] world units",
    "fraction": "number strictly between 0 and 1 (default 0.5)",
    "quaternions": "one [x, y, z, w] quaternion per bone of the model (non-zero; normalised)",
    "snap": '{"joint": j, "target_joint": k}: model joint indices, j of part, k of target',
    "time": f"number of seconds, 0..{MAX_TIME:g}",
    "flag": "true or false",
}

#: the operations of ``POST /api/op`` (``{"op": name, ...fields}``) and their fields
OPERATIONS = {
    "add_part": (Field("stroke", "outline"), Field("view", "view", False)),
    "cut": (Field("stroke", "line"), Field("view", "view", False)),
    "merge": (Field("part", "part"), Field("target", "part"), Field("offset", "vec3", False),
              Field("snap", "snap", False), Field("view", "view", False)),
    "collapse_bone": (Field("bone", "bone"),),
    "split_bone": (Field("bone", "bone"), Field("t", "fraction", False)),
    "move_joint": (Field("joint", "joint"), Field("position", "vec3")),
    "pose": (Field("rotations", "quaternions"),),
    "delete_part": (Field("part", "part"),),
    "duplicate_part": (Field("part", "part"), Field("offset", "vec3", False), Field("view", "view", False)),
    "mirror_part": (Field("part", "part"), Field("view", "view", False), Field("copy", "flag", False)),
    "key": (Field("time", "time"),),
    "unkey": (Field("time", "time"),),
    "undo": (),
    "redo": (),
    "clear": (),
}
#: the operation names, in the order above
OPS = tuple(OPERATIONS)


# ------------------------------------------------------------- validation
class RequestError(InputError):
    """A request that is malformed before it reaches the library (HTTP 400)."""


def number(x, name: str) -> float:
    """A finite JSON number of magnitude at most :data:`MAX_COORD`, or :class:`RequestError`.

    Examples
    --------
    >>> number(2, "t")
    2.0
    >>> number(True, "t")
    Traceback (most recent call last):
    ...
    rigkit.web.protocol.RequestError: t: t must be a number
    """
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise RequestError(f"{name} must be a number", name)
    try:
        v = float(x)
    except OverflowError:  # an integer of hundreds of digits
        v = math.inf
    if not math.isfinite(v) or abs(v) > MAX_COORD:
        raise RequestError(f"{name} must be a finite number of magnitude at most {MAX_COORD:g}", name)
    return v


def integer(x, name: str, lo: int, hi: int) -> int:
    """A JSON integer in ``lo..hi``, or :class:`RequestError`.

    Examples
    --------
    >>> integer(3, "bone", 0, 4)
    3
    >>> integer(5, "bone", 0, 4)
    Traceback (most recent call last):
    ...
    rigkit.web.protocol.RequestError: bone: bone must be in 0..4, got 5
    """
    if isinstance(x, bool) or not isinstance(x, int):
        raise RequestError(f"{name} must be an integer", name)
    if not lo <= x <= hi:
        got = str(x) if abs(x) < 10**18 else f"an integer of {len(str(abs(x)))} digits"
        raise RequestError(f"{name} must be in {lo}..{hi}, got {got}", name)
    return int(x)


def vector(x, name: str, n: int) -> np.ndarray:
    """A list of ``n`` numbers (:func:`number`) as an array, or :class:`RequestError`.

    Examples
    --------
    >>> vector([0, 1.5, 2], "position", 3).tolist()
    [0.0, 1.5, 2.0]
    """
    if not isinstance(x, (list, tuple)) or len(x) != n:
        raise RequestError(f"{name} must be a list of {n} numbers", name)
    return np.array([number(v, f"{name}[{i}]") for i, v in enumerate(x)])


def points(x, name: str = "stroke", min_n: int = 2, max_n: int = MAX_STROKE_POINTS) -> np.ndarray:
    """A list of ``[x, y]`` number pairs as an (n, 2) array, or :class:`RequestError`.

    Examples
    --------
    >>> points([[0, 0], [10, 5.5]]).tolist()
    [[0.0, 0.0], [10.0, 5.5]]
    >>> points([[0, 0]])
    Traceback (most recent call last):
    ...
    rigkit.web.protocol.RequestError: stroke: stroke must have 2..5000 points, got 1
    """
    if not isinstance(x, list):
        raise RequestError(f"{name} must be a list of [x, y] points", name)
    if not min_n <= len(x) <= max_n:
        raise RequestError(f"{name} must have {min_n}..{max_n} points, got {len(x)}", name)
    for i, p in enumerate(x):
        if (not isinstance(p, (list, tuple)) or len(p) != 2
                or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in p)):
            raise RequestError(f"{name}[{i}] must be a pair of numbers [x, y]", name)
    try:
        P = np.asarray(x, dtype=np.float64)
    except OverflowError:  # an integer of hundreds of digits
        raise RequestError(f"{name} has non-finite or huge coordinates", name) from None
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

    Examples
    --------
    >>> v = view({"canvas": [800, 600], "quat": [0, 0, 0, 2]})
    >>> v["canvas"].tolist(), v["quat"].tolist()
    ([800.0, 600.0], [0.0, 0.0, 0.0, 1.0])
    >>> view({"eye": [0, 0, 1]})
    Traceback (most recent call last):
    ...
    rigkit.web.protocol.RequestError: view: view has unknown fields ['eye']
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
        c = vector(x["canvas"], "view.canvas", 2)
        if not ((1 <= c) & (c <= MAX_CANVAS)).all():
            raise RequestError(f"view.canvas sides must be in 1..{MAX_CANVAS}", "view.canvas")
        out["canvas"] = c
    if "quat" in x:
        q = vector(x["quat"], "view.quat", 4)
        n = float(np.linalg.norm(q))
        if not n > 1e-6:
            raise RequestError("view.quat must be a non-zero quaternion", "view.quat")
        out["quat"] = q / n
    if "target" in x:
        out["target"] = vector(x["target"], "view.target", 3)
    if "scale" in x:
        sc = number(x["scale"], "view.scale")
        if not sc > 0:
            raise RequestError("view.scale must be positive", "view.scale")
        out["scale"] = sc
    return out


def quaternions(x, n_bones: int) -> np.ndarray:
    """Per-bone quaternions ``(x, y, z, w)``, checked against the bone count, normalised.

    Examples
    --------
    >>> quaternions([[0, 0, 0, 2], [0, 0, 1, 1]], 2).round(4).tolist()
    [[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.7071, 0.7071]]
    """
    if n_bones == 0:
        raise RequestError("the model has no bones to pose: draw a part first", "rotations")
    if not isinstance(x, list) or len(x) != n_bones:
        raise RequestError(f"rotations must be a list of {n_bones} quaternions [x, y, z, w]", "rotations")
    Q = np.array([vector(q, f"rotations[{i}]", 4) for i, q in enumerate(x)]).reshape(n_bones, 4)
    norm = np.linalg.norm(Q, axis=1)
    if (norm < 1e-6).any():
        raise RequestError("rotations must be non-zero quaternions", "rotations")
    return Q / norm[:, None]


def _snap(x, n_joints: int) -> dict:
    if not isinstance(x, dict) or set(x) - {"joint", "target_joint"}:
        raise RequestError('snap must be {"joint": j, "target_joint": k} (model joint indices)', "snap")
    return {key: integer(x[key], f"snap.{key}", 0, max(n_joints - 1, 0)) for key in ("joint", "target_joint")
            if key in x}


def _check(field: Field, x, counts: dict):
    kind = field.kind
    if kind == "outline":
        return points(x, field.name, 3)
    if kind == "line":
        return points(x, field.name, 2)
    if kind == "view":
        return view(x)
    if kind in ("part", "bone", "joint"):
        return integer(x, field.name, 0, max(counts[kind + "s"] - 1, 0))
    if kind == "vec3":
        return vector(x, field.name, 3)
    if kind == "fraction":
        t = number(x, field.name)
        if not 0.0 < t < 1.0:
            raise RequestError(f"{field.name} must be strictly between 0 and 1", field.name)
        return t
    if kind == "quaternions":
        return quaternions(x, counts["bones"])
    if kind == "snap":
        return _snap(x, counts["joints"])
    if kind == "time":
        t = number(x, field.name)
        if not 0.0 <= t <= MAX_TIME:
            raise RequestError(f"{field.name} must be 0..{MAX_TIME:g} seconds", field.name)
        return t
    if kind == "flag":
        if not isinstance(x, bool):
            raise RequestError(f"{field.name} must be true or false", field.name)
        return x
    raise AssertionError(f"unknown field kind {kind}")


def parse_op(req, counts: dict) -> tuple[str, dict]:
    """Validate an operation request against :data:`OPERATIONS`.

    Parameters
    ----------
    req : object
        The decoded JSON body of ``POST /api/op``.
    counts : dict
        ``{"parts": int, "bones": int, "joints": int}`` of the session's
        model (index fields are checked against them).

    Returns
    -------
    op : str
    values : dict
        The checked fields given (None for optional fields left out or
        null), as arrays and numbers.

    Raises
    ------
    RequestError
        Not an object, an unknown op, an unknown field, a missing field, or
        a field that is not what its kind says.

    Examples
    --------
    >>> op, v = parse_op({"op": "split_bone", "bone": 1}, {"parts": 1, "bones": 3, "joints": 4})
    >>> op, v
    ('split_bone', {'bone': 1, 't': None})
    >>> parse_op({"op": "split_bone", "bone": 1, "path": "/etc"}, {"parts": 1, "bones": 3, "joints": 4})
    Traceback (most recent call last):
    ...
    rigkit.web.protocol.RequestError: split_bone: split_bone: unknown fields ['path']
    """
    if not isinstance(req, dict):
        raise RequestError("request body must be a JSON object", "body")
    op = req.get("op")
    if op not in OPERATIONS:
        raise RequestError(f"op must be one of {', '.join(OPS)}; got {op!r}", "op")
    fields = OPERATIONS[op]
    extra = set(req) - {f.name for f in fields} - {"op"}
    if extra:
        raise RequestError(f"{op}: unknown fields {sorted(extra)}", op)
    values = {}
    for f in fields:
        x = req.get(f.name)
        if x is None and not f.required:
            values[f.name] = None
        else:
            values[f.name] = _check(f, x, counts)
    return op, values


# ------------------------------------------------------------------ views
class PageView:
    """Maps the page's canvas pixels (any zoom, pan, orbit) to the library's canvas pixels.

    The library's canvas (``RiggedModel.canvas``, fixed per model) maps a pixel
    to the camera plane through the world origin, ``S = max(w, h) / 2`` pixels
    per world unit. The page's orthographic camera may be zoomed and panned:
    a page pixel is first placed in the world (on the plane through
    ``view.target`` facing the camera), then expressed in the library's pixels
    of the same camera orientation. Depth along the view direction is dropped,
    exactly as the library's projection does.

    Parameters
    ----------
    v : dict or None
        A checked :func:`view`.
    canvas : rigkit.sketch.part.Canvas
        The library's canvas (``width``, ``height``, ``S``).

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> canvas = SimpleNamespace(width=800, height=600, S=400.0)
    >>> pv = PageView(view({"canvas": [400, 300], "scale": 200}), canvas)  # half the size, half the scale
    >>> pv.to_library(np.array([[200.0, 150.0], [400.0, 0.0]])).tolist()
    [[400.0, 300.0], [800.0, 0.0]]
    >>> pv.library_view is None  # the front view
    True
    """

    def __init__(self, v: dict | None, canvas):
        v = v or {}
        self.q = v.get("quat")
        self.R = np.eye(3) if self.q is None else quat_to_matrix(np.asarray(self.q, dtype=np.float64))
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


# ------------------------------------------------------------------ state
#: the fields of the state (the answer of ``GET /api/model`` and of every change)
STATE_FIELDS = {
    "rev": "int: bumped by every change of the model",
    "op_ms": "float: milliseconds the last operation took in the library",
    "can_undo": "bool",
    "can_redo": "bool",
    "mesh": "object or null (empty model): the combined mesh",
    "skeleton": "object or null: the combined skeleton",
    "skin": "object or null: 4 influences per vertex",
    "parts": "list of objects: one per part",
    "pose": "list of [x, y, z, w] per bone, or null",
    "keys": "list of the keyframes' times in seconds, sorted",
    "merge_snap": "float: world units within which a merge snaps to an existing joint (the session's SketchParams.merge_snap_px)",
    "posed_position": "base64 Float32Array (n, 3): LBS-posed positions (only with ?posed=1)",
    "notice": "str: what an import changed in the rig (skeleton pieces joined, point handles dropped; only in an import's answer, when it changed something)",
}
#: the fields of ``state.mesh``
MESH_FIELDS = {
    "n_vertices": "int",
    "n_faces": "int",
    "closed": "bool: every part is closed",
    "manifold": "bool: every part is edge-manifold",
    "position": "base64 Float32Array (n, 3)",
    "index": "base64 Uint32Array (m, 3)",
    "part": "base64 Uint16Array (n,): the part of each vertex",
}
#: the fields of ``state.skeleton``
SKELETON_FIELDS = {
    "joints": "list of [x, y, z]",
    "bones": "list of [head, tail] joint indices, bones oriented away from the root",
    "parents": "list of the parent bone of each bone, -1 for roots",
    "names": "list of str",
}
#: the fields of ``state.skin``
SKIN_FIELDS = {
    "index": "base64 Uint16Array (n, 4): bone indices",
    "weight": "base64 Float32Array (n, 4): weights, each row sums to 1",
}
#: the fields of each of ``state.parts``
PART_FIELDS = {
    "id": "int: the part's index",
    "vertices": "int: its vertex count (its vertices are consecutive in mesh.position)",
    "joints": "list of its model joint indices",
    "bones": "list of its model bone indices",
}


def b64(a, dtype) -> str:
    """An array as the base64 string of its little-endian bytes in ``dtype``.

    Examples
    --------
    >>> b64([1.0, 2.0], "<f4")
    'AACAPwAAAEA='
    """
    return base64.b64encode(np.ascontiguousarray(a, dtype=dtype).tobytes()).decode("ascii")


def encode_state(model, rev: int, op_ms: float = 0.0, posed: bool = False) -> dict:
    """The state of a :class:`~rigkit.sketch.model.RiggedModel` as the wire's JSON (:data:`STATE_FIELDS`).

    Parameters
    ----------
    model : RiggedModel
    rev : int
        The session's revision counter.
    op_ms : float
        Milliseconds of the last operation.
    posed : bool
        Add ``posed_position`` (the LBS-posed vertices).

    Returns
    -------
    dict
        JSON-serialisable.

    Examples
    --------
    >>> from rigkit.sketch.model import RiggedModel
    >>> st = encode_state(RiggedModel(), rev=0)
    >>> st["mesh"], st["can_undo"], sorted(st) == sorted(set(STATE_FIELDS) - {"posed_position", "notice"})
    (None, False, True)
    """
    m = model
    parts = m.parts
    out = {
        "rev": rev,
        "op_ms": round(op_ms, 2),
        "can_undo": m.can_undo,
        "can_redo": m.can_redo,
        "mesh": None,
        "skeleton": None,
        "skin": None,
        "parts": [],
        "pose": None,
        "keys": [float(t) for t in m.keys],
        "merge_snap": float(m.merge_snap_radius),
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
        "position": b64(mesh.V, "<f4"),
        "index": b64(mesh.F, "<u4"),
        "part": b64(np.repeat(np.arange(len(parts)), nv), "<u2"),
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
    idx, w, _ = skin_influences(mesh, skel, W)
    out["skin"] = {"index": b64(idx, "<u2"), "weight": b64(w, "<f4")}
    out["pose"] = np.asarray(m.current_pose(), dtype=float).round(7).tolist()
    if posed:
        out["posed_position"] = b64(m.posed_vertices(), "<f4")
    return out
