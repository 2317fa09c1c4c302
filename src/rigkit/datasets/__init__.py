"""Data for the demo, tests and benchmarks: synthetic faces (:mod:`.face`) and the bundled examples (:mod:`.examples`).

``datasets`` sits above the systems it makes data for: it may import their
types (:class:`rigkit.face.BlendshapeRig`), and they never import it.
"""

from rigkit.datasets.examples import EXAMPLE_FILES, example_path
from rigkit.datasets.face import (
    SyntheticActor,
    expression_units,
    make_synthetic_actor,
    make_toy_generic,
    unit_regions,
    write_toy_face,
)

__all__ = [
    "EXAMPLE_FILES",
    "SyntheticActor",
    "example_path",
    "expression_units",
    "make_synthetic_actor",
    "make_toy_generic",
    "unit_regions",
    "write_toy_face",
]
