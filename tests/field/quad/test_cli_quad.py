"""``rigkit quad`` end to end: outputs, the --field path, and one-line errors with exit status 2."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rigkit.cli.main import main
from rigkit.io import read_mesh, write_dmat, write_mesh, write_tgf
from rigkit.io.gltf import read_glb
from rigkit.io.directional import write_rawfield


@pytest.fixture(scope="module")
def capsule_files(tmp_path_factory, capsule_case):
    mesh, skel, field = capsule_case
    d = tmp_path_factory.mktemp("capsule")
    write_mesh(d / "capsule.obj", mesh)
    write_tgf(d / "capsule.tgf", skel)
    write_rawfield(d / "capsule.rawfield", field.raw)
    return d


def test_quad_command_writes_obj_glb_png_json(tmp_path, capsule_files, gltf_validate):
    d = capsule_files
    out, glb, st = tmp_path / "q.obj", tmp_path / "q.glb", tmp_path / "q.json"
    rc = main(["quad", str(d / "capsule.obj"), str(d / "capsule.tgf"), "--skinning", "heat", "--faces", "600",
               "-o", str(out), "--glb", str(glb), "--png", "--json", str(st), "--quiet"])
    assert rc == 0
    q = read_mesh(out)
    assert all(len(p) == 4 for p in q.polygons) and abs(len(q.polygons) / 600 - 1) <= 0.05
    stats = json.loads(st.read_text())
    assert stats["quads"] == len(q.polygons) and stats["closed_manifold"] and stats["inverted_quads"] == 0
    assert stats["field"] == "computed" and stats["field_singularities"] > 0
    for key in ("irregular_vertices", "angle_deviation_mean_deg", "scaled_jacobian_min", "hausdorff_rel",
                "field_deviation_mean_deg", "timings_s"):
        assert key in stats
    assert (tmp_path / "q.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    g = read_glb(glb)
    assert len(g.V) == len(q.V) and g.W is not None and g.W.shape[1] == 2
    assert np.allclose(g.W.sum(1), 1, atol=1e-3)
    # the quad mesh's vertices at the ends follow their own bone
    z = g.V[:, 2]
    assert (g.W[z < -0.5].argmax(1) == 0).all() and (g.W[z > 0.5].argmax(1) == 1).all()
    assert gltf_validate(glb)["numErrors"] == 0


def test_quad_command_reads_a_field_file(tmp_path, capsule_files):
    d = capsule_files
    st = tmp_path / "q.json"
    rc = main(["quad", str(d / "capsule.obj"), str(d / "capsule.tgf"), "--field", str(d / "capsule.rawfield"),
               "--edge-length", "0.08", "-o", str(tmp_path / "q.obj"), "--json", str(st), "--quiet"])
    assert rc == 0
    stats = json.loads(st.read_text())
    assert stats["field"] == "given" and stats["closed_manifold"]


def test_quad_command_with_sample_poses(tmp_path, capsule_files):
    d = capsule_files
    Q = np.tile([0.0, 0, 0, 1], (2, 1))
    Q[1] = [np.sin(np.radians(30)), 0, 0, np.cos(np.radians(30))]  # 60 degrees about x
    write_dmat(tmp_path / "bend.dmat", Q.reshape(-1, 1))
    write_dmat(tmp_path / "short.dmat", Q[:1].reshape(-1, 1))
    st = tmp_path / "q.json"
    rc = main(["quad", str(d / "capsule.obj"), str(d / "capsule.tgf"), "--field", str(d / "capsule.rawfield"),
               "--skinning", "heat", "--pose", str(tmp_path / "bend.dmat"), "--faces", "600",
               "-o", str(tmp_path / "q.obj"), "--json", str(st), "--quiet"])
    assert rc == 0
    stats = json.loads(st.read_text())
    assert stats["alignment"] == "rig field + strain under sample poses" and stats["strain_faces"] > 0
    assert stats["closed_manifold"] and stats["inverted_quads"] == 0
    rc, err = run_cli(["quad", str(d / "capsule.obj"), str(d / "capsule.tgf"), "--pose", str(tmp_path / "short.dmat"),
                       "-o", str(tmp_path / "x.obj"), "--quiet"])
    assert rc == 2 and err.count("\n") == 1 and "short.dmat: pose has 4 values" in err, err


def test_bad_inputs_exit_2_with_one_line(tmp_path, capsule_files, capsule_case):
    d = capsule_files
    mesh = capsule_case[0]
    write_rawfield(tmp_path / "short.rawfield", capsule_case[2].raw[:50])
    write_mesh(tmp_path / "open.obj", type(mesh)(mesh.V, mesh.F[3:]))
    cases = [
        (["--field", str(tmp_path / "short.rawfield")], str(d / "capsule.obj"), "short.rawfield: the field has 50 faces"),
        ([], str(tmp_path / "open.obj"), "open.obj: the mesh is not closed"),
        (["--faces", "3"], str(d / "capsule.obj"), "--faces: must be at least 24"),
    ]
    for extra, m, msg in cases:
        rc, err = run_cli(["quad", m, str(d / "capsule.tgf"), "-o", str(tmp_path / "x.obj"), "--quiet", *extra])
        assert rc == 2, err
        assert err.count("\n") == 1 and msg in err, err
    rc, err = run_cli(["quad", str(d / "capsule.obj"), str(d / "capsule.tgf"), "-o", str(tmp_path / "x.off")])
    assert rc == 2 and "give OUT.obj" in err
    assert not (tmp_path / "x.obj").exists()


def run_cli(argv):
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stderr(buf):
        rc = main(argv)
    return rc, buf.getvalue()


def test_quad_outputs_are_checked_before_any_work_and_written_together(tmp_path):
    """A bad output path is refused before the field is computed, and nothing is left behind."""
    import subprocess
    import sys

    from tests.conftest import EXAMPLES

    out = tmp_path / "q.obj"
    p = subprocess.run([sys.executable, "-m", "rigkit.cli.main", "quad", str(EXAMPLES / "creature.obj"),
                        str(EXAMPLES / "creature.tgf"), "-o", str(out), "--skinning", "heat", "--faces", "500",
                        "--json", str(tmp_path), "--quiet"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "--json" in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert sorted(x.name for x in tmp_path.iterdir()) == []


def test_quad_command_with_blind_bend_poses(tmp_path, capsule_files):
    """``--bend-poses DEG``: sample poses made from the rig (each main joint bent both ways about two axes)."""
    d = capsule_files
    st = tmp_path / "q.json"
    rc = main(["quad", str(d / "capsule.obj"), str(d / "capsule.tgf"), "--field", str(d / "capsule.rawfield"),
               "--skinning", "heat", "--bend-poses", "60", "--faces", "600",
               "-o", str(tmp_path / "q.obj"), "--json", str(st), "--quiet"])
    assert rc == 0
    stats = json.loads(st.read_text())
    assert stats["alignment"] == "rig field + strain under sample poses" and stats["strain_faces"] > 0
    assert stats["closed_manifold"] and stats["inverted_quads"] == 0
    rc, err = run_cli(["quad", str(d / "capsule.obj"), str(d / "capsule.tgf"), "--bend-poses", "0",
                       "-o", str(tmp_path / "x.obj"), "--quiet"])
    assert rc == 2 and err.count("\n") == 1 and "--bend-poses" in err, err
    assert not (tmp_path / "x.obj").exists()
