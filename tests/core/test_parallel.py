"""Worker processes: results in order, errors re-raised, dead workers reported, one thread each."""

from __future__ import annotations

import os

import numpy as np
import pytest

from rigkit.core.parallel import BLAS_ENV, WorkerError, WorkerPool, process_map, worker_blas


def _scaled_norm(shared, k):
    return float(np.linalg.norm(shared * k)), os.getpid()


def _fails_on_three(shared, k):
    if k == 3:
        raise ValueError(f"item {k} is bad")
    return k


def _dies(shared, k):
    os._exit(3)


def _threads(shared, k):
    return os.environ.get("OMP_NUM_THREADS"), os.environ.get("OPENBLAS_NUM_THREADS")


def test_results_come_back_in_order_from_several_processes():
    shared = np.arange(1000.0)
    out = process_map(_scaled_norm, shared, range(8), workers=2)
    assert [v for v, _ in out] == [float(np.linalg.norm(shared * k)) for k in range(8)]
    pids = {p for _, p in out}
    assert os.getpid() not in pids and len(pids) == 2


def test_one_worker_runs_in_this_process():
    out = process_map(_scaled_norm, np.ones(3), [1, 2], workers=1)
    assert {p for _, p in out} == {os.getpid()}


def test_an_exception_in_a_worker_is_raised_here():
    with pytest.raises(ValueError, match="item 3 is bad"):
        process_map(_fails_on_three, None, range(6), workers=2)


def test_a_dead_worker_is_reported():
    with pytest.raises(WorkerError, match="died"):
        process_map(_dies, None, range(4), workers=2)


def test_workers_run_one_blas_thread_each():
    assert process_map(_threads, None, range(2), workers=2) == [("1", "1")] * 2


def _dgemm_library(shared, k):
    """The library whose ``dgemm_`` is first in the global scope (what CHOLMOD binds to), or "" if none is global.

    Without a preload, the BLAS that importing CHOLMOD loads is local to it (Python loads
    extensions with ``RTLD_LOCAL``), so no ``dgemm_`` is global.
    """
    import ctypes

    import sksparse.cholmod  # noqa: F401 - loads libcholmod and the BLAS it links

    class DlInfo(ctypes.Structure):
        _fields_ = [("fname", ctypes.c_char_p), ("fbase", ctypes.c_void_p), ("sname", ctypes.c_char_p), ("saddr", ctypes.c_void_p)]

    libc = ctypes.CDLL(None)
    try:
        fn = libc.dgemm_
    except AttributeError:
        return ""
    info = DlInfo()
    assert libc.dladdr(ctypes.cast(fn, ctypes.c_void_p), ctypes.byref(info))
    return os.path.basename(info.fname.decode())


def test_workers_factorise_with_mkl_where_it_is_installed(monkeypatch):
    pytest.importorskip("sksparse.cholmod")
    if not worker_blas():
        pytest.skip("MKL (rigkit[mkl]) is not installed here")
    assert all(name.startswith("libmkl_rt") for name in process_map(_dgemm_library, None, range(2), workers=2))
    assert _dgemm_library(None, 0) == ""  # this process keeps the system BLAS, local to CHOLMOD
    monkeypatch.setenv(BLAS_ENV, "system")
    assert process_map(_dgemm_library, None, range(2), workers=2) == ["", ""]


def test_a_pool_serves_several_maps_with_their_own_shared_data():
    with WorkerPool(2) as pool:
        first = pool.map(_scaled_norm, np.ones(4), range(3))
        second = pool.map(_scaled_norm, np.arange(4.0), range(3))
    assert [v for v, _ in first] == [2.0 * k for k in range(3)]
    assert [v for v, _ in second] == [float(np.linalg.norm(np.arange(4.0) * k)) for k in range(3)]
    assert os.getpid() not in {p for _, p in first + second}


def test_progress_hears_every_finished_item():
    heard = []
    process_map(_scaled_norm, np.ones(3), range(5), workers=2, on_done=lambda k, n: heard.append((k, n)))
    assert heard == [(k, 5) for k in range(1, 6)]


def test_without_a_usable_interpreter_the_work_is_done_here(monkeypatch):
    monkeypatch.setattr("sys.executable", "/nonexistent/python")
    out = process_map(_scaled_norm, np.ones(2), [1, 2], workers=2)
    assert {p for _, p in out} == {os.getpid()}


def sleep_then_return(shared, k):
    """Run by the script in the Ctrl-C test (in its worker processes)."""
    import time

    time.sleep(shared)
    return k


def _start_sleepers(tmp_path, catch_interrupt: bool):
    """A Python process mapping 60 s sleeps over two workers; returned once it has printed 'started'."""
    import subprocess
    import sys
    from pathlib import Path

    call = "process_map(sleep_then_return, 60, range(4), workers=2)\n"
    if catch_interrupt:
        call = "try:\n    " + call + "except KeyboardInterrupt:\n    print('interrupted', flush=True)\n"
    script = tmp_path / "run.py"
    script.write_text(
        "import sys\n"
        f"sys.path.insert(0, {str(Path(__file__).parent)!r})\n"
        f"from test_parallel import {sleep_then_return.__name__}\n"
        "from rigkit.core.parallel import process_map\n"
        "print('started', flush=True)\n" + call
    )
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "started"
    return p


def test_ctrl_c_stops_the_workers_at_once(tmp_path):
    import signal
    import time

    p = _start_sleepers(tmp_path, catch_interrupt=True)
    time.sleep(1.5)  # workers are up and sleeping
    t = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    assert time.perf_counter() - t < 10
    assert "interrupted" in out
    assert "Traceback" not in err  # the workers ignore Ctrl-C and are killed quietly


def _chatty(shared, k):
    import ctypes

    print("python print", k)
    libc = ctypes.CDLL(None)
    libc.puts(b"C-level puts")
    libc.fflush(None)  # now, not at exit
    return k * 2


def test_prints_in_a_worker_do_not_corrupt_the_results():
    assert process_map(_chatty, None, range(4), workers=2) == [0, 2, 4, 6]


def _children(pid):
    """Process ids whose parent is ``pid`` (from /proc)."""
    from pathlib import Path

    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie is dead too
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="reads /proc to find the workers")
@pytest.mark.parametrize("signame", ["SIGTERM", "SIGKILL"])
def test_killing_the_parent_ends_its_workers_at_once(tmp_path, signame):
    """Before: the workers finished their item (here 60 s of sleep; tens of seconds of BBW) and then
    printed a BrokenPipe traceback. Now they die with the parent, quietly."""
    import signal
    import time

    p = _start_sleepers(tmp_path, catch_interrupt=False)
    deadline = time.monotonic() + 20
    while len(_children(p.pid)) < 2 and time.monotonic() < deadline:
        time.sleep(0.1)
    workers = _children(p.pid)
    assert len(workers) == 2
    time.sleep(1.0)  # the workers have their items and sleep
    p.send_signal(getattr(signal, signame))
    t = time.perf_counter()
    _, err = p.communicate(timeout=30)  # returns once every holder of the stderr pipe (the workers) is gone
    assert time.perf_counter() - t < 5
    deadline = time.monotonic() + 5
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(w) for w in workers)
    assert "Traceback" not in err
