"""Discrete differential operators, assembled in one shot from index arrays."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def cotangent_weights(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Half cotangents of the angle opposite each face edge.

    Returns (m, 3): column ``k`` is for the edge opposite corner ``k``
    (edge ``F[:, k+1] - F[:, k+2]``).
    """
    a = V[F[:, 1]] - V[F[:, 2]]  # opposite corner 0
    b = V[F[:, 2]] - V[F[:, 0]]  # opposite corner 1
    c = V[F[:, 0]] - V[F[:, 1]]  # opposite corner 2
    area2 = np.linalg.norm(np.cross(a, b), axis=1)  # twice the area
    area2 = np.where(area2 > 0, area2, np.finfo(float).tiny)
    cot0 = -np.einsum("ij,ij->i", b, c) / area2
    cot1 = -np.einsum("ij,ij->i", c, a) / area2
    cot2 = -np.einsum("ij,ij->i", a, b) / area2
    return 0.5 * np.stack([cot0, cot1, cot2], axis=1)


def cotmatrix(V: np.ndarray, F: np.ndarray) -> sp.csr_matrix:
    """Cotangent Laplacian ``L`` (negative semi-definite, rows sum to 0), as libigl.

    ``L[i, j] = (cot a_ij + cot b_ij) / 2`` for an edge ``ij``.
    """
    n = V.shape[0]
    C = cotangent_weights(V, F)
    i = np.concatenate([F[:, 1], F[:, 2], F[:, 0]])
    j = np.concatenate([F[:, 2], F[:, 0], F[:, 1]])
    w = np.concatenate([C[:, 0], C[:, 1], C[:, 2]])
    rows = np.concatenate([i, j, i, j])
    cols = np.concatenate([j, i, i, j])
    vals = np.concatenate([w, w, -w, -w])
    return sp.csr_matrix((vals, (rows, cols)), shape=(n, n))


def massmatrix(V: np.ndarray, F: np.ndarray, kind: str = "barycentric") -> sp.dia_matrix:
    """Lumped mass matrix: one third of the incident face areas per vertex."""
    if kind != "barycentric":
        raise ValueError(f"unknown mass matrix kind {kind!r}")
    n = V.shape[0]
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    m = np.bincount(F.ravel(), weights=np.repeat(area / 3.0, 3), minlength=n)
    return sp.diags(m)


def vertex_normals(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals (zero where undefined)."""
    FN = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    idx = F.ravel()
    N = np.stack([np.bincount(idx, weights=np.repeat(FN[:, k], 3), minlength=len(V)) for k in range(3)], axis=1)
    norm = np.linalg.norm(N, axis=1, keepdims=True)
    return np.divide(N, norm, out=np.zeros_like(N), where=norm > 0)


def winding_number(V: np.ndarray, F: np.ndarray, Q: np.ndarray) -> np.ndarray:
    """Generalised winding number of points ``Q`` w.r.t. the closed surface ``(V, F)``."""
    import igl

    Q = np.ascontiguousarray(np.atleast_2d(Q), dtype=np.float64)
    if Q.shape[0] == 0:
        return np.zeros(0)
    return np.asarray(
        igl.winding_number(np.ascontiguousarray(V, dtype=np.float64), np.ascontiguousarray(F, dtype=np.int64), Q)
    ).ravel()
