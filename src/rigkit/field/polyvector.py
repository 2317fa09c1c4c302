r"""Rig-guided PolyVector fields: energies, their discretisation and the solve.

Representation
--------------
Each face ``f`` carries two directions ``u, v`` (the four vectors
``u, v, -u, -v``), complex numbers in the face frame (see
:mod:`rigkit.field.frames`), encoded by the even polynomial

.. math:: P_f(z) = z^4 + X_{2,f} z^2 + X_{0,f},\qquad
          X_2 = -(u^2+v^2),\quad X_0 = u^2 v^2 .

The unknowns are the coefficient pairs ``x_f = (X0_f, X2_f)`` in
:math:`\mathbb{C}^2`. ``u^2, v^2`` are the roots of ``w^2 + X2 w + X0``.

Alignment: the distance to a set of PolyVectors
------------------------------------------------
For a unit projected bone ``v`` (``|v| = 1``) let
:math:`S_v = \{x : P_x(v) = 0\} = \{x : X_0 + v^2 X_2 = -v^4\}`.
With :math:`a = (1, v^2)` this is the affine hyperplane
:math:`\{x : a^{\mathsf T} x = -v^4\}` of :math:`\mathbb{C}^2`. For the
standard Hermitian norm the closest point of ``S_v`` to ``x`` is
:math:`x - \bar a\,(a^{\mathsf T}x + v^4)/\|a\|^2` (the correction is
parallel to :math:`\bar a`, the normal of the hyperplane under
:math:`\langle y, x\rangle = y^{\mathsf H} x`, and it makes
:math:`a^{\mathsf T} x' = -v^4`), so

.. math:: \operatorname{dist}^2(x, S_v) = \frac{|a^{\mathsf T}x + v^4|^2}{\|a\|^2}
          = \frac{|v^4 + X_2 v^2 + X_0|^2}{1 + |v|^4} = \tfrac12 |P_x(v)|^2 .

The thesis writes this projection as ``A A^{-1}`` with an invertible 2x2
``A``; that product is the identity and would make the energy vanish. The
formula above is the intended squared distance. Summed with weights:

.. math:: E_a = \sum_{f,b} c_{b,f}\, w_{b,f}\, A_f\, \tfrac12\,|X_{0,f} + v_{b,f}^2 X_{2,f} + v_{b,f}^4|^2 .

Each (face, bone) pair contributes one complex least-squares row
:math:`\sqrt{\kappa}\,(X_0 + v^2 X_2 + v^4)`, :math:`\kappa = c w A / 2`:
to the Hermitian matrix ``H`` the rank-1 block
:math:`\kappa\,\bar a a^{\mathsf T} = \kappa\begin{pmatrix}1 & v^2\\ \bar v^2 & 1\end{pmatrix}`
and to the right-hand side :math:`g = -\kappa\,\bar a\, v^4 = -\kappa\,(v^4, v^2)`.
One bone per face leaves a line of minimisers: the block is rank 1.

Smoothness
----------
For an interior edge ``e = (f, g)`` with unit edge vector ``e_f`` (in ``f``'s
frame) and ``e_g`` (in ``g``'s), a coefficient of degree ``d`` (``d = 4`` for
``X0``, ``d = 2`` for ``X2``) is compared after expressing both in the
edge-aligned frame:

.. math:: E_s = \sum_e D_e \sum_{m\in\{0,2\}} |X_{m,f}\,\bar e_f^{\,d_m} - X_{m,g}\,\bar e_g^{\,d_m}|^2 .

(``X0`` is a product of four vectors, so it rotates with the fourth power of
the frame; ``X2`` with the second.) A parallel field on a developable surface
has the same angle to every edge in both faces, so every term vanishes; the
thesis drops the conjugates and loses that property. ``D_e`` is the area of the
diamond spanned by the edge and the two face centroids; each half is a
triangle with base ``|e|`` and height one third of the face's height, so
:math:`D_e = (A_f + A_g)/3`. To ``H``: :math:`D_e` on both diagonals and
:math:`-D_e\, e_f^{d}\,\bar e_g^{d}` at ``(f, g)`` (and its conjugate at
``(g, f)``).

Orthogonality
-------------
:math:`E_o = \sum_f A_f |X_{2,f}|^2` (``X2 = 0`` exactly when ``v = \pm i u``).

Solve
-----
The objective :math:`\lambda_a E_a + \lambda_s E_s + \lambda_o E_o` is the
Hermitian quadratic form :math:`x^{\mathsf H} H x - 2\,\mathrm{Re}(x^{\mathsf H} g) + \mathrm{const}`;
its minimiser solves :math:`H x = g`. ``H`` (``2F x 2F``, ``X0_f, X2_f``
interleaved per face, faces in an AMD order of the face adjacency graph) is
assembled in one shot (COO, lower triangle only, every entry once) and
factorised by CHOLMOD in complex Hermitian mode
(:func:`rigkit.core.solvers.factorize_hermitian_lower`). Measured on the full
armadillo (86k faces) on the 2-core machine: the real symmetric form of twice
the size, :math:`\begin{pmatrix}H_r & -H_i\\ H_i & H_r\end{pmatrix}`, took
2.7-5.7 s to factorise, the complex form 0.8-1.7 s; ordering the face graph
and expanding it to the 2x2 blocks beats CHOLMOD's own ordering of the whole
matrix (0.08 s instead of 0.4-2 s). Orderings compared by the factor's
flops (complex multiply-adds): face-graph AMD 6.0e8 (ordering 0.06 s),
METIS 5.3e8 (0.45-0.6 s), CHOLMOD's nested dissection 5.0e8 (0.5-0.75 s);
AMD, METIS and nested dissection of the whole 2F graph 6.8e8, 4.6e8, 4.7e8
(0.16, 1.1, 1.3 s). The 17 % fewer flops never pay for the slower orderings,
so AMD stays. Supernodal beats simplicial (0.43 vs 0.9 s). Conjugate
gradients preconditioned by the exact ``X0`` and ``X2`` diagonal blocks (two
half-size factorisations, themselves 0.5 s) needed 37 iterations for the
default weights and 475 for the alignment preset: the per-face coupling of
``X0`` and ``X2`` by the alignment term is strong, so the direct solve stays.

Regulariser. ``H`` can be singular: a face whose bones all have zero
confidence and ``lambda_smooth = 0`` leaves ``X0`` free; a single bone per
face with only alignment leaves a line. rigkit always adds
:math:`\tau \sum_f A_f (|X_0|^2 + |X_2|^2)` with
``tau = REGULARISER * (lambda_a + lambda_s + lambda_o)``, ``REGULARISER = 1e-9``.
Where the minimiser is unique this moves it by about ``1e-9`` (relative);
where it is not, it selects the minimiser of least area-weighted norm (the
limit of Tikhonov regularisation), e.g. the orthogonal cross ``(v, i v / sqrt 2)``
for one bone and alignment only. Faces that nothing constrains get ``x = 0``
(no directions; counted in ``FieldResult.faces_undetermined``).

No alignment. If ``lambda_align = 0`` or every confidence is zero the
objective is homogeneous and its minimiser is the zero field. rigkit then
returns the smoothest *non-zero* field instead: ``X2 = 0`` (what orthogonality
asks, and the least-norm choice for the smoothness of ``X2``) and ``X0`` the
eigenvector of the smallest eigenvalue of :math:`L_4 y = \mu M y`
(``L_4`` the degree-4 block of the smoothness energy, ``M = diag(A_f)``),
normalised so that :math:`\sum_f A_f |X_0|^2 = \sum_f A_f`. With
``lambda_smooth = 0`` as well nothing determines ``X0``, and that is an
:class:`~rigkit.core.InputError`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from rigkit.core.errors import InputError
from rigkit.core.params import ParamError, Params
from rigkit.core.solvers import factorize_hermitian, factorize_hermitian_lower, graph_fill_reducing_order

#: relative Tikhonov weight added to every face (see the module docstring)
REGULARISER = 1e-9


#: the thesis' four energy weightings, ``name -> (lambda_align, lambda_smooth, lambda_orth)``
PRESET_WEIGHTS = {
    "default": (0.65, 0.2, 0.15),
    "alignment": (0.999, 0.0005, 0.0005),
    "smoothness": (0.0005, 0.999, 0.0005),
    "orthogonality": (0.0005, 0.0005, 0.999),
}
#: the preset names, for ``--preset`` choices
PRESETS = tuple(PRESET_WEIGHTS)


@dataclass(frozen=True)
class FieldParams(Params):
    """Weights of the rig-guided PolyVector energy.

    Parameters
    ----------
    lambda_align : float
        Weight of the alignment energy (default 0.65, the thesis' value).
    lambda_smooth : float
        Weight of the smoothness energy (default 0.2).
    lambda_orth : float
        Weight of the orthogonality energy (default 0.15).

    Raises
    ------
    ParamError
        A weight that is negative or not finite (naming it), or all three zero.

    Notes
    -----
    Any non-negative triple with a positive sum is accepted;
    :meth:`preset` gives the thesis' four settings. Frozen and validated
    (:class:`rigkit.core.params.Params`): override with :meth:`replace`,
    export with :meth:`to_dict`.

    Examples
    --------
    >>> FieldParams().to_dict()
    {'lambda_align': 0.65, 'lambda_smooth': 0.2, 'lambda_orth': 0.15}
    >>> FieldParams.preset("smoothness").replace(lambda_align=0.5, lambda_orth=None).to_dict()
    {'lambda_align': 0.5, 'lambda_smooth': 0.999, 'lambda_orth': 0.0005}
    >>> FieldParams(lambda_orth=-1)
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: lambda_orth: must be a finite non-negative number, got -1
    """

    lambda_align: float = 0.65
    lambda_smooth: float = 0.2
    lambda_orth: float = 0.15

    def validate(self) -> None:
        """Each weight finite and non-negative, and not all three zero."""
        for name in ("lambda_align", "lambda_smooth", "lambda_orth"):
            val = getattr(self, name)
            if not np.isfinite(val) or val < 0:
                raise ParamError(name, f"must be a finite non-negative number, got {val:g}")
        if self.lambda_align + self.lambda_smooth + self.lambda_orth <= 0:
            raise ParamError("lambda_align", "is 0 and so are lambda_smooth and lambda_orth (all zero): "
                                             "nothing to minimise")

    @classmethod
    def preset(cls, name: str) -> "FieldParams":
        """The thesis' weights ``name``: one of :data:`PRESETS`.

        ``default`` is 0.65/0.2/0.15; ``alignment``, ``smoothness`` and
        ``orthogonality`` give 0.999 to the named energy and 0.0005 to the
        other two.

        Raises
        ------
        ParamError
            An unknown name (the parameter ``preset``).
        """
        try:
            a, s, o = PRESET_WEIGHTS[name]
        except KeyError:
            raise ParamError("preset", f"unknown preset {name!r}; choose one of {', '.join(PRESETS)}") from None
        return cls(a, s, o)


# --------------------------------------------------------------------------- energy pieces
def alignment_terms(v: np.ndarray, kappa: np.ndarray):
    """Per-face sums of the alignment blocks.

    Parameters
    ----------
    v : (m, b) complex
        Unit projected bones.
    kappa : (m, b) float
        ``c w A`` per (face, bone) (before the factor 1/2 of the distance).

    Returns
    -------
    k0 : (m,) float
        Diagonal weight ``sum_b kappa/2`` (same on X0 and X2 since |v| = 1).
    k02 : (m,) complex
        ``sum_b kappa/2 v^2``: the (X0, X2) entry of H.
    g0, g2 : (m,) complex
        Right-hand side ``-sum_b kappa/2 (v^4, v^2)``.

    Notes
    -----
    Only the (face, bone) pairs with ``kappa > 0`` contribute (typically a
    quarter of them), so the sums run over those pairs alone.
    """
    m = kappa.shape[0]
    f, b = np.nonzero(kappa)
    k = 0.5 * kappa[f, b]
    v2 = v[f, b]
    v2 = v2 * v2
    kv2 = k * v2
    kv4 = kv2 * v2

    def csum(z):
        return np.bincount(f, z.real, m) + 1j * np.bincount(f, z.imag, m)

    k02 = csum(kv2)
    return np.bincount(f, k, m), k02, -csum(kv4), -k02


def smoothness_matrix(m: int, EF: np.ndarray, ef: np.ndarray, eg: np.ndarray, diam: np.ndarray, d: int) -> sp.csr_matrix:
    """Hermitian matrix of the smoothness energy of one coefficient of degree ``d``.

    Parameters
    ----------
    m : int
        Number of faces.
    EF : (e, 2) int
        Interior edges' faces ``(f, g)``.
    ef, eg : (e,) complex
        Unit edge vector in the frames of ``f`` and ``g``.
    diam : (e,) float
        Diamond areas ``D_e``.
    d : int
        Degree: 4 for ``X0``, 2 for ``X2``.

    Returns
    -------
    L : (m, m) complex CSR matrix
        ``y^H L y = sum_e D_e |y_f conj(e_f)^d - y_g conj(e_g)^d|^2``.
    """
    f, g = EF[:, 0], EF[:, 1]
    off = -diam * (ef ** d) * np.conj(eg ** d)
    rows = np.concatenate([f, g, f, g])
    cols = np.concatenate([f, g, g, f])
    vals = np.concatenate([diam, diam, off, np.conj(off)]).astype(np.complex128)
    return sp.csr_matrix((vals, (rows, cols)), shape=(m, m))


def energies(X0, X2, *, area, v, kappa, EF, ef, eg, diam) -> dict:
    """The three energies of a PolyVector field, from their definitions.

    Parameters
    ----------
    X0, X2 : (m,) complex
        PolyVector coefficients per face.
    area : (m,) float
        Face areas.
    v : (m, b) complex
        Unit projected bones.
    kappa : (m, b) float
        ``c_{b,f} w_{b,f} A_f``.
    EF : (e, 2) int
        Interior edges' faces.
    ef, eg : (e,) complex
        Unit edge vector in both frames.
    diam : (e,) float
        Diamond areas ``D_e``.

    Returns
    -------
    dict
        ``alignment``, ``smoothness``, ``orthogonality`` (unweighted floats).
    """
    def abs2(z):
        return z.real * z.real + z.imag * z.imag

    fa, b = np.nonzero(kappa)  # only pairs with kappa > 0 contribute
    v2 = v[fa, b]
    v2 = v2 * v2
    Pv = v2 * v2 + X2[fa] * v2 + X0[fa]
    Ea = float(np.sum(0.5 * kappa[fa, b] * abs2(Pv)))
    f, g = EF[:, 0], EF[:, 1]
    cf2 = np.conj(ef * ef)
    cg2 = np.conj(eg * eg)
    Es = float(np.sum(diam * (abs2(X0[f] * (cf2 * cf2) - X0[g] * (cg2 * cg2)) + abs2(X2[f] * cf2 - X2[g] * cg2))))
    Eo = float(np.sum(area * abs2(X2)))
    return {"alignment": Ea, "smoothness": Es, "orthogonality": Eo}


@dataclass
class SolveInfo:
    """How :func:`solve_polyvector` found the field.

    Attributes
    ----------
    mode : {"linear", "eigen"}
        ``linear``: the Hermitian system ``H x = g`` was solved; ``eigen``: no
        alignment, the smoothest non-zero field (an eigenvector) was taken.
    alignment_active : bool
        ``lambda_align > 0`` and some bone confidence is positive.
    regulariser : float
        The Tikhonov weight ``tau`` added to every face.
    eigenvalue : float or None
        In ``eigen`` mode, the smoothness energy of the returned field
        (``lambda_smooth`` times the smallest generalised eigenvalue).
    """

    mode: str
    alignment_active: bool
    regulariser: float
    eigenvalue: float | None = None


def solve_polyvector(params: FieldParams, *, area, v, kappa, EF, ef, eg) -> tuple[np.ndarray, np.ndarray, SolveInfo]:
    """Minimise ``lambda_a E_a + lambda_s E_s + lambda_o E_o`` over (X0, X2).

    Parameters
    ----------
    params : FieldParams
    area : (m,) float
        Face areas (unit-cube scale).
    v : (m, b) complex
        Unit projected bones.
    kappa : (m, b) float
        ``c_{b,f} w_{b,f} A_f``.
    EF : (e, 2) int
        Interior edges' faces.
    ef, eg : (e,) complex
        Unit edge vector in both frames.

    Returns
    -------
    X0, X2 : (m,) complex arrays
    info : SolveInfo

    Raises
    ------
    InputError
        When no field is determined (only orthogonality, or only alignment
        with zero confidence everywhere).
    """
    m = area.shape[0]
    la, ls, lo = params.lambda_align, params.lambda_smooth, params.lambda_orth
    diam = (area[EF[:, 0]] + area[EF[:, 1]]) / 3.0
    align_active = la > 0 and bool(np.any(kappa > 0))
    tau = REGULARISER * (la + ls + lo)
    if not align_active:
        if ls <= 0:
            why = "lambda_align is 0" if la <= 0 else "every bone confidence is zero"
            raise InputError(
                f"no field is determined: {why} and lambda_smooth is 0, so nothing constrains X0 "
                "(orthogonality alone only asks X2 = 0)"
            )
        X0, mu = _smoothest_x0(m, EF, ef, eg, diam, area, ls)
        return X0, np.zeros(m, np.complex128), SolveInfo("eigen", False, tau, mu)

    k0, k02, g0, g2 = alignment_terms(v, kappa)
    pos = face_positions(m, EF)
    i0 = 2 * pos  # X0_f at 2 pos_f, X2_f at 2 pos_f + 1: interleaved, faces in fill-reducing order
    # lower triangle of H only (CHOLMOD reads no more), every entry once: the
    # smoothness diagonal is summed per face first, each edge gives one entry per degree
    diag0 = la * k0 + tau * area
    diag2 = la * k0 + (lo + tau) * area
    rows = [i0, i0 + 1, i0 + 1]
    cols = [i0, i0 + 1, i0]
    vals = [None, None, la * np.conj(k02)]  # H[X2_f, X0_f] = conj(H[X0_f, X2_f])
    if ls > 0 and len(EF):
        f, g = EF[:, 0], EF[:, 1]
        dd = ls * diam
        dsum = np.bincount(f, dd, m) + np.bincount(g, dd, m)
        diag0 = diag0 + dsum
        diag2 = diag2 + dsum
        pf, pg = pos[f], pos[g]
        g_first = pf < pg  # the lower entry sits in the row of the face ordered later
        hi = np.where(g_first, pg, pf)
        lw = np.where(g_first, pf, pg)
        e2 = ef * ef
        c2 = np.conj(eg * eg)
        for d, (a, c), sh in ((4, (e2 * e2, c2 * c2), 0), (2, (e2, c2), 1)):
            off = -dd * (a * c)  # H[X_f, X_g] = -D_e e_f^d conj(e_g)^d
            rows.append(2 * hi + sh)
            cols.append(2 * lw + sh)
            vals.append(np.where(g_first, np.conj(off), off))
    vals[0], vals[1] = diag0, diag2
    H = sp.csc_matrix((np.concatenate(vals).astype(np.complex128, copy=False),
                       (np.concatenate(rows), np.concatenate(cols))), shape=(2 * m, 2 * m))
    rhs = np.empty(2 * m, np.complex128)
    rhs[i0] = la * g0
    rhs[i0 + 1] = la * g2
    z = factorize_hermitian_lower(H, what="PolyVector").solve(rhs)
    return z[i0], z[i0 + 1], SolveInfo("linear", True, tau)


def face_positions(m: int, EF: np.ndarray) -> np.ndarray:
    """Position of every face in a fill-reducing order of the face adjacency graph.

    Parameters
    ----------
    m : int
        Number of faces.
    EF : (e, 2) int
        Interior edges' faces (the graph's edges).

    Returns
    -------
    pos : (m,) int
        ``pos[f]`` is face ``f``'s place in the AMD order (identity without edges).
    """
    if len(EF) == 0:
        return np.arange(m)
    order = graph_fill_reducing_order(EF[:, 0], EF[:, 1], m)
    pos = np.empty(m, np.int64)
    pos[order] = np.arange(m)
    return pos


def _smoothest_x0(m, EF, ef, eg, diam, area, ls):
    """Smallest generalised eigenvector of the degree-4 smoothness block (shift-invert Lanczos)."""
    import scipy.sparse.linalg as spla

    pos = face_positions(m, EF)
    order = np.argsort(pos)
    L = smoothness_matrix(m, EF, ef, eg, diam, 4)
    L = L[order][:, order].tocsc()
    a = area[order]
    M = sp.diags(a).tocsc()
    # shift so that L + s M is positive definite even when L has a null space
    scale = float(L.diagonal().real.sum() / a.sum()) if L.nnz else 1.0
    shift = 1e-6 * max(scale, 1e-12)
    fac = factorize_hermitian((L + shift * M).tocsc(), order="natural", what="PolyVector smoothness")
    op = spla.LinearOperator(L.shape, matvec=fac.solve, dtype=np.complex128)
    v0 = np.ones(m, np.complex128)
    try:
        w, Y = spla.eigsh(L, k=1, M=M, sigma=-shift, which="LM", OPinv=op, v0=v0, tol=1e-10, maxiter=2000)
    except spla.ArpackNoConvergence:  # pragma: no cover - Lanczos on a shifted SPD pencil converges
        raise InputError("the smoothest-field eigen-solve did not converge") from None
    z = np.empty(m, np.complex128)
    z[order] = Y[:, 0]
    nrm = np.sqrt(np.sum(area * np.abs(z) ** 2) / np.sum(area))
    z = z / nrm
    # fix the arbitrary global phase deterministically: make the area-weighted mean real positive
    s = np.sum(area * z)
    if abs(s) > 1e-12 * np.sum(area):
        z = z * (abs(s) / s)
    return z, float(w[0]) * ls


# --------------------------------------------------------------------------- roots
def polyvector_roots(X0: np.ndarray, X2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The two directions ``u, v`` with ``X2 = -(u^2 + v^2)``, ``X0 = u^2 v^2``.

    Parameters
    ----------
    X0, X2 : (m,) complex
        PolyVector coefficients.

    Returns
    -------
    u, v : (m,) complex

    Notes
    -----
    ``u^2, v^2`` are the roots of ``w^2 + X2 w + X0``; each direction is the
    principal square root (its sign is immaterial: the field holds ``+-u, +-v``).
    """
    disc = np.sqrt(X2 * X2 - 4.0 * X0)
    w1 = 0.5 * (-X2 + disc)
    w2 = 0.5 * (-X2 - disc)
    return np.sqrt(w1), np.sqrt(w2)


def ccw_vectors(u: np.ndarray, v: np.ndarray, return_angles: bool = False):
    """The four vectors ``u, v, -u, -v`` sorted counter-clockwise by angle.

    Parameters
    ----------
    u, v : (m,) complex
    return_angles : bool
        Also return the angles.

    Returns
    -------
    Z : (m, 4) complex
        Sorted by ``np.angle`` (ascending, in ``(-pi, pi]``).
    angles : (m, 4) float
        ``np.angle(Z)``, only with ``return_angles``.
    """
    Z = np.stack([u, v, -u, -v], axis=1)
    ang = np.angle(Z)
    order = np.argsort(ang, axis=1, kind="stable")
    Z = np.take_along_axis(Z, order, axis=1)
    if return_angles:
        return Z, np.take_along_axis(ang, order, axis=1)
    return Z
