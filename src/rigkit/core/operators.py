"""Discrete differential operators on triangle meshes, assembled in one shot from index arrays.

Sign and scaling follow libigl: :func:`cotmatrix` is negative semi-definite,
:func:`massmatrix` is the lumped (barycentric) mass. The examples use the unit
right triangle ``V = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]``, ``F = [[0, 1, 2]]``.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from rigkit.core.geometry import face_areas, scatter_sum
from rigkit.core.params import ParamError


def cotangent_weights(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Half cotangents of the angle opposite each face edge.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array

    Returns
    -------
    (m, 3) float array
        Column ``k`` is ``cot(angle at corner k) / 2``, the weight of the edge
        opposite corner ``k`` (edge ``F[:, k+1] - F[:, k+2]``). A zero-area
        face gives huge, finite values.

    Examples
    --------
    The right angle at corner 0 has cotangent 0, the two 45 degree angles 1:

    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> (np.round(cotangent_weights(V, np.array([[0, 1, 2]])), 12) + 0.0).tolist()
    [[0.0, 0.5, 0.5]]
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
    """Cotangent Laplacian, as libigl's ``cotmatrix``.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array

    Returns
    -------
    L : (n, n) scipy.sparse.csr_matrix
        ``L[i, j] = (cot a_ij + cot b_ij) / 2`` for an edge ``ij`` (``a_ij``,
        ``b_ij`` the angles opposite it) and ``L[i, i] = -sum_j L[i, j]``:
        symmetric, negative semi-definite, rows sum to 0.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> np.round(cotmatrix(V, np.array([[0, 1, 2]])).toarray(), 12).tolist()
    [[-1.0, 0.5, 0.5], [0.5, -0.5, 0.0], [0.5, 0.0, -0.5]]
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
    """Lumped mass matrix: one third of the incident face areas per vertex.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    kind : {"barycentric", "voronoi"}
        ``"barycentric"``: a third of each incident face (libigl's
        ``MASSMATRIX_TYPE_BARYCENTRIC``). ``"voronoi"``: Meyer et al.'s mixed
        Voronoi area (libigl's ``MASSMATRIX_TYPE_VORONOI``): each corner's
        Voronoi cell, or for an obtuse triangle half its area at the obtuse
        corner and a quarter at the others.

    Returns
    -------
    M : (n, n) scipy.sparse.dia_matrix
        Diagonal; its trace is the surface area. A vertex on no face gets 0.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]])
    >>> np.round(massmatrix(V, np.array([[0, 1, 2]])).diagonal(), 12).tolist()
    [0.166666666667, 0.166666666667, 0.166666666667, 0.0]
    >>> massmatrix(V, np.array([[0, 1, 2]]), kind="voronoi").diagonal().tolist()  # right angle at 0
    [0.25, 0.125, 0.125, 0.0]
    """
    if kind not in ("barycentric", "voronoi"):
        raise ParamError("kind", f"unknown mass matrix kind {kind!r}; 'barycentric' or 'voronoi'")
    n = V.shape[0]
    area = face_areas(V, F)
    if kind == "barycentric":
        return sp.diags(np.bincount(F.ravel(), weights=np.repeat(area / 3.0, 3), minlength=n))
    cw = cotangent_weights(V, F)  # cot / 2 of each corner's angle
    l2 = np.stack([((V[F[:, (k + 1) % 3]] - V[F[:, (k + 2) % 3]]) ** 2).sum(1) for k in range(3)], axis=1)
    # Voronoi part of corner k: (cot_j |e_j|^2 + cot_i |e_i|^2) / 8 over the two other corners i, j.
    A = np.stack([(cw[:, (k + 1) % 3] * l2[:, (k + 1) % 3] + cw[:, (k + 2) % 3] * l2[:, (k + 2) % 3]) / 4.0 for k in range(3)], axis=1)
    obtuse = cw < 0
    ob = obtuse.any(axis=1)
    A[ob] = np.where(obtuse[ob], area[ob, None] / 2.0, area[ob, None] / 4.0)
    return sp.diags(np.bincount(F.ravel(), weights=A.ravel(), minlength=n))


def vertex_normals(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        Triangles, counter-clockwise seen from the side the normals point to.

    Returns
    -------
    (n, 3) float array
        The normalised sum of the unnormalised normals of the faces around
        each vertex (zero where that sum is zero, e.g. a vertex on no face).

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]])
    >>> vertex_normals(V, np.array([[0, 1, 2]])).tolist()
    [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]]
    """
    FN = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    idx = F.ravel()
    N = scatter_sum(idx, np.repeat(FN, 3, axis=0), len(V))
    norm = np.linalg.norm(N, axis=1, keepdims=True)
    return np.divide(N, norm, out=np.zeros_like(N), where=norm > 0)
