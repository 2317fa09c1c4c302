"""Per-actor facial rig generation: transfer, align, weigh, refine (the ``rigkit face`` pipeline).

Estimation stage: deformation transfer of the generic blendshapes onto the
actor's neutral (one factorisation for all shapes), rigid alignment of every
scan (Procrustes on the rigid mask) and initial weights (bounded QP).
Refinement stage (EBFR), iterated: per-triangle optimal blendshape gradients
given the weights, blendshape positions from the gradients (the same
factorisation), new weights, new alignment; stops when the fit stops improving.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.params import ParamError, Params, check_choice, check_number
from rigkit.core.progress import Stages
from rigkit.core.topology import connected_components
from rigkit.face.align import procrustes
from rigkit.face.blendshapes import BlendshapeRig
from rigkit.face.combos import check_combos, corrective_gradients, expand_bases, split_asymmetric
from rigkit.face.refine import refine_gradients
from rigkit.face.transfer import GradientOperator, deformation_transfer, triangle_frames
from rigkit.face.weights import fit_weights

#: weight QP solvers (:func:`rigkit.face.weights.fit_weights`)
WEIGHT_SOLVERS = ("clarabel", "lsq_linear")


@dataclass(frozen=True)
class FaceParams(Params):
    """Every constant of the face pipeline (frozen, validated; loadable from a settings file).

    Attributes
    ----------
    iterations : int
        Refinement iterations at most (EBFR used 3).
    beta : float
        Weight of the pull towards the transferred prior gradients in the
        first refinement iteration.
    beta_final : float or None
        Its value in the last iteration, reached geometrically (EBFR lowers
        beta as the weights become reliable); ``None`` keeps ``beta``.
    kappa, theta : float
        EBFR prior weights ``((1 + |D*|) / (kappa + |D*|))^theta`` (paper: 0.1, 2).
    sparseness : float
        L1 weight of the weight QP, relative to each blendshape's squared size.
    closeness : float
        Pull of the weights towards the user's guesses (same scale), in the
        estimation stage.
    closeness_final : float or None
        Its value in the last iteration's weight step (geometric schedule);
        ``None`` keeps ``closeness``.
    refit_weights : bool
        Relaxed L1 weights: the sparseness term selects each scan's shapes,
        then they are refitted without it (:func:`rigkit.face.weights.fit_weights`).
    exclusive_guesses : bool
        A scan with weight guesses uses only the shapes guessed for it; the
        others stay at zero (EBFR's user-given weight vector per pose, where an
        unnamed shape means "not in this expression"). Scans without guesses
        may use every shape.
    tolerance : float
        Stop when an iteration lowers the fit residual by less than this fraction.
    rigid_threshold : float
        Default rigid mask (no ``rigid`` given): vertices no generic blendshape
        moves by more than this fraction of the largest offset.
    split_asymmetric : bool
        Split every blendshape not named ``*_L``/``*_R`` into left/right halves.
    split_width : float
        Half-width of the left/right falloff, as a fraction of the generic
        neutral's width (x extent).
    chunk : int
        Triangles per stacked per-face solve.
    weight_solver : str
        ``clarabel`` (any terms) or ``lsq_linear`` (no sparseness).

    Examples
    --------
    >>> p = FaceParams(iterations=2)
    >>> p.iterations, p.replace(beta=0.1).beta, p.schedule("beta", 1)
    (2, 0.1, 0.5)
    >>> FaceParams(kappa=0)
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: kappa: must be > 0, got 0
    """

    iterations: int = 3
    beta: float = 0.5
    beta_final: float | None = 0.005
    kappa: float = 0.1
    theta: float = 2.0
    sparseness: float = 0.1
    closeness: float = 0.01
    closeness_final: float | None = None
    refit_weights: bool = True
    exclusive_guesses: bool = True
    tolerance: float = 1e-3
    rigid_threshold: float = 0.02
    split_asymmetric: bool = False
    split_width: float = 0.05
    chunk: int = 512
    weight_solver: str = "clarabel"

    def validate(self) -> None:
        check_number("iterations", self.iterations, lo=0, integer=True)
        check_number("beta", self.beta, lo=0, lo_open=True)
        if self.beta_final is not None:
            check_number("beta_final", self.beta_final, lo=0, lo_open=True)
        check_number("kappa", self.kappa, lo=0, lo_open=True)
        check_number("theta", self.theta, lo=0)
        check_number("sparseness", self.sparseness, lo=0)
        check_number("closeness", self.closeness, lo=0)
        if self.closeness_final is not None:
            check_number("closeness_final", self.closeness_final, lo=0)
        check_number("tolerance", self.tolerance, lo=0)
        check_number("rigid_threshold", self.rigid_threshold, lo=0)
        check_number("split_width", self.split_width, lo=0)
        check_number("chunk", self.chunk, lo=1, integer=True)
        check_choice("weight_solver", self.weight_solver, WEIGHT_SOLVERS)
        if self.weight_solver == "lsq_linear" and self.sparseness > 0:
            raise ParamError("weight_solver", f"lsq_linear cannot take a sparseness term (sparseness = "
                             f"{self.sparseness:g}); set sparseness = 0 or use clarabel")

    def schedule(self, name: str, step: int) -> float:
        """Value of ``name`` (``beta`` or ``closeness``) at a step: geometric from its first to its final value.

        ``beta`` steps are the iterations ``1..iterations``; ``closeness`` steps
        are the weight fits ``0..iterations`` (0: the estimation stage).
        """
        first, last = getattr(self, name), getattr(self, name + "_final")
        if last is None or first == last:
            return float(first)
        if name == "beta":  # iterations 1..n; the last one always uses the final value
            f = 1.0 if self.iterations <= 1 else (step - 1) / (self.iterations - 1)
        else:  # weight fits 0..n
            f = 1.0 if self.iterations <= 0 else step / self.iterations
        f = min(max(f, 0.0), 1.0)
        if first <= 0 or last <= 0:
            return float(first + (last - first) * f)
        return float(first * (last / first) ** f)


@dataclass
class FaceResult:
    """What :func:`build_face_rig` returns.

    Attributes
    ----------
    rig : BlendshapeRig
        The actor's rig (neutral = the target neutral, refined blendshapes).
    prior_deltas : (k, n, 3) array
        The transferred blendshapes before refinement.
    combo_names : list of str
    combo_deltas : (c, n, 3) array
        Combination shapes as offsets from the neutral (bases plus corrective).
    scan_names : list of str
    weights : (s, k) array
        Final blendshape weights per scan.
    rotations, translations : (s, 3, 3), (s, 3) arrays
        Rigid transform ``v -> R v + t`` taking each scan into the rig's frame.
    residuals : list of float
        RMS fit residual (vertex distance, scans aligned) after the estimation
        stage (entry 0) and after each refinement iteration.
    scan_residuals : (s,) array
        Final RMS residual per scan.
    times : dict
        Seconds per stage.
    """

    rig: BlendshapeRig
    prior_deltas: np.ndarray
    combo_names: list
    combo_deltas: np.ndarray
    scan_names: list
    weights: np.ndarray
    rotations: np.ndarray
    translations: np.ndarray
    residuals: list
    scan_residuals: np.ndarray
    times: dict
    iterations_run: int = 0
    best_iteration: int = 0
    params: FaceParams = field(default_factory=FaceParams)

    def to_dict(self) -> dict:
        diag = float(np.linalg.norm(self.rig.neutral.max(0) - self.rig.neutral.min(0)))
        return {
            "n_vertices": self.rig.n_vertices,
            "n_blendshapes": self.rig.n_shapes,
            "n_combos": len(self.combo_names),
            "n_scans": len(self.scan_names),
            "iterations_run": self.iterations_run,
            "best_iteration": self.best_iteration,
            "times_s": self.times,
            "fit_residual_rms": self.residuals,
            "fit_residual_relative": [r / diag for r in self.residuals],
            "scan_residual_rms": dict(zip(self.scan_names, self.scan_residuals.tolist())),
            "params": self.params.to_dict(),
        }

    def weights_dict(self) -> dict:
        """Per scan: weights by blendshape name and the rigid transform (``v -> R v + t`` into the rig)."""
        return {
            s: {
                "weights": dict(zip(self.rig.names, w.tolist())),
                "rotation": R.tolist(),
                "translation": t.tolist(),
                "residual_rms": float(r),
            }
            for s, w, R, t, r in zip(self.scan_names, self.weights, self.rotations, self.translations,
                                     self.scan_residuals)
        }


def _index_set(idx, n, what) -> np.ndarray:
    idx = np.asarray(idx)
    if idx.size and not np.issubdtype(idx.dtype, np.integer):
        raise InputError(f"{what} must hold integer vertex indices")
    idx = np.unique(idx.astype(np.int64).ravel())
    if idx.size and (idx.min() < 0 or idx.max() >= n):
        bad = idx[(idx < 0) | (idx >= n)]
        raise InputError(f"{what} has {len(bad)} vertex indices out of range [0, {n}) (first: {int(bad[0])})")
    return idx


def default_anchors(rig: BlendshapeRig) -> np.ndarray:
    """One vertex per connected component: the one the generic blendshapes move least."""
    n = rig.n_vertices
    _, lab = connected_components(rig.F, n)
    motion = np.linalg.norm(rig.deltas, axis=2).max(axis=0) if rig.n_shapes else np.zeros(n)
    order = np.lexsort((np.arange(n), motion))
    _, first = np.unique(lab[order], return_index=True)
    return order[first]


def default_rigid(rig: BlendshapeRig, threshold: float) -> np.ndarray:
    """Vertices no generic blendshape moves by more than ``threshold`` times the largest offset (all if < 3)."""
    if rig.n_shapes == 0:
        return np.arange(rig.n_vertices)
    motion = np.linalg.norm(rig.deltas, axis=2).max(axis=0)
    idx = np.nonzero(motion <= threshold * motion.max())[0]
    return idx if len(idx) >= 3 else np.arange(rig.n_vertices)


def guesses_array(weights_init, scan_names, shape_names, source="weights-init") -> np.ndarray:
    """``{scan: {shape: w}}`` -> (s, k) array, NaN where there is no guess."""
    G = np.full((len(scan_names), len(shape_names)), np.nan)
    if not isinstance(weights_init, dict):
        raise InputError('weights-init must be a JSON object {"scan": {"shape": weight}}', source)
    for scan, ws in weights_init.items():
        if scan not in scan_names:
            raise InputError(f"unknown scan {scan!r}; scans are: {', '.join(scan_names)}", source)
        if not isinstance(ws, dict):
            raise InputError(f"entry for scan {scan!r} must be an object {{shape: weight}}", source)
        for shape, w in ws.items():
            names = [shape] if shape in shape_names else [shape + "_L", shape + "_R"]
            if not set(names) <= set(shape_names):
                raise InputError(f"scan {scan!r}: unknown blendshape {shape!r}", source)
            if isinstance(w, bool) or not isinstance(w, (int, float)) or not np.isfinite(w) or not 0 <= w <= 1:
                raise InputError(f"scan {scan!r}, {shape!r}: weight must be a number in [0, 1], got {w!r}", source)
            for nm in names:
                G[scan_names.index(scan), shape_names.index(nm)] = float(w)
    return G


def scan_residuals(aligned, pred) -> np.ndarray:
    """RMS vertex distance per scan."""
    return np.sqrt(np.mean(np.sum((aligned - pred) ** 2, axis=2), axis=1))


def fit_scans(neutral, deltas, scans, rigid, params: FaceParams, guesses=None, rounds: int = 2):
    """Align scans to a rig and estimate their weights (no change to the rig).

    Alternates Procrustes on the rigid mask (first against the neutral, then
    against each scan's current fit) and the weight QP.

    Returns
    -------
    weights (s, k), R (s, 3, 3), t (s, 3), residuals (s,)
    """
    S = np.asarray(scans, dtype=np.float64)
    N = np.asarray(neutral, dtype=np.float64)
    target = np.broadcast_to(N, S.shape)
    for _ in range(max(rounds, 1)):
        R, t, _ = procrustes(S[:, rigid], np.ascontiguousarray(target[:, rigid]))
        A = np.einsum("bij,bnj->bni", R, S) + t[:, None]
        W = fit_weights(deltas, A - N, params.sparseness, params.closeness, guesses, solver=params.weight_solver,
                        refit=params.refit_weights)
        target = N + np.tensordot(W, deltas, axes=(1, 0))
    R, t, _ = procrustes(S[:, rigid], np.ascontiguousarray(target[:, rigid]))
    A = np.einsum("bij,bnj->bni", R, S) + t[:, None]
    return W, R, t, scan_residuals(A, target)


def build_face_rig(generic: BlendshapeRig, target_neutral, scans, params: FaceParams | None = None, *,
                   scan_names=None, keep=(), stationary=None, rigid=None, weights_init=None,
                   combos=None, combo_shapes=None, on_iteration=None, progress=None) -> FaceResult:
    """Build an actor's blendshape rig from a generic rig, the actor's neutral and scans.

    Parameters
    ----------
    generic : BlendshapeRig
        Generic neutral and blendshapes (same topology as everything else).
    target_neutral : (n, 3) float array
        The actor's neutral.
    scans : (s, n, 3) float array
        Registered scans of the actor (any head pose).
    params : FaceParams, optional
    scan_names : list of str, optional
        Names of the scans (default ``scan0``...).
    keep : list of str
        Blendshapes not to optimise (they stay as transferred).
    stationary : int array, optional
        Vertices that never move (offset zero in every shape). Default: one
        anchor per connected component (the vertex the generic shapes move least).
    rigid : int array, optional
        Vertices used to align the scans. Default: see ``FaceParams.rigid_threshold``.
    weights_init : dict or (s, k) array, optional
        Weight guesses ``{scan: {shape: w}}`` (or an array with NaN for none).
    combos : dict, optional
        ``{combo: [base, ...]}``; combination shapes written with the rig.
    combo_shapes : dict, optional
        Generic combo shapes ``{combo: (n, 3) positions}`` giving the correctives.
    on_iteration : callable, optional
        ``on_iteration(i, deltas, weights)`` after each refinement iteration (debug output).
    progress : callable(str), optional
        The progress protocol (:mod:`rigkit.core.progress`): called with each
        stage's name as it starts and with ``"refine i/n"`` as each refinement
        iteration starts.

    Returns
    -------
    FaceResult
    """
    params = params or FaceParams()
    st = Stages(progress)
    N = np.asarray(target_neutral, dtype=np.float64)
    S = np.asarray(scans, dtype=np.float64)
    n = generic.n_vertices
    if N.shape != (n, 3):
        raise InputError(f"target neutral has {len(N)} vertices, the generic rig {n}")
    if not np.isfinite(N).all():
        raise InputError("target neutral has non-finite coordinates")
    if S.ndim != 3 or len(S) == 0:
        raise InputError("no scans given")
    if S.shape[1:] != (n, 3):
        raise InputError(f"scans have {S.shape[1]} vertices, the generic rig {n}")
    if not np.isfinite(S).all():
        raise InputError(f"scan {int(np.argmax(~np.isfinite(S).reshape(len(S), -1).all(1)))} has non-finite coordinates")
    scan_names = list(scan_names) if scan_names is not None else [f"scan{j}" for j in range(len(S))]
    if len(scan_names) != len(S):
        raise InputError(f"{len(scan_names)} scan names for {len(S)} scans")
    combos = check_combos(combos or {}, generic.names, "combos")
    combo_shapes = dict(combo_shapes or {})
    base_generic = generic

    with st.stage("transfer"):
        if params.split_asymmetric:
            xw = float(np.ptp(generic.neutral[:, 0])) or 1.0
            generic = split_asymmetric(generic, params.split_width * xw)
        names = list(generic.names)
        k = len(names)
        for s in keep:
            if s not in names and not {s + "_L", s + "_R"} <= set(names):
                raise InputError(f"keep: unknown blendshape {s!r}")
        free = np.ones(k, bool)
        for s in keep:
            for nm in ([s] if s in names else [s + "_L", s + "_R"]):
                free[names.index(nm)] = False
        fixed = default_anchors(generic) if stationary is None else _index_set(stationary, n, "stationary mask")
        op = GradientOperator(N, generic.F, fixed=fixed)
        Xstar, _ = deformation_transfer(generic.neutral, generic.deltas, N, generic.F, operator=op, full=True)
        prior = Xstar[:, :n].copy()
        Dstar = op.apply(Xstar)
        if combos:
            Gc = corrective_gradients(base_generic, combos, combo_shapes)
            corrective, _ = deformation_transfer(generic.neutral, None, N, generic.F, operator=op,
                                                 source_gradients=Gc)
        else:
            corrective = np.zeros((0, n, 3))

    with st.stage("align+weights"):
        rig_idx = default_rigid(base_generic, params.rigid_threshold) if rigid is None else _index_set(rigid, n, "rigid mask")
        if len(rig_idx) < 3:
            raise InputError(f"rigid mask needs at least 3 vertices, has {len(rig_idx)}")
        if weights_init is None:
            guesses = None
        elif isinstance(weights_init, dict):
            guesses = guesses_array(weights_init, scan_names, names)
        else:
            guesses = np.asarray(weights_init, dtype=np.float64)
        support = None
        if guesses is not None and params.exclusive_guesses:
            support = np.isfinite(guesses)
            support[~support.any(axis=1)] = True
        Fraw = triangle_frames(S, generic.F) @ op.Q  # scan gradients before alignment (+ identity)
        R, t, _ = procrustes(S[:, rig_idx], np.broadcast_to(N[rig_idx], (len(S), len(rig_idx), 3)).copy())
        aligned = np.einsum("bij,bnj->bni", R, S) + t[:, None]
        W = fit_weights(prior, aligned - N, params.sparseness, params.schedule("closeness", 0), guesses,
                        solver=params.weight_solver, refit=params.refit_weights, support=support)
        pred = N + np.tensordot(W, prior, axes=(1, 0))
        res = scan_residuals(aligned, pred)

    def total(r):
        return float(np.sqrt(np.mean(r ** 2)))

    residuals = [total(res)]
    best = dict(deltas=prior, W=W, R=R, t=t, res=res, it=0)
    deltas = prior
    it_run = 0
    eye = np.eye(3)
    for it in range(1, params.iterations + 1):
        st.report(f"refine {it}/{params.iterations}")
        with st.stage("refine gradients"):
            G = R[:, None] @ Fraw - eye
            D = refine_gradients(W, G, Dstar, params.schedule("beta", it), params.kappa, params.theta, free=free,
                                 chunk=params.chunk)
        with st.stage("positions"):
            deltas = op.solve(D)
            deltas[~free] = prior[~free]
        with st.stage("align+weights"):
            W = fit_weights(deltas, aligned - N, params.sparseness, params.schedule("closeness", it), guesses,
                            solver=params.weight_solver, refit=params.refit_weights, support=support)
            pred = N + np.tensordot(W, deltas, axes=(1, 0))
            R, t, _ = procrustes(S[:, rig_idx], np.ascontiguousarray(pred[:, rig_idx]))
            aligned = np.einsum("bij,bnj->bni", R, S) + t[:, None]
            res = scan_residuals(aligned, pred)
        it_run = it
        residuals.append(total(res))
        if on_iteration is not None:
            on_iteration(it, deltas, W)
        improved = residuals[-1] < total(best["res"])
        if improved:
            prev = total(best["res"])
            best = dict(deltas=deltas, W=W, R=R, t=t, res=res, it=it)
            if residuals[-1] > prev * (1.0 - params.tolerance):
                break
        else:
            break

    deltas = best["deltas"]
    with st.stage("combos"):
        cd = np.stack([deltas[expand_bases(combos[c], names)].sum(axis=0) + corrective[j]
                       for j, c in enumerate(combos)]) if combos else np.zeros((0, n, 3))
    rig = BlendshapeRig(N, deltas, names, generic.F, generic.polygons, generic.face_polygon, source="actor rig")
    return FaceResult(rig=rig, prior_deltas=prior, combo_names=list(combos), combo_deltas=cd, scan_names=scan_names,
                      weights=best["W"], rotations=best["R"], translations=best["t"], residuals=residuals,
                      scan_residuals=best["res"], times=st.timings, iterations_run=it_run,
                      best_iteration=best["it"], params=params)
