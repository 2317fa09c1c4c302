"""The studio's request layer without a server: page views, state encoding, imports from memory."""

from __future__ import annotations

import base64
from functools import partial

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.core.geometry import winding_number
from rigkit.core.mesh import Mesh
from rigkit.core.transforms import matrix_to_quat
from rigkit.io.gltf import read_glb, skeleton_from_glb
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.part import Canvas, SketchParams, view_rotation
from rigkit.web.protocol import PageView, view
from rigkit.web.studio import Studio
from tests.conftest import EXAMPLES


def _quat_from_matrix(R):
    return matrix_to_quat(R[None])[0]


def test_front_view_at_library_scale_is_identity():
    c = Canvas(800, 600)
    pv = PageView(view({"canvas": [800, 600], "quat": [0, 0, 0, 1], "target": [0, 0, 0], "scale": c.S}), c)
    P = np.array([[0.0, 0.0], [400.0, 300.0], [123.5, 456.25]])
    assert np.allclose(pv.to_library(P), P)
    assert pv.library_view is None  # the front view is sent as no view


@pytest.mark.parametrize("yaw,pitch,zoom,target", [(30, -20, 1.7, (0.1, -0.2, 0.3)), (-75, 10, 0.6, (0.0, 0.4, -0.1))])
def test_orbited_zoomed_panned_view_lands_where_drawn(yaw, pitch, zoom, target):
    """A page pixel and its library pixel name the same world point (up to depth along the view)."""
    c = Canvas(800, 600)
    R = view_rotation({"yaw": yaw, "pitch": pitch})
    page = (1280, 720)
    scale = zoom * max(page) / 2
    tgt = np.asarray(target)
    pv = PageView(view({"canvas": list(page), "quat": _quat_from_matrix(R).tolist(), "target": list(tgt), "scale": scale}), c)
    rng = np.random.default_rng(0)
    P = rng.uniform([0, 0], page, size=(20, 2))
    # the page's orthographic camera: pixel -> world on the plane through the target
    X = tgt + np.outer((P[:, 0] - page[0] / 2) / scale, R[:, 0]) + np.outer((page[1] / 2 - P[:, 1]) / scale, R[:, 1])
    L = pv.to_library(P)
    Y = c.to_world(L, R)  # the library's mapping, camera plane through the origin
    d = R[:, 2]
    assert np.allclose(X - np.outer(X @ d, d), Y, atol=1e-9)
    assert np.allclose(np.asarray(pv.library_view["quat"]), _quat_from_matrix(R), atol=1e-8)


def test_view_validation():
    for bad in ("front", {"quat": [0, 0, 0, 0]}, {"scale": -1}, {"canvas": [0, 10]}, {"eye": [0, 0, 1]},
                {"target": [0, float("nan"), 0]}, {"quat": [1, 2, 3]}):
        with pytest.raises(InputError):
            view(bad)


def test_state_encodes_the_model():
    st = Studio()
    t = np.linspace(0, 2 * np.pi, 150, endpoint=False)
    out = st.apply({"op": "add_part", "stroke": np.c_[400 + 150 * np.cos(t), 300 + 60 * np.sin(t)].tolist()})
    m = st.model
    V = np.frombuffer(base64.b64decode(out["mesh"]["position"]), "<f4").reshape(-1, 3)
    F = np.frombuffer(base64.b64decode(out["mesh"]["index"]), "<u4").reshape(-1, 3)
    assert np.allclose(V, m.mesh.V, atol=1e-6) and np.array_equal(F, m.mesh.F)
    idx = np.frombuffer(base64.b64decode(out["skin"]["index"]), "<u2").reshape(-1, 4)
    w = np.frombuffer(base64.b64decode(out["skin"]["weight"]), "<f4").reshape(-1, 4)
    assert idx.shape == (m.mesh.n_vertices, 4) and np.allclose(w.sum(1), 1, atol=1e-6)
    assert np.array_equal(np.argmax(m.W, axis=1), idx[np.arange(len(idx)), np.argmax(w, axis=1)])
    assert out["skeleton"]["bones"] == m.skeleton.tree.BE.tolist()
    assert out["parts"][0]["joints"] == list(range(m.skeleton.n_joints))


def test_glb_skeleton_round_trip(tmp_path):
    """Without stored tails (another tool's file): the same bones, leaf tips estimated inside the mesh."""
    st = Studio()
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    r = 1 + 0.45 * np.cos(3 * t)  # a three-lobed outline: a branching skeleton
    st.apply({"op": "add_part", "stroke": np.c_[400 + 170 * r * np.cos(t), 300 + 170 * r * np.sin(t)].tolist()})
    st.apply({"op": "split_bone", "bone": 0})  # a chain too: bone 0 gets a child
    m = st.model
    p = tmp_path / "m.glb"
    p.write_bytes(m.to_glb())
    g = read_glb(p)
    sk = skeleton_from_glb(g.bone_heads, g.bone_parents, Mesh(g.V, g.F), "m.glb")
    tree = m.skeleton.tree
    assert sk.n_bones == m.skeleton.n_bones
    # every bone starts where the original starts; inner bones also end where they ended
    assert np.allclose(sk.C[sk.BE[:, 0]], m.skeleton.C[tree.BE[:, 0]], atol=1e-6)
    inner = np.isin(np.arange(sk.n_bones), tree.P)
    assert inner.any()
    assert np.allclose(sk.C[sk.BE[inner, 1]], m.skeleton.C[tree.BE[inner, 1]], atol=1e-6)
    assert g.W.shape == m.W.shape
    # with the file's weights, the estimated leaf tips lie inside the mesh
    skw = skeleton_from_glb(g.bone_heads, g.bone_parents, Mesh(g.V, g.F), "m.glb", g.W)
    tips = skw.C[skw.BE[~inner, 1]]
    assert (np.asarray(winding_number(g.V, g.F, tips)) > 0.5).all()


def test_import_obj_tgf_then_save_and_load():
    """An imported OBJ + TGF becomes an editable, poseable part that survives save/load."""
    st = Studio()
    out = st.import_obj_tgf((EXAMPLES / "creature.obj").read_text(), (EXAMPLES / "creature.tgf").read_text())
    m = st.model
    assert out["mesh"]["closed"] and len(out["skeleton"]["bones"]) == m.skeleton.n_bones > 1
    assert np.allclose(m.W.sum(axis=1), 1)
    assert out["can_undo"]
    # pose it: a bone rotation moves vertices
    q = np.tile([0.0, 0.0, 0.0, 1.0], (m.skeleton.n_bones, 1))
    q[1] = [0.0, 0.0, np.sin(0.4), np.cos(0.4)]
    st.apply({"op": "pose", "rotations": q.tolist()})
    assert np.abs(m.posed_vertices() - m.mesh.V).max() > 1e-3
    text = st.session_json()
    other = Studio()
    back = other.load_session(text)
    assert back["mesh"]["position"] == st.state()["mesh"]["position"]
    assert np.allclose(other.model.W, m.W, atol=1e-5)
    assert np.allclose(other.model.current_pose(), m.current_pose())


def _branching_model():
    st = Studio()
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    r = 1 + 0.45 * np.cos(3 * t)
    st.apply({"op": "add_part", "stroke": np.c_[400 + 170 * r * np.cos(t), 300 + 170 * r * np.sin(t)].tolist()})
    st.apply({"op": "split_bone", "bone": 0})
    return st


def test_glb_import_recovers_the_skeleton_exactly(tmp_path):
    """A GLB written by the library comes back with every joint, leaf tips included, as an editable part."""
    st = _branching_model()
    m = st.model
    data = m.to_glb()
    p = tmp_path / "m.glb"
    p.write_bytes(data)
    g = read_glb(p)
    assert not g.bone_tails_estimated.any()
    sk = skeleton_from_glb(g.bone_heads, g.bone_parents, Mesh(g.V, g.F), "m.glb", g.W, g.bone_tails)
    ref = m.skeleton
    tree = ref.tree
    assert sk.n_joints == ref.n_joints and sk.n_bones == ref.n_bones
    np.testing.assert_allclose(sk.C[sk.BE], ref.C[tree.BE], rtol=0, atol=1e-14)
    # through the studio: the imported model is one part with the same bones, editable and saved
    other = Studio()
    out = other.import_glb(data)
    assert out["mesh"]["closed"] and len(other.model.parts) == 1
    q = other.model.parts[0]
    np.testing.assert_allclose(q.skeleton.C[q.skeleton.tree.BE], ref.C[tree.BE], rtol=0, atol=1e-14)
    np.testing.assert_allclose(q.mesh.V, m.mesh.V, atol=1e-6)
    assert [o["op"] for o in other.model.operations] == ["import_rig"]
    other.apply({"op": "cut", "stroke": [[400, 0], [400, 600]]})
    assert len(other.model.parts) == 2
    again = Studio()
    again.load_session(other.session_json())
    assert again.state()["mesh"]["position"] == other.state()["mesh"]["position"]


def test_glb_import_of_a_two_part_model_gives_two_parts():
    """A model exported with several parts (a skeleton forest) is imported as one part per tree."""
    st = Studio()
    t = np.linspace(0, 2 * np.pi, 120, endpoint=False)
    st.apply({"op": "add_part", "stroke": np.c_[250 + 120 * np.cos(t), 300 + 50 * np.sin(t)].tolist()})
    st.apply({"op": "add_part", "stroke": np.c_[600 + 40 * np.cos(t), 300 + 120 * np.sin(t)].tolist()})
    m = st.model
    other = Studio()
    other.import_glb(m.to_glb())
    assert len(other.model.parts) == 2
    for a, b in zip(m.parts, other.model.parts):
        assert a.mesh.n_vertices == b.mesh.n_vertices and a.skeleton.n_bones == b.skeleton.n_bones
        np.testing.assert_allclose(a.mesh.V, b.mesh.V, atol=1e-6)
        np.testing.assert_allclose(a.W, b.W, atol=1e-6)  # 4 influences: exact for few bones


def test_no_studio_specific_model():
    """The studio drives the library's own RiggedModel (imports are library operations)."""
    import rigkit.web.studio as studio

    assert type(Studio().model) is RiggedModel
    assert not hasattr(studio, "studio_model_class")


def test_imports_are_read_from_memory():
    """Uploads never touch the disk: no file is opened while an OBJ + TGF or a GLB is imported."""
    import sys

    obj, tgf = (EXAMPLES / "creature.obj").read_text(), (EXAMPLES / "creature.tgf").read_text()
    glb = _branching_model().model.to_glb()
    Studio().import_obj_tgf(obj, tgf)  # once first, so that lazy imports of modules are done
    Studio().import_glb(glb)
    opened, active = [], [True]

    def hook(event, args):
        if active[0] and event == "open":
            opened.append(args[0])

    sys.addaudithook(hook)  # cannot be removed: switched off at the end
    try:
        a, b = Studio(), Studio()
        a.import_obj_tgf(obj, tgf)
        b.import_glb(glb)
    finally:
        active[0] = False
    assert not opened, opened
    assert a.n_parts == 1 and b.n_parts == 1


def test_import_errors_name_the_upload_not_a_path():
    st = Studio()
    with pytest.raises(InputError, match=r"^import\.obj: face 0 has vertex index 9"):
        st.import_obj_tgf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "1 0 0 0\n2 1 0 0\n#\n1 2\n")
    with pytest.raises(InputError, match=r"^import\.glb: not a binary glTF"):
        st.import_glb(b"solid stl")
    assert st.n_parts == 0 and st.rev == 0


def test_a_large_obj_import_saves_and_loads_back(live_server, data_dir):
    """Issue 13 #10: a large imported rig (the elephant subdivided twice: 96k vertices, a 7 MB OBJ) saves to a compact
    session file that the studio loads back bit for bit, within the upload limit (which is not raised: 32 MiB
    already takes the issue's 12.5 MB OBJ, and its compact session is about 1.7 times the OBJ, ~21 MB)."""
    import io
    import json

    from rigkit.field.quad.pipeline import midpoint_subdivide
    from rigkit.io.meshes import read_mesh, write_mesh
    from rigkit.web.protocol import LIMITS

    m = read_mesh(data_dir / "rigs" / "elephant" / "elephant.obj")
    V, F = m.V, m.F
    for _ in range(2):
        V, F, _parent = midpoint_subdivide(V, F)
    buf = io.StringIO()
    write_mesh(buf, Mesh(V, F), format="obj")
    obj = buf.getvalue()
    assert len(V) > 90_000 and len(obj) > 6e6
    server = live_server(warm=False)
    body = {"obj": obj, "tgf": (data_dir / "rigs" / "elephant" / "elephant.tgf").read_text()}
    status, sid, st = server.json("POST", "/api/import?format=obj", json_body=body)
    assert status == 200 and st["mesh"]["n_vertices"] == len(V), st.get("error")
    status, _, session = server.request("GET", "/api/session.json", sid=sid)
    assert status == 200 and len(session) < LIMITS["max_upload"]
    assert len(session) < 2.2 * len(obj)  # compact: not the 76 MB of the old list encoding
    assert json.loads(session)["operations"][0]["op"] == "import_rig"
    status, sid2, back = server.json("POST", "/api/session.json", data=session, headers={"Content-Type": "application/json"})
    assert status == 200 and sid2 != sid
    for key in ("position", "index"):
        assert back["mesh"][key] == st["mesh"][key]
    assert back["skin"] == st["skin"] and back["skeleton"] == st["skeleton"]


def test_the_merge_preview_radius_is_the_sessions_setting():
    """The page's merge preview snaps where the library will: state.merge_snap follows SketchParams.merge_snap_px."""
    wide = Studio(model_factory=partial(RiggedModel, params=SketchParams(merge_snap_px=50.0)))
    assert wide.state()["merge_snap"] == 50.0 / 400  # 50 reference px on the 800 x 600 canvas: 400 px per world unit
    assert Studio().state()["merge_snap"] == 25.0 / 400
