"""What every weight method returns, and the checks and row scaling they share.

The bottom module of :mod:`rigkit.skinning`: :mod:`~rigkit.skinning.bbw` and
:mod:`~rigkit.skinning.heat` import it, and :func:`rigkit.skinning.compute_weights`
dispatches to them; nothing here imports another skinning module.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.skeleton import Skeleton


@dataclass
class SkinningResult:
    """Skinning weights and what it took to compute them.

    Attributes
    ----------
    W : (n, b) float64 array
        One column per bone (``skeleton.BE`` order), rows sum to 1, values in
        [0, 1].
    method : str
        ``"bbw"`` or ``"heat"``.
    unreached_vertices : int
        Vertices that got a fallback instead of the method's own answer (bone
        heat: vertices from which no bone is visible; bbw: 0).
    warnings : list of str
        Non-fatal problems (e.g. joints outside the mesh).
    timings : dict of str to float
        Seconds per stage (``"total"`` included).
    info : dict
        Method-specific numbers (tet mesh size, iteration counts, ...).

    Examples
    --------
    >>> r = SkinningResult(W=np.array([[1.0, 0.0], [0.25, 0.75]]), method="heat", timings={"solve": 0.5, "total": 0.75})
    >>> r.max_partition_error
    0.0
    >>> d = r.to_dict()
    >>> d["time_s"], d["time_solve_s"], d["max_weight"]
    (0.75, 0.5, 1.0)
    """

    W: np.ndarray
    method: str
    unreached_vertices: int = 0
    warnings: list = field(default_factory=list)
    timings: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)

    @property
    def max_partition_error(self) -> float:
        """Largest ``|sum_j W_ij - 1|`` over vertices."""
        return float(np.abs(self.W.sum(axis=1) - 1.0).max()) if self.W.size else 0.0

    def to_dict(self) -> dict:
        """The numbers a user wants, as plain JSON-able values.

        Keys: ``method``, ``time_s``, ``min_weight``, ``max_weight``,
        ``max_partition_error``, ``unreached_vertices``, ``warnings``, and one
        ``time_<stage>_s`` per timing stage.
        """
        out = {
            "method": self.method,
            "time_s": float(self.timings.get("total", sum(self.timings.values()))),
            "min_weight": float(self.W.min()) if self.W.size else 0.0,
            "max_weight": float(self.W.max()) if self.W.size else 0.0,
            "max_partition_error": self.max_partition_error,
            "unreached_vertices": int(self.unreached_vertices),
            "warnings": list(self.warnings),
        }
        for k, v in self.timings.items():
            if k != "total":
                out[f"time_{k}_s"] = float(v)
        return out


def normalize_rows(W: np.ndarray, fallback: np.ndarray) -> tuple[np.ndarray, int]:
    """Clip to [0, 1] and scale rows to sum 1; rows with no positive entry get ``fallback``.

    Parameters
    ----------
    W : (n, b) float array
    fallback : (n,) int array
        Bone index used (weight 1) where a row has no positive weight.

    Returns
    -------
    W : (n, b) float array
        Rows sum to 1 to rounding (|error| < 1e-12), values in [0, 1].
    n_fallback : int
        How many rows used the fallback.

    Examples
    --------
    >>> W, dead = normalize_rows(np.array([[2.0, 2.0], [-1.0, 0.0]]), np.array([0, 1]))
    >>> W.tolist(), dead
    ([[0.5, 0.5], [0.0, 1.0]], 1)
    """
    W = np.clip(np.asarray(W, dtype=np.float64), 0.0, 1.0)
    s = W.sum(axis=1)
    dead = ~(s > 1e-300)
    if dead.any():
        W[dead] = 0.0
        W[np.flatnonzero(dead), fallback[dead]] = 1.0
        s[dead] = 1.0
    W /= s[:, None]
    # One more pass removes the last rounding of the division.
    W /= W.sum(axis=1, keepdims=True)
    np.clip(W, 0.0, 1.0, out=W)
    return W, int(dead.sum())


def check_skeleton(skeleton: Skeleton, what: str) -> None:
    """Raise :class:`InputError` (naming the skeleton's file) unless ``skeleton`` has a bone.

    ``what`` names the method in the message. Whether the bones lie inside
    the mesh is each method's own test (:mod:`~rigkit.skinning.bbw` samples
    them, :mod:`~rigkit.skinning.heat` casts rays).

    Examples
    --------
    >>> check_skeleton(Skeleton([[0.0, 0, 0]], np.zeros((0, 2), int), source="rig.tgf"), "bone heat")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: rig.tgf: bone heat needs a skeleton with at least one bone
    """
    if skeleton.n_bones == 0:
        raise InputError(f"{what} needs a skeleton with at least one bone", skeleton.source)
