"""Common result type for skinning weights and the method dispatcher.

Both weight methods (:func:`rigkit.skinning.bbw.bbw_weights` and
:func:`rigkit.skinning.heat.heat_weights`) return a :class:`SkinningResult`;
:func:`compute_weights` picks one by name, which is what the command line and
the systems above call.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.skeleton import Skeleton

#: Names accepted by :func:`compute_weights`.
METHODS = ("bbw", "heat")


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


class Stages:
    """Times named stages and reports each to an optional ``progress(name)`` callback."""

    def __init__(self, progress=None):
        self.progress = progress
        self.timings: dict[str, float] = {}
        self._name = None
        self._t = 0.0
        self._t0 = time.perf_counter()

    def start(self, name: str) -> None:
        """End the running stage (if any) and start ``name``."""
        self.stop()
        if self.progress is not None:
            self.progress(name)
        self._name, self._t = name, time.perf_counter()

    def stop(self) -> None:
        if self._name is not None:
            self.timings[self._name] = self.timings.get(self._name, 0.0) + time.perf_counter() - self._t
            self._name = None

    def finish(self) -> dict:
        """Stop and return the timings, with ``total`` since construction."""
        self.stop()
        self.timings["total"] = time.perf_counter() - self._t0
        return self.timings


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


def point_segment_distances(P: np.ndarray, A: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distances from points to segments, all pairs.

    Parameters
    ----------
    P : (n, 3) points
    A, B : (b, 3) segment end points

    Returns
    -------
    D : (n, b) float array
        Euclidean distance from point ``i`` to segment ``j``.
    T : (n, b) float array
        Parameter in [0, 1] of the closest point ``A_j + T_ij (B_j - A_j)``.
    """
    AB = B - A  # (b, 3)
    len2 = np.einsum("ij,ij->i", AB, AB)
    T = (P @ AB.T - np.einsum("ij,ij->i", A, AB)[None, :]) / len2[None, :]
    np.clip(T, 0.0, 1.0, out=T)
    # |P - A - T AB|^2 expanded so no (n, b, 3) array is needed.
    PP = np.einsum("ij,ij->i", P, P)[:, None]
    AA = np.einsum("ij,ij->i", A, A)[None, :]
    PA = P @ A.T
    PAB = P @ AB.T
    AAB = np.einsum("ij,ij->i", A, AB)[None, :]
    D2 = PP - 2 * PA + AA - 2 * T * (PAB - AAB) + T * T * len2[None, :]
    return np.sqrt(np.maximum(D2, 0.0)), T


def check_inputs(mesh: Mesh, skeleton: Skeleton, what: str) -> None:
    """Common validation: the skeleton must have bones, and some inside the mesh."""
    if skeleton.n_bones == 0:
        raise InputError(f"{what} needs a skeleton with at least one bone", skeleton.source)


def compute_weights(mesh: Mesh, skeleton: Skeleton, method: str = "bbw", progress=None, **params) -> SkinningResult:
    """Skinning weights of ``mesh`` for the bones of ``skeleton``.

    Parameters
    ----------
    mesh : Mesh
    skeleton : Skeleton
    method : {"bbw", "heat"}
        Bounded biharmonic weights on a tetrahedralisation of the closed
        surface (:func:`rigkit.skinning.bbw.bbw_weights`) or Pinocchio's bone
        heat on the surface (:func:`rigkit.skinning.heat.heat_weights`).
    progress : callable(str), optional
        Called with the name of each stage as it starts.
    **params
        Passed to the method.

    Returns
    -------
    SkinningResult
    """
    if method == "bbw":
        from rigkit.skinning.bbw import bbw_weights

        return bbw_weights(mesh, skeleton, progress=progress, **params)
    if method == "heat":
        from rigkit.skinning.heat import heat_weights

        return heat_weights(mesh, skeleton, progress=progress, **params)
    raise InputError(f"unknown skinning method {method!r}; choose one of {', '.join(METHODS)}", "--method")


def mean_edge_length(V: np.ndarray, F: np.ndarray) -> float:
    """Mean length of the triangles' edges (interior edges counted twice)."""
    e = np.concatenate([V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 1]], V[F[:, 0]] - V[F[:, 2]]])
    return float(np.sqrt(np.einsum("ij,ij->i", e, e)).mean())


def solid_angle_winding(V: np.ndarray, F: np.ndarray, Q: np.ndarray, chunk: int = 2_000_000) -> np.ndarray:
    """Winding numbers of a few points ``Q`` w.r.t. ``(V, F)`` (Van Oosterom-Strackee solid angles).

    Vectorised over triangles; meant for tens of query points (joints, bone
    midpoints), not for millions.
    """
    Q = np.atleast_2d(np.asarray(Q, dtype=np.float64))
    out = np.zeros(len(Q))
    step = max(1, chunk // max(len(F), 1))
    T0, T1, T2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    for s in range(0, len(Q), step):
        q = Q[s : s + step, None, :]
        a, b, c = T0[None] - q, T1[None] - q, T2[None] - q
        la, lb, lc = (np.linalg.norm(x, axis=2) for x in (a, b, c))
        det = np.einsum("kij,kij->ki", a, np.cross(b, c))
        den = (
            la * lb * lc
            + np.einsum("kij,kij->ki", a, b) * lc
            + np.einsum("kij,kij->ki", b, c) * la
            + np.einsum("kij,kij->ki", c, a) * lb
        )
        out[s : s + step] = np.arctan2(det, den).sum(axis=1) / (2 * np.pi)
    return out


def bones_inside_check(V: np.ndarray, F: np.ndarray, skeleton: Skeleton) -> list[str]:
    """Raise if no bone is inside the surface; return warnings for joints outside.

    A bone counts as inside when its midpoint or one of its joints has winding
    number above 1/2.
    """
    BE = skeleton.BE
    used = np.unique(BE)
    mids = 0.5 * (skeleton.C[BE[:, 0]] + skeleton.C[BE[:, 1]])
    wn = solid_angle_winding(V, F, np.vstack([mids, skeleton.C[used]]))
    mid_in = wn[: len(mids)] > 0.5
    joint_in = np.zeros(skeleton.n_joints, bool)
    joint_in[used] = wn[len(mids) :] > 0.5
    bone_in = mid_in | joint_in[BE[:, 0]] | joint_in[BE[:, 1]]
    if not bone_in.any():
        raise InputError("no bone of the skeleton lies inside the mesh", skeleton.source)
    out_j = used[~joint_in[used]]
    warnings = []
    if out_j.size:
        warnings.append(
            f"{out_j.size} joint(s) lie outside the mesh: {', '.join(str(int(j)) for j in out_j[:10])}"
            + (" ..." if out_j.size > 10 else "")
            + " (0-based)"
        )
    return warnings
