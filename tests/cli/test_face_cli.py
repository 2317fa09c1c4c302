import json

import numpy as np
import pytest

from rigkit.cli.main import main
from rigkit.core.mesh import Mesh
from rigkit.datasets.face import make_synthetic_actor, make_toy_generic
from rigkit.io import read_mesh, write_mesh
from rigkit.io.gltf import read_glb


@pytest.fixture()
def face_dirs(tmp_path):
    """A toy generic rig folder, an actor neutral and a scans folder written as quad OBJs."""
    model = make_toy_generic()
    a = make_synthetic_actor(model, seed=3, n_scans=8, n_holdout=0, active=3)
    g = a.generic
    mesh = Mesh(g.neutral, g.F, g.polygons, g.face_polygon)
    gen, scans = tmp_path / "generic", tmp_path / "scans"
    gen.mkdir()
    scans.mkdir()
    write_mesh(gen / "neutral.obj", mesh)
    for name, d in zip(g.names, g.deltas):
        write_mesh(gen / f"{name}.obj", mesh, g.neutral + d)
    combo = g.neutral + g.deltas[g.index("smile_L")] + g.deltas[g.index("smile_R")]
    write_mesh(gen / "smileBoth.obj", mesh, combo)
    (tmp_path / "combos.json").write_text(json.dumps({"smileBoth": ["smile_L", "smile_R"]}))
    write_mesh(tmp_path / "actor.obj", mesh, a.neutral)
    for j, s in enumerate(a.scans):
        write_mesh(scans / f"s{j:02d}.obj", mesh, s)
    return dict(root=tmp_path, generic=gen, scans=scans, target=tmp_path / "actor.obj", mesh=mesh, actor=a)


def _args(d, out, *extra):
    return ["face", "--quiet", "--generic", str(d["generic"]), "--target", str(d["target"]),
            "--samples", str(d["scans"]), "-o", str(out), *extra]


def test_face_command_writes_the_rig(face_dirs, tmp_path):
    d = face_dirs
    out = tmp_path / "out"
    (tmp_path / "rigid.txt").write_text("# top band\n" + " ".join(map(str, d["actor"].rigid)) + "\n")
    (tmp_path / "guess.json").write_text(json.dumps({"s00": {"jawOpen": 0.5}}))
    (tmp_path / "keep.json").write_text(json.dumps(["pucker"]))
    (tmp_path / "settings.toml").write_text("beta = 0.05\nsparseness = 0.001\n")
    rc = main(_args(d, out, "--combos", str(tmp_path / "combos.json"), "--rigid-mask", str(tmp_path / "rigid.txt"),
                    "--weights-init", str(tmp_path / "guess.json"), "--keep", str(tmp_path / "keep.json"),
                    "--settings", str(tmp_path / "settings.toml"), "--iterations", "2", "--debug",
                    "--json", str(tmp_path / "stats.json"), "--png", str(tmp_path / "face.png")))
    assert rc == 0
    assert (tmp_path / "face.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    names = list(d["actor"].generic.names)
    for name in names + ["neutral", "smileBoth"]:
        m = read_mesh(out / f"{name}.obj")
        assert m.polygons is not None and len(m.polygons) == len(d["mesh"].polygons)  # quads kept
        assert np.array_equal(m.F, d["mesh"].F)
    assert np.allclose(read_mesh(out / "neutral.obj").V, d["actor"].neutral, atol=1e-6)
    # the combo is the sum of the two refined smiles (the generic corrective is zero here)
    V = {n: read_mesh(out / f"{n}.obj").V - d["actor"].neutral for n in ("smile_L", "smile_R", "smileBoth")}
    assert np.allclose(V["smileBoth"], V["smile_L"] + V["smile_R"], atol=1e-5)
    w = json.loads((out / "weights.json").read_text())
    assert sorted(w) == [f"s{j:02d}" for j in range(8)]
    assert set(w["s00"]["weights"]) == set(names) and np.array(w["s00"]["rotation"]).shape == (3, 3)
    stats = json.loads((tmp_path / "stats.json").read_text())
    assert stats["n_blendshapes"] == len(names) and stats["n_combos"] == 1
    assert len(stats["fit_residual_rms"]) == stats["iterations_run"] + 1 <= 3
    assert set(stats["refinement"]) >= {"refined", "beta", "heldout_fit_vs_transfer", "rounds"}
    assert stats["fit_residual_rms"][-1] < stats["fit_residual_rms"][0]
    assert stats["params"]["beta"] == 0.05
    assert {"transfer", "align+weights", "refine"} <= set(stats["times_s"])  # the library's
    assert len(stats["scan_residual_rms"]) == 8
    assert (out / "debug" / "iter1" / "jawOpen.obj").is_file()
    glb = read_glb(out / "rig.glb")
    assert list(glb.morph_names) == sorted(names) + ["smileBoth"]  # generic folder order (sorted files)
    assert np.allclose(glb.morph_deltas[sorted(names).index("jawOpen")], read_mesh(out / "jawOpen.obj").V - glb.V, atol=1e-4)


def _expect_error(capsys, argv, *words):
    assert main(argv) == 2
    err = capsys.readouterr().err
    for w in words:
        assert w in err, err
    return err


def test_bad_inputs(face_dirs, tmp_path, capsys):
    d = face_dirs
    out = tmp_path / "out"
    mesh = d["mesh"]
    # a blendshape with a different vertex count
    bad = d["generic"] / "zzBad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    _expect_error(capsys, _args(d, out), "zzBad.obj", "vertices")
    bad.unlink()
    # a scan with a different face list
    F = mesh.F.copy()
    F[0] = F[0, [0, 2, 1]]
    write_mesh(d["scans"] / "zz.obj", Mesh(mesh.V, F))
    _expect_error(capsys, _args(d, out), "zz.obj", "face list")
    (d["scans"] / "zz.obj").unlink()
    # NaN in a scan
    text = (d["scans"] / "s01.obj").read_text().splitlines()
    i = next(k for k, ln in enumerate(text) if ln.startswith("v "))
    text[i] = "v nan 0 0"
    (d["scans"] / "s01.obj").write_text("\n".join(text) + "\n")
    _expect_error(capsys, _args(d, out), "s01.obj", "non-finite")
    (d["scans"] / "s01.obj").unlink()
    # mask with out-of-range indices
    (tmp_path / "mask.json").write_text("[0, 1, 99999]")
    _expect_error(capsys, _args(d, out, "--rigid-mask", str(tmp_path / "mask.json")), "mask.json", "99999")
    _expect_error(capsys, _args(d, out, "--stationary-mask", str(tmp_path / "mask.json")), "out of range")
    # settings: unknown key, wrong type
    (tmp_path / "s1.toml").write_text("betta = 0.1\n")
    _expect_error(capsys, _args(d, out, "--settings", str(tmp_path / "s1.toml")), "s1.toml", "betta", "kappa")
    (tmp_path / "s2.json").write_text('{"iterations": "three"}')
    _expect_error(capsys, _args(d, out, "--settings", str(tmp_path / "s2.json")), "s2.json", "iterations", "beta")
    # a bad value: from a flag, the flag is named; from a settings file, the file and the key
    err = _expect_error(capsys, _args(d, out, "--iterations", "-1"), "rigkit face: error: --iterations: must be >= 0")
    assert err.strip() == "rigkit face: error: --iterations: must be >= 0, got -1"
    (tmp_path / "s3.toml").write_text("kappa = 0\n")
    _expect_error(capsys, _args(d, out, "--settings", str(tmp_path / "s3.toml")),
                  "s3.toml: setting 'kappa': must be > 0")
    # empty samples folder
    empty = tmp_path / "empty"
    empty.mkdir()
    argv = _args(d, out)
    argv[argv.index(str(d["scans"]))] = str(empty)
    _expect_error(capsys, argv, "empty", "no .obj scans")
    # missing neutral
    (d["generic"] / "neutral.obj").unlink()
    _expect_error(capsys, _args(d, out), "neutral.obj")
    assert not out.exists() or not any(out.glob("*.obj"))


def test_help_shows_example_and_formats(capsys):
    with pytest.raises(SystemExit):
        main(["face", "--help"])
    text = capsys.readouterr().out
    assert "example:" in text and "rigkit face --generic" in text and "weights-init" in text


@pytest.mark.parametrize("combo", ["../../x", "/tmp/abs", "neutral", "Rig", "sub/dir", ".hidden", "jawopen", ""])
def test_combo_names_must_be_plain_distinct_output_names(face_dirs, tmp_path, capsys, combo):
    d = face_dirs
    out = tmp_path / "out"
    (tmp_path / "c.json").write_text(json.dumps({combo: ["smile_L", "smile_R"]}))
    _expect_error(capsys, _args(d, out, "--combos", str(tmp_path / "c.json")), "c.json", repr(combo))
    assert not out.exists()  # refused before anything was written
    assert not (tmp_path / "x.obj").exists() and not (tmp_path.parent / "x.obj").exists()


def test_option_errors_name_their_file_and_write_nothing(face_dirs, tmp_path, capsys):
    d = face_dirs
    out = tmp_path / "out"
    (tmp_path / "w.json").write_text(json.dumps([{"s00": {"jawOpen": 1}}]))  # a list, not an object
    _expect_error(capsys, _args(d, out, "--weights-init", str(tmp_path / "w.json")), "w.json", "JSON object")
    (tmp_path / "w.json").write_text(json.dumps({"s00": {"nope": 1}}))
    _expect_error(capsys, _args(d, out, "--weights-init", str(tmp_path / "w.json")), "w.json", "'nope'")
    (tmp_path / "k.json").write_text(json.dumps(["nope"]))
    _expect_error(capsys, _args(d, out, "--keep", str(tmp_path / "k.json")), "k.json", "'nope'")
    (tmp_path / "c.json").write_text(json.dumps({"both": ["smile_L", "nope"]}))
    _expect_error(capsys, _args(d, out, "--combos", str(tmp_path / "c.json")), "c.json", "'nope'")
    for bad in ("kappa = inf", "beta = nan", "cv_folds = 1", "theta = 1e300"):
        (tmp_path / "s.toml").write_text(bad + "\n")
        _expect_error(capsys, _args(d, out, "--settings", str(tmp_path / "s.toml")), "s.toml", bad.split()[0])
    assert not out.exists()


def test_a_generic_shape_named_like_another_output_is_refused(face_dirs, tmp_path, capsys):
    d = face_dirs
    (d["generic"] / "smile_L.obj").rename(d["generic"] / "Weights.obj")
    _expect_error(capsys, _args(d, tmp_path / "out"), "generic", "'Weights'", "reserved")
