"""A mesh bound to a skeleton by per-vertex weights."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.skeleton import Skeleton


def check_weights(W, n_vertices: int, n_bones: int, source=None) -> np.ndarray:
    """Return ``W`` as a (n, b) float array or raise :class:`InputError`."""
    W = np.asarray(W, dtype=np.float64)
    if W.ndim != 2 or W.shape != (n_vertices, n_bones):
        raise InputError(
            f"weights have shape {W.shape}, expected ({n_vertices}, {n_bones}) "
            f"= (vertices, bones)",
            source,
        )
    if not np.isfinite(W).all():
        raise InputError("weights contain NaN or infinite values", source)
    return W


@dataclass(frozen=True, eq=False)
class Rig:
    """``mesh`` skinned to ``skeleton`` with weights ``W`` (n_vertices, n_bones)."""

    mesh: Mesh
    skeleton: Skeleton
    W: np.ndarray

    def __post_init__(self):
        W = check_weights(self.W, self.mesh.n_vertices, self.skeleton.n_bones)
        W.setflags(write=False)
        object.__setattr__(self, "W", W)

    def top_influences(self, k: int = 4) -> tuple[np.ndarray, np.ndarray]:
        """The ``k`` strongest bones per vertex and their weights renormalised to sum 1."""
        W = np.clip(self.W, 0.0, None)
        k = min(k, W.shape[1])
        idx = np.argsort(-W, axis=1, kind="stable")[:, :k]
        w = np.take_along_axis(W, idx, axis=1)
        s = w.sum(axis=1, keepdims=True)
        w = np.where(s > 0, w / np.where(s > 0, s, 1.0), np.eye(1, k).repeat(len(w), 0))
        return idx, w
