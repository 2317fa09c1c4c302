"""Measurements on meshes and segments: lengths, areas, distances, winding numbers."""

from __future__ import annotations

import numpy as np


def mean_edge_length(V, F) -> float:
    """Mean length of the triangles' edges (interior edges counted twice, once per face)."""
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F)
    e = np.concatenate([V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 1]], V[F[:, 0]] - V[F[:, 2]]])
    return float(np.sqrt(np.einsum("ij,ij->i", e, e)).mean())


def point_segment_distances(P, A, B) -> tuple[np.ndarray, np.ndarray]:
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
    P = np.asarray(P, dtype=np.float64)
    A = np.asarray(A, dtype=np.float64)
    B = np.asarray(B, dtype=np.float64)
    AB = B - A  # (b, 3)
    len2 = np.einsum("ij,ij->i", AB, AB)
    safe = np.where(len2 > 0, len2, 1.0)
    T = (P @ AB.T - np.einsum("ij,ij->i", A, AB)[None, :]) / safe[None, :]
    np.clip(T, 0.0, 1.0, out=T)
    # |P - A - T AB|^2 expanded so no (n, b, 3) array is needed.
    PP = np.einsum("ij,ij->i", P, P)[:, None]
    AA = np.einsum("ij,ij->i", A, A)[None, :]
    PA = P @ A.T
    PAB = P @ AB.T
    AAB = np.einsum("ij,ij->i", A, AB)[None, :]
    D2 = PP - 2 * PA + AA - 2 * T * (PAB - AAB) + T * T * len2[None, :]
    return np.sqrt(np.maximum(D2, 0.0)), T


def winding_number(V, F, Q) -> np.ndarray:
    """Generalised winding number (k,) of points ``Q`` (k, 3) w.r.t. the triangle surface ``(V, F)``.

    Exact signed solid angles (libigl's ``winding_number``); 1 inside and 0
    outside a closed, outward-oriented surface, fractional for open ones.
    """
    import igl  # deferred: importing libigl costs ~0.3 s and most callers never need it

    Q = np.ascontiguousarray(np.atleast_2d(np.asarray(Q, dtype=np.float64)).reshape(-1, 3))
    if Q.shape[0] == 0:
        return np.zeros(0)
    return np.asarray(
        igl.winding_number(np.ascontiguousarray(V, dtype=np.float64), np.ascontiguousarray(F, dtype=np.int64), Q)
    ).ravel()
