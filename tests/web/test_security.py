"""The studio server under bad input: validation, size limits, isolation, expiry, no client paths.

A real server (uvicorn, loopback, free port) and the real sketch library;
requests go over HTTP with the standard library's client.
"""

from __future__ import annotations

import http.client
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from tests.web.conftest import ROOT

LIMIT = 64 << 10  # ordinary requests
UPLOAD = 256 << 10  # imports and session files


def ellipse(cx=400.0, cy=300.0, rx=150.0, ry=50.0, n=120):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.c_[cx + rx * np.cos(t), cy + ry * np.sin(t)].round(3).tolist()


@pytest.fixture
def server(live_server):
    return live_server(idle_timeout=120.0, max_body=LIMIT, max_upload=UPLOAD, warm=False)


def new_session(server):
    """A new session: created by the first state change (reads create none)."""
    status, sid, st = server.json("POST", "/api/op", json_body={"op": "clear"})
    assert status == 200 and sid and st["mesh"] is None, st
    return sid


def with_part(server):
    sid = new_session(server)
    status, _, st = server.json("POST", "/api/op", json_body={"op": "add_part", "stroke": ellipse()}, sid=sid)
    assert status == 200, st
    assert st["mesh"]["closed"] and st["skeleton"]
    return sid


def snapshot(server, sid):
    status, got, st = server.json("GET", "/api/model", sid=sid)
    assert status == 200 and got == sid
    return st


def same_model(a, b):
    return (a["rev"] == b["rev"] and a["mesh"] == b["mesh"] and a["skeleton"] == b["skeleton"]
            and a["skin"] == b["skin"] and a["pose"] == b["pose"])


BAD_OPS = [
    ("not JSON", b"{not json"),
    ("a JSON array", [1, 2, 3]),
    ("unknown op", {"op": "format_disk"}),
    ("no stroke", {"op": "add_part"}),
    ("stroke is a string", {"op": "add_part", "stroke": "M 0 0 L 10 10"}),
    ("two points", {"op": "add_part", "stroke": [[0, 0], [10, 10]]}),
    ("points are strings", {"op": "add_part", "stroke": [["a", "b"]] * 10}),
    ("points are booleans", {"op": "add_part", "stroke": [[True, False]] * 10}),
    ("points have 3 numbers", {"op": "add_part", "stroke": [[1, 2, 3]] * 10}),
    ("NaN coordinates", {"op": "add_part", "stroke": [[float("nan"), 1.0]] + ellipse()}),
    ("huge coordinates", {"op": "add_part", "stroke": [[1e300, 1.0]] + ellipse()}),
    ("too many points", {"op": "add_part", "stroke": ellipse(n=6000)}),
    ("open stroke", {"op": "add_part", "stroke": [[100 + 3 * i, 100 + (i % 2)] for i in range(100)]}),
    ("unknown field", {"op": "add_part", "stroke": ellipse(), "path": "/etc/passwd"}),
    ("bad view", {"op": "add_part", "stroke": ellipse(), "view": {"quat": [0, 0, 0, 0]}}),
    ("view is a string", {"op": "add_part", "stroke": ellipse(), "view": "front"}),
    ("cut misses", {"op": "cut", "stroke": [[5, 5], [30, 5]]}),
    ("merge of one part", {"op": "merge", "part": 0, "target": 1}),
    ("bone out of range", {"op": "collapse_bone", "bone": 99}),
    ("bone not an integer", {"op": "split_bone", "bone": "0"}),
    ("split at t = 1", {"op": "split_bone", "bone": 0, "t": 1.0}),
    ("joint out of range", {"op": "move_joint", "joint": 1000, "position": [0, 0, 0]}),
    ("pose with wrong count", {"op": "pose", "rotations": [[0, 0, 0, 1]] * 50}),
    ("zero quaternion", {"op": "pose", "rotations": "auto"}),
    ("nothing to redo", {"op": "redo"}),
]


def test_malformed_requests_are_refused_and_model_unchanged(server):
    sid = with_part(server)
    before = snapshot(server, sid)
    for name, body in BAD_OPS:
        data = body if isinstance(body, bytes) else json.dumps(body).encode()
        status, _, raw = server.request("POST", "/api/op", data=data, sid=sid, headers={"Content-Type": "application/json"})
        assert 400 <= status < 500, f"{name}: status {status}, {raw[:200]!r}"
        msg = json.loads(raw)["error"]
        assert isinstance(msg, str) and len(msg) > 5, f"{name}: no message"
        assert same_model(snapshot(server, sid), before), f"{name} changed the model"
    # bad files too: session files, imports, formats
    for name, path, data in [
        ("session: not JSON", "/api/session.json", b"{"),
        ("session: other version", "/api/session.json", json.dumps({"version": 2, "operations": []}).encode()),
        ("session: too many operations", "/api/session.json",
         json.dumps({"version": 1, "canvas": [800, 600], "operations": [{"op": "undo"}] * 1001}).encode()),
        ("session: bad operation", "/api/session.json",
         json.dumps({"version": 1, "canvas": [800, 600], "operations": [{"op": "add_part", "stroke": [[0, 0]]}]}).encode()),
        ("import: garbage GLB", "/api/import?format=glb", b"glTF\x02\x00\x00\x00garbage"),
        ("import: OBJ without TGF", "/api/import?format=obj", json.dumps({"obj": "v 0 0 0\n"}).encode()),
        ("import: bad OBJ", "/api/import?format=obj", json.dumps({"obj": "v 0 0\nf 1 2 3\n", "tgf": "1 0 0 0\n#\n"}).encode()),
        ("import: unknown format", "/api/import?format=fbx", b"xx"),
    ]:
        status, _, raw = server.request("POST", path, data=data, sid=sid)
        assert 400 <= status < 500, f"{name}: status {status}, {raw[:200]!r}"
        assert json.loads(raw)["error"], name
        assert same_model(snapshot(server, sid), before), f"{name} changed the model"
    # a valid operation still works afterwards
    status, _, st = server.json("POST", "/api/op", json_body={"op": "undo"}, sid=sid)
    assert status == 200 and st["mesh"] is None and st["can_redo"]


def test_zero_area_stroke_is_refused(server):
    sid = with_part(server)
    before = snapshot(server, sid)
    stroke = [[100 + i, 100 + i] for i in range(50)] + [[150 - i, 150 - i] for i in range(50)]
    status, _, st = server.json("POST", "/api/op", json_body={"op": "add_part", "stroke": stroke}, sid=sid)
    assert same_model(snapshot(server, sid), before)  # holds even for a library bug (500)
    assert status == 400, st


def test_oversized_requests_get_413(server):
    sid = with_part(server)
    before = snapshot(server, sid)
    big = {"op": "add_part", "stroke": ellipse(n=4000) * 2}
    data = json.dumps(big).encode()
    assert len(data) > LIMIT
    status, _, raw = server.request("POST", "/api/op", data=data, sid=sid)
    assert status == 413 and "limit" in json.loads(raw)["error"]
    # the same without a Content-Length (chunked): counted while it streams
    conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=30)
    chunks = (data[i : i + 8192] for i in range(0, len(data), 8192))
    conn.request("POST", "/api/op", body=chunks, headers={"X-Rigkit-Session": sid, "Content-Type": "application/json"},
                 encode_chunked=True)
    r = conn.getresponse()
    assert r.status == 413, r.read()[:200]
    conn.close()
    # uploads have their own, larger limit
    status, _, _ = server.request("POST", "/api/import?format=glb", data=b"\0" * (UPLOAD + 1), sid=sid)
    assert status == 413
    status, _, raw = server.request("POST", "/api/import?format=glb", data=b"\0" * (LIMIT + 1), sid=sid)
    assert status == 400, raw  # under the upload limit: read, then refused as not GLB
    assert same_model(snapshot(server, sid), before)


def test_sessions_are_isolated(server):
    a = with_part(server)
    b = new_session(server)
    assert a != b
    sa, sb = snapshot(server, a), snapshot(server, b)
    assert sa["mesh"] is not None and sb["mesh"] is None
    # b edits its own model; a's is untouched
    status, _, st = server.json("POST", "/api/op", json_body={"op": "add_part", "stroke": ellipse(rx=60, ry=60)}, sid=b)
    assert status == 200
    assert same_model(snapshot(server, a), sa)
    assert snapshot(server, b)["mesh"]["n_vertices"] != sa["mesh"]["n_vertices"]
    # a client cannot choose an id: an unknown one reads an empty model and creates nothing ...
    n = len(server.store)
    status, headers, raw = server.request("GET", "/api/model", sid="my-own-id")
    assert status == 200 and json.loads(raw)["mesh"] is None and "X-Rigkit-Session" not in headers
    assert headers["X-Rigkit-Session-Expired"] == "1"
    # ... and a change sent with it starts a fresh session with a new id
    status, got, st = server.json("POST", "/api/session.json", json_body={"version": 1, "operations": []},
                                  sid="my-own-id")
    assert status == 200 and got not in ("my-own-id", a, b) and st["mesh"] is None
    assert "my-own-id" not in server.store and len(server.store) == n + 1
    # the cookie names the session as well as the header does
    status, headers, raw = server.request("GET", "/api/model", headers={"Cookie": f"rigkit_session={a}"})
    assert status == 200 and headers["X-Rigkit-Session"] == a and json.loads(raw)["mesh"] == sa["mesh"]
    # a fresh session's cookie is HttpOnly and SameSite
    status, headers, _ = server.request("POST", "/api/op", json_body={"op": "clear"})
    assert "HttpOnly" in headers["Set-Cookie"] and "SameSite=strict" in headers["Set-Cookie"]


def test_idle_sessions_are_freed(live_server):
    server = live_server(idle_timeout=1.0, warm=False)
    a = with_part(server)
    b = new_session(server)
    assert a in server.store and b in server.store
    t = time.monotonic()
    while (a in server.store or b in server.store) and time.monotonic() - t < 5:
        time.sleep(0.1)  # idle timeout 1 s; the reaper runs every 0.25 s
    assert a not in server.store and b not in server.store, "idle sessions were not freed"
    assert server.store.freed >= 2
    status, headers, raw = server.request("GET", "/api/model", sid=a)
    assert "X-Rigkit-Session" not in headers and json.loads(raw)["mesh"] is None
    assert headers["X-Rigkit-Session-Expired"] == "1"  # the page can say so
    # an operation meant for the freed model is refused (409, saying why), not applied to an empty one
    status, got, st = server.json("POST", "/api/op", json_body={"op": "add_part", "stroke": ellipse()}, sid=a)
    assert status == 409 and "expired" in st["error"] and got not in (a, None)
    assert snapshot(server, got)["mesh"] is None


def test_client_paths_are_never_opened(server, tmp_path):
    """Paths sent in any field, query, header or file are never opened (audit hook on ``open``)."""
    canary = tmp_path / "canary.obj"
    secret = "SECRET-CANARY-CONTENT"
    canary.write_text(f"# {secret}\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n")
    c = str(canary)
    opened = []
    active = [True]

    def hook(event, args):
        if active[0] and event == "open" and args and isinstance(args[0], (str, bytes)):
            opened.append(args[0] if isinstance(args[0], str) else args[0].decode(errors="replace"))

    sys.addaudithook(hook)  # cannot be removed: switched off at the end
    try:
        sid = with_part(server)
        attempts = [
            ("POST", "/api/op", {"op": "add_part", "stroke": c}),
            ("POST", "/api/op", {"op": "add_part", "stroke": ellipse(), "file": c}),
            ("POST", "/api/op", {"op": c}),
            ("POST", f"/api/session.json?path={c}", {"version": 1, "canvas": [800, 600],
                                                    "operations": [{"op": "load", "path": c}]}),
            ("POST", "/api/session.json", c),
            ("POST", "/api/import?format=obj", {"obj": c, "tgf": c}),
            ("POST", f"/api/import?format=obj&path={c}", {"obj": "file://" + c, "tgf": "1 0 0 0\n2 0 1 0\n#\n1 2\n"}),
            ("POST", "/api/import?format=glb", c),
            ("GET", f"/api/export.glb?path={c}", None),
            ("GET", f"/static/..%2F..%2F..%2F..%2F{c.lstrip('/')}", None),
            ("GET", f"/static/{c}", None),
        ]
        for method, path, body in attempts:
            data = None if body is None else (body.encode() if isinstance(body, str) else json.dumps(body).encode())
            status, headers, raw = server.request(method, path, data=data, sid=sid)
            assert secret.encode() not in raw, f"{path} leaked the file"
        # the session id header and the cookie as paths
        for h in ({"X-Rigkit-Session": c}, {"Cookie": f"rigkit_session={c}"}):
            status, headers, raw = server.request("GET", "/api/model", headers=h)
            assert status == 200 and headers.get("X-Rigkit-Session") != c
        # the hook sees the server's own opens: a static asset
        status, _, _ = server.request("GET", "/static/style.css", sid=sid)
        assert status == 200
        time.sleep(0.2)
    finally:
        active[0] = False
    assert not [p for p in opened if canary.name in p], f"the server opened a client-named path: {opened}"
    assert [p for p in opened if p.endswith("style.css")], f"the audit hook saw no open of the server's own files: {opened}"


def test_static_front_end_and_health(server):
    status, _, raw = server.request("GET", "/")
    assert status == 200 and b"rigkit studio" in raw and b"/static/app.js" in raw
    status, headers, raw = server.request("GET", "/static/app.js")
    assert status == 200 and len(raw) > 10000
    status, _, st = server.json("GET", "/api/health")
    assert status == 200 and st["ok"] and st["static"]


def test_serve_command_binds_loopback_and_prints_url():
    from rigkit.cli.main import build_parser

    args = build_parser().parse_args(["serve"])
    assert args.host == "127.0.0.1" and args.port == 8000
    proc = subprocess.Popen([sys.executable, "-m", "rigkit.cli.main", "serve", "--port", "0", "--idle-timeout", "60"],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline()
        assert line.startswith("rigkit studio: http://127.0.0.1:"), line + proc.stderr.read() if proc.poll() else line
        port = int(line.split("http://127.0.0.1:")[1].split("/")[0])
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
        conn.request("GET", "/api/health")  # the socket listens before the URL is printed
        r = conn.getresponse()
        assert r.status == 200 and json.loads(r.read())["ok"]
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def test_create_app_writes_nothing_into_its_package(live_server, tmp_path):
    """The app only reads its front end: a missing build is not created, the package folder is untouched."""
    import rigkit.web

    pkg = Path(rigkit.web.__file__).parent

    def listing():
        return sorted((str(p.relative_to(pkg)), p.stat().st_mtime_ns) for p in pkg.rglob("*") if "__pycache__" not in p.parts)

    before = listing()
    missing = tmp_path / "no-front-end"
    server = live_server(warm=False, static_dir=missing)
    status, _, raw = server.request("GET", "/")
    assert status == 503 and b"not built" in raw
    assert server.request("GET", "/static/app.js")[0] == 404
    status, _, st = server.json("GET", "/api/health")
    assert status == 200 and st["static"] is False
    assert not missing.exists()
    # a built front end elsewhere is served from there
    built = tmp_path / "built"
    built.mkdir()
    (built / "index.html").write_text("<title>rigkit studio test build</title>")
    other = live_server(warm=False, static_dir=built)
    status, _, raw = other.request("GET", "/")
    assert status == 200 and b"test build" in raw
    assert other.request("GET", "/static/index.html")[0] == 200
    assert listing() == before
