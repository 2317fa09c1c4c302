"""``quad_mesh``: a rig-guided field and a closed triangle mesh in, a pure-quad closed manifold mesh out.

Stages (timed, reported to ``progress``): ``check`` (closed, manifold, one
component), ``orientation`` (:mod:`~rigkit.field.quad.orientation`),
``hierarchy`` (:func:`~rigkit.field.quad.position.build_hierarchy`),
``position`` and ``extract`` (:mod:`~rigkit.field.quad.position`,
:mod:`~rigkit.field.quad.extract`; repeated up to ``calibration_steps``
times with the lattice spacing rescaled by ``sqrt(quads / target)`` until
the count is within ``tolerance``), ``smooth`` (tangential Laplacian steps,
each projected back onto the input; a step that would fold a quad is not
taken; if a quad stays folded or an input vertex is more than
:data:`MISSED_EDGES` quad edges from the quads, ``position``, ``extract``
and ``smooth`` are redone at a spacing 1 %, 2 % off, at most :data:`RETRIES`
times) and ``metrics`` (:func:`~rigkit.field.quad.metrics.quad_stats`).

The lattice spacing ``s`` is the side of the extracted quad-dominant mesh's
quads. With ``pure_quad="split"`` (default) every face is split once
(Catmull-Clark topology), the output's edges are about ``s / 2`` and a
surface of area ``A`` gets about ``4 A / s^2`` quads; with ``"tjoin"`` that
mesh is made pure quad locally (:mod:`~rigkit.field.quad.tjoin`: the quad
strips of a minimum T-join between its odd faces are cut in two), so the
output's edges are about ``s`` long and the strips add quads on top of
``A / s^2``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from scipy.spatial import cKDTree

from rigkit.core.errors import InputError
from rigkit.core.geometry import face_areas, scatter_sum
from rigkit.core.mesh import Mesh
from rigkit.core.params import check_choice
from rigkit.core.progress import ProgressFn, Stages
from rigkit.core.skeleton import Skeleton
from rigkit.core.topology import connected_components, fan_triangulate, is_closed_manifold
from rigkit.field.pipeline import FieldResult, compute_rig_field
from rigkit.field.polyvector import FieldParams
from rigkit.field.quad.base import QuadParams, lookup_edge_points, normalized, project_tangent
from rigkit.field.quad.cleanup import rotate_edges
from rigkit.field.quad.density import inscribed_radius, spacing_factor
from rigkit.field.quad.extract import (
    catmull_clark_split,
    collapse_and_repair,
    fine_edge_points,
    first_face,
    lattice_offsets,
    merge_pentagons,
    pair_triangles,
    vertex_crosses,
)
from rigkit.field.quad.metrics import (
    closest_points,
    corner_measures,
    mean_edge,
    quad_stats,
    surface_normals_at,
    surface_tree,
)
from rigkit.field.quad.orientation import smooth_crosses, vertex_cross_field
from rigkit.field.quad.position import Level, build_hierarchy, position_field, unique_edges
from rigkit.field.quad.relax import SquareSolve, joint_zone, square_offsets
from rigkit.field.quad.strain import bend_poses, blend_with_field, strain_crosses
from rigkit.field.quad.tjoin import pure_quads
from rigkit.skinning import compute_weights

#: fine vertices per coarse lattice point below which the input is subdivided first
MIN_FINE_PER_POINT = 6.0
#: first lattice spacing of the T-join path, in units of ``sqrt(area / quads)`` (the strips' cuts add quads)
TJOIN_SPACING = 1.2
#: most rounds of :func:`untangle`
UNTANGLE_ROUNDS = 60
#: re-extractions at spacings 1 %, 2 % ... off the calibrated one when quads stay folded after untangling
#: or a part of the input is missed
RETRIES = 4
#: an input vertex farther than this many mean quad edges from the quad mesh is a missed part (a finger tip)
MISSED_EDGES = 1.5


@dataclass(eq=False)
class QuadResult:
    """A quad mesh and how it was made.

    Attributes
    ----------
    V : (k, 3) float
        Quad mesh vertices.
    QF : (q, 4) int
        Quads, counter-clockwise seen from outside.
    params : QuadParams
    stats : dict
        :func:`~rigkit.field.quad.metrics.quad_stats` of the result.
    spacing : float
        Lattice spacing of the extraction (output edges are about half of it
        with the split, about as long with the T-join).
    calibration : list of (spacing, quads)
        Every extraction tried.
    coarse_quads, coarse_triangles, coarse_pentagons : int
        The extracted quad-dominant mesh before it is made pure quad.
    repaired_clusters : int
        Clusters split back by the repair.
    subdivided : int
        Midpoint subdivisions of the input made before the solve.
    timings : dict
        Seconds per stage.
    strips, strip_quads : int
        With the T-join: the quad strips cut and the quads they crossed (0 with the split).
    """

    V: np.ndarray
    QF: np.ndarray
    params: QuadParams
    stats: dict
    spacing: float
    calibration: list
    coarse_quads: int
    coarse_triangles: int
    repaired_clusters: int
    subdivided: int
    timings: dict = field(default_factory=dict)
    coarse_pentagons: int = 0
    strips: int = 0
    strip_quads: int = 0

    def mesh(self) -> Mesh:
        """The result as a :class:`~rigkit.core.Mesh`: fan triangles for computation, the quads kept for OBJ output."""
        F, owner = fan_triangulate(self.QF)
        return Mesh(self.V, F, [q for q in self.QF], owner, source="quad mesh", check_degenerate=False)

    def to_dict(self) -> dict:
        """Statistics as a flat JSON-ready dict (what ``rigkit quad --json`` writes)."""
        return {
            **self.stats,
            "target_quads": self.params.faces,
            **{f"param_{k}": v for k, v in self.params.to_dict().items()},
            "spacing": self.spacing,
            "calibration": [[float(s), int(c)] for s, c in self.calibration],
            "coarse_quads": self.coarse_quads,
            "coarse_triangles": self.coarse_triangles,
            "coarse_pentagons": self.coarse_pentagons,
            "strips": self.strips,
            "strip_quads": self.strip_quads,
            "repaired_clusters": self.repaired_clusters,
            "subdivided": self.subdivided,
            "timings_s": self.timings,
        }


def check_input_mesh(V: np.ndarray, F: np.ndarray, source=None) -> None:
    """Raise :class:`InputError` unless ``(V, F)`` is one closed, oriented, edge-manifold component.

    Examples
    --------
    >>> V = np.eye(3).tolist() + [[0, 0, 0]]
    >>> check_input_mesh(np.array(V), np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]))
    >>> check_input_mesh(np.array(V), np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2]]))
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: the mesh is not closed (or not an oriented manifold): the quad mesher needs a closed surface; fill its holes first
    """
    if not is_closed_manifold(F):
        raise InputError("the mesh is not closed (or not an oriented manifold): the quad mesher needs a closed "
                         "surface; fill its holes first", source)
    used = np.unique(F)
    k, _ = connected_components(F, len(V))
    k -= len(V) - len(used)  # isolated vertices are not surface components
    if k > 1:
        raise InputError(f"the mesh has {k} connected components; quad-mesh each one separately "
                         "(rigkit.core.rig.split_rig splits a rigged mesh)", source)


def midpoint_subdivide(V: np.ndarray, F: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Split every triangle into four at its edge midpoints; returns ``V``, ``F`` and each new face's parent.

    Examples
    --------
    >>> V2, F2, parent = midpoint_subdivide(np.eye(3), np.array([[0, 1, 2]]))
    >>> V2.shape, F2.shape, parent.tolist()
    ((6, 3), (4, 3), [0, 0, 0, 0])
    """
    n, m = len(V), len(F)
    a = F.ravel()
    b = F[:, [1, 2, 0]].ravel()
    key = np.minimum(a, b) * n + np.maximum(a, b)
    ukey, inv = np.unique(key, return_inverse=True)
    Vm = 0.5 * (V[ukey // n] + V[ukey % n])
    e = (n + inv).reshape(m, 3)  # e[f, k]: midpoint of side k -> k + 1
    F2 = np.concatenate([np.stack([F[:, 0], e[:, 0], e[:, 2]], 1), np.stack([F[:, 1], e[:, 1], e[:, 0]], 1),
                         np.stack([F[:, 2], e[:, 2], e[:, 1]], 1), e])
    return np.concatenate([V, Vm]), F2, np.tile(np.arange(m), 4)


def smooth_on_surface(X, QF, V, F, steps: int, rate: float = 0.5, tree=None, *, relax: int = 0, align: float = 0.0,
                      raw=None, detail: float = 0.0) -> np.ndarray:
    """Tangential smoothing of the quad mesh, each step projected onto ``(V, F)``, then untangling.

    First ``steps`` uniform-Laplacian steps; then :func:`snap_features`
    puts back tips the smoothing rounded off; then ``relax`` steps of the
    relaxation towards the field-turned squares (:mod:`~rigkit.field.quad.relax`,
    each a global solve, taken fully; ``align``, ``raw``: the turn and the
    field on ``(V, F)``); the snapped vertices are not held there (with
    ``detail``, the guard below keeps those on a tip that sticks out). A
    step is kept only where it folds no quad (scaled Jacobian
    stays > :data:`FOLD` at every corner of the quads around a vertex; a
    relaxation step must also not take a quad's smallest one below
    min(:data:`SNAP_KEEP`, what it was)); vertices of quads it would spoil
    keep their previous position, and so do those whose step would leave an
    input vertex farther than ``detail`` mean quad edges from the quad mesh
    (or farther than it was; thin parts keep their quads). Quads still folded
    (thin parts, where a projection lands on the wrong side) are then
    untangled by :func:`untangle`.
    With ``detail``, :func:`reach_farthest` then brings in the input vertex
    farthest from the quads while a quad vertex can take it.
    ``tree``: :func:`~rigkit.field.quad.metrics.surface_tree` of ``(V, F)``
    when the caller has one.
    """
    if tree is None:
        tree = surface_tree(V, F)
    a = QF.ravel()
    b = np.roll(QF, -1, axis=1).ravel()
    n = len(X)
    Aj = sp.coo_matrix((np.ones(2 * len(a)), (np.r_[a, b], np.r_[b, a])), shape=(n, n)).tocsr()
    Aj.data[:] = 1.0
    deg = np.maximum(np.asarray(Aj.sum(1)).ravel(), 1.0)
    _, f, X = closest_points(V, F, X, tree)

    def quad_quality(Y):  # each quad's smallest corner scaled Jacobian
        return corner_measures(Y, QF, surface_normals_at(V, F, Y, QF, tree))[1].min(axis=1)

    def vertices_of(bad):
        out = np.zeros(n, bool)
        out[QF[bad].ravel()] = True
        return out

    h = mean_edge(X, QF)
    Tq, owner = fan_triangulate(QF)

    def guarded_steps(X, f, count, goal_of, keep=None, rate=rate):
        """``count`` steps, ``rate`` of the way towards ``goal_of(X, normals)``. A vertex stays where a step
        would fold one of its quads (without ``keep``: scaled Jacobian <= FOLD, vertices of quads folded
        before excepted) or, with ``keep``, take one below min(keep, what it was); and (``detail``) where it
        would uncover the input, unless it is on a folded quad. A step that does not settle in 8 rounds of
        holding is not taken."""
        q0 = quad_quality(X) if count else None
        for _ in range(count):
            folded0 = vertices_of(q0 <= FOLD)
            FN = normalized(np.cross(V[F[f, 1]] - V[F[f, 0]], V[F[f, 2]] - V[F[f, 0]]))
            _, f2, Y = closest_points(V, F, X + rate * project_tangent(goal_of(X, FN) - X, FN), tree)
            if detail > 0:  # input vertices a step could leave farther than detail * h from the quads
                d0, c0, _ = closest_points(X, Tq, V)
                # a distance can grow by no more than the move of the closest quad's corners
                reach = np.linalg.norm(Y - X, axis=1)[QF[owner[c0]]].max(axis=1)
                risk = np.flatnonzero(np.sqrt(d0) + reach > detail * h)
                lim = np.maximum(d0[risk], (detail * h) ** 2) * (1.0 + 1e-9)
            for _ in range(8):  # keep a step only where it spoils nothing
                q1 = quad_quality(Y)
                if keep is None:
                    hold = vertices_of(q1 <= FOLD) & ~folded0
                else:
                    hold = vertices_of(q1 < np.minimum(keep, q0) - 1e-12)
                if detail > 0 and len(risk):
                    lost = closest_points(Y, Tq, V[risk])[0] > lim
                    hold |= vertices_of(owner[c0[risk[lost]]]) & ~folded0  # unfolding comes first
                hold &= np.any(Y != X, axis=1)
                if not hold.any():
                    q0 = q1  # the next step starts from Y
                    break
                Y[hold] = X[hold]
                f2[hold] = f[hold]
            else:  # did not settle: skip the step
                Y, f2 = X, f
            X, f = Y, f2
        return X, f

    X, f = guarded_steps(X, f, steps, lambda Y, _: Aj @ Y / deg[:, None])
    # the tips put back are not held: the detail guard keeps a vertex on a tip that sticks out, and lets one
    # that went onto a bump of the surface go (held, those bumps cost the armadillo 3.5 degrees of corner deviation)
    snapped = snap_features(X, QF, V, F, tree)
    f = closest_points(V, F, snapped, tree)[1] if relax else f
    solver = SquareSolve(QF, n)
    X, _ = guarded_steps(snapped, f, relax, lambda Y, N: solver.step(Y, N, square_offsets(Y, QF, V, F, raw, align, tree)),
                         keep=SNAP_KEEP, rate=1.0)
    X = untangle(X, QF, V, F, Aj, deg, tree)
    return reach_farthest(X, QF, V, F, tree, detail) if detail > 0 else X


def reach_farthest(X, QF, V, F, tree, detail: float, far: float = 0.2, rounds: int = 50) -> np.ndarray:
    """Bring in the input vertex farthest from the quad mesh, one quad vertex at a time, while one can take it.

    Each round, the input vertex farthest from the quads, if it is farther
    than ``far`` mean quad edges, becomes the position of the first of its
    three nearest quad vertices whose quads keep their smallest scaled
    Jacobian above min(:data:`SNAP_KEEP`, what it was) and that leaves no
    input vertex farther from the quads than max(what it was, ``detail``
    edges). The rounds stop at the first farthest vertex no quad vertex can
    take: the farthest distance (the Hausdorff distance to the input) is set
    there, and moving other vertices would only spoil quads. Unlike
    :func:`snap_features`, which brings in every tip before the smoothing,
    this moves only the few vertices that lower the farthest distance, after
    it (on the creature at 5k quads, 10 vertices: 0.35 -> 0.26 % of the
    diagonal, the corners 0.08 degrees off).

    Examples
    --------
    A flat patch of 2 x 2 quads whose middle vertex sits 0.5 under an input
    vertex; the middle vertex takes it:

    >>> X = np.array([[x, y, 0.0] for y in (0, 1, 2) for x in (0, 1, 2)])
    >>> QF = np.array([[0, 1, 4, 3], [1, 2, 5, 4], [3, 4, 7, 6], [4, 5, 8, 7]])
    >>> V = X.copy(); V[4, 2] = 0.5
    >>> F = np.array([[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4], [3, 4, 7], [3, 7, 6], [4, 5, 8], [4, 8, 7]])
    >>> reach_farthest(X, QF, V, F, surface_tree(V, F), 0.4)[4].tolist()
    [1.0, 1.0, 0.5]
    """
    h = mean_edge(X, QF)
    T, _ = fan_triangulate(QF)
    k = len(QF)
    quads_of = sp.csr_matrix((np.ones(4 * k), (QF.ravel(), np.repeat(np.arange(k), 4))), shape=(len(X), k))
    near_input = cKDTree(V)
    d2 = closest_points(X, T, V)[0]
    bound = (detail * h) ** 2

    def smallest_sj(Y, qs):
        return corner_measures(Y, QF[qs], surface_normals_at(V, F, Y, QF[qs], tree))[1].min(axis=1)

    for _ in range(rounds):
        i = int(np.argmax(d2))
        if d2[i] <= (far * h) ** 2:
            break
        reach = np.sqrt(d2[i])
        dist = ((X - V[i]) ** 2).sum(1)
        nearest = np.argpartition(dist, 2)[:3]
        for v in nearest[np.argsort(dist[nearest])]:
            qs = quads_of.indices[quads_of.indptr[v]:quads_of.indptr[v + 1]]
            Y = X.copy()
            Y[v] = V[i]
            sj0, sj1 = smallest_sj(X, qs), smallest_sj(Y, qs)
            if np.any((sj1 <= SNAP_KEEP) & (sj1 < sj0)):
                continue
            # the input vertices whose distance can change: near the quads of v, before or after the move
            r0 = reach + np.linalg.norm(X[QF[qs]].reshape(-1, 3) - X[v], axis=1).max()
            r1 = reach + np.linalg.norm(Y[QF[qs]].reshape(-1, 3) - Y[v], axis=1).max()
            S = np.union1d(near_input.query_ball_point(X[v], r0), near_input.query_ball_point(Y[v], r1)).astype(np.int64)
            d2S = closest_points(Y, T, V[S])[0]
            if np.any(d2S > np.maximum(d2[S], bound) * (1.0 + 1e-9)):
                continue
            X, d2[S] = Y, d2S
            break
        else:
            break
    return X


def uncovered(X, QF, V) -> float:
    """Distance of the input vertex ``V`` farthest from the quad mesh ``(X, QF)``, in mean quad edges.

    Examples
    --------
    >>> X = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> uncovered(X, np.array([[0, 1, 2, 3]]), np.array([[0.5, 0.5, 2.0]]))
    2.0
    """
    T, _ = fan_triangulate(QF)
    h = mean_edge(X, QF)
    return float(np.sqrt(closest_points(X, T, V)[0].max())) / h


def snap_features(X, QF, V, F, tree, rounds: int = 6, far: float = 0.2) -> np.ndarray:
    """Pull quad vertices onto input vertices the quad mesh misses (tips that smoothing or the lattice cut off).

    Each round, the input vertices farther than ``far`` times the mean quad
    edge from the quad mesh are found; the nearest quad vertex of each takes
    the position of the farthest of those that chose it, unless that takes
    one of its quads' smallest scaled Jacobian below :data:`SNAP_KEEP` (and
    lower than it was).
    """
    h = mean_edge(X, QF)
    n = len(X)
    T, _ = fan_triangulate(QF)  # the quads do not change, only where their corners are
    for _ in range(rounds):
        d2, _, _ = closest_points(X, T, V)
        miss = np.flatnonzero(d2 > (far * h) ** 2)
        if len(miss) == 0:
            break
        _, near = cKDTree(X).query(V[miss])
        order = np.lexsort((d2[miss], near))  # per quad vertex, the farthest missed input vertex last
        last = np.r_[near[order][1:] != near[order][:-1], True]
        pick, src = near[order][last], miss[order][last]
        ok = np.ones(len(pick), bool)
        sj0 = corner_measures(X, QF, surface_normals_at(V, F, X, QF, tree))[1].min(axis=1)
        for _ in range(10):  # drop the moves that spoil a quad, until what is left spoils nothing
            Y = X.copy()
            Y[pick[ok]] = V[src[ok]]
            _, sj = corner_measures(Y, QF, surface_normals_at(V, F, Y, QF, tree))
            bad = np.zeros(n, bool)
            bad[QF[(sj.min(axis=1) <= SNAP_KEEP) & (sj.min(axis=1) < sj0)].ravel()] = True
            if not (ok & bad[pick]).any():
                break
            ok &= ~bad[pick]
        else:
            ok[:] = False
        if not ok.any():
            break
        X = X.copy()
        X[pick[ok]] = V[src[ok]]
    return X


#: a quad corner with a scaled Jacobian at or below this counts as folded while smoothing
FOLD = 0.05
#: a snap to a missed tip is kept only if every quad it moves keeps its smallest scaled Jacobian above this
SNAP_KEEP = 0.25


def untangle(X, QF, V, F, Aj, deg, tree, rounds: int = UNTANGLE_ROUNDS) -> np.ndarray:
    """Move the vertices of folded quads, an independent set at a time, to the best of a few candidate positions.

    Candidates per vertex: where it is, 1/4 ... 1 of the way to the mean of
    its neighbours, the mean of its quads' centres and halfway there, each
    projected onto the input; the one with the largest smallest scaled
    Jacobian over the vertex's quads wins if it beats the current position.
    """
    n = len(X)
    qk = np.repeat(np.arange(len(QF)), 4)
    qc = np.tile(np.arange(4), len(QF))
    qv = QF.ravel()
    rng = np.random.default_rng(0)
    prio = rng.random(n)
    cnt = np.bincount(qv, minlength=n).astype(float)
    for _ in range(rounds):
        SN = surface_normals_at(V, F, X, QF, tree)
        _, sj = corner_measures(X, QF, SN)
        qmin = sj.min(axis=1)
        bad_q = qmin <= 0
        if not bad_q.any():
            break
        flagged = np.zeros(n, bool)
        flagged[QF[bad_q].ravel()] = True
        # also their neighbours' quads: a fold is often fixed by moving a vertex next to it
        flagged[QF[np.isin(QF, np.flatnonzero(flagged)).any(axis=1)].ravel()] = True
        pm = np.where(flagged, prio, -1.0)
        qmax = pm[QF].max(axis=1)
        vmax = np.full(n, -1.0)
        np.maximum.at(vmax, qv, qmax[qk])
        sel = flagged & (pm >= vmax)
        R = Aj @ X / deg[:, None]
        centres = X[QF].mean(axis=1)
        C = scatter_sum(qv, centres[qk], n) / np.maximum(cnt, 1)[:, None]
        cands = [X] + [X + t * (R - X) for t in (0.25, 0.5, 0.75, 1.0)] + [C, 0.5 * (X + C)]
        inc = sel[qv]
        ik, ic, iv = qk[inc], qc[inc], qv[inc]
        best = np.full(n, -np.inf)
        best_pos = X.copy()
        for j, Y in enumerate(cands):
            if j:
                Y = X.copy()
                Y[sel] = closest_points(V, F, cands[j][sel], tree)[2]
            Xq = X[QF[ik]]
            Xq[np.arange(len(ik)), ic] = Y[iv]
            _, sjq = corner_measures(Xq.reshape(-1, 3), np.arange(4 * len(ik)).reshape(-1, 4), SN[ik])
            score = np.full(n, np.inf)
            np.minimum.at(score, iv, sjq.min(axis=1))
            better = sel & (score > best + 1e-12)
            best[better] = score[better]
            best_pos[better] = Y[better]
        X = best_pos
    return X


def next_spacing(tried: list, target: int) -> float:
    """The next lattice spacing to try, from the ``(spacing, quads)`` pairs tried so far.

    Once two tries bracket the target, interpolate log-linearly between the
    narrowest bracketing pair (the largest spacing above the target, the
    smallest wider one below it; a spacing tried already is replaced by the
    bracket's geometric middle); until then scale the last spacing by
    ``sqrt(quads / target)`` (quads grow as ``1 / spacing^2``).

    Examples
    --------
    >>> round(next_spacing([(1.0, 400)], 100), 6)
    2.0
    >>> round(next_spacing([(1.0, 400), (2.0, 50)], 100), 4)
    1.5874
    """
    s, c = tried[-1]
    above = [(si, ci) for si, ci in tried if ci > target]
    below = [(si, ci) for si, ci in tried if ci <= target]
    if not above or not below:
        return float(s * np.sqrt(c / target))
    # the narrowest bracket in spacing (counts are not exactly monotonic in the spacing)
    s0, c0 = max(above)
    wider = [t for t in below if t[0] > s0]
    s1, c1 = min(wider) if wider else max(below, key=lambda t: t[1])
    if c0 == c1:  # pragma: no cover - counts equal on both sides cannot happen (c0 > target >= c1)
        return float(np.sqrt(s0 * s1))
    w = (np.log(c0) - np.log(target)) / (np.log(c0) - np.log(c1))
    nxt = float(np.exp(np.log(s0) + w * (np.log(s1) - np.log(s0))))
    if any(abs(nxt / si - 1) < 1e-9 for si, _ in tried):  # tried already: halve the bracket instead
        nxt = float(np.sqrt(s0 * s1))
    return nxt


def quad_mesh(mesh: Mesh, raw, params: QuadParams | None = None, *, field_source=None, joint_zone=None,
              progress: ProgressFn = None) -> QuadResult:
    """Pure-quad, closed, manifold mesh of ``mesh`` whose quads follow the 4-direction field ``raw``.

    Parameters
    ----------
    mesh : Mesh
        Closed, oriented, edge-manifold triangle mesh of one component.
    raw : (m, k, 3) float
        Field vectors per face (``FieldResult.raw``, or
        :func:`rigkit.io.directional.read_rawfield`).
    params : QuadParams, optional
    field_source : str, optional
        Named in errors about ``raw`` (the field file).
    joint_zone : (m,) float, optional
        Per input face, 0..1, how much it lies in a joint's blend zone
        (:func:`rigkit.field.quad.relax.joint_zone` of the skinning weights):
        the relaxation turns its squares ``relax_align`` of the way onto the
        field there and only squares them up where the zone is 0. ``None``:
        ``relax_align`` everywhere.
    progress : callable(str), optional

    Returns
    -------
    QuadResult

    Raises
    ------
    InputError
        An open, non-manifold or multi-component mesh, or a field that does
        not match the mesh.
    """
    params = QuadParams() if params is None else params
    st = Stages(progress)
    V, F = mesh.V, mesh.F
    with st.stage("check"):
        check_input_mesh(V, F, mesh.source)
        raw = np.asarray(raw, dtype=np.float64)
        align = params.relax_align
        if joint_zone is not None:
            joint_zone = np.asarray(joint_zone, dtype=np.float64)
            if joint_zone.shape != (len(F),):
                raise InputError(f"the joint zone needs one value per face ({len(F)}), got shape {joint_zone.shape}")
            if not np.all((joint_zone >= 0) & (joint_zone <= 1)):
                raise InputError("the joint zone's values must lie in [0, 1] (and be finite)")
            align = align * joint_zone
        area = float(face_areas(V, F).sum())
        target = params.faces if params.faces > 0 else max(24, int(round(area / params.edge_length ** 2)))
        split = params.pure_quad == "split"  # the lattice at twice the output's edge length, then split
        s = (2.0 if split else TJOIN_SPACING) * np.sqrt(area / target)
    with st.stage("orientation"):
        N, Q = vertex_cross_field(V, F, raw, field_source)
        Vf, Ff, rawf = V, F, raw
        subdivided = 0
        while len(Vf) < MIN_FINE_PER_POINT * target / (4.0 if split else 1.0) and subdivided < 3:
            Vf, Ff, parent = midpoint_subdivide(Vf, Ff)
            rawf = rawf[parent]
            subdivided += 1
        if subdivided:
            N, Q = vertex_cross_field(Vf, Ff, rawf, field_source)
    with st.stage("hierarchy"):
        FN = normalized(np.cross(Vf[Ff[:, 1]] - Vf[Ff[:, 0]], Vf[Ff[:, 2]] - Vf[Ff[:, 0]]))
        A = np.bincount(Ff.ravel(), weights=np.repeat(face_areas(Vf, Ff) / 3.0, 3), minlength=len(Vf))
        E = unique_edges(Ff.ravel(), Ff[:, [1, 2, 0]].ravel(), len(Vf))
        h = float(np.linalg.norm(Vf[E[:, 0]] - Vf[E[:, 1]], axis=1).mean())  # the fine edge length
        if params.orientation_smoothing > 0:
            Q = smooth_crosses(N, Q, E, A, int(np.ceil((params.orientation_smoothing * s / h) ** 2)))
        levels, parents = build_hierarchy(Level(Vf, N, Q, A, E))
    radius = None
    if params.thin_parts > 0:
        # the same output quads around a thin part either way: a split lattice cell is two output edges
        per_radius = params.thin_parts * (1.0 if split else 0.5)
        with st.stage("thickness"):  # the balls that matter are below a few lattice cells
            radius = inscribed_radius(Vf, N, cap=4.0 * s / per_radius)

            def factor(s):  # finer where the surface is thin, averaged over about a cell
                return spacing_factor(radius, s, E, A, int(np.ceil((s / h) ** 2)), per_radius)

            # the count goes with the integral of (s f)^-2: widen the first spacing to match it
            s0 = s
            for _ in range(3):
                s = s0 * float(np.sqrt((A / factor(s) ** 2).sum() / A.sum()))

    def extract_at(s):
        st.start("position")
        st.report(f"position field {len(calibration) + 1}: spacing {s:.4g}")
        sv = s if radius is None else s * factor(s)
        O = position_field(levels, parents, sv, params.iterations)
        st.stop()
        with st.stage("extract"):
            off = lattice_offsets(Vf, N, Q, O, E, sv)
            Fq, P, lab, splits = collapse_and_repair(Vf, Ff, FN, O, E, off, sv)
            NV, QV = vertex_crosses(lab, len(P), N, Q, A)
            quads, tris = pair_triangles(Fq, P, NV, QV)
            quads, tris, pentas = merge_pentagons(quads, tris, P, NV)
            ek, epos = fine_edge_points(Vf, E, lab, len(P))
            nq = len(P)

            def edge_point(x, y):  # the fine edge point between clusters x and y (a quad's diagonal, a pentagon's seam)
                return lookup_edge_points((ek, epos), x, y, nq, 0.5 * (P[x] + P[y]))

            tc = Vf[Ff[first_face(tris, Ff, lab)]].mean(axis=1)
            centres = [edge_point(quads[:, 0], quads[:, 2]), tc, edge_point(pentas[:, 0], pentas[:, 2])]
            if params.pure_quad == "tjoin":
                X, QF, info = pure_quads([quads, tris, pentas], P, (ek, epos), centres)
            else:
                X, QF = catmull_clark_split([quads, tris, pentas], P, (ek, epos), centres)
                info = {"strips": 0, "strip_quads": 0}
            used, QF = np.unique(QF, return_inverse=True)  # drop clusters left on no face
            X, QF = X[used], QF.reshape(-1, 4)
            info.update(coarse_quads=len(quads), coarse_triangles=len(tris), coarse_pentagons=len(pentas))
        calibration.append((s, len(QF)))
        return abs(len(QF) / target - 1.0), s, X, QF, info, splits

    tree = surface_tree(V, F)  # the input's AABB tree, for every smoothing try and the metrics

    def smooth(X, QF):
        if params.valence_cleanup:
            with st.stage("cleanup"):
                _, f, _ = closest_points(V, F, X, tree)  # the input's normal at each vertex judges folds
                VN = normalized(np.cross(V[F[f, 1]] - V[F[f, 0]], V[F[f, 2]] - V[F[f, 0]]))
                QF, _ = rotate_edges(X, QF, VN, params.valence_cleanup)
        with st.stage("smooth"):
            X = smooth_on_surface(X, QF, V, F, params.smoothing, tree=tree, relax=params.relax,
                                  align=align, raw=raw, detail=params.keep_detail)
            _, sj = corner_measures(X, QF, surface_normals_at(V, F, X, QF, tree))
            # what is wrong with a try, worst first: folded quads, then how far a missed part sticks out
            return X, QF, (int(np.count_nonzero(sj.min(axis=1) <= 0)), max(0.0, uncovered(X, QF, V) - MISSED_EDGES))

    best = None
    calibration = []
    for _ in range(params.calibration_steps):
        tried = extract_at(s)
        if best is None or tried[0] < best[0]:
            best = tried
        if tried[0] <= params.tolerance:
            break
        s = next_spacing(calibration, target)
    err, s, X, QF, info, splits = best
    X, QF, wrong = smooth(X, QF)
    # a fold the untangling could not undo, or a thin part the lattice missed: re-extract at a slightly
    # other spacing, keep the least wrong try
    for k in range(RETRIES if wrong > (0, 0.0) else 0):
        tried = extract_at(best[1] * (1.0 + 0.01 * (k // 2 + 1) * (-1) ** k))
        if tried[0] > max(params.tolerance, err):
            continue
        Xr, QFr, wrong_r = smooth(tried[2], tried[3])
        if wrong_r < wrong:
            err, s, _, _, info, splits = tried
            X, QF, wrong = Xr, QFr, wrong_r
        if wrong == (0, 0.0):
            break
    with st.stage("metrics"):
        stats = quad_stats(X, QF, V, F, raw, tree=tree)
    return QuadResult(V=X, QF=QF, params=params, stats=stats, spacing=s, calibration=calibration,
                      coarse_quads=info["coarse_quads"], coarse_triangles=info["coarse_triangles"],
                      repaired_clusters=splits, subdivided=subdivided, timings=st.finish(),
                      coarse_pentagons=info["coarse_pentagons"], strips=info["strips"],
                      strip_quads=info["strip_quads"])


def rig_quad_mesh(mesh: Mesh, skeleton: Skeleton, *, raw=None, W=None, skinning: str = "bbw",
                  field_params: FieldParams | None = None, params: QuadParams | None = None,
                  field_source=None, skin_result: bool = False, poses=None, bend_deg: float | None = None,
                  progress: ProgressFn = None) -> RigQuadResult:
    """Rig-guided quad mesh: the field (computed, or given as ``raw``), the quads, optionally their skinning weights.

    With ``poses`` the quads follow, near the joints, the principal stretch
    directions of the skinned deformation under those poses (deformation-aware
    alignment, :mod:`rigkit.field.quad.strain`), blended face by face with the
    rig field by the stretch's confidence (``QuadParams.strain_kappa``) and
    smoothed over ``QuadParams.strain_smoothing`` lattice cells.

    Parameters
    ----------
    mesh : Mesh
    skeleton : Skeleton
    raw : (m, k, 3) float, optional
        A field read from a file (:func:`rigkit.io.directional.read_rawfield`);
        ``None`` computes the rig-guided field (:func:`rigkit.field.compute_rig_field`).
    W : (n, b) float, optional
        Weights of the input mesh for the field; ``None`` computes them with
        ``skinning`` (with a given ``raw`` and no poses, none are computed).
        They also set where the relaxation turns the quads onto the field
        (``joint_zone`` of :func:`quad_mesh`); without weights, everywhere.
    skinning : {"bbw", "heat"}
        Weight method for the field (when ``W`` is None) and for the quad mesh.
    field_params : FieldParams, optional
    params : QuadParams, optional
    field_source : str, optional
        The field file, named in errors.
    skin_result : bool
        Also compute skinning weights on the quad mesh's triangulation.
    poses : list of (b, 4) float, optional
        Sample poses (relative bone quaternions, :func:`rigkit.skinning.deform.read_pose`,
        :func:`rigkit.field.quad.strain.bend_poses`) for the deformation-aware
        alignment; the strain is that of LBS and DQS with the field's weights.
    bend_deg : float, optional
        Also (or, without ``poses``, only) the blind sample poses of
        :func:`rigkit.field.quad.strain.bend_poses`: every main joint bent
        by ``+-bend_deg`` about two axes across its bone, for when the
        animation's poses are not known.
    progress : callable(str), optional

    Returns
    -------
    RigQuadResult
    """
    check_choice("skinning", skinning, ("bbw", "heat"))
    check_input_mesh(mesh.V, mesh.F, mesh.source)  # before the (slower) weights and field
    st = Stages(progress)
    field_res = None
    with st.stage("field"):
        if raw is None:
            field_res = compute_rig_field(mesh, skeleton, W=W, skinning=skinning, params=field_params,
                                          progress=progress)
            raw = field_res.raw
    strain_share = None
    if W is None and field_res is not None:
        W = field_res.W
    if poses or bend_deg:
        with st.stage("strain"):
            params = QuadParams() if params is None else params
            if W is None:
                W = compute_weights(mesh, skeleton, skinning, progress=progress).W
            poses = list(poses or []) + (bend_poses(skeleton, W, bend_deg, axes=2) if bend_deg else [])
            zs = strain_crosses(mesh.V, mesh.F, W, skeleton, poses)
            raw, strain_share = blend_with_field(mesh.V, mesh.F, raw, zs, params.strain_kappa)
            params = params.with_poses()
    with st.stage("quad"):
        quad = quad_mesh(mesh, raw, params, field_source=field_source, progress=progress,
                         joint_zone=None if W is None else joint_zone(mesh.F, W))
    Wq = None
    if skin_result:
        with st.stage("skinning"):
            Wq = compute_weights(quad.mesh(), skeleton, skinning, progress=progress).W
    return RigQuadResult(quad=quad, field=field_res, W=Wq, timings=st.finish(), strain_share=strain_share)


@dataclass(eq=False)
class RigQuadResult:
    """What :func:`rig_quad_mesh` returns.

    Attributes
    ----------
    quad : QuadResult
    field : FieldResult or None
        ``None`` when the field was given.
    W : (k, b) float or None
        Weights of the quad mesh's vertices (``skin_result=True``).
    timings : dict
        Seconds for ``field``, ``strain``, ``quad``, ``skinning`` and ``total``.
    strain_share : (m,) float or None
        With sample poses: the principal stretch directions' share of each
        input face's cross (0 = the rig field alone).
    """

    quad: QuadResult
    field: FieldResult | None
    W: np.ndarray | None
    timings: dict
    strain_share: np.ndarray | None = None

    def to_dict(self) -> dict:
        """The quad statistics, the field's singularity count and the timings (``rigkit quad --json``)."""
        out = self.quad.to_dict()
        out["field"] = "given" if self.field is None else "computed"
        if self.field is not None:
            out["field_singularities"] = self.field.sings.count
            out["field_time_s"] = self.field.time_field_s
            out["weights_time_s"] = self.field.time_weights_s
        out["pipeline_timings_s"] = self.timings
        out["alignment"] = "rig field" if self.strain_share is None else "rig field + strain under sample poses"
        if self.strain_share is not None:
            out["strain_share_mean"] = float(self.strain_share.mean())
            out["strain_faces"] = int(np.count_nonzero(self.strain_share > 0.5))
        return out
