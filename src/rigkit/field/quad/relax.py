"""Shape relaxation of a quad mesh on the input surface: every quad pulled towards a square turned towards the field.

One relaxation step is a local fit and a global solve. **Local**, per quad
(vectorised over all of them): in the quad's own plane, with its corners as
complex numbers ``z_k`` around their mean ``c``, the best similarity fit of
the square ``c + s t_k`` (``t_k = i^k``; least squares:
``s = mean(conj(t_k) (z_k - c))``) gives each corner a target offset from
the centre. The fit's rotation is then turned by ``align`` times the angle
between the square's sides and the nearest direction of the field at the
quad (the 4-RoSy mean of the field's vectors at the input face nearest the
quad's centre): ``align = 0`` only squares the quads up, ``align = 1`` also
turns each quad fully onto the field. **Global** (:class:`SquareSolve`):
every vertex moves in its tangent plane by the displacement ``u`` that
minimises, over all quads at once, the squared distance of each quad's
centred corners to its square's offsets, plus ``DAMPING |u|^2`` (it fixes
the translation the offsets leave free and keeps the step local): one
sparse 2n x 2n solve. Moving every vertex to the mean of its quads' square
corners instead (a Jacobi step of the same problem) spreads a correction by
one ring per step; on the arm at 5k quads 30 such steps left the corner
deviation at 6.36 degrees, 100 (after 30 Laplacian steps) at 5.72, where
10 global steps give 5.34.

Why the turn: the extraction leaves quad sides some degrees off the field,
and the field (with sample poses, the skin's principal stretch directions,
:mod:`~rigkit.field.quad.strain`) is what keeps corners right under
deformation. That matters only where the skin bends, so ``align`` can be
given per input face: :func:`joint_zone` of the skinning weights (0 on rigid
parts, where a square is all a quad needs; 1 where bones blend). Measured on
the arm, the creature and the armadillo at 5k quads (docs/quad.md,
``bench/quad_settings.py --study relax``): squaring alone gives the lowest
corner deviation but lets the joints deform up to 25 % more with sample
poses; turning by 0.75 in the joint zone keeps most of the joints' gain.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from rigkit.core.geometry import scatter_sum
from rigkit.field.quad.base import normalized, project_tangent, tangent_basis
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


def square_offsets(X, QF, V, F, raw, align, tree=None) -> np.ndarray:
    """Each quad's field-turned best-fit square (q, 4, 3): its corners' offsets from the quad's centre.

    ``raw`` (m, k, 3): the field on the input ``(V, F)``; with ``align = 0``
    it is not read (pass None). ``align``: one number, or one per input face
    (each quad takes that of the input face nearest its centre).

    Examples
    --------
    A rhombus in the plane, its sides at 0 and 60 degrees, squared up
    (``align = 0``): the four offsets form a square around the centre.

    >>> X = np.array([[0.0, 0, 0], [1, 0, 0], [1.5, 0.866, 0], [0.5, 0.866, 0]])
    >>> D = square_offsets(X, np.array([[0, 1, 2, 3]]), None, None, None, 0.0)[0]
    >>> d = np.linalg.norm(D - np.roll(D, 1, axis=0), axis=1)
    >>> bool(np.allclose(d, d[0])), bool(np.allclose((D[1] - D[0]) @ (D[3] - D[0]), 0)), bool(np.allclose(D.sum(0), 0))
    (True, True, True)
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
    return W.real[..., None] * e1[:, None] + W.imag[..., None] * e2[:, None]


#: weight of ``|u|^2`` against the squares' fit in :class:`SquareSolve` (the fit's non-translation modes weigh 1)
DAMPING = 0.05


class SquareSolve:
    """The global step of the relaxation on a fixed quad topology (see the module docstring).

    ``step(X, N, D)``: the positions ``X + B u`` (``B`` the tangent bases of
    the normals ``N``) minimising ``sum_q sum_k |x_qk - c_q - D_qk|^2 +
    DAMPING |u|^2``, ``D`` the squares' offsets (:func:`square_offsets`).
    The quads' centring operator ``M = sum_q (I - 11^T / 4)`` over their
    corners is built once; the tangent system ``B^T (M x I3) B + DAMPING I``
    changes with the normals and is solved once per step by conjugate
    gradients (scipy): each quad's block has eigenvalues 0 and 1, so by
    Gershgorin the system's condition number is at most
    ``(1.5 v + DAMPING) / DAMPING`` (``v`` the largest valence), whatever the
    mesh size; about 90 iterations to 1e-8, 0.07 s at 30k quads where
    a sparse LU takes 0.36 s.

    Examples
    --------
    One step takes a flat rhombus most of the way to a square (the damping
    keeps 5 %):

    >>> X = np.array([[0.0, 0, 0], [1, 0, 0], [1.5, 0.866, 0], [0.5, 0.866, 0]])
    >>> QF = np.array([[0, 1, 2, 3]]); N = np.tile([0.0, 0, 1], (4, 1))
    >>> Y = SquareSolve(QF, 4).step(X, N, square_offsets(X, QF, None, None, None, 0.0))
    >>> u, w = Y[1] - Y[0], Y[3] - Y[0]
    >>> round(float(np.degrees(np.arccos(u @ w / np.linalg.norm(u) / np.linalg.norm(w)))), 1)  # was 60
    88.5
    """

    def __init__(self, QF: np.ndarray, n: int):
        a = np.repeat(QF, 4, axis=1).ravel()
        b = np.tile(QF, (1, 4)).ravel()
        w = np.tile((np.eye(4) - 0.25).ravel(), len(QF))
        self.M3 = sp.kron(sp.coo_matrix((w, (a, b)), shape=(n, n)).tocsr(), sp.identity(3), format="csr")
        self.QF, self.n = QF, n
        # the tangent bases' matrix B (3n, 2n): vertex i's rows 3i..3i+2 hold its two tangent vectors in
        # columns 2i, 2i+1; only the values change from step to step
        self.B_rows = np.repeat(np.arange(3 * n), 2)
        self.B_cols = np.tile([0, 1], 3 * n) + 2 * np.repeat(np.arange(n), 6)

    def step(self, X: np.ndarray, N: np.ndarray, D: np.ndarray) -> np.ndarray:
        n = self.n
        qv = self.QF.ravel()
        rhs = scatter_sum(qv, D.reshape(-1, 3), n)
        B1, B2 = tangent_basis(N)
        B = sp.csr_matrix((np.stack([B1, B2], 2).ravel(), (self.B_rows, self.B_cols)), shape=(3 * n, 2 * n))
        K = (B.T @ self.M3 @ B + DAMPING * sp.identity(2 * n)).tocsr()
        r = B.T @ (rhs.ravel() - self.M3 @ X.ravel())
        u, info = spla.cg(K, r, rtol=1e-8, maxiter=1000)
        if info != 0:  # pragma: no cover - the damping bounds the condition number; never seen
            u = spla.spsolve(K.tocsc(), r)
        u = u.reshape(n, 2)
        return X + u[:, :1] * B1 + u[:, 1:] * B2
