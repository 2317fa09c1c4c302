"""Quality of a quad mesh: topology (closed, manifold, pure quad, valences) and geometry
(corner angles, scaled Jacobian, inverted quads, alignment with a field, Hausdorff distance).

Corner ``k`` of quad ``(q0, q1, q2, q3)`` has the sides ``e1 = x[k+1] - x[k]``
and ``e2 = x[k-1] - x[k]``; its scaled Jacobian is
``(e1 x e2) . n / (|e1| |e2|)`` with ``n`` the quad's unit normal (the sum of
its four corner cross products, as in the Verdict library), so 1 is a right
angle and a value <= 0 a reflex or folded corner. A quad is *inverted* when
any corner's scaled Jacobian is <= 0 or its normal points against the input
surface's normal there (:func:`surface_normals_at`).
"""

from __future__ import annotations

import numpy as np

from rigkit.core.topology import fan_triangulate
from rigkit.field.quad.base import normalized, polygon_defects, project_tangent


def surface_tree(V, F):
    """libigl's AABB tree of the triangle mesh ``(V, F)``, for the ``tree`` argument of the functions here.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> int(closest_points(V, F, np.array([[0.2, 0.2, 1.0]]), surface_tree(V, F))[1][0])
    0
    """
    import igl  # deferred: libigl is a core dependency but loads slowly (0.3 s), only for measurements

    tree = igl.AABB()
    tree.init(V, F)
    return tree


def closest_points(V, F, X, tree=None):
    """Squared distances, closest faces and closest points of ``X`` on the triangle mesh ``(V, F)`` (libigl AABB).

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> d, f, C = closest_points(V, np.array([[0, 1, 2]]), np.array([[0.2, 0.2, 1.0]]))
    >>> round(float(d[0]), 9), int(f[0]), np.round(C[0], 9).tolist()
    (1.0, 0, [0.2, 0.2, 0.0])
    """
    if tree is None:
        tree = surface_tree(V, F)
    return tree.squared_distance(V, F, np.ascontiguousarray(X, dtype=np.float64))


def corner_measures(X, QF, surface_normals=None) -> tuple[np.ndarray, np.ndarray]:
    """Corner angles (degrees) and scaled Jacobians of every quad corner, each (k, 4).

    Parameters
    ----------
    X : (n, 3) float
    QF : (k, 4) int
    surface_normals : (k, 3) float, optional
        The input surface's normal at each quad; a quad whose own normal points
        against it gets all four scaled Jacobians negated.

    Examples
    --------
    >>> X = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> ang, sj = corner_measures(X, np.array([[0, 1, 2, 3]]), np.array([[0.0, 0, -1]]))
    >>> ang.round(6).tolist(), sj.round(6).tolist()
    ([[90.0, 90.0, 90.0, 90.0]], [[-1.0, -1.0, -1.0, -1.0]])
    """
    Xq = X[QF]
    u = normalized((np.roll(Xq, -1, axis=1) - Xq).reshape(-1, 3)).reshape(-1, 4, 3)
    w = normalized((np.roll(Xq, 1, axis=1) - Xq).reshape(-1, 3)).reshape(-1, 4, 3)
    ang = np.degrees(np.arccos(np.clip((u * w).sum(2), -1.0, 1.0)))
    c = np.cross(u, w)
    nq = normalized(c.sum(1))
    sj = (c * nq[:, None, :]).sum(2)
    if surface_normals is not None:
        sj = sj * np.where((nq * surface_normals).sum(1) < 0, -1.0, 1.0)[:, None]
    return ang, sj


def surface_normals_at(V, F, X, QF, tree=None) -> np.ndarray:
    """The input surface's normal at each quad, (k, 3): the mean normal of the input faces nearest its four corners.

    (At the corners, not at the centre: a quad over a thin tip has its centre
    inside the solid, where the nearest face can be on any side.)

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [4, 0, 0], [0, 4, 0]])
    >>> X = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> surface_normals_at(V, np.array([[0, 1, 2]]), X, np.array([[0, 1, 2, 3]])).tolist()
    [[0.0, 0.0, 1.0]]
    """
    _, f, _ = closest_points(V, F, X, tree)
    FN = normalized(np.cross(V[F[f, 1]] - V[F[f, 0]], V[F[f, 2]] - V[F[f, 0]]))
    return normalized(FN[QF].sum(axis=1))


def field_deviation(X, QF, V, F, raw, tree=None) -> np.ndarray:
    """Angle (degrees, 0..45) between every quad side and the nearest direction of the field at the closest input face.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [4, 0, 0], [0, 4, 0]]); raw = np.array([[[1.0, 0, 0], [0, 1, 0]]])
    >>> X = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> field_deviation(X, np.array([[0, 1, 2, 3]]), V, np.array([[0, 1, 2]]), raw).round(6).tolist()
    [0.0, 0.0, 0.0, 0.0]
    """
    a = QF.ravel()
    b = np.roll(QF, -1, axis=1).ravel()
    _, f, _ = closest_points(V, F, 0.5 * (X[a] + X[b]), tree)
    FN = normalized(np.cross(V[F[f, 1]] - V[F[f, 0]], V[F[f, 2]] - V[F[f, 0]]))
    u = normalized(project_tangent(raw[f, 0], FN))
    t = project_tangent(X[b] - X[a], FN)
    th = np.degrees(np.arctan2((t * np.cross(FN, u)).sum(1), (t * u).sum(1)))
    r = np.mod(th, 90.0)
    return 45.0 - np.abs(r - 45.0)


def mean_edge(X, QF) -> float:
    """Mean length of the quad mesh's sides (each shared side counted once per quad).

    Examples
    --------
    >>> mean_edge(np.array([[0.0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]]), np.array([[0, 1, 2, 3]]))
    1.5
    """
    return float(np.linalg.norm(X[QF] - X[np.roll(QF, -1, axis=1)], axis=2).mean())


def quad_stats(X, QF, V, F, raw=None, tree=None) -> dict:
    """The statistics ``rigkit quad --json`` reports for the quad mesh ``(X, QF)`` made from ``(V, F)``.

    ``tree``: :func:`surface_tree` of ``(V, F)`` when the caller has one.

    Returns
    -------
    dict
        ``quads``, ``vertices``, ``closed_manifold`` (bool), ``open_edges``,
        ``duplicate_edges``, ``pinched_vertices``, ``irregular_vertices``
        (valence != 4), ``valence_2`` (doublets), ``valence_histogram``,
        ``angle_deviation_mean_deg`` (mean ``|corner - 90|``),
        ``scaled_jacobian_min`` / ``_mean``, ``inverted_quads``,
        ``field_deviation_mean_deg`` (when ``raw`` is given),
        ``hausdorff`` and ``hausdorff_rel`` (two-sided, over vertices, and
        relative to the input's bounding-box diagonal).

    Examples
    --------
    A cube made of six quads, measured against its own triangulation:

    >>> X = np.array([[x, y, z] for x in (0., 1.) for y in (0., 1.) for z in (0., 1.)])
    >>> QF = np.array([[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]])
    >>> F, _ = fan_triangulate(QF)
    >>> s = quad_stats(X, QF, X, F)
    >>> s["quads"], s["closed_manifold"], s["irregular_vertices"], s["inverted_quads"], s["hausdorff"]
    (6, True, 8, 0, 0.0)
    """
    QF = np.asarray(QF, dtype=np.int64)
    n = len(X)
    d = polygon_defects(QF, n)
    val = np.bincount(np.concatenate([QF.ravel(), np.roll(QF, -1, axis=1).ravel()]), minlength=n) // 2
    used = np.zeros(n, bool)
    used[QF.ravel()] = True
    if tree is None:
        tree = surface_tree(V, F)
    d2, _, _ = closest_points(V, F, X, tree)
    ang, sj = corner_measures(X, QF, surface_normals_at(V, F, X, QF, tree))
    T, _ = fan_triangulate(QF)
    back, _, _ = closest_points(X, T, V)
    diag = float(np.linalg.norm(V.max(0) - V.min(0)))
    h = float(np.sqrt(max(d2.max(), back.max())))
    hist = np.bincount(val[used])
    out = {
        "quads": int(len(QF)),
        "vertices": int(used.sum()),
        "closed_manifold": bool(d["open_edges"] == 0 and d["duplicate_edges"] == 0 and d["pinched_vertices"] == 0),
        "open_edges": d["open_edges"],
        "duplicate_edges": d["duplicate_edges"],
        "pinched_vertices": d["pinched_vertices"],
        "irregular_vertices": int(np.count_nonzero(used & (val != 4))),
        "valence_2": int(np.count_nonzero(used & (val == 2))),
        "valence_histogram": {int(k): int(c) for k, c in enumerate(hist) if c},
        "angle_deviation_mean_deg": float(np.abs(ang - 90.0).mean()),
        "scaled_jacobian_min": float(sj.min()),
        "scaled_jacobian_mean": float(sj.min(axis=1).mean()),
        "inverted_quads": int(np.count_nonzero(sj.min(axis=1) <= 0)),
        "hausdorff": h,
        "hausdorff_rel": h / diag if diag > 0 else 0.0,
    }
    if raw is not None:
        out["field_deviation_mean_deg"] = float(field_deviation(X, QF, V, F, raw, tree).mean())
    return out
