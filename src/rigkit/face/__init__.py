"""Per-actor facial rigs (Example-Based Facial Rigging): a generic blendshape rig, an actor's neutral and scans in,
the actor's own blendshape rig out.

The entry point is :func:`build_face_rig`::

    from rigkit.face import FaceParams, build_face_rig, read_generic_dir, read_scans, read_target
    generic, combo_shapes = read_generic_dir("generic/")
    names, scans = read_scans("scans/", generic)
    res = build_face_rig(generic, read_target("actor.obj", generic).V, scans, FaceParams(),
                         scan_names=names)
    res.rig                                   # BlendshapeRig: the actor's neutral and refined shapes

Modules, bottom up: ``blendshapes`` (the rig types), ``align`` (Procrustes),
``transfer`` (deformation transfer, one factorisation), ``weights`` (bounded
weight QP), ``refine`` (per-vertex refinement with a locality prior, cross-validated), ``combos``
(combination shapes, left/right splits), ``pipeline`` (:func:`build_face_rig`),
``files`` (folders of OBJs, masks, guesses, the ICT-FaceKit model),
``metrics`` (blendshape error against a known truth). Synthetic actors for
tests and benchmarks are in :mod:`rigkit.datasets.face`.
"""

from rigkit.face.align import apply_transform, invert_transform, procrustes
from rigkit.face.blendshapes import BlendshapeRig, GenericModel
from rigkit.face.combos import split_asymmetric
from rigkit.face.files import load_ict, read_generic_dir, read_keep, read_mask, read_scans, read_target
from rigkit.face.metrics import blendshape_error, moving_vertices, naive_copy
from rigkit.face.pipeline import FaceParams, FaceResult, build_face_rig, default_anchors, fit_scans
from rigkit.face.refine import cross_validate, locality_weights, refine_offsets
from rigkit.face.transfer import GradientOperator, deformation_transfer
from rigkit.face.weights import fit_weights

__all__ = [
    "BlendshapeRig",
    "FaceParams",
    "FaceResult",
    "GenericModel",
    "GradientOperator",
    "apply_transform",
    "blendshape_error",
    "build_face_rig",
    "cross_validate",
    "default_anchors",
    "deformation_transfer",
    "fit_scans",
    "fit_weights",
    "invert_transform",
    "load_ict",
    "locality_weights",
    "moving_vertices",
    "naive_copy",
    "procrustes",
    "read_generic_dir",
    "read_keep",
    "read_mask",
    "read_scans",
    "read_target",
    "refine_offsets",
    "split_asymmetric",
]
