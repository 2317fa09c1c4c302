"""Directional's text formats: raw fields (``.rawfield``) and singularities (``.sings``).

Raw field (Directional's ``read_raw_field``/``write_raw_field``): a header
line ``N F``, then one line per face with its ``N`` 3D vectors
``x1 y1 z1 x2 y2 z2 ...`` (``3N`` numbers), in face order::

    4 2
    1 0 0 0 1 0 -1 0 0 0 -1 0
    0 1 0 -1 0 0 0 -1 0 1 0 0

Singularities (``read_singularities``/``write_singularities``): a header line
``N count``, then one line ``vertex index`` per singular vertex, the index an
integer in units of ``1/N`` (``1`` is a +1/4 singularity of a cross field)::

    4 2
    17 1
    230 -1

Readers take a path, bytes or a file object (:mod:`rigkit.io.text`); writers
a path (written atomically) or a file object (:func:`rigkit.io.atomic.write_output`).
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError
from rigkit.io.atomic import write_output
from rigkit.io.text import read_text, source_name


def read_rawfield(src) -> np.ndarray:
    """Read a Directional raw field.

    Parameters
    ----------
    src : str, path-like, bytes or file object
        The ``.rawfield`` file, its content, or an open file.

    Returns
    -------
    raw : (F, N, 3) float64 array
        The ``N`` vectors of every face.

    Raises
    ------
    InputError
        A missing or empty file, a header that is not ``N F``, a value that
        is not a number, or a number count other than ``3 N F``; the message
        names the file (or ``<bytes>``).

    Examples
    --------
    >>> raw = read_rawfield(b"2 1\\n1 0 0 0 1 0\\n")
    >>> raw.shape, raw[0, 1].tolist()
    ((1, 2, 3), [0.0, 1.0, 0.0])
    >>> read_rawfield(b"4 2\\n1 0 0\\n")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: <bytes>: raw field has 3 numbers, expected 24 (N=4, F=2)
    """
    name = source_name(src)
    lines = read_text(src).split("\n", 1)
    head = lines[0].split()
    try:
        N, m = (int(x) for x in head[:2])
    except ValueError:
        raise InputError(f"bad raw-field header {lines[0][:60]!r}, expected 'N F'", name) from None
    if N < 1 or m < 0:
        raise InputError(f"bad raw-field header {lines[0][:60]!r}, expected 'N F' with N >= 1", name)
    try:
        vals = np.array(lines[1].split() if len(lines) > 1 else [], dtype=np.float64)
    except ValueError:
        raise InputError("raw field contains a value that is not a number", name) from None
    if vals.size != 3 * N * m:
        raise InputError(f"raw field has {vals.size} numbers, expected {3 * N * m} (N={N}, F={m})", name)
    return vals.reshape(m, N, 3)


def write_rawfield(target, raw) -> None:
    """Write a raw field in Directional's format.

    Parameters
    ----------
    target : str, path-like or file object
        Output path (replaced atomically) or an open file object.
    raw : (F, N, 3) or (F, 3N) float array
        The ``N`` vectors of every face; written with 12 significant digits.

    Raises
    ------
    InputError
        ``raw`` not of one of the two shapes (named ``raw``).

    Examples
    --------
    >>> import io
    >>> buf = io.StringIO()
    >>> write_rawfield(buf, [[[1.0, 0, 0], [0, 0.5, 0]]])
    >>> print(buf.getvalue(), end="")
    2 1
    1 0 0 0 0.5 0
    >>> read_rawfield(buf.getvalue().encode()).tolist()
    [[[1.0, 0.0, 0.0], [0.0, 0.5, 0.0]]]
    """
    raw = np.asarray(raw, dtype=np.float64)
    if raw.ndim == 3:
        if raw.shape[2] != 3:
            raise InputError(f"raw field needs shape (F, N, 3), got {raw.shape}", "raw")
        raw = raw.reshape(raw.shape[0], -1)
    if raw.ndim != 2:
        raise InputError(f"raw field needs shape (F, N, 3) or (F, 3N), got {raw.shape}", "raw")
    N = raw.shape[1] // 3
    if 3 * N != raw.shape[1] or N == 0:
        raise InputError(f"raw field needs 3N columns, got {raw.shape[1]}", "raw")
    body = "\n".join(" ".join(f"{x:.12g}" for x in row) for row in raw.tolist())
    write_output(target, f"{N} {raw.shape[0]}\n{body}\n")


def read_singularities(src) -> tuple[int, np.ndarray, np.ndarray]:
    """Read a Directional singularities file.

    Parameters
    ----------
    src : str, path-like, bytes or file object
        The ``.sings`` file, its content, or an open file.

    Returns
    -------
    N : int
        Number of directions of the field.
    vertices : (k,) int64 array
        The singular vertices.
    indices : (k,) int64 array
        Their indices in units of ``1/N``.

    Raises
    ------
    InputError
        A missing or empty file, a header that is not ``N count``, entries
        that are not integers, or a count other than the header's.

    Examples
    --------
    >>> N, v, i = read_singularities(b"4 2\\n17 1\\n230 -1\\n")
    >>> N, v.tolist(), i.tolist()
    (4, [17, 230], [1, -1])
    >>> read_singularities(b"4 3\\n17 1\\n")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: <bytes>: singularities file lists 1 entries, header says 3
    """
    name = source_name(src)
    tok = read_text(src).split()
    try:
        N, k = int(tok[0]), int(tok[1])
        vals = np.array(tok[2:], dtype=np.int64)
    except (ValueError, IndexError):
        raise InputError("bad singularities file, expected 'N count' then 'vertex index' lines", name) from None
    if vals.size != 2 * k:
        raise InputError(f"singularities file lists {vals.size // 2} entries, header says {k}", name)
    vals = vals.reshape(k, 2)
    return N, vals[:, 0], vals[:, 1]


def write_singularities(target, N: int, vertices, indices) -> None:
    """Write singular vertices and their indices in Directional's format.

    Parameters
    ----------
    target : str, path-like or file object
        Output path (replaced atomically) or an open file object.
    N : int
        Number of directions of the field.
    vertices : (k,) int array
        The singular vertices.
    indices : (k,) int array
        Their indices in units of ``1/N``.

    Raises
    ------
    InputError
        ``vertices`` and ``indices`` of different lengths.

    Examples
    --------
    >>> import io
    >>> buf = io.BytesIO()
    >>> write_singularities(buf, 4, [17, 230], [1, -1])
    >>> buf.getvalue()
    b'4 2\\n17 1\\n230 -1\\n'
    """
    vertices = np.asarray(vertices).reshape(-1)
    indices = np.asarray(indices).reshape(-1)
    if len(vertices) != len(indices):
        raise InputError(f"{len(vertices)} vertices but {len(indices)} indices", "indices")
    rows = "".join(f"{int(v)} {int(i)}\n" for v, i in zip(vertices.tolist(), indices.tolist()))
    write_output(target, f"{int(N)} {len(vertices)}\n{rows}")
