"""Measurements on meshes and segments: lengths, areas, distances, winding numbers.

Functions take plain arrays, libigl's names: ``V`` (n, 3) float vertex
positions, ``F`` (m, 3) int triangles, points ``P`` or ``Q`` (k, 3).
"""

from __future__ import annotations

import numpy as np

from rigkit.core.topology import is_closed_manifold


def mean_edge_length(V, F) -> float:
    """Mean length of the triangles' edges (interior edges counted twice, once per face).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array

    Returns
    -------
    float
        The mean of the ``3 m`` face-edge lengths.

    Examples
    --------
    A right triangle with legs 3 and 4:

    >>> V = np.array([[0.0, 0, 0], [3, 0, 0], [0, 4, 0]])
    >>> mean_edge_length(V, [[0, 1, 2]])
    4.0
    """
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F)
    e = np.concatenate([V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 1]], V[F[:, 0]] - V[F[:, 2]]])
    return float(np.sqrt(np.einsum("ij,ij->i", e, e)).mean())


def face_areas(V, F) -> np.ndarray:
    """Areas (m,) of the triangles, ``|(v1 - v0) x (v2 - v0)| / 2``.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array

    Returns
    -------
    (m,) float array

    Examples
    --------
    The unit square as two triangles:

    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> face_areas(V, [[0, 1, 2], [0, 2, 3]]).tolist()
    [0.5, 0.5]
    """
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F)
    return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)


def scatter_sum(index, values, n: int) -> np.ndarray:
    """Rows of ``values`` summed by ``index``: ``out[i]`` is the sum of the ``values[k]`` with ``index[k] == i``.

    ``values`` (k, d) or anything of k rows; the result is (n, d), one
    ``np.bincount`` per column (faster than ``np.add.at``).

    Examples
    --------
    >>> scatter_sum(np.array([0, 2, 0]), np.array([[1.0, 2], [3, 4], [5, 6]]), 3).tolist()
    [[6.0, 8.0], [0.0, 0.0], [3.0, 4.0]]
    """
    index = np.asarray(index).ravel()
    values = np.asarray(values, dtype=np.float64).reshape(len(index), -1)
    return np.stack([np.bincount(index, weights=values[:, k], minlength=n) for k in range(values.shape[1])], axis=1)


def point_segment_distances(P, A, B) -> tuple[np.ndarray, np.ndarray]:
    """Distances from points to segments, all pairs.

    Parameters
    ----------
    P : (n, 3) float array
        Points.
    A, B : (b, 3) float arrays
        Segment end points (a segment of zero length is its point ``A``).

    Returns
    -------
    D : (n, b) float array
        Euclidean distance from point ``i`` to segment ``j``.
    T : (n, b) float array
        Parameter in [0, 1] of the closest point ``A_j + T_ij (B_j - A_j)``.

    Notes
    -----
    ``|P - A - T (B - A)|^2`` is expanded into dot products, so no (n, b, 3)
    array is formed; the result is clamped at 0 before the square root.

    Examples
    --------
    The segment from (0, 0, 0) to (2, 0, 0): a point above its middle, one
    beyond its end.

    >>> D, T = point_segment_distances([[1.0, 1, 0], [3, 0, 0]], [[0.0, 0, 0]], [[2.0, 0, 0]])
    >>> D.ravel().tolist(), T.ravel().tolist()
    ([1.0, 1.0], [0.5, 1.0])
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


#: above this many query points :func:`winding_number` uses libigl's solid angles
#: even on closed meshes (measured: 2 ms per point for the ray count on 86k
#: faces, against 0.3 s of set-up plus 0.2 ms per point for libigl)
RAY_MAX_POINTS = 64


def winding_number(V, F, Q) -> np.ndarray:
    """Generalised winding numbers of points with respect to a triangle surface.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        Triangles, counter-clockwise seen from outside.
    Q : (k, 3) float array
        Query points (a single (3,) point is taken as (1, 3)).

    Returns
    -------
    (k,) float array
        The sum of the signed solid angles of the triangles seen from each
        point, over ``4 pi``: 1 inside and 0 outside a closed, outward-oriented
        surface, fractional for open ones (Jacobson et al. 2013).

    Notes
    -----
    This is the one winding number in rigkit, and it is exact everywhere.

    - Open or non-manifold surfaces: libigl's ``winding_number`` (exact solid
      angles, no hierarchical approximation).
    - Closed, consistently oriented surfaces (:func:`rigkit.core.topology.is_closed_manifold`),
      where the winding number off the surface is an integer: it is counted
      along the ray ``q + t (1, 0, 0)``, ``t > 0``. The ray crosses the faces
      whose projection onto the ``yz`` plane contains ``(q_y, q_z)``; each
      crossing beyond ``q_x`` counts ``sign(n_x)``. This needs no tree and
      costs one pass over the faces' bounding boxes per point (20x faster than
      the solid angles for a few dozen points on 86k faces). A point whose ray
      grazes an edge or a vertex (an edge function within rounding of zero),
      or that lies on the surface, gets the exact solid angles instead, so the
      result never depends on a tie. Beyond :data:`RAY_MAX_POINTS` points
      the solid angles are faster (libigl's setup cost is shared by all
      points) and are used instead.

    Examples
    --------
    A closed tetrahedron: its centroid is inside, a far point outside.

    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> np.round(winding_number(V, F, [[0.25, 0.25, 0.25], [5, 5, 5]]), 12).tolist()
    [1.0, 0.0]

    Without its slanted face the surface is open: the centroid's winding
    number is then the fraction of the full sphere of directions that the
    three remaining faces cover, and the slanted face alone covers the rest.

    >>> w_open = winding_number(V, F[:3], [[0.25, 0.25, 0.25]])[0]
    >>> w_face = winding_number(V, F[3:], [[0.25, 0.25, 0.25]])[0]
    >>> bool(0 < w_face < w_open < 1), round(float(w_open + w_face), 12)
    (True, 1.0)
    """
    V = np.ascontiguousarray(V, dtype=np.float64)
    F = np.ascontiguousarray(F, dtype=np.int64)
    Q = np.ascontiguousarray(np.atleast_2d(np.asarray(Q, dtype=np.float64)).reshape(-1, 3))
    if Q.shape[0] == 0:
        return np.zeros(0)
    if len(Q) > RAY_MAX_POINTS or not is_closed_manifold(F):
        return _solid_angles(V, F, Q)
    out = np.empty(len(Q))
    exact = np.zeros(len(Q), bool)
    X, Y, Z = (np.ascontiguousarray(V[:, j])[F] for j in range(3))  # (m, 3) coordinates of the corners
    ylo, yhi, zlo, zhi = Y.min(1), Y.max(1), Z.min(1), Z.max(1)
    ext = float(np.max(V.max(axis=0) - V.min(axis=0)))
    tol = 1e-10 * ext * ext
    for k, q in enumerate(Q):
        c = np.flatnonzero((ylo <= q[1]) & (yhi >= q[1]) & (zlo <= q[2]) & (zhi >= q[2]))
        y = Y[c] - q[1]
        z = Z[c] - q[2]
        # e_i: twice the signed area of (corner i+1, corner i+2, q) in the yz plane
        e = np.stack([y[:, (i + 1) % 3] * z[:, (i + 2) % 3] - z[:, (i + 1) % 3] * y[:, (i + 2) % 3]
                      for i in range(3)], axis=1)
        if (np.abs(e) <= tol).any():  # the ray grazes an edge or a vertex
            exact[k] = True
            continue
        det = e.sum(axis=1)  # twice the signed projected area: the sign of the face's n_x
        hit = (e > 0).all(axis=1) | (e < 0).all(axis=1)
        dx = np.einsum("ij,ij->i", e[hit], X[c[hit]]) / det[hit] - q[0]
        if (np.abs(dx) <= 1e-10 * ext).any():  # on the surface
            exact[k] = True
            continue
        out[k] = float(np.sum(np.sign(det[hit])[dx > 0]))
    if exact.any():
        out[exact] = _solid_angles(V, F, Q[exact])
    return out


def _solid_angles(V, F, Q) -> np.ndarray:
    """Exact generalised winding numbers of the points ``Q``: signed solid angles over ``4 pi``.

    A few points: Van Oosterom-Strackee's formula summed over all faces in
    numpy (no set-up cost); many points: libigl's ``winding_number``.
    """
    if len(Q) > RAY_MAX_POINTS:
        import igl  # deferred: importing libigl costs ~0.3 s and most callers never need it

        return np.asarray(igl.winding_number(V, F, np.ascontiguousarray(Q))).ravel()
    out = np.empty(len(Q))
    for k, q in enumerate(Q):
        a, b, c = V[F[:, 0]] - q, V[F[:, 1]] - q, V[F[:, 2]] - q
        la, lb, lc = (np.sqrt(np.einsum("ij,ij->i", x, x)) for x in (a, b, c))
        det = np.einsum("ij,ij->i", a, np.cross(b, c))
        den = (la * lb * lc + np.einsum("ij,ij->i", a, b) * lc + np.einsum("ij,ij->i", b, c) * la
               + np.einsum("ij,ij->i", c, a) * lb)
        out[k] = np.arctan2(det, den).sum() / (2 * np.pi)
    return out
