"""Bad input, outputs and the Directional file formats."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core import InputError, Mesh, Skeleton
from rigkit.field import rig_field, write_field_outputs
from rigkit.field.directional_io import read_rawfield, read_singularities

from .conftest import distance_weights, grid_strip


def test_non_manifold_mesh_is_an_error():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]], float)
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])  # edge 0-1 has three faces
    sk = Skeleton(np.array([[0.1, 0.1, 0.1], [0.2, 0.2, 0.2]]), np.array([[0, 1]]))
    with pytest.raises(InputError, match="edge-manifold"):
        rig_field(Mesh(V, F), sk, np.ones((5, 1)))


def test_inconsistent_orientation_is_an_error():
    mesh = grid_strip(4, 2)
    F = mesh.F.copy()
    F[3] = F[3, [0, 2, 1]]
    sk = Skeleton(np.array([[0.1, 0.5, 0], [3.0, 0.5, 0]]), np.array([[0, 1]]))
    with pytest.raises(InputError, match="consistently oriented"):
        rig_field(Mesh(mesh.V, F), sk, np.ones((mesh.n_vertices, 1)))


def test_open_mesh_is_accepted_with_boundary_treatment():
    mesh = grid_strip(6, 3)
    sk = Skeleton(np.array([[0.1, 0.5, 0], [2.0, 0.5, 0], [3.9, 0.5, 0]]), np.array([[0, 1], [1, 2]]))
    res = rig_field(mesh, sk, distance_weights(mesh.V, sk, power=1))
    st = res.to_dict()
    assert st["boundary_edges"] == mesh.boundary_edges.shape[0]
    assert not res.sings.index[res.topology.boundary_vertex].any()


def test_rig_outside_the_mesh_is_an_error(knight):
    mesh, sk, W = knight
    far = Skeleton(sk.C + 10.0 * mesh.bbox_diagonal, sk.BE)
    with pytest.raises(InputError, match="no bone of the rig lies inside"):
        rig_field(mesh, far, W)


def test_weights_shape_mismatch_is_an_error(knight):
    mesh, sk, W = knight
    with pytest.raises(InputError, match="expected"):
        rig_field(mesh, sk, W[:, :-1])
    with pytest.raises(InputError, match="expected"):
        rig_field(mesh, sk, W[:-3])
    bad = W.copy()
    bad[0, 0] = np.nan
    with pytest.raises(InputError, match="NaN"):
        rig_field(mesh, sk, bad)


def test_outputs_round_trip(tmp_path, knight):
    mesh, sk, W = knight
    res = rig_field(mesh, sk, W)
    written = write_field_outputs(tmp_path, res)
    assert {p.name for p in written} == {"field.rawfield", "singularities.sings", "weights.dmat"}
    first = (tmp_path / "field.rawfield").read_text().splitlines()[0]
    assert first == f"4 {mesh.n_faces}"
    raw = read_rawfield(tmp_path / "field.rawfield")
    assert raw.shape == (mesh.n_faces, 4, 3)
    assert np.allclose(raw, res.raw, rtol=1e-10, atol=1e-12)
    assert np.allclose(raw[:, 2], -raw[:, 0], atol=1e-12)  # u v -u -v (counter-clockwise)
    assert np.allclose(raw[:, 3], -raw[:, 1], atol=1e-12)
    N, verts, idx = read_singularities(tmp_path / "singularities.sings")
    assert N == 4 and np.array_equal(verts, res.sings.vertices) and np.array_equal(idx, res.sings.indices)
    assert idx.sum() == 4 * mesh.euler_characteristic
    from rigkit.io import read_dmat

    assert np.allclose(read_dmat(tmp_path / "weights.dmat"), W)
    assert not list(tmp_path.glob(".*part"))


def test_reads_directional_reference_rawfield(data_dir):
    """Our reader parses the raw field shipped with Directional (same format we write)."""
    from rigkit.io import read_mesh

    raw = read_rawfield(data_dir / "meshes" / "polyvector" / "horsers.rawfield")
    mesh = read_mesh(data_dir / "meshes" / "polyvector" / "horsers.off")
    assert raw.shape == (mesh.n_faces, 4, 3)
    # tangent vectors: no normal component
    assert np.abs(np.einsum("fkj,fj->fk", raw, mesh.face_normals)).max() < 1e-4 * np.abs(raw).max()
