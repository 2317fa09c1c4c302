"""Outputs of the writers: a path, written atomically, or an open file object, written directly.

A path is written to a temporary file beside the target and renamed over it
when the writing succeeded (:func:`atomic_write`), so a failure never leaves
a half-written file. A file object (anything with ``write()``) is written in
place, at its current position, and left open: the caller owns it.

Files are created with the mode a plain ``open()`` would give them
(``0o666`` less the umask; an existing target keeps its mode), not the
``0o600`` of a temporary file. A write that the system refuses (permission
denied, disk full, the target is a folder) is an
:class:`~rigkit.core.errors.InputError` naming the target.

A command with several outputs collects them in an :class:`OutputSet`:
every path is checked before any work, each output is written to a
temporary beside its target, and all are renamed into place together at the
end, or all removed on an error, Ctrl+C or SIGTERM.
"""

from __future__ import annotations

import contextlib
import io
import os
import shutil
import signal
import stat
import tempfile
import threading
from pathlib import Path

from rigkit.core.errors import InputError
from rigkit.io.text import is_file_object, source_name


@contextlib.contextmanager
def atomic_write(path, mode: str = "w", **kwargs):
    """Open a temporary file next to ``path``; on success it replaces ``path``.

    Parameters
    ----------
    path : str or path-like
        The target; its folder is created if missing.
    mode : str
        ``"w"`` (text) or ``"wb"`` (binary), as for :func:`open`.
    **kwargs
        Passed to :func:`os.fdopen` (e.g. ``encoding``).

    Yields
    ------
    file object
        The temporary file, flushed and synced to disk before the rename.

    Notes
    -----
    If the body raises, the temporary file is removed and ``path`` is left
    untouched, so a failure never leaves a half-written output.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "out.txt"
    ...     with atomic_write(p) as fh:
    ...         _ = fh.write("hello")
    ...     p.read_text(), sorted(x.name for x in pathlib.Path(d).iterdir())
    ('hello', ['out.txt'])
    """
    path = Path(path)
    if path.is_dir():
        raise InputError("is a folder, expected a file name", path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    except OSError as exc:
        raise InputError(f"cannot write ({exc.strerror or exc})", path) from None
    try:
        os.fchmod(fd, file_mode(path))
        with os.fdopen(fd, mode, **kwargs) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException as exc:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if isinstance(exc, OSError):
            raise InputError(f"cannot write ({exc.strerror or exc})", path) from None
        raise


def file_mode(path) -> int:
    """The permission bits a new file at ``path`` gets: an existing file's own, else ``0o666`` less the umask.

    Examples
    --------
    >>> old = os.umask(0o027)
    >>> oct(file_mode("/no/such/file")), os.umask(old) == 0o027
    ('0o640', True)
    """
    with contextlib.suppress(OSError):
        return stat.S_IMODE(os.stat(path).st_mode)
    return 0o666 & ~current_umask()


def current_umask() -> int:
    """The process's umask (read without changing it where ``/proc`` has it).

    Examples
    --------
    >>> old = os.umask(0o022)
    >>> current_umask() == 0o022, os.umask(old) == 0o022
    (True, True)
    """
    with contextlib.suppress(OSError, ValueError):
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    with _UMASK_LOCK:
        mask = os.umask(0o022)
        os.umask(mask)
    return mask


_UMASK_LOCK = threading.Lock()


def write_bytes_atomic(path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (:func:`atomic_write`).

    Parameters
    ----------
    path : str or path-like
    data : bytes

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as d:
    ...     write_bytes_atomic(pathlib.Path(d) / "a.bin", b"\\x00\\x01")
    ...     (pathlib.Path(d) / "a.bin").read_bytes()
    b'\\x00\\x01'
    """
    with atomic_write(path, "wb") as fh:
        fh.write(data)


def write_text_atomic(path, text: str) -> None:
    """Write ``text`` to ``path`` as UTF-8, atomically (:func:`atomic_write`).

    Parameters
    ----------
    path : str or path-like
    text : str

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as d:
    ...     write_text_atomic(pathlib.Path(d) / "a.txt", "café")
    ...     (pathlib.Path(d) / "a.txt").read_bytes()
    b'caf\\xc3\\xa9'
    """
    with atomic_write(path, "w", encoding="utf-8") as fh:
        fh.write(text)


def write_output(target, data) -> None:
    """Write a whole file's content to a path (atomically) or to an open file object.

    Parameters
    ----------
    target : str, path-like or file object
        A path is replaced atomically (:func:`atomic_write`). A file object
        is written at its current position and left open; a text file object
        (:class:`io.TextIOBase`) takes text only, any other takes bytes
        (text is UTF-8 encoded for it).
    data : str or bytes
        The content; text is written as UTF-8.

    Raises
    ------
    InputError
        Binary ``data`` for a text file object.

    Examples
    --------
    >>> import io
    >>> buf, txt = io.BytesIO(), io.StringIO()
    >>> write_output(buf, "v 0 0 0\\n"); write_output(txt, "v 0 0 0\\n")
    >>> buf.getvalue(), txt.getvalue()
    (b'v 0 0 0\\n', 'v 0 0 0\\n')
    >>> write_output(io.StringIO(), b"glTF")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: <StringIO>: this format is binary: write it to a path or a binary file object
    """
    if is_file_object(target):
        if isinstance(target, io.TextIOBase):
            if not isinstance(data, str):
                raise InputError("this format is binary: write it to a path or a binary file object",
                                 source_name(target))
            target.write(data)
        else:
            target.write(data.encode("utf-8") if isinstance(data, str) else data)
        return
    if isinstance(data, str):
        data = data.encode("utf-8")
    write_bytes_atomic(target, data)


# --------------------------------------------------------------- output sets
class Interrupted(KeyboardInterrupt):
    """SIGTERM (or SIGINT) while an :class:`OutputSet` was open; ``signum`` is the signal.

    Examples
    --------
    >>> Interrupted(15).signum
    15
    """

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = int(signum)


class OutputSet:
    """The outputs of one command: checked before any work, staged, committed or removed together.

    :meth:`add` checks each path at once (a plain name, the right suffix, not a
    folder where a file is wanted or the reverse, a parent folder that exists
    or can be created, not given twice, not one of the inputs:
    :meth:`check_inputs`). Inside ``with outputs:`` the command writes each
    output to :meth:`stage` (a temporary beside the target: a file, or a
    folder for a folder output) and calls :meth:`commit` at the end, which
    renames every staged file into place. Leaving the block without a commit
    (an error, Ctrl+C, SIGTERM) removes every staged file and leaves the
    targets as they were. SIGTERM raises :class:`Interrupted` inside the block
    (in the main thread), so it cleans up as Ctrl+C does.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as d:
    ...     outs = OutputSet()
    ...     glb = outs.add(pathlib.Path(d) / "m.glb", "-o", suffixes=(".glb",))
    ...     js = outs.add(pathlib.Path(d) / "stats.json", "--json")
    ...     with outs:
    ...         write_text_atomic(outs.stage(glb), "glTF")
    ...         write_text_atomic(outs.stage(js), "{}")
    ...         _ = outs.commit()
    ...     sorted(x.name for x in pathlib.Path(d).iterdir())
    ['m.glb', 'stats.json']
    >>> OutputSet().add("m.obj", "-o", suffixes=(".glb",))
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: -o: m.obj: the output must be a .glb file
    """

    def __init__(self):
        self._outputs: dict[Path, tuple[str, bool]] = {}  # resolved target -> (flag, is a folder)
        self._staged: dict[Path, Path] = {}  # resolved target -> its temporary
        self._given: dict[Path, Path] = {}  # resolved target -> the path as given
        self._old_handler = None

    def add(self, path, flag: str, *, suffixes=None, folder: bool = False) -> Path:
        """Check one output path now; returns it as a :class:`~pathlib.Path`.

        Parameters
        ----------
        path : str or path-like
        flag : str
            The option that named it (for errors, e.g. ``"--json"``).
        suffixes : tuple of str, optional
            Allowed file suffixes (lower case, with the dot).
        folder : bool
            The output is a folder (created if missing).
        """
        p = Path(path)
        if str(path) == "" or p.name in ("", ".", ".."):
            raise InputError(f"{path!r} is not a file name", flag)
        if suffixes and not folder and p.suffix.lower() not in suffixes:
            raise InputError(f"{p}: the output must be a {' or '.join(suffixes)} file", flag)
        if folder:
            if p.exists() and not p.is_dir():
                raise InputError(f"{p}: output exists and is not a folder", flag)
        elif p.is_dir():
            raise InputError(f"{p}: is a folder, expected a file name", flag)
        key = p.resolve()
        for other, (oflag, ofolder) in self._outputs.items():
            if other == key:
                raise InputError(f"{p}: the same file is also given as {oflag}", flag)
            if ofolder and other in key.parents or folder and key in other.parents:
                raise InputError(f"{p}: inside the output folder of {oflag if ofolder else flag}", flag)
        parent = (p if folder else p.parent).resolve()
        while not parent.exists():
            parent = parent.parent
        if not parent.is_dir():
            raise InputError(f"{p}: {parent} is not a folder", flag)
        if not os.access(parent, os.W_OK | os.X_OK):
            raise InputError(f"{p}: cannot write in {parent} (permission denied)", flag)
        self._outputs[key] = (flag, folder)
        self._given[key] = p
        return p

    def check_inputs(self, *inputs) -> None:
        """Refuse an output that is one of the ``inputs`` (paths; None is skipped)."""
        for src in inputs:
            if src is None:
                continue
            key = Path(src).resolve()
            if key in self._outputs:
                raise InputError(f"{src}: is an input, and would be overwritten", self._outputs[key][0])

    def stage(self, path) -> Path:
        """The temporary that stands for ``path`` (one of :meth:`add`'s) until :meth:`commit`.

        A file's temporary is beside it and ends with its suffix (``.m.1a2b3c.part.glb``),
        so writers that pick the format by suffix write the right one.
        """
        key = Path(path).resolve()
        if key not in self._outputs:
            raise KeyError(f"{path} is not an output of this set")
        if key not in self._staged:
            flag, folder = self._outputs[key]
            try:
                key.parent.mkdir(parents=True, exist_ok=True)
                if folder:
                    tmp = Path(tempfile.mkdtemp(prefix=f".{key.name}.", suffix=".part", dir=key.parent))
                else:  # ".m.1a2b3c.part.glb": the target's suffix kept last, for writers that go by it
                    fd, name = tempfile.mkstemp(prefix=f".{key.stem}.", suffix=f".part{key.suffix}", dir=key.parent)
                    os.close(fd)
                    os.unlink(name)
                    tmp = Path(name)
            except OSError as exc:
                raise InputError(f"cannot write ({exc.strerror or exc})", self._given[key]) from None
            self._staged[key] = tmp
        return self._staged[key]

    def final(self, staged) -> Path:
        """The target that a staged path (or a file inside a staged folder) will become."""
        staged = Path(staged)
        for key, tmp in self._staged.items():
            if staged == tmp:
                return self._given[key]
            if tmp in staged.parents:
                return self._given[key] / staged.relative_to(tmp)
        return staged

    def commit(self) -> list[Path]:
        """Rename every staged output into place; returns the targets written (files, in order)."""
        written = []
        try:
            for key, tmp in self._staged.items():
                flag, folder = self._outputs[key]
                if not tmp.exists():
                    continue
                if folder:
                    key.mkdir(parents=True, exist_ok=True)
                    for f in sorted(tmp.rglob("*")):
                        if f.is_file():
                            dst = key / f.relative_to(tmp)
                            dst.parent.mkdir(parents=True, exist_ok=True)
                            os.replace(f, dst)
                            written.append(self._given[key] / f.relative_to(tmp))
                    shutil.rmtree(tmp, ignore_errors=True)
                else:
                    os.replace(tmp, key)
                    written.append(self._given[key])
        except OSError as exc:
            raise InputError(f"cannot write ({exc.strerror or exc})", self._given.get(key, key)) from None
        return written

    def cleanup(self) -> None:
        """Remove every staged temporary (the targets are untouched)."""
        for tmp in self._staged.values():
            if tmp.is_dir():
                shutil.rmtree(tmp, ignore_errors=True)
            else:
                with contextlib.suppress(FileNotFoundError):
                    tmp.unlink()
        self._staged.clear()

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            def on_term(signum, _frame):
                raise Interrupted(signum)

            self._old_handler = signal.signal(signal.SIGTERM, on_term)
        return self

    def __exit__(self, _exc_type, exc, _tb):
        final = self.final(exc.source) if isinstance(exc, InputError) and exc.source is not None else None
        try:
            self.cleanup()
        finally:
            if self._old_handler is not None:
                signal.signal(signal.SIGTERM, self._old_handler)
                self._old_handler = None
        if final is not None and str(final) != exc.source:  # name the output, not its temporary
            raise InputError(exc.reason, final) from None
        return False
