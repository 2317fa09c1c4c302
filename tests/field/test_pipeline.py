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


def test_ray_winding_numbers_equal_the_solid_angle_sum(knight, eight):
    """The ray count for closed meshes agrees with the exact generalised winding number,
    also for rays that graze vertices (points sharing a vertex's y and z)."""
    from rigkit.field.pipeline import winding_numbers

    rng = np.random.default_rng(3)
    for mesh in (knight[0], eight[0]):
        lo, hi = mesh.V.min(0), mesh.V.max(0)
        Q = rng.uniform(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo), (40, 3))
        grazing = mesh.V[rng.choice(mesh.n_vertices, 10, replace=False)].copy()
        grazing[:, 0] = rng.uniform(lo[0], hi[0], 10)  # same y, z as a vertex: the ray hits it
        Q = np.concatenate([Q, grazing, mesh.V[:3]])  # and three points on the surface
        ray = winding_numbers(mesh.V, mesh.F, Q, closed=True)
        exact = winding_numbers(mesh.V, mesh.F, Q)
        assert np.allclose(ray, exact, atol=1e-9)
        assert np.allclose(ray[:50], np.rint(ray[:50]))  # off the surface: integers
        assert 0 < (ray[:40] > 0.5).sum() < 40


def test_edge_topology_against_a_dictionary_of_half_edges(eight):
    from rigkit.field.frames import edge_topology

    mesh = eight[0]
    topo = edge_topology(mesh)
    half = {}
    for f, tri in enumerate(mesh.F.tolist()):
        for k in range(3):
            half[(tri[k], tri[(k + 1) % 3])] = (f, 3 * f + k)
    want = sorted((a, b, half[(a, b)][0], half[(b, a)][0]) for (a, b) in half if a < b)
    got = sorted(map(tuple, np.concatenate([topo.EV, topo.EF], axis=1).tolist()))
    assert got == want
    # the half-edges: EH[:, 0] runs a -> b in EF[:, 0], EH[:, 1] runs b -> a in EF[:, 1]
    a_of = mesh.F.reshape(-1)
    b_of = mesh.F[:, [1, 2, 0]].reshape(-1)
    assert (a_of[topo.EH[:, 0]] == topo.EV[:, 0]).all() and (b_of[topo.EH[:, 0]] == topo.EV[:, 1]).all()
    assert (a_of[topo.EH[:, 1]] == topo.EV[:, 1]).all() and (b_of[topo.EH[:, 1]] == topo.EV[:, 0]).all()
    assert (topo.EH // 3 == topo.EF).all()
    assert topo.euler_characteristic == -2 and topo.is_closed
    assert np.isclose(topo.angle_defect.sum(), 2 * np.pi * topo.euler_characteristic)
