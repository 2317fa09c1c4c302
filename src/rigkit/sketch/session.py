"""Session files: a JSON log of modeling operations, replayed into a :class:`RiggedModel`.

Format (version 1)::

    {"version": 1, "canvas": [width, height], "operations": [
        {"op": "add_part", "stroke": [[x, y], ...], "view": {...}?},
        {"op": "cut", "stroke": [[x, y], [x, y]], "view": {...}?, "keep": "both"|"larger"|"smaller"?},
        {"op": "merge", "part": i, "target": j, "offset": [dx, dy]?, "snap": {"joint": a, "target_joint": b}?, "view": {...}?},
        {"op": "collapse_bone", "bone": b},
        {"op": "split_bone", "bone": b, "t": 0.5?},
        {"op": "move_joint", "joint": j, "position": [x, y] | [x, y, z], "view": {...}?},
        {"op": "pose", "rotations": [[bone, [qx, qy, qz, qw]], ...], "method": "lbs"|"dqs"?},
        {"op": "import_rig", "V": [[x, y, z], ...], "F": [[i, j, k], ...], "C": [[x, y, z], ...],
         "BE": [[a, b], ...], "W": [[w, ...], ...]?}
    ]}

See docs/sketch.md for the meaning of every field.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from rigkit.core.errors import InputError

OPS = {
    "add_part": ({"stroke"}, {"view"}),
    "cut": ({"stroke"}, {"view", "keep"}),
    "merge": ({"part", "target"}, {"offset", "snap", "view"}),
    "collapse_bone": ({"bone"}, set()),
    "split_bone": ({"bone"}, {"t"}),
    "move_joint": ({"joint", "position"}, {"view"}),
    "pose": ({"rotations"}, {"method"}),
    "import_rig": ({"V", "F", "C", "BE"}, {"W"}),
}


def apply_operation(model, op, source="operation"):
    """Validate one operation object and apply it to ``model``."""
    if not isinstance(op, dict) or "op" not in op:
        raise InputError('an operation must be an object with an "op" field', source)
    name = op["op"]
    if name not in OPS:
        raise InputError(f"unknown operation {name!r}; expected one of {', '.join(OPS)}", source)
    required, optional = OPS[name]
    missing = required - op.keys()
    if missing:
        raise InputError(f"{name} needs field(s) {', '.join(sorted(missing))}", source)
    extra = op.keys() - required - optional - {"op"}
    if extra:
        raise InputError(f"{name} has unknown field(s) {', '.join(sorted(extra))}", source)
    try:
        if name == "add_part":
            return model.add_part(op["stroke"], view=op.get("view"))
        if name == "cut":
            return model.cut(op["stroke"], view=op.get("view"), keep=op.get("keep", "both"))
        if name == "merge":
            return model.merge(op["part"], op["target"], snap=op.get("snap"), offset=op.get("offset"), view=op.get("view"))
        if name == "collapse_bone":
            return model.collapse_bone(op["bone"])
        if name == "split_bone":
            return model.split_bone(op["bone"], op.get("t", 0.5))
        if name == "move_joint":
            return model.move_joint(op["joint"], op["position"], view=op.get("view"))
        if name == "pose":
            return model.pose(op["rotations"], method=op.get("method", "lbs"))
        if name == "import_rig":
            mesh, skel, W = _import_rig_arrays(op)
            return model.add_rig(mesh, skel, W)
    except InputError as err:
        raise InputError(err.reason if err.source is None else str(err), source) from None


def _array(x, name, dtype, width=None):
    """A JSON list of number rows as a 2D array, or :class:`InputError`."""
    if not isinstance(x, list) or not x:
        raise InputError(f"import_rig {name} must be a non-empty list of rows")
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"import_rig {name} must be a list of equal-length rows of numbers") from None
    if a.ndim != 2 or (width is not None and a.shape[1] != width):
        want = f"(k, {width})" if width is not None else "(k, m)"
        raise InputError(f"import_rig {name} must have shape {want}, got {a.shape}")
    if not np.isfinite(a).all():
        raise InputError(f"import_rig {name} has non-finite numbers")
    if dtype is np.int64:
        if (a != np.round(a)).any():
            raise InputError(f"import_rig {name} must hold integers")
        a = a.astype(np.int64)
    return a


def _import_rig_arrays(op):
    """``(Mesh, Skeleton, W or None)`` from an ``import_rig`` operation object."""
    from rigkit.core.mesh import Mesh
    from rigkit.core.skeleton import Skeleton

    V = _array(op["V"], "V", np.float64, 3)
    F = _array(op["F"], "F", np.int64, 3)
    C = _array(op["C"], "C", np.float64, 3)
    BE = _array(op["BE"], "BE", np.int64, 2)
    W = None if op.get("W") is None else _array(op["W"], "W", np.float64)
    return Mesh(V, F, source="import_rig"), Skeleton(C, BE, source="import_rig"), W


def dumps_session(data: dict) -> str:
    """Session JSON text: one line per operation (large ``import_rig`` arrays stay compact)."""
    head = {k: v for k, v in data.items() if k != "operations"}
    lines = ["{" + ", ".join(f"{json.dumps(k)}: {json.dumps(v)}" for k, v in head.items()) + ', "operations": [']
    ops = data.get("operations", [])
    lines += [" " + json.dumps(op, separators=(", ", ": "), allow_nan=False) + ("," if i + 1 < len(ops) else "")
              for i, op in enumerate(ops)]
    lines.append("]}")
    return "\n".join(lines) + "\n"


def parse_session(data, source="session"):
    """Check the top level of a session object; returns (canvas, operations)."""
    if not isinstance(data, dict):
        raise InputError("a session must be a JSON object", source)
    if data.get("version") != 1:
        raise InputError(f"unsupported session version {data.get('version')!r}; this rigkit reads version 1", source)
    canvas = data.get("canvas", [800, 600])
    if not (isinstance(canvas, list) and len(canvas) == 2):
        raise InputError("canvas must be [width, height]", source)
    ops = data.get("operations")
    if not isinstance(ops, list):
        raise InputError('"operations" must be a list', source)
    return canvas, ops


def read_session(path) -> dict:
    """Read a session file's JSON (clear errors for unreadable or malformed files)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise InputError(f"cannot read session file ({exc.strerror or exc})", path) from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"malformed JSON at line {exc.lineno} column {exc.colno}: {exc.msg}", path) from None


def replay(data, params=None, source="session", timings=None):
    """A new model with every operation of a session object applied in order."""
    from rigkit.sketch.model import RiggedModel, SketchParams

    canvas, ops = parse_session(data, source)
    model = RiggedModel(canvas, params or SketchParams())
    for k, op in enumerate(ops):
        apply_operation(model, op, f"{source}: operation {k}" + (f" ({op.get('op')})" if isinstance(op, dict) else ""))
    return model


def load_session(path, params=None):
    """Replay a session file into a new :class:`RiggedModel`."""
    return replay(read_session(path), params, source=str(path))
