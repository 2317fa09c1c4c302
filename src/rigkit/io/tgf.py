"""libigl TGF skeletons.

Vertex lines ``index x y z [extra...]``, a ``#`` line, edge lines
``a b [is_bone is_pseudo is_cage ...]`` (1-based), an optional final ``#``.
With 2-column edge lines every edge is a bone (libigl's short ``readTGF``);
with 3 or more columns only edges whose third column is 1 are bones, and
joints on no bone are point handles.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.skeleton import Skeleton
from rigkit.io._text import read_text
from rigkit.io.atomic import atomic_write


def read_tgf(path) -> Skeleton:
    """Read a TGF file into a :class:`~rigkit.core.Skeleton`."""
    text = read_text(path)
    lines = [ln.strip() for ln in text.splitlines()]
    lines = [ln for ln in lines if ln]
    try:
        sep = next(i for i, ln in enumerate(lines) if ln.startswith("#"))
    except StopIteration:
        raise InputError("truncated TGF: no '#' line between joints and edges", path) from None
    C = []
    for k, ln in enumerate(lines[:sep]):
        parts = ln.split()
        if len(parts) < 4:
            raise InputError(f"joint line {k + 1} has {len(parts)} fields, expected 'index x y z'", path)
        try:
            C.append([float(x) for x in parts[1:4]])
        except ValueError:
            raise InputError(f"joint line {k + 1} has a coordinate that is not a number: {ln!r}", path) from None
    if not C:
        raise InputError("TGF has no joints", path)
    C = np.asarray(C)
    if not np.isfinite(C).all():
        raise InputError("TGF joints have NaN or infinite coordinates", path)
    BE = []
    for ln in lines[sep + 1 :]:
        if ln.startswith("#"):
            break
        parts = ln.split()
        if len(parts) < 2:
            raise InputError(f"edge line {ln!r} needs at least two joint indices", path)
        try:
            a, b = int(parts[0]), int(parts[1])
            flags = [int(float(x)) for x in parts[2:]]
        except ValueError:
            raise InputError(f"edge line {ln!r} is not integers", path) from None
        for j in (a, b):
            if j < 1 or j > len(C):
                raise InputError(f"edge {a} {b} names joint {j}, but joints are 1..{len(C)}", path)
        if flags and flags[0] != 1:
            continue  # not a bone (pseudo-edge or cage edge)
        BE.append([a - 1, b - 1])
    if not BE:
        raise InputError("TGF has no bones", path)
    return Skeleton(C, np.asarray(BE, dtype=np.int64), source=str(path))


def write_tgf(path, skeleton: Skeleton) -> None:
    """Write a skeleton as 7-column TGF (all edges bones), atomically."""
    with atomic_write(path, "w") as fh:
        for i, c in enumerate(skeleton.C):
            fh.write(f"{i + 1} {c[0]:.17g} {c[1]:.17g} {c[2]:.17g}\n")
        fh.write("#\n")
        for a, b in skeleton.BE:
            fh.write(f"{a + 1} {b + 1} 1 0 0 0 0\n")
        fh.write("#\n")
