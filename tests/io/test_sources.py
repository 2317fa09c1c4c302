"""Every reader takes a path, bytes or a file object with identical results; every writer a path or a file object.

Errors name the file, ``<bytes>`` or the file object's name; a format must be
given when there is no file name.
"""

from __future__ import annotations

import io

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.skeleton import Skeleton
from rigkit.io import read_dmat, read_medit, read_mesh, read_tgf, write_dmat, write_medit, write_mesh, write_tgf
from rigkit.io.gltf import read_glb, write_glb
from rigkit.io.text import read_text

# an octahedron with one quad split off as a polygon: fan triangulation and polygons both matter
OCTA_V = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float) * 0.5
OCTA_F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
SKEL = Skeleton([[0, 0, -0.4], [0, 0, 0], [0, 0, 0.4]], [[0, 1], [1, 2]])


def _octa():
    return Mesh(OCTA_V, OCTA_F)


def _kinds(data: bytes, name: str, tmp_path, text: bool):
    """The same file as a path, bytes, a binary file object and (for text formats) a text file object."""
    p = tmp_path / name
    p.write_bytes(data)
    out = {"path": p, "str path": str(p), "bytes": data, "bytearray": bytearray(data), "BytesIO": io.BytesIO(data)}
    if text:
        out["StringIO"] = io.StringIO(data.decode())
    return out


def _same_mesh(a: Mesh, b: Mesh):
    np.testing.assert_array_equal(a.V, b.V)
    np.testing.assert_array_equal(a.F, b.F)
    assert (a.polygons is None) == (b.polygons is None)


@pytest.mark.parametrize("fmt", ["obj", "off", "ply", "stl"])
def test_read_mesh_from_every_kind_of_input(fmt, tmp_path):
    p = tmp_path / f"m.{fmt}"
    write_mesh(p, _octa())
    data = p.read_bytes()
    ref = read_mesh(p)
    assert ref.n_faces == 8
    for kind, src in _kinds(data, f"m.{fmt}", tmp_path, text=fmt in ("obj", "off")).items():
        needs = {} if kind in ("path", "str path") else {"format": fmt}
        _same_mesh(read_mesh(src, **needs), ref)
    # a named file object needs no format: the name's suffix decides (an open file is named by its path)
    f = io.BytesIO(data)
    f.name = f"upload.{fmt}"
    _same_mesh(read_mesh(f), ref)
    with open(p, "rb") as fh:
        _same_mesh(read_mesh(fh), ref)
    if fmt in ("obj", "off"):
        with open(p, encoding="utf-8") as fh:
            _same_mesh(read_mesh(fh), ref)


def test_read_mesh_keeps_polygons_from_bytes():
    quad = b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nf 1 2 3 4\nf 1 5 2\nf 2 5 3\nf 3 5 4\nf 4 5 1\n"
    m = read_mesh(quad, format="OBJ")
    assert len(m.polygons) == 5 and m.n_faces == 6
    _same_mesh(read_mesh(io.StringIO(quad.decode()), format=".obj"), m)


@pytest.mark.parametrize("fmt", ["obj", "off", "ply", "stl"])
def test_write_mesh_to_a_file_object_writes_what_a_path_gets(fmt, tmp_path):
    p = tmp_path / f"m.{fmt}"
    write_mesh(p, _octa(), OCTA_V * 2)
    buf = io.BytesIO()
    write_mesh(buf, _octa(), OCTA_V * 2, format=fmt)
    assert buf.getvalue() == p.read_bytes()
    if fmt in ("obj", "off"):  # text formats also go to text file objects
        txt = io.StringIO()
        write_mesh(txt, _octa(), OCTA_V * 2, format=fmt)
        assert txt.getvalue().encode() == p.read_bytes()
    else:
        with pytest.raises(InputError, match="binary"):
            write_mesh(io.StringIO(), _octa(), format=fmt)
    named = io.BytesIO()
    named.name = f"out.{fmt}"
    write_mesh(named, _octa(), OCTA_V * 2)
    assert named.getvalue() == p.read_bytes()


def test_a_file_object_is_written_in_place_and_left_open(tmp_path):
    with open(tmp_path / "two.obj", "w") as fh:
        fh.write("# two meshes in one stream\n")
        write_mesh(fh, _octa(), format="obj")
        assert not fh.closed
        fh.write("# end\n")
    text = (tmp_path / "two.obj").read_text()
    assert text.startswith("# two meshes") and text.endswith("# end\n") and text.count("\nv ") == 6


def test_tgf_dmat_medit_glb_from_every_kind_of_input(tmp_path):
    p = tmp_path / "s.tgf"
    write_tgf(p, SKEL)
    ref = read_tgf(p)
    for kind, src in _kinds(p.read_bytes(), "s.tgf", tmp_path, text=True).items():
        s = read_tgf(src)
        np.testing.assert_array_equal(s.C, ref.C)
        np.testing.assert_array_equal(s.BE, ref.BE)

    A = np.random.default_rng(0).normal(size=(7, 3))
    for binary in (False, True):
        p = tmp_path / f"w{binary}.dmat"
        write_dmat(p, A, binary=binary)
        for kind, src in _kinds(p.read_bytes(), p.name, tmp_path, text=not binary).items():
            np.testing.assert_array_equal(read_dmat(src), A)
        buf = io.BytesIO()
        write_dmat(buf, A, binary=binary)
        assert buf.getvalue() == p.read_bytes()

    T = np.array([[0, 1, 2, 4], [0, 2, 3, 4]])
    p = tmp_path / "t.mesh"
    write_medit(p, OCTA_V, T, OCTA_F[:4])
    for kind, src in _kinds(p.read_bytes(), "t.mesh", tmp_path, text=True).items():
        V, TT, F = read_medit(src)
        np.testing.assert_array_equal(V, OCTA_V)
        np.testing.assert_array_equal(TT, T)
        np.testing.assert_array_equal(F, OCTA_F[:4])
    txt = io.StringIO()
    write_medit(txt, OCTA_V, T, OCTA_F[:4])
    assert txt.getvalue().encode() == p.read_bytes()

    W = np.array([[1, 0], [0, 1], [0.5, 0.5], [0.5, 0.5], [0, 1], [1, 0]], float)
    p = tmp_path / "m.glb"
    write_glb(p, _octa(), skeleton=SKEL, W=W, morph_deltas=np.ones((6, 3)) * 0.1)
    buf = io.BytesIO()
    write_glb(buf, _octa(), skeleton=SKEL, W=W, morph_deltas=np.ones((6, 3)) * 0.1)
    assert buf.getvalue() == p.read_bytes()
    ref = read_glb(p)
    for kind, src in _kinds(p.read_bytes(), "m.glb", tmp_path, text=False).items():
        g = read_glb(src)
        for key in ("V", "F", "W", "bone_heads", "bone_tails", "morph_deltas"):
            np.testing.assert_array_equal(getattr(g, key), getattr(ref, key))
    with pytest.raises(InputError, match="binary"):
        write_glb(io.StringIO(), _octa())


def test_errors_name_the_input():
    bad = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"
    with pytest.raises(InputError, match=r"^<bytes>: face 0 has vertex index 7"):
        read_mesh(bad, format="obj")
    f = io.BytesIO(bad)
    f.name = "scan.obj"
    with pytest.raises(InputError, match=r"^scan\.obj: face 0"):
        read_mesh(f)
    with pytest.raises(InputError, match=r"^<StringIO>: face 0"):
        read_mesh(io.StringIO(bad.decode()), format="obj")
    with pytest.raises(InputError, match=r"^<BytesIO>: no file name to tell the mesh format from: pass format="):
        read_mesh(io.BytesIO(bad))
    with pytest.raises(InputError, match=r"^<bytes>: unknown mesh format '\.fbx'"):
        read_mesh(bad, format="fbx")
    with pytest.raises(InputError, match="no file name"):
        write_mesh(io.BytesIO(), _octa())
    for reader in (read_tgf, read_dmat, read_glb, read_medit):
        with pytest.raises(InputError, match=r"^<bytes>: file is empty"):
            reader(b"")
        with pytest.raises(InputError, match=r"^<BytesIO>: file is empty"):
            reader(io.BytesIO())
    with pytest.raises(InputError, match=r"^<bytes>: edge line"):
        read_tgf(b"1 0 0 0\n2 1 0 0\n#\n1\n")


def test_text_is_utf8_or_latin1_with_newlines_normalised(tmp_path):
    p = tmp_path / "a.obj"
    p.write_bytes(b"# caf\xe9\r\nv 0 0 0\r\n")
    assert read_text(p) == read_text(p.read_bytes()) == read_text(io.BytesIO(p.read_bytes())) == "# café\nv 0 0 0\n"
    # as Python's own text files read it (universal newlines)
    assert read_text(p) == p.read_text(encoding="latin-1")
