"""rigkit.datasets.face: synthetic actors (capture-session scans, actor-specific changes) and the toy face."""

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.datasets.face import (decimate_model, expression_units, make_synthetic_actor, make_toy_generic,
                                  make_varied_actor, unit_regions, write_toy_face)
from rigkit.face.files import load_ict, read_generic_dir, read_scans, read_target
from rigkit.face.pipeline import default_anchors
from rigkit.face.transfer import deformation_transfer


@pytest.fixture(scope="module")
def toy():
    return make_toy_generic()


def test_units_and_regions_of_the_toy(toy):
    g = toy.rig
    units = expression_units(g.names)
    assert [[g.names[i] for i in u] for u in units] == [["browUp_L", "browUp_R"], ["smile_L", "smile_R"],
                                                        ["jawOpen"], ["pucker"]]
    assert unit_regions(g, units).tolist() == [True, False, False, False]  # only the brows are upper face


def test_expression_scans_are_capture_session_like(toy):
    g = toy.rig
    a = make_synthetic_actor(toy, seed=7, n_scans=10, n_holdout=5, active=3)
    req = a.requested > 0
    W = a.weights
    assert req.shape == W.shape and (W[req] > 0).all()
    # requested expressions at strong weights, at most `active` shapes, every unit performed in some scan
    assert W[req].min() >= 0.6 * 0.85 - 1e-12 and W.max() <= 1.0
    assert req.sum(1).max() <= 3 and req.sum(1).min() >= 1
    for u in expression_units(g.names):
        assert req[:, u].any()
    # anything else is a weak unintended co-activation, at most one per scan
    extra = (W > 0) & ~req
    assert extra.sum(1).max() <= 1 and ((W[extra] >= 0.05) & (W[extra] <= 0.2)).all()
    # held-back scans perform units too (drawn at random): 1 to 3 requested shapes plus at most one weak extra
    H = a.holdout_weights
    assert H.shape == (5, g.n_shapes) and a.holdout_scans.shape == (5, g.n_vertices, 3)
    assert ((H > 0.2).sum(1) >= 1).all() and ((H > 0).sum(1) <= 3 + 1).all() and H.max() <= 1.0
    # the identity and the true shapes of a seed do not depend on the kind of scans
    b = make_synthetic_actor(toy, seed=7, n_scans=10, n_holdout=5, active=3, kind="mixes")
    assert np.array_equal(a.neutral, b.neutral) and np.array_equal(a.true_deltas, b.true_deltas)
    assert ((b.weights > 0).sum(1) == 3).all()
    with pytest.raises(InputError, match="kind"):
        make_synthetic_actor(toy, kind="nope")


def test_actor_changes_are_orthogonal_local_and_sized(toy):
    g = toy.rig
    a = make_synthetic_actor(toy, seed=3, n_scans=4, n_holdout=0, change=0.3)
    T, _ = deformation_transfer(g.neutral, g.deltas, a.neutral, g.F, fixed=default_anchors(g))
    C = a.true_deltas - T
    for i in range(g.n_shapes):
        assert abs(np.sum(C[i] * T[i])) < 1e-10 * np.sum(T[i] * T[i])  # no pure rescaling
        assert np.isclose(np.linalg.norm(C[i]), 0.3 * np.linalg.norm(T[i]))
        still = np.linalg.norm(T[i], axis=1) == 0
        assert np.abs(C[i][still]).max() == 0.0  # changes only where the shape moves


def test_toy_generic_is_a_symmetric_sheet_with_a_still_top_band(toy):
    g = toy.rig
    V = g.neutral
    # mirror x -> -x maps the sheet onto itself, and each _L shape onto its _R twin (x offset mirrored)
    order = np.lexsort((V[:, 1], V[:, 0]))
    mirror = np.lexsort((V[:, 1], -V[:, 0]))
    perm = np.empty(len(V), int)
    perm[order] = mirror
    assert np.allclose(V[perm] * [-1, 1, 1], V)
    for s in ("browUp", "smile"):
        L, R = g.deltas[g.index(s + "_L")], g.deltas[g.index(s + "_R")]
        assert np.allclose(L[perm] * [-1, 1, 1], R)
    assert np.abs(g.deltas[:, toy.rigid]).max() == 0.0 and len(toy.rigid) >= 3
    assert g.polygons is not None and len(g.F) == 2 * len(g.polygons)


def test_write_toy_face_round_trips_through_the_face_readers(tmp_path):
    out = write_toy_face(tmp_path / "toy")
    generic, combos = read_generic_dir(out / "generic")
    names, scans = read_scans(out / "scans", generic)
    target = read_target(out / "actor.obj", generic)
    a = make_synthetic_actor(make_toy_generic(), seed=3, n_scans=8, n_holdout=0, active=3)
    assert combos == {} and sorted(generic.names) == sorted(a.generic.names)
    assert names == [f"scan{j:02d}" for j in range(8)]
    assert np.allclose(scans, a.scans, atol=1e-5) and np.allclose(target.V, a.neutral, atol=1e-5)
    assert len(target.polygons) == len(a.generic.polygons)  # written as quads


def test_varied_actors_blind_and_session(toy):
    a = make_varied_actor(toy, seed=1, setup="blind", noise=0.0, n_scans=10, n_holdout=5)
    n_active = (a.weights > 0).sum(1)
    assert n_active.min() >= 2 and n_active.max() <= 5 and a.requested is None
    assert a.weights[a.weights > 0].min() >= 0.3 and a.weights.max() <= 1.0
    assert a.holdout_scans.shape[0] == 5
    # the true shapes are not the transferred ones scaled: per-shape scale, gain and offsets off the direction
    T, _ = deformation_transfer(toy.rig.neutral, toy.rig.deltas, a.neutral, toy.rig.F,
                                fixed=default_anchors(toy.rig))
    for i in range(toy.rig.n_shapes):
        c = np.sum(a.true_deltas[i] * T[i]) / np.sum(T[i] * T[i])
        assert np.linalg.norm(a.true_deltas[i] - c * T[i]) > 0.05 * np.linalg.norm(a.true_deltas[i])
    s = make_varied_actor(toy, seed=1, setup="session", noise=0.01, n_scans=10, n_holdout=5)
    req = s.requested > 0
    assert req.sum(1).min() >= 1 and req.sum(1).max() <= 2 and (s.weights[req] >= 0.6).all()
    extra = (s.weights > 0) & ~req
    assert extra.sum(1).max() <= 1 and (s.weights[extra] <= 0.25).all()
    # absolute noise: scans minus the exact poses have the requested standard deviation
    poses = np.einsum("bij,bnj->bni", s.rotations, s.neutral + np.tensordot(s.weights, s.true_deltas, axes=(1, 0)))
    assert abs(np.std(s.scans - poses - s.translations[:, None]) - 0.01) < 1e-3
    with pytest.raises(InputError):
        make_varied_actor(toy, setup="nope")


def test_decimated_ict_keeps_the_samples_of_every_shape(data_dir):
    m = load_ict(data_dir / "faces" / "ict" / "ict_skin_blendshapes.npz")
    d = decimate_model(m, 2000)
    g = d.rig
    assert len(g.F) <= 2000 and g.n_shapes == m.rig.n_shapes and len(d.rigid) > 10
    # every kept vertex is an original vertex with its own offsets
    idx = np.array([int(np.argmin(np.sum((m.rig.neutral - v) ** 2, axis=1))) for v in g.neutral[:50]])
    assert np.allclose(m.rig.neutral[idx], g.neutral[:50]) and np.allclose(m.rig.deltas[:, idx], g.deltas[:, :50])
    assert set(map(tuple, g.neutral[d.rigid].round(6))) <= set(map(tuple, m.rig.neutral[m.rigid].round(6)))
