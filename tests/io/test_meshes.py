"""Mesh files: OBJ/OFF (polygons kept), PLY/STL (trimesh), MEDIT; shared data counts; bad input."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core import InputError, Mesh
from rigkit.io import atomic_write, read_medit, read_mesh, write_medit, write_mesh

# A unit cube as 6 quads, plus a pentagon-capped prism (2 pentagons + 5 quads).
CUBE_V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1.0]])
CUBE_Q = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]


def _prism():
    t = 2 * np.pi * np.arange(5) / 5
    ring = np.stack([np.cos(t), np.sin(t), np.zeros(5)], 1)
    V = np.vstack([ring, ring + [0, 0, 1.0]])
    polys = [[4, 3, 2, 1, 0], [5, 6, 7, 8, 9]] + [[i, (i + 1) % 5, 5 + (i + 1) % 5, 5 + i] for i in range(5)]
    return V, polys


def _obj_text(V, polys):
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in V.tolist()]
    lines += ["f " + " ".join(str(i + 1) for i in p) for p in polys]
    return "\n".join(lines) + "\n"


def _off_text(V, polys):
    lines = ["OFF", f"{len(V)} {len(polys)} 0"] + [f"{x!r} {y!r} {z!r}" for x, y, z in V.tolist()]
    lines += [f"{len(p)} " + " ".join(map(str, p)) for p in polys]
    return "\n".join(lines) + "\n"


def _polys_equal(a, b):
    return len(a) == len(b) and all(np.array_equal(np.asarray(x), np.asarray(y)) for x, y in zip(a, b))


# --------------------------------------------------------------------- polygons
@pytest.mark.parametrize("suffix", [".obj", ".off"])
def test_quads_and_ngons_round_trip_as_polygons(tmp_path, suffix):
    V, polys = _prism()
    src = tmp_path / f"prism{suffix}"
    src.write_text(_obj_text(V, polys) if suffix == ".obj" else _off_text(V, polys))
    m = read_mesh(src)
    assert _polys_equal(m.polygons, polys)
    assert m.n_faces == 2 * 3 + 5 * 2  # pentagon -> 3 triangles, quad -> 2
    np.testing.assert_array_equal(np.bincount(m.face_polygon), [3, 3, 2, 2, 2, 2, 2])
    assert m.is_closed and m.is_edge_manifold and m.euler_characteristic == 2
    # fan triangles cover each polygon's area exactly (planar faces)
    poly_area = np.bincount(m.face_polygon, weights=m.face_areas)
    pent = 0.5 * 5 * np.sin(2 * np.pi / 5)
    np.testing.assert_allclose(poly_area[:2], pent)
    out = tmp_path / f"again{suffix}"
    write_mesh(out, m)
    m2 = read_mesh(out)
    assert _polys_equal(m2.polygons, polys)
    np.testing.assert_array_equal(m2.F, m.F)
    np.testing.assert_allclose(m2.V, V, rtol=1e-8, atol=1e-12)


def test_quad_cube_obj_keeps_quads_and_writes_new_positions(tmp_path):
    p = tmp_path / "cube.obj"
    p.write_text(_obj_text(CUBE_V, CUBE_Q))
    m = read_mesh(p)
    assert m.n_faces == 12 and len(m.polygons) == 6 and m.is_closed
    np.testing.assert_allclose(m.face_areas.sum(), 6.0)
    out = tmp_path / "moved.obj"
    write_mesh(out, m, V=2 * m.V)
    m2 = read_mesh(out)
    assert _polys_equal(m2.polygons, CUBE_Q)
    np.testing.assert_allclose(m2.face_areas.sum(), 24.0)


def test_obj_texture_normal_indices_negative_and_colours(tmp_path):
    p = tmp_path / "fancy.obj"
    p.write_text(
        "# comment\nmtllib x.mtl\n"
        "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\n"  # vertex colours
        "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
        "usemtl a\nf 1/1/1 2/2/1 3/3/1\n"
        "v 0 0 1\nf -4//1 -2 -1\n"  # relative indices count back from this line
    )
    m = read_mesh(p)
    np.testing.assert_array_equal(m.V, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    np.testing.assert_array_equal(m.F, [[0, 1, 2], [0, 2, 3]])


def test_off_variants(tmp_path):
    p = tmp_path / "c.off"
    # counts on the header line, a comment, vertex colours
    p.write_text("OFF 4 2 0\n# c\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n0 0 1 1 1 1\n3 0 1 2\n3 0 3 1\n")
    m = read_mesh(p)
    assert m.n_vertices == 4 and m.n_faces == 2 and m.polygons is None
    np.testing.assert_array_equal(m.F, [[0, 1, 2], [0, 3, 1]])


@pytest.mark.parametrize("suffix", [".ply", ".stl"])
def test_ply_stl_round_trip(tmp_path, data_dir, suffix):
    m = read_mesh(data_dir / "meshes" / "small" / "decimated-knight.off")
    out = tmp_path / f"knight{suffix}"
    write_mesh(out, m)
    m2 = read_mesh(out)
    assert m2.n_faces == m.n_faces
    if suffix == ".ply":  # indexed: vertices and faces come back as written
        np.testing.assert_array_equal(m2.F, m.F)
        np.testing.assert_allclose(m2.V, m.V, rtol=1e-6, atol=1e-6 * m.bbox_diagonal)
    else:  # STL stores float32 triangle soup: compare the triangles' corners
        np.testing.assert_allclose(m2.V[m2.F], m.V[m.F], atol=1e-6 * m.bbox_diagonal)
    assert m2.is_closed
    np.testing.assert_allclose(m2.face_areas.sum(), m.face_areas.sum(), rtol=1e-5)


def test_medit_round_trip(tmp_path, data_dir):
    V, T, F = read_medit(data_dir / "meshes" / "tet" / "octopus-low.mesh")
    assert V.shape == (452, 3) and T.shape == (1140, 4) and F.shape == (898, 3)
    out = tmp_path / "oct.mesh"
    write_medit(out, V, T, F)
    V2, T2, F2 = read_medit(out)
    np.testing.assert_array_equal(V2, V)  # %.17g: exact
    np.testing.assert_array_equal(T2, T)
    np.testing.assert_array_equal(F2, F)
    write_medit(out, V, T)  # without triangles
    V3, T3, F3 = read_medit(out)
    np.testing.assert_array_equal(V3, V)
    np.testing.assert_array_equal(T3, T)
    assert F3.shape == (0, 3)


def test_medit_boundary_matches_bunny_off(data_dir):
    """README: bunny.mesh's 6966 boundary triangles use exactly bunny.off's 3485 vertices."""
    b = read_mesh(data_dir / "meshes" / "tet" / "bunny.mesh")
    o = read_mesh(data_dir / "meshes" / "tet" / "bunny.off")
    assert (b.n_vertices, b.n_faces) == (o.n_vertices, o.n_faces) == (3485, 6966)
    key = lambda V: V[np.lexsort(V.T[::-1])]  # noqa: E731
    np.testing.assert_array_equal(key(b.V), key(o.V))


# ------------------------------------------------------------ shared data counts
# (path, vertices, polygons, closed, euler) as listed in /work/shared/data/README.md
SHARED = [
    ("rigs/arm/arm.obj", 8311, 16618, True, 2),
    ("rigs/elephant/elephant.obj", 6034, 12064, True, 2),
    ("rigs/armadillo/armadillo.obj", 43243, 86482, True, 2),
    ("rigs/cheburashka/cheburashka.off", 6669, 13334, True, 2),
    ("rigs/pinocchio_test/test.obj", 919, 1834, True, 2),
    ("rigs/hand/hand.mesh", 4780, 9556, True, 2),
    ("meshes/polyvector/eight.off", 5544, 11092, True, -2),
    ("meshes/polyvector/horsers.off", 3002, 6000, True, 2),
    ("meshes/polyvector/rocker-arm2500.obj", 2500, 5000, True, 0),
    ("meshes/polyvector/teddy.off", 14905, 29806, True, 2),
    ("meshes/polyvector/bumpy-cube.obj", 19970, 39936, True, 2),
    ("meshes/polyvector/lilium.obj", 3389, 6590, False, None),
    ("meshes/tet/bunny.off", 3485, 6966, True, 2),
    ("meshes/tet/bunny.mesh", 3485, 6966, True, 2),
    ("meshes/tet/octopus-low.mesh", 451, 898, True, 2),
    ("meshes/small/decimated-knight.off", 502, 1000, True, 2),
    ("faces/ict/ict_neutral_skin.obj", 11248, 11144, False, -2),
    ("faces/ict/original/generic_neutral_mesh.obj", 26719, 26384, False, None),
    ("faces/ict/original/jawOpen.obj", 26719, 26384, False, None),
]


@pytest.mark.parametrize("rel, nv, npoly, closed, euler", SHARED, ids=[s[0] for s in SHARED])
def test_shared_meshes_have_documented_counts(data_dir, rel, nv, npoly, closed, euler):
    m = read_mesh(data_dir / rel)
    assert m.n_vertices == nv
    assert len(m.polygon_faces()) == npoly
    assert m.is_closed == closed
    if euler is not None:
        assert m.euler_characteristic == euler


def test_shared_mesh_details(data_dir):
    lil = read_mesh(data_dir / "meshes" / "polyvector" / "lilium.obj")
    assert len(lil.boundary_edges) == 186
    ict = read_mesh(data_dir / "faces" / "ict" / "ict_neutral_skin.obj")
    assert len(ict.boundary_edges) == 212
    assert all(len(p) == 4 for p in ict.polygons)  # 11144 quads
    full = read_mesh(data_dir / "faces" / "ict" / "original" / "generic_neutral_mesh.obj")
    sizes = np.bincount([len(p) for p in full.polygons])
    assert sizes[4] == 25836 and sizes[3] == 548


# --------------------------------------------------------------------- bad input
TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
BAD = {
    "empty.obj": ("", "empty"),
    "empty.off": ("", "empty"),
    "comments.obj": ("# nothing here\n", "no faces"),
    "truncated.off": ("OFF\n4 2 0\n0 0 0\n1 0 0\n", "truncated"),
    "truncated_face.off": ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "truncated"),
    "noheader.off": ("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "OFF"),
    "nan.obj": ("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n", "non-finite"),
    "nan.off": ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n", "non-finite"),
    "range.obj": (TRI + "f 1 2 4\n", "out of range 1..3"),
    "range.off": ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "out of range 0..2"),
    "zero.obj": (TRI + "f 0 1 2\n", "index 0"),
    "duplicate.obj": (TRI + "f 1 2 3\nf 2 3 1\n", "duplicate"),
    "degenerate.obj": ("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "zero area"),
    "repeated.obj": (TRI + "f 1 2 2\n", "repeats a vertex"),
    "twovertex.obj": (TRI + "f 1 2\n", "at least 3"),
    "shortvertex.obj": ("v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", "fewer than 3"),
    "badnumber.obj": ("v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", "not a number"),
    "badface.obj": (TRI + "f 1 a 3\n", "bad face line"),
    "garbage.ply": ("this is not a ply file", "cannot read"),
    "truncated.stl": ("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", ""),
    "truncated.mesh": ("MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n", "truncated"),
    "range.mesh": ("Vertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 5 0\n", "out of range"),
    "unknown.xyz": ("1 2 3\n", "unknown mesh format"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_input_raises_input_error_naming_file(tmp_path, name):
    text, words = BAD[name]
    p = tmp_path / name
    p.write_text(text)
    with pytest.raises(InputError) as exc:
        read_mesh(p)
    assert str(p) in str(exc.value)
    assert words in str(exc.value)


def test_directory_and_missing_file(tmp_path):
    d = tmp_path / "dir.obj"
    d.mkdir()
    with pytest.raises(InputError, match="directory") as exc:
        read_mesh(d)
    assert str(d) in str(exc.value)
    with pytest.raises(InputError, match="does not exist"):
        read_mesh(tmp_path / "missing.off")


def test_write_unknown_suffix_and_atomicity(tmp_path):
    m = Mesh(CUBE_V[:3], [[0, 1, 2]])
    with pytest.raises(InputError, match="cannot write"):
        write_mesh(tmp_path / "x.xyz", m)
    assert list(tmp_path.iterdir()) == []
    target = tmp_path / "keep.obj"
    target.write_text("old")
    with pytest.raises(InputError, match="shape"):
        write_mesh(target, m, V=np.zeros((2, 3)))
    with pytest.raises(InputError, match="NaN"):
        write_mesh(target, m, V=np.full((3, 3), np.nan))
    with pytest.raises(RuntimeError):  # a failure in the middle of writing
        with atomic_write(target, "w") as fh:
            fh.write("half")
            raise RuntimeError("boom")
    assert target.read_text() == "old"  # the old file is untouched, no temporary left
    assert [p.name for p in tmp_path.iterdir()] == ["keep.obj"]
