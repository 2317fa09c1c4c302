"""Surface and tet mesh files: OBJ, OFF (own readers, polygons kept), PLY, STL
(through trimesh) and MEDIT ``.mesh`` tetrahedra.

Every reader takes a path, the file's bytes or an open file object
(:mod:`rigkit.io.text`) and returns a validated :class:`~rigkit.core.Mesh`,
or raises :class:`~rigkit.core.InputError` naming the file (``<bytes>`` or
the file object's name otherwise). The format comes from the file name's
suffix, or from ``format=`` when there is no name. Polygons are fan
triangulated for computation and kept (``Mesh.polygons``) so writers can put
them back. Writers take a path (replaced atomically) or a file object.
"""

from __future__ import annotations

import io

import numpy as np

from rigkit.core.errors import InputError, with_source
from rigkit.core.mesh import Mesh
from rigkit.io.atomic import write_output
from rigkit.io.text import check_coordinates, read_bytes, read_text, source_name, source_suffix

MESH_SUFFIXES = (".obj", ".off", ".ply", ".stl", ".mesh")
#: the formats :func:`write_mesh` writes
WRITE_SUFFIXES = (".obj", ".off", ".ply", ".stl")


def _triangulate(polys: list, source) -> tuple[np.ndarray, np.ndarray]:
    """Fan-triangulate polygons; returns triangles and the polygon of each."""
    sizes = np.fromiter((len(p) for p in polys), dtype=np.int64, count=len(polys))
    if (sizes < 3).any():
        k = int(np.argmax(sizes < 3))
        raise InputError(f"face {k} has {sizes[k]} vertices, need at least 3", source)
    if (sizes == 3).all():
        return np.asarray(polys, dtype=np.int64).reshape(-1, 3), np.arange(len(polys))
    flat = np.concatenate([np.asarray(p, dtype=np.int64) for p in polys])
    start = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    ntri = sizes - 2
    owner = np.repeat(np.arange(len(polys)), ntri)
    k = np.arange(ntri.sum()) - np.repeat(np.cumsum(ntri) - ntri, ntri)  # 0..ntri-1 in each polygon
    s = start[owner]
    F = np.stack([flat[s], flat[s + k + 1], flat[s + k + 2]], axis=1)
    return F, owner


def _make_mesh(V, polys, source, base: int = 1) -> Mesh:
    """``base`` is the file's first index (OBJ 1, OFF 0), used in messages only."""
    if len(polys) == 0:
        raise InputError("mesh has no faces", source)
    if len(V) == 0:
        raise InputError("mesh has no vertices", source)
    check_coordinates(V, source)
    n = len(V)
    F, owner = _triangulate(polys, source)
    all_tri = all(len(p) == 3 for p in polys)
    polygons = None if all_tri else [np.asarray(p, dtype=np.int64) for p in polys]
    bad = (F < 0) | (F >= n)
    if bad.any():
        row = int(np.argmax(bad.any(axis=1)))
        raise InputError(
            f"face {int(owner[row])} has vertex index {int(F[row][bad[row]][0]) + base} "
            f"out of range {base}..{n - 1 + base}",
            source,
        )
    return Mesh(V, F, polygons, None if polygons is None else owner, source=str(source))


def _read_obj(src) -> Mesh:
    path = source_name(src)
    text = read_text(src)
    vlines, polys, seen = [], [], []
    for ln in text.splitlines():
        if ln.startswith("v "):  # the common case first
            vlines.append(ln[2:])
            continue
        key, _, rest = ln.strip().partition(" ") if "\t" not in ln else ln.strip().replace("\t", " ").partition(" ")
        if key == "v":
            vlines.append(rest)
        elif key == "f":
            toks = rest.split()
            try:
                polys.append([int(t.split("/", 1)[0]) for t in toks])
            except ValueError:
                raise InputError(f"bad face line {ln.strip()!r}", path) from None
            seen.append(len(vlines))  # negative indices count back from here
    ntok = np.fromiter((len(v.split()) for v in vlines), dtype=np.int64, count=len(vlines))
    if (ntok < 3).any():
        k = int(np.argmax(ntok < 3))
        raise InputError(f"vertex line {k + 1} ('v {vlines[k].strip()}') has fewer than 3 coordinates", path)
    try:
        if (ntok == 3).all():
            V = np.array(" ".join(vlines).split(), dtype=np.float64)
        else:  # vertices may carry w or colours (x y z r g b): keep the first three
            V = np.array([v.split()[:3] for v in vlines], dtype=np.float64)
    except ValueError:
        raise InputError("a vertex line has a coordinate that is not a number", path) from None
    V = V.reshape(-1, 3)
    fixed = []
    for k, (p, nv) in enumerate(zip(polys, seen)):
        if 0 in p:
            raise InputError(f"face {k} uses index 0; OBJ indices start at 1", path)
        fixed.append([i - 1 if i > 0 else nv + i for i in p])
    return _make_mesh(V, fixed, path)


def _read_off(src) -> Mesh:
    path = source_name(src)
    text = read_text(src)
    lines = [ln.split("#", 1)[0].strip() for ln in text.splitlines()]
    lines = [ln for ln in lines if ln]
    if not lines or not lines[0].upper().endswith("OFF") and not lines[0].upper().startswith("OFF"):
        raise InputError("not an OFF file (no 'OFF' header)", path)
    head = lines[0][3:].split() if len(lines[0]) > 3 else []
    rest = lines[1:]
    if not head:
        if not rest:
            raise InputError("truncated OFF: no counts line", path)
        head, rest = rest[0].split(), rest[1:]
    try:
        nv, nf = int(head[0]), int(head[1])
    except (ValueError, IndexError):
        raise InputError("bad OFF counts line", path) from None
    if nv < 0 or nf < 0 or nv > 10**9 or nf > 10**9:
        raise InputError(f"absurd OFF counts {nv} vertices, {nf} faces", path)
    if len(rest) < nv + nf:
        raise InputError(f"truncated OFF: {len(rest)} data lines, expected {nv + nf}", path)
    try:
        V = np.array([[float(x) for x in ln.split()[:3]] for ln in rest[:nv]])
        polys = []
        for ln in rest[nv : nv + nf]:
            t = ln.split()
            k = int(t[0])
            if len(t) < k + 1:
                raise InputError(f"truncated OFF face line {ln!r}", path)
            polys.append([int(x) for x in t[1 : k + 1]])
    except InputError:
        raise
    except ValueError:
        raise InputError("OFF contains a value that is not a number", path) from None
    if V.ndim != 2 or (nv and V.shape[1] != 3):
        raise InputError("OFF vertex lines need three coordinates", path)
    return _make_mesh(V.reshape(-1, 3), polys, path, base=0)


def _binary_stl(data: bytes) -> bool:
    """Whether ``data`` has the exact length a binary STL's triangle count says."""
    return len(data) >= 84 and len(data) == 84 + 50 * int.from_bytes(data[80:84], "little")


def _read_trimesh(src, suffix: str) -> Mesh:
    import trimesh  # deferred: trimesh takes about 0.3 s to import and only PLY/STL need it

    p = source_name(src)
    data = read_bytes(src)
    if suffix == ".stl" and not _binary_stl(data):
        # ASCII STL: give trimesh UTF-8 (a Latin-1 solid name would make it look for charset_normalizer)
        try:
            data.decode("utf-8")
        except UnicodeDecodeError:
            data = data.decode("latin-1").encode("utf-8")
    try:
        tm = trimesh.load(io.BytesIO(data), file_type=suffix[1:], process=False, force="mesh")
    except Exception as exc:  # noqa: BLE001 - trimesh raises many kinds
        raise InputError(f"cannot read mesh: {exc}", p) from None
    V, F = np.asarray(tm.vertices), np.asarray(tm.faces)
    if len(F) == 0:
        raise InputError("mesh has no faces (empty or truncated file)", p)
    check_coordinates(V, p)
    if suffix == ".stl" and np.isfinite(V).all():
        # STL is a triangle soup: merge exactly coincident corners (first-occurrence order)
        _, first, inv = np.unique(V, axis=0, return_index=True, return_inverse=True)
        order = np.argsort(first)
        rank = np.empty_like(order)
        rank[order] = np.arange(len(order))
        V, F = V[first[order]], rank[inv.ravel()][F]
    try:
        return Mesh(V, F, source=str(p))
    except InputError as err:
        raise with_source(err, p) from None


def _format(src, format, allowed, unknown: str) -> str:
    """The format suffix (``".obj"``) of an input or output: ``format`` if given, else its name's suffix.

    ``unknown`` is the message for a suffix not in ``allowed``, formatted with ``suffix``.
    """
    name = source_name(src)
    if format is not None:
        suffix = "." + str(format).lower().lstrip(".")
    elif isinstance(name, str) and name.startswith("<"):
        raise InputError("no file name to tell the mesh format from: pass format= "
                         f"({', '.join(repr(s[1:]) for s in allowed)})", name)
    else:
        suffix = source_suffix(src)
    if suffix not in allowed:
        raise InputError(unknown.format(suffix=suffix), name)
    return suffix


def read_mesh(src, *, format: str | None = None) -> Mesh:
    """Read a triangle/polygon surface mesh (OBJ, OFF, PLY, STL; MEDIT gives its boundary).

    Parameters
    ----------
    src : str, path-like, bytes or file object
        The mesh file, its content, or an open file (text or binary; PLY
        and STL need bytes or a binary file when they are binary).
    format : str, optional
        ``"obj"``, ``"off"``, ``"ply"``, ``"stl"`` or ``"mesh"``; needed when
        ``src`` has no file name (bytes, an unnamed file object), else the
        name's suffix decides.

    Returns
    -------
    Mesh
        Validated; quads and n-gons are fan-triangulated and kept in
        ``mesh.polygons``; ``mesh.source`` names the input.

    Raises
    ------
    InputError
        A missing or empty file, an unknown format, a malformed file, or a
        mesh that is not valid (no faces, indices out of range, NaNs ...);
        the message names the file (or ``<bytes>``).

    Examples
    --------
    >>> tet = b"v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nv 0 0 1\\nf 1 3 2\\nf 1 2 4\\nf 1 4 3\\nf 2 3 4\\n"
    >>> m = read_mesh(tet, format="obj")
    >>> m.n_vertices, m.n_faces, m.F[0].tolist()
    (4, 4, [0, 2, 1])
    >>> read_mesh(b"OFF\\n3 1 0\\n0 0 0\\n1 0 0\\n0 1 0\\n3 0 1 5\\n", format="off")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: <bytes>: face 0 has vertex index 5 out of range 0..2
    """
    suffix = _format(src, format, MESH_SUFFIXES,
                     "unknown mesh format {suffix!r}; expected one of " + ", ".join(MESH_SUFFIXES))
    if suffix == ".obj":
        return _read_obj(src)
    if suffix == ".off":
        return _read_off(src)
    if suffix in (".ply", ".stl"):
        return _read_trimesh(src, suffix)
    path = source_name(src)
    V, T, F = read_medit(src)
    if len(F) == 0:
        raise InputError("MEDIT file has no boundary triangles", path)
    used = np.unique(F)
    remap = np.full(len(V), -1)
    remap[used] = np.arange(len(used))
    return Mesh(V[used], remap[F], source=str(path))


def _fmt_rows(A, fmt: str) -> str:
    return "\n".join(fmt % tuple(r) for r in A.tolist())


def write_mesh(target, mesh: Mesh, V=None, *, format: str | None = None) -> None:
    """Write ``mesh`` (optionally with new positions ``V``): to a path atomically, or to a file object.

    Parameters
    ----------
    target : str, path-like or file object
        Output path (replaced atomically) or an open file object (written in
        place; PLY and STL need a binary one).
    mesh : Mesh
    V : (n, 3) array, optional
        Positions to write instead of ``mesh.V`` (e.g. a posed mesh).
    format : str, optional
        ``"obj"``, ``"off"``, ``"ply"`` or ``"stl"``; needed when ``target``
        has no file name, else the name's suffix decides.

    Raises
    ------
    InputError
        ``V`` of the wrong shape or not finite, or an unknown format.

    Notes
    -----
    OBJ and OFF keep the original polygons and write positions with 9
    significant digits; PLY and STL (triangles only) are written by trimesh.

    Examples
    --------
    >>> import io
    >>> quad = read_mesh(b"v 0 0 0\\nv 1 0 0\\nv 1 1 0\\nv 0 1 0\\nf 1 2 3 4\\n", format="obj")
    >>> buf = io.StringIO()
    >>> write_mesh(buf, quad, format="off")
    >>> print(buf.getvalue(), end="")
    OFF
    4 1 0
    0 0 0
    1 0 0
    1 1 0
    0 1 0
    4 0 1 2 3
    >>> read_mesh(buf.getvalue().encode(), format="off").n_faces
    2
    """
    path = source_name(target)
    V = mesh.V if V is None else np.asarray(V, dtype=np.float64)
    if V.shape != mesh.V.shape:
        raise InputError(f"new vertex positions have shape {V.shape}, the mesh has {mesh.V.shape}", path)
    if not np.isfinite(V).all():
        raise InputError("new vertex positions contain NaN or infinite values", path)
    suffix = _format(target, format, WRITE_SUFFIXES, "cannot write mesh format {suffix!r}; use .obj, .off, .ply or .stl")
    polys = mesh.polygon_faces()
    if suffix == ".obj":
        parts = ["# written by rigkit\n", _fmt_rows(V, "v %.9g %.9g %.9g") + "\n"]
        if mesh.polygons is None:
            parts.append(_fmt_rows(mesh.F + 1, "f %d %d %d") + "\n")
        else:
            parts.append("\n".join("f " + " ".join(str(i + 1) for i in p) for p in polys) + "\n")
        write_output(target, "".join(parts))
    elif suffix == ".off":
        write_output(target, f"OFF\n{len(V)} {len(polys)} 0\n" + _fmt_rows(V, "%.9g %.9g %.9g") + "\n"
                     + "\n".join(f"{len(p)} " + " ".join(str(i) for i in p) for p in polys) + "\n")
    else:
        import trimesh  # deferred: trimesh takes about 0.3 s to import and only PLY/STL need it

        data = trimesh.Trimesh(V, mesh.F, process=False).export(file_type=suffix[1:])
        write_output(target, data if isinstance(data, bytes) else data.encode())


def read_medit(src) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Read a MEDIT ``.mesh`` file: vertices, tetrahedra and triangles, 0-based.

    Parameters
    ----------
    src : str, path-like, bytes or file object

    Returns
    -------
    V : (n, 3) float64
    T : (k, 4) int64
        Tetrahedra (empty when the file has none).
    F : (m, 3) int64
        Triangles (empty when the file has none).

    Raises
    ------
    InputError
        A missing or empty file, a truncated block, a value that is not a
        number, no vertices, or an index out of range.

    Examples
    --------
    >>> V, T, F = read_medit(b"MeshVersionFormatted 1 Dimension 3 Vertices 4 0 0 0 0 1 0 0 0 0 1 0 0 "
    ...                      b"0 0 1 0 Tetrahedra 1 1 2 3 4 0 End")
    >>> V.shape, T.tolist(), F.shape
    ((4, 3), [[0, 1, 2, 3]], (0, 3))
    """
    path = source_name(src)
    text = read_text(src)
    toks = text.split()
    out = {"vertices": None, "tetrahedra": np.zeros((0, 4), np.int64), "triangles": np.zeros((0, 3), np.int64)}
    width = {"vertices": 4, "tetrahedra": 5, "triangles": 4}
    i = 0
    while i < len(toks):
        key = toks[i].lower()
        if key in width:
            try:
                count = int(toks[i + 1])
            except (IndexError, ValueError):
                raise InputError(f"truncated MEDIT file after {toks[i]!r}", path) from None
            w = width[key]
            block = toks[i + 2 : i + 2 + count * w]
            if len(block) < count * w:
                raise InputError(f"truncated MEDIT file: {toks[i]} block has too few values", path)
            try:
                arr = np.array(block, dtype=np.float64).reshape(count, w)
            except ValueError:
                raise InputError(f"MEDIT {toks[i]} block has a value that is not a number", path) from None
            out[key] = arr[:, :3] if key == "vertices" else arr[:, : w - 1].astype(np.int64) - 1
            i += 2 + count * w
        else:
            i += 1
    V = out["vertices"]
    if V is None or len(V) == 0:
        raise InputError("MEDIT file has no Vertices block", path)
    if not np.isfinite(V).all():
        raise InputError("MEDIT vertices have NaN or infinite coordinates", path)
    for key in ("tetrahedra", "triangles"):
        A = out[key]
        if len(A) and (A.min() < 0 or A.max() >= len(V)):
            raise InputError(f"MEDIT {key} index out of range 1..{len(V)}", path)
    return V, out["tetrahedra"], out["triangles"]


def write_medit(target, V, T, F=None) -> None:
    """Write vertices, tets and (optionally) triangles as MEDIT ASCII: to a path atomically, or a file object.

    Parameters
    ----------
    target : str, path-like or file object
    V : (n, 3) array
        Written with 17 significant digits (read back exactly).
    T : (k, 4) int array
        Tetrahedra, 0-based.
    F : (m, 3) int array, optional
        Boundary triangles, 0-based.

    Examples
    --------
    >>> import io
    >>> buf = io.BytesIO()
    >>> write_medit(buf, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 1, 2, 3]])
    >>> read_medit(buf.getvalue())[1].tolist()
    [[0, 1, 2, 3]]
    """
    V, T = np.asarray(V, float), np.asarray(T, np.int64)
    parts = ["MeshVersionFormatted 1\nDimension 3\n", f"Vertices\n{len(V)}\n" + _fmt_rows(V, "%.17g %.17g %.17g 0") + "\n"]
    if F is not None and len(F):
        parts.append(f"Triangles\n{len(F)}\n" + _fmt_rows(np.asarray(F) + 1, "%d %d %d 0") + "\n")
    parts.append(f"Tetrahedra\n{len(T)}\n" + _fmt_rows(T + 1, "%d %d %d %d 0") + "\n")
    parts.append("End\n")
    write_output(target, "".join(parts))
