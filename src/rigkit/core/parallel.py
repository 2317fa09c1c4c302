"""Run independent CPU-bound tasks in worker processes.

Why not threads: scikit-sparse holds the GIL while CHOLMOD factorises, so
threads do not overlap factorisations. Why not ``multiprocessing``: forking
after CHOLMOD has run hangs the child (libgomp's thread pool does not survive
``fork``), and its spawn and forkserver modes re-import the caller's
``__main__``, which breaks scripts without a ``__main__`` guard.

So :func:`process_map` starts fresh interpreters (``python -m
rigkit.core.parallel``) with one BLAS/OpenMP thread each, sends them the
shared data once and then one item at a time (whichever worker is free takes
the next), and collects the results in order. Functions travel by reference
(pickle), so they must be module-level.
"""

from __future__ import annotations

import os
import pickle
import queue
import subprocess
import sys
import threading

#: Environment for workers: one thread each, so that workers do not oversubscribe the cores.
_SINGLE_THREAD = {k: "1" for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}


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
    workers = min(available_cpus() if workers is None else int(workers), len(items))
    done = [0]
    lock = threading.Lock()

    def finished():
        with lock:
            done[0] += 1
            if on_done is not None:
                on_done(done[0], len(items))

    if workers <= 1:
        out = []
        for it in items:
            out.append(fn(shared, it))
            finished()
        return out
    env = {**os.environ, **_SINGLE_THREAD}
    # The worker must find rigkit (and fn's module) the way this process does.
    src = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env["PYTHONPATH"] = os.pathsep.join([src] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    procs = []
    try:
        for _ in range(workers):
            procs.append(subprocess.Popen([sys.executable, "-m", "rigkit.core.parallel"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env))
    except (OSError, ValueError):  # no usable interpreter (e.g. embedded Python): work here
        for p in procs:
            p.kill()
            p.wait()
        return process_map(fn, shared, items, 1, on_done)
    payload = pickle.dumps((fn, shared), protocol=pickle.HIGHEST_PROTOCOL)  # once for all workers
    todo: queue.Queue = queue.Queue()
    for k in range(len(items)):
        todo.put(k)
    results: list = [None] * len(items)
    errors: list = []

    def feed(p):
        try:
            _send(p.stdin, sys.path)
            _send(p.stdin, None, payload)
            while not errors:
                try:
                    k = todo.get_nowait()
                except queue.Empty:
                    break
                _send(p.stdin, items[k])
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
        for p in procs:
            if not finished_normally:  # e.g. Ctrl-C here: stop the workers now
                p.kill()
            try:
                p.stdin.close()
            except OSError:
                pass
        for p in procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
    if errors:
        raise errors[0]
    return results


def _worker_main() -> None:  # pragma: no cover - runs in the worker processes
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    # Results go to a private copy of the pipe; file descriptor 1 and
    # sys.stdout then point at stderr, so stray prints (Python's or a C
    # library's) cannot corrupt the results.
    inp = sys.stdin.buffer
    sys.stdout.flush()
    out = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    try:
        sys.path[:] = _recv(inp)  # before unpickling fn, whose module may live anywhere
        fn, shared = _recv(inp)
    except EOFError:
        return
    while True:
        try:
            item = _recv(inp)
        except EOFError:
            return
        try:
            reply = (True, fn(shared, item))
        except Exception as exc:  # noqa: BLE001 - sent back and re-raised by the parent
            reply = (False, exc)
        try:
            _send(out, reply)
        except (pickle.PicklingError, TypeError, AttributeError):
            _send(out, (False, RuntimeError(f"{type(reply[1]).__name__}: {reply[1]}")))


if __name__ == "__main__":  # pragma: no cover
    _worker_main()
