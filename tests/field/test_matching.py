"""Principal matching and singularity indices: Poincare-Hopf and agreement with libigl."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.field import rig_field
from rigkit.field.frames import edge_topology, edge_vectors_in_frames, face_frames
from rigkit.field.matching import orthogonal_cross, principal_matching, singularities


@pytest.mark.parametrize("name", ["arm", "knight", "eight"])
def test_index_sum_is_the_euler_characteristic(request, name):
    mesh, sk, W = request.getfixturevalue(name)
    res = rig_field(mesh, sk, W)
    assert res.sings.max_residual < 1e-6  # every vertex index is an integer multiple of 1/4
    assert res.sings.index_sum == mesh.euler_characteristic
    assert res.sings.index_sum == (2 if name != "eight" else -2)
    assert res.sings.count > 0
    assert np.all(res.sings.indices != 0)


def test_elephant_with_shipped_weights(data_dir):
    from rigkit.io import read_dmat, read_mesh, read_tgf

    d = data_dir / "rigs" / "elephant"
    mesh = read_mesh(d / "elephant.obj")
    res = rig_field(mesh, read_tgf(d / "elephant.tgf"), read_dmat(d / "elephant-weights.dmat"))
    assert res.sings.index_sum == 2
    assert res.bones_inside.sum() >= 20


def _halfedge_slot(F, f, a):
    """Local index k with F[f, k] == a (the edge k of face f starts at a)."""
    return np.argmax(F[f] == a[:, None], axis=1)


@pytest.mark.parametrize("name", ["arm", "eight"])
def test_matching_agrees_with_libigl(request, name):
    import igl

    mesh, sk, W = request.getfixturevalue(name)
    res = rig_field(mesh, sk, W)
    V, F = mesh.V, mesh.F
    topo = edge_topology(mesh)
    fr = face_frames(V, F)
    ef, eg = edge_vectors_in_frames(V, fr, topo)
    Z = orthogonal_cross(res.X0)  # the orthogonalised rig-guided field
    matching, effort = principal_matching(Z, topo.EF, ef, eg)
    interior = topo.used_vertex & ~topo.boundary_vertex
    ours = singularities(effort, topo.EV, topo.angle_defect, interior)
    PD1 = np.ascontiguousarray(fr.to_3d(Z[:, 0]))
    PD2 = np.ascontiguousarray(fr.to_3d(Z[:, 1]))
    Vc, Fc = np.ascontiguousarray(V), np.ascontiguousarray(F)
    mm = igl.cross_field_mismatch(Vc, Fc, PD1, PD2, True)
    f, g = topo.EF[:, 0], topo.EF[:, 1]
    kf = _halfedge_slot(F, f, topo.EV[:, 0])
    kg = _halfedge_slot(F, g, topo.EV[:, 1])
    # libigl's mismatch of face f across an edge is the quarter turns from f's PD1 to the
    # neighbour's: vector i of f goes to i + m of g, so libigl reads -m from f and +m from g
    assert np.array_equal(mm[f, kf] % 4, (-matching) % 4)
    assert np.array_equal(mm[g, kg] % 4, matching % 4)
    is_sing, index = igl.find_cross_field_singularities(Vc, Fc, mm)
    # libigl sums, around a vertex, the mismatch across the edge leaving it in each face
    # (-m for our f -> g edges starting there): our counter-clockwise index, modulo 4
    assert np.array_equal(np.flatnonzero(is_sing), ours.vertices)
    assert np.array_equal(index[ours.vertices], ours.indices % 4)
    assert ours.index_sum == mesh.euler_characteristic
