"""Inflate a 2-D outline into a closed genus-0 surface around its chordal axis.

The region inside the outline is triangulated with interior points
(constrained Delaunay with quality refinement, the outline's vertices kept as
they are). Every interior point ``p`` is lifted to ``z = +-h(p)`` with the
generalised-cylinder profile

``h(p) = sqrt(d (2 R - d))``,

where ``d`` is the distance from ``p`` to the outline and ``R`` the radius of
the nearest chordal-axis node. Across a pipe this is exactly a circle of
radius ``R`` around the chord centre (a point at distance ``s`` from the axis
has ``d = R - s`` and ``h = sqrt(R^2 - s^2)``); caps (one chord) become
spherical ends, since ``d`` falls smoothly to 0 at the tip, and junctions
(three chords) blend the three pipes' radii. The two sheets share the outline
vertices (``z = 0``), so the result is one closed manifold surface of genus 0
whose silhouette is the outline. Then the heights are Laplacian-smoothed
(topological, outline fixed) and the surface is remeshed isotropically
(Botsch-Kobbelt, ``gpytoolbox.remesh_botsch``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from rigkit.core.params import Params, check_number
from rigkit.core.topology import is_closed_manifold
from rigkit.sketch.chordal_axis import ChordalAxis, doubled_signed_areas, orient_ccw
from rigkit.sketch.surface import uniform_average


@dataclass(frozen=True)
class InflateParams(Params):
    """Inflation parameters, in *reference pixels* (see :class:`rigkit.sketch.part.SketchParams`).

    Attributes
    ----------
    laplacian_iterations : int
        Topological Laplacian smoothing iterations of the heights (10).
    laplacian_rate : float
        Step of each smoothing iteration (0.5).
    height_smoothing : int
        Taubin (lambda|mu) smoothing iterations on the heights alone (the
        smoothing factor, 5), away from the rim: removes the crease the
        distance field has along the medial axis without flattening the
        profile; the silhouette does not move.
    remesh_iterations : int
        Botsch-Kobbelt remeshing iterations after the profile layout (0: off;
        ``SketchParams(remesher="botsch")`` passes the report's 3).
    remesh_length : float
        Target edge length of the remeshing (10 px).
    """

    laplacian_iterations: int = 10
    laplacian_rate: float = 0.5
    height_smoothing: int = 5
    remesh_iterations: int = 0
    remesh_length: float = 10.0

    def validate(self) -> None:
        check_number("laplacian_iterations", self.laplacian_iterations, lo=0, integer=True)
        check_number("laplacian_rate", self.laplacian_rate, lo=0, hi=1)
        check_number("height_smoothing", self.height_smoothing, lo=0, integer=True)
        check_number("remesh_iterations", self.remesh_iterations, lo=0, integer=True)
        check_number("remesh_length", self.remesh_length, lo=0, lo_open=True)


def _split_boundary_chords(V2, F, nb):
    """Split every interior edge whose two ends are outline vertices (index < nb).

    Such an edge would be shared by the top and the bottom sheet (both at
    ``z = 0``), making the surface non-manifold. Its midpoint becomes an
    interior vertex. Vectorised: each affected face is split by all its
    bad edges at once (1, 2 or 3 of them).
    """
    n = len(V2)
    he = np.stack([F[:, [1, 2]], F[:, [2, 0]], F[:, [0, 1]]], axis=1)  # (m, 3, 2): edge opposite corner k
    a, b = he[..., 0], he[..., 1]
    d = np.abs(a - b)
    outline_edge = (d == 1) | (d == nb - 1)
    bad = (a < nb) & (b < nb) & ~outline_edge
    if not bad.any():
        return V2, F
    key = np.sort(he[bad], axis=1)
    uk, inv = np.unique(key, axis=0, return_inverse=True)
    mid_index = np.full(F.shape, -1, dtype=np.int64)
    mid_index[bad] = n + inv.ravel()
    V2 = np.vstack([V2, 0.5 * (V2[uk[:, 0]] + V2[uk[:, 1]])])
    out = [F[~bad.any(axis=1)]]
    rows = np.flatnonzero(bad.any(axis=1))
    for r in rows:  # few faces (only along chords between outline vertices)
        f = F[r]
        poly = []
        for k in range(3):
            poly.append(f[k])
            m = mid_index[r, (k + 2) % 3]  # edge from corner k to k+1 is opposite corner k+2
            if m >= 0:
                poly.append(m)
        # fan from a midpoint (an interior vertex) so no triangle has only outline corners
        mids = [i for i, v in enumerate(poly) if v >= n]
        s = mids[0]
        poly = poly[s:] + poly[:s]
        out.append(np.array([[poly[0], poly[i], poly[i + 1]] for i in range(1, len(poly) - 1)], dtype=np.int64))
    return V2, np.vstack(out)


class HeightField:
    """The generalised-cylinder profile ``h(p) = sqrt(d (2R - d))`` of an outline.

    ``d`` is the exact distance to the outline (the 4 nearest segments, found
    with a k-d tree on segment midpoints, are tested exactly) and ``R`` is the
    axis radius interpolated by inverse squared distance from the 4 nearest
    axis nodes, clamped below by ``d``.
    """

    def __init__(self, axis: ChordalAxis):
        P = axis.P
        self.A = P
        self.B = np.roll(P, -1, axis=0)
        self.seg_tree = cKDTree(0.5 * (self.A + self.B))
        self.axis_tree = cKDTree(axis.X)
        self.R = axis.R
        self.X = axis.X
        self.kseg = min(4, len(P))
        self.kax = min(4, len(axis.X))

    def candidates(self, Q):
        """Nearest segment and axis-node candidates of ``Q`` (reusable while points move a little)."""
        _, si = self.seg_tree.query(Q, k=self.kseg)
        _, ai = self.axis_tree.query(Q, k=self.kax)
        return np.asarray(si).reshape(len(Q), -1), np.asarray(ai).reshape(len(Q), -1)

    def nearest(self, Q, cand=None):
        """Distance to the outline and the nearest outline point."""
        si = (cand or self.candidates(Q))[0]
        A, B = self.A[si], self.B[si]
        AB = B - A
        AQ = Q[:, None, :] - A
        t = np.clip(np.einsum("ijk,ijk->ij", AQ, AB) / np.maximum(np.einsum("ijk,ijk->ij", AB, AB), 1e-300), 0, 1)
        D = AQ - t[..., None] * AB
        d2 = np.einsum("ijk,ijk->ij", D, D)
        k = np.argmin(d2, axis=1)
        r = np.arange(len(Q))
        foot = A[r, k] + t[r, k][:, None] * AB[r, k]
        return np.sqrt(d2[r, k]), foot

    def radius(self, Q, cand=None):
        ai = (cand or self.candidates(Q))[1]
        diff = self.X[ai] - Q[:, None, :]
        w = 1.0 / np.maximum(np.einsum("ijk,ijk->ij", diff, diff), 1e-24)
        return np.sum(w * self.R[ai], axis=1) / np.sum(w, axis=1)

    def __call__(self, Q, cand=None):
        cand = cand or self.candidates(Q)
        d, _ = self.nearest(Q, cand)
        R = np.maximum(self.radius(Q, cand), d)
        return np.sqrt(np.maximum(d * (2.0 * R - d), 0.0))


def warp_to_profile(X, nb, height):
    """Move interior points towards the outline so that lifted edges are even.

    A point at distance ``d`` from the outline moves (along the direction to
    its nearest outline point) to ``R (1 - cos(pi d / 2R))``; once lifted, the
    arc length from the rim along the circular profile is then ``pi d / 2``,
    proportional to the planar distance, instead of piling up on the steep rim.
    """
    Q = X[nb:]
    cand = height.candidates(Q)
    d, foot = height.nearest(Q, cand)
    R = np.maximum(height.radius(Q, cand), d)
    t = np.clip(d / np.maximum(R, 1e-300), 0.0, 1.0)
    dn = R * (1.0 - np.cos(0.5 * np.pi * t))
    u = (Q - foot) / np.maximum(d, 1e-300)[:, None]
    out = X.copy()
    out[nb:] = foot + u * dn[:, None]
    return out


def relax_sheet(V2, F, nb, height, iterations, rate):
    """Topological Laplacian smoothing of the lifted sheet ``(x, y, h(x, y))``.

    Each iteration moves interior vertices a step ``rate`` towards the 3-D
    centroid of their neighbours and re-projects them exactly onto the
    surface (``z = h(x, y)``), which evens out edge lengths on the steep rim.
    Moves that would flip a triangle in the plane are undone.
    """
    n = len(V2)
    Avg = uniform_average(F, n)
    X = V2.copy()
    z = np.zeros(n)
    cand = height.candidates(X[nb:])
    z[nb:] = height(X[nb:], cand)
    for _ in range(iterations):
        C = Avg @ np.column_stack([X, z])
        Xn = X.copy()
        Xn[nb:] += rate * (C[nb:, :2] - X[nb:])
        flip = doubled_signed_areas(Xn, F) <= 0
        if flip.any():
            bad = np.unique(F[flip])
            Xn[bad] = X[bad]
        X = Xn
        z[nb:] = height(X[nb:], cand)
    return X, z


def inflate(axis: ChordalAxis, spacing: float, params: InflateParams = InflateParams(), scale: float = 1.0):
    """Closed genus-0 surface of an outline inflated around its chordal axis.

    Parameters
    ----------
    axis : ChordalAxis
        Chordal axis of the (resampled, counter-clockwise) outline ``axis.P``.
    spacing : float
        Interior sampling distance (the isodistance), in the outline's units.
    params : InflateParams
        Smoothing and remeshing parameters in reference pixels.
    scale : float
        Outline units per reference pixel (multiplies ``remesh_length``).

    Returns
    -------
    V : (n, 3) float array
        Vertices in the outline's plane coordinates, ``z`` towards the viewer.
    F : (m, 3) int array
        Triangles, counter-clockwise seen from outside.
    """
    import gpytoolbox as gpy

    P = axis.P
    nb = len(P)
    E = np.stack([np.arange(nb), (np.arange(nb) + 1) % nb], axis=1)
    # planar samples at the target length: the profile warp stretches them by
    # up to pi/2 across the profile only, giving a mean lifted edge ~1.05 x spacing
    area = np.sqrt(3.0) / 4.0 * spacing**2
    V2, F = gpy.triangulate_polygon(np.ascontiguousarray(P), E, a=area, q=np.deg2rad(25.0), steiner=False)
    F = np.asarray(F, dtype=np.int64)
    V2 = np.asarray(V2, dtype=np.float64)
    if len(V2) < nb or not np.allclose(V2[:nb], P):
        raise RuntimeError("triangulation reordered the outline vertices")
    F = orient_ccw(V2, F)
    V2, F = _split_boundary_chords(V2, F, nb)
    n = len(V2)
    height = HeightField(axis)
    W2 = warp_to_profile(V2, nb, height)
    flip = doubled_signed_areas(W2, F) <= 0
    if flip.any():  # undo the warp around the few triangles it would fold
        bad = np.unique(F[flip])
        bad = bad[bad >= nb]
        W2[bad] = V2[bad]
        if (doubled_signed_areas(W2, F) <= 0).any():
            W2 = V2
    V2 = W2
    V2, h = relax_sheet(V2, F, nb, height, params.laplacian_iterations, params.laplacian_rate)
    if params.height_smoothing > 0:  # smooth the crease of the distance field along the medial axis
        Avg = uniform_average(F, n)
        inner = np.zeros(n, bool)
        inner[nb:] = True
        inner[F[(F < nb).any(axis=1)].ravel()] = False  # the first ring keeps the round rim
        for _ in range(params.height_smoothing):  # Taubin lambda|mu steps: smooth without shrinking
            for step in (params.laplacian_rate, -1.06 * params.laplacian_rate):
                h[inner] += step * ((Avg @ h)[inner] - h[inner])
    h[nb:] = np.maximum(h[nb:], 1e-3 * spacing)
    # top sheet: all vertices; bottom sheet: interior vertices duplicated
    m = n - nb
    V = np.zeros((n + m, 3))
    V[:n, :2] = V2
    V[:n, 2] = h
    V[n:, :2] = V2[nb:]
    V[n:, 2] = -h[nb:]
    bot = np.arange(n)
    bot[nb:] = n + np.arange(m)
    Fb = bot[F][:, ::-1]
    Fall = np.vstack([F, Fb])
    if params.remesh_iterations > 0:
        U, G = gpy.remesh_botsch(V, Fall, i=int(params.remesh_iterations), h=float(params.remesh_length * scale), project=True)
        U = np.asarray(U, dtype=np.float64)
        G = np.asarray(G, dtype=np.int64)
        if is_closed_manifold(G):
            return U, G
    return V, Fall

