r"""Principal matching and singularity indices of N-direction fields (N = 4 here).

A face holds ``N`` vectors sorted counter-clockwise, ``Z[f, 0..N-1]`` (complex,
in the face frame). Across an interior edge ``f -> g`` the vectors of ``f`` are
transported by the edge connection ``T = e_g / e_f`` (see
:mod:`rigkit.field.frames`). A *matching* ``m`` pairs vector ``i`` of ``f``
with vector ``i + m (mod N)`` of ``g``; its *effort* is the summed rotation

.. math:: \epsilon(m) = \sum_i \arg\!\big(Z_g[i+m] \,/\, (T\,Z_f[i])\big),
          \quad \arg \in (-\pi, \pi] .

The principal matching is the ``m`` of least :math:`|\epsilon(m)|` (as in
Directional's ``principal_matching``). Around an interior vertex ``v`` with
angle defect :math:`K_v`, crossing its edges counter-clockwise,

.. math:: N\,\mathrm{ind}(v) = \frac{N K_v + \sum_{e \ni v} \pm\epsilon_e}{2\pi}

is an integer for *any* matching (the angles telescope and the connection's
holonomy around ``v`` is :math:`K_v`), and summed over a closed mesh the
efforts cancel pairwise, so :math:`\sum_v \mathrm{ind}(v) = \sum_v K_v / 2\pi = \chi`
(discrete Gauss-Bonnet). Indices are returned as integers in units of ``1/N``.

Sign: face ``f = EF[e, 0]`` contains the half-edge ``a -> b``; turning
counter-clockwise around ``a`` one crosses the edge from ``g`` to ``f``
(contributing :math:`-\epsilon_e`), around ``b`` from ``f`` to ``g``
(:math:`+\epsilon_e`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def principal_matching(Z: np.ndarray, EF: np.ndarray, ef: np.ndarray, eg: np.ndarray,
                       theta: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Principal matching and effort on every interior edge.

    Parameters
    ----------
    Z : (m, N) complex
        Vectors per face, counter-clockwise.
    EF : (e, 2) int
        Faces ``(f, g)`` of every interior edge.
    ef, eg : (e,) complex
        Unit edge vector in the frames of ``f`` and ``g``.
    theta : (m, N) float, optional
        ``np.angle(Z)`` when the caller has it already.

    Returns
    -------
    matching : (e,) int in ``[0, N)``
        Vector ``i`` of ``f`` goes to vector ``(i + matching) % N`` of ``g``.
    effort : (e,) float
        The principal effort, summed over the ``N`` vectors.
    """
    N = Z.shape[1]
    th = np.angle(Z) if theta is None else theta  # (m, N)
    t = np.angle(eg) - np.angle(ef)  # transport angle of every edge
    thf = th[EF[:, 0]] + t[:, None]  # transported angles of f's vectors
    thg = th[EF[:, 1]]
    eff = np.empty((len(EF), N))
    d = np.empty_like(thf)
    w = np.empty_like(thf)
    for k in range(N):  # matching k: vector i of f -> vector i + k of g
        np.subtract(np.roll(thg, -k, axis=1), thf, out=d)
        np.divide(d, 2.0 * np.pi, out=w)
        np.rint(w, out=w)
        w *= 2.0 * np.pi
        d -= w  # wrapped to [-pi, pi]
        eff[:, k] = d.sum(axis=1)
    matching = np.argmin(np.abs(eff), axis=1)
    effort = np.take_along_axis(eff, matching[:, None], axis=1)[:, 0]
    return matching.astype(np.int64), effort


@dataclass(frozen=True, eq=False)
class Singularities:
    """Singular vertices of an N-direction field.

    Attributes
    ----------
    N : int
    index : (n,) int
        ``N * index`` of every vertex (0 on boundary and unused vertices).
    vertices : (k,) int
        Singular vertices (``index != 0``), ascending.
    indices : (k,) int
        Their indices in units of ``1/N``.
    max_residual : float
        Largest distance of ``(N K_v + sum of efforts) / 2 pi`` from an integer
        (rounding error only; a large value would mean an inconsistent connection).
    """

    N: int
    index: np.ndarray
    vertices: np.ndarray
    indices: np.ndarray
    max_residual: float

    @property
    def count(self) -> int:
        """Number of singular vertices."""
        return int(self.vertices.size)

    @property
    def index_sum(self) -> float:
        """Sum of the indices (in whole units, i.e. divided by ``N``)."""
        return float(self.index.sum()) / self.N


def singularities(effort: np.ndarray, EV: np.ndarray, angle_defect: np.ndarray, interior: np.ndarray, N: int = 4) -> Singularities:
    """Vertex indices from the matching efforts and the angle defects.

    Parameters
    ----------
    effort : (e,) float
        Principal efforts on the interior edges (direction ``EF[:, 0] -> EF[:, 1]``).
    EV : (e, 2) int
        Interior edges ``(a, b)``, ``EF[:, 0]`` containing ``a -> b``.
    angle_defect : (n,) float
    interior : (n,) bool
        Vertices whose index is defined (used, not on a boundary).
    N : int

    Returns
    -------
    Singularities
    """
    n = angle_defect.shape[0]
    s = np.bincount(EV[:, 1], weights=effort, minlength=n) - np.bincount(EV[:, 0], weights=effort, minlength=n)
    raw = (N * angle_defect + s) / (2.0 * np.pi)
    idx = np.rint(raw).astype(np.int64)
    idx[~interior] = 0
    res = float(np.max(np.abs(raw - np.rint(raw))[interior])) if interior.any() else 0.0
    verts = np.flatnonzero(idx)
    return Singularities(N=N, index=idx, vertices=verts, indices=idx[verts], max_residual=res)


def orthogonal_cross(X0: np.ndarray) -> np.ndarray:
    """The orthogonal cross with the same ``X0``: the roots of ``z^4 + X0``.

    Parameters
    ----------
    X0 : (m,) complex array

    Returns
    -------
    Z : (m, 4) complex array
        The four roots per face, counter-clockwise.

    Notes
    -----
    For an orthogonal PolyVector (``X2 = 0``) this is the field itself; in
    general it is the field's closest cross in the sense of dropping ``X2``.
    """
    r = (-X0 + 0j) ** 0.25
    Z = r[:, None] * (1j ** np.arange(4))[None, :]
    order = np.argsort(np.angle(Z), axis=1, kind="stable")
    return np.take_along_axis(Z, order, axis=1)
