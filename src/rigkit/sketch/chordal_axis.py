"""Chordal axis transform of a simple polygon (Prasad's CAT, as used by RigMesh).

The resampled outline is triangulated with a constrained Delaunay
triangulation whose only vertices are the outline's; internal edges are
*chords*. Triangles are classified by how many chords they have: **cap**
(one: a terminal triangle), **pipe** (two: a sleeve) and **junction** (three).
The chordal axis joins chord midpoints through pipes and, in a junction,
the three chord midpoints to the triangle's centre. Chord centres and radii
(half chord lengths) are then Laplacian-smoothed along the axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

CAP, PIPE, JUNCTION = 1, 2, 3


@dataclass(frozen=True)
class ChordalAxis:
    """The chordal axis graph of an outline.

    Attributes
    ----------
    P : (n, 2) outline vertices.
    T : (t, 3) constrained Delaunay triangles (indices into ``P``).
    kind : (t,) number of chords per triangle (0 isolated, 1 cap, 2 pipe, 3 junction).
    X : (k, 2) axis node positions (smoothed): first the chord midpoints, then junction centres.
    R : (k,) local radius at each node (half chord length; junctions: mean of their chords').
    E : (e, 2) axis edges (a tree).
    chords : (c, 2) the chord vertex pairs (node ``i < c`` is chord ``i``).
    """

    P: np.ndarray
    T: np.ndarray
    kind: np.ndarray
    X: np.ndarray
    R: np.ndarray
    E: np.ndarray
    chords: np.ndarray


def doubled_signed_areas(X: np.ndarray, T: np.ndarray) -> np.ndarray:
    """Twice the signed areas (t,) of the planar triangles ``T`` (t, 3) over points ``X`` (n, 2); > 0 counter-clockwise.

    Examples
    --------
    >>> X = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    >>> doubled_signed_areas(X, np.array([[0, 1, 2], [0, 2, 1]])).tolist()
    [1.0, -1.0]
    """
    a, b, c = X[T[:, 0]], X[T[:, 1]], X[T[:, 2]]
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])


def orient_ccw(X: np.ndarray, T: np.ndarray) -> np.ndarray:
    """``T`` (t, 3) with every clockwise triangle's corners reversed, so all run counter-clockwise (a copy).

    Examples
    --------
    >>> X = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    >>> orient_ccw(X, np.array([[0, 2, 1]])).tolist()
    [[1, 2, 0]]
    """
    T = np.array(T, dtype=np.int64)
    cw = doubled_signed_areas(X, T) < 0
    T[cw] = T[cw][:, ::-1]
    return T


def constrained_delaunay(P: np.ndarray) -> np.ndarray:
    """Constrained Delaunay triangles of the simple polygon ``P`` (no new vertices)."""
    import gpytoolbox as gpy

    n = len(P)
    E = np.stack([np.arange(n), (np.arange(n) + 1) % n], axis=1)
    V2, F = gpy.triangulate_polygon(np.ascontiguousarray(P), E, a=0.0, q=0.0, steiner=False)
    if len(V2) != n or not np.allclose(V2, P):
        raise RuntimeError("constrained Delaunay triangulation added vertices")
    return orient_ccw(P, F)


def chordal_axis(P: np.ndarray, iterations: int = 10, rate: float = 0.5, radius: str = "distance") -> ChordalAxis:
    """Chordal axis of the counter-clockwise simple polygon ``P``.

    Parameters
    ----------
    P : (n, 2) float array
        Simple counter-clockwise outline (resampled).
    iterations, rate : int, float
        Laplacian smoothing of node positions and radii along the axis
        (RigMesh's defaults: 10 iterations, rate 0.5). Leaves move too, so
        the tips of round caps settle onto the axis; a node that ends up
        outside the polygon keeps its chord centre.
    radius : {"distance", "chord"}
        Node radius: the distance to the outline after smoothing (default),
        or the smoothed half chord length (RigMesh's definition; noisier in
        wide regions, where chords are oblique).

    Returns
    -------
    ChordalAxis
    """
    n = len(P)
    T = constrained_delaunay(P)
    t = len(T)
    he = np.concatenate([T[:, [0, 1]], T[:, [1, 2]], T[:, [2, 0]]])
    he_face = np.tile(np.arange(t), 3)
    d = (he[:, 1] - he[:, 0]) % n
    boundary = (d == 1) | (d == n - 1)
    key = np.sort(he[~boundary], axis=1)
    k1, inv = np.unique(key[:, 0] * n + key[:, 1], return_inverse=True)
    inv = inv.ravel()
    chords = np.stack([k1 // n, k1 % n], axis=1)
    c = len(chords)
    chord_faces = he_face[~boundary]  # each chord appears twice (two faces)
    kind = np.bincount(chord_faces, minlength=t)
    mid = 0.5 * (P[chords[:, 0]] + P[chords[:, 1]])
    rad = 0.5 * np.linalg.norm(P[chords[:, 0]] - P[chords[:, 1]], axis=1)

    # per face, its chords
    order = np.argsort(chord_faces, kind="stable")
    fc = chord_faces[order]
    ci = inv[order]
    starts = np.searchsorted(fc, np.arange(t))
    edges = []
    # pipes: connect their two chords
    pipe = np.flatnonzero(kind == PIPE)
    if len(pipe):
        s = starts[pipe]
        edges.append(np.stack([ci[s], ci[s + 1]], axis=1))
    junc = np.flatnonzero(kind == JUNCTION)
    jX = np.zeros((len(junc), 2))
    jR = np.zeros(len(junc))
    if len(junc):
        s = starts[junc]
        three = np.stack([ci[s], ci[s + 1], ci[s + 2]], axis=1)
        node = c + np.arange(len(junc))
        for k in range(3):
            edges.append(np.stack([node, three[:, k]], axis=1))
        jX = P[T[junc]].mean(axis=1)
        jR = rad[three].mean(axis=1)
    X = np.vstack([mid, jX])
    R = np.concatenate([rad, jR])
    E = np.vstack(edges) if edges else np.zeros((0, 2), np.int64)
    if c == 0:  # a single triangle: its centroid is the axis
        X = P[T].mean(axis=1)
        R = np.array([np.min(np.linalg.norm(P - X[0], axis=1))])
        E = np.zeros((0, 2), np.int64)
    X, R = _smooth_axis(P, X, R, E, iterations, rate)
    if radius == "distance":  # the inscribed radius at the (smoothed) node: smoother than half chords
        R = np.maximum(distance_to_polygon(X, P), 1e-9 * np.ptp(P, axis=0).max())
    return ChordalAxis(P=P, T=T, kind=kind, X=X, R=R, E=E.astype(np.int64), chords=chords)


def _smooth_axis(P, X, R, E, iterations, rate):
    k = len(X)
    if len(E) == 0 or iterations <= 0:
        return X, R
    A = sp.coo_matrix((np.ones(2 * len(E)), (np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]])), shape=(k, k)).tocsr()
    deg = np.asarray(A.sum(axis=1)).ravel()
    movable = deg >= 1  # leaves too: the tips of round caps settle onto the axis
    Dinv = sp.diags(np.where(deg > 0, 1.0 / np.maximum(deg, 1), 0.0))
    Avg = Dinv @ A
    X = X.copy()
    R = R.copy()
    X0 = X.copy()
    for _ in range(iterations):
        Xn = X + rate * (Avg @ X - X)
        Rn = R + rate * (Avg @ R - R)
        X[movable] = Xn[movable]
        R[movable] = Rn[movable]
    out = ~points_in_polygon(X, P)  # a node pulled outside (sharp bends) keeps its chord centre
    X[out] = X0[out]
    return X, R


def points_in_polygon(Q: np.ndarray, P: np.ndarray) -> np.ndarray:
    """Even-odd point-in-polygon test, vectorised over points and edges."""
    A = P
    B = np.roll(P, -1, axis=0)
    qx, qy = Q[:, 0:1], Q[:, 1:2]
    ay, by = A[None, :, 1], B[None, :, 1]
    ax, bx = A[None, :, 0], B[None, :, 0]
    cond = (ay > qy) != (by > qy)
    with np.errstate(divide="ignore", invalid="ignore"):
        xint = ax + (qy - ay) * (bx - ax) / (by - ay)
    cross = cond & (qx < xint)
    return (np.count_nonzero(cross, axis=1) % 2) == 1


def distance_to_polygon(Q: np.ndarray, P: np.ndarray) -> np.ndarray:
    """Distance from points ``Q`` to the closed polyline ``P`` (exact, vectorised)."""
    A = P
    B = np.roll(P, -1, axis=0)
    AB = B - A
    L2 = np.maximum(np.einsum("ij,ij->i", AB, AB), 1e-300)
    out = np.full(len(Q), np.inf)
    step = max(1, 2_000_000 // max(len(P), 1))
    for s in range(0, len(Q), step):
        q = Q[s : s + step]
        AQ = q[:, None, :] - A[None]
        tt = np.clip(np.einsum("ijk,jk->ij", AQ, AB) / L2, 0.0, 1.0)
        D = AQ - tt[..., None] * AB[None]
        out[s : s + step] = np.sqrt(np.min(np.einsum("ijk,ijk->ij", D, D), axis=1))
    return out
