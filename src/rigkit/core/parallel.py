"""Run independent CPU-bound tasks in worker processes.

Why not threads: scikit-sparse holds the GIL while CHOLMOD factorises, so
threads do not overlap factorisations. Why not ``multiprocessing``: forking
after CHOLMOD has run hangs the child (libgomp's thread pool does not survive
``fork``), and its spawn and forkserver modes re-import the caller's
``__main__``, which breaks scripts without a ``__main__`` guard.

So :func:`process_map` starts fresh interpreters (``python -m
rigkit.core.parallel``) with one BLAS/OpenMP thread each (MKL's, where it is
installed: :func:`worker_blas`), sends them the
shared data once and then one item at a time (whichever worker is free takes
the next), and collects the results in order. Functions travel by reference
(pickle), so they must be module-level.
"""

from __future__ import annotations

import glob
import importlib
import os
import pickle
import queue
import subprocess
import sys
import threading

#: Environment for workers: one thread each, so that workers do not oversubscribe the cores.
#: ``OMP_THREAD_LIMIT`` is needed besides ``OMP_NUM_THREADS``: Debian's CHOLMOD (SuiteSparse 5)
#: opens its OpenMP regions with a compiled-in ``num_threads(4)`` clause, which overrides
#: ``OMP_NUM_THREADS``; each supernode then wakes four threads on futexes. On the armadillo's
#: BBW that was 35 % of a worker's time (``perf``); with the limit one bone's active-set solve
#: took 2.6 s instead of 7.6 s.
_SINGLE_THREAD = {k: "1" for k in ("OMP_NUM_THREADS", "OMP_THREAD_LIMIT", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}

#: glibc malloc settings for workers: freed memory stays in the heap (no ``mmap`` for large
#: blocks, no trimming) and is backed by transparent huge pages. A BBW worker factorises a new
#: free block every active-set step (a factor of 50-100 MB); with glibc's defaults each step got
#: fresh pages from the kernel, and zeroing them on first touch was 12 % of a step on the
#: armadillo. Older glibc versions ignore tunables they do not know.
_WORKER_MALLOC = "glibc.malloc.hugetlb=1:glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=4000000000"


#: Set to ``system`` to keep the workers on the system's BLAS even where MKL is installed.
BLAS_ENV = "RIGKIT_WORKER_BLAS"


def worker_blas() -> dict:
    """Environment that puts MKL's BLAS and LAPACK under the workers' CHOLMOD, where MKL is installed.

    CHOLMOD's supernodal factorisation spends nearly all its time in BLAS
    (``dsyrk``, ``dgemm``, ``dtrsm``, ``dpotrf``). Debian's CHOLMOD calls
    whatever ``libblas.so.3`` is installed, OpenBLAS 0.3.21 here; MKL's
    sequential kernels factorised a 30k free block of the arm's BBW 20 %
    faster (0.094 s against 0.118 s) and cut the armadillo's bounds stage by
    16 % (23.4 s against 27.9 s on two workers), with the same active-set
    steps and weights within 1e-11. The workers are fresh interpreters, so
    ``LD_PRELOAD`` can put MKL's symbols first there; NumPy and SciPy use
    their own, symbol-prefixed OpenBLAS and are not affected. MKL comes
    from the ``mkl`` wheel (``rigkit[mkl]``, 1 GB installed); without it,
    on other systems, or with :data:`BLAS_ENV` = ``system``, this is empty.

    Returns
    -------
    dict
        Variables to add to a worker's environment.

    Examples
    --------
    >>> import os
    >>> os.environ[BLAS_ENV] = "system"
    >>> worker_blas()
    {}
    >>> del os.environ[BLAS_ENV]
    """
    if os.environ.get(BLAS_ENV, "").strip().lower() == "system" or not sys.platform.startswith("linux"):
        return {}
    found = sorted(glob.glob(os.path.join(sys.prefix, "lib", "libmkl_rt.so.*")))
    if not found:
        return {}
    preload = " ".join(t for t in (found[-1], os.environ.get("LD_PRELOAD")) if t)
    return {"LD_PRELOAD": preload, "MKL_THREADING_LAYER": "SEQUENTIAL", "MKL_INTERFACE_LAYER": "GNU,LP64"}


#: Environment variable that caps the worker processes of :func:`process_map` (``rigkit batch`` sets it
#: to 1 inside a job: the job's dask worker already is its share of the cores).
WORKERS_ENV = "RIGKIT_WORKERS"


def worker_limit() -> int | None:
    """The cap on worker processes that :data:`WORKERS_ENV` sets, if it is set to a positive integer.

    Returns
    -------
    int or None

    Examples
    --------
    >>> import os
    >>> os.environ[WORKERS_ENV] = "1"
    >>> worker_limit(), process_map(divmod, 7, [2, 3], workers=4)
    (1, [(3, 1), (2, 1)])
    >>> del os.environ[WORKERS_ENV]
    >>> worker_limit() is None
    True
    """
    value = os.environ.get(WORKERS_ENV, "").strip()
    return int(value) if value.isdigit() and int(value) >= 1 else None


def available_cpus() -> int:
    """CPUs this process may run on (its affinity mask where the OS has one).

    Returns
    -------
    int
        At least 1.

    Examples
    --------
    >>> available_cpus() >= 1
    True
    """
    if hasattr(os, "sched_getaffinity"):
        return max(1, len(os.sched_getaffinity(0)))
    return os.cpu_count() or 1


def _send(stream, obj, data: bytes | None = None) -> None:
    """Write one length-prefixed pickle (``data``: ``obj`` already pickled)."""
    if data is None:
        data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    stream.write(len(data).to_bytes(8, "little"))
    stream.write(data)
    stream.flush()


def _recv(stream):
    head = stream.read(8)
    if len(head) < 8:
        raise EOFError("worker pipe closed")
    n = int.from_bytes(head, "little")
    if n > 1 << 40:  # not a length we wrote: something else wrote to the pipe
        raise EOFError("corrupt worker pipe")
    data = stream.read(n)
    if len(data) < n:
        raise EOFError("worker pipe closed")
    return pickle.loads(data)


class WorkerError(RuntimeError):
    """A worker process died (e.g. killed for memory) before finishing its task.

    Examples
    --------
    >>> issubclass(WorkerError, RuntimeError)
    True
    """


def process_map(fn, shared, items, workers: int | None = None, on_done=None) -> list:
    """``[fn(shared, item) for item in items]``, computed in worker processes.

    Parameters
    ----------
    fn : module-level function ``fn(shared, item)``
    shared : picklable
        Sent to every worker once.
    items : sequence of picklable
    workers : int, optional
        Number of processes (default: the available CPUs, at most one per
        item). With one worker, or one item, everything runs in this process.
    on_done : callable(done, total), optional
        Called here after each finished item (for progress displays).

    Raises
    ------
    Exception
        The first exception ``fn`` raised in a worker, re-raised here.
    WorkerError
        If a worker process died.

    Examples
    --------
    With one worker everything runs in this process (any callable works):

    >>> process_map(divmod, 7, [2, 3], workers=1)
    [(3, 1), (2, 1)]
    """
    items = list(items)
    with WorkerPool(min(available_cpus() if workers is None else int(workers), len(items))) as pool:
        return pool.map(fn, shared, items, on_done)


class WorkerPool:
    """Worker processes started now and used by later :meth:`map` calls.

    A fresh interpreter takes 0.4-0.8 s to start and import numpy, SciPy and
    the worker's modules (``preload``); a caller with serial work of its own
    to do first starts the pool before it, so the workers are ready when the
    work arrives (BBW starts its workers before TetGen). With ``workers`` <= 1
    (or under :data:`WORKERS_ENV` = 1) no process is started and :meth:`map`
    runs in this process.

    Examples
    --------
    >>> with WorkerPool(1) as pool:
    ...     pool.workers, pool.map(divmod, 7, [2, 3])
    (1, [(3, 1), (2, 1)])
    """

    def __init__(self, workers: int | None = None, preload: tuple = ()):
        n = available_cpus() if workers is None else int(workers)
        self.workers = max(1, min(n, worker_limit() or n))
        self._procs: list = []
        if self.workers > 1:
            self._start(preload)

    def _start(self, preload) -> None:
        env = {**os.environ, **_SINGLE_THREAD}
        env["GLIBC_TUNABLES"] = ":".join(t for t in (env.get("GLIBC_TUNABLES"), _WORKER_MALLOC) if t)
        env.update(worker_blas())
        # The worker must find rigkit (and fn's module) the way this process does.
        src = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
        env["PYTHONPATH"] = os.pathsep.join([src] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
        try:
            for _ in range(self.workers):
                p = subprocess.Popen([sys.executable, "-m", "rigkit.core.parallel", str(os.getpid())],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env)
                self._procs.append(p)
                _send(p.stdin, (sys.path, tuple(preload)))
        except (OSError, ValueError):  # no usable interpreter (e.g. embedded Python): work here
            self._stop(kill=True)
            self.workers = 1

    def map(self, fn, shared, items, on_done=None) -> list:
        """``[fn(shared, item) for item in items]`` on the pool's workers (see :func:`process_map`)."""
        items = list(items)
        procs = self._procs[: len(items)]
        done = [0]
        lock = threading.Lock()

        def finished():
            with lock:
                done[0] += 1
                if on_done is not None:
                    on_done(done[0], len(items))

        if not procs:
            out = []
            for it in items:
                out.append(fn(shared, it))
                finished()
            return out
        payload = pickle.dumps((fn, shared), protocol=pickle.HIGHEST_PROTOCOL)  # once for all workers
        todo: queue.Queue = queue.Queue()
        for k in range(len(items)):
            todo.put(k)
        results: list = [None] * len(items)
        errors: list = []

        def feed(p):
            try:
                _send(p.stdin, None, payload)
                while not errors:
                    try:
                        k = todo.get_nowait()
                    except queue.Empty:
                        break
                    _send(p.stdin, (items[k],))
                    ok, value = _recv(p.stdout)
                    if not ok:
                        errors.append(value)
                        break
                    results[k] = value
                    finished()
            except (OSError, EOFError):
                try:
                    status = p.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    status = "unknown"
                errors.append(WorkerError(f"a worker process died (exit status {status}); out of memory?"))

        threads = [threading.Thread(target=feed, args=(p,), daemon=True) for p in procs]
        finished_normally = False
        try:
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            finished_normally = True
        finally:
            if not finished_normally:  # e.g. Ctrl-C here: stop the workers now
                self._stop(kill=True)
        if errors:
            self._stop(kill=True)  # a worker may be mid-item or dead: the pool is done
            raise errors[0]
        return results

    def _stop(self, kill: bool = False) -> None:
        for p in self._procs:
            if kill:
                p.kill()
            try:
                p.stdin.close()
            except OSError:
                pass
        for p in self._procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        self._procs = []
        self.workers = 1

    def close(self) -> None:
        """End the worker processes (they exit when their input closes)."""
        self._stop()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _die_with_parent(parent: int) -> None:  # pragma: no cover - runs in the worker processes
    """End this worker as soon as its parent is gone (killed with SIGKILL or SIGTERM).

    Without this a worker finishes its item first (tens of seconds of BBW)
    and then dies on the closed pipe. On Linux the kernel sends SIGKILL at
    the parent's death (``PR_SET_PDEATHSIG``); everywhere a watchdog thread
    also checks the parent id twice a second. ``parent`` is the id the
    parent passed on the command line: a parent killed while this worker was
    still starting is noticed too (its last messages may still sit in the
    pipe).
    """
    import signal
    import time

    try:
        import ctypes  # deferred: only workers need libc's prctl

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError, TypeError):
        pass
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)

    def watch():
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)

    threading.Thread(target=watch, daemon=True).start()


def _worker_main() -> None:  # pragma: no cover - runs in the worker processes
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    _die_with_parent(int(sys.argv[1]) if len(sys.argv) > 1 else os.getppid())
    # Results go to a private copy of the pipe; file descriptor 1 and
    # sys.stdout then point at stderr, so stray prints (Python's or a C
    # library's) cannot corrupt the results.
    inp = sys.stdin.buffer
    sys.stdout.flush()
    out = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    try:
        sys.path[:], preload = _recv(inp)  # before unpickling fn, whose module may live anywhere
    except EOFError:
        return
    for name in preload:  # while the parent still prepares the work
        try:
            importlib.import_module(name)
        except ImportError:  # the work's own unpickling reports it, if it needs the module
            pass
    fn = shared = None
    while True:
        try:
            msg = _recv(inp)
        except EOFError:
            return
        if len(msg) == 2:  # a new map: its function and shared data
            fn, shared = msg
            continue
        try:
            reply = (True, fn(shared, msg[0]))
        except Exception as exc:  # noqa: BLE001 - sent back and re-raised by the parent
            reply = (False, exc)
        try:
            try:
                _send(out, reply)
            except (pickle.PicklingError, TypeError, AttributeError):
                _send(out, (False, RuntimeError(f"{type(reply[1]).__name__}: {reply[1]}")))
        except (BrokenPipeError, OSError):  # the parent is gone: nothing to report to, no traceback
            os._exit(1)


if __name__ == "__main__":  # pragma: no cover
    _worker_main()
