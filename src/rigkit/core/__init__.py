"""Core data types, differential operators and solvers."""

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.skeleton import Skeleton
from rigkit.core.rig import Rig

__all__ = ["InputError", "Mesh", "Skeleton", "Rig"]
