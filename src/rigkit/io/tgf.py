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
from rigkit.io.atomic import write_output
from rigkit.io.text import check_coordinates, read_text, source_name


def read_tgf(src) -> Skeleton:
    """Read a TGF skeleton into a :class:`~rigkit.core.Skeleton`.

    Parameters
    ----------
    src : str, path-like, bytes or file object
        The TGF file, its content, or an open file (text or binary).

    Returns
    -------
    Skeleton
        Joints ``C`` from the vertex lines, bones ``BE`` (0-based) from the
        edge lines that are bones; ``source`` names the input.

    Raises
    ------
    InputError
        A missing or empty file, no ``#`` line, a bad joint or edge line, an
        edge naming a joint that does not exist, no joints or no bones; the
        message names the file (or ``<bytes>``).

    Examples
    --------
    >>> s = read_tgf(b"1 0 0 0\\n2 0 1 0\\n3 0 2 0\\n#\\n1 2\\n2 3\\n#\\n")
    >>> s.C.tolist(), s.BE.tolist()
    ([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 2.0, 0.0]], [[0, 1], [1, 2]])
    >>> read_tgf(b"1 0 0 0\\n#\\n1 2\\n")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: <bytes>: edge 1 2 names joint 2, but joints are 1..1
    """
    path = source_name(src)
    text = read_text(src)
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
    check_coordinates(C, path, "joint")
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


def write_tgf(target, skeleton: Skeleton) -> None:
    """Write a skeleton as 7-column TGF (every edge a bone): to a path atomically, or to a file object.

    Parameters
    ----------
    target : str, path-like or file object
        Output path (replaced atomically) or an open file object, text or
        binary (written in place).
    skeleton : Skeleton
        Joints are written with 17 significant digits, so they read back
        exactly.

    Examples
    --------
    >>> import io
    >>> from rigkit.core.skeleton import Skeleton
    >>> buf = io.StringIO()
    >>> write_tgf(buf, Skeleton([[0, 0, 0], [0, 0.5, 0]], [[0, 1]]))
    >>> print(buf.getvalue(), end="")
    1 0 0 0
    2 0 0.5 0
    #
    1 2 1 0 0 0 0
    #
    >>> read_tgf(buf.getvalue().encode()).C[1].tolist()
    [0.0, 0.5, 0.0]
    """
    lines = [f"{i + 1} {c[0]:.17g} {c[1]:.17g} {c[2]:.17g}\n" for i, c in enumerate(skeleton.C)]
    lines.append("#\n")
    lines += [f"{a + 1} {b + 1} 1 0 0 0 0\n" for a, b in skeleton.BE]
    lines.append("#\n")
    write_output(target, "".join(lines))
