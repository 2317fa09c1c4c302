"""libigl DMAT matrices, ASCII and binary.

ASCII: first line ``cols rows``, then the values column-major, whitespace
separated. Binary: first line ``0 0``, second line ``cols rows``, then
``rows*cols`` little-endian float64, column-major.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError
from rigkit.io._text import check_exists
from rigkit.io.atomic import atomic_write


def read_dmat(path) -> np.ndarray:
    """Read a DMAT file (ASCII or binary) as a (rows, cols) float64 array."""
    p = check_exists(path)
    data = p.read_bytes()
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


def write_dmat(path, A, binary: bool = False) -> None:
    """Write ``A`` (rows, cols) as DMAT, atomically."""
    A = np.asarray(A, dtype=np.float64)
    if A.ndim == 1:
        A = A[:, None]
    rows, cols = A.shape
    if binary:
        with atomic_write(path, "wb") as fh:
            fh.write(f"0 0\n{cols} {rows}\n".encode())
            fh.write(np.ascontiguousarray(A.T).astype("<f8").tobytes())
    else:
        with atomic_write(path, "w") as fh:
            fh.write(f"{cols} {rows}\n")
            np.savetxt(fh, A.T.reshape(-1, 1), fmt="%.17g")
