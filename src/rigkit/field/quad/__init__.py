"""Field-aligned quad meshing: the rig-guided field made into a pure-quad, closed, manifold mesh.

Inside the package ``base`` (parameters, tangent-plane helpers, manifold
checks) is the bottom module; ``orientation``, ``position``, ``extract`` and
``metrics`` build on it, and ``pipeline`` (:func:`quad_mesh`) is the top.
See ``docs/quad.md`` for the method.
"""

from rigkit.field.quad.base import QuadParams
from rigkit.field.quad.pipeline import QuadResult, RigQuadResult, quad_mesh, rig_quad_mesh

__all__ = ["QuadParams", "QuadResult", "RigQuadResult", "quad_mesh", "rig_quad_mesh"]
