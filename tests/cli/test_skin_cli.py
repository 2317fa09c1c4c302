"""``rigkit skin`` end to end, and its behaviour on bad input."""

import json
import subprocess
import sys

import numpy as np
import pytest

from rigkit.cli.main import main
from rigkit.io import read_dmat, read_mesh, write_dmat
from tests.conftest import DATA, EXAMPLES


def run_cli(*argv):
    """Run the real command in a subprocess: exit status and stderr lines."""
    p = subprocess.run([sys.executable, "-m", "rigkit.cli.main", *map(str, argv)], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def test_skin_creature_end_to_end(tmp_path, gltf_validate):
    out = tmp_path / "c.glb"
    code = main([
        "skin", str(EXAMPLES / "creature.obj"), str(EXAMPLES / "creature.tgf"), "-o", str(out), "--skinning", "heat",
        "--weights-out", str(tmp_path / "w.dmat"), "--pose", str(EXAMPLES / "creature-pose.dmat"),
        "--posed-out", str(tmp_path / "posed.obj"), "--png", str(tmp_path / "fig.png"),
        "--json", str(tmp_path / "s.json"), "--quiet",
    ])
    assert code == 0
    stats = json.loads((tmp_path / "s.json").read_text())
    for key in ("vertices", "faces", "bones", "method", "time_s", "min_weight", "max_weight",
                "max_partition_error", "unreached_vertices"):
        assert key in stats
    assert stats["bones"] == 19 and stats["method"] == "heat"
    assert stats["max_partition_error"] < 1e-8 and stats["min_weight"] >= 0 and stats["max_weight"] <= 1
    W = read_dmat(tmp_path / "w.dmat")
    assert W.shape == (stats["vertices"], 19)
    rest = read_mesh(EXAMPLES / "creature.obj")
    posed = read_mesh(tmp_path / "posed.obj")
    assert np.abs(posed.V - rest.V).max() > 0.05  # the pose moved the legs and tail
    assert (tmp_path / "fig.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    report = gltf_validate(out)
    assert report["issues"]["numErrors"] == 0


@pytest.mark.parametrize(
    "name, content, expect",
    [
        ("empty.obj", "", "empty.obj: file is empty"),
        ("noheader.off", "8 12 0\n0 0 0\n", "not an OFF"),
        ("nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "non-finite"),
        ("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "out of range"),
        ("nofaces.obj", "v 0 0 0\nv 1 0 0\n", "no faces"),
    ],
)
def test_bad_mesh_exits_2_with_one_line(tmp_path, name, content, expect):
    (tmp_path / name).write_text(content)
    out = tmp_path / "out.glb"
    code, _, err = run_cli("skin", tmp_path / name, EXAMPLES / "creature.tgf", "-o", out, "--quiet")
    assert code == 2
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and expect in lines[0] and name in lines[0] and "Traceback" not in err
    assert not out.exists() and not list(tmp_path.glob(".out.glb*"))


def test_truncated_off_and_missing_joint(tmp_path):
    (tmp_path / "t.off").write_text("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n")
    code, _, err = run_cli("skin", tmp_path / "t.off", EXAMPLES / "creature.tgf", "-o", tmp_path / "o.glb")
    assert code == 2 and "truncated OFF" in err
    (tmp_path / "r.tgf").write_text("1 0 0 0\n2 1 0 0\n#\n1 3\n#\n")
    code, _, err = run_cli("skin", EXAMPLES / "creature.obj", tmp_path / "r.tgf", "-o", tmp_path / "o.glb")
    assert code == 2 and "names joint 3" in err and "r.tgf" in err
    assert not (tmp_path / "o.glb").exists()


def test_open_mesh_to_bbw_names_boundary(tmp_path):
    code, _, err = run_cli("skin", DATA / "meshes/polyvector/lilium.obj", EXAMPLES / "creature.tgf",
                           "-o", tmp_path / "o.glb", "--method", "bbw")  # --method: the old name of --skinning
    assert code == 2 and "boundary" in err and "lilium.obj" in err


def test_pose_with_wrong_shape(tmp_path):
    write_dmat(tmp_path / "p.dmat", np.ones((7, 1)))
    code, _, err = run_cli("skin", EXAMPLES / "creature.obj", EXAMPLES / "creature.tgf", "-o", tmp_path / "o.glb",
                           "--skinning", "heat", "--pose", tmp_path / "p.dmat")
    assert code == 2 and "expected 4 x 19 bones" in err
    assert not (tmp_path / "o.glb").exists()


def test_workers_below_one_is_refused(tmp_path):
    code, _, err = run_cli("skin", EXAMPLES / "creature.obj", EXAMPLES / "creature.tgf", "-o", tmp_path / "o.glb",
                           "--workers", "0")
    assert code == 2 and "--workers must be at least 1" in err
    assert not (tmp_path / "o.glb").exists()


# ------------------------------------------------------------- what is posed is what is exported
def _glb_accessor(gltf, blob, i):
    """An accessor's data, read with pygltflib's document and numpy only (no rigkit reader)."""
    acc = gltf.accessors[i]
    view = gltf.bufferViews[acc.bufferView]
    dtype = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}[acc.componentType]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[acc.type]
    start = (view.byteOffset or 0) + (acc.byteOffset or 0)
    return np.frombuffer(blob, dtype, acc.count * width, start).reshape(acc.count, width)


def _quat_matrix(q):
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def reference_glb_lbs(path, quats):
    """Pose a skinned GLB as a glTF player does: each joint node gets its bone's rotation, joint matrix =
    global node transform x inverse bind matrix, vertices = sum over every JOINTS_n/WEIGHTS_n set."""
    import pygltflib

    gltf = pygltflib.GLTF2().load(str(path))
    blob = gltf.binary_blob()
    prim = gltf.meshes[0].primitives[0]
    skin = gltf.skins[0]
    V = _glb_accessor(gltf, blob, prim.attributes.POSITION).astype(np.float64)
    ibm = _glb_accessor(gltf, blob, skin.inverseBindMatrices).astype(np.float64).reshape(-1, 4, 4).transpose(0, 2, 1)
    bone_of = {node: j for j, node in enumerate(skin.joints)}
    glob = {}

    def walk(i, parent):
        nd = gltf.nodes[i]
        M = np.eye(4)
        if nd.translation:
            M[:3, 3] = nd.translation
        if i in bone_of:
            M[:3, :3] = _quat_matrix(np.asarray(quats[bone_of[i]], float))
        glob[i] = parent @ M
        for c in nd.children or []:
            walk(c, glob[i])

    for root in gltf.scenes[0].nodes:
        walk(root, np.eye(4))
    J = np.stack([glob[node] @ ibm[j] for j, node in enumerate(skin.joints)])
    Vh = np.hstack([V, np.ones((len(V), 1))])
    out = np.zeros_like(V)
    k = 0
    while hasattr(prim.attributes, f"JOINTS_{k}") and getattr(prim.attributes, f"JOINTS_{k}") is not None:
        jo = _glb_accessor(gltf, blob, getattr(prim.attributes, f"JOINTS_{k}")).astype(np.int64)
        we = _glb_accessor(gltf, blob, getattr(prim.attributes, f"WEIGHTS_{k}")).astype(np.float64)
        for c in range(4):
            out += we[:, c : c + 1] * np.einsum("nij,nj->ni", J[jo[:, c]], Vh)[:, :3]
        k += 1
    return out, k


@pytest.mark.parametrize("k, sets", [(4, 1), (6, 2)])
def test_posed_obj_is_the_glb_posed_by_a_reference_glb_skinning(tmp_path, gltf_validate, k, sets):
    """--posed-out shows what a glTF player plays: the hand with its shipped pose, posed by rigkit's LBS and
    by an independent LBS over the GLB's JOINTS_n/WEIGHTS_n and inverse bind matrices, agree to 1e-6 of the
    diagonal; the DMAT written has at most K influences per vertex."""
    out, posed, wout = tmp_path / "h.glb", tmp_path / "posed.obj", tmp_path / "w.dmat"
    code, _, err = run_cli("skin", DATA / "rigs/hand/hand.mesh", DATA / "rigs/hand/hand.tgf", "-o", out,
                           "--skinning", "heat", "--pose", DATA / "rigs/hand/hand-pose.dmat", "--deformer", "lbs",
                           "--posed-out", posed, "--weights-out", wout, "--max-influences", k, "--quiet")
    assert code == 0, err
    W = read_dmat(wout)
    assert ((W > 0).sum(axis=1) <= k).all() and ((W > 0).sum(axis=1) == k).any()
    np.testing.assert_allclose(W.sum(axis=1), 1.0, atol=1e-12)
    quats = read_dmat(DATA / "rigs/hand/hand-pose.dmat").reshape(-1, order="F").reshape(-1, 4)
    ref, n_sets = reference_glb_lbs(out, quats)
    assert n_sets == sets
    V = read_mesh(posed).V
    diag = np.linalg.norm(V.max(0) - V.min(0))
    assert np.abs(V - ref).max() < 1e-6 * diag
    rest = read_mesh(DATA / "rigs/hand/hand.mesh").V
    assert np.abs(V - rest).max() > 0.05 * diag  # the pose really moves the fingers
    assert gltf_validate(out)["issues"]["numErrors"] == 0


def test_max_influences_must_be_positive(tmp_path):
    code, _, err = run_cli("skin", EXAMPLES / "creature.obj", EXAMPLES / "creature.tgf", "-o", tmp_path / "c.glb",
                           "--max-influences", "0", "--quiet")
    assert code == 2 and "--max-influences" in err and "Traceback" not in err
    assert not (tmp_path / "c.glb").exists()


def test_skin_settings_file_sets_the_methods_parameters(tmp_path):
    """``--settings`` reaches the weight method: the weights equal the library's with the same values."""
    from rigkit.io import read_tgf
    from rigkit.skinning import HeatParams, compute_weights, limit_influences

    settings = tmp_path / "heat.toml"
    settings.write_text('c = 3.0\nfallback = "nearest"\nweight_limit = false\n')
    w_out = tmp_path / "w.dmat"
    code = main(["skin", str(EXAMPLES / "creature.obj"), str(EXAMPLES / "creature.tgf"), "-o", str(tmp_path / "c.glb"),
                 "--skinning", "heat", "--settings", str(settings), "--weights-out", str(w_out),
                 "--json", str(tmp_path / "s.json"), "--quiet"])
    assert code == 0
    mesh, skel = read_mesh(EXAMPLES / "creature.obj"), read_tgf(EXAMPLES / "creature.tgf")
    params = HeatParams(c=3.0, fallback="nearest", weight_limit=False)
    expected = limit_influences(compute_weights(mesh, skel, method="heat", **params.to_dict()).W, 4)
    default = limit_influences(compute_weights(mesh, skel, method="heat").W, 4)
    got = read_dmat(w_out)
    np.testing.assert_allclose(got, expected, atol=1e-12)
    assert np.abs(got - default).max() > 1e-3  # the settings changed the result
    assert json.loads((tmp_path / "s.json").read_text())["params"]["c"] == 3.0


@pytest.mark.parametrize("text, words", [
    ("c = -1\n", ["heat.toml", "setting 'c'", "must be > 0"]),
    ("cc = 1\n", ["heat.toml", "unknown setting 'cc'", "valid keys"]),
    ('fallback = "none"\n', ["heat.toml", "fallback", "diffuse, nearest"]),
])
def test_skin_bad_settings_are_one_line_errors(tmp_path, text, words):
    settings = tmp_path / "heat.toml"
    settings.write_text(text)
    out = tmp_path / "c.glb"
    code, _, err = run_cli("skin", EXAMPLES / "creature.obj", EXAMPLES / "creature.tgf", "-o", out,
                           "--skinning", "heat", "--settings", settings, "--quiet")
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert all(w in err for w in words), err
    assert not out.exists()
