"""Issue 13 #10 (its own case): an OBJ + TGF whose skeleton is a forest (libigl's armadillo) imports in the studio.

The armadillo's TGF has two trees (upper and lower body) and two point handles
(the ears). The issue's 12.5 MB case (the armadillo subdivided once, 173k
vertices) takes about 35 s here, over the suite's budget, so the suite posts
the armadillo itself (43k vertices, a 3 MB OBJ) through the same HTTP path;
the subdivided case was measured once (numbers in the helper's report).
"""

from __future__ import annotations

import base64
import json

import numpy as np

from rigkit.web.protocol import LIMITS


def test_the_armadillo_imports_over_http_and_its_session_loads_back(live_server, data_dir):
    d = data_dir / "rigs" / "armadillo"
    obj, tgf = (d / "armadillo.obj").read_text(), (d / "armadillo.tgf").read_text()
    server = live_server(warm=False)
    status, sid, st = server.json("POST", "/api/import?format=obj", json_body={"obj": obj, "tgf": tgf})
    assert status == 200, st.get("error")
    assert st["mesh"]["n_vertices"] == 43243 and len(st["parts"]) == 1
    sk = st["skeleton"]
    # 17 joints on bones (the two ears dropped), the 15 bones of the file and one connecting bone: one tree
    assert len(sk["joints"]) == 17 and len(sk["bones"]) == 16
    assert st["notice"] == "joined the skeleton's separate trees with 1 connecting bone and dropped 2 joints on no bone (point handles)"
    assert len({h for (h, _), p in zip(sk["bones"], sk["parents"]) if p < 0}) == 1  # the root bones share one joint
    status, _, session = server.request("GET", "/api/session.json", sid=sid)
    assert status == 200 and len(session) < LIMITS["max_upload"]
    (op,) = json.loads(session)["operations"]
    assert op["op"] == "import_rig" and op["BE"]["shape"] == [16, 2]
    status, sid2, back = server.json("POST", "/api/session.json", data=session,
                                     headers={"Content-Type": "application/json"})
    assert status == 200 and sid2 != sid
    for key in ("position", "index"):
        assert back["mesh"][key] == st["mesh"][key]
    assert back["skin"] == st["skin"] and back["skeleton"] == st["skeleton"]
    # the reloaded session is an editable rig: posing the connecting bone (a spine from the upper body's root to
    # the pelvis) swings the lower body; the head only follows through the spine's own heat weights near the neck
    q = np.tile([0.0, 0.0, 0.0, 1.0], (16, 1))
    q[15] = [np.sin(0.2), 0.0, 0.0, np.cos(0.2)]
    status, _, posed = server.json("POST", "/api/op", json_body={"op": "pose", "rotations": q.tolist()}, sid=sid2)
    assert status == 200, posed.get("error")
    status, _, posed = server.json("GET", "/api/model?posed=1", sid=sid2)
    assert status == 200
    rest = np.frombuffer(base64.b64decode(back["mesh"]["position"]), "<f4").reshape(-1, 3)
    now = np.frombuffer(base64.b64decode(posed["posed_position"]), "<f4").reshape(-1, 3)
    moved = np.linalg.norm(now - rest, axis=1)
    head = rest[:, 1] > np.quantile(rest[:, 1], 0.98)
    feet = rest[:, 1] < np.quantile(rest[:, 1], 0.02)
    assert moved[feet].min() > 0.05
    assert moved[head].mean() < 0.05 * moved[feet].min() and moved[head].max() < 0.15 * moved[feet].min()
