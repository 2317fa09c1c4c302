"""Shape relaxation of a quad mesh on the input surface: every quad pulled towards a square turned towards the field.

One relaxation step, per quad (vectorised over all of them): in the quad's
own plane, with its corners as complex numbers ``z_k`` around their mean
``c``, the best similarity fit of the square ``c + s t_k`` (``t_k = i^k``;
least squares: ``s = mean(conj(t_k) (z_k - c))``) gives each corner a
target. The fit's rotation is then turned by ``align`` times the angle
between the square's sides and the nearest direction of the field at the
quad (the 4-RoSy mean of the field's vectors at the input face nearest the
quad's centre): ``align = 0`` only squares the quads up, ``align = 1`` also
turns each quad fully onto the field. A vertex's target is the mean of its
quads' targets.

Why the turn: the extraction leaves quad sides some degrees off the field,
and the field (with sample poses, the skin's principal stretch directions,
:mod:`~rigkit.field.quad.strain`) is what keeps corners right under
deformation. That matters only where the skin bends, so ``align`` can be
given per input face: :func:`joint_zone` of the skinning weights (0 on rigid
parts, where a square is all a quad needs; 1 where bones blend). Measured on
the arm, the creature and the armadillo at 5k quads (docs/quad.md,
``bench/quad_settings.py --study relax``): squaring alone gives the lowest
corner deviation but lets the joints deform up to 14 % more with sample
poses; turning by 0.75 in the joint zone lowers the joint measure by
0.3-4.6 % against half a turn everywhere, the corner deviation within
-0.3..+0.35 degrees.
"""

from __future__ import annotations

import numpy as np

from rigkit.field.quad.base import normalized, project_tangent
from rigkit.field.quad.metrics import closest_points

#: the square's corners as complex numbers, in the quad's corner order
_SQUARE = np.array([1.0, 1.0j, -1.0, -1.0j])


def field_angle(raw_at: np.ndarray, e1: np.ndarray, e2: np.ndarray) -> np.ndarray:
    """Angle in ``(-pi/4, pi/4]`` of the 4-RoSy mean of the vectors ``raw_at`` (q, k, 3) in the frames ``(e1, e2)``.

    Examples
    --------
    >>> e1, e2 = np.array([[1.0, 0, 0]]), np.array([[0.0, 1, 0]])
    >>> round(float(np.degrees(field_angle(np.array([[[0.0, 2, 0], [-1, 0.05, 0]]]), e1, e2)[0])), 3)
    -1.431
    """
    z = np.zeros(len(e1), complex)
    for k in range(raw_at.shape[1]):
        u = raw_at[:, k]
        z += np.exp(4j * np.arctan2((u * e2).sum(1), (u * e1).sum(1)))
    return np.angle(z) / 4.0


#: a face whose largest bone weight is at least this is rigid (zone 0); at most JOINT_FULL, fully in a joint (zone 1)
RIGID_WEIGHT = 0.99
JOINT_FULL = 0.9


def joint_zone(F: np.ndarray, W: np.ndarray) -> np.ndarray:
    """How much each face (m,) lies in a joint's blend zone, 0..1, from the skinning weights ``W`` (n, b).

    ``1 - w`` ramped between :data:`RIGID_WEIGHT` and :data:`JOINT_FULL`,
    ``w`` the largest of the face's mean bone weights: 0 where one bone moves
    the face alone (rigid, nothing to deform), 1 where two or more blend.

    Examples
    --------
    >>> W = np.array([[1.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.5, 0.5]])
    >>> joint_zone(np.array([[0, 1, 2], [1, 2, 3]]), W).round(3).tolist()
    [0.0, 1.0]
    """
    top = np.asarray(W, dtype=np.float64)[F].mean(axis=1).max(axis=1)
    return np.clip((RIGID_WEIGHT - top) / (RIGID_WEIGHT - JOINT_FULL), 0.0, 1.0)


def square_targets(X, QF, V, F, raw, align, tree=None) -> np.ndarray:
    """Each vertex's target position (n, 3): the mean over its quads of the field-turned best-fit squares' corners.

    ``raw`` (m, k, 3): the field on the input ``(V, F)``; with ``align = 0``
    it is not read (pass None). ``align``: one number, or one per input face
    (each quad takes that of the input face nearest its centre).

    Examples
    --------
    A rhombus in the plane, its sides at 0 and 60 degrees, squared up
    (``align = 0``): the four targets form a square with the same centre.

    >>> X = np.array([[0.0, 0, 0], [1, 0, 0], [1.5, 0.866, 0], [0.5, 0.866, 0]])
    >>> T = square_targets(X, np.array([[0, 1, 2, 3]]), None, None, None, 0.0)
    >>> d = np.linalg.norm(T - np.roll(T, 1, axis=0), axis=1)
    >>> bool(np.allclose(d, d[0])), bool(np.allclose((T[1] - T[0]) @ (T[3] - T[0]), 0))
    (True, True)
    >>> bool(np.allclose(T.mean(0), X.mean(0)))
    True
    """
    P = X[QF]  # (q, 4, 3)
    c = P.mean(axis=1)
    nrm = normalized(np.cross(P[:, 2] - P[:, 0], P[:, 3] - P[:, 1]))
    e1 = normalized(project_tangent(P[:, 1] - P[:, 0] + P[:, 2] - P[:, 3], nrm))
    e2 = np.cross(nrm, e1)
    D = P - c[:, None]
    z = (D * e1[:, None]).sum(2) + 1j * (D * e2[:, None]).sum(2)
    s = (np.conj(_SQUARE)[None] * z).sum(axis=1) / 4.0
    if np.any(np.asarray(align) > 0):
        _, f, _ = closest_points(V, F, c, tree)
        a = align[f] if np.ndim(align) else align
        # the square's sides run at arg(s) + 45 degrees; turn them towards the field's nearest direction
        off = np.mod(field_angle(raw[f], e1, e2) - np.angle(s), np.pi / 2) - np.pi / 4
        s = s * np.exp(1j * a * off)
    W = s[:, None] * _SQUARE[None]
    T = c[:, None] + W.real[..., None] * e1[:, None] + W.imag[..., None] * e2[:, None]
    n = len(X)
    qv = QF.ravel()
    cnt = np.maximum(np.bincount(qv, minlength=n), 1).astype(float)
    return np.stack([np.bincount(qv, weights=T[..., k].ravel(), minlength=n) for k in range(3)], axis=1) / cnt[:, None]
