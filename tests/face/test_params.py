"""FaceParams (frozen, validated, named errors), the progress protocol of build_face_rig, the package's API."""

import dataclasses
import re

import numpy as np
import pytest

import rigkit.face
from rigkit.core.params import ParamError
from rigkit.datasets.face import make_synthetic_actor
from rigkit.face import FaceParams, build_face_rig
from rigkit.io.settings import load_params


@pytest.mark.parametrize("key, value", [
    ("iterations", -1), ("beta", 0.0), ("beta_min", 0.0), ("cv_folds", 1), ("beta_untested", 0.0), ("kappa", float("inf")), ("kappa", 0.0), ("theta", -0.1),
    ("sparseness", -1.0), ("closeness", -1.0), ("closeness_final", -1.0), ("tolerance", -1e-3),
    ("rigid_threshold", -0.1), ("split_width", -0.1), ("chunk", 0), ("weight_solver", "cvxopt"),
    ("iterations", 2.5), ("refit_weights", 1),
    ("beta_requested", 0.0), ("extra_gain", 0.0), ("extra_size", -0.1), ("guess_scale", 1.5), ("l1_scale", "unit"),
])
def test_out_of_range_values_raise_a_param_error_naming_the_parameter(key, value):
    with pytest.raises(ParamError) as err:
        FaceParams(**{key: value})
    assert err.value.param == key and str(err.value).startswith(f"{key}: ")


def test_frozen_replace_and_to_dict_round_trip():
    p = FaceParams()
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.iterations = 5
    q = p.replace(iterations=1, beta=None)  # None: not given
    assert q.iterations == 1 and q.beta == p.beta and p.iterations == 2
    assert FaceParams.from_dict(q.to_dict()) == q
    # the lsq_linear solver has no sparseness term: the combination is refused up front, naming the solver
    assert FaceParams(weight_solver="lsq_linear", sparseness=0.0).weight_solver == "lsq_linear"
    with pytest.raises(ParamError) as err:
        FaceParams(weight_solver="lsq_linear")
    assert err.value.param == "weight_solver"


def test_settings_then_flags(tmp_path):
    f = tmp_path / "face.toml"
    f.write_text("iterations = 1\nbeta = 0.2\n")
    p = load_params(FaceParams, f, iterations=4)
    assert (p.iterations, p.beta, p.kappa) == (4, 0.2, FaceParams().kappa)
    f.write_text("kappa = -1\n")
    with pytest.raises(ParamError) as err:
        load_params(FaceParams, f)
    assert err.value.param == "kappa" and str(f) in str(err.value)


def test_progress_gets_every_stage_and_iteration_and_times_match(toy):
    a = make_synthetic_actor(toy, seed=4, n_scans=6, n_holdout=0, active=3)
    seen = []
    res = build_face_rig(a.generic, a.neutral, a.scans, FaceParams(iterations=2, tolerance=0.0), progress=seen.append)
    assert seen[0] == "transfer" and seen[1] == "align+weights" and seen[-1] == "combos"
    assert [m for m in seen if re.fullmatch(r"refine \d+/\d+", m)] == [
        f"refine {i}/2" for i in range(1, res.iterations_run + 1)]
    assert seen.count("refine") == res.iterations_run + 1
    assert list(res.times) == ["transfer", "align+weights", "refine", "combos"]
    assert all(t >= 0 for t in res.times.values())
    # the same run without a callback gives the same rig
    res2 = build_face_rig(a.generic, a.neutral, a.scans, FaceParams(iterations=2, tolerance=0.0))
    assert np.array_equal(res.rig.deltas, res2.rig.deltas)


def test_package_exports_its_api():
    for name in rigkit.face.__all__:
        assert getattr(rigkit.face, name) is not None
    from rigkit.face import BlendshapeRig, FaceResult, load_ict, read_generic_dir  # noqa: F401 - the issue's import
