"""Rig-guided PolyVector directional fields.

The field is data (:class:`FieldResult`: PolyVector coefficients, the raw
vectors, matching and singularities), apart from the algorithms that make it
(:mod:`~rigkit.field.frames`, :mod:`~rigkit.field.confidence`,
:mod:`~rigkit.field.polyvector`), analyse it (:mod:`~rigkit.field.matching`),
write it (:mod:`rigkit.io.directional`) and draw it (:mod:`rigkit.viz.field`).
Inside the package ``frames`` is the bottom module and ``pipeline`` the top.
"""

from rigkit.field.pipeline import FieldResult, compute_rig_field, rig_field, write_field_outputs
from rigkit.field.polyvector import PRESETS, FieldParams

__all__ = ["FieldParams", "PRESETS", "FieldResult", "rig_field", "compute_rig_field", "write_field_outputs"]
