"""Quality measures of sketched parts: silhouette IoU, mean Laplacian, self-intersections."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from rigkit.core.geometry import mean_edge_length
from rigkit.core.topology import vertex_adjacency
from rigkit.sketch.contour import signed_area


def _project(X, R):
    """Camera-plane coordinates (n, 2) of world points seen in view ``R`` (world-from-camera)."""
    return (np.asarray(X) @ R)[:, :2]


def silhouette_iou(V, F, outline, R=None) -> float:
    """Intersection over union of the mesh's projected silhouette with a polygon.

    Parameters
    ----------
    V, F : arrays
        Triangle mesh (world coordinates).
    outline : (k, 3) array
        The stroke polygon (world coordinates, in the view plane).
    R : (3, 3) array, optional
        View (world-from-camera rotation); the projection is along its z.

    Notes
    -----
    Exact polygon areas: the silhouette is the union of the projected
    triangles (``manifold3d``'s projection of the solid), intersected and
    united with the polygon by ``manifold3d.CrossSection`` booleans.
    """
    import manifold3d as m3d

    R = np.eye(3) if R is None else np.asarray(R)
    Vc = np.asarray(V) @ R  # camera coordinates
    man = m3d.Manifold(m3d.Mesh(vert_properties=np.array(Vc, dtype=np.float32, order="C"), tri_verts=np.array(F, dtype=np.uint32, order="C")))
    sil = man.project()
    poly = _project(outline, R)
    if signed_area(poly) < 0:
        poly = poly[::-1]
    cs = m3d.CrossSection([np.ascontiguousarray(poly)], m3d.FillRule.NonZero)
    inter = (sil ^ cs).area()
    union = (sil + cs).area()
    return float(inter / union) if union > 0 else 0.0


def mean_laplacian(V, F) -> float:
    """Mean length of the uniform Laplacian ``|v - mean(neighbours)|`` over vertices, divided by the mean edge length.

    0 for a perfectly even, flat tessellation; it grows with noise and
    irregular sampling (the smoothness measure of the RigMesh report).
    """
    A = vertex_adjacency(F, len(V))
    deg = np.asarray(A.sum(axis=1)).ravel()
    Lv = (A @ V) / np.maximum(deg, 1)[:, None] - V
    return float(np.mean(np.linalg.norm(Lv, axis=1)) / mean_edge_length(V, F))


def self_intersections(V, F) -> np.ndarray:
    """Pairs of faces that intersect and share no vertex, as a (k, 2) array.

    Candidate pairs come from a k-d tree on face centroids (within the sum of
    the two bounding radii); each candidate pair is tested exactly (edge of
    one triangle against the other triangle, both ways, vectorised).
    """
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F, dtype=np.int64)
    T = V[F]
    cen = T.mean(axis=1)
    rad = np.linalg.norm(T - cen[:, None], axis=2).max(axis=1)
    tree = cKDTree(cen)
    pairs = tree.query_pairs(2.0 * rad.max(), output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros((0, 2), np.int64)
    a, b = pairs[:, 0], pairs[:, 1]
    close = np.linalg.norm(cen[a] - cen[b], axis=1) <= rad[a] + rad[b]
    a, b = a[close], b[close]
    share = (F[a][:, :, None] == F[b][:, None, :]).any(axis=(1, 2))
    a, b = a[~share], b[~share]
    hit = _edges_hit(T[a], T[b]) | _edges_hit(T[b], T[a])
    return np.stack([a[hit], b[hit]], axis=1)


def _edges_hit(T1, T2, eps=1e-12):
    """Whether any edge of triangle T1[i] crosses triangle T2[i] (Moller-Trumbore)."""
    out = np.zeros(len(T1), bool)
    e1 = T2[:, 1] - T2[:, 0]
    e2 = T2[:, 2] - T2[:, 0]
    for k in range(3):
        o = T1[:, k]
        d = T1[:, (k + 1) % 3] - o
        p = np.cross(d, e2)
        det = np.einsum("ij,ij->i", e1, p)
        ok = np.abs(det) > eps
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        s = o - T2[:, 0]
        u = np.einsum("ij,ij->i", s, p) * inv
        q = np.cross(s, e1)
        v = np.einsum("ij,ij->i", d, q) * inv
        t = np.einsum("ij,ij->i", e2, q) * inv
        out |= ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0) & (t <= 1)
    return out
