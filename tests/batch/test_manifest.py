"""The manifest, the resume hash and one job, without a cluster: what is refused before anything runs,
what a job's paths and outputs become, and that a job's output capture and worker cap hold."""

from __future__ import annotations

import os
import sys
import threading
from pathlib import Path

import pytest

from rigkit.batch import plan_jobs, read_manifest, runner
from rigkit.batch.hashing import MARKER, is_complete, job_hash
from rigkit.batch.job import captured_output, run_job
from rigkit.cli.batch import job_parser, run_command
from rigkit.cli.main import main
from rigkit.core.errors import InputError
from rigkit.core.parallel import WORKERS_ENV, process_map
from tests.conftest import EXAMPLES

COMMANDS = ("skin", "field", "face", "sketch")


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


GOOD = '''
[[job]]
id = "creature"
args = ["skin", "creature.obj", "rigs/creature.tgf", "-o", "{out}/c.glb", "--skinning", "heat",
        "--json={out}/stats.json"]

[[job]]
id = "field_1"
args = ["field", "/abs/m.obj", "r.tgf", "-o", "{out}/f", "--weights", "w.dmat", "--lambda-align", "0.5"]
'''


def test_a_manifest_gives_jobs_whose_relative_paths_are_the_manifest_folders(tmp_path):
    (tmp_path / "sub").mkdir()
    m = _write(tmp_path / "sub" / "jobs.toml", GOOD)
    (tmp_path / "sub" / "creature.obj").write_text("v 0 0 0\n")
    jobs = read_manifest(m, COMMANDS)
    assert [j.id for j in jobs] == ["creature", "field_1"] and jobs[0].command == "skin"
    specs = plan_jobs(jobs, job_parser(), m.parent, str(m))
    base = str((tmp_path / "sub").resolve())
    a, b = specs
    assert a.argv == ("skin", f"{base}/creature.obj", f"{base}/rigs/creature.tgf", "-o", "{out}/c.glb",
                      "--skinning", "heat", "--json={out}/stats.json")
    assert a.args == jobs[0].args  # what the manifest said, recorded with the outputs
    assert a.inputs == (f"{base}/creature.obj",)  # only the inputs that exist are hashed
    assert a.stats == "stats.json"
    # an absolute path stays; numbers and choices are not paths
    assert b.argv == ("field", "/abs/m.obj", f"{base}/r.tgf", "-o", "{out}/f", "--weights", f"{base}/w.dmat",
                      "--lambda-align", "0.5")
    assert b.stats is None


@pytest.mark.parametrize("text, message", [
    ("[[job]\nid = 'x'", "not valid TOML"),
    ("title = 'x'", "unknown top-level key 'title'"),
    ("", "no jobs"),
    ("[[job]]\nargs = ['skin']", "job 1: missing 'id'"),
    ("[[job]]\nid = 'a'\nargs = ['skin', 'm.obj', 'r.tgf', '-o', 'x.glb']\n"
     "[[job]]\nid = 'a'\nargs = ['skin', 'm.obj', 'r.tgf', '-o', 'x.glb']", "job 'a': duplicate id"),
    ("[[job]]\nid = 'a/b'\nargs = ['skin']", "id 'a/b' is not a plain folder name"),
    ("[[job]]\nid = '..'\nargs = ['skin']", "id '..' is not a plain folder name"),
    ("[[job]]\nid = '.hidden'\nargs = ['skin']", "id '.hidden' is not a plain folder name"),
    ("[[job]]\nid = 3\nargs = ['skin']", "id 3 is not a plain folder name"),
    ("[[job]]\nid = 'a'\nargs = ['serve']", "job 'a': unknown command 'serve'"),
    ("[[job]]\nid = 'a'\nargs = 'skin m.obj'", "job 'a': 'args' must be a non-empty list of strings"),
    ("[[job]]\nid = 'a'\nargs = ['skin']\nretries = 3", "job 'a': unknown key 'retries'"),
])
def test_a_malformed_manifest_is_refused_naming_the_file(tmp_path, text, message):
    m = _write(tmp_path / "m.toml", text)
    with pytest.raises(InputError) as e:
        read_manifest(m, COMMANDS)
    assert str(e.value).startswith(f"{m}: ") and message in str(e.value), str(e.value)


def test_arguments_the_command_refuses_are_refused_before_anything_runs(tmp_path, capsys):
    m = _write(tmp_path / "m.toml", "[[job]]\nid = 'ok'\nargs = ['skin', 'm.obj', 'r.tgf', '-o', '{out}/x.glb']\n"
               "[[job]]\nid = 'bad'\nargs = ['skin', 'm.obj', 'r.tgf', '-o', '{out}/x.glb', '--colour', 'red']\n")
    out = tmp_path / "out"
    assert main(["batch", str(m), "-o", str(out), "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"rigkit batch: error: {m}: job 'bad': rigkit: error: unrecognized arguments: --colour red"
    assert not out.exists()  # nothing ran, not even the good job


@pytest.mark.parametrize("flags, message", [
    (["--workers", "0"], "--workers: --workers must be at least 1, got 0"),
    (["--retries", "-1"], "--retries: --retries must be at least 0, got -1"),
    (["--scheduler", "tcp://127.0.0.1:1", "--workers", "2"], "--workers: --workers is for the local cluster"),
])
def test_bad_options_exit_2_with_one_line(tmp_path, capsys, flags, message):
    m = _write(tmp_path / "m.toml", "[[job]]\nid = 'a'\nargs = ['skin', 'm.obj', 'r.tgf', '-o', '{out}/x.glb']\n")
    assert main(["batch", str(m), "-o", str(tmp_path / "o")] + flags) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"rigkit batch: error: {message}"), err


def test_an_unreachable_scheduler_is_a_one_line_error(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(runner, "CONNECT_TIMEOUT_S", 1)
    m = _write(tmp_path / "m.toml", f"[[job]]\nid = 'a'\nargs = ['skin', '{EXAMPLES}/creature.obj', "
                                    f"'{EXAMPLES}/creature.tgf', '-o', '{{out}}/x.glb']\n")
    assert main(["batch", str(m), "-o", str(tmp_path / "o"), "--scheduler", "tcp://127.0.0.1:9",
                 "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("rigkit batch: error: --scheduler: cannot reach a dask scheduler"), err


def test_the_hash_follows_the_inputs_content_and_the_options(tmp_path):
    a, d = tmp_path / "a.obj", tmp_path / "scans"
    a.write_text("v 0 0 0\n")
    d.mkdir()
    (d / "s1.obj").write_text("v 1 0 0\n")
    args = ("skin", "a.obj", "r.tgf", "-o", "{out}/x.glb")
    h = job_hash(args, [str(a), str(d)])
    assert h == job_hash(args, [str(a), str(d)])
    assert h != job_hash(args + ("--skinning", "heat"), [str(a), str(d)])  # options
    (tmp_path / "unrelated.obj").write_text("v 9 9 9\n")
    assert h == job_hash(args, [str(a), str(d)])
    (d / "s2.obj").write_text("v 2 0 0\n")  # a new file in an input folder
    h2 = job_hash(args, [str(a), str(d)])
    assert h2 != h
    a.write_text("v 0 0 1\n")  # the same size, another content
    assert job_hash(args, [str(a), str(d)]) != h2


def _specs(tmp_path, text):
    m = _write(tmp_path / "m.toml", text)
    return plan_jobs(read_manifest(m, COMMANDS), job_parser(), tmp_path, str(m))


def test_a_job_writes_its_folder_with_a_marker_or_nothing(tmp_path, capsys, monkeypatch):
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "bad.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2\n")
    good, bad = _specs(tmp_path, f"""
[[job]]
id = "good"
args = ["skin", "{EXAMPLES}/creature.obj", "{EXAMPLES}/creature.tgf", "-o", "{{out}}/c.glb", "--skinning", "heat",
        "--json", "{{out}}/stats.json"]
[[job]]
id = "bad"
args = ["skin", "in/bad.obj", "{EXAMPLES}/creature.tgf", "-o", "{{out}}/c.glb", "--skinning", "heat"]
""")
    out = tmp_path / "out"
    rec = run_job(good, out, "h1", run_command)
    assert rec.status == "ok" and rec.error is None and rec.stats["vertices"] == 5311
    assert sorted(p.name for p in (out / "good").iterdir()) == [MARKER, "c.glb", "stats.json"]
    assert is_complete(out / "good", "h1")["stats"] == rec.stats and is_complete(out / "good", "h2") is None
    (out / "good" / "c.glb").unlink()
    assert is_complete(out / "good", "h1") is None  # an output went missing: not complete
    (out / "good" / "stale.txt").write_text("from an older run")
    assert run_job(good, out, "h4", run_command).status == "ok"  # a rerun replaces the folder whole
    assert sorted(p.name for p in (out / "good").iterdir()) == [MARKER, "c.glb", "stats.json"]
    assert is_complete(out / "good", "h4") is not None

    rec = run_job(bad, out, "h3", run_command)
    assert WORKERS_ENV not in os.environ  # set while the jobs ran, then restored
    assert rec.status == "failed" and not (out / "bad").exists()
    assert sorted(p.name for p in out.iterdir()) == ["good"]  # no staging folder left
    # the single command's line, run from the manifest's folder
    monkeypatch.chdir(tmp_path)
    assert main(list(bad.args[:4]) + [str(out / "bad" / "c.glb"), "--skinning", "heat", "--quiet"]) == 2
    single = capsys.readouterr().err.strip()
    assert rec.error == single and single.startswith("rigkit skin: error: in/bad.obj: "), (rec.error, single)


def test_captured_output_is_per_thread():
    seen = {}

    def job(name):
        with captured_output() as (out, err):
            for _ in range(200):
                print(name)
                print(name.upper(), file=sys.stderr)
        seen[name] = (set(out.getvalue().split()), set(err.getvalue().split()))

    threads = [threading.Thread(target=job, args=(n,)) for n in ("a", "b", "c")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert seen == {n: ({n}, {n.upper()}) for n in ("a", "b", "c")}


def _pid(shared, item):  # noqa: ARG001 - process_map's signature
    return os.getpid()


def test_the_batch_worker_cap_keeps_process_map_in_the_jobs_process(monkeypatch):
    assert set(process_map(_pid, None, range(4), workers=2)) != {os.getpid()}  # worker processes without the cap
    monkeypatch.setenv(WORKERS_ENV, "1")
    assert set(process_map(_pid, None, range(4), workers=2)) == {os.getpid()}


def test_the_example_manifest_reads_only_files_that_exist():
    m = EXAMPLES / "batch" / "manifest.toml"
    specs = plan_jobs(read_manifest(m, COMMANDS), job_parser(), m.parent, str(m))
    assert len(specs) >= 4 and {s.args[0] for s in specs} >= {"skin", "field", "sketch"}
    for s in specs:
        outputs = [a for a in s.argv if "{out}" in a]
        ins = [a for a in s.argv[1:] if a.startswith("/") and "{out}" not in a]
        assert outputs and ins and list(s.inputs) == sorted(ins), s  # every path given is an input that exists
        assert all(a.startswith(str(EXAMPLES.resolve())) for a in ins), s
