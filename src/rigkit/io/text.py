"""Inputs of the readers: a path, bytes, or a file object, read with clear errors.

Every reader in :mod:`rigkit.io` takes its input through :func:`read_bytes`
or :func:`read_text` and names it in error messages with
:func:`source_name`, so the three kinds of input behave the same:

* a path (``str`` or :class:`os.PathLike`): checked to exist, to be a file,
  to be non-empty and at most :data:`MAX_FILE_BYTES` long, then read;
* bytes (``bytes``, ``bytearray``, ``memoryview``): used as the file's
  content, named ``"<bytes>"``;
* a file object (anything with ``read()``, text or binary): read from its
  current position to the end, named by its ``name`` attribute when it has
  one (``open()`` sets it), else ``"<BytesIO>"``, ``"<StringIO>"`` ...
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from rigkit.core.errors import InputError

#: Refuse files larger than this (bytes) before reading them.
MAX_FILE_BYTES = 2 * 1024**3

#: Refuse coordinates of larger magnitude: areas and normals of such a mesh overflow float64 (1e154 squared)
#: long before this, and no real unit (millimetres across a city) needs more
MAX_COORD = 1e12

_BYTES = (bytes, bytearray, memoryview)


def is_file_object(x) -> bool:
    """Whether ``x`` is an open file-like object (has ``read`` or ``write``) rather than a path or bytes.

    Parameters
    ----------
    x : object

    Returns
    -------
    bool

    Examples
    --------
    >>> import io
    >>> is_file_object(io.BytesIO()), is_file_object("mesh.obj"), is_file_object(b"v 0 0 0")
    (True, False, False)
    """
    return not isinstance(x, (str, os.PathLike, *_BYTES)) and (hasattr(x, "read") or hasattr(x, "write"))


def source_name(src):
    """What error messages call an input: the path as given, ``"<bytes>"``, or the file object's name.

    Parameters
    ----------
    src : str, path-like, bytes or file object

    Returns
    -------
    str or path-like
        ``src`` itself for a path; ``"<bytes>"`` for bytes; a file object's
        ``name`` attribute when it is a string or path, else
        ``"<TypeName>"``.

    Examples
    --------
    >>> import io
    >>> source_name("rig.tgf"), source_name(b"1 0 0 0"), source_name(io.StringIO())
    ('rig.tgf', '<bytes>', '<StringIO>')
    >>> f = io.BytesIO(); f.name = "upload.glb"
    >>> source_name(f)
    'upload.glb'
    """
    if isinstance(src, (str, os.PathLike)):
        return src
    if isinstance(src, _BYTES):
        return "<bytes>"
    name = getattr(src, "name", None)
    if isinstance(name, (str, os.PathLike)):
        return name
    return f"<{type(src).__name__}>"


def source_suffix(src) -> str:
    """The lower-case file name suffix of an input (``".obj"``), or ``""`` when it has no name.

    Parameters
    ----------
    src : str, path-like, bytes or file object

    Returns
    -------
    str

    Examples
    --------
    >>> import io
    >>> f = io.BytesIO(b"ply"); f.name = "scan.ply"
    >>> source_suffix("Arm.OBJ"), source_suffix(b"OFF"), source_suffix(f), source_suffix(io.BytesIO())
    ('.obj', '', '.ply', '')
    """
    name = source_name(src)
    if isinstance(src, _BYTES) or (isinstance(name, str) and name.startswith("<")):
        return ""
    return Path(name).suffix.lower()


def check_exists(path) -> Path:
    """``path`` as a :class:`~pathlib.Path`, or :class:`InputError` if it is missing, a folder or empty.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    Path

    Raises
    ------
    InputError
        The file does not exist, is a directory, or is empty.

    Examples
    --------
    >>> check_exists(__file__).name
    'text.py'
    >>> check_exists("no/such/file.obj")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: no/such/file.obj: file does not exist
    """
    p = Path(path)
    if not p.exists():
        raise InputError("file does not exist", p)
    if p.is_dir():
        raise InputError("is a directory, expected a file", p)
    if p.stat().st_size == 0:
        raise InputError("file is empty", p)
    return p


def _read_object(src, name):
    """What a file object's ``read()`` gives (str or bytes), checked to be non-empty and not too large."""
    try:
        data = src.read()
    except (OSError, ValueError) as exc:
        raise InputError(f"cannot read the file object ({exc})", name) from None
    if not isinstance(data, (str, *_BYTES)):
        raise InputError(f"reading the file object gave {type(data).__name__}, not bytes or text", name)
    if not data:
        raise InputError("file is empty", name)
    if len(data) > MAX_FILE_BYTES:
        raise InputError(f"input is {len(data) / 1e9:.1f} GB, larger than the {MAX_FILE_BYTES / 1e9:.0f} GB limit", name)
    return data if isinstance(data, str) else bytes(data)


def read_bytes(src) -> bytes:
    """The content of a path, bytes or file object as bytes (text file objects are UTF-8 encoded).

    Parameters
    ----------
    src : str, path-like, bytes or file object

    Returns
    -------
    bytes

    Raises
    ------
    InputError
        A missing, empty or too large file (over :data:`MAX_FILE_BYTES`),
        empty bytes, or a file object that cannot be read; the message names
        the input (:func:`source_name`).

    Examples
    --------
    >>> import io
    >>> read_bytes(b"glTF"), read_bytes(io.BytesIO(b"glTF")), read_bytes(io.StringIO("glTF"))
    (b'glTF', b'glTF', b'glTF')
    >>> read_bytes(b"")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: <bytes>: file is empty
    """
    name = source_name(src)
    if is_file_object(src):
        data = _read_object(src, name)
        return data.encode("utf-8") if isinstance(data, str) else data
    if isinstance(src, _BYTES):
        if not len(src):
            raise InputError("file is empty", name)
        return bytes(src)
    p = check_exists(src)
    size = p.stat().st_size
    if size > MAX_FILE_BYTES:
        raise InputError(f"file is {size / 1e9:.1f} GB, larger than the {MAX_FILE_BYTES / 1e9:.0f} GB limit", p)
    try:
        return p.read_bytes()
    except OSError as exc:  # permission denied, an I/O error
        raise InputError(f"cannot read the file ({exc.strerror or exc})", p) from None


def read_text(src) -> str:
    """The content of a path, bytes or file object as text (UTF-8, else Latin-1; newlines as ``\\n``).

    Parameters
    ----------
    src : str, path-like, bytes or file object

    Returns
    -------
    str
        Decoded as UTF-8, or as Latin-1 when the data is not valid UTF-8;
        a leading UTF-8 byte order mark is dropped; ``\\r\\n`` and ``\\r``
        line ends become ``\\n`` (as Python's text files read them).

    Raises
    ------
    InputError
        As :func:`read_bytes`.

    Examples
    --------
    >>> import io
    >>> read_text(b"caf\\xc3\\xa9"), read_text(b"caf\\xe9"), read_text(io.StringIO("v 0 0 0"))
    ('café', 'café', 'v 0 0 0')
    >>> read_text(b"# a\\r\\nv 0 0 0\\r\\n")
    '# a\\nv 0 0 0\\n'
    >>> read_text(b"\\xef\\xbb\\xbfv 0 0 0")
    'v 0 0 0'
    """
    data = _read_object(src, source_name(src)) if is_file_object(src) else read_bytes(src)
    if isinstance(data, bytes):
        try:
            data = data.decode("utf-8", errors="strict")
        except UnicodeDecodeError:
            data = data.decode("latin-1")
    if data.startswith("\ufeff"):
        data = data[1:]
    if "\r" in data:
        data = data.replace("\r\n", "\n").replace("\r", "\n")
    return data


def check_coordinates(X, source, what: str = "vertex"):
    """``X`` if every finite coordinate is of magnitude at most :data:`MAX_COORD`, else :class:`InputError`.

    Non-finite values are left to the caller's own check (which names them).

    Parameters
    ----------
    X : (n, k) float array
    source : str or path-like
        The file, for the message.
    what : str
        What a row is ("vertex", "joint").

    Examples
    --------
    >>> import numpy as np
    >>> check_coordinates(np.array([[0.0, 1.0, 2.0]]), "a.obj").shape
    (1, 3)
    >>> check_coordinates(np.array([[0.0, 0.0, 0.0], [1e300, 0.0, 0.0]]), "a.obj")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: a.obj: vertex 1 has a coordinate of magnitude 1e+300, beyond the limit of 1e+12: rescale the file
    """
    A = np.abs(np.where(np.isfinite(X), X, 0.0))
    if A.size and A.max() > MAX_COORD:
        k = int(np.argmax(A.max(axis=1)))
        raise InputError(f"{what} {k} has a coordinate of magnitude {A[k].max():.3g}, beyond the limit of "
                         f"{MAX_COORD:.0e}: rescale the file", source)
    return X
