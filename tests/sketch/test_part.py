"""add_part on the five example strokes and the CDT outlines: the required properties of a part."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.core.geometry import winding_number
from rigkit.sketch.metrics import self_intersections, silhouette_iou
from tests.conftest import DATA
from tests.sketch.conftest import built_model


def test_mesh_is_closed_manifold_genus0_without_self_intersections(shape):
    p = built_model(shape).parts[0]
    m = p.mesh
    assert m.is_closed and m.is_edge_manifold
    assert m.euler_characteristic == 2
    assert len(self_intersections(m.V, m.F)) == 0
    # outward orientation: positive volume
    V, F = m.V, m.F
    vol = np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6
    assert vol > 0


def test_silhouette_matches_the_stroke(shape):
    p = built_model(shape).parts[0]
    assert silhouette_iou(p.mesh.V, p.mesh.F, p.outline, p.view) >= 0.95


def test_skeleton_is_a_tree_inside_the_mesh(shape):
    p = built_model(shape).parts[0]
    sk = p.skeleton
    assert sk.n_bones >= 1
    assert sk.n_joints == sk.n_bones + 1  # connected and acyclic
    assert len(sk.tree.root_joints) == 1 and len(sk.tree.cycle_bones) == 0
    assert len(sk.point_handles) == 0
    assert (winding_number(p.mesh.V, p.mesh.F, sk.C) > 0.5).all()
    mids = 0.5 * (sk.C[sk.BE[:, 0]] + sk.C[sk.BE[:, 1]])
    assert (winding_number(p.mesh.V, p.mesh.F, mids) > 0.5).all()


def test_weights_partition_of_unity_and_every_bone_dominates(shape):
    p = built_model(shape).parts[0]
    W = p.W
    assert W.min() >= 0
    np.testing.assert_allclose(W.sum(axis=1), 1.0, atol=1e-9)
    dominant = np.bincount(np.argmax(W, axis=1), minlength=p.skeleton.n_bones)
    assert (dominant > 0).all()


def test_limbs_get_bones():
    """The four-legged animal and the hand have one leaf per limb or finger (at least)."""
    for name, limbs in (("animal", 6), ("hand", 5), ("star", 5)):
        sk = built_model(name).parts[0].skeleton
        deg = np.bincount(sk.BE.ravel())
        assert (deg == 1).sum() >= limbs, name


@pytest.mark.parametrize("name", ["capital_A", "guitar_no_box"])
def test_outlines_with_holes_are_refused(name):
    from rigkit.sketch.contour import read_cdt_outline, stroke_from_loops

    loops = read_cdt_outline(DATA / "sketches" / "cdt" / f"{name}.txt")
    with pytest.raises(InputError, match="loops"):
        stroke_from_loops(loops, name)


def test_back_and_forth_stroke_is_refused_and_model_unchanged():
    from rigkit.sketch import RiggedModel

    m = RiggedModel()
    stroke = [[100 + i, 100 + i] for i in range(50)] + [[150 - i, 150 - i] for i in range(50)]
    with pytest.raises(InputError, match="no area"):
        m.add_part(stroke)
    assert len(m.parts) == 0
