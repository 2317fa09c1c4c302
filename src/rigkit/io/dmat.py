"""libigl DMAT matrices, ASCII and binary.

ASCII: first line ``cols rows``, then the values column-major, whitespace
separated. Binary: first line ``0 0``, second line ``cols rows``, then
``rows*cols`` little-endian float64, column-major.
"""

from __future__ import annotations

import io

import numpy as np

from rigkit.core.errors import InputError
from rigkit.io.atomic import write_output
from rigkit.io.text import read_bytes, source_name


def read_dmat(src) -> np.ndarray:
    """Read a DMAT matrix (ASCII or binary) as a (rows, cols) float64 array.

    Parameters
    ----------
    src : str, path-like, bytes or file object
        The DMAT file, its content, or an open file (text or binary; a
        binary DMAT needs bytes or a binary file).

    Returns
    -------
    A : (rows, cols) float64 array

    Raises
    ------
    InputError
        A missing or empty file, a bad header, too few or too many values,
        a value that is not a number, NaN or infinite values; the message
        names the file (or ``<bytes>``).

    Examples
    --------
    >>> read_dmat(b"2 3\\n1 2 3 4 5 6\\n")  # cols rows, then column-major
    array([[1., 4.],
           [2., 5.],
           [3., 6.]])
    >>> read_dmat(b"2 3\\n1 2 3\\n")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: <bytes>: truncated DMAT: 3 values, expected 6
    """
    p = source_name(src)
    data = read_bytes(src)
    nl = data.find(b"\n")
    if nl < 0:
        raise InputError("truncated DMAT: no header line", p)
    try:
        cols, rows = (int(x) for x in data[:nl].split())
    except ValueError:
        raise InputError(f"bad DMAT header {data[:nl][:60]!r}, expected 'cols rows'", p) from None
    if cols < 0 or rows < 0 or cols * rows > 2**31:
        raise InputError(f"absurd DMAT size {rows}x{cols}", p)
    if cols == 0 and rows == 0:  # binary
        nl2 = data.find(b"\n", nl + 1)
        if nl2 < 0:
            raise InputError("truncated binary DMAT: no size line", p)
        try:
            cols, rows = (int(x) for x in data[nl + 1 : nl2].split())
        except ValueError:
            raise InputError("bad binary DMAT size line", p) from None
        if cols < 0 or rows < 0 or cols * rows > 2**31:
            raise InputError(f"absurd DMAT size {rows}x{cols}", p)
        body = data[nl2 + 1 :]
        need = 8 * rows * cols
        if len(body) < need:
            raise InputError(f"truncated binary DMAT: {len(body)} bytes of data, expected {need}", p)
        if len(body) > need:
            raise InputError(f"binary DMAT has {len(body)} bytes of data, expected {need} for {rows}x{cols}", p)
        A = np.frombuffer(body[:need], dtype="<f8").reshape(cols, rows).T.copy()
    else:
        try:
            vals = np.array(data[nl + 1 :].split(), dtype=np.float64)
        except ValueError:
            raise InputError("DMAT contains a value that is not a number", p) from None
        if vals.size < rows * cols:
            raise InputError(f"truncated DMAT: {vals.size} values, expected {rows * cols}", p)
        if vals.size > rows * cols:
            raise InputError(f"DMAT has {vals.size} values, expected {rows * cols}", p)
        A = vals.reshape(cols, rows).T.copy()
    if not np.isfinite(A).all():
        raise InputError("DMAT contains NaN or infinite values", p)
    return A


def _dmat_data(A, binary: bool) -> bytes:
    """The DMAT file of ``A`` as bytes (ASCII: 17 significant digits, so values read back exactly)."""
    A = np.asarray(A, dtype=np.float64)
    if A.ndim == 1:
        A = A[:, None]
    rows, cols = A.shape
    if binary:
        return f"0 0\n{cols} {rows}\n".encode() + np.ascontiguousarray(A.T).astype("<f8").tobytes()
    buf = io.StringIO()
    buf.write(f"{cols} {rows}\n")
    np.savetxt(buf, A.T.reshape(-1, 1), fmt="%.17g")
    return buf.getvalue().encode("ascii")


def write_dmat(target, A, binary: bool = False) -> None:
    """Write ``A`` (rows, cols) as a DMAT file: to a path atomically, or to an open file object.

    Parameters
    ----------
    target : str, path-like or file object
        Output path (replaced atomically) or a file object (written in place;
        a binary DMAT needs a binary one).
    A : (rows, cols) or (rows,) array
    binary : bool
        Write binary DMAT (``0 0`` line, then little-endian float64) instead
        of ASCII (values with 17 significant digits, so they read back exactly).

    Examples
    --------
    >>> import io
    >>> buf = io.BytesIO()
    >>> write_dmat(buf, [[0.1, 0.9], [0.25, 0.75]])
    >>> read_dmat(buf.getvalue())
    array([[0.1 , 0.9 ],
           [0.25, 0.75]])
    """
    data = _dmat_data(A, binary)
    write_output(target, data if binary else data.decode("ascii"))
