"""The quad mesher end to end: topology and geometry guarantees, field alignment, input errors."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core import Mesh
from rigkit.core.errors import InputError
from rigkit.field.quad import QuadParams, quad_mesh
from rigkit.field.quad.base import polygon_defects
from tests.field.quad.conftest import capsule


def check_valid(q, target, tol=0.05):
    """What every output must be: pure quad, closed, manifold, no doublet, no inverted quad, about target quads."""
    s = q.stats
    assert q.QF.shape[1] == 4
    d = polygon_defects(q.QF, len(q.V))
    assert d["open_edges"] == d["duplicate_edges"] == d["pinched_vertices"] == 0
    assert s["closed_manifold"] and s["inverted_quads"] == 0 and s["valence_2"] == 0
    assert s["scaled_jacobian_min"] > 0
    assert abs(s["quads"] / target - 1) <= tol, s["quads"]
    # every vertex is used and the Euler characteristic is the input's (sphere: 2)
    assert np.array_equal(np.unique(q.QF), np.arange(len(q.V)))
    E = len(q.QF) * 2
    assert len(q.V) - E + len(q.QF) == 2
    assert np.isfinite(q.V).all()


def tube_deviation(q, zmax):
    """Degrees between each side on the tube part (|z| < zmax) and the nearer of axis and circumference."""
    X, QF = q.V, q.QF
    a, b = QF.ravel(), np.roll(QF, -1, 1).ravel()
    mid, d = 0.5 * (X[a] + X[b]), X[b] - X[a]
    sel = np.abs(mid[:, 2]) < zmax
    ang = np.degrees(np.arccos(np.clip(np.abs(d[sel, 2]) / np.linalg.norm(d[sel], axis=1), 0, 1)))
    return np.minimum(ang, 90 - ang)


@pytest.mark.parametrize("target", [600, 1500])
def test_capsule_quads_follow_the_tube(capsule_case, target):
    mesh, _, field = capsule_case
    q = quad_mesh(mesh, field.raw, QuadParams(faces=target))
    check_valid(q, target)
    dev = tube_deviation(q, zmax=0.6)  # away from the caps (the tube is |z| < 0.75)
    assert dev.mean() < 3.0 and np.percentile(dev, 90) < 6.0
    # the field decides: the same mesher with the field turned 45 degrees gives quads 45 degrees off the axis
    N = np.cross(mesh.V[mesh.F[:, 1]] - mesh.V[mesh.F[:, 0]], mesh.V[mesh.F[:, 2]] - mesh.V[mesh.F[:, 0]])
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    u = field.raw[:, 0]
    turned = (u + np.cross(N, u)) / np.sqrt(2)
    q45 = quad_mesh(mesh, np.stack([turned, np.cross(N, turned)], 1), QuadParams(faces=target))
    check_valid(q45, target)
    assert tube_deviation(q45, zmax=0.6).mean() > 30.0


def test_irregular_vertices_sit_at_the_field_singularities(capsule_case):
    mesh, _, field = capsule_case
    q = quad_mesh(mesh, field.raw, QuadParams(faces=1500))
    X, QF = q.V, q.QF
    val = np.bincount(np.concatenate([QF.ravel(), np.roll(QF, -1, 1).ravel()]), minlength=len(X)) // 2
    irregular = X[val != 4]
    sing = mesh.V[field.sings.vertices]
    # the capsule's field has its singularities on the caps; so do the irregular vertices, nearly all
    assert (np.abs(sing[:, 2]) > 0.75).all()
    assert np.mean(np.abs(irregular[:, 2]) > 0.6) > 0.8
    # and every singularity has an irregular vertex near it (within two quad edges)
    edge = np.linalg.norm(X[QF[:, 1]] - X[QF[:, 0]], axis=1).mean()
    dist = np.linalg.norm(sing[:, None] - irregular[None], axis=2).min(1)
    assert (dist < 2.5 * edge).all()


def test_edge_length_target_sets_the_size(capsule_case):
    mesh, _, field = capsule_case
    q = quad_mesh(mesh, field.raw, QuadParams(faces=0, edge_length=0.06))
    X, QF = q.V, q.QF
    mean_edge = np.linalg.norm(X[QF] - X[np.roll(QF, -1, 1)], axis=2).mean()
    assert 0.06 * 0.85 < mean_edge < 0.06 * 1.15
    check_valid(q, q.stats["quads"])


def test_result_mesh_keeps_quads_for_obj(capsule_case, tmp_path):
    from rigkit.io import read_mesh, write_mesh

    mesh, _, field = capsule_case
    q = quad_mesh(mesh, field.raw, QuadParams(faces=600))
    m = q.mesh()
    assert m.n_faces == 2 * len(q.QF)
    write_mesh(tmp_path / "q.obj", m)
    back = read_mesh(tmp_path / "q.obj")
    assert len(back.polygons) == len(q.QF) and all(len(p) == 4 for p in back.polygons)
    assert np.allclose(back.V, q.V, atol=1e-5)


def test_a_field_of_another_mesh_is_refused(capsule_case):
    mesh, _, field = capsule_case
    with pytest.raises(InputError, match="field has 10 faces but the mesh has"):
        quad_mesh(mesh, field.raw[:10], field_source="f.rawfield")
    bad = field.raw.copy()
    bad[3] = 0
    with pytest.raises(InputError, match="zero at face 3"):
        quad_mesh(mesh, bad)
    bad[3] = np.nan
    with pytest.raises(InputError, match="non-finite"):
        quad_mesh(mesh, bad)


def test_open_and_multi_component_meshes_are_refused(capsule_case):
    mesh, _, field = capsule_case
    with pytest.raises(InputError, match="not closed"):
        quad_mesh(Mesh(mesh.V, mesh.F[1:]), field.raw[1:])
    n = len(mesh.V)
    two = Mesh(np.vstack([mesh.V, mesh.V + [2.0, 0, 0]]), np.vstack([mesh.F, mesh.F + n]))
    with pytest.raises(InputError, match="2 connected components"):
        quad_mesh(two, np.concatenate([field.raw, field.raw]))


def test_params_are_checked():
    from rigkit.core.params import ParamError

    with pytest.raises(ParamError, match="faces"):
        QuadParams(faces=0, edge_length=0)
    with pytest.raises(ParamError, match="faces"):
        QuadParams(faces=10)
    with pytest.raises(ParamError, match="tolerance"):
        QuadParams(tolerance=0.9)
    with pytest.raises(ParamError, match="pure_quad"):
        QuadParams(pure_quad="subdivide")


def test_both_ways_to_pure_quads_are_valid(capsule_case):
    """The T-join cuts a few strips; the global split (default) makes every extracted face 3-5 quads."""
    mesh, _, field = capsule_case
    t = quad_mesh(mesh, field.raw, QuadParams(faces=1500, pure_quad="tjoin"))
    check_valid(t, 1500)
    assert t.strips > 0 and 0 < t.strip_quads < 0.5 * len(t.QF)
    # no global split: the extracted quads are (nearly all) output quads, about as many as the output
    assert t.coarse_quads > 0.5 * len(t.QF)
    s = quad_mesh(mesh, field.raw, QuadParams(faces=1500))
    check_valid(s, 1500)
    assert s.strips == 0
    assert 4 * s.coarse_quads + 3 * s.coarse_triangles + 5 * s.coarse_pentagons == len(s.QF)


def test_coarse_input_is_subdivided_first():
    from rigkit.field import compute_rig_field
    from tests.field.quad.conftest import two_bone_rig

    mesh = capsule(rings=12, sides=12, remesh=False)  # 122 vertices: too few for 800 quads
    field = compute_rig_field(mesh, two_bone_rig(), skinning="heat")
    q = quad_mesh(mesh, field.raw, QuadParams(faces=800))
    assert q.subdivided >= 1
    check_valid(q, 800)


def test_relaxation_squares_the_quads_and_turns_them_onto_the_field(capsule_case):
    """``relax``: squaring lowers the corner deviation; turning the squares onto the field lowers the quads' deviation from it."""
    mesh, _, field = capsule_case
    runs = {}
    r = QuadParams().relax
    for relax, align in ((0, 0.0), (r, 0.0), (r, 1.0)):
        q = quad_mesh(mesh, field.raw, QuadParams(faces=600, relax=relax, relax_align=align))
        check_valid(q, 600)
        runs[relax, align] = q.stats
    assert runs[r, 0.0]["angle_deviation_mean_deg"] < 0.9 * runs[0, 0.0]["angle_deviation_mean_deg"]
    assert runs[r, 1.0]["field_deviation_mean_deg"] < runs[r, 0.0]["field_deviation_mean_deg"]


def plane_grid(k: int, shear: float):
    """A (k x k)-quad grid in the plane z = 0, x sheared by ``shear * y``."""
    i, j = np.meshgrid(np.arange(k + 1.0), np.arange(k + 1.0), indexing="ij")
    X = np.c_[(i + shear * j).ravel(), j.ravel(), np.zeros(i.size)]
    v = (np.arange(k)[:, None] * (k + 1) + np.arange(k)[None]).ravel()
    return X, np.c_[v, v + k + 1, v + k + 2, v + 1]


def test_the_relaxations_global_step_squares_a_sheared_grid_at_once():
    """``SquareSolve``: a square grid is a fixed point (up to the damping's pull, nothing to pull); a grid sheared
    to 63-degree corners (26.6 degrees off) is within half a degree after five steps, every quad at once. Five steps
    to the mean of the quads' squares (the Jacobi step of the same fit, what the relaxation did before) leave it
    18.6 degrees off: the correction spreads one ring per step."""
    from rigkit.field.quad.metrics import corner_measures
    from rigkit.field.quad.relax import SquareSolve, square_offsets

    X, QF = plane_grid(10, 0.0)
    N = np.tile([0.0, 0.0, 1.0], (len(X), 1))
    solver = SquareSolve(QF, len(X))
    assert np.abs(solver.step(X, N, square_offsets(X, QF, None, None, None, 0.0)) - X).max() < 1e-9
    X0, _ = plane_grid(10, 0.5)
    X, J = X0, X0
    count = np.bincount(QF.ravel())[:, None]
    for _ in range(5):
        X = solver.step(X, N, square_offsets(X, QF, None, None, None, 0.0))
        T = J[QF].mean(axis=1)[:, None] + square_offsets(J, QF, None, None, None, 0.0)
        J = np.stack([np.bincount(QF.ravel(), weights=T[..., k].ravel()) for k in range(3)], axis=1) / count
    dev = [np.abs(corner_measures(Y, QF)[0] - 90).mean() for Y in (X0, X, J)]
    assert dev[0] > 26.0 and dev[1] < 0.5 and dev[2] > 15.0
    assert np.abs(X[:, 2]).max() < 1e-12  # tangential: the grid stays in its plane


def test_joint_zone_turns_the_quads_onto_the_field_only_where_the_skin_blends(capsule_case):
    """``joint_zone``: 0 on the capsule's rigid ends, 1 at its joint; a zone of zeros only squares the quads
    (the same mesh as ``relax_align = 0``), a zone of ones is ``relax_align`` everywhere; a bad zone is refused."""
    from rigkit.field.quad.relax import joint_zone

    mesh, _, field = capsule_case
    zone = joint_zone(mesh.F, field.W)
    z = mesh.V[mesh.F].mean(axis=1)[:, 2]
    assert zone[np.abs(z) > 0.8].max() == 0.0 and zone[np.abs(z) < 0.05].min() == 1.0
    p = QuadParams(faces=600)
    zero = quad_mesh(mesh, field.raw, p, joint_zone=np.zeros(len(mesh.F)))
    square = quad_mesh(mesh, field.raw, p.replace(relax_align=0.0))
    assert np.array_equal(zero.V, square.V) and np.array_equal(zero.QF, square.QF)
    one = quad_mesh(mesh, field.raw, p, joint_zone=np.ones(len(mesh.F)))
    plain = quad_mesh(mesh, field.raw, p)
    assert np.array_equal(one.V, plain.V)
    assert not np.array_equal(zero.V, plain.V)  # the turn does something here
    part = quad_mesh(mesh, field.raw, p, joint_zone=zone)
    check_valid(part, 600)
    with pytest.raises(InputError, match="in \\[0, 1\\]"):
        quad_mesh(mesh, field.raw, p, joint_zone=np.full(len(mesh.F), 2.0))
    with pytest.raises(InputError, match="one value per face"):
        quad_mesh(mesh, field.raw, p, joint_zone=zone[1:])


def test_smoothing_keeps_the_input_covered(capsule_case):
    """``keep_detail``: no smoothing or relaxation step leaves an input vertex farther than that many quad edges
    from the quad mesh (or farther than it was), where no quad was folded."""
    from rigkit.core.topology import fan_triangulate
    from rigkit.field.quad.metrics import closest_points, corner_measures, surface_normals_at
    from rigkit.field.quad.pipeline import smooth_on_surface

    mesh, _, field = capsule_case
    V, F = mesh.V, mesh.F
    raw = quad_mesh(mesh, field.raw, QuadParams(faces=600, smoothing=0, relax=0, keep_detail=0))
    X0, QF = raw.V, raw.QF
    assert corner_measures(X0, QF, surface_normals_at(V, F, X0, QF))[1].min() > 0.05  # nothing exempt
    T, _ = fan_triangulate(QF)
    h = np.linalg.norm(X0[QF] - X0[np.roll(QF, -1, axis=1)], axis=2).mean()
    before = np.sqrt(closest_points(X0, T, V)[0])
    for detail in (0.1, 0.4):
        X = smooth_on_surface(X0, QF, V, F, 10, relax=30, align=0.5, raw=field.raw, detail=detail)
        after = np.sqrt(closest_points(X, T, V)[0])
        assert (after <= np.maximum(before, detail * h) * (1 + 1e-6)).all()
        assert np.abs(X - X0).max() > 0.05 * h  # and it did smooth


def test_bumps_below_the_detail_guard_do_not_spoil_the_quads():
    """Bumps a quad cannot resolve (0.17 quad edges high) leave the corners as square as on the smooth capsule.

    The tip snap moves quad vertices onto such bumps; held there for the relaxation they took the corner
    deviation from 4.7 to 7.4 degrees (smooth capsule: 5.5; at relax_align 0.5). Now 5.3 against 6.2."""
    from rigkit.core.operators import vertex_normals
    from rigkit.field import compute_rig_field
    from tests.field.quad.conftest import two_bone_rig

    smooth = capsule(sides=80, rings=80)
    P = smooth.V
    bump = 0.012 * np.sin(2 * np.pi * P[:, 0] / 0.06) * np.sin(2 * np.pi * P[:, 1] / 0.06) * np.sin(
        2 * np.pi * P[:, 2] / 0.06 + 0.3)
    bumpy = Mesh(P + bump[:, None] * vertex_normals(P, smooth.F), smooth.F)
    dev = {}
    for name, mesh in (("smooth", smooth), ("bumpy", bumpy)):
        q = quad_mesh(mesh, compute_rig_field(mesh, two_bone_rig(), skinning="heat").raw, QuadParams(faces=600))
        check_valid(q, 600)
        dev[name] = q.stats["angle_deviation_mean_deg"]
    assert dev["bumpy"] < 1.1 * dev["smooth"], dev


def test_a_missed_part_makes_it_retry_and_keep_the_least_wrong_try(capsule_case, monkeypatch):
    """With every input vertex counted as missed (``MISSED_EDGES = 0``) the mesher retries at other spacings
    and keeps the try that covers the input best: never worse than without retries."""
    import rigkit.field.quad.pipeline as pipeline

    mesh, _, field = capsule_case
    p = QuadParams(faces=600)
    monkeypatch.setattr(pipeline, "MISSED_EDGES", float("inf"))
    once = quad_mesh(mesh, field.raw, p)
    monkeypatch.setattr(pipeline, "MISSED_EDGES", 0.0)
    retried = quad_mesh(mesh, field.raw, p)
    assert len(retried.calibration) > len(once.calibration)  # it did retry
    check_valid(retried, 600)
    assert pipeline.uncovered(retried.V, retried.QF, mesh.V) <= pipeline.uncovered(once.V, once.QF, mesh.V)


def test_keep_detail_keeps_the_hand_of_the_arm(arm):
    """On the arm at 2.5k quads the smoothing used to pull the quads off the hand's tip (Hausdorff 1.6 %)."""
    from rigkit.field import compute_rig_field

    mesh, skel, W = arm
    field = compute_rig_field(mesh, skel, W=W)
    on = quad_mesh(mesh, field.raw, QuadParams(faces=2500, thin_parts=0))  # the guard alone, on a uniform lattice
    off = quad_mesh(mesh, field.raw, QuadParams(faces=2500, thin_parts=0, keep_detail=0))
    check_valid(on, 2500)
    assert on.stats["hausdorff_rel"] < 0.7 * off.stats["hausdorff_rel"]


def test_thin_parts_get_cells_small_enough_to_keep_them():
    """``thin_parts``: the lattice is finer on a finger a uniform one cannot wrap (under two cells around it)."""
    from rigkit.field import compute_rig_field
    from tests.field.quad.conftest import ball_with_finger

    mesh, skel = ball_with_finger()
    field = compute_rig_field(mesh, skel, skinning="heat")
    runs = {tp: quad_mesh(mesh, field.raw, QuadParams(faces=600, thin_parts=tp)) for tp in (0.0, 2.4)}
    for q in runs.values():
        check_valid(q, 600)
    assert runs[2.4].stats["hausdorff_rel"] < 0.5 * runs[0.0].stats["hausdorff_rel"]

    def edge_lengths(q, on_finger):
        X, QF = q.V, q.QF
        sel = (X[QF].mean(axis=1)[:, 2] > 0.45) == on_finger
        return np.linalg.norm(X[QF[sel]] - X[np.roll(QF[sel], -1, axis=1)], axis=2).mean()

    q = runs[2.4]  # the split's edges are half the lattice's, which is at most 2.4 finger radii there
    assert edge_lengths(q, True) < 0.85 * edge_lengths(q, False)
    assert edge_lengths(q, True) < 1.15 * 2.4 * 0.05 / 2


def test_inscribed_radius_is_the_tube_radius_and_the_finger_radius(capsule_case):
    from rigkit.core.operators import vertex_normals
    from rigkit.field.quad.density import inscribed_radius
    from tests.field.quad.conftest import ball_with_finger

    mesh, _, _ = capsule_case
    r = inscribed_radius(mesh.V, vertex_normals(mesh.V, mesh.F), cap=1.0)
    tube = np.abs(mesh.V[:, 2]) < 0.6
    assert np.median(np.abs(r[tube] / 0.25 - 1)) < 0.05 and r.max() <= 1.0
    mesh, _ = ball_with_finger()
    r = inscribed_radius(mesh.V, vertex_normals(mesh.V, mesh.F), cap=1.0)
    finger = mesh.V[:, 2] > 0.5
    assert np.median(np.abs(r[finger] / 0.05 - 1)) < 0.1
    assert np.median(r[mesh.V[:, 2] < 0]) > 0.4  # the ball's far side: about the ball's radius


def test_reach_farthest_brings_in_a_spike_and_spoils_nothing(capsule_case):
    """An input vertex pulled 0.8 quad edges out of the capsule (a spike the quads cut off) is brought in: a quad
    vertex takes it; no input vertex ends farther than max(what it was, ``detail`` edges), no quad's smallest
    scaled Jacobian drops below min(SNAP_KEEP, what it was), and only a few quad vertices move."""
    from rigkit.core.topology import fan_triangulate
    from rigkit.field.quad.metrics import closest_points, corner_measures, mean_edge, surface_normals_at, surface_tree
    from rigkit.field.quad.pipeline import SNAP_KEEP, reach_farthest

    mesh, _, field = capsule_case
    q = quad_mesh(mesh, field.raw, QuadParams(faces=600))
    X0, QF = q.V, q.QF
    h = mean_edge(X0, QF)
    V, F = mesh.V.copy(), mesh.F
    j = int(np.argmax(V[:, 0] - np.abs(V[:, 2])))  # on the tube, halfway along
    V[j] += 0.8 * h * np.r_[V[j, :2], 0.0] / np.linalg.norm(V[j, :2])
    T, _ = fan_triangulate(QF)
    before = closest_points(X0, T, V)[0]
    assert int(np.argmax(before)) == j
    X = reach_farthest(X0, QF, V, F, surface_tree(V, F), detail=0.4)
    after = closest_points(X, T, V)[0]
    assert after[j] < 1e-20 and np.isclose(np.linalg.norm(X - V[j], axis=1).min(), 0.0)
    assert after.max() < 0.5 * before.max()
    assert (after <= np.maximum(before, (0.4 * h) ** 2) * (1 + 1e-6)).all()
    sj0 = corner_measures(X0, QF, surface_normals_at(V, F, X0, QF))[1].min(axis=1)
    sj1 = corner_measures(X, QF, surface_normals_at(V, F, X, QF))[1].min(axis=1)
    assert (sj1 >= np.minimum(SNAP_KEEP, sj0) - 1e-9).all()
    assert 0 < np.count_nonzero(np.any(X != X0, axis=1)) <= 10
