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
