"""``rigkit batch`` benchmark: throughput on 1 and 2 local workers, scheduler overhead per job, cost per job kind.

Usage::

    .venv/bin/python bench/batch.py [--data DIR] [--repeat N] [--skip-kinds]

1. Throughput: a manifest of 16 jobs over 8 real rigs of ``../shared/data``
   and ``examples/rigs`` (bone-heat ``skin`` and heat-weighted ``field`` for
   each), run by :func:`rigkit.batch.run_batch` on a local cluster of 1 and
   then of 2 worker processes, in this one run. Jobs per minute count from the
   cluster's start-up to the last job (start-up shown separately); the ratio
   is 2-worker throughput over 1-worker throughput.
2. Scheduler overhead: 64 trivial jobs (an entry point that does nothing) on
   1 worker; overhead per job = (wall time of the jobs - their own run time)
   / jobs: dask's round trip plus rigkit's staging folder, rename and marker.
   Concurrency is the jobs' own run times added up over the wall time: how
   many jobs ran at once on average (at most the worker count), which a
   change of the machine's load between the two runs disturbs less than
   the throughput ratio does. CPU share is the jobs' CPU time over their
   wall time: near 1 when each job had a core to itself, about 0.5 when
   the machine's other work left the two workers one core between them.
3. Per job kind (``--skip-kinds`` leaves it out): each kind's single command
   in a fresh process, its wall time and peak memory (``ru_maxrss`` of the
   child), for the scaling plan in ``docs/batch.md``.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from rigkit.batch import JobSpec, plan_jobs, read_manifest, run_batch  # noqa: E402
from rigkit.cli.batch import job_parser, run_command  # noqa: E402

#: (name, mesh, rig): the rig paths under examples/rigs are the repository's own
RIGS = [
    ("arm", "rigs/arm/arm.obj", "rigs/arm/arm.tgf"),
    ("elephant", "rigs/elephant/elephant.obj", "rigs/elephant/elephant.tgf"),
    ("cheburashka", "rigs/cheburashka/cheburashka.off", "rigs/cheburashka/cheburashka.tgf"),
    ("teddy", "meshes/polyvector/teddy.off", "examples/rigs/teddy.tgf"),
    ("bumpy-cube", "meshes/polyvector/bumpy-cube.obj", "examples/rigs/bumpy-cube.tgf"),
    ("eight", "meshes/polyvector/eight.off", "examples/rigs/eight-low.tgf"),
    ("bunny", "meshes/tet/bunny.off", "examples/rigs/bunny.tgf"),
    ("rocker-arm", "meshes/polyvector/rocker-arm2500.obj", "examples/rigs/rocker-arm2500.tgf"),
]


def noop(argv) -> int:  # noqa: ARG001 - the entry point's signature
    """An entry point that does nothing: a trivial job."""
    return 0


def _path(data: Path, p: str) -> str:
    return str(ROOT / p) if p.startswith("examples/") else str(data / p)


def manifest_text(data: Path) -> str:
    out = []
    for name, mesh, rig in RIGS:
        m, r = _path(data, mesh), _path(data, rig)
        out.append(f'[[job]]\nid = "{name}-skin"\nargs = ["skin", "{m}", "{r}", "-o", "{{out}}/rig.glb", '
                   f'"--skinning", "heat", "--json", "{{out}}/stats.json"]\n')
        out.append(f'[[job]]\nid = "{name}-field"\nargs = ["field", "{m}", "{r}", "-o", "{{out}}/field", '
                   f'"--skinning", "heat", "--json", "{{out}}/stats.json"]\n')
    return "\n".join(out)


def throughput(specs, workers: int, tmp: Path) -> dict:
    res = run_batch(specs, tmp / f"out-{workers}-{time.time_ns()}", run_command, workers=workers, retries=0)
    failed = [j.id for j in res.jobs if j.status != "ok"]
    if failed:
        raise SystemExit(f"jobs failed on {workers} worker(s): {failed}: {[j.error for j in res.jobs if j.error]}")
    run_s = res.seconds - res.startup_s
    return {"workers": workers, "startup_s": res.startup_s, "run_s": run_s, "jobs": len(res.jobs),
            "job_s": sum(j.seconds for j in res.jobs), "cpu_s": sum(j.cpu_seconds for j in res.jobs),
            "jpm": 60 * len(res.jobs) / run_s,
            "jpm_with_startup": 60 * len(res.jobs) / res.seconds}


def overhead(tmp: Path, n: int = 64) -> dict:
    specs = [JobSpec(f"t{k}", ("skin",), ("skin",), (), None) for k in range(n)]
    res = run_batch(specs, tmp / f"trivial-{time.time_ns()}", noop, workers=1, retries=0)
    run_s = res.seconds - res.startup_s
    own = sum(j.seconds for j in res.jobs)
    return {"jobs": n, "run_s": run_s, "own_s": own, "per_job_ms": 1000 * (run_s - own) / n,
            "startup_s": res.startup_s}


def kinds(data: Path, tmp: Path) -> list[dict]:
    """Each job kind's single command in a fresh process: wall time and peak resident memory."""
    toy = tmp / "toyface"
    subprocess.run([sys.executable, str(ROOT / "examples/face/make_toy.py"), str(toy)], check=True,
                   capture_output=True)
    arm = (str(data / "rigs/arm/arm.obj"), str(data / "rigs/arm/arm.tgf"))
    cre = (str(ROOT / "examples/creature.obj"), str(ROOT / "examples/creature.tgf"))
    runs = [
        ("skin heat", "arm (8.3k V)", ["skin", *arm, "-o", str(tmp / "k1.glb"), "--skinning", "heat"]),
        ("field heat", "arm (16.6k F)", ["field", *arm, "-o", str(tmp / "k2"), "--skinning", "heat"]),
        ("skin heat", "armadillo (43k V)", ["skin", str(data / "rigs/armadillo/armadillo.obj"),
                                            str(data / "rigs/armadillo/armadillo.tgf"), "-o", str(tmp / "k3.glb"),
                                            "--skinning", "heat"]),
        ("skin bbw (1 process)", "creature (5.3k V)", ["skin", *cre, "-o", str(tmp / "k4.glb"), "--skinning", "bbw",
                                                       "--workers", "1"]),
        ("sketch", "examples/sketches/session.json", ["sketch", str(ROOT / "examples/sketches/session.json"),
                                                      "-o", str(tmp / "k5.glb")]),
        ("face", "toy face (examples/face)", ["face", "--generic", str(toy / "generic"), "--target",
                                              str(toy / "actor.obj"), "--samples", str(toy / "scans"),
                                              "-o", str(tmp / "k6")]),
        ("(python + rigkit import)", "rigkit --version", ["--version"]),
    ]
    env = {**os.environ, "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    rows = []
    for kind, data_name, argv in runs:
        t0 = time.perf_counter()
        p = subprocess.Popen([sys.executable, "-m", "rigkit.cli.main", *argv, *(["--quiet"] if argv[0] != "--version"
                                                                              else [])],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        if p.returncode:
            raise SystemExit(f"{argv}: exit {p.returncode}: {p.stderr.read().decode()[-500:]}")
        rows.append({"kind": kind, "data": data_name, "wall_s": wall, "peak_mb": usage.ru_maxrss / 1024})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT.parent / "shared" / "data"))
    ap.add_argument("--repeat", type=int, default=2,
                    help="throughput runs per worker count, 1 and 2 workers alternating (the best of each is kept)")
    ap.add_argument("--skip-kinds", action="store_true", help="leave out the per-kind cost table")
    a = ap.parse_args()
    data = Path(a.data)
    with tempfile.TemporaryDirectory(prefix="rigkit-bench-batch-") as d:
        tmp = Path(d)
        m = tmp / "manifest.toml"
        m.write_text(manifest_text(data))
        specs = plan_jobs(read_manifest(m, ("skin", "field")), job_parser(), tmp, str(m))
        print(f"{len(specs)} jobs (bone-heat skin + heat field on {len(RIGS)} rigs); "
              f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f}", flush=True)
        best = {}
        for _ in range(a.repeat):
            for w in (1, 2):
                r = throughput(specs, w, tmp)
                if w not in best or r["jpm"] > best[w]["jpm"]:
                    best[w] = r
                print(f"  {w} worker(s): {r['run_s']:.1f} s for the jobs (+{r['startup_s']:.1f} s start-up), "
                      f"{r['jpm']:.1f} jobs/min; the jobs' own times add up to {r['job_s']:.1f} s "
                      f"({r['cpu_s']:.1f} s of CPU); "
                      f"load average {os.getloadavg()[0]:.1f}", flush=True)
        o = overhead(tmp)
        ratio = best[2]["jpm"] / best[1]["jpm"]
        ratio_su = best[2]["jpm_with_startup"] / best[1]["jpm_with_startup"]
        print()
        print("| workers | jobs | start-up s | jobs s | jobs/min | jobs/min incl. start-up | concurrency | CPU share |")
        print("|---|---|---|---|---|---|---|---|")
        for w in (1, 2):
            r = best[w]
            print(f"| {w} | {r['jobs']} | {r['startup_s']:.2f} | {r['run_s']:.1f} | {r['jpm']:.1f} | "
                  f"{r['jpm_with_startup']:.1f} | {r['job_s'] / r['run_s']:.2f} | {r['cpu_s'] / r['job_s']:.2f} |")
        print(f"\nscaling ratio (2 workers / 1): {ratio:.2f} (goal >= 1.8); with start-up: {ratio_su:.2f}")
        print(f"scheduler overhead: {o['per_job_ms']:.1f} ms per job (goal < 50 ms; {o['jobs']} trivial jobs on "
              f"1 worker in {o['run_s']:.2f} s, their own time {o['own_s'] * 1000:.1f} ms)")
        print(f"job time summed over the 1-worker run: {best[1]['job_s']:.1f} s of {best[1]['run_s']:.1f} s")
        if not a.skip_kinds:
            print("\n| job kind | data | wall s (fresh process) | peak memory MB |")
            print("|---|---|---|---|")
            for r in kinds(data, tmp):
                print(f"| {r['kind']} | {r['data']} | {r['wall_s']:.2f} | {r['peak_mb']:.0f} |")
        print(f"\nload average at the end: {os.getloadavg()[0]:.1f}; children peak RSS "
              f"{resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024:.0f} MB")


if __name__ == "__main__":
    main()
