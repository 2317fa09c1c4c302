"""Factor once, solve many: the one place sparse systems are solved.

``factorize(A)`` picks the best available backend for a symmetric positive
definite matrix: CHOLMOD (scikit-sparse) when installed, SuperLU with a
fill-reducing ordering otherwise. The returned object solves for any number of
right-hand sides without refactorising.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from rigkit.core.errors import InputError
from rigkit.core.params import ParamError

try:  # pragma: no cover - depends on the machine
    from sksparse.cholmod import CholmodNotPositiveDefiniteError, cholesky as _cholmod

    HAVE_CHOLMOD = True
except Exception:  # noqa: BLE001 - any import failure means "not available"
    HAVE_CHOLMOD = False


#: smallest pivot allowed, relative to the largest, before a matrix counts as singular
PIVOT_TOLERANCE = 1e-13


class SingularSystemError(InputError):
    """The system matrix is singular or not positive definite.

    An :class:`InputError`: a singular system means the input (mesh,
    constraints) does not determine the answer.

    Examples
    --------
    >>> A = sp.csc_matrix(np.ones((2, 2)))  # rank 1
    >>> try:
    ...     factorize(A, backend="superlu", what="toy")
    ... except SingularSystemError as err:
    ...     print(str(err)[:19])
    toy matrix is singu
    """


class Factor:
    """A factorised sparse symmetric positive definite matrix; :meth:`solve` takes (n,) or (n, k) right-hand sides.

    Parameters
    ----------
    A : (n, n) scipy.sparse matrix
        Symmetric positive definite.
    backend : {"auto", "cholmod", "superlu"}
        ``"auto"``: CHOLMOD when scikit-sparse is installed, else SuperLU
        with a fill-reducing ordering.
    what : str
        Names the system in errors ("bone heat system matrix is singular").

    Raises
    ------
    SingularSystemError
        Non-finite entries, not positive definite (CHOLMOD), singular, or a
        pivot below :data:`PIVOT_TOLERANCE` times the largest.

    Examples
    --------
    >>> A = sp.csc_matrix([[4.0, 1], [1, 3]])
    >>> for backend in ("superlu", "auto"):
    ...     x = Factor(A, backend).solve(np.array([1.0, 2]))
    ...     print(np.allclose(A @ x, [1, 2]))
    True
    True
    """

    def __init__(self, A: sp.spmatrix, backend: str = "auto", what: str = "system"):
        A = sp.csc_matrix(A)
        if A.shape[0] != A.shape[1]:
            raise ValueError(f"matrix must be square, got {A.shape}")
        if not np.isfinite(A.data).all():
            raise SingularSystemError(f"{what} matrix has non-finite entries")
        self.shape = A.shape
        self.what = what
        if backend == "auto":
            backend = "cholmod" if HAVE_CHOLMOD else "superlu"
        self.backend = backend
        if backend == "cholmod":
            if not HAVE_CHOLMOD:
                raise RuntimeError("scikit-sparse is not installed: pip install scikit-sparse")
            try:
                self._f = _cholmod(A)
            except CholmodNotPositiveDefiniteError as exc:
                raise SingularSystemError(f"{what} matrix is not positive definite ({exc})") from None
            pivots = self._f.D()
        elif backend == "superlu":
            try:
                self._f = spla.splu(A, permc_spec="MMD_AT_PLUS_A")
            except RuntimeError as exc:
                raise SingularSystemError(f"{what} matrix is singular ({exc})") from None
            pivots = np.abs(self._f.U.diagonal())
        else:
            raise ParamError("backend", f"unknown backend {backend!r}; choose auto, cholmod or superlu")
        # A pivot that is tiny relative to the largest means the matrix is
        # (numerically) singular: solving would amplify round-off into garbage.
        if pivots.size and not (pivots.min() > PIVOT_TOLERANCE * pivots.max()):
            raise SingularSystemError(
                f"{what} matrix is singular (pivot ratio {pivots.min() / max(pivots.max(), 1e-300):.1e})"
            )

    def solve(self, B: np.ndarray) -> np.ndarray:
        """Solve ``A X = B`` for (n,) or (n, k) ``B``; raises :class:`SingularSystemError` on non-finite results."""
        B = np.asarray(B, dtype=np.float64)
        if sp.issparse(B):
            B = B.toarray()
        X = self._f(B) if self.backend == "cholmod" else self._f.solve(B)
        X = np.asarray(X)
        if not np.isfinite(X).all():
            raise SingularSystemError(f"{self.what} is singular: the solve produced non-finite values")
        return X


def factorize(A: sp.spmatrix, backend: str = "auto", what: str = "system") -> Factor:
    """Factorise a sparse symmetric positive definite matrix once, to solve many times.

    Parameters
    ----------
    A : (n, n) scipy.sparse matrix
    backend : {"auto", "cholmod", "superlu"}
    what : str
        Names the system in errors.

    Returns
    -------
    Factor

    Examples
    --------
    >>> A = sp.csc_matrix([[2.0, -1, 0], [-1, 2, -1], [0, -1, 2]])
    >>> X = factorize(A).solve(np.eye(3))  # three right-hand sides, one factorisation
    >>> np.allclose(A @ X, np.eye(3))
    True
    """
    return Factor(A, backend=backend, what=what)


def solve_constrained(A: sp.spmatrix, B: np.ndarray, known: np.ndarray, values: np.ndarray, what="system"):
    """Minimise ``x^T A x / 2 - x^T B`` with ``x[known] = values``, for all columns at once.

    Parameters
    ----------
    A : (n, n) scipy.sparse matrix
        Symmetric positive semi-definite, with a positive definite free block.
    B : (n,) or (n, k) float array, or None
        Linear term (None: zero).
    known : (c,) int array
        Fixed variables.
    values : (c,) or (c, k) float array
        Their values.
    what : str
        Names the system in errors.

    Returns
    -------
    X : (n, k) float array
        ``X[known] = values``; the free rows solve
        ``A_ff X_f = B_f - A_fk values``.

    Examples
    --------
    Harmonic interpolation on a path of three vertices with its ends fixed:

    >>> L = sp.csr_matrix([[1.0, -1, 0], [-1, 2, -1], [0, -1, 1]])
    >>> solve_constrained(L, None, np.array([0, 2]), np.array([0.0, 1.0])).ravel().tolist()
    [0.0, 0.5, 1.0]
    """
    A = sp.csr_matrix(A)
    n = A.shape[0]
    values = np.asarray(values, dtype=np.float64)
    if values.ndim == 1:
        values = values[:, None]
    free = np.setdiff1d(np.arange(n), known)
    Aff = A[free][:, free]
    Afk = A[free][:, known]
    rhs = -(Afk @ values)
    if B is not None:
        B = np.asarray(B, dtype=np.float64)
        rhs = rhs + (B if B.ndim == 2 else B[:, None])[free]
    X = np.empty((n, values.shape[1]))
    X[known] = values
    X[free] = factorize(Aff, what=what).solve(rhs).reshape(len(free), -1)
    return X


class HermitianFactor:
    """Cholesky factor of a complex Hermitian (or real symmetric) positive definite matrix.

    Solves with CHOLMOD's complex mode when available, SuperLU otherwise. With
    ``order`` (a permutation) the matrix is factorised in that order, which
    skips CHOLMOD's own ordering step (the caller knows the block structure);
    ``order="natural"`` factorises ``A`` as given (already ordered).

    Parameters
    ----------
    A : (n, n) scipy.sparse matrix
        Hermitian positive definite, complex or real.
    order : (n,) int array, "natural" or None
        Elimination order (None: the backend's own fill-reducing ordering).
    what : str
        Names the system in errors.

    Examples
    --------
    >>> A = sp.csc_matrix(np.array([[2.0, 1j], [-1j, 2.0]]))
    >>> x = HermitianFactor(A).solve(np.array([1.0, 1j]))
    >>> np.allclose(A @ x, [1, 1j])
    True
    """

    def __init__(self, A: sp.spmatrix, order=None, what: str = "system"):
        A = sp.csc_matrix(A)
        if A.shape[0] != A.shape[1]:
            raise ValueError(f"matrix must be square, got {A.shape}")
        if not np.isfinite(A.data).all():
            raise SingularSystemError(f"{what} matrix has non-finite entries")
        self.what = what
        self.shape = A.shape
        natural = isinstance(order, str) and order == "natural"
        self.order = None if (order is None or natural) else np.asarray(order, dtype=np.int64)
        if self.order is not None:
            A = A[self.order][:, self.order].tocsc()
        given = natural or self.order is not None
        self.dtype = np.complex128 if np.iscomplexobj(A.data) else np.float64
        if HAVE_CHOLMOD:
            from sksparse.cholmod import analyze

            self.backend = "cholmod"
            try:
                sym = analyze(A, ordering_method="natural" if given else "default")
                self._f = sym.cholesky(A)
            except CholmodNotPositiveDefiniteError as exc:
                raise SingularSystemError(f"{what} matrix is not positive definite ({exc})") from None
        else:
            self.backend = "superlu"
            try:
                self._f = spla.splu(A, permc_spec="NATURAL" if given else "MMD_AT_PLUS_A")
            except RuntimeError as exc:
                raise SingularSystemError(f"{what} matrix is singular ({exc})") from None

    def solve(self, B: np.ndarray) -> np.ndarray:
        """Solve ``A X = B`` for (n,) or (n, k) ``B`` (real or complex); raises :class:`SingularSystemError` on non-finite results."""
        B = np.asarray(B)
        dtype = np.result_type(B.dtype, self.dtype)
        B = B.astype(dtype, copy=False)
        if self.order is not None:
            B = B[self.order]
        X = self._f(B) if self.backend == "cholmod" else self._f.solve(B)
        X = np.asarray(X)
        if self.order is not None:
            Y = np.empty_like(X)
            Y[self.order] = X
            X = Y
        if not np.isfinite(X).all():
            raise SingularSystemError(f"{self.what} is singular: the solve produced non-finite values")
        return X


def factorize_hermitian(A: sp.spmatrix, order=None, what: str = "system") -> HermitianFactor:
    """Factorise a sparse Hermitian positive definite matrix (complex or real) once.

    Parameters
    ----------
    A : (n, n) scipy.sparse matrix
    order : (n,) int array, "natural" or None
        See :class:`HermitianFactor`.
    what : str
        Names the system in errors.

    Returns
    -------
    HermitianFactor

    Examples
    --------
    >>> A = sp.csc_matrix(np.array([[3.0, 1 - 1j], [1 + 1j, 3.0]]))
    >>> x = factorize_hermitian(A, order=np.array([1, 0])).solve(np.array([1j, 2.0]))
    >>> np.allclose(A @ x, [1j, 2])
    True
    """
    return HermitianFactor(A, order=order, what=what)


def graph_fill_reducing_order(i: np.ndarray, j: np.ndarray, n: int) -> np.ndarray:
    """A fill-reducing ordering (AMD) of the graph on ``n`` nodes with edges ``(i[k], j[k])``.

    Useful for block systems: order the small graph (e.g. faces), then expand
    every node to its block of unknowns. Built cheaply: only the lower
    triangle of the pattern (which is all CHOLMOD reads) and a simplicial
    symbolic analysis, since only the permutation is wanted. Without CHOLMOD:
    reverse Cuthill-McKee.

    Parameters
    ----------
    i, j : (e,) int arrays
        Edges (either orientation; duplicates and self-loops are allowed).
    n : int
        Number of nodes.

    Returns
    -------
    (n,) int64 permutation: ``order[k]`` is the node eliminated k-th.

    Examples
    --------
    A path 0-1-2-3:

    >>> sorted(graph_fill_reducing_order([0, 1, 2], [1, 2, 3], 4).tolist())
    [0, 1, 2, 3]
    """
    i = np.asarray(i, dtype=np.int64)
    j = np.asarray(j, dtype=np.int64)
    diag = np.arange(n, dtype=np.int64)
    rows = np.concatenate([np.maximum(i, j), diag])
    cols = np.concatenate([np.minimum(i, j), diag])
    pattern = sp.csc_matrix((np.ones(rows.size), (rows, cols)), shape=(n, n))
    if HAVE_CHOLMOD:
        from sksparse.cholmod import analyze

        pattern = pattern + sp.identity(n, format="csc") * n  # keep the values definite; only the pattern matters
        return np.asarray(analyze(pattern.tocsc(), ordering_method="amd", mode="simplicial").P(), dtype=np.int64)
    from scipy.sparse.csgraph import reverse_cuthill_mckee

    full = pattern + pattern.T
    return np.asarray(reverse_cuthill_mckee(full.tocsr(), symmetric_mode=True), dtype=np.int64)


def factorize_hermitian_lower(A_lower: sp.spmatrix, what: str = "system") -> HermitianFactor:
    """Factorise a Hermitian positive definite matrix given by its lower triangle, in the given order.

    ``A_lower`` holds the entries on and below the diagonal of ``A`` (the rest
    is implied by ``A = A^H``); it is factorised as ordered (no permutation).
    CHOLMOD reads only the lower triangle of a symmetric matrix, so this skips
    assembling (and converting) the upper half. The SuperLU fallback rebuilds
    the full matrix first.

    Parameters
    ----------
    A_lower : (n, n) scipy.sparse matrix
        The lower triangle (diagonal included) of ``A``.
    what : str
        Names the system in errors.

    Returns
    -------
    HermitianFactor
        The factor of the full ``A``.

    Examples
    --------
    >>> A = np.array([[2.0, 1j], [-1j, 2.0]])
    >>> x = factorize_hermitian_lower(sp.csc_matrix(np.tril(A))).solve(np.array([1.0, 0]))
    >>> np.allclose(A @ x, [1, 0])
    True
    """
    A_lower = sp.csc_matrix(A_lower)
    if not HAVE_CHOLMOD:  # pragma: no cover - depends on the machine
        L = sp.tril(A_lower, format="csc")
        A_lower = (L + L.conj().T - sp.diags(L.diagonal())).tocsc()
    return HermitianFactor(A_lower, order="natural", what=what)
