"""``rigkit batch`` against a real ``dask scheduler`` and ``dask worker`` processes on 127.0.0.1.

The cluster (a scheduler and two single-thread workers, started with dask's own
commands) is shared by the tests of this module and always stopped at the end.
The scheduler runs with ``allowed-failures = 0``, so that a worker's death
reaches rigkit at once and ``--retries`` is the only retry count.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import distributed  # the [batch] extra, which `make test` installs: missing, these tests fail
import pytest

from rigkit.batch import plan_jobs, read_manifest, run_batch
from rigkit.batch.hashing import MARKER
from rigkit.cli.batch import job_parser, run_command
from rigkit.cli.main import main
from tests.conftest import DATA, EXAMPLES

DASK = Path(sys.executable).with_name("dask")
START_TIMEOUT_S = 60


def _spawn(args, log: Path, env=None):
    fh = open(log, "wb")
    return subprocess.Popen([str(DASK)] + args, stdout=fh, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                            env={**os.environ, **(env or {})}, start_new_session=True, cwd=log.parent)


def _kill(p) -> None:
    if p.poll() is None:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    p.wait(timeout=30)


class Cluster:
    """A scheduler and its workers, each its own process group."""

    def __init__(self, root: Path):
        self.root = root
        self.procs = {}
        sf = root / "scheduler.json"
        self.procs["scheduler"] = _spawn(["scheduler", "--host", "127.0.0.1", "--port", "0",
                                          "--dashboard-address", "127.0.0.1:0", "--scheduler-file", str(sf)],
                                         root / "scheduler.log",
                                         env={"DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "0"})
        t0 = time.monotonic()
        while not (sf.exists() and sf.stat().st_size):
            self._check(t0, "scheduler")
        time.sleep(0.2)
        self.address = json.loads(sf.read_text())["address"]
        assert self.address.startswith("tcp://127.0.0.1:"), self.address
        self.client = distributed.Client(self.address, timeout="20s")

    def _check(self, t0, what):
        assert time.monotonic() - t0 < START_TIMEOUT_S, f"{what} did not start: see {self.root}"
        for name, p in self.procs.items():
            assert p.poll() is None, f"{name} exited: " + (self.root / f"{name}.log").read_text()[-2000:]
        time.sleep(0.1)

    def start_worker(self, name: str) -> None:
        self.procs[name] = _spawn(["worker", self.address, "--name", name, "--nthreads", "1", "--nworkers", "1",
                                   "--host", "127.0.0.1", "--dashboard-address", "127.0.0.1:0"],
                                  self.root / f"{name}.log")
        t0 = time.monotonic()
        while name not in self.worker_names():
            self._check(t0, name)

    def worker_names(self) -> dict:
        """name -> address of the workers the scheduler has."""
        return {w["name"]: a for a, w in self.client.scheduler_info(n_workers=-1)["workers"].items()}

    def kill(self, name: str) -> None:
        _kill(self.procs.pop(name))

    def busy(self, name: str) -> bool:
        addr = self.worker_names().get(name)
        return bool(addr and self.client.processing([addr]).get(addr))

    def close(self) -> None:
        try:
            self.client.close()
        finally:
            for p in self.procs.values():
                _kill(p)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    c = Cluster(tmp_path_factory.mktemp("dask"))
    try:
        c.start_worker("a")
        c.start_worker("b")
        yield c
    finally:
        c.close()


def _toml(jobs: dict) -> str:
    return "".join(f"[[job]]\nid = {json.dumps(k)}\nargs = {json.dumps(v)}\n\n" for k, v in jobs.items())


def _manifest(folder: Path, jobs: dict) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    m = folder / "manifest.toml"
    m.write_text(_toml(jobs))
    return m


def _rel(p: Path, folder: Path) -> str:
    """``p`` relative to the manifest's folder (relative paths are the manifest's)."""
    return os.path.relpath(p, folder)


def _heat_field_jobs(folder: Path) -> dict:
    """Small real rigs: bone heat skinning and rig-guided fields."""
    rigs = {"creature": (EXAMPLES / "creature.obj", EXAMPLES / "creature.tgf"),
            "cheburashka": (DATA / "rigs/cheburashka/cheburashka.off", DATA / "rigs/cheburashka/cheburashka.tgf"),
            "arm": (DATA / "rigs/arm/arm.obj", DATA / "rigs/arm/arm.tgf")}
    jobs = {}
    for name, (m, r) in rigs.items():
        jobs[f"{name}-skin"] = ["skin", _rel(m, folder), _rel(r, folder), "-o", "{out}/rig.glb", "--skinning", "heat",
                                "--weights-out", "{out}/w.dmat", "--json", "{out}/stats.json"]
        jobs[f"{name}-field"] = ["field", _rel(m, folder), _rel(r, folder), "-o", "{out}/field", "--skinning", "heat",
                                 "--json", "{out}/stats.json"]
    return jobs


def _files(folder: Path) -> dict:
    return {p.relative_to(folder).as_posix(): p for p in sorted(folder.rglob("*")) if p.is_file()}


def _untimed(stats: dict) -> dict:
    return {k: v for k, v in stats.items() if not k.startswith("time") and not k.endswith("_s")}


def test_outputs_equal_the_single_commands_and_bad_assets_fail_their_own_job(cluster, tmp_path, capsys):
    jobs = {k: v for k, v in _heat_field_jobs(tmp_path).items() if k.startswith(("creature", "cheburashka"))}
    # a truncated copy of a real mesh, and a real rig whose bones are all outside the mesh it is given
    knight = DATA / "meshes/small/decimated-knight.off"
    (tmp_path / "knight-truncated.off").write_bytes(knight.read_bytes()[: knight.stat().st_size // 2])
    jobs["truncated"] = ["skin", "knight-truncated.off", _rel(DATA / "rigs/cheburashka/cheburashka.tgf", tmp_path),
                         "-o", "{out}/rig.glb", "--skinning", "heat"]
    jobs["no-bone-inside"] = ["field", _rel(knight, tmp_path), _rel(DATA / "rigs/arm/arm.tgf", tmp_path),
                              "-o", "{out}/field", "--skinning", "heat"]
    m = _manifest(tmp_path, jobs)
    out, summary = tmp_path / "out", tmp_path / "summary.json"
    rc = main(["batch", str(m), "-o", str(out), "--scheduler", cluster.address, "--json", str(summary)])
    table = capsys.readouterr().out
    assert rc == 1  # some job failed
    s = json.loads(summary.read_text())
    status = {j["id"]: j["status"] for j in s["jobs"]}
    assert [j["id"] for j in s["jobs"]] == list(jobs)  # the manifest's order
    assert status == {**{k: "ok" for k in jobs if k not in ("truncated", "no-bone-inside")},
                      "truncated": "failed", "no-bone-inside": "failed"}
    assert (s["ok"], s["failed"], s["skipped"]) == (4, 2, 0)
    assert not (out / "truncated").exists() and not (out / "no-bone-inside").exists()
    assert sorted(p.name for p in out.iterdir()) == sorted(k for k, v in status.items() if v == "ok")

    # each job, run as the single command from the manifest's folder with {out} = its folder, with one
    # BLAS thread as dask's nanny gives its workers (more threads change the last digits of the weights)
    single = tmp_path / "single"
    errors = {j["id"]: j["error"] for j in s["jobs"]}
    env = {**os.environ, "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    procs = {}
    for jid, args in jobs.items():
        (single / jid).mkdir(parents=True)
        argv = [a.replace("{out}", str(single / jid)) for a in args]
        procs[jid] = subprocess.Popen([sys.executable, "-m", "rigkit.cli.main"] + argv + ["--quiet"], cwd=tmp_path,
                                      env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    for jid, proc in procs.items():
        _, err = proc.communicate(timeout=120)
        code, err = proc.returncode, err.strip()
        if status[jid] == "failed":
            assert code == 2
            assert errors[jid] == err.replace(str(single), str(out)), (errors[jid], err)
            assert errors[jid] in table  # the error line in the table
            continue
        assert code == 0, err
        got, want = _files(out / jid), _files(single / jid)
        assert set(got) == set(want) | {MARKER}, jid
        for name, p in want.items():
            if name == "stats.json":
                stats = json.loads(p.read_text())
                assert _untimed(json.loads(got[name].read_text())) == _untimed(stats), jid
                assert _untimed(next(j for j in s["jobs"] if j["id"] == jid)["stats"]) == _untimed(stats)
            else:
                assert got[name].read_bytes() == p.read_bytes(), (jid, name)
    assert "truncated OFF" in errors["truncated"] and errors["truncated"].startswith(
        "rigkit skin: error: knight-truncated.off: ")
    assert errors["no-bone-inside"] == (f"rigkit field: error: {jobs['no-bone-inside'][2]}: "
                                        "no bone of the skeleton lies inside the mesh")


@pytest.mark.parametrize("retries", [2, 0])
def test_killing_a_worker_mid_run_retries_its_job_elsewhere(cluster, tmp_path, retries):
    cluster.start_worker("doomed")
    try:
        jobs = _heat_field_jobs(tmp_path)
        m = _manifest(tmp_path, jobs)
        out, summary = tmp_path / "out", tmp_path / "summary.json"
        rc = []
        t = threading.Thread(target=lambda: rc.append(main(["batch", str(m), "-o", str(out), "--scheduler",
                                                           cluster.address, "--retries", str(retries), "--json",
                                                           str(summary), "--quiet"])))
        t.start()
        t0 = time.monotonic()
        while not cluster.busy("doomed"):  # the worker has a job: kill it under that job
            assert time.monotonic() - t0 < 60 and t.is_alive(), "the doomed worker never got a job"
            time.sleep(0.02)
        cluster.kill("doomed")
    finally:
        if "doomed" in cluster.procs:
            cluster.kill("doomed")
    t.join(timeout=180)
    assert not t.is_alive()
    s = json.loads(summary.read_text())
    by_status = {st: [j for j in s["jobs"] if j["status"] == st] for st in ("ok", "failed")}
    if retries:
        assert rc == [0] and s["ok"] == len(jobs) and s["failed"] == 0
        # the killed job ran again, elsewhere; only it: a worker holds no job but the one it runs
        assert sorted(j["attempts"] for j in s["jobs"]) == [1] * (len(jobs) - 1) + [2]
    else:
        assert rc == [1] and s["ok"] == len(jobs) - 1 and len(by_status["failed"]) == 1
        assert by_status["failed"][0]["error"] == ("the worker running it died 1 time(s) (killed, or out of "
                                                    "memory?); gave up after 0 retries")
    for j in by_status["ok"]:
        assert (out / j["id"] / MARKER).is_file() and (out / j["id"] / "stats.json").is_file()
    for j in by_status["failed"]:
        assert not (out / j["id"]).exists()
    assert not [p for p in out.iterdir() if p.name.startswith(".")]  # no staging folder left


def _markers(out: Path) -> dict:
    return {p.parent.name: p.stat().st_mtime_ns for p in out.glob(f"*/{MARKER}")}


def test_resume_after_an_interrupted_run_redoes_nothing_complete(cluster, tmp_path):
    jobs = _heat_field_jobs(tmp_path)
    m = _manifest(tmp_path, jobs)
    out = tmp_path / "out"
    p = subprocess.Popen([sys.executable, "-m", "rigkit.cli.main", "batch", str(m), "-o", str(out),
                          "--scheduler", cluster.address], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        t0 = time.monotonic()
        while len(_markers(out)) < 2:
            assert time.monotonic() - t0 < 90 and p.poll() is None, p.stderr.read() if p.poll() is not None else ""
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)  # Ctrl-C
        _, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    assert p.returncode == 130 and b"interrupted" in err, err
    # the jobs that were running when the client stopped finish on their own: wait for the workers to be idle
    t0 = time.monotonic()
    while any(cluster.busy(w) for w in ("a", "b")) or list(out.glob(".*.partial-*")):
        assert time.monotonic() - t0 < 60
        time.sleep(0.1)
    time.sleep(0.5)
    complete = _markers(out)
    assert 2 <= len(complete) < len(jobs), complete  # interrupted: some done, some not
    files = {p: p.stat().st_mtime_ns for jid in complete for p in (out / jid).rglob("*") if p.is_file()}

    summary = tmp_path / "summary.json"
    assert main(["batch", str(m), "-o", str(out), "--scheduler", cluster.address, "--resume", "--json",
                 str(summary), "--quiet"]) == 0
    s = json.loads(summary.read_text())
    assert {j["id"] for j in s["jobs"] if j["status"] == "skipped"} == set(complete)
    assert {j["id"] for j in s["jobs"] if j["status"] == "ok"} == set(jobs) - set(complete)
    assert all(j["stats"] for j in s["jobs"])  # a skipped job's stats come from its recorded run
    assert {p: p.stat().st_mtime_ns for p in files} == files  # nothing complete was rewritten

    # changed options redo that job only; so does a changed input
    done = _markers(out)
    skin = next(k for k in complete if k.endswith("-skin"))
    jobs[skin] = jobs[skin] + ["--deformer", "lbs"]
    m.write_text(_toml(jobs))
    assert main(["batch", str(m), "-o", str(out), "--scheduler", cluster.address, "--resume", "--json",
                 str(summary), "--quiet"]) == 0
    s = json.loads(summary.read_text())
    assert {j["id"] for j in s["jobs"] if j["status"] == "ok"} == {skin}
    after = _markers(out)
    assert after[skin] != done[skin] and {k: v for k, v in after.items() if k != skin} == \
        {k: v for k, v in done.items() if k != skin}


def test_without_a_scheduler_a_local_cluster_on_127_0_0_1_runs_the_jobs(tmp_path):
    import psutil  # a dependency of distributed

    jobs = {"creature-skin": _heat_field_jobs(tmp_path)["creature-skin"]}
    specs = plan_jobs(read_manifest(_manifest(tmp_path, jobs), ["skin"]), job_parser(), tmp_path)
    listening = []

    def progress(message):
        if message.startswith("running"):  # the cluster is up: every socket it (and this module's cluster) listens on
            procs = [psutil.Process()] + psutil.Process().children(recursive=True)
            listening.extend(c.laddr.ip for p in procs for c in p.net_connections("inet") if c.status == "LISTEN")

    res = run_batch(specs, tmp_path / "out", run_command, workers=1, progress=progress)
    assert [(j.id, j.status, j.attempts) for j in res.jobs] == [("creature-skin", "ok", 1)]
    assert res.workers == 1 and res.exit_status == 0
    assert (tmp_path / "out" / "creature-skin" / "rig.glb").is_file()
    assert len(listening) >= 3 and set(listening) == {"127.0.0.1"}, listening  # scheduler, worker, nanny, dashboard
