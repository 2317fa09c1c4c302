"""Bounded biharmonic weights (Jacobson et al. 2011) on a tetrahedralised surface.

The pipeline of the rig-guided field thesis:

1. sample control points along every bone (inside the mesh),
2. tetrahedralise the closed surface with TetGen, keeping every surface vertex
   (no Steiner points on the boundary) and every control point,
3. boundary conditions: control points on bone ``b`` get weight 1 for ``b``
   and 0 for every other bone,
4. minimise the biharmonic energy ``sum_j w_j^T Q w_j`` with
   ``Q = L M^{-1} L`` subject to the boundary conditions and ``0 <= w <= 1``,
5. return the surface vertices' weights, rows scaled to partition of unity.

Step 4 is our own solver (:func:`bbw_solve`): one Cholesky factorisation of
the free block gives the unconstrained biharmonic weights of all bones at
once; the bounds are then enforced per bone by a primal-dual active-set
method started from that solution, whose systems are factorised with CHOLMOD,
the bones spread over worker processes. It agrees with ``igl.bbw`` to within
4e-4 on the shared rigs and is 4-17x faster (see ``bench/skinning.py``);
free weights below 1e-6 are fixed at 0 while a bone still iterates (the
KKT test still decides the end), which halves the systems.

Neither solver's rows sum to 1 (per-bone BBW is not a partition of unity):
step 5 is a rescaling, and ``SkinningResult.raw_partition_error`` reports how
far the solver's own rows were from 1.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
import threading
import time

import numpy as np
import scipy.sparse as sp

from rigkit.core.errors import InputError
from rigkit.core.geometry import mean_edge_length, point_segment_distances, winding_number
from rigkit.core.mesh import Mesh
from rigkit.core.parallel import WorkerPool, available_cpus, process_map
from rigkit.core.params import ParamError
from rigkit.core.progress import Stages
from rigkit.core.skeleton import Skeleton
from rigkit.core.solvers import HAVE_CHOLMOD, factorize, solve_constrained
from rigkit.core.topology import graph_components
from rigkit.skinning.handles import capsule_warnings, grow_deep_handles, tet_bone_geometry
from rigkit.skinning.params import TET_QUALITY
from rigkit.skinning.result import SkinningResult, check_skeleton, normalize_rows, outward_faces, rigid_islands


# --------------------------------------------------------------------------- domain
@contextlib.contextmanager
def _quiet_stdout():
    """Silence C-level writes to stdout (TetGen prints even with switch Q)."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):  # no real stdout (e.g. captured)
        yield
        return
    sys.stdout.flush()
    saved = os.dup(fd)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), fd)
            yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)


#: TetGen runs with the process's working directory changed (see :func:`_in_scratch_dir`); one at a time.
_CWD_LOCK = threading.Lock()


@contextlib.contextmanager
def _in_scratch_dir():
    """Run with a fresh temporary working directory, removed afterwards.

    TetGen writes ``tetgen-tmpfile_skipped.node`` / ``.face`` into the working
    directory when it skips facets (e.g. on a self-intersecting surface);
    nothing may be written outside the caller's output paths, so it runs
    where those files are cleaned up. The working directory is
    process-wide, hence the lock; rigkit opens no relative path meanwhile.
    """
    with _CWD_LOCK, tempfile.TemporaryDirectory(prefix="rigkit-tetgen-") as tmp:
        old = os.getcwd()
        os.chdir(tmp)
        try:
            yield
        finally:
            os.chdir(old)


def bone_control_points(mesh: Mesh, skeleton: Skeleton, samples_per_bone: int | None = None):
    """Control points along the bones that lie inside the mesh.

    Parameters
    ----------
    mesh : Mesh
        Closed surface.
    skeleton : Skeleton
    samples_per_bone : int, optional
        Segments per bone (``samples_per_bone + 1`` points, joints included).
        Default: two per mean surface edge length of bone, at least 4.

    Returns
    -------
    P : (k, 3) float array
        Control points (each joint once).
    bone : (k,) int array
        Bone each point constrains, -1 for joints shared by several bones
        (they are kept as tet vertices but left free).
    warnings : list of str

    Raises
    ------
    InputError
        If a bone has no point inside the mesh.

    Notes
    -----
    Points outside the surface (winding number below 1/2,
    :func:`rigkit.core.geometry.winding_number`) are dropped, and so are
    points closer than a quarter of the mean edge length to the surface, which
    would only make slivers; a bone whose points are all that close keeps its
    deepest inside point.
    """
    import igl  # deferred: importing libigl costs ~0.3 s, and only the weight methods need it

    V, F = mesh.V, mesh.F
    C, BE = skeleton.C, skeleton.BE
    h = mean_edge_length(V, F)
    lengths = skeleton.bone_lengths
    if samples_per_bone is None:
        nseg = np.clip(np.ceil(2.0 * lengths / h).astype(int), 4, 400)
    else:
        if int(samples_per_bone) < 1:
            raise ParamError("samples_per_bone", f"samples_per_bone must be at least 1, got {samples_per_bone}")
        nseg = np.full(len(BE), int(samples_per_bone))
    # Interior samples of each bone.
    P, bone = skeleton.sample_bones(nseg)
    # Joints on bones: constrained to their bone if they end only one bone.
    used, count = np.unique(BE, return_counts=True)
    jb = np.full(len(C), -1)
    for k in (0, 1):
        jb[BE[:, k]] = np.arange(len(BE))
    jbone = np.where(count == 1, jb[used], -1)
    P = np.vstack([C[used], P])
    bone = np.concatenate([jbone, bone])
    # Coincident points (e.g. two joints at one place) would be merged by
    # TetGen: keep one, free if the bones disagree.
    _, first, inv = np.unique(P, axis=0, return_index=True, return_inverse=True)
    inv = inv.ravel()
    if len(first) < len(P):
        agree = np.full(len(first), True)
        np.logical_and.at(agree, inv, bone == bone[first][inv])
        keep_first = np.zeros(len(P), bool)
        keep_first[first] = True
        bone = np.where(agree[inv], bone, -1)
        # Drop duplicates but keep order (joints first).
        P, bone = P[keep_first], bone[keep_first]
        used_mask = keep_first[: len(used)]
        used = used[used_mask]
    # For the "keep one point per bone" rescue: points lying on each bone.
    on_bone = [np.concatenate([np.flatnonzero(np.isin(used, BE[j])), len(used) + np.flatnonzero(bone[len(used):] == j)]) for j in range(len(BE))]

    inside = winding_number(V, F, P) > 0.5
    tree = igl.AABB()
    tree.init(V, F)
    d2 = np.asarray(tree.squared_distance(V, F, P)[0]).ravel()
    far = d2 > (0.25 * h) ** 2
    keep = inside & far
    if not inside.any():
        raise InputError("no bone of the skeleton lies inside the mesh", skeleton.source)
    warnings: list[str] = []
    out_joints = used[~inside[: len(used)]]
    if out_joints.size:
        warnings.append(
            f"{out_joints.size} joint(s) lie outside the mesh: "
            + ", ".join(str(int(j)) for j in out_joints[:10])
            + " (0-based); only the bone parts inside constrain the weights"
        )
    for j in range(len(BE)):
        if (keep & (bone == j)).any():
            continue
        cand = on_bone[j][inside[on_bone[j]]]
        if cand.size == 0:
            raise InputError(f"bone {j} lies outside the mesh (no point of it is inside)", skeleton.source)
        # Not a point another bone's rescue already took (a shared joint): it would lose it.
        mine = ~(keep[cand] & (bone[cand] >= 0) & (bone[cand] != j))
        cand = cand[mine] if mine.any() else cand
        best = cand[np.argmax(d2[cand])]
        keep[best] = True
        bone[best] = j
        warnings.append(f"bone {j} runs closer to the surface than a quarter edge length; it keeps one control point")
    return P[keep], bone[keep], warnings


def tetrahedralize_with_bones(mesh: Mesh, skeleton: Skeleton, *, samples_per_bone: int | None = None, tet_quality: float | None = TET_QUALITY):
    """TetGen tetrahedralisation of the closed surface with the bone control points inside.

    Parameters
    ----------
    mesh : Mesh
        Closed, edge-manifold surface.
    skeleton : Skeleton
    samples_per_bone : int, optional
        See :func:`bone_control_points`.
    tet_quality : float or None
        TetGen radius-edge ratio bound (switch ``q``); None for no quality
        refinement.

    Returns
    -------
    TV : (N, 3) float array
        Tet vertices; ``TV[:n] == mesh.V`` exactly, then the control points,
        then TetGen's interior Steiner points.
    TT : (t, 4) int array
        Tetrahedra.
    b : (k,) int array
        Constrained tet vertices.
    bc : (k, n_bones) float array
        Their weights (one-hot rows).
    warnings : list of str
    """
    import tetgen  # deferred: an optional extra (rigkit[bbw], AGPL), needed only here

    mesh.require_closed_manifold("BBW")
    P, bone, warnings = bone_control_points(mesh, skeleton, samples_per_bone)
    n = mesh.n_vertices
    VV = np.vstack([mesh.V, P])
    switches = "pYQ" if tet_quality is None else f"pq{float(tet_quality):g}YQ"
    try:
        with _quiet_stdout(), _in_scratch_dir():
            gen = tetgen.TetGen(VV, mesh.F.astype(np.int32))
            TV, TT = gen.tetrahedralize(switches=switches)[:2]
    except RuntimeError as exc:  # TetGen refuses e.g. self-intersecting surfaces
        raise InputError(f"TetGen could not tetrahedralise the surface ({exc}); is it self-intersecting?", mesh.source) from None
    TV = np.asarray(TV, dtype=np.float64)
    TT = np.asarray(TT, dtype=np.int64)
    if TV.shape[0] < len(VV) or not np.array_equal(TV[: len(VV)], VV):
        raise InputError("TetGen moved or merged input vertices (duplicate or nearly coincident points?)", mesh.source)
    used = np.zeros(len(TV), bool)
    used[TT.ravel()] = True
    if not used[:n].all():
        raise InputError(f"{int((~used[:n]).sum())} surface vertices are not in any tetrahedron", mesh.source)
    if not used.all():  # drop unused Steiner/control points, keep order
        remap = np.cumsum(used) - 1
        keep_ctrl = used[n : len(VV)]
        P, bone = P[keep_ctrl], bone[keep_ctrl]
        TV, TT = TV[used], remap[TT]
    b_ctrl = n + np.flatnonzero(bone >= 0)
    bone_ctrl = bone[bone >= 0]
    # libigl's boundary_conditions also fixes any other tet vertex lying on a bone.
    BE = skeleton.BE
    A, B = skeleton.C[BE[:, 0]], skeleton.C[BE[:, 1]]
    rest = np.arange(n + len(P), len(TV))
    extra_b, extra_bone = np.zeros(0, np.int64), np.zeros(0, np.int64)
    if rest.size:
        D, _ = point_segment_distances(TV[rest], A, B)
        on = D.min(axis=1) <= 1e-10 * mesh.bbox_diagonal
        extra_b, extra_bone = rest[on], np.argmin(D[on], axis=1)
    b = np.concatenate([b_ctrl, extra_b]).astype(np.int64)
    bone_b = np.concatenate([bone_ctrl, extra_bone]).astype(np.int64)
    bc = np.zeros((len(b), skeleton.n_bones))
    bc[np.arange(len(b)), bone_b] = 1.0
    return TV, TT, b, bc, warnings


# --------------------------------------------------------------------------- solver
def biharmonic_operator(TV: np.ndarray, TT: np.ndarray) -> sp.csc_matrix:
    """``Q = L M^{-1} L`` with libigl's cotangent and (barycentric) mass matrices."""
    import igl  # deferred: importing libigl costs ~0.3 s, and only the weight methods need it

    L = igl.cotmatrix(TV, TT)
    m = np.asarray(igl.massmatrix(TV, TT).diagonal()).ravel()
    if not (m > 0).all():
        raise InputError("tet mesh has zero-volume elements around some vertex", "tet mesh")
    L = sp.csr_matrix(L)
    return sp.csc_matrix(L.T @ sp.diags(1.0 / m) @ L)


#: Fill-reducing ordering of the whole free block, inherited by every active-set step's submatrix:
#: nested dissection made the steps' numeric factorisations 16 % cheaper than AMD on the
#: armadillo's heaviest bones (27.9 s against 33.2 s of CPU for bones 10, 2 and 12) for 1.1 s more
#: analysis, once; AMD of each step's own submatrix was not faster either (0.160 s against 0.132 s
#: at 30k free variables). METIS itself rather than CHOLMOD's ``nesdis``: its analysis takes 1.0 s
#: instead of 1.4 s on the armadillo, for factorisations as fast (0.121 / 0.146 s against 0.120 /
#: 0.155 s for the converged free blocks of bones 10 and 2). METIS of the Laplacian's sparser
#: pattern is no shortcut: 0.4 s, but the factorisations of ``Q`` took 6x as long.
ORDERING = "metis"


class _Reduced:
    """Factorisations of principal submatrices of one SPD matrix, sharing its ordering.

    The matrix is stored once as COO triplets in the order of its
    fill-reducing permutation (column-major, rows sorted), so a principal
    submatrix is a boolean filter plus a renumbering, already in CSC order:
    no sparse fancy indexing or index sorting per active-set step.
    """

    def __init__(self, Q: sp.csc_matrix):
        self.Q = sp.csc_matrix(Q)
        n = self.Q.shape[0]
        if HAVE_CHOLMOD:
            from sksparse.cholmod import analyze

            perm = np.asarray(analyze(self.Q, ordering_method=ORDERING).P())
        else:
            perm = np.arange(n)
        self.perm = perm
        self.rank = np.empty(n, np.int64)
        self.rank[perm] = np.arange(n)
        # Lower triangle in permuted numbering, sorted by (column, row).
        C = sp.tril(self.Q[perm][:, perm], format="csc")
        C.sort_indices()
        self._indptr = C.indptr.astype(np.int64)
        self._rows = C.indices.astype(np.int64)
        self._vals = C.data

    def factor(self, idx: np.ndarray):
        """Factor of ``Q[idx][:, idx]``; returns a callable solving with it."""
        n = self.Q.shape[0]
        if not HAVE_CHOLMOD:
            return factorize(self.Q[idx][:, idx], what="biharmonic system").solve
        from sksparse.cholmod import analyze

        keep = np.zeros(n, bool)
        keep[self.rank[idx]] = True
        new = np.cumsum(keep) - 1  # permuted index -> position in the subsystem
        # Only the kept columns' entries are read (a free block is a fifth to a
        # half of the matrix): then the rows are filtered.
        e, cols = _csc_column_entries(self._indptr, np.flatnonzero(keep))
        r = self._rows[e]
        ok = keep[r]
        e, cols = e[ok], cols[ok]
        k = int(keep.sum())
        indptr = np.zeros(k + 1, np.int64)
        np.cumsum(np.bincount(cols, minlength=k), out=indptr[1:])
        Qp = sp.csc_matrix((self._vals[e], new[r[ok]], indptr), shape=(k, k))
        fac = analyze(Qp, ordering_method="natural")
        fac.cholesky_inplace(Qp)
        # Subsystem position p holds original index perm[sorted ranks][p].
        order = np.argsort(self.rank[idx], kind="stable")
        inv = np.empty_like(order)
        inv[order] = np.arange(len(order))

        def solve(r):
            return fac(r[order])[inv]

        return solve


def _csc_column_entries(indptr: np.ndarray, cols: np.ndarray):
    """Positions of the entries of the CSC columns ``cols`` (in order), and each one's index in ``cols``."""
    lengths = indptr[cols + 1] - indptr[cols]
    which = np.repeat(np.arange(len(cols)), lengths)
    starts = np.repeat(indptr[cols] - np.cumsum(lengths) + lengths, lengths)
    return starts + np.arange(len(which)), which


def _fixed_product(Q: sp.csc_matrix, x: np.ndarray) -> np.ndarray:
    """``Q @ x`` reading only the columns where ``x`` is non-zero (the variables fixed at a non-zero bound)."""
    nz = np.flatnonzero(x)
    e, which = _csc_column_entries(Q.indptr, nz)
    return np.bincount(Q.indices[e], weights=Q.data[e] * x[nz][which], minlength=Q.shape[0])


#: Free variables whose value lies in [lo - tol, lo + TAIL) are fixed at ``lo`` for the next
#: active-set step (see :func:`_box_qp_active_set`).
TAIL = 1e-6


def _box_qp_active_set(red: _Reduced, f: np.ndarray, x0: np.ndarray, lo=0.0, hi=1.0, tol=1e-7, max_iter=400, xtol=0.0,
                       tail=TAIL):
    """min 1/2 x^T Q x - f^T x, lo <= x <= hi, by a primal-dual active set method.

    Starts from ``x0`` (the unconstrained minimiser): variables outside the
    box are fixed at the violated bound; each step solves the free block
    exactly, then frees fixed variables whose multiplier has the wrong sign
    and fixes free variables outside the box, all at once, until no bound
    is violated by more than ``tol`` and no multiplier (scaled by the
    diagonal of ``Q``) has the wrong sign by more than ``tol``.

    ``xtol`` (if positive) also stops once two consecutive steps each moved
    the clipped iterate by less than ``xtol`` (max norm). The last steps of
    the method only trade sign flips of multipliers of order 1e-6 along the
    contact boundary; on the shared rigs (hand, arm, elephant, cheburashka,
    all bones) ``xtol=1e-5`` cut 10-34 % of the steps and the result stayed
    within 4e-5 of the fully converged one. A bare multiplier tolerance is
    not a safe stop instead: Q is ill-conditioned, and on cheburashka a
    diagonal-scaled multiplier of 8e-5 still hid a weight change of 0.8.

    ``tail`` (if positive) shrinks the systems: while the method still
    iterates, free variables within ``tail`` above ``lo`` (and not more than
    ``tol`` below it) are fixed at ``lo`` too, each at most once: a variable
    the multiplier test releases is never tail-fixed again, so the method
    still ends only at a point that passes the full KKT test above. Half of
    a bone's free variables are such a tail (the biharmonic weights decay to
    0 quadratically at the contact boundary): on the armadillo's bone 0 the
    mean free block went from 25k to 12.5k variables for the same 47 steps,
    and the result moved by 1.5e-7.

    Measured and rejected: a first phase at a looser tolerance (more steps:
    its too-large contact set can only shrink by the two-ring band where
    multipliers are non-zero per step, whereas bound violations are fixed
    globally), and releasing the neighbours of released variables too (it
    cycles).

    Returns
    -------
    x : the minimiser, clipped to the box
    iterations : int
    converged : bool
    """
    Q = red.Q
    dg = Q.diagonal()
    Alo, Ahi = x0 < lo, x0 > hi
    x = x0
    released = np.zeros(len(f), bool)  # ever released by the multiplier test: never tail-fixed
    seen: set = set()
    prev, still = None, 0
    for total in range(1, max_iter + 1):
        fixed = Alo | Ahi
        I = np.flatnonzero(~fixed)
        x = np.where(Alo, lo, np.where(Ahi, hi, 0.0))
        if I.size:
            x[I] = red.factor(I)(f[I] - _fixed_product(Q, x)[I])
        g = (Q @ x - f) / dg
        add_lo = ~fixed & (x < lo - tol)
        add_hi = ~fixed & (x > hi + tol)
        rel_lo = Alo & (g < -tol)
        rel_hi = Ahi & (g > tol)
        if not (add_lo.any() or add_hi.any() or rel_lo.any() or rel_hi.any()):
            return np.clip(x, lo, hi), total, True
        if xtol > 0:
            xc = np.clip(x, lo, hi)
            still = still + 1 if prev is not None and np.abs(xc - prev).max() < xtol else 0
            prev = xc
            if still >= 2:
                return xc, total, True
        key = hash((Alo.tobytes(), Ahi.tobytes()))
        if key in seen:
            # Cycling (Q is not an M-matrix): take a more cautious step,
            # fixing violators but releasing only the worst multipliers.
            rel = rel_lo | rel_hi
            if add_lo.any() or add_hi.any():
                rel_lo[:] = rel_hi[:] = False
            else:
                worst = np.abs(np.where(rel, g, 0.0))
                cut = np.quantile(worst[rel], 0.9)
                rel_lo &= worst >= cut
                rel_hi &= worst >= cut
        seen.add(key)
        released |= rel_lo
        if tail > 0:
            add_lo |= ~fixed & (x < lo + tail) & ~released
        Alo = (Alo & ~rel_lo) | add_lo
        Ahi = (Ahi & ~rel_hi) | add_hi
    return np.clip(x, lo, hi), max_iter, False


#: Free variables from which the bounds stage goes to worker processes by default
#: (below, starting the workers costs more than it saves).
PARALLEL_MIN_FREE = 3000


#: What a bounds worker imports while the parent is still tetrahedralising (a missing one is skipped).
_WORKER_MODULES = ("scipy.sparse", "sksparse.cholmod", "rigkit.skinning.bbw")


def _bound_bone(shared, j):
    red, Fr, X0, opts = shared
    return _box_qp_active_set(red, Fr[:, j], X0[:, j], **opts)


def _solve_bounds(red, Fr, X0, todo, opts, workers, progress=None):
    """``{bone: (x, iterations, converged)}`` for the bones in ``todo``.

    Bones are independent QPs. Threads would not overlap them (scikit-sparse
    holds the GIL while CHOLMOD factorises), so with ``workers`` > 1 they go
    to worker processes with one BLAS thread each (:mod:`rigkit.core.parallel`);
    on the hand (20 bones) and this 2-core machine that took the stage from
    15.5 s to 8.8 s. ``workers=None`` uses every available CPU once the
    problem has :data:`PARALLEL_MIN_FREE` free variables. ``progress(str)``
    hears "bounds k/n bones" as bones finish.
    """
    on_done = None if progress is None else (lambda k, n: progress(f"bounds {k}/{n} bones"))
    if isinstance(workers, WorkerPool):
        return dict(zip(todo, workers.map(_bound_bone, (red, Fr, X0, opts), todo, on_done)))
    if workers is None:
        workers = available_cpus() if Fr.shape[0] >= PARALLEL_MIN_FREE else 1
    return dict(zip(todo, process_map(_bound_bone, (red, Fr, X0, opts), todo, workers, on_done)))


def bbw_solve(
    TV: np.ndarray,
    TT: np.ndarray,
    b: np.ndarray,
    bc: np.ndarray,
    *,
    tol: float = 1e-7,
    xtol: float = 2e-4,
    max_iter: int = 400,
    tail: float = TAIL,
    workers: int | None = None,
    progress=None,
    Q: sp.csc_matrix | None = None,
):
    """Bounded biharmonic weights on a tet mesh: our solver.

    Parameters
    ----------
    TV, TT : tet mesh
    b : (k,) int array
        Constrained vertices.
    bc : (k, m) float array
        Their values.
    tol : float
        Active-set tolerance on bound violations and on diagonal-scaled
        multipliers. With the default 1e-7 the weights agreed with
        ``igl.bbw`` to within 4e-4 on the shared rigs; 1e-6 was measured to
        drift to 3e-2 on cheburashka.
    xtol : float
        Also stop a bone once two consecutive steps moved its weights by
        less than this (see :func:`_box_qp_active_set`); 0 disables. On the
        armadillo 2e-4 takes 487 steps, 1e-4 517 and 1e-5 564, at
        3.9e-4, 3.1e-4 and 3.1e-4 from the fully converged weights; on
        hand, arm, elephant and cheburashka 2e-4 stays within 3.4e-4 of
        them (``bench/skinning.py``). 3e-4 already reaches 1.5e-3 on the
        armadillo's bone 2.
    max_iter : int
        Active-set iterations per weight function.
    tail : float
        Free weights below this are fixed at 0 while the active set still
        changes, once per variable (see :func:`_box_qp_active_set`); 0
        disables.
    workers : int or WorkerPool, optional
        Processes solving bones concurrently (default: one per CPU this
        process may use, once there are ``PARALLEL_MIN_FREE`` free
        variables; 1 solves in this process), or a started pool to use.
    Q : sparse matrix, optional
        :func:`biharmonic_operator` of ``(TV, TT)``, when the caller has it
        (``bbw_weights`` builds it once for all its solves).

    Returns
    -------
    W : (N, m) float array
        Weights in [0, 1] (not yet row-normalised).
    stats : dict
        ``iterations`` per weight, ``converged``, ``kkt_residual`` per weight
        (the largest diagonal-scaled violation of the optimality conditions
        at the returned weights: gradient on free variables, wrong-sign
        multipliers at the bounds), and stage times ``operators`` (``blocks``
        when ``Q`` is given: only its free and bound blocks are taken),
        ``unconstrained``, ``bounds``.
    """
    st = Stages(progress)
    st.start("operators" if Q is None else "blocks")  # a given Q is only cut into its free/bound blocks
    N, m = TV.shape[0], bc.shape[1]
    if Q is None:
        Q = biharmonic_operator(TV, TT)
    free = np.setdiff1d(np.arange(N), b)
    Qr = Q[free]
    Qff = sp.csc_matrix(Qr[:, free])
    Qfb = Qr[:, b]
    Fr = -(Qfb @ bc)  # (nf, m)
    st.start("unconstrained")
    red = _Reduced(Qff)
    X0 = red.factor(np.arange(len(free)))(Fr).reshape(len(free), m)
    st.start("bounds")
    W = np.zeros((N, m))
    W[b] = bc

    inside = ((X0 >= 0) & (X0 <= 1)).all(axis=0)  # bones already within the bounds
    # The rest longest first, so that no worker is left with a big bone at the
    # end: a bone's time follows the support of its unconstrained weights
    # (correlation 0.89 on the hand).
    todo = sorted(np.flatnonzero(~inside).tolist(), key=lambda j: -int((X0[:, j] > 1e-3).sum()))
    out = {j: (X0[:, j], 0, True) for j in np.flatnonzero(inside).tolist()}
    out.update(_solve_bounds(red, Fr, X0, todo, dict(tol=tol, xtol=xtol, max_iter=max_iter, tail=tail), workers, st.report))
    for j, (x, _, _) in out.items():
        W[free, j] = x
    iters = [int(out[j][1]) for j in range(m)]
    ok = [bool(out[j][2]) for j in range(m)]
    kkt = _kkt_residual(red.Q, Fr, W[free])
    timings = st.finish()
    return W, {"iterations": iters, "converged": all(ok), "kkt_residual": kkt, **timings}


def _kkt_residual(Q, F, X, lo=0.0, hi=1.0):
    """Per column, the largest violation of the box-QP optimality conditions at ``X`` (clipped to the box).

    The gradient ``Q x - f`` scaled by ``diag(Q)`` must vanish on free
    variables, be >= 0 at ``lo`` and <= 0 at ``hi``; this is the measure the
    active-set test uses (``tol``), over all variables at once.
    """
    G = (Q @ X - F) / Q.diagonal()[:, None]
    G = np.where(X <= lo, np.minimum(G, 0.0), np.where(X >= hi, np.maximum(G, 0.0), G))
    return [float(v) for v in np.abs(G).max(axis=0)] if X.size else [0.0] * X.shape[1]


def bbw_weights(
    mesh: Mesh,
    skeleton: Skeleton,
    *,
    samples_per_bone: int | None = None,
    tet_quality: float | None = TET_QUALITY,
    tol: float = 1e-7,
    max_iter: int = 400,
    workers: int | None = None,
    progress=None,
) -> SkinningResult:
    """Bounded biharmonic skinning weights of a closed surface.

    Parameters
    ----------
    mesh : Mesh
        Closed, edge-manifold, consistently oriented surface.
    skeleton : Skeleton
        Bones ``skeleton.BE``; point handles are ignored.
    samples_per_bone : int, optional
        Control segments per bone (default: two per mean surface edge
        length, at least 4).
    tet_quality : float or None
        TetGen radius-edge bound (default 2.0); None disables refinement.
    tol, max_iter, workers :
        Active-set tolerance, iteration cap per bone, and worker processes
        (see :func:`bbw_solve`).
    progress : callable(str), optional
        Called with each stage name.

    Returns
    -------
    SkinningResult
        Surface weights in [0, 1]. The solver's weights are bounded but, as
        for ``igl.bbw``, not a partition of unity (each bone is solved on its
        own): their rows miss 1 by up to 0.78 on the hand
        (``raw_partition_error``); the rows are then scaled to sum 1 (within
        1e-12). A closed part of the mesh with no bone inside is bound
        rigidly to its nearest bone (``rigid_islands``, ``island_vertices``);
        an inside-out mesh is used with its orientation reversed (a warning).
        ``timings`` has ``tetrahedralize`` and the solver stages; ``info``
        has the tet mesh size and active-set iteration counts. A bone
        with control points that is the strongest influence on no surface
        vertex (a deep bone, such as the elephant's spine) gets a capsule
        handle and the bones it touches are solved again
        (:func:`rigkit.skinning.handles.grow_deep_handles`): ``info`` then
        has ``capsule_bones`` and the counts, ``timings`` has ``capsules``,
        and each such bone gets a warning line. Where every bone dominates,
        nothing changes.

    Raises
    ------
    InputError
        Open or non-manifold mesh (naming the boundary), a bone entirely
        outside the mesh, or a surface TetGen cannot tetrahedralise.
    """
    check_skeleton(skeleton, "BBW")
    st = Stages(progress)
    mesh.require_closed_manifold("BBW")
    F, flipped = outward_faces(mesh)
    if flipped:
        mesh = Mesh(mesh.V, F, source=mesh.source, check_degenerate=False)
    # Worker processes start before TetGen, so that their interpreters are up when the bounds
    # stage begins (0.8 s on the armadillo); a small mesh decides later, by its free variables.
    early = workers if workers is not None else (None if mesh.n_vertices >= PARALLEL_MIN_FREE else 1)
    with WorkerPool(early, preload=_WORKER_MODULES) as pool:
        with st.stage("tetrahedralize"):
            TV, TT, b, bc, warnings = tetrahedralize_with_bones(
                mesh, skeleton, samples_per_bone=samples_per_bone, tet_quality=tet_quality
            )
        if flipped:
            warnings.insert(0, "the mesh is inside out (its faces point inward); its orientation was reversed for the weights")
        n = mesh.n_vertices
        A, B = skeleton.C[skeleton.BE[:, 0]], skeleton.C[skeleton.BE[:, 1]]
        # Parts of the tet mesh with no constrained vertex (a closed island with no
        # bone inside) have no BBW solution (their block of Q is singular): they
        # are bound rigidly to their nearest bone and left out of the solve.
        keep = tet_components_with(TT, len(TV), b)
        island, island_bone, n_islands = rigid_islands(mesh.F, n, keep[:n], mesh.V, A, B)
        if n_islands:
            warnings.append(
                f"{n_islands} closed part(s) of the mesh ({int(island.sum())} vertices) contain no bone; "
                "each is bound rigidly to its nearest bone"
            )
        remap = np.cumsum(keep) - 1
        TTk = remap[TT[keep[TT].all(axis=1)]] if n_islands else TT
        with st.stage("operators"):  # one operator for every solve and estimate below
            Q = biharmonic_operator(TV[keep], TTk)
        runs: list = []

        def solve(b_, bc_):
            """BBW on the solved part of the tet mesh (every run's stats kept in ``runs``)."""
            opts = dict(tol=tol, max_iter=max_iter, workers=pool if pool.workers > 1 else workers, progress=progress, Q=Q)
            if not n_islands:
                Wf, s_ = bbw_solve(TV, TT, b_, bc_, **opts)
            else:
                Wf = np.zeros((len(TV), bc_.shape[1]))
                Wf[keep], s_ = bbw_solve(TV[keep], TTk, remap[b_], bc_, **opts)
            runs.append(s_)
            return Wf, s_

        def estimate(b_, bc_):
            """Unconstrained biharmonic weights for ``b_``, ``bc_`` (bounds ignored): one factorisation, all columns."""
            Wf = np.zeros((len(TV), bc_.shape[1]))
            Wf[keep] = solve_constrained(Q, None, remap[b_], bc_, what="biharmonic system")
            return Wf

        W, stats = solve(b, bc)
        D, _ = point_segment_distances(mesh.V, A, B)
        nearest = np.argmin(D, axis=1)
        # A bone that dominates no vertex gets a thicker handle (handles.py); a no-op when every bone dominates.
        usable = keep.copy()
        usable[:n] = False
        usable[b] = False
        t_capsules = time.perf_counter()
        W, capsules = grow_deep_handles(solve, estimate, W, b, bc, lambda: tet_bone_geometry(TV, mesh, A, B), usable, nearest, st.report)
        t_capsules = time.perf_counter() - t_capsules
    warnings += capsule_warnings(capsules)
    W[np.flatnonzero(island), island_bone[island]] = 1.0
    raw = float(np.abs(W[:n].sum(axis=1) - 1.0).max())
    Ws, _ = normalize_rows(W[:n], nearest)
    if not all(r["converged"] for r in runs):
        warnings.append("BBW active set did not converge within max_iter; weights are approximate")
    timings = st.finish()
    built = timings["operators"]  # Q, once; the solve adds taking its blocks
    timings["operators"] = built + stats["blocks"]
    for k in ("unconstrained", "bounds"):
        timings[k] = stats[k]
    timings["solve"] = built + stats["total"]
    timings["total"] = timings["tetrahedralize"] + timings["solve"]
    if capsules["capsule_bones"]:  # the geometry, the estimates and the repeated solves
        timings["capsules"] = t_capsules
        timings["total"] += t_capsules
    info = {
        "tet_vertices": int(TV.shape[0]),
        "tets": int(TT.shape[0]),
        "constrained_vertices": int(len(b)) + capsules["capsule_vertices"],
        "iterations": stats["iterations"],
        "kkt_residual": max(max(r["kkt_residual"], default=0.0) for r in runs),
    }
    if capsules["capsule_bones"]:
        info.update(capsules)
    return SkinningResult(W=Ws, method="bbw", unreached_vertices=0, rigid_islands=n_islands,
                          island_vertices=int(island.sum()), raw_partition_error=raw, warnings=warnings,
                          timings=timings, info=info)


def tet_components_with(TT: np.ndarray, N: int, b: np.ndarray) -> np.ndarray:
    """Tet vertices whose connected component (through tet edges) holds a vertex of ``b``.

    Examples
    --------
    >>> tet_components_with(np.array([[0, 1, 2, 3], [4, 5, 6, 7]]), 8, np.array([1])).astype(int).tolist()
    [1, 1, 1, 1, 0, 0, 0, 0]
    """
    i = TT[:, [0, 1, 2]].ravel()
    j = TT[:, [1, 2, 3]].ravel()
    _, label = graph_components(np.stack([i, j], axis=1), N)
    ok = np.zeros(label.max() + 1 if N else 0, bool)
    ok[label[b]] = True
    return ok[label]
