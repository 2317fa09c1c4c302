"""The studio against other sites, session floods, expiry and bugs (issue 13 #2, #3, #6, #9, #10).

A real server (uvicorn, loopback, free port); requests over HTTP with the
standard library's client, each header set as a browser would set it for the
attack named.
"""

from __future__ import annotations

import json
import time

import numpy as np
import pytest

from rigkit.web.server import INTERNAL_ERROR
from rigkit.web.studio import Studio
from tests.conftest import EXAMPLES


def ellipse(cx=400.0, cy=300.0, rx=150.0, ry=50.0, n=120):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.c_[cx + rx * np.cos(t), cy + ry * np.sin(t)].round(3).tolist()


@pytest.fixture
def server(live_server):
    return live_server(idle_timeout=120.0, warm=False)


def with_part(server):
    status, sid, st = server.json("POST", "/api/op", json_body={"op": "add_part", "stroke": ellipse()})
    assert status == 200 and sid, st
    return sid


def model(server, sid):
    status, _, st = server.json("GET", "/api/model", sid=sid)
    assert status == 200
    return st["rev"], st["mesh"]


# ---------------------------------------------------------------- other sites
@pytest.mark.parametrize("name, headers, status", [
    ("a page on another port of 127.0.0.1 (same site)", {"Origin": "http://127.0.0.1:9999", "Sec-Fetch-Site": "same-site"}, 403),
    ("another site", {"Origin": "https://evil.example", "Sec-Fetch-Site": "cross-site"}, 403),
    ("an old browser: Origin only", {"Origin": "http://localhost:1234"}, 403),
    ("a sandboxed page", {"Origin": "null"}, 403),
    ("DNS rebinding: a remote name for 127.0.0.1", {"Host": "evil.example:8000"}, 403),
    ("a form post (no preflight)", {"Content-Type": "application/x-www-form-urlencoded"}, 415),
    ("a text/plain fetch (no preflight)", {"Content-Type": "text/plain;charset=UTF-8"}, 415),
    ("no content type", {"Content-Type": ""}, 415),
])
def test_other_sites_cannot_change_the_model(server, name, headers, status):
    sid = with_part(server)
    before = model(server, sid)
    got, _, raw = server.request("POST", "/api/op", data=json.dumps({"op": "clear"}).encode(), sid=sid,
                                 headers={"Content-Type": "application/json", **headers})
    assert got == status, (name, got, raw[:200])
    assert json.loads(raw)["error"]
    assert model(server, sid) == before, name


def test_the_studios_own_requests_pass(server):
    """What the page itself sends: same origin, JSON, the cookie."""
    sid = with_part(server)
    h = {"Origin": server.url, "Sec-Fetch-Site": "same-origin", "Host": server.url.split("//")[1]}
    status, _, raw = server.request("POST", "/api/op", json_body={"op": "undo"}, sid=sid, headers=h)
    assert status == 200 and json.loads(raw)["mesh"] is None
    h["Host"] = "localhost:" + server.url.rsplit(":", 1)[1]
    h["Origin"] = "http://" + h["Host"]
    status, _, raw = server.request("POST", "/api/op", json_body={"op": "redo"}, sid=sid, headers=h)
    assert status == 200 and json.loads(raw)["mesh"] is not None
    # a top-level navigation from another site may load the page (it carries no state change)
    assert server.request("GET", "/", headers={"Sec-Fetch-Site": "cross-site"})[0] == 200
    assert server.request("GET", "/api/model", headers={"Sec-Fetch-Site": "cross-site"}, sid=sid)[0] == 403


def test_allowed_hosts_can_be_widened(live_server):
    s = live_server(warm=False, allowed_hosts=("127.0.0.1", "studio.lan"))
    status, _, _ = s.request("POST", "/api/op", json_body={"op": "clear"}, headers={"Host": "studio.lan:8000"})
    assert status == 200
    assert s.request("POST", "/api/op", json_body={"op": "clear"}, headers={"Host": "localhost"})[0] == 403


# ----------------------------------------------------------- session floods
def test_reads_create_no_sessions(server):
    for _ in range(100):  # issue 13 #6: 64 cookie-less GETs used to fill the store for 30 minutes
        assert server.request("GET", "/api/model")[0] == 200
        assert server.request("GET", "/api/status")[0] == 200
    assert len(server.store) == 0
    assert server.request("GET", "/api/export.glb")[0] == 400  # an empty model
    status, _, raw = server.request("GET", "/api/session.json")
    assert status == 200 and json.loads(raw)["operations"] == []
    assert len(server.store) == 0


def test_a_flood_of_new_sessions_does_not_lock_out_or_evict_an_active_user(live_server):
    s = live_server(warm=False, max_sessions=8, max_sessions_per_client=8, min_idle=0.5)
    user = with_part(s)
    # full: each newcomer frees a session that holds no work, never the user's, however long it is idle
    for _ in range(30):
        status, sid, _ = s.json("POST", "/api/op", json_body={"op": "clear"})
        assert status == 200
    time.sleep(0.6)
    for _ in range(30):
        assert s.json("POST", "/api/op", json_body={"op": "clear"})[0] == 200
    assert user in s.store and model(s, user)[1] is not None
    assert s.store.evicted >= 50 and len(s.store) == 8
    # sessions that all hold work and were used within min_idle are not freed: the newcomer waits (503)
    busy = live_server(warm=False, max_sessions=2, min_idle=60.0)
    a, b = with_part(busy), with_part(busy)
    assert busy.json("POST", "/api/op", json_body={"op": "clear"})[0] == 503
    assert a in busy.store and b in busy.store


def test_one_client_frees_its_own_sessions_first(live_server):
    s = live_server(warm=False, max_sessions=8, max_sessions_per_client=3, min_idle=0.0)
    sids = [s.json("POST", "/api/op", json_body={"op": "clear"})[1] for _ in range(5)]
    assert len(s.store) == 3 and sids[-1] in s.store and sids[0] not in s.store


# ------------------------------------------------------------------ expiry
def test_an_expired_session_is_said_to_be_expired(live_server):
    s = live_server(idle_timeout=0.5, warm=False)
    sid = with_part(s)
    t = time.monotonic()
    while sid in s.store and time.monotonic() - t < 5:
        time.sleep(0.1)
    status, headers, raw = s.request("GET", "/api/model", sid=sid)
    assert status == 200 and headers["X-Rigkit-Session-Expired"] == "1"
    status, new, st = s.json("POST", "/api/op", json_body={"op": "add_part", "stroke": ellipse()}, sid=sid)
    assert status == 409 and "expired" in st["error"] and new and new != sid  # not "draw a part first"


# -------------------------------------------------------------------- bugs
class BuggyStudio(Studio):
    def apply(self, req):
        if isinstance(req, dict) and req.get("op") == "undo":
            raise RuntimeError("boom in /tmp/rigkit-secret/work.py line 3")
        return super().apply(req)


def test_a_bug_answers_500_without_details(live_server):
    s = live_server(warm=False, studio_factory=BuggyStudio)
    sid = with_part(s)
    status, _, raw = s.request("POST", "/api/op", json_body={"op": "undo"}, sid=sid)
    assert status == 500 and json.loads(raw) == {"error": INTERNAL_ERROR}
    assert b"/tmp" not in raw and b"RuntimeError" not in raw and b"boom" not in raw


def test_lone_surrogates_and_huge_integers_are_400(server):
    sid = with_part(server)
    before = model(server, sid)
    for body in (b'{"op": "\\ud800"}', b'{"op": "undo", "\\udfff": 1}', b'{"op": "split_bone", "bone": ' + b"9" * 400 + b"}",
                 b'{"op": "move_joint", "joint": 0, "position": [' + b"9" * 400 + b', 0, 0]}'):
        status, _, raw = server.request("POST", "/api/op", data=body, sid=sid, headers={"Content-Type": "application/json"})
        assert status == 400, (body[:40], raw[:200])
        assert len(json.loads(raw)["error"]) < 300
    assert model(server, sid) == before


# ------------------------------------------------------------ saved sessions
def test_every_saved_session_loads_back(live_server):
    """An import whose session file would be over max_upload is refused, so what the studio saves it can load."""
    obj = (EXAMPLES / "creature.obj").read_text()
    tgf = (EXAMPLES / "creature.tgf").read_text()
    body = len(json.dumps({"obj": obj, "tgf": tgf}))
    # the upload fits, its (compact) session file does not: about 1.8 times the OBJ and TGF for this small rig
    tight = live_server(warm=False, max_upload=int(1.2 * body))
    status, _, st = tight.json("POST", "/api/import?format=obj", json_body={"obj": obj, "tgf": tgf})
    assert status == 400 and "max_upload" in st["error"], st
    roomy = live_server(warm=False, max_upload=40 * body)
    status, sid, st = roomy.json("POST", "/api/import?format=obj", json_body={"obj": obj, "tgf": tgf})
    assert status == 200, st
    status, _, saved = roomy.request("GET", "/api/session.json", sid=sid)
    assert len(saved) <= 40 * body
    status, _, back = roomy.json("POST", "/api/session.json", data=saved, sid=sid, headers={"Content-Type": "application/json"})
    assert status == 200 and back["mesh"] == st["mesh"]
