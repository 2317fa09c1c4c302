"""Keyframes: key/unkey/pose_at, and the GLB animation checked by the Khronos validator and an independent evaluation."""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.core.transforms import axis_angle_quat, quat_to_matrix
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.session import dumps_session, loads_session, replay
from tests.gltf_tools import validate_glb
from tests.sketch.conftest import capsule_stroke


@pytest.fixture(scope="module")
def animated():
    """Two parts (3 + 1 bones: at most 3 influences per vertex, as the GLB keeps 4) and three keys."""
    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((200, 300), (560, 300), 45))
    m.split_bone(0)
    m.split_bone(0)
    m.add_part(capsule_stroke((620, 140), (720, 140), 35))
    b = len(m.skeleton.BE)
    assert b == 4
    qz = lambda a: axis_angle_quat([0, 0, 1.0], a).tolist()  # noqa: E731
    m.key(0.0)
    m.pose([[0, qz(0.4)], [1, qz(-0.7)], [3, axis_angle_quat([1.0, 0, 0], 0.9).tolist()]])
    m.key(0.5)
    m.pose([[0, qz(-0.3)], [2, qz(1.1)], [3, qz(0.2)]])
    m.key(1.25)
    return m


def test_keys_and_pose_at(animated):
    m = animated
    assert m.keys == [0.0, 0.5, 1.25]
    Q0, Q1 = m.pose_at(0.0), m.pose_at(0.5)
    np.testing.assert_allclose(m.pose_at(-0.0), Q0)
    np.testing.assert_allclose(m.pose_at(99.0), m.pose_at(1.25))  # clamped after the last key
    mid = m.pose_at(0.25)
    # per-bone slerp: half way between the keys, the same angle from each
    ang = lambda a, b: 2 * np.arccos(np.clip(np.abs(np.einsum("ij,ij->i", a, b)), 0, 1))  # noqa: E731
    np.testing.assert_allclose(ang(Q0, mid), ang(mid, Q1), atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(mid, axis=1), 1.0)
    for bad in (-1.0, float("nan"), "x", True):
        with pytest.raises(InputError):
            m.pose_at(bad)


def test_key_replace_unkey_undo_and_replay():
    m = RiggedModel((800, 600))
    m.add_part(capsule_stroke((200, 300), (500, 300), 40))
    m.key(1.0)
    m.pose([[0, axis_angle_quat([0, 0, 1.0], 0.5).tolist()]])
    m.key(1.0)  # replaces
    assert m.keys == [1.0]
    np.testing.assert_allclose(m.pose_at(3.0), m.current_pose())
    m.key(2)
    m.unkey(1.0)
    assert m.keys == [2.0]
    with pytest.raises(InputError, match="no key"):
        m.unkey(5)
    m.undo()
    assert m.keys == [1.0, 2.0]
    again = replay(loads_session(dumps_session(m.to_session())))
    assert again.keys == m.keys
    for t in (0.0, 1.5, 2.0):
        np.testing.assert_array_equal(again.pose_at(t), m.pose_at(t))


def _read_glb(data: bytes):
    (jlen,) = struct.unpack_from("<I", data, 12)
    doc = json.loads(data[20 : 20 + jlen])
    blob = data[20 + jlen + 8 :]
    dtypes = {5126: np.float32, 5125: np.uint32, 5123: np.uint16, 5121: np.uint8}
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}

    def acc(i):
        a = doc["accessors"][i]
        v = doc["bufferViews"][a["bufferView"]]
        dt = np.dtype(dtypes[a["componentType"]])
        n = a["count"] * width[a["type"]]
        x = np.frombuffer(blob, dt, n, v.get("byteOffset", 0) + a.get("byteOffset", 0)).astype(np.float64)
        return x.reshape(a["count"], width[a["type"]])

    return doc, acc


def _reference_posed(data: bytes, t: float):
    """glTF semantics, written from the spec: sample the channels at ``t``, node TRS to world, skin, LBS."""
    doc, acc = _read_glb(data)
    nodes = doc["nodes"]
    rot = {i: np.array(n.get("rotation", [0, 0, 0, 1.0])) for i, n in enumerate(nodes)}
    for ch in doc["animations"][0]["channels"]:
        s = doc["animations"][0]["samplers"][ch["sampler"]]
        times, vals = acc(s["input"]).ravel(), acc(s["output"])
        k = int(np.argmin(np.abs(times - t)))
        assert abs(times[k] - t) < 1e-6  # evaluated at a key time
        rot[ch["target"]["node"]] = vals[k]
    local = []
    for i, n in enumerate(nodes):
        M = np.eye(4)
        M[:3, :3] = quat_to_matrix(rot[i][None] / np.linalg.norm(rot[i]))[0]
        M[:3, 3] = n.get("translation", [0, 0, 0])
        local.append(M)
    world = [None] * len(nodes)

    def visit(i, parent):
        world[i] = parent @ local[i]
        for c in nodes[i].get("children", []):
            visit(c, world[i])

    for r in doc["scenes"][0]["nodes"]:
        visit(r, np.eye(4))
    skin = doc["skins"][0]
    ibm = acc(skin["inverseBindMatrices"]).reshape(-1, 4, 4).transpose(0, 2, 1)  # column-major
    J = np.stack([world[j] @ ibm[k] for k, j in enumerate(skin["joints"])])
    prim = doc["meshes"][0]["primitives"][0]["attributes"]
    V, joints, weights = acc(prim["POSITION"]), acc(prim["JOINTS_0"]).astype(int), acc(prim["WEIGHTS_0"])
    Vh = np.column_stack([V, np.ones(len(V))])
    out = np.zeros((len(V), 4))
    for k in range(4):
        out += weights[:, k : k + 1] * np.einsum("nij,nj->ni", J[joints[:, k]], Vh)
    return out[:, :3]


def test_glb_animation_is_valid_and_plays_the_keys(animated, tmp_path):
    m = animated
    path = tmp_path / "anim.glb"
    m.to_glb(path)
    report = validate_glb(path)
    assert report["numErrors"] == 0, report["errors"]
    data = path.read_bytes()
    doc, _ = _read_glb(data)
    (anim,) = doc["animations"]
    assert len(anim["channels"]) == 4 and {c["target"]["path"] for c in anim["channels"]} == {"rotation"}
    assert {s["interpolation"] for s in anim["samplers"]} == {"LINEAR"}
    diag = float(np.linalg.norm(np.ptp(m.mesh.V, axis=0)))
    for t in m.keys:
        want = m.pose(m.pose_at(t), record=False)
        got = _reference_posed(data, t)
        assert np.abs(got - want).max() < 1e-6 * diag, (t, np.abs(got - want).max() / diag)
    # rest and posed exports have no animation
    assert "animations" not in _read_glb(m.to_glb(animation=False))[0]
    assert "animations" not in _read_glb(m.to_glb(posed=True))[0]


def test_posed_obj(animated, tmp_path):
    m = animated
    path = tmp_path / "posed.obj"
    m.to_obj(path)
    lines = [ln.split() for ln in path.read_text().splitlines() if ln.startswith("v ")]
    V = np.array([[float(x) for x in ln[1:]] for ln in lines])
    np.testing.assert_allclose(V, m.posed_vertices(), atol=1e-7)
    assert not np.allclose(V, m.mesh.V, atol=1e-3)


def test_command_writes_the_animation_and_the_posed_obj(animated, tmp_path):
    from rigkit.cli.main import main

    session = tmp_path / "anim.json"
    session.write_text(dumps_session(animated.to_session()))
    out, obj, posed = tmp_path / "m.glb", tmp_path / "m.obj", tmp_path / "posed.glb"
    assert main(["sketch", str(session), "-o", str(out), "--obj", str(obj), "--quiet"]) == 0
    assert main(["sketch", str(session), "-o", str(posed), "--posed", "--quiet"]) == 0
    assert len(_read_glb(out.read_bytes())[0]["animations"][0]["channels"]) == 4
    assert "animations" not in _read_glb(posed.read_bytes())[0]
    V = np.array([[float(x) for x in ln.split()[1:]] for ln in obj.read_text().splitlines() if ln.startswith("v ")])
    np.testing.assert_allclose(V, animated.posed_vertices(), atol=1e-7)
