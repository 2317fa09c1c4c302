"""Deformation transfer (Sumner & Popovic 2004) with one factorisation for all blendshapes.

Every triangle ``(v1, v2, v3)`` gets a fourth vertex ``v4 = v1 + n / sqrt(|n|)``
(``n`` the unnormalised normal) so that its frame ``[v2-v1, v3-v1, v4-v1]`` is
invertible; the deformation gradient of a deformed copy is
``frame(deformed) @ inv(frame(rest))``. The unknowns are the offsets of all
mesh vertices and of the fourth vertices; the least-squares system
``A^T W A x = A^T W c`` (``W`` the triangle areas) is factorised once and
solved for every blendshape (and every coordinate) at the same time.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from rigkit.core.errors import InputError
from rigkit.core.solvers import factorize
from rigkit.core.topology import connected_components
from rigkit.face.align import procrustes


def triangle_frames(V, F) -> np.ndarray:
    """Frames ``[v2-v1, v3-v1, n/sqrt|n|]`` as columns, (m, 3, 3); batched for V (k, n, 3) -> (k, m, 3, 3)."""
    V = np.asarray(V, dtype=np.float64)
    e1 = V[..., F[:, 1], :] - V[..., F[:, 0], :]
    e2 = V[..., F[:, 2], :] - V[..., F[:, 0], :]
    nrm = np.cross(e1, e2)
    ln = np.linalg.norm(nrm, axis=-1, keepdims=True)
    e3 = nrm / np.sqrt(np.maximum(ln, np.finfo(float).tiny))
    return np.stack([e1, e2, e3], axis=-1)


class GradientOperator:
    """Delta deformation gradients of a rest mesh and their factorised inverse (Poisson-type solve).

    Parameters
    ----------
    V0 : (n, 3) float array
        Rest positions (the actor's neutral).
    F : (m, 3) int array
        Triangles.
    fixed : int array, optional
        Vertices whose offset is held at zero (stationary vertices). Default:
        one vertex per connected component (its lowest index), which only fixes
        the translation. Unreferenced vertices are always fixed.

    Notes
    -----
    ``A`` is ``(3m, n+m)``: row ``(t, c)`` gives column ``c`` of the gradient of
    triangle ``t`` as a combination of the four local vertices. The normal
    matrix ``A^T W A`` restricted to the free unknowns is factorised once at
    construction; :meth:`solve` takes any number of gradient fields.
    """

    def __init__(self, V0, F, fixed=None):
        V0 = np.asarray(V0, dtype=np.float64)
        F = np.asarray(F, dtype=np.int64)
        n, m = len(V0), len(F)
        self.V0, self.F, self.n, self.m = V0, F, n, m
        frames = triangle_frames(V0, F)
        det = np.linalg.det(frames)
        if (np.abs(det) <= np.finfo(float).eps * np.abs(frames).max() ** 3).any():
            raise InputError(f"{int((np.abs(det) <= 0).sum())} triangles are degenerate in the rest mesh")
        Q = np.linalg.inv(frames)  # (m, 3, 3)
        self.Q = Q
        self.area = 0.5 * np.linalg.norm(np.cross(frames[:, :, 0], frames[:, :, 1]), axis=1)
        K = np.empty((m, 4, 3))
        K[:, 0, :] = -Q.sum(axis=1)
        K[:, 1:, :] = Q
        cols = np.stack([F[:, 0], F[:, 1], F[:, 2], n + np.arange(m)], axis=1)  # (m, 4)
        rows = 3 * np.arange(m)[:, None, None] + np.arange(3)[None, None, :]  # (m, 1, 3)
        rows = np.broadcast_to(rows, (m, 4, 3))
        colsb = np.broadcast_to(cols[:, :, None], (m, 4, 3))
        A = sp.csr_matrix((K.ravel(), (rows.ravel(), colsb.ravel())), shape=(3 * m, n + m))
        self.A = A
        used = np.zeros(n, bool)
        used[F.ravel()] = True
        if fixed is None:
            ncomp, lab = connected_components(F, n)
            first = np.full(ncomp, n)
            np.minimum.at(first, lab[used], np.nonzero(used)[0])
            fixed = first[first < n]
        fixed = np.unique(np.concatenate([np.asarray(fixed, dtype=np.int64).ravel(), np.nonzero(~used)[0]]))
        if len(fixed) and (fixed.min() < 0 or fixed.max() >= n):
            raise InputError(f"fixed vertex index out of range [0, {n})")
        self.fixed = fixed
        free = np.ones(n + m, bool)
        free[fixed] = False
        self.free = np.nonzero(free)[0]
        self.Af = A[:, self.free].tocsc()
        w = np.repeat(self.area, 3)
        self.AfT_W = (self.Af.T.multiply(w[None, :])).tocsr()
        L = (self.AfT_W @ self.Af).tocsc()
        self.factor = factorize(L, what="deformation-transfer normal")

    def gradients(self, V) -> np.ndarray:
        """Delta gradients ``frame(V) inv(frame(V0)) - I`` of deformed positions: (m,3,3) or (k,m,3,3)."""
        G = triangle_frames(V, self.F) @ self.Q
        G[..., 0, 0] -= 1.0
        G[..., 1, 1] -= 1.0
        G[..., 2, 2] -= 1.0
        return G

    def apply(self, X) -> np.ndarray:
        """Delta gradients of full offsets ``X`` (n+m, 3) or (k, n+m, 3) (fourth vertices included), linear in ``X``."""
        X = np.asarray(X, dtype=np.float64)
        single = X.ndim == 2
        if single:
            X = X[None]
        k = len(X)
        Y = self.A @ np.transpose(X, (1, 0, 2)).reshape(self.n + self.m, 3 * k)  # (3m, 3k)
        G = np.transpose(Y.reshape(self.m, 3, k, 3), (2, 0, 3, 1))  # (k, m, d, c)
        return G[0] if single else G

    def solve(self, D, full: bool = False) -> np.ndarray:
        """Vertex offsets whose delta gradients best match ``D`` (m,3,3) or (k,m,3,3) -> (n,3) or (k,n,3).

        Minimises ``sum_t area_t ||grad_t(x) - D_t||_F^2`` with the fixed
        vertices held at zero offset, for all ``k`` fields with one factorisation.
        With ``full`` the fourth-vertex offsets are returned too: (k, n+m, 3).
        """
        D = np.asarray(D, dtype=np.float64)
        single = D.ndim == 3
        if single:
            D = D[None]
        k = len(D)
        # rhs row (t, c), column (shape, d) = D[shape, t, d, c]
        rhs = np.transpose(D, (1, 3, 0, 2)).reshape(3 * self.m, 3 * k)
        Xf = self.factor.solve(self.AfT_W @ rhs)
        nn = self.n + self.m if full else self.n
        X = np.zeros((self.n + self.m, 3 * k))
        X[self.free] = Xf
        out = np.transpose(X[:nn].reshape(nn, k, 3), (1, 0, 2))
        return out[0] if single else out


def deformation_transfer(source_neutral, source_deltas, target_neutral, F, fixed=None, operator=None,
                         source_gradients=None, full: bool = False):
    """Transfer blendshape offsets from a source neutral to a target neutral of the same topology.

    Parameters
    ----------
    source_neutral : (n, 3) float array
    source_deltas : (k, n, 3) float array
        Source blendshapes as offsets from ``source_neutral``.
    target_neutral : (n, 3) float array
    F : (m, 3) int array
        Triangles (quads triangulated).
    fixed : int array, optional
        Stationary vertices (offset zero); see :class:`GradientOperator`.
    operator : GradientOperator, optional
        A factorised operator on ``target_neutral`` to reuse.
    source_gradients : (k, m, 3, 3) array, optional
        Precomputed source delta gradients (e.g. combo correctives); then
        ``source_deltas`` is ignored.
    full : bool
        Return the fourth-vertex offsets too, (k, n+m, 3).

    Returns
    -------
    deltas : (k, n, 3) float array
        Target blendshape offsets.
    operator : GradientOperator
        The operator on the target neutral (reuse it for the refinement).

    Notes
    -----
    The target is first aligned to the source by a similarity transform
    (Procrustes with scale over all vertices) and the source gradients are
    expressed in the target's frame (``R^T G R``), so the result does not depend
    on where the target sits or how large it is: transferring onto a rotated,
    translated and uniformly scaled copy of the source returns the rotated and
    scaled source offsets exactly, and onto the source itself the source offsets.
    """
    S0 = np.asarray(source_neutral, dtype=np.float64)
    T0 = np.asarray(target_neutral, dtype=np.float64)
    F = np.asarray(F, dtype=np.int64)
    if operator is None:
        operator = GradientOperator(T0, F, fixed=fixed)
    R, _, _ = procrustes(T0, S0, scale=True)  # target -> source
    if source_gradients is None:
        source_gradients = shape_gradients(S0, S0 + np.asarray(source_deltas, dtype=np.float64), F)
    G = R.T @ np.asarray(source_gradients, dtype=np.float64) @ R  # the gradients in the target frame
    return operator.solve(G, full=full), operator


def shape_gradients(source_neutral, source_shapes, F) -> np.ndarray:
    """Delta gradients (k, m, 3, 3) of full source shapes (k, n, 3) relative to ``source_neutral``."""
    F = np.asarray(F, dtype=np.int64)
    Q = np.linalg.inv(triangle_frames(np.asarray(source_neutral, dtype=np.float64), F))
    G = triangle_frames(np.asarray(source_shapes, dtype=np.float64), F) @ Q
    G[..., [0, 1, 2], [0, 1, 2]] -= 1.0
    return G
