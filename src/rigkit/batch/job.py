"""One job, as a worker runs it: the single command in-process, into a staging folder renamed on success.

:func:`run_job` runs on a dask worker (or anywhere): it makes
``OUTDIR/.<id>.partial-<random>/``, runs the command with ``{out}`` standing
for that folder, and, if the command exits with status 0, writes the resume
marker (:mod:`rigkit.batch.hashing`) into it and renames it to
``OUTDIR/<id>/``. Otherwise it removes it: a job's outputs appear completely
or not at all. The command's output is captured per thread; its last line on
stderr is the error a failed job reports (the single command's one-line
message, e.g. ``rigkit skin: error: arm.obj: ...``).

Inside a job, :data:`rigkit.core.parallel.WORKERS_ENV` is 1: BBW's bone
solves run in the job's own process, which is the share of the cores the
dask worker was given (dask's nanny also starts workers with one BLAS/OpenMP
thread each).
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
import sys
import threading
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

from rigkit.batch.hashing import MARKER, output_files
from rigkit.batch.manifest import OUT, JobSpec
from rigkit.core.parallel import WORKERS_ENV
from rigkit.io.atomic import write_text_atomic

#: a job's status in the summary
STATUSES = ("ok", "failed", "skipped")


@dataclass
class JobRecord:
    """What became of one job.

    Attributes
    ----------
    id : str
    status : {"ok", "failed", "skipped"}
    seconds : float
        The job's run time on its worker (for a skipped job: the recorded time of the run that made its outputs).
    error : str or None
        The one-line error of a failed job.
    stats : dict or None
        The job's own ``--json`` statistics, when it wrote them into ``{out}``.
    attempts : int
        How many times it was started (more than 1 when a worker died under it); 0 when skipped.
    cpu_seconds : float
        CPU time of the job's worker process while the job ran (less than ``seconds`` when the
        machine's cores were busy with other work, or the job waited on the disk).
    """

    id: str
    status: str
    seconds: float = 0.0
    error: str | None = None
    stats: dict | None = None
    attempts: int = 1
    cpu_seconds: float = 0.0

    def to_dict(self) -> dict:
        return {"id": self.id, "status": self.status, "seconds": self.seconds, "error": self.error,
                "stats": self.stats, "attempts": self.attempts, "cpu_seconds": self.cpu_seconds}


class _ThreadStream:
    """Stands for ``sys.stdout``/``sys.stderr``: writes go to the current thread's buffer while it has one."""

    def __init__(self, name: str, original):
        self._name = name
        self._original = original

    def _buffer(self):
        return getattr(_local, self._name, None)

    def write(self, s):
        buf = self._buffer()
        return (buf if buf is not None else self._original).write(s)

    def flush(self):
        buf = self._buffer()
        (buf if buf is not None else self._original).flush()

    def isatty(self):
        buf = self._buffer()
        return False if buf is not None else self._original.isatty()

    def __getattr__(self, name):
        return getattr(self._original, name)


_local = threading.local()
_install_lock = threading.Lock()


@contextlib.contextmanager
def captured_output():
    """Capture what this thread writes to ``sys.stdout`` and ``sys.stderr`` (other threads are not affected).

    Yields the two buffers, ``(out, err)``.
    """
    with _install_lock:
        for name in ("stdout", "stderr"):
            if not isinstance(getattr(sys, name), _ThreadStream):
                setattr(sys, name, _ThreadStream(name, getattr(sys, name)))
    out, err = io.StringIO(), io.StringIO()
    _local.stdout, _local.stderr = out, err
    try:
        yield out, err
    finally:
        _local.stdout = _local.stderr = None


_cap_lock = threading.Lock()
_cap_users = [0, None]  # jobs running in this process, the variable's value before the first


@contextlib.contextmanager
def one_process_per_job():
    """Set :data:`~rigkit.core.parallel.WORKERS_ENV` to 1 while any job of this process runs; then restore it."""
    with _cap_lock:
        if _cap_users[0] == 0:
            _cap_users[1] = os.environ.get(WORKERS_ENV)
            os.environ[WORKERS_ENV] = "1"
        _cap_users[0] += 1
    try:
        yield
    finally:
        with _cap_lock:
            _cap_users[0] -= 1
            if _cap_users[0] == 0:
                if _cap_users[1] is None:
                    os.environ.pop(WORKERS_ENV, None)
                else:
                    os.environ[WORKERS_ENV] = _cap_users[1]


def publish(stage: Path, final: Path) -> None:
    """Rename the finished staging folder to ``final``, replacing an older one (each step a rename)."""
    for _ in range(5):
        old = None
        if final.exists():
            old = final.with_name(f".{final.name}.old-{uuid.uuid4().hex[:12]}")
            try:
                os.rename(final, old)
            except FileNotFoundError:
                old = None
        try:
            os.rename(stage, final)
        except OSError:  # e.g. another run of the same job renamed its folder in between: try again
            if old is not None:  # put the previous outputs back meanwhile
                with contextlib.suppress(OSError):
                    os.rename(old, final)
            continue
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        return
    raise OSError(f"could not move {stage} to {final}")


def _one_line(text: str) -> str:
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    return lines[-1] if lines else ""


def as_given(message: str, spec: JobSpec, stage: Path, final: Path) -> str:
    """``message`` with the paths spelled as the manifest spells them, and the job's folder for the staging folder.

    So a failed job reports the line the single command prints when run from the manifest's folder with
    ``{out}`` standing for ``OUTDIR/<id>``.
    """
    pairs = []
    for given, run in zip(spec.args, spec.argv):
        if given != run and OUT not in given:
            if given.startswith("--") and "=" in given:
                given, run = given.split("=", 1)[1], run.split("=", 1)[1]
            pairs.append((run, given))
    for run, given in sorted(pairs, key=lambda p: -len(p[0])):
        message = message.replace(run, given)
    return message.replace(str(stage), str(final))


def run_job(spec: JobSpec, outdir, digest: str, entry) -> JobRecord:
    """Run one job into ``outdir/<id>/`` through ``entry``, the single command's entry point.

    Parameters
    ----------
    spec : JobSpec
    outdir : str or path-like
        The batch's output folder (absolute, and visible to the worker).
    digest : str
        The job's hash (:func:`rigkit.batch.hashing.job_hash`), recorded in its marker.
    entry : callable(argv) -> int
        Runs one command (``rigkit.cli.batch.run_command``): exit status 0
        on success, 2 (with one line on stderr) for bad input.

    Returns
    -------
    JobRecord
        ``ok`` with the job's statistics, or ``failed`` with its one-line error.
    """
    t0, cpu0 = time.perf_counter(), time.process_time()
    outdir = Path(outdir)
    final = outdir / spec.id
    stage = outdir / f".{spec.id}.partial-{uuid.uuid4().hex[:12]}"
    stage.mkdir(parents=True)
    argv = [a.replace(OUT, str(stage)) for a in spec.argv]
    try:
        error = None
        with one_process_per_job(), captured_output() as (_, err):
            try:
                rc = entry(argv)
            except SystemExit as exc:  # argparse's --help or usage error
                rc = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
            except Exception as exc:  # noqa: BLE001 - a bug in a command: the job fails, the batch goes on
                rc, error = 1, f"{type(exc).__name__}: {_one_line(str(exc)) or 'no message'}"
        seconds, cpu = time.perf_counter() - t0, time.process_time() - cpu0
        if rc != 0:
            error = error or _one_line(err.getvalue()) or f"exit status {rc}"
            return JobRecord(spec.id, "failed", seconds, as_given(error, spec, stage, final), cpu_seconds=cpu)
        stats = None
        if spec.stats and (stage / spec.stats).is_file():
            with contextlib.suppress(OSError, ValueError):
                stats = json.loads((stage / spec.stats).read_text(encoding="utf-8"))
        marker = {"id": spec.id, "hash": digest, "args": list(spec.args), "files": output_files(stage),
                  "seconds": seconds, "stats": stats}
        write_text_atomic(stage / MARKER, json.dumps(marker, indent=2) + "\n")
        publish(stage, final)
        return JobRecord(spec.id, "ok", seconds, stats=stats, cpu_seconds=cpu)
    finally:
        if stage.exists():
            shutil.rmtree(stage, ignore_errors=True)
