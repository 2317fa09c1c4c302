"""Directional's text formats: raw fields (``.rawfield``) and singularities (``.sings``).

Raw field: first line ``N F``, then one line per face with the ``N`` 3D
vectors ``x y z x y z ...`` (3N numbers). Singularities: first line
``N count``, then ``vertex index`` per line, the index in units of ``1/N``.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError
from rigkit.io._text import read_text
from rigkit.io.atomic import atomic_write


def rawfield_text(raw: np.ndarray) -> str:
    """Text of a raw field ``raw`` (m, N, 3) or (m, 3N)."""
    raw = np.asarray(raw, dtype=np.float64)
    if raw.ndim == 3:
        raw = raw.reshape(raw.shape[0], -1)
    N = raw.shape[1] // 3
    if 3 * N != raw.shape[1] or N == 0:
        raise ValueError(f"raw field needs 3N columns, got {raw.shape[1]}")
    body = "\n".join(" ".join(f"{x:.12g}" for x in row) for row in raw.tolist())
    return f"{N} {raw.shape[0]}\n{body}\n"


def write_rawfield(path, raw: np.ndarray) -> None:
    """Write a raw field (m, N, 3) atomically."""
    text = rawfield_text(raw)
    with atomic_write(path, "w") as fh:
        fh.write(text)


def read_rawfield(path) -> np.ndarray:
    """Read a raw field as (m, N, 3)."""
    text = read_text(path)
    lines = text.split("\n", 1)
    try:
        N, m = (int(x) for x in lines[0].split()[:2])
    except ValueError:
        raise InputError(f"bad raw-field header {lines[0][:60]!r}, expected 'N F'", path) from None
    try:
        vals = np.array(lines[1].split() if len(lines) > 1 else [], dtype=np.float64)
    except ValueError:
        raise InputError("raw field contains a value that is not a number", path) from None
    if vals.size != 3 * N * m:
        raise InputError(f"raw field has {vals.size} numbers, expected {3 * N * m} (N={N}, F={m})", path)
    return vals.reshape(m, N, 3)


def sings_text(N: int, vertices: np.ndarray, indices: np.ndarray) -> str:
    rows = "".join(f"{int(v)} {int(i)}\n" for v, i in zip(np.asarray(vertices).tolist(), np.asarray(indices).tolist()))
    return f"{N} {len(vertices)}\n{rows}"


def write_singularities(path, N: int, vertices: np.ndarray, indices: np.ndarray) -> None:
    """Write singular vertices and their indices (units of 1/N) atomically."""
    text = sings_text(N, vertices, indices)
    with atomic_write(path, "w") as fh:
        fh.write(text)


def read_singularities(path) -> tuple[int, np.ndarray, np.ndarray]:
    """Read a ``.sings`` file: ``(N, vertices, indices)``."""
    text = read_text(path)
    tok = text.split()
    try:
        N, k = int(tok[0]), int(tok[1])
        vals = np.array(tok[2:], dtype=np.int64)
    except (ValueError, IndexError):
        raise InputError("bad singularities file, expected 'N count' then 'vertex index' lines", path) from None
    if vals.size != 2 * k:
        raise InputError(f"singularities file lists {vals.size // 2} entries, header says {k}", path)
    vals = vals.reshape(k, 2)
    return N, vals[:, 0], vals[:, 1]
