"""Skinning weights (bbw, heat) and posing (forward kinematics, LBS, DQS)."""

from rigkit.skinning.bbw import bbw_solve, bbw_weights, tetrahedralize_with_bones
from rigkit.skinning.heat import heat_weights
from rigkit.skinning.weights import METHODS, SkinningResult, compute_weights

from rigkit.skinning.deform import dqs, forward_kinematics, lbs, pose_vertices, posed_joints, read_pose

__all__ = [
    "METHODS",
    "SkinningResult",
    "bbw_solve",
    "dqs",
    "forward_kinematics",
    "lbs",
    "pose_vertices",
    "posed_joints",
    "read_pose",
    "bbw_weights",
    "compute_weights",
    "heat_weights",
    "tetrahedralize_with_bones",
]
