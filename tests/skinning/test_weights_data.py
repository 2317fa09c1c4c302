"""Both weight methods on the shared rigs: partition of unity, bounds, dominance, reference agreement.

Bone heat runs on every rig at full size (the armadillo included). BBW runs
at full size on the hand, the arm and the elephant; cheburashka is checked on
a decimated copy to keep the suite fast (the elephant on one too), and the
full-size runs of cheburashka and the armadillo are in ``bench/skinning.py``
and behind ``RIGKIT_SLOW=1``.
"""

from __future__ import annotations

import json
import os

import igl
import numpy as np
import pytest

from rigkit.core import Mesh
from rigkit.io import read_dmat, read_mesh, read_tgf
from rigkit.skinning import bbw_weights, heat_weights

RIGS = {
    "hand": ("rigs/hand/hand.mesh", "rigs/hand/hand.tgf"),
    "arm": ("rigs/arm/arm.obj", "rigs/arm/arm.tgf"),
    "elephant": ("rigs/elephant/elephant.obj", "rigs/elephant/elephant.tgf"),
    "armadillo": ("rigs/armadillo/armadillo.obj", "rigs/armadillo/armadillo.tgf"),
    "cheburashka": ("rigs/cheburashka/cheburashka.off", "rigs/cheburashka/cheburashka.tgf"),
}
SLOW = os.environ.get("RIGKIT_SLOW") == "1"
_cache: dict = {}


def load(data_dir, name, decimate_to=None):
    key = (name, decimate_to)
    if key not in _cache:
        mf, sf = RIGS[name]
        mesh, sk = read_mesh(data_dir / mf), read_tgf(data_dir / sf)
        if decimate_to:
            U, G, _, _ = igl.decimate(mesh.V, mesh.F, decimate_to)
            mesh = Mesh(U, G, source=f"{mf} (decimated)")
        _cache[key] = (mesh, sk)
    return _cache[key]


def check_valid(W, n, b):
    assert W.shape == (n, b)
    assert np.isfinite(W).all()
    assert np.abs(W.sum(axis=1) - 1).max() < 1e-8
    assert W.min() >= 0.0 and W.max() <= 1.0


def nondominant(W):
    return sorted(set(range(W.shape[1])) - set(np.argmax(W, axis=1).tolist()))


# ------------------------------------------------------------------ heat
_heat: dict = {}


def heat(data_dir, name):
    if name not in _heat:
        mesh, sk = load(data_dir, name)
        _heat[name] = (mesh, sk, heat_weights(mesh, sk))
    return _heat[name]


@pytest.mark.parametrize("name", list(RIGS))
def test_heat_partition_of_unity_and_bounds(data_dir, name):
    mesh, sk, r = heat(data_dir, name)
    check_valid(r.W, mesh.n_vertices, sk.n_bones)
    assert 0 <= r.unreached_vertices < mesh.n_vertices


@pytest.mark.parametrize("name", list(RIGS))
def test_heat_every_bone_dominates_somewhere(data_dir, name):
    """Every bone inside the mesh is the strongest influence on some vertices.

    The elephant is the hard case: its spine, clavicles and short forearm
    segments lie deep in the body, and with the nearest-*visible*-bone rule
    and the paper's area scaling 8 of its 24 bones dominated nowhere.
    """
    _, _, r = heat(data_dir, name)
    assert nondominant(r.W) == []


def test_heat_elephant_is_as_sharp_as_blender(data_dir):
    """Blender 5.0.1's median largest weight per vertex on the elephant is 0.969
    (bench/skinning.py); the diffuse solution had 0.63."""
    _, _, r = heat(data_dir, "elephant")
    assert np.median(r.W.max(axis=1)) > 0.9


def test_heat_elephant_warns_about_outside_joints(data_dir):
    _, _, r = heat(data_dir, "elephant")
    assert any("outside the mesh: 6, 19" in w for w in r.warnings)


def test_heat_arm_agrees_with_shipped_weights(data_dir):
    mesh, sk, r = heat(data_dir, "arm")
    ref = read_dmat(data_dir / "rigs/arm/arm-weights.dmat")
    agree = (np.argmax(r.W, 1) == np.argmax(ref, 1)).mean()
    assert agree >= 0.98, agree  # Blender's bone heat: 98.7 %


def test_heat_armadillo_ignores_point_handles(data_dir):
    mesh, sk, r = heat(data_dir, "armadillo")
    assert len(sk.point_handles) == 2  # joints 18 and 19 (1-based) are on no bone
    assert r.W.shape[1] == sk.n_bones == 15


# ------------------------------------------------------------------ bbw
_bbw: dict = {}


def bbw(data_dir, name, decimate_to=None):
    key = (name, decimate_to)
    if key not in _bbw:
        mesh, sk = load(data_dir, name, decimate_to)
        _bbw[key] = (mesh, sk, bbw_weights(mesh, sk))
    return _bbw[key]


BBW_CASES = [("hand", None), ("arm", None), ("cheburashka", 3000), ("elephant", 3000), ("elephant", None)]
if SLOW:
    BBW_CASES += [("cheburashka", None), ("armadillo", None)]


@pytest.mark.parametrize("name,dec", BBW_CASES)
def test_bbw_partition_of_unity_and_bounds(data_dir, name, dec):
    mesh, sk, r = bbw(data_dir, name, dec)
    check_valid(r.W, mesh.n_vertices, sk.n_bones)
    assert r.unreached_vertices == 0
    assert not any("did not converge" in w for w in r.warnings)


@pytest.mark.parametrize("name,dec", [c for c in BBW_CASES if c != ("elephant", None)])
def test_bbw_every_bone_dominates_somewhere(data_dir, name, dec):
    _, _, r = bbw(data_dir, name, dec)
    assert nondominant(r.W) == []


def test_bbw_elephant_every_bone_dominates_somewhere(data_dir):
    """Full size (about 10-30 s). Plain BBW leaves the spine bones 0, 1 and 3 dominating nowhere (as
    igl.bbw does on the same tet mesh); they get capsule handles (rigkit.skinning.handles), reported
    in info and warnings, and then every bone dominates some vertices."""
    _, _, r = bbw(data_dir, "elephant")
    assert nondominant(r.W) == []
    grown = r.info["capsule_bones"]
    assert {0, 1, 3} <= set(grown)
    assert all(c["vertices"] > 0 and c["dominates"] > 0 for c in grown.values())
    assert r.info["still_nowhere"] == []
    assert any(w.startswith("bone 0 dominated no vertex") for w in r.warnings)
    # What `rigkit skin --json` writes (JSON keys are strings).
    d = json.loads(json.dumps(r.to_dict()))
    assert d["bones_dominating_nowhere"] == [] and {"0", "1", "3"} <= set(d["capsule_bones"])


@pytest.mark.parametrize("name,dec", [("hand", None), ("arm", None), ("cheburashka", 3000)])
def test_bbw_no_capsules_where_every_bone_dominates(data_dir, name, dec):
    """Plain BBW already gives every bone a region here: no capsule, so the weights are plain BBW's."""
    _, _, r = bbw(data_dir, name, dec)
    assert "capsule_bones" not in r.info and "capsules" not in r.timings


def test_bbw_arm_agrees_with_shipped_weights(data_dir):
    mesh, sk, r = bbw(data_dir, "arm")
    ref = read_dmat(data_dir / "rigs/arm/arm-weights.dmat")
    agree = (np.argmax(r.W, 1) == np.argmax(ref, 1)).mean()
    assert agree >= 0.97, agree  # measured 98.8 %


def test_bbw_elephant_warns_about_outside_joints(data_dir):
    _, _, r = bbw(data_dir, "elephant", 3000)
    assert any("outside the mesh" in w and "6" in w and "19" in w for w in r.warnings)
