"""GLB export: Khronos validator on exported files, and read-back comparisons."""

from __future__ import annotations

import json
import struct
import subprocess

import numpy as np
import pytest
import trimesh

from rigkit.core import InputError, Mesh, Skeleton
from rigkit.io.gltf import GlbData, read_glb, skin_influences, write_glb
from tests.gltf_tools import SCRIPT, require_validator


def _assert_clean(report):
    assert report["numErrors"] == 0, report["errors"]
    assert report["numWarnings"] == 0, report["warnings"]


@pytest.fixture(scope="module")
def ict(data_dir):
    z = np.load(data_dir / "faces" / "ict" / "ict_skin_blendshapes.npz")
    Q = z["faces"].astype(np.int64)
    assert (Q >= 0).all()  # all quads (README: no -1 padding)
    F = np.concatenate([Q[:, [0, 1, 2]], Q[:, [0, 2, 3]]])  # fan triangulation of each quad
    mesh = Mesh(z["neutral"], F)
    pick = [0, 7, 20, 30, 52]
    return mesh, z["expression_deltas"][pick], [str(s) for s in z["expression_names"][pick]]


def _tube(n_ring=12, n_len=9, length=3.0, radius=0.4):
    """A closed cylinder along x (caps fanned to centre vertices)."""
    t = np.linspace(0, 2 * np.pi, n_ring, endpoint=False)
    x = np.linspace(0, length, n_len)
    V = np.stack(np.broadcast_arrays(x[:, None], radius * np.cos(t)[None], radius * np.sin(t)[None]), -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n_len - 1), np.arange(n_ring), indexing="ij")
    a, b = i * n_ring + j, i * n_ring + (j + 1) % n_ring
    c, d = a + n_ring, b + n_ring
    F = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([b, d, c], -1).reshape(-1, 3)])
    c0, c1 = len(V), len(V) + 1
    V = np.vstack([V, [[0, 0, 0], [length, 0, 0]]])
    ring0, ring1 = np.arange(n_ring), (n_len - 1) * n_ring + np.arange(n_ring)
    cap0 = np.stack([np.full(n_ring, c0), np.roll(ring0, -1), ring0], -1)
    cap1 = np.stack([np.full(n_ring, c1), ring1, np.roll(ring1, -1)], -1)
    return Mesh(V, np.concatenate([F, cap0, cap1]))


# ------------------------------------------------------------ the validator itself
def test_validator_flags_a_broken_file(tmp_path, gltf_validate):
    """The fixture must really detect errors (otherwise 'zero errors' proves nothing)."""
    mesh = _tube()
    good = tmp_path / "good.glb"
    write_glb(good, mesh)
    _assert_clean(gltf_validate(good))
    data = good.read_bytes()
    jlen = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20 : 20 + jlen])
    doc["accessors"][0]["max"] = [v + 1.0 for v in doc["accessors"][0]["max"]]  # POSITION bounds now wrong
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    rest = data[20 + jlen :]
    bad = tmp_path / "bad.glb"
    bad.write_bytes(b"glTF" + struct.pack("<II", 2, 20 + len(js) + len(rest)) + struct.pack("<I", len(js)) + b"JSON" + js + rest)
    report = gltf_validate(bad)
    assert report["numErrors"] >= 1
    assert any(m["code"] == "ACCESSOR_MAX_MISMATCH" for m in report["messages"])


# ------------------------------------------------------------------- skinned arm
def test_skinned_arm_validates_and_reads_back(tmp_path, arm, gltf_validate):
    mesh, skel, W = arm
    out = tmp_path / "arm.glb"
    write_glb(out, mesh, skeleton=skel, W=W)
    report = gltf_validate(out)
    _assert_clean(report)
    assert report["info"]["hasSkins"] and report["info"]["maxInfluences"] == 4
    assert report["info"]["totalVertexCount"] == mesh.n_vertices
    assert report["info"]["totalTriangleCount"] == mesh.n_faces

    g = read_glb(out)
    assert isinstance(g, GlbData)
    np.testing.assert_allclose(g.V, mesh.V, rtol=0, atol=1e-6 * mesh.bbox_diagonal)
    np.testing.assert_array_equal(g.V, mesh.V.astype(np.float32))
    np.testing.assert_array_equal(g.F, mesh.F)
    assert g.bone_names == skel.names
    np.testing.assert_array_equal(g.bone_parents, skel.tree.P)
    np.testing.assert_allclose(g.bone_heads, skel.C[skel.tree.BE[:, 0]], atol=1e-12)
    # weights: the 4 strongest (here: all 4 bones) renormalised to sum 1
    ref = np.clip(W, 0, None)
    ref = ref / ref.sum(axis=1, keepdims=True)
    np.testing.assert_allclose(g.W, ref, atol=1e-6)
    np.testing.assert_allclose(g.W.sum(axis=1), 1.0, atol=1e-6)
    assert g.morph_deltas is None and g.morph_names == ()

    # an independent reader (trimesh's glTF loader and scene graph) agrees
    scene = trimesh.load(out, process=False)
    (geom,) = scene.geometry.values()
    np.testing.assert_array_equal(geom.vertices, mesh.V.astype(np.float32))
    np.testing.assert_array_equal(geom.faces, mesh.F)
    for name, head in zip(skel.names, skel.C[skel.tree.BE[:, 0]]):
        world, _ = scene.graph.get(name)
        np.testing.assert_allclose(world[:3, 3], head, atol=1e-12)
        np.testing.assert_allclose(world[:3, :3], np.eye(3))  # identity rest rotations


def test_validator_script_takes_several_files(tmp_path):
    """tests/tools/validate_gltf.mjs prints one report per file and exits 1 on errors."""
    good = tmp_path / "good.glb"
    write_glb(good, _tube())
    bad = tmp_path / "bad.glb"
    bad.write_bytes(b"glTF" + struct.pack("<II", 2, 12))  # header only: no JSON chunk
    proc = subprocess.run([require_validator(), str(SCRIPT), str(good), str(bad)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 1, proc.stderr
    reports = json.loads(proc.stdout)
    assert [r["uri"] for r in reports] == ["good.glb", "bad.glb"]
    assert reports[0]["issues"]["numErrors"] == 0 and reports[1]["issues"]["numErrors"] > 0


def test_top4_of_many_bones_renormalised(tmp_path, gltf_validate):
    """With 9 bones and 5+ non-zero weights per vertex, only the 4 largest survive."""
    mesh = _tube()
    C = np.stack([np.linspace(0, 3, 10), np.zeros(10), np.zeros(10)], 1)
    skel = Skeleton(C, np.stack([np.arange(9), np.arange(1, 10)], 1), names=[f"seg{i}" for i in range(9)])
    rng = np.random.default_rng(3)
    W = rng.random((mesh.n_vertices, 9)) + 0.01
    W /= W.sum(1, keepdims=True)
    out = tmp_path / "top4.glb"
    write_glb(out, mesh, skeleton=skel, W=W)
    _assert_clean(gltf_validate(out))
    g = read_glb(out)
    order = np.argsort(-W, axis=1)
    expect = np.zeros_like(W)
    rows = np.arange(len(W))[:, None]
    expect[rows, order[:, :4]] = W[rows, order[:, :4]]
    expect /= expect.sum(1, keepdims=True)
    np.testing.assert_allclose(g.W, expect, atol=1e-6)
    assert ((g.W > 0).sum(axis=1) == 4).all()
    assert g.bone_names == skel.names
    np.testing.assert_array_equal(g.bone_parents, np.arange(-1, 8))


@pytest.mark.parametrize("k, sets", [(1, 1), (6, 2), (9, 3)])
def test_more_than_four_influences_go_to_further_joint_sets(tmp_path, gltf_validate, k, sets):
    """K influences: ceil(K / 4) JOINTS_n/WEIGHTS_n sets, the K largest weights kept and renormalised over all sets."""
    mesh = _tube()
    C = np.stack([np.linspace(0, 3, 10), np.zeros(10), np.zeros(10)], 1)
    skel = Skeleton(C, np.stack([np.arange(9), np.arange(1, 10)], 1))
    W = np.random.default_rng(5).random((mesh.n_vertices, 9)) + 0.01
    W /= W.sum(1, keepdims=True)
    out = tmp_path / f"k{k}.glb"
    write_glb(out, mesh, skeleton=skel, W=W, max_influences=k)
    _assert_clean(gltf_validate(out))
    doc = json.loads(out.read_bytes()[20 : 20 + struct.unpack("<I", out.read_bytes()[12:16])[0]])
    attrs = doc["meshes"][0]["primitives"][0]["attributes"]
    assert sorted(a for a in attrs if a.startswith("JOINTS_")) == [f"JOINTS_{i}" for i in range(sets)]
    assert sorted(a for a in attrs if a.startswith("WEIGHTS_")) == [f"WEIGHTS_{i}" for i in range(sets)]
    g = read_glb(out)
    order = np.argsort(-W, axis=1)
    rows = np.arange(len(W))[:, None]
    expect = np.zeros_like(W)
    expect[rows, order[:, :k]] = W[rows, order[:, :k]]
    expect /= expect.sum(1, keepdims=True)
    np.testing.assert_allclose(g.W, expect, atol=1e-6)
    assert ((g.W > 0).sum(axis=1) == k).all()


def test_max_influences_below_one_is_an_input_error(tmp_path):
    mesh = _tube()
    skel = Skeleton([[0.0, 0, 0], [3.0, 0, 0]], [[0, 1]])
    with pytest.raises(InputError, match="max_influences"):
        write_glb(tmp_path / "x.glb", mesh, skeleton=skel, W=np.ones((mesh.n_vertices, 1)), max_influences=0)
    assert not (tmp_path / "x.glb").exists()


def test_zero_weight_vertices_bind_to_nearest_bone(tmp_path, gltf_validate):
    mesh = _tube()
    C = np.array([[0.0, 0, 0], [1.5, 0, 0], [3.0, 0, 0]])
    skel = Skeleton(C, [[0, 1], [1, 2]])
    W = np.zeros((mesh.n_vertices, 2))
    W[mesh.V[:, 0] < 0.5, 0] = 1.0  # only the first few rings carry weights
    joints, weights, fallback = skin_influences(mesh, skel, W)
    assert fallback.sum() == (mesh.V[:, 0] >= 0.5).sum()
    out = tmp_path / "fallback.glb"
    write_glb(out, mesh, skeleton=skel, W=W)
    _assert_clean(gltf_validate(out))
    g = read_glb(out)
    nearest = np.where(mesh.V[:, 0] < 1.5, 0, 1)
    clear = fallback & (np.abs(mesh.V[:, 0] - 1.5) > 1e-9)  # the ring at the joint is a tie
    assert clear.sum() > 0.5 * fallback.sum()
    np.testing.assert_array_equal(np.argmax(g.W, axis=1)[clear], nearest[clear])
    np.testing.assert_allclose(g.W.max(axis=1), 1.0)
    # the ring at the joint is equally near both bones: it goes to the first, whatever the rounding
    tie = fallback & ~clear
    assert tie.any() and (joints[tie, 0] == 0).all()


def test_more_than_256_bones_uses_unsigned_short_joints(tmp_path, gltf_validate):
    mesh = _tube(n_ring=8, n_len=40)
    nb = 300
    C = np.stack([np.linspace(0, 3, nb + 1), np.zeros(nb + 1), np.zeros(nb + 1)], 1)
    skel = Skeleton(C, np.stack([np.arange(nb), np.arange(1, nb + 1)], 1))
    W = np.random.default_rng(0).random((mesh.n_vertices, nb))
    out = tmp_path / "many.glb"
    write_glb(out, mesh, skeleton=skel, W=W)
    _assert_clean(gltf_validate(out))
    g = read_glb(out)
    assert g.W.shape == (mesh.n_vertices, nb)
    np.testing.assert_array_equal(np.argmax(g.W, 1), np.argmax(W, 1))


# ------------------------------------------------------------------ morph targets
def test_morph_targets_validate_and_read_back(tmp_path, ict, gltf_validate):
    mesh, D, names = ict
    out = tmp_path / "face.glb"
    write_glb(out, mesh, morph_deltas=D, morph_names=names)
    report = gltf_validate(out)
    _assert_clean(report)
    assert report["info"]["hasMorphTargets"]
    g = read_glb(out)
    assert g.morph_names == tuple(names)
    np.testing.assert_array_equal(g.morph_deltas, D.astype(np.float32))
    np.testing.assert_array_equal(g.F, mesh.F)
    assert g.W is None and g.bone_names == ()


def test_skin_and_morph_combined(tmp_path, ict, gltf_validate):
    mesh, D, names = ict
    lo, hi = mesh.V.min(0), mesh.V.max(0)
    mid = 0.5 * (lo + hi)
    C = np.array([[mid[0], lo[1], mid[2]], [mid[0], mid[1], mid[2]], [mid[0], hi[1], mid[2]]])
    skel = Skeleton(C, [[0, 1], [1, 2]], names=("neck", "head"))
    t = (mesh.V[:, 1] - lo[1]) / (hi[1] - lo[1])
    W = np.stack([1 - t, t], 1)
    out = tmp_path / "both.glb"
    write_glb(out, mesh, skeleton=skel, W=W, morph_deltas=D[:2], morph_names=names[:2], name="face")
    report = gltf_validate(out)
    _assert_clean(report)
    assert report["info"]["hasSkins"] and report["info"]["hasMorphTargets"]
    g = read_glb(out)
    np.testing.assert_allclose(g.W, W, atol=1e-6)
    np.testing.assert_array_equal(g.morph_deltas, D[:2].astype(np.float32))
    assert g.bone_names == ("neck", "head")


# -------------------------------------------------------------- cycles, forests
def test_skeleton_with_cycle_and_forest_exports_valid(tmp_path, gltf_validate):
    mesh = _tube()
    # a square loop 0-1-2-3-0 with a tail 3-4, plus a separate two-bone chain 5-6-7
    C = np.array([[0, 0, 0], [1, 0, 0], [1, 0.3, 0], [0, 0.3, 0], [0, 0.6, 0.0],
                  [2, 0, 0], [2.5, 0, 0], [3, 0, 0.0]])
    BE = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [3, 4], [5, 6], [6, 7]])
    skel = Skeleton(C, BE)
    assert len(skel.tree.cycle_bones) == 1 and len(skel.tree.root_joints) == 2
    W = np.random.default_rng(1).random((mesh.n_vertices, len(BE)))
    out = tmp_path / "loop.glb"
    write_glb(out, mesh, skeleton=skel, W=W)
    _assert_clean(gltf_validate(out))
    g = read_glb(out)
    np.testing.assert_array_equal(g.bone_parents, skel.tree.P)
    np.testing.assert_allclose(g.bone_heads, C[skel.tree.BE[:, 0]], atol=1e-12)


# --------------------------------------------------------------------- bad input
def test_bad_weights_and_deltas_raise(tmp_path, arm):
    mesh, skel, W = arm
    out = tmp_path / "x.glb"
    with pytest.raises(InputError, match="shape"):
        write_glb(out, mesh, skeleton=skel, W=W[:, :3])
    with pytest.raises(InputError, match="shape"):
        write_glb(out, mesh, skeleton=skel, W=W[:-1])
    Wn = W.copy()
    Wn[5, 1] = np.nan
    with pytest.raises(InputError, match="NaN"):
        write_glb(out, mesh, skeleton=skel, W=Wn)
    with pytest.raises(InputError, match="both"):
        write_glb(out, mesh, skeleton=skel)
    D = np.zeros((2, mesh.n_vertices, 3))
    with pytest.raises(InputError, match="shape"):
        write_glb(out, mesh, morph_deltas=D[:, :-1])
    D[1, 3, 2] = np.inf
    with pytest.raises(InputError, match="target 1"):
        write_glb(out, mesh, morph_deltas=D)
    with pytest.raises(InputError, match="names"):
        write_glb(out, mesh, morph_deltas=D[:1], morph_names=["a", "b"])
    assert not out.exists() and not list(tmp_path.iterdir())  # nothing half-written


def test_too_many_bones_raises(tmp_path):
    mesh = _tube(n_ring=4, n_len=3)
    nb = 65536
    C = np.stack([np.arange(nb + 1.0), np.zeros(nb + 1), np.zeros(nb + 1)], 1)
    skel = Skeleton(C, np.stack([np.arange(nb), np.arange(1, nb + 1)], 1))
    with pytest.raises(InputError, match="65535"):
        write_glb(tmp_path / "x.glb", mesh, skeleton=skel, W=np.ones((mesh.n_vertices, nb)))


def test_read_rejects_non_glb_and_truncated(tmp_path):
    mesh = _tube()
    good = tmp_path / "good.glb"
    write_glb(good, mesh, morph_deltas=np.ones((1, mesh.n_vertices, 3)))
    data = good.read_bytes()
    cases = {
        "text.glb": b"this is not a glb file",
        "short.glb": data[:10],
        "cut.glb": data[: len(data) // 2],
        "nojson.glb": data[:12] + struct.pack("<II", 4, 0x004E4942) + b"\0\0\0\0",
        "badjson.glb": b"glTF" + struct.pack("<II", 2, 24) + struct.pack("<I", 4) + b"JSON" + b"{{{{",
    }
    for name, content in cases.items():
        p = tmp_path / name
        p.write_bytes(content)
        with pytest.raises(InputError) as exc:
            read_glb(p)
        assert name in str(exc.value)
    empty = tmp_path / "empty.glb"
    empty.write_bytes(b"")
    with pytest.raises(InputError, match="empty"):
        read_glb(empty)
    with pytest.raises(InputError, match="does not exist"):
        read_glb(tmp_path / "missing.glb")
    # a header claiming more data than there is
    lying = tmp_path / "lying.glb"
    lying.write_bytes(data[:8] + struct.pack("<I", len(data) + 100) + data[12:])
    with pytest.raises(InputError, match="truncated"):
        read_glb(lying)


# ------------------------------------------------------------------- bone tails
def _strip_tails(src, dst, replace=None):
    """A copy of a GLB without the ``extras.tail`` of its nodes (as another tool would write it), or with them replaced."""
    data = src.read_bytes()
    jlen = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20 : 20 + jlen])
    for node in doc["nodes"]:
        if replace is None:
            node.pop("extras", None)
        elif "extras" in node:
            node["extras"]["tail"] = replace
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    rest = data[20 + jlen :]
    dst.write_bytes(b"glTF" + struct.pack("<II", 2, 20 + len(js) + len(rest)) + struct.pack("<I", len(js)) + b"JSON" + js + rest)


def test_bone_tails_round_trip_exactly(tmp_path, gltf_validate):
    """Every bone's end joint, leaves and cycle bones included, comes back from the file."""
    mesh = _tube()
    # a branching tree with leaves in several directions, a cycle, and a second tree
    C = np.array([[0.2, 0, 0], [1.0, 0, 0], [1.8, 0.2, 0.1], [1.6, -0.3, 0.05], [2.6, 0.25, 0.0],
                  [1.4, 0.1, -0.2], [2.9, 0, 0], [3.0, 0.1, 0.1]])
    BE = np.array([[0, 1], [1, 2], [1, 3], [2, 4], [3, 5], [5, 1], [6, 7]])
    skel = Skeleton(C, BE, names=[f"b{i}" for i in range(len(BE))])
    W = np.random.default_rng(2).random((mesh.n_vertices, len(BE)))
    out = tmp_path / "tails.glb"
    write_glb(out, mesh, skeleton=skel, W=W)
    _assert_clean(gltf_validate(out))
    g = read_glb(out)
    tree = skel.tree
    assert not g.bone_tails_estimated.any()
    np.testing.assert_allclose(g.bone_heads, C[tree.BE[:, 0]], rtol=0, atol=1e-15)
    np.testing.assert_allclose(g.bone_tails, C[tree.BE[:, 1]], rtol=0, atol=1e-15)
    # trimesh's scene graph agrees on where the stored tail lies: head + local tail (identity rotations)
    doc_nodes = {n["name"]: n for n in json.loads(out.read_bytes()[20 : 20 + struct.unpack_from("<I", out.read_bytes(), 12)[0]])["nodes"]}
    scene = trimesh.load(out, process=False)
    for name, tail in zip(skel.names, C[tree.BE[:, 1]]):
        world, _ = scene.graph.get(name)
        np.testing.assert_allclose(world[:3, :3] @ doc_nodes[name]["extras"]["tail"] + world[:3, 3], tail, atol=1e-12)


def test_bone_tails_without_extras_fall_back(tmp_path, arm):
    """A file without stored tails: inner bones end at their child, leaf tips are estimated inside the mesh."""
    from rigkit.core.geometry import winding_number

    mesh, skel, W = arm
    out = tmp_path / "arm.glb"
    write_glb(out, mesh, skeleton=skel, W=W)
    other = tmp_path / "other.glb"
    _strip_tails(out, other)
    g = read_glb(other)
    tree = skel.tree
    leaf = ~np.isin(np.arange(skel.n_bones), tree.P)
    np.testing.assert_array_equal(g.bone_tails_estimated, leaf)
    np.testing.assert_allclose(g.bone_tails[~leaf], skel.C[tree.BE[~leaf, 1]], atol=1e-12)
    assert (np.asarray(winding_number(mesh.V, mesh.F, g.bone_tails[leaf])) > 0.5).all()
    assert (np.linalg.norm(g.bone_tails[leaf] - g.bone_heads[leaf], axis=1) > 0).all()
    # malformed stored tails are ignored, not trusted: the same fallback
    for bad in (["x", 0, 0], [1.0, 2.0], {"x": 1}):
        _strip_tails(out, other, replace=bad)
        g2 = read_glb(other)
        np.testing.assert_array_equal(g2.bone_tails_estimated, leaf)
        np.testing.assert_array_equal(g2.bone_tails, g.bone_tails)


def test_mesh_without_skin_has_no_tails(tmp_path):
    out = tmp_path / "plain.glb"
    write_glb(out, _tube())
    g = read_glb(out)
    assert g.bone_tails.shape == (0, 3) and g.bone_tails_estimated.shape == (0,)
