"""Rig-guided PolyVector directional fields (frames, energies, confidence, matching)."""

from rigkit.field.pipeline import FieldResult, compute_rig_field, rig_field, write_field_outputs
from rigkit.field.polyvector import PRESETS, FieldParams

__all__ = ["FieldParams", "PRESETS", "FieldResult", "rig_field", "compute_rig_field", "write_field_outputs"]
