"""``rigkit field`` end to end on a shared mesh."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rigkit.cli.main import main


@pytest.fixture(scope="module")
def arm_paths(data_dir):
    d = data_dir / "rigs" / "arm"
    return d / "arm.obj", d / "arm.tgf", d / "arm-weights.dmat"


def test_field_command_writes_everything(tmp_path, arm_paths):
    mesh, rig, w = arm_paths
    out = tmp_path / "out"
    stats = tmp_path / "stats.json"
    rc = main(["field", str(mesh), str(rig), "--weights", str(w), "-o", str(out), "--png", "--json", str(stats),
               "--quiet", "--preset", "smoothness", "--lambda-align", "0.5"])
    assert rc == 0
    names = {p.name for p in out.iterdir()}
    assert names == {"field.rawfield", "singularities.sings", "weights.dmat", "rig.png", "confidence.png", "field.png"}
    for png in ("rig.png", "confidence.png", "field.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    st = json.loads(stats.read_text())
    for key in ("vertices", "faces", "bones", "lambda_align", "lambda_smooth", "lambda_orth", "energy_alignment",
                "energy_smoothness", "energy_orthogonality", "energy_total", "singularities", "time_field_s",
                "time_weights_s"):
        assert key in st
    assert (st["lambda_align"], st["lambda_smooth"], st["lambda_orth"]) == (0.5, 0.999, 0.0005)
    assert st["vertices"] == 8311 and st["faces"] == 16618 and st["bones"] == 4
    assert st["singularity_index_sum"] == 2
    lines = (out / "singularities.sings").read_text().splitlines()
    assert lines[0] == f"4 {st['singularities']}"
    assert sum(int(x.split()[1]) for x in lines[1:]) == 8
    assert (out / "field.rawfield").read_text().splitlines()[0] == "4 16618"
    assert all(np.isfinite(v) for v in st.values() if isinstance(v, float))


def test_settings_file(tmp_path, arm_paths):
    mesh, rig, w = arm_paths
    s = tmp_path / "field.toml"
    s.write_text("lambda_align = 1.0\nlambda_smooth = 0.0\nlambda_orth = 0.0\n")
    out = tmp_path / "o"
    rc = main(["field", str(mesh), str(rig), "--weights", str(w), "-o", str(out), "--settings", str(s),
               "--json", str(tmp_path / "s.json"), "--quiet"])
    assert rc == 0
    st = json.loads((tmp_path / "s.json").read_text())
    assert (st["lambda_align"], st["lambda_smooth"], st["lambda_orth"]) == (1.0, 0.0, 0.0)


@pytest.mark.parametrize("extra,needle", [
    (["--weights", "ELEPHANT"], "expected (8311, 4)"),
    (["--weights", "ARMW", "--lambda-align", "0", "--lambda-smooth", "0"], "no field is determined"),
    (["--weights", "ARMW", "--lambda-orth", "-1"], "non-negative"),
    (["--weights", "MISSING"], "does not exist"),
])
def test_bad_input_exits_2_with_one_line_and_no_outputs(tmp_path, capsys, arm_paths, data_dir, extra, needle):
    mesh, rig, w = arm_paths
    subst = {"ELEPHANT": str(data_dir / "rigs" / "elephant" / "elephant-weights.dmat"), "ARMW": str(w),
             "MISSING": str(tmp_path / "nope.dmat")}
    extra = [subst.get(x, x) for x in extra]
    out = tmp_path / "out"
    rc = main(["field", str(mesh), str(rig), "-o", str(out), "--json", str(tmp_path / "s.json"), "--quiet", *extra])
    assert rc == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0] and err[0].startswith("rigkit field: error:")
    assert not out.exists() or not any(out.iterdir())
    assert not (tmp_path / "s.json").exists()


def test_rig_outside_mesh_exits_2(tmp_path, capsys, arm_paths, data_dir):
    mesh, _, w = arm_paths
    rig = tmp_path / "far.tgf"
    rig.write_text("1 100 100 100\n2 101 100 100\n3 102 100 100\n4 103 100 100\n5 104 100 100\n#\n1 2\n2 3\n3 4\n4 5\n#\n")
    rc = main(["field", str(mesh), str(rig), "--weights", str(w), "-o", str(tmp_path / "o"), "--quiet"])
    assert rc == 2
    assert "inside" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
