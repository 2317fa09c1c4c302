"""Both weight methods on real meshes made awkward: bone-less islands, inside-out, non-manifold, TetGen's side files."""

from __future__ import annotations

import igl
import numpy as np
import pytest
import trimesh

from rigkit.core import InputError, Mesh, Skeleton
from rigkit.core.geometry import point_segment_distances
from rigkit.io import read_mesh, read_tgf
from rigkit.skinning import bbw_weights, heat_weights

METHODS = [heat_weights, bbw_weights]


@pytest.fixture(scope="module")
def arm(data_dir):
    m = read_mesh(data_dir / "rigs/arm/arm.obj")
    U, G, _, _ = igl.decimate(m.V, m.F, 2000)
    return Mesh(U, G, source="arm.obj (decimated)"), read_tgf(data_dir / "rigs/arm/arm.tgf")


@pytest.fixture(scope="module")
def arm_with_island(arm):
    """The arm plus a small closed sphere (an accessory) beyond the hand: no bone inside it."""
    mesh, sk = arm
    s = trimesh.creation.icosphere(subdivisions=2, radius=0.03 * mesh.bbox_diagonal)
    off = mesh.V.max(0) + 0.06 * mesh.bbox_diagonal
    return Mesh(np.vstack([mesh.V, s.vertices + off]), np.vstack([mesh.F, s.faces + mesh.n_vertices])), sk, mesh.n_vertices


@pytest.mark.parametrize("method", METHODS, ids=["heat", "bbw"])
def test_bone_less_island_moves_rigidly_with_its_nearest_bone(arm_with_island, method):
    """Before: BBW died in CHOLMOD ("not positive definite") and heat split the island over bones while
    reporting 0 unreached vertices. Now both methods bind it rigidly to the same bone, say so and count it."""
    mesh, sk, n = arm_with_island
    r = method(mesh, sk)
    island = r.W[n:]
    A, B = sk.C[sk.BE[:, 0]], sk.C[sk.BE[:, 1]]
    nearest = int(np.argmin(point_segment_distances(mesh.V[n:], A, B)[0].min(axis=0)))
    np.testing.assert_array_equal(island, np.eye(sk.n_bones)[np.full(len(island), nearest)])
    assert (r.rigid_islands, r.island_vertices) == (1, mesh.n_vertices - n)
    assert any("rigidly" in w for w in r.warnings)
    body = r.W[:n]
    assert np.abs(body.sum(1) - 1).max() < 1e-12 and len(set(body.argmax(1).tolist())) == sk.n_bones


@pytest.mark.parametrize("method", METHODS, ids=["heat", "bbw"])
def test_inside_out_mesh_gives_the_weights_of_the_mesh_turned_right(arm, method):
    """Before: "no bone of the skeleton lies inside the mesh". Now the orientation is reversed, with a warning."""
    mesh, sk = arm
    good = method(mesh, sk)
    bad = method(Mesh(mesh.V, mesh.F[:, ::-1], source="inside-out.obj"), sk)
    assert any("inside out" in w for w in bad.warnings)
    assert not any("inside out" in w for w in good.warnings)
    np.testing.assert_allclose(bad.W, good.W, atol=1e-9)


def test_heat_refuses_a_non_manifold_mesh_naming_the_file(arm):
    """A fin: a third triangle on one edge of the arm. The README promises an error for non-manifold meshes."""
    mesh, sk = arm
    a, b = mesh.F[0, 0], mesh.F[0, 1]
    V = np.vstack([mesh.V, mesh.V[[a, b]].mean(0) + 0.01 * mesh.bbox_diagonal])
    F = np.vstack([mesh.F, [[a, b, len(mesh.V)]]])
    with pytest.raises(InputError, match=r"fin\.obj: bone heat needs an edge-manifold mesh; 1 edges have more than two faces"):
        heat_weights(Mesh(V, F, source="fin.obj"), sk)


def test_tetgen_side_files_stay_out_of_the_working_directory(tmp_path, monkeypatch):
    """TetGen writes tetgen-tmpfile_skipped.node/.face where it runs when it skips facets (two overlapping
    spheres): the error is one InputError and the caller's directory stays empty."""
    monkeypatch.chdir(tmp_path)
    a = trimesh.creation.icosphere(subdivisions=2)
    V = np.vstack([a.vertices, a.vertices + [1.0, 0.013, 0.021]])
    F = np.vstack([a.faces, a.faces + len(a.vertices)])
    sk = Skeleton([[-0.5, 0, 0], [0, 0, 0], [1.5, 0, 0]], [[0, 1], [1, 2]])
    with pytest.raises(InputError, match="self-intersecting"):
        bbw_weights(Mesh(V, F, source="overlap.obj"), sk)
    assert list(tmp_path.iterdir()) == []
