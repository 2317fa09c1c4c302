"""Data for the demo, tests and benchmarks: synthetic faces (:mod:`.face`) and the bundled examples (:mod:`.examples`).

``datasets`` sits above the systems it makes data for: it may import their
types (:class:`rigkit.face.BlendshapeRig`), and they never import it.
"""

from rigkit.datasets.examples import EXAMPLE_FILES, example_path
from rigkit.datasets.face import (
    SyntheticActor,
    decimate_model,
    expression_units,
    ict_path,
    make_synthetic_actor,
    make_toy_generic,
    make_varied_actor,
    unit_regions,
    write_demo_face,
    write_toy_face,
)

__all__ = [
    "EXAMPLE_FILES",
    "SyntheticActor",
    "decimate_model",
    "example_path",
    "expression_units",
    "ict_path",
    "make_synthetic_actor",
    "make_toy_generic",
    "make_varied_actor",
    "unit_regions",
    "write_demo_face",
    "write_toy_face",
]
