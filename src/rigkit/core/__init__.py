"""Core data types, differential operators and solvers.

``Mesh``, ``Skeleton`` and ``Rig`` load on first use
(:func:`rigkit.core.lazy.lazy_exports`), so importing a light submodule such
as :mod:`rigkit.core.errors` does not load SciPy.
"""

from rigkit.core.errors import InputError
from rigkit.core.lazy import lazy_exports

__all__ = ["InputError", "Mesh", "Skeleton", "Rig"]
__getattr__ = lazy_exports(__name__, globals(), {"Mesh": "rigkit.core.mesh", "Skeleton": "rigkit.core.skeleton",
                                                 "Rig": "rigkit.core.rig"})
