"""Outputs of the writers: a path, written atomically, or an open file object, written directly.

A path is written to a temporary file beside the target and renamed over it
when the writing succeeded (:func:`atomic_write`), so a failure never leaves
a half-written file. A file object (anything with ``write()``) is written in
place, at its current position, and left open: the caller owns it.
"""

from __future__ import annotations

import contextlib
import io
import os
import tempfile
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
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    try:
        with os.fdopen(fd, mode, **kwargs) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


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
