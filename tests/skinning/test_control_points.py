"""BBW control points: every bone inside the mesh keeps one, even where two shallow bones share their deepest point."""

from __future__ import annotations

import igl
import numpy as np

from rigkit.core import Mesh
from rigkit.io import read_mesh, read_tgf
from rigkit.skinning.bbw import bone_control_points, tetrahedralize_with_bones


def test_shallow_bones_sharing_a_joint_each_keep_a_point(data_dir):
    """On the elephant decimated to 3000 faces, bones 17 and 18 run within a quarter edge of the
    surface and share joint 18, the deepest inside point of both: the rescue gave it to bone 17,
    then bone 18's rescue took it, and bone 17 had no constraint at all (weight 0 everywhere)."""
    mesh = read_mesh(data_dir / "rigs/elephant/elephant.obj")
    sk = read_tgf(data_dir / "rigs/elephant/elephant.tgf")
    U, G, _, _ = igl.decimate(mesh.V, mesh.F, 3000)
    mesh = Mesh(U, G)
    P, bone, warnings = bone_control_points(mesh, sk)
    assert any("bone 17 runs closer" in w for w in warnings) and any("bone 18 runs closer" in w for w in warnings)
    assert set(bone.tolist()) >= set(range(sk.n_bones))
    _, _, _, bc, _ = tetrahedralize_with_bones(mesh, sk)
    assert ((bc > 0).sum(axis=0) >= 1).all()
    assert len(np.unique(P, axis=0)) == len(P)
