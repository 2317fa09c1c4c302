"""Run a batch of jobs on dask.distributed: a local cluster by default, or a running scheduler and its workers.

:func:`run_batch` hashes each job's inputs and options, skips (with
``resume``) those whose outputs are complete and unchanged, submits the rest
as dask tasks (:func:`rigkit.batch.job.run_job`, one per job), and collects
their records as they finish. A bad asset fails its own job, inside the task,
with the single command's one-line message; the others go on. A worker that
dies under a job (killed, out of memory) makes dask report ``KilledWorker``;
the job is then submitted again, up to ``retries`` times, before it is marked
failed.

The local cluster has worker processes with one thread each, bound to
127.0.0.1. Its scheduler is told to give up on a task at the first worker
that dies under it (``allowed-failures = 0``), so that ``retries`` counts
every restart. A remote scheduler keeps its own setting (dask's default
reschedules a task 3 times before it reports ``KilledWorker``).
"""

from __future__ import annotations

import contextlib
import logging
import shutil
import signal
import threading
import time
import uuid
from collections import deque
from pathlib import Path

from rigkit.batch.hashing import is_complete, job_hash
from rigkit.batch.job import JobRecord, run_job
from rigkit.batch.summary import BatchResult
from rigkit.core.errors import InputError
from rigkit.core.params import ParamError
from rigkit.core.parallel import available_cpus
from rigkit.core.progress import Stages

#: how long to wait for a scheduler given by address
CONNECT_TIMEOUT_S = 10
#: how often the count of worker threads (the jobs kept in flight) is asked again
SLOTS_REFRESH_S = 0.5


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


@contextlib.contextmanager
def _sigint_ignored():
    """Ignore Ctrl-C while the local workers start: they inherit it, so that Ctrl-C stops this process only,
    which then closes the cluster (a worker that got Ctrl-C too would die with a traceback mid-job)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


@contextlib.contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None):
    """A dask ``Client``: of the scheduler at ``scheduler``, or of a new local cluster of ``workers`` processes.

    Parameters
    ----------
    scheduler : str, optional
        ``tcp://HOST:PORT`` of a running ``dask scheduler``.
    workers : int, optional
        Local cluster only: worker processes, one thread each (default: the available cores).

    Raises
    ------
    InputError
        If dask.distributed is not installed, or the scheduler cannot be reached.
    """
    try:
        import dask  # deferred: dask.distributed is the optional [batch] extra, loaded only when a batch runs
        from distributed import Client, LocalCluster  # deferred, see above
    except ImportError:
        raise InputError("dask.distributed is not installed: pip install 'rigkit[batch]'", "rigkit batch") from None
    if scheduler:
        try:
            client = Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
        except (OSError, TimeoutError, ValueError, TypeError) as exc:
            raise ParamError("scheduler", f"cannot reach a dask scheduler at {scheduler} ({exc})") from None
        try:
            yield client
        finally:
            client.close()
        return
    n = available_cpus() if workers is None else int(workers)
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), _sigint_ignored():
        # everything on 127.0.0.1, the dashboard on a free port (its pages need bokeh; without it, dask's own
        # HTTP endpoints only)
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address="127.0.0.1:0", silence_logs=logging.ERROR)
    try:
        client = Client(cluster)
        try:
            yield client
        finally:
            client.close()
    finally:
        cluster.close()


def _dashboard(client) -> str | None:
    try:
        if "dashboard" in client.scheduler_info().get("services", {}):
            return client.dashboard_link
    except (OSError, KeyError, ValueError):
        pass
    return None


def _worker_loss(exc) -> bool:
    from distributed import KilledWorker  # deferred: the [batch] extra, see dask_client

    return isinstance(exc, KilledWorker)


def remove_leftovers(outdir: Path, ids, before: float) -> None:
    """Remove staging folders of these jobs that were made before ``before`` (by runs that were stopped)."""
    for jid in ids:
        for p in list(outdir.glob(f".{jid}.partial-*")) + list(outdir.glob(f".{jid}.old-*")):
            with contextlib.suppress(OSError):
                if p.stat().st_mtime < before:
                    shutil.rmtree(p, ignore_errors=True)


def run_batch(specs, outdir, entry, scheduler: str | None = None, workers: int | None = None, retries: int = 2,
              resume: bool = False, progress=None) -> BatchResult:
    """Run jobs on dask.distributed, each into ``outdir/<id>/``.

    Parameters
    ----------
    specs : list of JobSpec
        From :func:`rigkit.batch.manifest.plan_jobs`.
    outdir : path-like
        The output folder, on a filesystem the workers share.
    entry : callable(argv) -> int
        The single command's entry point, module-level (it travels to the
        workers by reference): ``rigkit.cli.batch.run_command``.
    scheduler : str, optional
        A running scheduler's address; without it a local cluster is started.
    workers : int, optional
        Local cluster: worker processes (default: the available cores, at most one per job).
    retries : int
        Times a job is submitted again after a worker died under it.
    resume : bool
        Skip jobs whose outputs are complete and whose inputs and options are unchanged.
    progress : callable(message), optional
        Told the cluster's address and dashboard, and after each job: done / failed / running, elapsed, remaining.

    Returns
    -------
    BatchResult
    """
    t0 = time.perf_counter()
    wall0 = time.time()
    st = Stages(progress)
    outdir = Path(outdir).resolve()
    outdir.mkdir(parents=True, exist_ok=True)
    with st.stage("hash inputs"):
        digests = {s.id: job_hash(s.args, s.inputs) for s in specs}
    records: dict[str, JobRecord] = {}
    if resume:
        for s in specs:
            marker = is_complete(outdir / s.id, digests[s.id])
            if marker is not None:
                records[s.id] = JobRecord(s.id, "skipped", float(marker.get("seconds") or 0.0),
                                          stats=marker.get("stats"), attempts=0)
        if records:
            st.report(f"resume: {len(records)} of {len(specs)} jobs complete and unchanged, skipped")
    todo = [s for s in specs if s.id not in records]
    result = BatchResult([], 0.0)
    if todo:
        n_local = None if scheduler else min(workers or available_cpus(), len(todo))
        st.start("start cluster")
        with dask_client(scheduler, n_local) as client:
            st.start("run jobs")
            result.startup_s = st.timings["start cluster"]
            result.dashboard = _dashboard(client)
            result.workers = sum(client.nthreads().values())
            where = scheduler or f"a local cluster of {result.workers} worker process(es)"
            st.report(f"running {len(todo)} jobs on {where}"
                      + (f"; dashboard {result.dashboard}" if result.dashboard else ""))
            if not result.workers:
                st.report("the scheduler has no workers yet: waiting for one (start `dask worker ADDRESS`)")
            _collect(client, todo, outdir, digests, entry, retries, records, st)
    remove_leftovers(outdir, [s.id for s in specs], wall0)
    result.jobs = [records[s.id] for s in specs]
    result.timings = st.finish()
    result.seconds = time.perf_counter() - t0
    return result


def _collect(client, todo, outdir, digests, entry, retries, records, st) -> None:
    """Submit the jobs, as many at a time as the cluster has threads; resubmit those whose worker died.

    Keeping no more jobs in flight than there are worker threads means a
    worker holds only the job it runs: its death costs that job one retry,
    not every job queued behind it. The price is one scheduler round trip
    between two jobs on a worker (part of the overhead ``bench/batch.py``
    measures). Fills ``records`` as jobs finish.
    """
    from distributed import as_completed  # deferred: the [batch] extra, see dask_client

    token = uuid.uuid4().hex[:8]
    order = {s.id: k for k, s in enumerate(todo)}
    attempts = {s.id: 1 for s in todo}
    waiting = deque(todo)  # not yet submitted; a job to retry goes first
    futures: dict = {}  # key -> (future, spec): submitted, not yet collected
    ac = as_completed(with_results=True, raise_errors=False)  # results fetched as the jobs finish
    slots = [0, -1.0]  # worker threads, when last asked

    def fill():
        now = time.perf_counter()
        if now - slots[1] > SLOTS_REFRESH_S:  # workers may come and go; asking costs a round trip
            slots[:] = [max(1, sum(client.nthreads().values())), now]
        while waiting and len(futures) < slots[0]:
            spec = waiting.popleft()
            f = client.submit(run_job, spec, str(outdir), digests[spec.id], entry, pure=False,
                              key=f"rigkit-job-{token}-{order[spec.id]}-{attempts[spec.id]}")
            futures[f.key] = (f, spec)
            ac.add(f)

    t0 = time.perf_counter()
    done = failed = 0
    try:
        fill()
        for fut, value in ac:
            _, spec = futures.pop(fut.key)
            if fut.status == "finished":
                rec = value
                rec.attempts = attempts[spec.id]
            else:
                exc = fut.exception() if fut.status == "error" else None  # (value is dask's exception triple)
                lost = exc is not None and _worker_loss(exc)
                fut.release()
                if lost and attempts[spec.id] <= retries:
                    attempts[spec.id] += 1
                    st.report(f"{spec.id}: its worker died; retry {attempts[spec.id] - 1} of {retries}")
                    waiting.appendleft(spec)
                    fill()
                    continue
                if lost:
                    msg = (f"the worker running it died {attempts[spec.id]} time(s) (killed, or out of memory?); "
                           f"gave up after {retries} retries")
                elif exc is not None:
                    text = str(exc).strip()
                    msg = f"{type(exc).__name__}: {text.splitlines()[0] if text else 'no message'}"
                else:
                    msg = "cancelled (the scheduler lost it)"
                rec = JobRecord(spec.id, "failed", 0.0, error=msg, attempts=attempts[spec.id])
            fut.release()
            records[spec.id] = rec
            done += 1
            failed += rec.status == "failed"
            fill()
            elapsed = time.perf_counter() - t0
            left = len(todo) - done
            eta = f", about {_clock(elapsed / done * left)} left" if left else ""
            st.report(f"[{done}/{len(todo)}] {spec.id} {rec.status}: {done - failed} ok, {failed} failed, "
                      f"{len(futures)} running, {_clock(elapsed)} elapsed{eta}")
    finally:
        if futures:  # interrupted (Ctrl-C): forget the queued jobs; those running finish on their own
            client.cancel([f for f, _ in futures.values()])
