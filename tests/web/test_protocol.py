"""docs/web-api.md, rigkit.web.protocol and a running server agree: the wire protocol cannot drift.

The page's tables are parsed and compared with the protocol's structures
(endpoints, operations and their fields, the state's fields, limits, status
codes, cookie and header); then a live server is walked through every
documented endpoint and operation, and its answers are checked against the
same structures.
"""

from __future__ import annotations

import base64
import json
import re

import numpy as np
import pytest

from rigkit.web import protocol
from rigkit.web.protocol import (
    ENDPOINTS,
    FIELD_KINDS,
    LIMITS,
    MESH_FIELDS,
    OPERATIONS,
    PART_FIELDS,
    SKELETON_FIELDS,
    SKIN_FIELDS,
    STATE_FIELDS,
    STATUS_CODES,
)
from tests.web.conftest import ROOT

DOC = (ROOT / "docs" / "web-api.md").read_text()


def table_after(marker: str) -> list[list[str]]:
    """The rows (cells without backticks) of the first table after the line ``marker``."""
    lines = DOC.splitlines()
    start = lines.index(marker)
    rows = []
    for ln in lines[start + 1 :]:
        if ln.startswith("|"):
            rows.append([c.strip().replace("`", "") for c in ln.strip().strip("|").split("|")])
        elif rows:
            break
    assert len(rows) > 2, f"no table after {marker!r}"
    return rows[2:]  # without the header and the |---| line


def test_endpoints_table_is_the_protocol():
    doc = [tuple(r) for r in table_after("## Endpoints")]
    assert doc == [(e.method, e.path, e.body or "none", e.answer) for e in ENDPOINTS]
    # the endpoints without a session are the ones the page says have none
    assert {e.path for e in ENDPOINTS if not e.session} == {"/", "/static/{file}", "/api/health"}


def test_operations_table_is_the_protocol():
    doc = {}
    for op, fields, _ in table_after("## Operations"):
        names = [] if fields == "none" else [f.strip() for f in fields.split(",")]
        doc[op] = [(n.strip("[]"), not n.startswith("[")) for n in names]
    assert doc == {op: [(f.name, f.required) for f in fields] for op, fields in OPERATIONS.items()}


def test_field_kinds_table_is_the_protocol():
    rows = table_after("### Fields")
    assert {kind: value for kind, _, value in rows} == FIELD_KINDS
    for kind, names, _ in rows:  # the fields of each kind, as the operations use them
        used = {f.name for fields in OPERATIONS.values() for f in fields if f.kind == kind}
        assert {n.split(" of ")[0].strip() for n in names.split(",")} == used, kind


@pytest.mark.parametrize("marker,fields", [
    ("## The state", STATE_FIELDS), ("`state.mesh`:", MESH_FIELDS), ("`state.skeleton`:", SKELETON_FIELDS),
    ("`state.skin`:", SKIN_FIELDS), ("`state.parts[i]`:", PART_FIELDS),
])
def test_state_tables_are_the_protocol(marker, fields):
    assert dict(table_after(marker)) == fields


def test_limits_status_codes_and_names_are_the_protocol():
    assert {name: float(value) for name, value, _ in table_after("## Limits")} == LIMITS
    assert {int(code): when for code, when in table_after("## Errors")} == STATUS_CODES
    names = {name: where for name, where, _ in table_after("## Sessions and cookies")}
    assert names == {protocol.COOKIE: "cookie", protocol.HEADER: "request and answer header",
                     protocol.EXPIRED_HEADER: "answer header"}


def test_server_routes_are_the_endpoints(live_server):
    server = live_server(warm=False)
    app = server.app.app  # behind the body limit
    routes = set()
    for r in app.routes:
        methods = getattr(r, "methods", None)
        if methods is None:  # the static mount
            routes.add(("GET", r.path + "/{file}"))
        else:
            routes.update((m, r.path) for m in methods - {"HEAD"})
    assert routes == {(e.method, e.route) for e in ENDPOINTS}


def _ellipse(cx, cy, rx, ry, n=120):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.c_[cx + rx * np.cos(t), cy + ry * np.sin(t)].round(3).tolist()


def _check_state(st, posed=False):
    optional = {"notice"} | ({"posed_position"} if not posed else set())  # notice: only where an import changed the rig
    assert set(STATE_FIELDS) - optional <= set(st) <= set(STATE_FIELDS) - ({"posed_position"} if not posed else set())
    # the page's merge preview snaps within the session's radius: 25 reference px on the 800 x 600 canvas (400 px per unit)
    assert st["merge_snap"] == 25 / 400
    if st["mesh"] is None:
        assert st["skeleton"] is None and st["skin"] is None and st["parts"] == [] and st["pose"] is None
        return
    assert set(st["mesh"]) == set(MESH_FIELDS) and set(st["skeleton"]) == set(SKELETON_FIELDS)
    assert set(st["skin"]) == set(SKIN_FIELDS) and all(set(p) == set(PART_FIELDS) for p in st["parts"])
    n = st["mesh"]["n_vertices"]
    # the documented typed arrays, with the documented shapes
    def arr(s, dtype):
        return np.frombuffer(base64.b64decode(s), dtype)

    assert arr(st["mesh"]["position"], "<f4").size == 3 * n
    assert arr(st["mesh"]["index"], "<u4").size == 3 * st["mesh"]["n_faces"]
    assert arr(st["mesh"]["part"], "<u2").size == n
    w = arr(st["skin"]["weight"], "<f4").reshape(n, 4)
    assert arr(st["skin"]["index"], "<u2").size == 4 * n and np.allclose(w.sum(1), 1, atol=1e-6)
    nb = len(st["skeleton"]["bones"])
    assert len(st["pose"]) == nb and len(st["skeleton"]["parents"]) == nb == len(st["skeleton"]["names"])
    assert sum(p["vertices"] for p in st["parts"]) == n
    if posed:
        assert arr(st["posed_position"], "<f4").size == 3 * n


def test_every_endpoint_and_operation_answers_as_documented(live_server):
    server = live_server(warm=False)
    # endpoints without a session
    status, headers, raw = server.request("GET", "/api/health")
    assert status == 200 and set(json.loads(raw)) == {"ok", "sessions", "static"}
    assert protocol.HEADER not in headers and "Set-Cookie" not in headers
    # a read without a session: an empty model, no session created
    status, headers, raw = server.request("GET", "/api/model")
    assert status == 200 and protocol.HEADER not in headers and "Set-Cookie" not in headers
    assert headers["Cache-Control"] == "no-store"
    _check_state(json.loads(raw))
    # a new session (the first change): the cookie and header name it
    status, headers, raw = server.request("POST", "/api/op", json_body={"op": "clear"})
    sid = headers[protocol.HEADER]
    assert status == 200 and f"{protocol.COOKIE}={sid}" in headers["Set-Cookie"]
    _check_state(json.loads(raw))
    status, _, st = server.json("GET", "/api/status", sid=sid)
    assert status == 200 and set(st) == {"busy", "rev", "sessions"}

    def op(req, expect=200):
        status, got, st = server.json("POST", "/api/op", json_body=req, sid=sid)
        assert status == expect and got == sid, (req["op"], status, st)
        if expect == 200:
            _check_state(st)
        else:
            assert set(st) == {"error"} and st["error"]
        return st

    ops_done = set()

    def run(req, expect=200):
        ops_done.add(req["op"])
        return op(req, expect)

    view = {"canvas": [800, 600], "quat": [0, 0, 0, 1], "target": [0, 0, 0], "scale": 400}
    run({"op": "add_part", "stroke": _ellipse(300, 300, 150, 50), "view": view})
    st = run({"op": "add_part", "stroke": _ellipse(480, 300, 40, 90)})
    C = np.asarray(st["skeleton"]["joints"])
    pairs = [(a, b) for a in st["parts"][0]["joints"] for b in st["parts"][1]["joints"]]
    a, b = min(pairs, key=lambda p: np.linalg.norm(C[p[0]] - C[p[1]]))  # the nearest joints of the two parts
    st = run({"op": "merge", "part": 1, "target": 0, "offset": (C[a] - C[b]).tolist(),
              "snap": {"joint": b, "target_joint": a}, "view": view})
    assert len(st["parts"]) == 1
    st = run({"op": "split_bone", "bone": 0, "t": 0.5})
    st = run({"op": "collapse_bone", "bone": 0})
    st = run({"op": "move_joint", "joint": 0, "position": st["skeleton"]["joints"][0]})
    nb = len(st["skeleton"]["bones"])
    run({"op": "pose", "rotations": [[0, 0, 0.1, 1]] + [[0, 0, 0, 1]] * (nb - 1)})
    status, _, posed = server.json("GET", "/api/model?posed=1", sid=sid)
    assert status == 200
    _check_state(posed, posed=True)
    st = run({"op": "cut", "stroke": [[300, 100], [300, 500]]})
    assert len(st["parts"]) == 2
    assert run({"op": "undo"})["can_redo"]
    assert not run({"op": "redo"})["can_redo"]
    # parts: duplicate, mirror (a copy, then in place), delete
    n = len(st["parts"])
    st = run({"op": "duplicate_part", "part": 0, "offset": [0.3, 0.0, 0.0], "view": view})
    assert len(st["parts"]) == n + 1
    st = run({"op": "mirror_part", "part": n, "view": view})
    assert len(st["parts"]) == n + 2
    st = op({"op": "mirror_part", "part": n + 1, "copy": False})
    assert len(st["parts"]) == n + 2
    st = run({"op": "delete_part", "part": n + 1})
    assert len(st["parts"]) == n + 1
    # keyframes: two keys, the sampled animation (a read: never recorded), a key removed
    nb = len(st["skeleton"]["bones"])
    run({"op": "pose", "rotations": [[0, 0, 0, 1]] * nb})
    assert run({"op": "key", "time": 0})["keys"] == [0.0]
    run({"op": "pose", "rotations": [[0, 0, 0.3, 1]] + [[0, 0, 0, 1]] * (nb - 1)})
    st = run({"op": "key", "time": 1.0})
    assert st["keys"] == [0.0, 1.0]
    status, _, anim = server.json("GET", "/api/animation?fps=10", sid=sid)
    assert status == 200 and anim["frames"] == 11 and anim["bones"] == nb and anim["keys"] == [0.0, 1.0]
    Q = np.frombuffer(base64.b64decode(anim["poses"]), "<f4").reshape(11, nb, 4)
    assert np.allclose(Q[0, 0], [0, 0, 0, 1], atol=1e-6) and np.allclose(np.linalg.norm(Q, axis=2), 1, atol=1e-5)
    assert 0 < Q[5, 0, 2] < Q[10, 0, 2]  # halfway between the keys, on the way
    assert server.json("GET", "/api/model", sid=sid)[2]["rev"] == st["rev"]  # the read changed nothing
    assert server.json("GET", "/api/animation?fps=0", sid=sid)[0] == 400
    op({"op": "unkey", "time": 0.5}, 400)  # no key there
    assert run({"op": "unkey", "time": 1.0})["keys"] == [0.0]
    run({"op": "key", "time": 1.0})
    # files
    status, headers, glb = server.request("GET", "/api/export.glb", sid=sid)
    assert status == 200 and headers["Content-Type"] == "model/gltf-binary" and glb[:4] == b"glTF"
    for query in ("?posed=1", "?animation=0", "?posed=1&animation=0"):
        status, headers, other = server.request("GET", "/api/export.glb" + query, sid=sid)
        assert status == 200 and other[:4] == b"glTF"
    assert server.request("GET", "/api/export.glb?posed=yes", sid=sid)[0] == 400
    status, headers, obj_text = server.request("GET", "/api/export.obj", sid=sid)
    assert status == 200 and obj_text.count(b"\nv ") + obj_text.startswith(b"v ") == st["mesh"]["n_vertices"]
    status, headers, session = server.request("GET", "/api/session.json", sid=sid)
    assert status == 200 and headers["Content-Type"].startswith("application/json")
    status, _, st = server.json("POST", "/api/session.json", data=session, sid=sid)
    assert status == 200
    _check_state(st)
    status, _, st = server.json("POST", "/api/import?format=glb", data=glb, sid=sid)
    assert status == 200 and len(st["parts"]) == n + 1  # one part per skeleton tree
    obj = "v 0 0 0\nv 0.4 0 0\nv 0 0.4 0\nv 0 0 0.4\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
    status, _, st = server.json("POST", "/api/import?format=obj", json_body={"obj": obj, "tgf": "1 0.05 0.05 0.05\n2 0.1 0.1 0.1\n#\n1 2\n"},
                                sid=sid)
    assert status == 200 and len(st["parts"]) == 1, st
    assert run({"op": "clear"})["mesh"] is None
    assert ops_done == set(OPERATIONS)
    # every operation refuses a field it does not document, and a missing required field
    for name, fields in OPERATIONS.items():
        op({"op": name, "not_a_field": 1}, 400)
        if any(f.required for f in fields):
            op({"op": name}, 400)
    # the documented error codes
    assert server.request("GET", "/api/nope", sid=sid)[0] == 404
    assert server.request("GET", "/api/op", sid=sid)[0] == 405
    status, _, raw = server.request("POST", "/api/op", data=b"x" * (LIMITS["max_body"] + 1), sid=sid)
    assert status == 413 and json.loads(raw)["error"]


def test_every_documented_limit_is_enforced(live_server):
    """Each size limit of the page is the one the server applies (one over it is refused)."""
    server = live_server(warm=False, max_sessions=1)
    status, sid, _ = server.json("POST", "/api/op", json_body={"op": "add_part", "stroke": _ellipse(400, 300, 150, 50)})
    assert status == 200 and sid
    assert server.json("POST", "/api/op", json_body={"op": "clear"})[0] == 503  # max_sessions: the one holds work
    assert server.json("GET", "/api/model")[0] == 200  # reads need no session
    too_many = _ellipse(400, 300, 150, 50, n=LIMITS["max_stroke_points"] + 1)
    status, _, st = server.json("POST", "/api/op", json_body={"op": "add_part", "stroke": too_many}, sid=sid)
    assert status == 400 and re.search(r"3\.\.5000 points", st["error"])
    big = {"op": "add_part", "stroke": _ellipse(400, 300, 150, 50), "view": {"canvas": [LIMITS["max_canvas"] + 1, 10]}}
    assert server.json("POST", "/api/op", json_body=big, sid=sid)[0] == 400
    huge = {"op": "move_joint", "joint": 0, "position": [LIMITS["max_coord"] * 2, 0, 0]}
    assert server.json("POST", "/api/op", json_body=huge, sid=sid)[0] == 400
    ops = {"version": 1, "canvas": [800, 600], "operations": [{"op": "undo"}] * (LIMITS["max_session_operations"] + 1)}
    status, _, st = server.json("POST", "/api/session.json", json_body=ops, sid=sid)
    assert status == 400 and "at most 1000" in st["error"]
