"""Properties of the PolyVector energies and their solve."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core import InputError, Skeleton
from rigkit.field import FieldParams, rig_field
from rigkit.field.polyvector import ccw_vectors, energies, polyvector_roots

from .conftest import grid_strip, open_cylinder

RNG = np.random.default_rng(7)


def test_alignment_distance_is_the_distance_to_the_affine_set():
    """|P(v)|^2 / (1 + |v|^4) equals min over the set {P(v) = 0}, found by least squares."""
    for _ in range(20):
        x0, x2 = RNG.normal(size=2) + 1j * RNG.normal(size=2)
        v = np.exp(1j * RNG.uniform(0, 2 * np.pi)) * RNG.uniform(0.5, 2.0)
        # points of S: X2 = t free, X0 = -v^4 - v^2 t; minimise |x0 - X0|^2 + |x2 - t|^2 over t
        b = np.array([x0 + v**4, x2])
        # residual (x0 + v^4 + v^2 t, x2 - t) = b - A' t with A' = (-v^2, 1)
        t = np.linalg.lstsq(np.array([[-(v**2)], [1.0]]), b, rcond=None)[0][0]
        d2 = abs(x0 - (-(v**4) - v**2 * t)) ** 2 + abs(x2 - t) ** 2
        formula = abs(v**4 + x2 * v**2 + x0) ** 2 / (1 + abs(v) ** 4)
        assert d2 == pytest.approx(formula, rel=1e-10, abs=1e-12)


def test_roots_round_trip():
    u = RNG.normal(size=50) + 1j * RNG.normal(size=50)
    w = RNG.normal(size=50) + 1j * RNG.normal(size=50)
    X2, X0 = -(u**2 + w**2), u**2 * w**2
    a, b = polyvector_roots(X0, X2)
    for k in range(50):
        got = np.sort_complex(np.array([a[k], -a[k], b[k], -b[k]]))
        want = np.sort_complex(np.array([u[k], -u[k], w[k], -w[k]]))
        assert np.allclose(got, want, atol=1e-9)
    Z = ccw_vectors(a, b)
    assert (np.diff(np.angle(Z), axis=1) >= 0).all()


def _two_bone_rig(p0, p1, p2):
    return Skeleton(np.array([p0, p1, p2], float), np.array([[0, 1], [1, 2]]))


def _balanced_weights(V, axis, lo, hi):
    """Two bones sharing the load, gap between the weights <= 0.5 (dominance >= 0.5)."""
    t = (V[:, axis] - lo) / (hi - lo)
    w0 = 0.75 - 0.5 * t
    return np.stack([w0, 1 - w0], axis=1)


@pytest.mark.parametrize("kind", ["strip", "cylinder"])
def test_developable_surface_gives_the_parallel_bone_field(kind):
    if kind == "strip":
        mesh = grid_strip()
        sk = _two_bone_rig([0.2, 0.5, 0.0], [2.0, 0.5, 0.0], [3.8, 0.5, 0.0])  # along x, in the plane
        W = _balanced_weights(mesh.V, 0, 0.0, 4.0)
        along = np.array([1.0, 0.0, 0.0])
    else:
        mesh = open_cylinder()
        sk = _two_bone_rig([0, 0, 0.1], [0, 0, 1.5], [0, 0, 2.9])  # the axis
        W = _balanced_weights(mesh.V, 2, 0.0, 3.0)
        along = np.array([0.0, 0.0, 1.0])
    res = rig_field(mesh, sk, W)
    assert res.info.alignment_active
    assert res.topology.n_boundary_edges > 0
    E = res.energies
    assert E["smoothness"] < 1e-10
    assert E["alignment"] < 1e-10
    assert E["orthogonality"] < 1e-10
    # every face holds +-along and +-(n x along), unit length
    raw = res.raw
    cross = np.cross(res.frames.N, along)
    for target in (along, cross):
        dots = np.abs(np.einsum("fkj,j->fk", raw, target) if target.ndim == 1 else np.einsum("fkj,fj->fk", raw, target))
        assert np.allclose(dots.max(axis=1), 1.0, atol=1e-6)
    assert np.allclose(np.linalg.norm(raw, axis=2), 1.0, atol=1e-6)
    assert res.sings.count == 0


def test_solution_minimises_the_energy(knight):
    """Random perturbations never lower the weighted energy (checks the assembly against the definitions)."""
    mesh, sk, W = knight
    res = rig_field(mesh, sk, W)
    p = res.params
    t = res.topology
    from rigkit.field.frames import edge_vectors_in_frames

    Vs = res.scale * (mesh.V - mesh.V.min(0))
    ef, eg = edge_vectors_in_frames(Vs, res.frames, t)
    from rigkit.field.confidence import bone_confidence

    sks = Skeleton(res.scale * (sk.C - mesh.V.min(0)), sk.BE)
    v, Wf, c = bone_confidence(res.frames, mesh.F, sks, W)
    kappa = c * Wf * res.frames.area[:, None]
    diam = (res.frames.area[t.EF[:, 0]] + res.frames.area[t.EF[:, 1]]) / 3

    def total(X0, X2):
        e = energies(X0, X2, area=res.frames.area, v=v, kappa=kappa, EF=t.EF, ef=ef, eg=eg, diam=diam)
        return p.lambda_align * e["alignment"] + p.lambda_smooth * e["smoothness"] + p.lambda_orth * e["orthogonality"]

    e0 = total(res.X0, res.X2)
    assert e0 == pytest.approx(res.energies["total"], rel=1e-12)
    m = mesh.n_faces
    for scale in (1e-2, 1e-4):
        for _ in range(5):
            d0 = scale * (RNG.normal(size=m) + 1j * RNG.normal(size=m))
            d2 = scale * (RNG.normal(size=m) + 1j * RNG.normal(size=m))
            assert total(res.X0 + d0, res.X2 + d2) > e0
    # and the first-order change vanishes: E(x + d) - E(x) is quadratic in d
    d0 = 1e-3 * (RNG.normal(size=m) + 1j * RNG.normal(size=m))
    d2 = 1e-3 * (RNG.normal(size=m) + 1j * RNG.normal(size=m))
    up, down = total(res.X0 + d0, res.X2 + d2) - e0, total(res.X0 - d0, res.X2 - d2) - e0
    assert abs(up - down) < 1e-6 * (up + down)


def test_rotating_mesh_and_rig_rotates_the_field(knight):
    mesh, sk, W = knight
    res = rig_field(mesh, sk, W)
    q, _ = np.linalg.qr(RNG.normal(size=(3, 3)))
    R = q * np.sign(np.linalg.det(q))
    from rigkit.core import Mesh

    m2 = Mesh(mesh.V @ R.T + [3.0, -1.0, 2.0], mesh.F)
    s2 = Skeleton(sk.C @ R.T + [3.0, -1.0, 2.0], sk.BE)
    res2 = rig_field(m2, s2, W)
    # same complex coefficients in the rotated frames, rotated 3D vectors
    assert np.allclose(res2.X0, res.X0, atol=1e-7)
    assert np.allclose(res2.X2, res.X2, atol=1e-7)
    assert np.allclose(res2.raw, res.raw @ R.T, atol=1e-7)
    # energies scale with the area, i.e. with the square of the unit-cube factor
    for k in ("alignment", "smoothness", "orthogonality", "total"):
        assert res2.energies[k] / res2.scale**2 == pytest.approx(res.energies[k] / res.scale**2, rel=1e-7)
    assert np.array_equal(res2.sings.vertices, res.sings.vertices)
    # a rotation that keeps the bounding box extents keeps the energies themselves
    P = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    res3 = rig_field(Mesh(mesh.V @ P.T, mesh.F), Skeleton(sk.C @ P.T, sk.BE), W)
    for k in ("alignment", "smoothness", "orthogonality"):
        assert res3.energies[k] == pytest.approx(res.energies[k], rel=1e-7)


def test_all_zero_confidence_falls_back_to_smoothness_and_orthogonality(knight):
    mesh, sk, _ = knight
    W = np.zeros((mesh.n_vertices, sk.n_bones))
    W[:, 0] = 1.0  # one bone owns every face: dominance 0, so no confidence anywhere
    res = rig_field(mesh, sk, W)
    assert not res.info.alignment_active
    st = res.to_dict()
    assert st["alignment_active"] is False and "no alignment" in st["note"]
    assert st["faces_with_confidence"] == 0
    assert np.isfinite(res.raw).all() and np.isfinite(list(res.energies.values())).all()
    assert np.all(res.X2 == 0)
    assert np.sum(res.frames.area * np.abs(res.X0) ** 2) == pytest.approx(res.frames.area.sum())
    assert res.energies["alignment"] == 0.0
    assert res.sings.index_sum == mesh.euler_characteristic
    # the fallback field is the smoothest: its smoothness beats the rig-guided field's X0
    guided = rig_field(mesh, sk, knight[2])
    nrm = np.sum(guided.frames.area * np.abs(guided.X0) ** 2) / guided.frames.area.sum()
    from rigkit.field.frames import edge_vectors_in_frames

    t = res.topology
    ef, eg = edge_vectors_in_frames(res.scale * (mesh.V - mesh.V.min(0)), res.frames, t)
    diam = (res.frames.area[t.EF[:, 0]] + res.frames.area[t.EF[:, 1]]) / 3

    def s4(X0):
        return np.sum(diam * np.abs(X0[t.EF[:, 0]] * np.conj(ef) ** 4 - X0[t.EF[:, 1]] * np.conj(eg) ** 4) ** 2)

    assert s4(res.X0) <= s4(guided.X0) / nrm + 1e-12


@pytest.mark.parametrize("lams", [(1, 0, 0), (0, 1, 0), (0.999, 0.0005, 0.0005), (0.0005, 0.999, 0.0005),
                                  (0.0005, 0.0005, 0.999), (1, 1, 0), (1, 0, 1), (0, 1, 1)])
def test_weight_triples_give_defined_fields(knight, lams):
    mesh, sk, W = knight
    res = rig_field(mesh, sk, W, FieldParams(*lams))
    assert np.isfinite(res.raw).all()
    assert all(np.isfinite(v) for v in res.energies.values())
    assert res.sings.index_sum == mesh.euler_characteristic
    assert res.info.mode == ("eigen" if lams[0] == 0 else "linear")


def test_alignment_only_gives_the_least_norm_bone_cross(knight):
    """With only alignment every constrained face sits on its set S; one bone -> orthogonal cross (v, iv/sqrt2)."""
    mesh, sk, W = knight
    res = rig_field(mesh, sk, W, FieldParams(1, 0, 0))
    assert res.energies["alignment"] < 1e-9 * mesh.n_faces
    # faces with no confidence are undetermined: zero coefficients, counted
    free = res.confidence.max(axis=1) == 0
    assert res.faces_undetermined == int(free.sum())
    assert np.allclose(res.X0[free], 0, atol=1e-12) and np.allclose(res.X2[free], 0, atol=1e-12)


@pytest.mark.parametrize("lams,msg", [((0, 0, 1), "nothing constrains X0"), ((0, 0, 0), "all zero"),
                                      ((-1, 1, 1), "non-negative"), ((np.nan, 1, 1), "non-negative")])
def test_weight_triples_with_clear_errors(knight, lams, msg):
    mesh, sk, W = knight
    with pytest.raises(InputError, match=msg):
        rig_field(mesh, sk, W, FieldParams(*lams))


def test_alignment_only_with_zero_confidence_is_an_error(knight):
    mesh, sk, _ = knight
    W = np.zeros((mesh.n_vertices, sk.n_bones))
    W[:, 1] = 1.0
    with pytest.raises(InputError, match="every bone confidence is zero"):
        rig_field(mesh, sk, W, FieldParams(1, 0, 0))


def test_presets():
    assert FieldParams.preset("default") == FieldParams()
    assert FieldParams.preset("smoothness").lambda_smooth == 0.999
    with pytest.raises(InputError, match="unknown preset"):
        FieldParams.preset("fancy")


def test_lower_triangle_hermitian_factor_and_graph_order():
    """The solver path the field uses: AMD order of a graph, Hermitian factor from the lower triangle."""
    import scipy.sparse as sp

    from rigkit.core.solvers import factorize_hermitian_lower, graph_fill_reducing_order

    rng = np.random.default_rng(11)
    n = 60
    i, j = rng.integers(0, n, 200), rng.integers(0, n, 200)
    order = graph_fill_reducing_order(i, j, n)
    assert np.array_equal(np.sort(order), np.arange(n))
    keep = i != j
    vals = rng.normal(size=keep.sum()) + 1j * rng.normal(size=keep.sum())
    A = sp.coo_matrix((vals, (i[keep], j[keep])), shape=(n, n)).tocsc()
    A = A + A.conj().T
    A = A + sp.diags(np.abs(A).sum(axis=1).A1 + 1.0)  # Hermitian, diagonally dominant
    A = A[order][:, order].tocsc()
    b = rng.normal(size=n) + 1j * rng.normal(size=n)
    x = factorize_hermitian_lower(sp.tril(A, format="csc")).solve(b)
    assert np.allclose(A @ x, b, atol=1e-10)
    assert np.allclose(x, np.linalg.solve(A.toarray(), b), atol=1e-10)


@pytest.mark.parametrize("kw,param", [({"lambda_align": -0.1}, "lambda_align"), ({"lambda_smooth": np.inf}, "lambda_smooth"),
                                      ({"lambda_orth": "high"}, "lambda_orth"), ({"lambda_orth": True}, "lambda_orth")])
def test_field_params_errors_name_the_parameter(kw, param):
    from rigkit.core.params import ParamError

    with pytest.raises(ParamError) as err:
        FieldParams(**kw)
    assert err.value.param == param and str(err.value).startswith(f"{param}: ")
    with pytest.raises(ParamError) as err:
        FieldParams.preset("fancy")
    assert err.value.param == "preset"


def test_field_params_are_frozen_and_replaced_through_one_path():
    import dataclasses

    p = FieldParams.preset("alignment")
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.lambda_align = 0.1
    q = p.replace(lambda_smooth=1, lambda_orth=None)
    assert (q.lambda_align, q.lambda_smooth, q.lambda_orth) == (0.999, 1.0, 0.0005)
    assert isinstance(q.lambda_smooth, float) and p.lambda_smooth == 0.0005
    assert FieldParams.from_dict(q.to_dict()) == q


def test_solve_info_reports_the_regulariser_and_the_eigenvalue(knight):
    from rigkit.field.polyvector import REGULARISER

    mesh, sk, W = knight
    lin = rig_field(mesh, sk, W, FieldParams(0.5, 0.25, 0.25))
    assert lin.info.mode == "linear" and lin.info.eigenvalue is None
    assert lin.info.regulariser == pytest.approx(REGULARISER * 1.0)
    eig = rig_field(mesh, sk, W, FieldParams(0, 2, 1))
    assert eig.info.mode == "eigen" and eig.info.regulariser == pytest.approx(REGULARISER * 3.0)
    # the eigenvalue is lambda_smooth times the smoothness of the area-normalised X0 (X2 = 0)
    assert eig.info.eigenvalue == pytest.approx(2 * eig.energies["smoothness"] / eig.frames.area.sum(), rel=1e-6)


def test_frames_map_tangent_vectors_both_ways(knight):
    from rigkit.field.frames import face_frames

    mesh = knight[0]
    fr = face_frames(mesh.V, mesh.F)
    z = RNG.normal(size=(mesh.n_faces, 2)) @ np.array([1.0, 1j])
    T = fr.to_3d(z)
    assert np.allclose(np.einsum("ij,ij->i", T, fr.N), 0, atol=1e-12)  # tangent
    assert np.allclose(fr.to_complex(T), z, atol=1e-12)
    Z = np.stack([z, 1j * z], axis=1)
    assert np.allclose(fr.to_complex(fr.to_3d(Z) + 5.0 * fr.N[:, None, :]), Z, atol=1e-12)  # normal part dropped
    # i z is z turned a quarter counter-clockwise about the normal: N x T
    assert np.allclose(fr.to_3d(1j * z), np.cross(fr.N, T), atol=1e-12)
