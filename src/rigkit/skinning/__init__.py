"""Skinning weights (bbw, heat) and posing (forward kinematics, LBS, DQS).

Modules, bottom first: :mod:`~rigkit.skinning.result` (the result type, row
scaling, input check) <- :mod:`~rigkit.skinning.bbw`, :mod:`~rigkit.skinning.heat`;
:mod:`~rigkit.skinning.deform` (posing) stands alone; :mod:`~rigkit.skinning.params`
holds the methods' parameters for settings files. :func:`compute_weights`,
here, picks a weight method by name; it is what the command line and the
systems above call.
"""

from rigkit.core.mesh import Mesh
from rigkit.core.params import ParamError
from rigkit.core.skeleton import Skeleton
from rigkit.skinning.bbw import bbw_solve, bbw_weights, tetrahedralize_with_bones
from rigkit.skinning.deform import DEFORMERS, dqs, forward_kinematics, lbs, pose_vertices, posed_joints, read_pose
from rigkit.skinning.heat import heat_weights
from rigkit.skinning.params import PARAMS, BBWParams, HeatParams
from rigkit.skinning.result import SkinningResult, limit_influences, normalize_rows

#: Names accepted by :func:`compute_weights`.
METHODS = ("bbw", "heat")

_WEIGHT_FUNCTIONS = {"bbw": bbw_weights, "heat": heat_weights}


def compute_weights(mesh: Mesh, skeleton: Skeleton, method: str = "bbw", progress=None, **params) -> SkinningResult:
    """Skinning weights of ``mesh`` for the bones of ``skeleton``.

    Parameters
    ----------
    mesh : Mesh
    skeleton : Skeleton
    method : {"bbw", "heat"}
        Bounded biharmonic weights on a tetrahedralisation of the closed
        surface (:func:`rigkit.skinning.bbw.bbw_weights`) or Pinocchio's bone
        heat on the surface (:func:`rigkit.skinning.heat.heat_weights`).
    progress : callable(str), optional
        Called with the name of each stage as it starts
        (:mod:`rigkit.core.progress`).
    **params
        Passed to the method.

    Returns
    -------
    SkinningResult

    Raises
    ------
    ParamError
        ``method`` is not one of :data:`METHODS`.
    """
    if method not in METHODS:
        raise ParamError("method", f"unknown skinning method {method!r}; choose one of {', '.join(METHODS)}")
    return _WEIGHT_FUNCTIONS[method](mesh, skeleton, progress=progress, **params)


__all__ = [
    "BBWParams",
    "DEFORMERS",
    "HeatParams",
    "METHODS",
    "PARAMS",
    "SkinningResult",
    "bbw_solve",
    "bbw_weights",
    "compute_weights",
    "dqs",
    "forward_kinematics",
    "heat_weights",
    "lbs",
    "limit_influences",
    "normalize_rows",
    "pose_vertices",
    "posed_joints",
    "read_pose",
    "tetrahedralize_with_bones",
]
