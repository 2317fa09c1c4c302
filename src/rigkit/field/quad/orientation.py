"""The orientation the quads follow: a per-face 4-direction field turned into one cross per vertex.

The rig-guided field (:mod:`rigkit.field`) lives on faces, four vectors per
face (a PolyVector: the pairs need not be orthogonal). The position field
needs a cross per vertex: every face's four vectors are projected into the
vertex's tangent plane and averaged as 4-RoSy (``exp(4 i theta)``, area
weighted, :func:`rigkit.field.quad.base.rosy4_average`), which for an
orthogonal cross is exact and for a PolyVector gives the nearest cross.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.geometry import face_areas
from rigkit.core.operators import vertex_normals
from rigkit.field.quad.base import rosy4_average


def vertex_cross_field(V: np.ndarray, F: np.ndarray, raw: np.ndarray, source=None) -> tuple[np.ndarray, np.ndarray]:
    """Unit normals and one unit direction of the 4-RoSy cross at every vertex.

    Parameters
    ----------
    V : (n, 3) float
    F : (m, 3) int
    raw : (m, k, 3) float
        ``k`` tangent vectors per face (Directional's raw field, ``k = 4``
        for :func:`rigkit.field.rig_field`'s ``raw``; ``k = 1`` or 2 also work).
    source : str, optional
        Named in errors (the field file).

    Returns
    -------
    N, Q : (n, 3) float arrays

    Raises
    ------
    InputError
        A field with a different number of faces than the mesh, or with no
        non-zero vector at some face.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> raw = np.array([[[1.0, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]])
    >>> N, Q = vertex_cross_field(V, np.array([[0, 1, 2]]), raw)
    >>> N[0].tolist(), float(np.round(np.abs(Q[0]), 6).max())
    ([0.0, 0.0, 1.0], 1.0)
    """
    raw = np.asarray(raw, dtype=np.float64)
    if raw.ndim != 3 or raw.shape[0] != len(F) or raw.shape[2] != 3:
        raise InputError(
            f"the field has {raw.shape[0] if raw.ndim == 3 else '?'} faces but the mesh has {len(F)}: "
            "it was computed on another mesh", source)
    if not np.isfinite(raw).all():
        raise InputError("the field has non-finite vectors", source)
    if (np.linalg.norm(raw, axis=2).max(axis=1) <= 0).any():
        k = int(np.argmax(np.linalg.norm(raw, axis=2).max(axis=1) <= 0))
        raise InputError(f"the field is zero at face {k}", source)
    N = vertex_normals(V, F)
    k = raw.shape[1]
    area = face_areas(V, F)
    # every (corner, vector) pair: the corner's vertex is the target
    target = np.repeat(F.ravel(), k)
    vecs = np.repeat(raw, 3, axis=0).reshape(-1, 3)
    w = np.repeat(area, 3 * k)
    return N, rosy4_average(vecs, target, N, w, len(V))


def smooth_crosses(N: np.ndarray, Q: np.ndarray, E: np.ndarray, A: np.ndarray, iterations: int) -> np.ndarray:
    """``iterations`` Jacobi steps of 4-RoSy averaging over each vertex and its neighbours (area weighted).

    Smoothing at the scale of the quads merges singularity pairs closer than a
    quad or two, which no quad layout can resolve anyway.

    Parameters
    ----------
    N, Q : (n, 3) float
    E : (e, 2) int
        Undirected edges.
    A : (n, ) float
        Vertex areas.
    iterations : int

    Returns
    -------
    (n, 3) float
        Unit tangent crosses.

    Examples
    --------
    Three points in a plane, the middle cross turned 0.3 rad: smoothing makes them agree:

    >>> N = np.tile([0.0, 0, 1], (3, 1)); Q = np.array([[1.0, 0, 0], [np.cos(0.3), np.sin(0.3), 0], [1.0, 0, 0]])
    >>> out = smooth_crosses(N, Q, np.array([[0, 1], [1, 2]]), np.ones(3), 10)
    >>> th = np.mod(4 * np.arctan2(out[:, 1], out[:, 0]), 2 * np.pi) / 4
    >>> bool(np.ptp(th) < 0.02)
    True
    """
    n = len(Q)
    i = np.concatenate([E[:, 0], E[:, 1], np.arange(n)])
    j = np.concatenate([E[:, 1], E[:, 0], np.arange(n)])
    for _ in range(iterations):
        Q = rosy4_average(Q[j], i, N, A[j], n)
    return Q
