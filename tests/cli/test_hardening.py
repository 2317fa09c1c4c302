"""Commands under hostile but realistic input (issue 13): one line and exit 2, outputs all or nothing.

Real inputs from ../shared/data and the examples, and generated variants of
them: outputs that are folders, duplicated, or refused by the system (a
file-size limit stands in for a full disk), signals in the middle of the
work, malformed session files, out-of-range weights. Each case runs the real
command in a subprocess.
"""

from __future__ import annotations

import json
import os
import resource
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import DATA, EXAMPLES, ROOT

SESSION = EXAMPLES / "sketches" / "worm.json"
ARM = DATA / "rigs" / "arm"


def rigkit(*argv, cwd=None, preexec_fn=None, env=None, timeout=300):
    return subprocess.run([sys.executable, "-m", "rigkit.cli.main", *map(str, argv)], capture_output=True, text=True,
                          cwd=cwd or ROOT, preexec_fn=preexec_fn, env=env, timeout=timeout)


def one_line_error(p, *words):
    assert p.returncode == 2, (p.returncode, p.stderr[-2000:])
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "Traceback" not in p.stderr, p.stderr[-2000:]
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]


def leftovers(folder: Path):
    return sorted(p.name for p in folder.rglob("*"))


def session_with(tmp_path, op, name="s.json"):
    """The worm session (real strokes) with one more operation."""
    data = json.loads(SESSION.read_text())
    data["operations"].append(op)
    f = tmp_path / name
    f.write_text(json.dumps(data))
    return f


# ------------------------------------------------------------ output paths
def test_sketch_output_must_be_glb(tmp_path):
    one_line_error(rigkit("sketch", SESSION, "-o", tmp_path / "m.obj"), "-o", "m.obj", ".glb")
    assert leftovers(tmp_path) == []


@pytest.mark.parametrize("flag", ["--json", "--png"])
def test_sketch_output_that_is_a_folder_is_refused_before_work(tmp_path, flag):
    (tmp_path / f"taken{'.json' if flag == '--json' else '.png'}").mkdir()
    t = time.perf_counter()
    p = rigkit("sketch", SESSION, "-o", tmp_path / "m.glb", flag, tmp_path / f"taken{'.json' if flag == '--json' else '.png'}")
    one_line_error(p, flag, "is a folder")
    assert time.perf_counter() - t < 20
    assert leftovers(tmp_path) == [f"taken{'.json' if flag == '--json' else '.png'}"]  # no m.glb written first


def test_field_json_folder_is_refused_before_any_output(tmp_path):
    (tmp_path / "stats.json").mkdir()
    p = rigkit("field", ARM / "arm.obj", ARM / "arm.tgf", "--weights", ARM / "arm-weights.dmat", "-o", tmp_path / "out",
               "--json", tmp_path / "stats.json")
    one_line_error(p, "--json", "is a folder")
    assert not (tmp_path / "out").exists()


def test_output_over_an_input_is_refused(tmp_path):
    s = tmp_path / "s.json"
    s.write_text(SESSION.read_text())
    one_line_error(rigkit("sketch", s, "-o", tmp_path / "m.glb", "--json", s), "--json", "is an input")
    assert s.read_text() == SESSION.read_text()


def test_output_the_system_refuses_is_one_line(tmp_path):
    """A folder nobody can write in (as root too: /proc), and a file-size limit that stands in for a full disk."""
    one_line_error(rigkit("sketch", SESSION, "-o", "/proc/rigkit-test/m.glb"), "m.glb")

    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (20_000, 20_000))
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails with EFBIG, as with ENOSPC

    p = rigkit("sketch", SESSION, "-o", tmp_path / "m.glb", "--json", tmp_path / "stats.json", preexec_fn=small_files)
    one_line_error(p, "cannot write", "m.glb")
    assert leftovers(tmp_path) == []  # no stats.json alone, no .part file


def _wait_for_sigterm_handler(proc, timeout=60.0):
    """Wait until ``proc`` catches SIGTERM (Linux: the SigCgt mask in /proc/PID/status), i.e. its OutputSet is open."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert proc.poll() is None, proc.stderr.read()
        status = Path(f"/proc/{proc.pid}/status").read_text()
        caught = int(next(line.split()[1] for line in status.splitlines() if line.startswith("SigCgt:")), 16)
        if caught & (1 << (signal.SIGTERM - 1)):
            return
        time.sleep(0.05)
    raise AssertionError("the command never installed its SIGTERM handler")


def test_sigterm_leaves_no_output_and_no_temporary(tmp_path):
    data = json.loads(SESSION.read_text())
    stroke = data["operations"][0]["stroke"]
    data["operations"] = [{"op": "add_part", "stroke": [[x + 3 * k, y] for x, y in stroke]} for k in range(40)]
    s = tmp_path / "long.json"
    s.write_text(json.dumps(data))
    out = tmp_path / "out"
    out.mkdir()
    proc = subprocess.Popen([sys.executable, "-m", "rigkit.cli.main", "sketch", str(s), "-o", str(out / "m.glb"),
                             "--json", str(out / "stats.json"), "--quiet"], cwd=ROOT, stderr=subprocess.PIPE, text=True)
    _wait_for_sigterm_handler(proc)  # the OutputSet is open and the replay under way (not a fixed sleep: load varies)
    proc.send_signal(signal.SIGTERM)
    err = proc.communicate(timeout=60)[1]
    assert proc.returncode == 128 + signal.SIGTERM and "Traceback" not in err, err
    assert leftovers(out) == []


def test_outputs_follow_the_umask(tmp_path):
    def umask():
        os.umask(0o027)

    p = rigkit("sketch", SESSION, "-o", tmp_path / "m.glb", "--json", tmp_path / "s.json", "--quiet", preexec_fn=umask)
    assert p.returncode == 0, p.stderr
    for f in ("m.glb", "s.json"):
        assert stat.S_IMODE((tmp_path / f).stat().st_mode) == 0o640, f
    assert leftovers(tmp_path) == ["m.glb", "s.json"]


# ------------------------------------------------------------- bad sessions
@pytest.mark.parametrize("name, op, words", [
    ("3-number view.quat", {"op": "add_part", "stroke": [[300, 300], [500, 260], [520, 340], [310, 350]],
                            "view": {"quat": [0, 0, 1]}}, ["operation 1", "quat"]),
    ("1e300 stroke", {"op": "add_part", "stroke": [[1e300, 0], [0, 1e300], [-1e300, 0]]}, ["operation 1", "coordinates"]),
    ("part as a string", {"op": "merge", "part": "0", "target": 0}, ["operation 1", "integer"]),
    ("target as a boolean", {"op": "merge", "part": 0, "target": True}, ["operation 1", "integer"]),
    ("10000 x 4000 px stroke", {"op": "add_part", "stroke": np.c_[5000 + 5000 * np.cos(np.linspace(0, 6.28, 400)),
                                                                  2000 + 2000 * np.sin(np.linspace(0, 6.28, 400))].tolist()},
     ["operation 1", "max_outline_points"]),
])
def test_bad_session_operation_is_one_line(tmp_path, name, op, words):
    t = time.perf_counter()
    one_line_error(rigkit("sketch", session_with(tmp_path, op), "-o", tmp_path / "m.glb"), *words)
    assert time.perf_counter() - t < 60, name  # refused before the work, not after minutes
    assert not (tmp_path / "m.glb").exists()


def test_session_file_not_utf8_or_deeply_nested(tmp_path):
    bad = tmp_path / "latin1.json"
    bad.write_bytes('{"version": 1, "operations": [{"op": "caf\xe9"}]}'.encode("latin-1"))
    one_line_error(rigkit("sketch", bad, "-o", tmp_path / "m.glb"), "latin1.json")
    deep = tmp_path / "deep.json"
    deep.write_text('{"version": 1, "operations": ' + "[" * 100_000 + "]" * 100_000 + "}")
    one_line_error(rigkit("sketch", deep, "-o", tmp_path / "m.glb"), "deep.json", "nested too deeply")


def test_empty_toml_settings_mean_the_defaults(tmp_path):
    (tmp_path / "empty.toml").write_text("")
    p = rigkit("sketch", SESSION, "-o", tmp_path / "m.glb", "--settings", tmp_path / "empty.toml", "--quiet")
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "m.glb").read_bytes()[:4] == b"glTF"


@pytest.mark.parametrize("value", ["nan", "inf", "-1", "0"])
def test_serve_idle_timeout_must_be_a_positive_number(value):
    one_line_error(rigkit("serve", "--idle-timeout", value, "--port", "0"), "--idle-timeout")


# ------------------------------------------------------------- field weights
@pytest.mark.parametrize("name, change, words", [
    ("negative", lambda W: W - 0.5, ["in [0, 1]"]),
    ("all zero", lambda W: np.zeros_like(W), ["sum to 1"]),
    ("1e300 scaled", lambda W: W * 1e300, ["in [0, 1]"]),
    ("rows not summing to 1", lambda W: W * 0.5, ["sum to 1"]),
])
def test_field_refuses_weights_that_are_not_a_partition_of_unity(tmp_path, name, change, words):
    from rigkit.io import read_dmat, write_dmat

    W = change(read_dmat(ARM / "arm-weights.dmat"))
    write_dmat(tmp_path / "w.dmat", W)
    p = rigkit("field", ARM / "arm.obj", ARM / "arm.tgf", "--weights", tmp_path / "w.dmat", "-o", tmp_path / "out")
    one_line_error(p, "w.dmat", *words)
    assert not (tmp_path / "out").exists(), name


# ------------------------------------------------------- skin and face too
@pytest.mark.parametrize("extra, flag", [
    (["--pose", EXAMPLES / "creature-pose.dmat", "--posed-out", "posed.xyz"], "--posed-out"),
    (["--json", "taken.json"], "--json"),
    (["--weights-out", "m.glb"], "--weights-out"),
])
def test_skin_checks_every_output_before_writing_any(tmp_path, extra, flag):
    (tmp_path / "taken.json").mkdir()
    p = rigkit("skin", EXAMPLES / "creature.obj", EXAMPLES / "creature.tgf", "-o", "m.glb", "--skinning", "heat",
               *extra, cwd=tmp_path)
    one_line_error(p, flag)
    assert leftovers(tmp_path) == ["taken.json"]  # the GLB was not written first


def test_face_checks_its_outputs_before_any_work(tmp_path):
    (tmp_path / "stats.json").mkdir()
    p = rigkit("face", "--generic", EXAMPLES, "--target", EXAMPLES / "creature.obj", "--samples", EXAMPLES,
               "-o", tmp_path / "rig", "--json", tmp_path / "stats.json")
    one_line_error(p, "--json", "is a folder")
    assert leftovers(tmp_path) == ["stats.json"]
