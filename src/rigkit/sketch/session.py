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
        {"op": "import_rig", "V": [[x, y, z], ...] | {"dtype": "<f8", "shape": [n, 3], "b64": "..."}, "F": ...,
         "C": ..., "BE": ..., "W": ...?},
        {"op": "clear"},
        {"op": "delete_part", "part": i},
        {"op": "duplicate_part", "part": i, "offset": [dx, dy]?, "view": {...}?},
        {"op": "mirror_part", "part": i, "view": {...}?, "copy": true|false?},
        {"op": "key", "time": seconds},
        {"op": "unkey", "time": seconds}
    ]}

See docs/sketch.md for the meaning of every field. This module reads and
writes the files; what each operation does, and the check of its fields, is
:meth:`rigkit.sketch.model.RiggedModel.apply`.
"""

from __future__ import annotations

import json
from pathlib import Path

from rigkit.core.errors import InputError
from rigkit.core.progress import Stages
from rigkit.io.atomic import write_text_atomic
from rigkit.io.text import read_text
from rigkit.sketch.model import SESSION_VERSION, RiggedModel
from rigkit.sketch.part import SketchParams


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
    if data.get("version") != SESSION_VERSION:
        raise InputError(f"unsupported session version {data.get('version')!r}; this rigkit reads version {SESSION_VERSION}",
                         source)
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
    return loads_session(read_text(path), path)


def loads_session(text: str, source="session") -> dict:
    """Parse session JSON text; malformed or too deeply nested JSON is an :class:`InputError` naming ``source``."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"malformed JSON at line {exc.lineno} column {exc.colno}: {exc.msg}", source) from None
    except RecursionError:
        raise InputError("JSON is nested too deeply", source) from None
    except ValueError as exc:  # e.g. an integer of more than 4300 digits
        raise InputError(f"malformed JSON ({exc})", source) from None


def replay(data, params: SketchParams | None = None, source="session", progress=None) -> RiggedModel:
    """A new model with every operation of a session object applied in order.

    Parameters
    ----------
    data : dict
        A parsed session file (see the module docstring).
    params : SketchParams, optional
    source : str
        Name used in error messages (each names the operation's index too).
    progress : callable(str), optional
        Called with ``"operation k/n (op)"`` before each operation.
    """
    canvas, ops = parse_session(data, source)
    model = RiggedModel(canvas, params or SketchParams())
    st = Stages(progress)
    for k, op in enumerate(ops):
        name = op.get("op") if isinstance(op, dict) else None
        st.report(f"operation {k + 1}/{len(ops)}" + (f" ({name})" if name else ""))
        model.apply(op, f"{source}: operation {k}" + (f" ({name})" if isinstance(op, dict) else ""))
    return model


def load_session(path, params: SketchParams | None = None, progress=None) -> RiggedModel:
    """Replay a session file into a new :class:`~rigkit.sketch.model.RiggedModel` (see :func:`replay`)."""
    return replay(read_session(path), params, source=str(path), progress=progress)


def save_session(model: RiggedModel, path) -> None:
    """Write ``model``'s session (canvas and operation log) as JSON, atomically; :func:`load_session` replays it."""
    write_text_atomic(path, dumps_session(model.to_session()))
