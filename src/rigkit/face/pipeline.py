"""Per-actor facial rig generation: transfer, align, weigh, refine (the ``rigkit face`` pipeline).

Estimation stage: deformation transfer of the generic blendshapes onto the
actor's neutral (one factorisation for all shapes), rigid alignment of every
scan (Procrustes on the rigid mask) and initial weights (bounded QP; a scan
with guesses uses its guessed shapes and the unrequested ones that are a large
part of it, :func:`rigkit.face.weights.add_extras`).
Refinement stage, in rounds (:mod:`rigkit.face.refine`): the shapes' changes
from the transferred ones given the weights, with a per-shape locality prior
and a regularisation chosen by K-fold cross-validation over the scans; a shape
is refined only if that lowers the held-out fit (or no fold can test it, see
``FaceParams.untested_shapes``); then new weights and a new alignment. A round
is kept only if it lowers the cross-validated held-out fit. Last, a session's
guesses may fix each shape's overall scale (``FaceParams.guess_scale``).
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
from rigkit.face.refine import (anchor_to_guesses, cross_validate, locality_weights, refine_offsets, selected_error,
                                shrink_to_noise)
from rigkit.face.transfer import GradientOperator, deformation_transfer
from rigkit.face.weights import add_extras, fit_weights, scan_sparseness

#: vertices the cross-validation measures at most (a regular subset of those some shape may move)
CV_VERTICES = 4000

#: weight QP solvers (:func:`rigkit.face.weights.fit_weights`)
WEIGHT_SOLVERS = ("clarabel", "lsq_linear")


@dataclass(frozen=True)
class FaceParams(Params):
    """Every constant of the face pipeline (frozen, validated; loadable from a settings file).

    Attributes
    ----------
    iterations : int
        Refinement rounds at most (each: refine the shapes, then refit the
        weights and the alignment); a round is kept only if it lowers the
        cross-validated held-out fit by more than ``tolerance``.
    beta : float or None
        Regularisation weight of the refinement (pull towards the transferred
        shapes). ``None`` (default): chosen per round by K-fold
        cross-validation over the scans from ``n_betas`` values spaced
        geometrically in ``[beta_min, beta_max]``.
    beta_min, beta_max : float
        Range searched for ``beta``.
    n_betas : int
        Values of ``beta`` tried.
    cv_folds : int
        Folds of the cross-validation over scans (at most the number of scans).
    untested_shapes : str
        A shape used by one scan only cannot be tested by any fold:
        ``refine`` it at ``beta_untested``, or ``keep`` it as transferred.
    beta_untested : float
        Regularisation of an untested shape the weight QP put in its one scan
        (it may be a spurious pick).
    beta_requested : float
        Regularisation of an untested shape its one scan's guesses name (a
        session asked for it, so it is known to be there). Chosen on session
        seeds 1 and 5 of ``bench/face.py``: 0.01 against 0.1 and 0.001.
    noise_shrink : float
        Factor on the noise energy each shape's update is shrunk against
        (:func:`rigkit.face.refine.shrink_to_noise`; 0: no shrinkage).
    kappa, theta : float
        Locality prior ``((1 + r) / (kappa + r))^theta`` with ``r`` a shape's
        offset at a vertex over its own largest offset (EBFR's prior weights,
        made independent of the units and of each shape's size).
    sparseness : float
        L1 weight of the weight QP, relative to each blendshape's squared size
        (``l1_scale = "shape"``) or to the scan's size per unit of offset
        (``"scan"``, :func:`rigkit.face.weights.scan_sparseness`).
    l1_scale : str
        ``shape`` or ``scan``.
    closeness : float
        Pull of the weights towards the user's guesses (same scale), in the
        estimation stage.
    closeness_final : float or None
        Its value in the last round's weight step (geometric schedule);
        ``None`` keeps ``closeness``.
    refit_weights : bool
        Relaxed L1 weights: the sparseness term selects each scan's shapes,
        then they are refitted without it (:func:`rigkit.face.weights.fit_weights`).
    exclusive_guesses : bool
        A scan with weight guesses uses only the shapes guessed for it; the
        others stay at zero (EBFR's user-given weight vector per pose, where an
        unnamed shape means "not in this expression"). Scans without guesses
        may use every shape.
    extra_gain, extra_size : float
        A scan with guesses (and ``exclusive_guesses``) also uses a shape it
        was not asked for when that shape removes at least ``extra_gain`` of
        the scan's remaining squared residual and its offset is at least
        ``extra_size`` times the requested shapes' offset
        (:func:`rigkit.face.weights.add_extras`); ``extra_gain`` 1 or more: never.
    guess_scale : float
        How far a session's guesses fix each shape's overall scale, which
        scans cannot tell from its weights (:func:`rigkit.face.refine.anchor_to_guesses`):
        1 when the actor performed the guessed expressions in full, 0 (default)
        keeps the transferred shape's scale.
    tolerance : float
        A round must lower the cross-validated held-out residual by this fraction.
    rigid_threshold : float
        Default rigid mask (no ``rigid`` given): vertices no generic blendshape
        moves by more than this fraction of the largest offset.
    split_asymmetric : bool
        Split every blendshape not named ``*_L``/``*_R`` into left/right halves.
    split_width : float
        Half-width of the left/right falloff, as a fraction of the generic
        neutral's width (x extent).
    chunk : int
        Vertices per stacked per-vertex solve.
    weight_solver : str
        ``clarabel`` (any terms) or ``lsq_linear`` (no sparseness).

    Examples
    --------
    >>> p = FaceParams(iterations=2)
    >>> p.iterations, p.replace(beta=0.1).beta_grid().tolist(), len(p.beta_grid())
    (2, [0.1], 13)
    >>> FaceParams(kappa=0)
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: kappa: must be > 0, got 0
    """

    iterations: int = 2
    beta: float | None = None
    beta_min: float = 1e-3
    beta_max: float = 10.0
    n_betas: int = 13
    cv_folds: int = 4
    untested_shapes: str = "refine"
    beta_untested: float = 0.1
    beta_requested: float = 0.01
    noise_shrink: float = 1.0
    kappa: float = 0.1
    theta: float = 2.0
    sparseness: float = 0.1
    closeness: float = 0.01
    closeness_final: float | None = None
    refit_weights: bool = True
    exclusive_guesses: bool = True
    extra_gain: float = 0.5
    extra_size: float = 0.3
    guess_scale: float = 0.0
    l1_scale: str = "shape"
    tolerance: float = 1e-3
    rigid_threshold: float = 0.02
    split_asymmetric: bool = False
    split_width: float = 0.05
    chunk: int = 2048
    weight_solver: str = "clarabel"

    def validate(self) -> None:
        check_number("iterations", self.iterations, lo=0, integer=True)
        if self.beta is not None:
            check_number("beta", self.beta, lo=0, lo_open=True)
        check_number("beta_min", self.beta_min, lo=0, lo_open=True)
        check_number("beta_max", self.beta_max, lo=self.beta_min)
        check_number("n_betas", self.n_betas, lo=1, hi=100, integer=True)
        check_number("cv_folds", self.cv_folds, lo=2, hi=100, integer=True)
        check_choice("untested_shapes", self.untested_shapes, ("refine", "keep"))
        check_number("beta_untested", self.beta_untested, lo=0, lo_open=True)
        check_number("beta_requested", self.beta_requested, lo=0, lo_open=True)
        check_number("noise_shrink", self.noise_shrink, lo=0)
        check_number("kappa", self.kappa, lo=0, lo_open=True)
        check_number("theta", self.theta, lo=0, hi=100)
        check_number("sparseness", self.sparseness, lo=0)
        check_number("closeness", self.closeness, lo=0)
        check_number("extra_gain", self.extra_gain, lo=0, lo_open=True)
        check_number("extra_size", self.extra_size, lo=0)
        check_number("guess_scale", self.guess_scale, lo=0, hi=1)
        check_choice("l1_scale", self.l1_scale, ("shape", "scan"))
        if self.closeness_final is not None:
            check_number("closeness_final", self.closeness_final, lo=0)
        check_number("tolerance", self.tolerance, lo=0, hi=1)
        check_number("rigid_threshold", self.rigid_threshold, lo=0)
        check_number("split_width", self.split_width, lo=0)
        check_number("chunk", self.chunk, lo=1, integer=True)
        check_choice("weight_solver", self.weight_solver, WEIGHT_SOLVERS)
        if self.weight_solver == "lsq_linear" and self.sparseness > 0:
            raise ParamError("weight_solver", f"lsq_linear cannot take a sparseness term (sparseness = "
                             f"{self.sparseness:g}); set sparseness = 0 or use clarabel")

    def beta_grid(self) -> np.ndarray:
        """The values of ``beta`` cross-validation chooses from (``[beta]`` when it is set)."""
        if self.beta is not None:
            return np.array([float(self.beta)])
        return np.geomspace(self.beta_min, self.beta_max, self.n_betas)

    def schedule(self, name: str, step: int) -> float:
        """Value of ``closeness`` at a weight fit ``0..iterations`` (0: the estimation stage): geometric."""
        first, last = getattr(self, name), getattr(self, name + "_final")
        if last is None or first == last:
            return float(first)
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
    cv, cv_log : dict, list of dict
        The cross-validation of the kept round and of every round: ``beta``,
        held-out squared residuals (``heldout_sq``; ``heldout_sq_transfer``
        for the transferred shapes), per-shape ``gains``, the ``selected``
        (refined) and ``untested`` shapes; :meth:`refinement_dict` summarises them.
    scales : (k,) array
        Each shape's scale set by the guesses (``FaceParams.guess_scale``; 1: unchanged).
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
    cv: dict | None = None
    cv_log: list = field(default_factory=list)
    scales: np.ndarray | None = None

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
            "refinement": self.refinement_dict(),
        }

    def refinement_dict(self) -> dict:
        """What the cross-validation chose: beta per round, which shapes were refined, the held-out gain."""
        names = list(self.rig.names)
        rounds = []
        # held-out fits are relative to the transferred rig's, with the estimation stage's weights (round 1)
        base = float(self.cv_log[0]["heldout_sq_transfer"]) if self.cv_log else 1.0
        base = base or 1.0
        for c in self.cv_log:
            rounds.append({
                "untested": int(np.sum(c["untested"])),
                "round": c["iteration"],
                "beta": c["beta"],
                "heldout_fit_vs_transfer": float(np.sqrt(c["heldout_sq"] / base)),
                "n_refined": int(np.sum(c["selected"])),
                "cv_error_by_beta": {f"{b:.3g}": float(np.sqrt(e / base)) for b, e in zip(c["betas"], c["errors"])},
            })
        # beta: chosen by the cross-validation for the shapes it could test; the untested ones use beta_untested
        out = {"rounds": rounds, "kept_round": self.best_iteration, "beta_untested": self.params.beta_untested,
               "beta_requested": self.params.beta_requested}
        if self.scales is not None:
            out["guess_scale"] = {nm: float(c) for nm, c in zip(names, self.scales) if c != 1.0}
        c = self.cv
        if c is None:
            out.update(refined=[], untested=[], heldout_fit_vs_transfer=1.0, beta=None, shape_gain={})
            return out
        out.update(
            beta=c["beta"],
            refined=[nm for nm, sel in zip(names, c["selected"]) if sel],
            untested=[nm for nm, u, sel in zip(names, c["untested"], c["selected"]) if u and sel],
            heldout_fit_vs_transfer=float(np.sqrt(c["heldout_sq"] / base)),
            # per shape: the fraction of the transferred rig's held-out squared residual that refining it removes
            shape_gain={nm: float(g / base) for nm, g in zip(names, c["gains"]) if g != 0},
        )
        return out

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


def l1_weights(params: FaceParams, deltas, offsets):
    """The weight QP's L1 weights for ``params.l1_scale``: ``sparseness``, or (s, k) relative to each scan."""
    if params.l1_scale == "scan":
        return scan_sparseness(deltas, offsets, params.sparseness)
    return params.sparseness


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
        W = fit_weights(deltas, A - N, l1_weights(params, deltas, A - N), params.closeness, guesses, solver=params.weight_solver,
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
        prior, _ = deformation_transfer(generic.neutral, generic.deltas, N, generic.F, operator=op)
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
            try:
                guesses = np.asarray(weights_init, dtype=np.float64)
            except (TypeError, ValueError):
                raise InputError('weights-init must be {"scan": {"shape": weight}} or an (s, k) array') from None
            if guesses.shape != (len(S), k):
                raise InputError(f"weights-init array must be ({len(S)}, {k}), got {guesses.shape}")
            if (np.isfinite(guesses) & ((guesses < 0) | (guesses > 1))).any() or np.isinf(guesses).any():
                raise InputError("weights-init weights must be in [0, 1] (NaN: no guess)")
        requested = None  # the shapes each scan may use: its guessed ones (a scan with none: all)
        if guesses is not None and params.exclusive_guesses:
            requested = np.isfinite(guesses)
            requested[~requested.any(axis=1)] = True

        def fit(D, Y, it):
            """The weights of the shapes ``D`` on the scans' offsets ``Y``, at refinement iteration ``it``."""
            support = requested
            if requested is not None and params.extra_gain < 1:  # strong unrequested co-activations get their shape
                support = add_extras(D, Y, requested, params.extra_gain, params.extra_size)
            return fit_weights(D, Y, l1_weights(params, D, Y), params.schedule("closeness", it), guesses,
                               solver=params.weight_solver, refit=params.refit_weights, support=support)

        R, t, _ = procrustes(S[:, rig_idx], np.broadcast_to(N[rig_idx], (len(S), len(rig_idx), 3)).copy())
        aligned = np.einsum("bij,bnj->bni", R, S) + t[:, None]
        Y = aligned - N
        W = fit(prior, Y, 0)
        pred = N + np.tensordot(W, prior, axes=(1, 0))
        res = scan_residuals(aligned, pred)

    def total(r):
        return float(np.sqrt(np.mean(r ** 2)))

    residuals = [total(res)]
    best = dict(deltas=prior, W=W, R=R, t=t, res=res, it=0, cv=None)
    with st.stage("refine"):
        # the locality prior: each shape may change where it moves (relative to its own size), not where
        # it is still; never at a stationary vertex or for a kept shape
        lam = locality_weights(prior, params.kappa, params.theta)
        lam[~free] = np.inf
        lam[:, fixed] = np.inf
        # nor on the rigid mask: the scans are aligned there, and a shape free to change there could trade its
        # change for a head rotation (the alignment and the shapes would drift together)
        lam[:, rig_idx] = np.inf
        betas = params.beta_grid()
        # the cross-validation measures at most CV_VERTICES vertices where some shape may change (a stride)
        movable = np.nonzero(np.isfinite(lam).any(axis=0))[0]
        cv_vertices = movable[:: max(1, -(-len(movable) // CV_VERTICES))]
    cv_log = []
    it_run = 0
    res_rigid = (aligned - pred)[:, rig_idx]
    for it in range(1, params.iterations + 1):
        st.report(f"refine {it}/{params.iterations}")
        with st.stage("refine"):
            Rs = Y - np.tensordot(W, prior, axes=(1, 0))  # the scans' residuals under the transferred shapes
            cv = cross_validate(W, Rs, lam, betas, params.cv_folds, chunk=params.chunk, vertices=cv_vertices)
            # refined: the shapes whose refinement lowers the held-out fit; with untested_shapes = "refine" also
            # those the folds cannot test (used in one scan only), at beta_untested
            used = (np.abs(W) > 0).any(axis=0) & free
            selected = cv["gains"] > 0
            if params.untested_shapes == "refine":
                selected |= used & (cv["gains"] == 0)
            err = selected_error(W, Rs[:, cv_vertices], cv["fold_updates"], selected)
            if not err <= cv["baseline"]:  # the tested shapes together must not fit the held-out scans worse
                selected &= cv["gains"] == 0
                err = cv["baseline"]
            untested = used & (cv["gains"] == 0)
            # the untested shapes at beta_untested, the others at the cross-validated beta: one solve, beta per
            # shape carried by the locality weights
            # (a shape a session asked for in its one scan is known to be in it: beta_requested; one the weight
            # QP put in a single scan may be a spurious pick: beta_untested)
            asked = np.zeros(k, bool) if requested is None else ((W > 0) & np.isfinite(guesses)).any(axis=0)
            beta_u = np.where(asked, params.beta_requested, params.beta_untested)
            scale = np.where(untested, beta_u / cv["beta"], 1.0)
            x, e0 = refine_offsets(W, Rs, lam * scale[:, None], cv["beta"], chunk=params.chunk, noise_energy=True)
            # the measurement noise, from the scans' residuals on the rigid vertices (no shape moves them)
            noise_var = float(np.mean(res_rigid ** 2))
            x = shrink_to_noise(x, e0, params.noise_shrink * noise_var)
            deltas = prior + x * selected[:, None, None]
        with st.stage("align+weights"):
            W = fit(deltas, Y, it)
            pred = N + np.tensordot(W, deltas, axes=(1, 0))
            R, t, _ = procrustes(S[:, rig_idx], np.ascontiguousarray(pred[:, rig_idx]))
            aligned = np.einsum("bij,bnj->bni", R, S) + t[:, None]
            Y = aligned - N
            res = scan_residuals(aligned, pred)
            res_rigid = (aligned - pred)[:, rig_idx]
        it_run = it
        residuals.append(total(res))
        cv_log.append(dict(iteration=it, beta=cv["beta"], heldout_sq=err, heldout_sq_transfer=cv["baseline"],
                           gains=cv["gains"], selected=selected, untested=untested, betas=cv["betas"], errors=cv["errors"]))
        if on_iteration is not None:
            on_iteration(it, deltas, W)
        prev = best["cv"]["heldout_sq"] if best["cv"] is not None else np.inf
        if err < prev * (1.0 - params.tolerance) or (best["cv"] is None and selected.any()):
            best = dict(deltas=deltas, W=W, R=R, t=t, res=res, it=it, cv=cv_log[-1])
        else:
            break
        if not selected.any():
            break

    deltas, W = best["deltas"], best["W"]
    scales = np.ones(k)
    if guesses is not None and params.guess_scale > 0:
        deltas, W, scales = anchor_to_guesses(deltas, W, guesses, params.guess_scale, movable=free)
    with st.stage("combos"):
        cd = np.stack([deltas[expand_bases(combos[c], names)].sum(axis=0) + corrective[j]
                       for j, c in enumerate(combos)]) if combos else np.zeros((0, n, 3))
    rig = BlendshapeRig(N, deltas, names, generic.F, generic.polygons, generic.face_polygon, source="actor rig")
    return FaceResult(rig=rig, prior_deltas=prior, combo_names=list(combos), combo_deltas=cd, scan_names=scan_names,
                      weights=W, rotations=best["R"], translations=best["t"], residuals=residuals,
                      scan_residuals=best["res"], times=st.timings, iterations_run=it_run,
                      best_iteration=best["it"], params=params, cv=best["cv"], cv_log=cv_log, scales=scales)
