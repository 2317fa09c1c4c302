"""Bad input, outputs and the Directional file formats."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core import InputError, Mesh, Skeleton
from rigkit.field import rig_field, write_field_outputs
from rigkit.io.directional import read_rawfield, read_singularities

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


def test_bones_inside_counts_the_bones_whose_midpoint_is_inside(knight):
    """The inside check (winding number of bone midpoints): a bone moved outside is not counted."""
    mesh, sk, W = knight
    assert rig_field(mesh, sk, W).bones_inside.all()
    C = np.concatenate([sk.C, sk.C[[3]] + [3.0 * mesh.bbox_diagonal, 0, 0]])
    out = Skeleton(C, np.concatenate([sk.BE, [[3, 4]]]))  # from a joint inside to one far outside
    res = rig_field(mesh, out, np.concatenate([W, np.zeros((mesh.n_vertices, 1))], axis=1))
    assert res.bones_inside.tolist() == [True, True, True, False]
    assert res.to_dict()["bones_inside"] == 3


def test_stages_are_reported_and_timed(knight):
    """The one progress protocol: each stage's name reported as it starts, and timed under that name."""
    mesh, sk, W = knight
    seen = []
    res = rig_field(mesh, sk, W, progress=seen.append)
    stages = ["topology", "inside_check", "frames_confidence", "solve", "matching", "energies_output"]
    assert seen == stages
    assert list(res.timings) == stages and list(res.to_dict()["timings_s"]) == stages
    assert all(t >= 0 for t in res.timings.values())
    assert sum(res.timings.values()) <= res.time_field_s


def test_compute_rig_field_names_the_skinning_parameter(knight):
    from rigkit.core.params import ParamError
    from rigkit.field import compute_rig_field

    mesh, sk, W = knight
    with pytest.raises(ParamError, match="skinning: must be one of bbw, heat") as err:
        compute_rig_field(mesh, sk, skinning="lbs")
    assert err.value.param == "skinning"
    given = compute_rig_field(mesh, sk, W=W)
    assert given.weights_source == "given" and given.time_weights_s == 0.0


def test_compute_rig_field_computes_heat_weights(eight):
    from rigkit.field import compute_rig_field
    from rigkit.skinning import compute_weights

    mesh, sk, _ = eight
    seen = []
    res = compute_rig_field(mesh, sk, skinning="heat", progress=seen.append)
    assert res.weights_source == "heat" and res.time_weights_s > 0
    assert seen[0] == "weights" and seen[-6:] == ["topology", "inside_check", "frames_confidence", "solve",
                                                   "matching", "energies_output"]
    assert np.array_equal(res.W, compute_weights(mesh, sk, "heat").W)
    same = rig_field(mesh, sk, res.W)
    assert np.array_equal(same.X0, res.X0) and np.array_equal(same.X2, res.X2)


def test_figures_are_written_with_the_outputs(tmp_path, knight):
    mesh, sk, W = knight
    res = rig_field(mesh, sk, W)
    written = write_field_outputs(tmp_path / "new", res, figures={"a.png": b"\x89PNG-a", "b.png": b"\x89PNG-b"})
    assert [p.name for p in written] == ["field.rawfield", "singularities.sings", "weights.dmat", "a.png", "b.png"]
    assert (tmp_path / "new" / "b.png").read_bytes() == b"\x89PNG-b"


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
