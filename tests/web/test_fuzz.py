"""Fuzzing the studio's API: a real ``rigkit serve`` under a memory cap, random and structured bad requests.

The server runs in its own process (``rigkit serve --port 0``) with its
address space capped (``resource.setrlimit(RLIMIT_AS)``), so a request that
tried to take the machine's memory would fail there (a 5xx, or the process
dying), not here. Every request is a mutation of a valid one: a field
replaced by a huge or tiny number, a 400-digit integer, a string, a boolean,
a lone surrogate, deep nesting, a long list; a field removed or added; the
body truncated or its bytes flipped. Each answer must be below 500, carry a
one-line ``{"error": ...}`` without exception text or server paths when it
is an error, and leave the model unchanged when refused.
"""

from __future__ import annotations

import json
import os
import random
import re
import resource
import subprocess
import sys
import time
import urllib.error
import urllib.request

import numpy as np
import pytest

from tests.web.conftest import ROOT

#: the server's address-space cap (bytes): well above its ~0.5 GB at rest, far below what the old outline test took
MEMORY_CAP = 3 << 30

#: what an error body must never contain: exception names, tracebacks, server paths
LEAKS = re.compile(r"Traceback|File \"|/tmp/|/work/|site-packages|\.py\b|(Key|Type|Value|Index|Attribute|Memory|"
                   r"Recursion|Overflow|Assertion|Runtime|Zero ?Division|Unicode\w*)Error|Exception")


def ellipse(cx=400.0, cy=300.0, rx=150.0, ry=50.0, n=120):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.c_[cx + rx * np.cos(t), cy + ry * np.sin(t)].round(3).tolist()


def _cap_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))


class CappedServer:
    """``rigkit serve`` in a subprocess under :data:`MEMORY_CAP`."""

    def __init__(self):
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1",
                   MALLOC_ARENA_MAX="2")
        self.proc = subprocess.Popen([sys.executable, "-m", "rigkit.cli.main", "serve", "--port", "0"], cwd=ROOT,
                                     env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     preexec_fn=_cap_memory)
        line = self.proc.stdout.readline()
        assert line.startswith("rigkit studio: http://127.0.0.1:"), line + (self.proc.stderr.read() if self.proc.poll() is not None else "")
        self.url = line.split()[2].rstrip("/")
        self.sid = None

    def request(self, method, path, data=None, ctype="application/json", headers=None):
        h = {"Content-Type": ctype} if data is not None else {}
        if self.sid:
            h["X-Rigkit-Session"] = self.sid
        h.update(headers or {})
        req = urllib.request.Request(self.url + path, data=data, method=method, headers=h)
        try:
            with urllib.request.urlopen(req, timeout=120) as r:
                status, hdrs, body = r.status, r.headers, r.read()
        except urllib.error.HTTPError as e:
            status, hdrs, body = e.code, e.headers, e.read()
        if hdrs.get("X-Rigkit-Session"):
            self.sid = hdrs["X-Rigkit-Session"]
        return status, body

    def model(self):
        status, body = self.request("GET", "/api/model")
        assert status == 200
        st = json.loads(body)
        return st["rev"], st["mesh"], st["skeleton"], st["pose"]

    def peak_rss(self) -> int:
        with open(f"/proc/{self.proc.pid}/status") as fh:
            for ln in fh:
                if ln.startswith("VmHWM:"):
                    return int(ln.split()[1]) * 1024
        return 0

    def close(self):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


@pytest.fixture(scope="module")
def capped():
    s = CappedServer()
    yield s
    s.close()


def check_answer(status, body, what):
    assert status < 500, f"{what}: {status} {body[:300]!r}"
    if status >= 400:
        err = json.loads(body)["error"]
        assert isinstance(err, str) and err and "\n" not in err, f"{what}: {body[:300]!r}"
        assert not LEAKS.search(err), f"{what}: the error leaks internals: {err!r}"


# ------------------------------------------------------------ the mutations
NASTY = [10**400, -(10**400), 1e308, -1e308, 5e-324, 0, -1, 2**63, 1.5, True, False, None, "", "0", "x" * 10000,
         "\ud800", "../../etc/passwd", [], {}, [[[[[]]]]], [1e300, 1e300], {"op": "clear"}]
DEEP = 100_000  # nesting depth of the raw JSON cases


def valid_requests(counts):
    """Valid requests for a model with ``counts`` (parts, bones, joints)."""
    reqs = [{"op": "add_part", "stroke": ellipse(rx=80, ry=40), "view": {"canvas": [800, 600], "quat": [0, 0, 0, 1],
                                                                        "target": [0, 0, 0], "scale": 400}},
            {"op": "cut", "stroke": [[400, 100], [400, 500]]}, {"op": "undo"}, {"op": "redo"}]
    if counts["bones"]:
        reqs += [{"op": "split_bone", "bone": 0, "t": 0.5}, {"op": "collapse_bone", "bone": 0},
                 {"op": "move_joint", "joint": 0, "position": [0.0, 0.0, 0.0]},
                 {"op": "pose", "rotations": [[0, 0, 0.1, 1]] * counts["bones"]}]
    if counts["parts"] > 1:
        reqs.append({"op": "merge", "part": 1, "target": 0, "offset": [0.0, 0.0, 0.0]})
    if counts["parts"]:
        last = counts["parts"] - 1
        reqs += [{"op": "delete_part", "part": last}, {"op": "key", "time": 0.5}, {"op": "unkey", "time": 0.5}]
    if 0 < counts["parts"] < 4:  # copies only while the model is small (every later request works on all of it)
        reqs += [{"op": "duplicate_part", "part": last, "offset": [0.2, 0.0, 0.0],
                  "view": {"canvas": [800, 600], "quat": [0, 0, 0, 1]}},
                 {"op": "mirror_part", "part": last, "copy": True, "view": {"quat": [0, 0.3826834, 0, 0.9238795]}}]
    return reqs


def leaves(x, path=()):
    """Paths to every value inside ``x`` (dict keys and list indices)."""
    yield path
    if isinstance(x, dict):
        for k, v in x.items():
            yield from leaves(v, path + (k,))
    elif isinstance(x, list) and x:
        for i in sorted({0, len(x) - 1, len(x) // 2}):
            yield from leaves(x[i], path + (i,))


def mutate(req, rng: random.Random):
    """A structured mutation of ``req``: one value replaced, a key removed or added, a list blown up."""
    req = json.loads(json.dumps(req))
    paths = [p for p in leaves(req) if p and p != ("op",)] or [()]
    path = rng.choice(paths)
    kind = rng.random()
    parent = req
    for k in path[:-1]:
        parent = parent[k]
    key = path[-1] if path else None
    if key is None or kind < 0.6:
        value = rng.choice(NASTY)
        if key is None:
            req["stroke"] = value
        else:
            parent[key] = value
    elif kind < 0.75 and isinstance(parent, dict):
        del parent[key]
    elif kind < 0.85:
        req[rng.choice(["path", "file", "__proto__", "op2"])] = rng.choice(NASTY)
    else:
        parent[key] = [parent[key]] * rng.choice([3, 400, 6000 if not isinstance(parent[key], list) else 40])
    return req


def raw_mutation(body: bytes, rng: random.Random) -> bytes:
    b = bytearray(body)
    k = rng.random()
    if k < 0.3:
        return bytes(b[: rng.randrange(len(b))])
    if k < 0.6:
        for _ in range(rng.randrange(1, 8)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b)
    if k < 0.8:
        return b"[" * DEEP + b"]" * DEEP
    return body.replace(b"]", b"]" * 3, 1)


def test_the_fuzz_covers_every_operation():
    from rigkit.web.protocol import OPERATIONS

    covered = {r["op"] for r in valid_requests({"parts": 2, "bones": 3})} | {r["op"] for r in valid_requests({"parts": 5, "bones": 3})}
    assert covered == set(OPERATIONS) - {"clear"}, set(OPERATIONS) - covered  # clear: the "nasty" value {"op": "clear"}


def test_fuzzed_requests_never_500_leak_or_change_the_model(capped):
    s = capped
    status, body = s.request("POST", "/api/op", json.dumps({"op": "add_part", "stroke": ellipse()}).encode())
    assert status == 200, body
    rng = random.Random(1234)
    refused = accepted = 0
    for k in range(260):
        st = json.loads(s.request("GET", "/api/model")[1])
        if st["mesh"] is None:  # keep something to edit
            s.request("POST", "/api/op", json.dumps({"op": "add_part", "stroke": ellipse()}).encode())
            st = json.loads(s.request("GET", "/api/model")[1])
        counts = {"parts": len(st["parts"]), "bones": len(st["skeleton"]["bones"]) if st["skeleton"] else 0}
        before = (st["rev"], st["mesh"], st["skeleton"], st["pose"])
        base = rng.choice(valid_requests(counts))
        if k % 4 == 3:
            data = raw_mutation(json.dumps(base).encode(), rng)
            what = f"raw #{k} {data[:80]!r}"
        else:
            req = mutate(base, rng)
            data = json.dumps(req).encode()
            what = f"#{k} {data[:160]!r}"
        path = "/api/op" if k % 13 else "/api/session.json"
        if path == "/api/session.json":  # the same operation inside a session file
            try:
                ops = [json.loads(data)]
            except (ValueError, RecursionError):
                ops = data.decode("latin-1")
            data = json.dumps({"version": 1, "canvas": [800, 600], "operations": ops}).encode()
        status, body = s.request("POST", path, data)
        check_answer(status, body, what)
        if status >= 400:
            refused += 1
            assert s.model() == before, f"{what}: refused ({status}) but the model changed"
        else:
            accepted += 1
        assert s.proc.poll() is None, f"{what}: the server died"
    assert refused > 150 and accepted > 5, (refused, accepted)
    peak = s.peak_rss()
    print(f"fuzz: {refused} refused, {accepted} accepted, server peak RSS {peak / 1e6:.0f} MB")
    assert peak < MEMORY_CAP / 3  # bounded well below the cap: no request got near it


@pytest.mark.parametrize("name, req", [
    # issue 13 #1: an ordinary outline that meant thousands of outline points and billions of segment pairs
    ("page scale 1", {"op": "add_part", "stroke": ellipse(), "view": {"scale": 1}}),
    ("scale 20", {"op": "add_part", "stroke": ellipse(), "view": {"scale": 20}}),
    ("page of thousands of pixels", {"op": "add_part", "stroke": ellipse(4000, 3000, 3900, 2900)}),
    ("a 10000 x 4000 px outline", {"op": "add_part", "stroke": ellipse(5000, 2000, 5000, 2000, n=400)}),
    # issue 13 #8/#9: a 3-number quaternion, 400-digit integers, deep nesting, lone surrogates, 1e300
    ("a cut in a view of scale 1e-300", {"op": "cut", "stroke": [[400, 0], [400, 600]], "view": {"scale": 1e-300}}),
    ("3-number view.quat", {"op": "add_part", "stroke": ellipse(), "view": {"quat": [0, 0, 1]}}),
    ("400-digit integer", {"op": "split_bone", "bone": 10**400}),
    ("400-digit coordinate", {"op": "add_part", "stroke": [[10**400, 0]] + ellipse()}),
    ("400-digit scale", {"op": "add_part", "stroke": ellipse(), "view": {"scale": 10**400}}),
    ("lone surrogate op", {"op": "\ud800"}),
    ("lone surrogate field", {"op": "undo", "\udfff": 1}),
    ("1e300 stroke", {"op": "add_part", "stroke": [[1e300, 1e300], [1e300, -1e300], [-1e300, 0]]}),
    ("part as a string", {"op": "merge", "part": "0", "target": 0}),
    ("target as a boolean", {"op": "merge", "part": 0, "target": True}),
])
def test_requests_of_the_issue_are_refused_cheaply(capped, name, req):
    s = capped
    status, body = s.request("POST", "/api/op", json.dumps({"op": "add_part", "stroke": ellipse()}).encode())
    assert status == 200
    before = s.model()
    t = time.perf_counter()
    status, body = s.request("POST", "/api/op", json.dumps(req).encode())
    seconds = time.perf_counter() - t
    check_answer(status, body, name)
    assert status == 400, (name, status, body[:200])
    assert s.model() == before
    print(f"{name}: refused in {seconds:.3f} s: {json.loads(body)['error']}")


def test_deep_nesting_and_bad_bodies_are_400(capped):
    s = capped
    for data in (b"[" * DEEP + b"]" * DEEP, b'{"op": ' + b"[" * DEEP + b"]" * DEEP + b"}", b"\xff\xfe\x00",
                 b'{"op": "undo"' + b" " * 10):
        for path in ("/api/op", "/api/session.json", "/api/import?format=obj"):
            status, body = s.request("POST", path, data)
            check_answer(status, body, f"{path} {data[:20]!r}")
            assert status in (400, 413), (path, status, body[:200])


def test_session_file_deeply_nested_or_not_utf8(capped):
    s = capped
    deep = b'{"version": 1, "operations": [' + b"[" * DEEP + b"]" * DEEP + b"]}"
    for data in (deep, '{"version": 1, "operations": [{"op": "caf\xe9"}]}'.encode("latin-1")):
        status, body = s.request("POST", "/api/session.json", data)
        check_answer(status, body, repr(data[:40]))
        assert status == 400
