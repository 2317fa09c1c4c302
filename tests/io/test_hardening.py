"""Readers and writers under realistic variants (issue 13): OBJ layouts, ASCII STL, empty TOML, modes, output sets."""

from __future__ import annotations

import io
import os
import signal
import stat

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.io import read_mesh
from rigkit.io.atomic import Interrupted, OutputSet, write_text_atomic
from rigkit.io.settings import load_settings
from rigkit.sketch.part import SketchParams
from tests.conftest import DATA

ARM_OBJ = DATA / "rigs" / "arm" / "arm.obj"


@pytest.fixture(scope="module")
def arm_text():
    return ARM_OBJ.read_text()


@pytest.fixture(scope="module")
def arm_mesh():
    return read_mesh(ARM_OBJ)


def named(data: bytes, name: str):
    f = io.BytesIO(data)
    f.name = name
    return f


@pytest.mark.parametrize("variant", ["tabs", "indented", "bom", "crlf+bom+tabs"])
def test_obj_layout_variants_read_the_same_mesh(arm_text, arm_mesh, variant):
    text = arm_text
    if "tabs" in variant:
        text = "\n".join(ln.replace(" ", "\t") for ln in text.splitlines()) + "\n"
    if variant == "indented":
        text = "\n".join("   " + ln for ln in text.splitlines()) + "\n"
    if "crlf" in variant:
        text = text.replace("\n", "\r\n")
    data = text.encode()
    if "bom" in variant:
        data = b"\xef\xbb\xbf" + data
    m = read_mesh(named(data, f"arm-{variant}.obj"))
    assert m.n_vertices == arm_mesh.n_vertices  # a BOM used to drop vertex 1 and shift every index
    assert np.array_equal(m.F, arm_mesh.F) and np.allclose(m.V, arm_mesh.V)


def test_ascii_stl_with_a_latin1_name_reads(arm_mesh):
    V, F = arm_mesh.V, arm_mesh.F[:500]
    lines = ["solid bras-\xe9paule"]
    for f in F:
        lines += ["facet normal 0 0 0", "outer loop", *(f"vertex {x:.9g} {y:.9g} {z:.9g}" for x, y, z in V[f]),
                  "endloop", "endfacet"]
    lines.append("endsolid")
    m = read_mesh(named(("\n".join(lines) + "\n").encode("latin-1"), "arm.stl"))
    assert m.n_faces == 500
    assert np.allclose(m.V[m.F], V[F], atol=1e-6)  # same triangles, in order


def test_empty_toml_is_the_defaults(tmp_path):
    (tmp_path / "empty.toml").write_text("")
    assert load_settings(tmp_path / "empty.toml", SketchParams) == SketchParams()
    (tmp_path / "empty.json").write_text("")
    with pytest.raises(InputError, match="empty"):
        load_settings(tmp_path / "empty.json", SketchParams)


@pytest.mark.parametrize("mask, mode", [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_written_files_follow_the_umask(tmp_path, mask, mode):
    old = os.umask(mask)
    try:
        write_text_atomic(tmp_path / "a.txt", "x")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "a.txt").stat().st_mode) == mode
    os.chmod(tmp_path / "a.txt", 0o604)  # an existing file keeps its mode
    write_text_atomic(tmp_path / "a.txt", "y")
    assert stat.S_IMODE((tmp_path / "a.txt").stat().st_mode) == 0o604


def test_write_to_a_folder_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="is a folder"):
        write_text_atomic(tmp_path, "x")


def test_output_set_checks_every_path_up_front(tmp_path):
    outs = OutputSet()
    outs.add(tmp_path / "m.glb", "-o", suffixes=(".glb",))
    with pytest.raises(InputError, match="also given as -o"):
        outs.add(tmp_path / "sub" / ".." / "m.glb", "--weights-out")  # the same file, spelled differently
    with pytest.raises(InputError, match="must be a .json"):
        outs.add(tmp_path / "stats.txt", "--json", suffixes=(".json",))
    (tmp_path / "d.json").mkdir()
    with pytest.raises(InputError, match="is a folder"):
        outs.add(tmp_path / "d.json", "--json")
    (tmp_path / "file").write_text("x")
    with pytest.raises(InputError, match="not a folder"):
        outs.add(tmp_path / "file", "-o", folder=True)
    with pytest.raises(InputError, match="not a folder"):
        outs.add(tmp_path / "file" / "inside.json", "--json")
    outs.add(tmp_path / "in.obj", "--out")
    with pytest.raises(InputError, match="is an input"):
        outs.check_inputs(tmp_path / "in.obj")


def test_output_set_commits_all_or_nothing(tmp_path):
    (tmp_path / "old.json").write_text("old")
    outs = OutputSet()
    a = outs.add(tmp_path / "old.json", "--json")
    d = outs.add(tmp_path / "folder", "-o", folder=True)
    with pytest.raises(RuntimeError), outs:
        write_text_atomic(outs.stage(a), "new")
        write_text_atomic(outs.stage(d) / "x.txt", "x")
        raise RuntimeError("the work failed after the first outputs")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.json"] and (tmp_path / "old.json").read_text() == "old"
    outs = OutputSet()
    a = outs.add(tmp_path / "old.json", "--json")
    d = outs.add(tmp_path / "folder", "-o", folder=True)
    with outs:
        write_text_atomic(outs.stage(a), "new")
        write_text_atomic(outs.stage(d) / "x.txt", "x")
        written = outs.commit()
    assert [p.name for p in written] == ["old.json", "x.txt"]
    assert (tmp_path / "old.json").read_text() == "new" and (tmp_path / "folder" / "x.txt").read_text() == "x"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["folder", "old.json"]


def test_output_set_cleans_up_on_sigterm(tmp_path):
    before = signal.getsignal(signal.SIGTERM)
    outs = OutputSet()
    a = outs.add(tmp_path / "m.glb", "-o")
    with pytest.raises(Interrupted) as info, outs:
        write_text_atomic(outs.stage(a), "half")
        os.kill(os.getpid(), signal.SIGTERM)
    assert info.value.signum == signal.SIGTERM
    assert list(tmp_path.iterdir()) == []
    assert signal.getsignal(signal.SIGTERM) == before  # the handler is the caller's again


def test_output_set_names_the_target_not_its_temporary(tmp_path):
    outs = OutputSet()
    d = outs.add(tmp_path / "out", "-o", folder=True)
    with pytest.raises(InputError) as info, outs:
        staged = outs.stage(d)
        raise InputError("cannot write (No space left on device)", staged / "field.png")
    assert str(info.value).startswith(str(tmp_path / "out" / "field.png"))


@pytest.mark.parametrize("scale", [1e300, 1e20])
def test_huge_coordinates_are_one_clear_error_without_numpy_warnings(arm_text, scale):
    """The arm scaled up: refused by the reader (naming a vertex), before areas overflow into warnings and NaN."""
    lines = []
    for ln in arm_text.splitlines():
        if ln.startswith("v "):
            x, y, z = (float(v) * scale for v in ln.split()[1:4])
            ln = f"v {x!r} {y!r} {z!r}"
        lines.append(ln)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a numpy overflow warning would fail the test
        with pytest.raises(InputError, match=r"arm-huge.obj: vertex \d+ has a coordinate .* rescale"):
            read_mesh(named(("\n".join(lines) + "\n").encode(), "arm-huge.obj"))
