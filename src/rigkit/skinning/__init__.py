"""Skinning weights (bbw, heat) and posing (forward kinematics, LBS, DQS)."""

from rigkit.skinning.bbw import bbw_solve, bbw_weights, tetrahedralize_with_bones
from rigkit.skinning.heat import heat_weights
from rigkit.skinning.weights import METHODS, SkinningResult, compute_weights

# Posing (rigkit.skinning.deform) is exported below by its author.

__all__ = [
    "METHODS",
    "SkinningResult",
    "bbw_solve",
    "bbw_weights",
    "compute_weights",
    "heat_weights",
    "tetrahedralize_with_bones",
]
