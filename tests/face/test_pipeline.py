import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.face.combos import split_asymmetric, split_weights
from rigkit.face.pipeline import FaceParams, build_face_rig, fit_scans
from rigkit.datasets.face import make_synthetic_actor, make_varied_actor
from rigkit.face.blendshapes import GenericModel
from rigkit.face.metrics import blendshape_error, naive_copy


def rel(A, B):
    return np.linalg.norm(A - B) / np.linalg.norm(B)


@pytest.fixture(scope="module")
def ict_actor(ict):
    sel = np.arange(0, 53, 2)[:20]  # 20 ICT shapes (brows, cheeks, eyes, jaw, mouth)
    g = ict.rig.replace(deltas=ict.rig.deltas[sel], names=[ict.rig.names[i] for i in sel])
    model = GenericModel(g, ict.identity_deltas, ict.rigid)
    return make_synthetic_actor(model, seed=2, n_scans=16, n_holdout=0, active=5)


def test_refinement_moves_blendshapes_towards_the_true_ones_ict(ict_actor):
    a = ict_actor
    res = build_face_rig(a.generic, a.neutral, a.scans, FaceParams(iterations=2), rigid=a.rigid)
    naive = rel(a.generic.deltas, a.true_deltas)
    transfer = rel(res.prior_deltas, a.true_deltas)
    refined = rel(res.rig.deltas, a.true_deltas)
    assert refined < transfer < naive
    assert refined < 0.95 * transfer  # a real improvement, not rounding
    assert res.residuals[-1] < res.residuals[0]
    # the recovered head motion undoes the synthetic one (rig frame = R scan + t)
    Rt = np.einsum("bij,bjk->bik", res.rotations, a.rotations)
    assert np.abs(Rt - np.eye(3)).max() < 0.01


def test_refinement_on_the_toy_face_and_result_fields(toy):
    a = make_synthetic_actor(toy, seed=4, n_scans=10, n_holdout=0, active=3)
    res = build_face_rig(a.generic, a.neutral, a.scans, FaceParams(iterations=3))
    # the toy's shapes are separate bumps, so 10 scans pin them down well
    refined = rel(res.rig.deltas, a.true_deltas)
    assert refined < 0.5 * min(rel(res.prior_deltas, a.true_deltas), rel(a.generic.deltas, a.true_deltas))
    d = res.to_dict()
    assert len(d["fit_residual_rms"]) == res.iterations_run + 1
    assert set(d["scan_residual_rms"]) == set(res.scan_names)
    w = res.weights_dict()["scan0"]
    assert set(w) == {"weights", "rotation", "translation", "residual_rms"}
    assert set(w["weights"]) == set(a.generic.names)
    assert np.allclose(res.rig.neutral, a.neutral)


def test_keep_stationary_and_guesses(toy):
    a = make_synthetic_actor(toy, seed=5, n_scans=8, n_holdout=0, active=3)
    stationary = np.arange(0, a.generic.n_vertices, 11)
    guesses = {"scan0": {"jawOpen": 1.0}}
    res = build_face_rig(a.generic, a.neutral, a.scans, FaceParams(iterations=2, closeness=100.0),
                         keep=["pucker"], stationary=stationary, weights_init=guesses)
    i = res.rig.index("pucker")
    assert np.array_equal(res.rig.deltas[i], res.prior_deltas[i])
    assert np.abs(res.rig.deltas[:, stationary]).max() == 0.0
    assert abs(res.weights[0, res.rig.index("jawOpen")] - 1.0) < 0.05
    with pytest.raises(InputError, match="unknown blendshape"):
        build_face_rig(a.generic, a.neutral, a.scans, keep=["nope"])
    with pytest.raises(InputError, match="unknown scan"):
        build_face_rig(a.generic, a.neutral, a.scans, weights_init={"zz": {"jawOpen": 1}})
    with pytest.raises(InputError, match="out of range"):
        build_face_rig(a.generic, a.neutral, a.scans, stationary=[0, 10**6])


def test_combos_are_bases_plus_transferred_corrective(toy):
    g = toy.rig
    rng = np.random.default_rng(0)
    # a corrective where the jaw moves (zero at the translation anchor, which nothing moves)
    corrective = 0.02 * rng.normal(size=g.neutral.shape) * (np.abs(g.deltas[g.index("jawOpen")]).sum(1, keepdims=True) > 0)
    combo_shape = g.neutral + g.deltas[g.index("smile_L")] + g.deltas[g.index("jawOpen")] + corrective
    combos = {"smileJaw": ["smile_L", "jawOpen"]}
    # onto the generic itself with exact generic mixes as scans: the corrective comes back exactly
    W = rng.uniform(size=(8, g.n_shapes)) * (rng.uniform(size=(8, g.n_shapes)) < 0.5)
    scans = g.evaluate(W)
    res = build_face_rig(g, g.neutral, scans, FaceParams(iterations=1), combos=combos,
                         combo_shapes={"smileJaw": combo_shape})
    bases = res.rig.deltas[[res.rig.index("smile_L"), res.rig.index("jawOpen")]].sum(0)
    assert np.abs(res.combo_deltas[0] - bases - corrective).max() < 1e-8
    # without a generic combo shape the combo is the sum of its bases
    res = build_face_rig(g, g.neutral, scans, FaceParams(iterations=0), combos=combos)
    assert np.allclose(res.combo_deltas[0], res.rig.deltas[[g.index("smile_L"), g.index("jawOpen")]].sum(0))
    with pytest.raises(InputError, match="unknown blendshape"):
        build_face_rig(g, g.neutral, scans, combos={"c": ["smile_L", "nope"]})


def test_asymmetric_split(toy):
    g = toy.rig
    s = split_asymmetric(g, 0.1)
    assert "jawOpen_L" in s.names and "jawOpen_R" in s.names and "smile_L" in s.names
    assert "smile_L_L" not in s.names
    assert np.allclose(s.deltas[s.index("jawOpen_L")] + s.deltas[s.index("jawOpen_R")], g.deltas[g.index("jawOpen")])
    x = g.neutral[:, 0]
    wl = split_weights(x, 0.1)
    assert wl[x > 0.5].min() > 0.99 and wl[x < -0.5].max() < 0.01
    # an asymmetric jaw (left half only) is fitted by the split rig far better than by the symmetric one
    jaw = g.deltas[g.index("jawOpen")] * split_weights(x, 0.1)[:, None]
    scans = g.neutral + np.stack([jaw, 0.5 * jaw + 0.5 * g.deltas[g.index("smile_L")]])
    sym = build_face_rig(g, g.neutral, scans, FaceParams(iterations=0))
    asym = build_face_rig(g, g.neutral, scans, FaceParams(iterations=0, split_asymmetric=True, split_width=0.05))
    assert asym.residuals[-1] < 0.2 * sym.residuals[-1]


def test_bad_arrays(toy):
    g = toy.rig
    scans = g.evaluate(np.full((2, g.n_shapes), 0.3))
    bad = scans.copy()
    bad[1, 3, 0] = np.nan
    with pytest.raises(InputError, match="non-finite"):
        build_face_rig(g, g.neutral, bad)
    with pytest.raises(InputError, match="vertices"):
        build_face_rig(g, g.neutral, scans[:, :-1])
    with pytest.raises(InputError, match="no scans"):
        build_face_rig(g, g.neutral, np.zeros((0, g.n_vertices, 3)))
    with pytest.raises(InputError):
        FaceParams(beta=-1.0)


def test_beta_grid_and_closeness_schedule():
    p = FaceParams(iterations=3, closeness=10.0, closeness_final=0.1)
    assert np.allclose([p.schedule("closeness", i) for i in (0, 1, 2, 3)], [10.0, 10 ** (1 / 3), 10 ** (-1 / 3), 0.1])
    assert FaceParams(closeness=0.2, closeness_final=None).schedule("closeness", 3) == 0.2
    assert np.allclose(FaceParams(beta_min=0.01, beta_max=1.0, n_betas=3).beta_grid(), [0.01, 0.1, 1.0])
    assert FaceParams(beta=0.3).beta_grid().tolist() == [0.3]
    with pytest.raises(InputError):
        FaceParams(beta_min=1.0, beta_max=0.1)


def _toy_actor(toy, seed, noise, n_scans=12, mix=(1, 3)):
    return make_varied_actor(toy, seed=seed, setup="blind", noise=noise, n_scans=n_scans, n_holdout=4, mix=mix)


def test_a_shape_no_scan_uses_comes_out_exactly_as_transferred(toy):
    a = _toy_actor(toy, 11, 0.002)
    j = a.generic.index("pucker")
    W = a.weights.copy()
    W[:, j] = 0.0
    scans = a.scans - np.einsum("bij,bnj->bni", a.rotations, a.weights[:, j, None, None] * a.true_deltas[j])
    guesses = np.where(W > 0, W, np.nan)
    guesses[~(W > 0).any(axis=1)] = np.nan
    res = build_face_rig(a.generic, a.neutral, scans, rigid=a.rigid, weights_init=guesses)
    assert np.array_equal(res.rig.deltas[j], res.prior_deltas[j])
    assert "pucker" not in res.refinement_dict()["refined"]
    assert len(res.refinement_dict()["refined"]) >= 3  # the others were refined


def test_true_weights_and_no_noise_reach_the_true_shapes_where_observed(toy):
    a = _toy_actor(toy, 12, 0.0)
    obs = a.observed
    guesses = np.where(a.weights > 0, a.weights, np.nan)
    p = FaceParams(closeness=1e6, beta_min=1e-9, beta_max=1e-3, n_betas=3, beta_untested=1e-9, beta_requested=1e-9)
    res = build_face_rig(a.generic, a.neutral, a.scans, p, rigid=a.rigid, weights_init=guesses)
    assert obs.sum() >= 5
    assert rel(res.rig.deltas[obs], a.true_deltas[obs]) < 0.01
    assert rel(res.prior_deltas[obs], a.true_deltas[obs]) > 0.1  # and the transferred shapes were far off


def test_pure_noise_scans_leave_the_rig_unchanged_within_noise(toy):
    sigma = 0.002
    a = _toy_actor(toy, 13, sigma)
    rng = np.random.default_rng(0)
    quiet = a.neutral + rng.normal(scale=sigma, size=(8, *a.neutral.shape))  # no expression, only noise
    base = build_face_rig(a.generic, a.neutral, a.scans, rigid=a.rigid)
    more = build_face_rig(a.generic, a.neutral, np.concatenate([a.scans, quiet]), rigid=a.rigid)
    change = np.sqrt(np.mean(np.sum((more.rig.deltas - base.rig.deltas) ** 2, axis=2)))
    assert change < sigma



def test_scans_of_noise_alone_leave_the_transferred_ict_rig_as_it_is(ict):
    a = make_varied_actor(ict, seed=7, setup="blind", noise=0.01, n_scans=2, n_holdout=0)
    rng = np.random.default_rng(0)
    quiet = a.neutral + rng.normal(scale=0.01, size=(12, *a.neutral.shape))  # 0.1 mm noise, no expression
    res = build_face_rig(a.generic, a.neutral, quiet, rigid=a.rigid)
    change = np.sqrt(np.mean(np.sum((res.rig.deltas - res.prior_deltas) ** 2, axis=2)))
    assert change < 0.01 * 0.01 and res.weights.max() < 0.05


@pytest.fixture(scope="module")
def ict_session(ict):
    """A realistic capture session on 24 ICT shapes (brows, cheeks, eyes, jaw, smile, pucker, funnel)."""
    keep = ("brow", "cheek", "eyeBlink", "eyeWide", "jaw", "mouthSmile", "mouthPucker", "mouthFunnel")
    sel = [i for i, nm in enumerate(ict.rig.names) if nm.startswith(keep)]
    g = ict.rig.replace(deltas=ict.rig.deltas[sel], names=[ict.rig.names[i] for i in sel])
    model = GenericModel(g, ict.identity_deltas, ict.rigid)
    return make_synthetic_actor(model, seed=1, n_scans=12, n_holdout=4)


def test_realistic_session_refined_error_well_under_naive(ict_session):
    a = ict_session
    guesses = np.where(a.requested > 0, 1.0, np.nan)  # the expressions the actor was asked for
    res = build_face_rig(a.generic, a.neutral, a.scans, rigid=a.rigid, weights_init=guesses)
    naive = blendshape_error(naive_copy(a.generic, a.neutral), a.true_deltas)
    transfer = blendshape_error(res.prior_deltas, a.true_deltas)
    refined = blendshape_error(res.rig.deltas, a.true_deltas)
    # (transfer alone is about as far from the truth as the naive copy here: ICT's identities change the
    # expressions by a few per cent, the actor-specific changes by 30 %)
    # (each expression is performed once here, so no fold can test a shape: all are refined at beta_requested)
    assert refined < 0.7 * naive and refined < 0.7 * transfer
    r = res.residuals
    assert r[-1] < 0.5 * r[0]
    # held-back scans are explained better by the refined rig than by the transferred one
    def held(D):
        return np.sqrt(np.mean(fit_scans(a.neutral, D, a.holdout_scans, a.rigid, res.params)[3] ** 2))

    assert held(res.rig.deltas) < 0.7 * held(res.prior_deltas)


def test_an_unrequested_co_activation_is_not_written_into_the_requested_shape(toy):
    # a capture session: each shape requested once (no fold can test any), and while puckering the actor also
    # opens the jaw a little (not requested). The jaw motion must not end up in the pucker shape (session seed 3
    # of bench/face.py: jawRight grew 1.5x with an unrequested jawOpen, 1.01x transfer's shape error).
    a = make_varied_actor(toy, seed=21, setup="session", noise=0.0, n_scans=6, n_holdout=0, extra=0.0)
    g = a.generic
    k = g.n_shapes
    W = np.eye(k) * 0.8
    jaw, pucker = g.index("jawOpen"), g.index("pucker")
    W[pucker, jaw] = 0.35
    rng = np.random.default_rng(3)
    scans = a.neutral + np.tensordot(W, a.true_deltas, axes=(1, 0)) + rng.normal(scale=0.002, size=(k, g.n_vertices, 3))
    guesses = np.where(np.eye(k) > 0, 1.0, np.nan)  # the session asked for one shape per scan
    err = {}
    for gain in (1.0, FaceParams().extra_gain):  # 1: unrequested shapes never enter (the previous behaviour)
        res = build_face_rig(g, a.neutral, scans, FaceParams(extra_gain=gain), rigid=a.rigid, weights_init=guesses)
        err[gain] = rel(res.rig.deltas[pucker], a.true_deltas[pucker])
        assert res.weights[pucker, jaw] > 0 or gain == 1.0
    transfer = rel(res.prior_deltas[pucker], a.true_deltas[pucker])
    assert err[1.0] > 2 * transfer  # the jaw motion written into the pucker: far worse than transfer
    assert err[FaceParams().extra_gain] < 0.3 * err[1.0] and err[FaceParams().extra_gain] < 1.2 * transfer


def test_guesses_of_full_expressions_fix_the_shape_scale(toy):
    # the actor performs every requested expression in full (weight 1) and its shapes are 0.76-1.35 x the
    # transferred ones: scans alone cannot tell that scale from the weights, the session's guesses (1) can
    a = make_varied_actor(toy, seed=22, setup="session", noise=0.001, n_scans=6, n_holdout=0, extra=0.0,
                          weight_range=(1.0, 1.0))
    guesses = np.where(a.requested > 0, 1.0, np.nan)
    obs = np.nonzero(a.observed)[0]

    def scale_error(p):
        res = build_face_rig(a.generic, a.neutral, a.scans, p, rigid=a.rigid, weights_init=guesses)
        B, T = res.rig.deltas[obs], a.true_deltas[obs]
        c = np.einsum("knc,knc->k", B, T) / np.einsum("knc,knc->k", T, T)  # each shape's scale against the truth
        return np.abs(np.log(c)).mean(), res

    free, _ = scale_error(FaceParams())
    anchored, res = scale_error(FaceParams(guess_scale=1.0))
    assert free > 0.05 and anchored < 0.5 * free
    assert np.allclose(res.weights[res.weights > 0], 1.0, atol=0.1)  # the weights are back on the guesses
    assert set(res.refinement_dict()["guess_scale"]) <= {a.generic.names[i] for i in obs}
