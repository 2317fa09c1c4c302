"""Synthetic faces for the demo, tests and benchmarks: a toy generic rig, actors and their scans.

No public set of real per-actor scans in a generic model's topology exists, so
the face pipeline is checked against actors synthesised from a generic model
(ICT-FaceKit, :func:`rigkit.face.files.load_ict`, or the toy sheet of
:func:`make_toy_generic`): the actor's neutral is the generic neutral plus a
random combination of identity modes, its "true" blendshapes are the generic
ones transferred onto it plus smooth actor-specific changes, and its scans are
a capture session (one requested expression per scan, few shapes at strong
weights) made from the true blendshapes, moved rigidly, plus noise. See
:func:`make_synthetic_actor` for every choice, and
:func:`rigkit.face.metrics.blendshape_error` for the metric.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.topology import fan_triangulate
from rigkit.face.blendshapes import BlendshapeRig, GenericModel
from rigkit.face.files import load_ict
from rigkit.face.pipeline import default_anchors
from rigkit.face.transfer import GradientOperator, deformation_transfer
from rigkit.io import write_mesh


def _bump(V, c, rho):
    r2 = np.sum((V - c) ** 2, axis=1) / rho**2
    return np.where(r2 < 1, (1 - r2) ** 3, 0.0)


def make_toy_generic(nx: int = 17, ny: int = 15) -> GenericModel:
    """A small face-like quad sheet with six blendshapes and four identity modes (for quick tests and demos).

    The sheet spans ``x, y in [-1, 1]`` and bulges towards ``+z``; it is
    symmetric about ``x = 0``. Shapes: ``browUp_L/R``, ``smile_L/R``,
    ``jawOpen``, ``pucker``; none moves the top band ``y > 0.75`` (the rigid mask).
    """
    x, y = np.meshgrid(np.linspace(-1, 1, nx), np.linspace(-1, 1, ny))
    x, y = x.ravel(), y.ravel()
    V = np.stack([x, y, 0.6 * (1 - 0.35 * x**2 - 0.25 * y**2)], axis=1)
    i, j = np.meshgrid(np.arange(nx - 1), np.arange(ny - 1))
    a = (j * nx + i).ravel()
    Q = np.stack([a, a + 1, a + nx + 1, a + nx], axis=1)
    F, owner = fan_triangulate(Q)
    ez, ey = np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0])
    spec = [
        ("browUp_L", (0.45, 0.45), 0.3, 0.12 * ey),
        ("browUp_R", (-0.45, 0.45), 0.3, 0.12 * ey),
        ("smile_L", (0.45, -0.45), 0.3, np.array([0.08, 0.08, 0.0])),
        ("smile_R", (-0.45, -0.45), 0.3, np.array([-0.08, 0.08, 0.0])),
        ("jawOpen", (0.0, -0.85), 0.55, -0.2 * ey + 0.03 * ez),
        ("pucker", (0.0, -0.5), 0.3, 0.1 * ez),
    ]
    D = np.stack([_bump(V[:, :2], np.array(c), rho)[:, None] * d for _, c, rho, d in spec])
    rig = BlendshapeRig(V, D, [s[0] for s in spec], F, [q for q in Q], owner, source="toy generic")
    ids = np.stack([
        np.stack([0 * x, 0 * x, 0.1 * x**2], 1),
        np.stack([0.06 * x, 0 * x, 0 * x], 1),
        np.stack([0 * x, 0.05 * y, 0.02 * y], 1),
        np.stack([0 * x, 0 * x, 0.04 * np.cos(np.pi * x / 2) * np.sin(np.pi * y / 2)], 1),
    ])
    return GenericModel(rig, ids, np.nonzero(y > 0.75)[0])


@dataclass
class SyntheticActor:
    """A synthetic actor: its neutral, the true blendshapes and the scans made from them."""

    generic: BlendshapeRig
    rigid: np.ndarray
    neutral: np.ndarray
    true_deltas: np.ndarray
    scans: np.ndarray
    weights: np.ndarray
    rotations: np.ndarray
    translations: np.ndarray
    holdout_scans: np.ndarray
    holdout_weights: np.ndarray
    requested: np.ndarray | None = None

    @property
    def observed(self) -> np.ndarray:
        """Shapes active in some fitting scan (bool, (k,)); the others cannot be refined."""
        return (self.weights > 0).any(axis=0)


def _smooth_field(V, rng, n_centres, sigma, dim):
    c = V[rng.choice(len(V), n_centres, replace=False)]
    K = np.exp(-np.sum((V[:, None] - c[None]) ** 2, axis=2) / (2 * sigma**2))  # (n, L)
    f = K @ rng.normal(size=(n_centres, dim))
    return f / (np.abs(f).max() or 1.0)


def expression_units(names) -> list[list[int]]:
    """Group blendshapes into the units an actor performs: ``X_L``/``X_R`` pairs and single shapes.

    Returns lists of shape indices, in the order of first appearance.
    """
    names = list(names)
    units, seen = [], {}
    for i, nm in enumerate(names):
        base = nm[:-2] if nm.endswith(("_L", "_R")) else nm
        other = base + ("_R" if nm.endswith("_L") else "_L") if base != nm else None
        if base != nm and other in names:
            if base in seen:
                units[seen[base]].append(i)
                continue
            seen[base] = len(units)
        units.append([i])
    return units


def unit_regions(rig: BlendshapeRig, units) -> np.ndarray:
    """Which half of the face each unit acts on: True for the upper face (brows, eyes), False for the lower.

    A unit's height is the motion-weighted mean ``y`` of its vertices; units
    above the middle of the range of those heights are "upper".
    """
    nrm = np.linalg.norm(rig.deltas, axis=2)  # (k, n)
    y = rig.neutral[:, 1]
    h = np.array([float(np.sum(nrm[u] * y) / max(np.sum(nrm[u]), 1e-300)) for u in units])
    return h > 0.5 * (h.min() + h.max())


def _expression_weights(units, upper, k, n_scans, total, active, weight_range, one_sided, second, leak, rng):
    """Weights of scans that each perform one or two expression units (see :func:`make_synthetic_actor`)."""
    W = np.zeros((total, k))
    lo, hi = weight_range
    nu = len(units)
    order = rng.permutation(nu)
    # deal the units out so that a scan given two gets one upper-face and one lower-face unit when it can
    up = [u for u in order if upper[u]]
    dn = [u for u in order if not upper[u]]
    dealt = [[] for _ in range(n_scans)]
    for j, u in enumerate(up[::-1] if len(up) < len(dn) else dn[::-1]):  # the larger group first
        dealt[j % n_scans].append(u)
    rest = dn[::-1] if len(up) < len(dn) else up[::-1]
    slots = sorted(range(n_scans), key=lambda j: len(dealt[j]))
    for j, u in zip(slots * (len(rest) // max(n_scans, 1) + 1), rest):
        dealt[j].append(u)
    for j in range(total):
        chosen = list(dealt[j]) if j < n_scans else []
        if not chosen:
            chosen.append(int(rng.integers(nu)))
        if len(chosen) == 1 and rng.uniform() < second:
            other = [u for u in range(nu) if upper[u] != upper[chosen[0]]] or list(range(nu))
            chosen.append(int(other[rng.integers(len(other))]))
        picked = []
        for ui in chosen:
            unit = units[ui]
            if len(unit) == 2 and rng.uniform() < one_sided:
                unit = [unit[rng.integers(2)]]  # a one-sided expression (a wink, half a smile)
            if sum(map(len, picked)) + len(unit) <= active or not picked:
                picked.append(unit)
        for unit in picked:
            w = rng.uniform(lo, hi)
            W[j, unit] = w * rng.uniform(0.85, 1.0, size=len(unit)) if len(unit) > 1 else w
    # unintended co-activations: a weak extra shape the actor was not asked for (not in the requested set)
    requested = W > 0
    for j in np.nonzero(rng.uniform(size=total) < leak)[0]:
        others = np.nonzero(~requested[j])[0]
        if len(others):
            W[j, others[rng.integers(len(others))]] = rng.uniform(0.05, 0.2)
    return W, requested


def _mix_weights(k, n_scans, total, active, rng):
    """Random mixes of ``active`` shapes at weights in [0.2, 1] (the earlier, harder set-up)."""
    W = np.zeros((total, k))
    cover = rng.permutation(k)
    for j in range(total):
        idx = rng.choice(k, min(active, k), replace=False)
        if j < n_scans:  # make sure every shape shows up in a fitting scan
            lo = (j * active) % k
            forced = cover[lo: lo + active] if j * active < k else []
            idx = np.unique(np.concatenate([forced, idx]).astype(int))[: max(active, len(forced))]
        W[j, idx] = rng.uniform(0.2, 1.0, size=len(idx))
    return W


def _actor_identity(model: GenericModel, rng, identity_scale: float):
    """A random actor neutral ``N`` from the identity modes, the generic shapes transferred onto it ``T``, and
    ``N``'s bounding-box diagonal (one draw from ``rng``, the same for every synthetic actor kind)."""
    g = model.rig
    nid = len(model.identity_deltas)
    N = g.neutral + np.tensordot(rng.normal(scale=identity_scale, size=nid), model.identity_deltas, axes=(0, 0))
    op = GradientOperator(N, g.F, fixed=default_anchors(g))
    T, _ = deformation_transfer(g.neutral, g.deltas, N, g.F, operator=op)
    return N, T, float(np.linalg.norm(N.max(0) - N.min(0)))


def make_synthetic_actor(model: GenericModel, seed: int = 0, n_scans: int = 24, n_holdout: int = 6,
                         identity_scale: float = 1.0, change: float = 0.3, active: int = 4,
                         kind: str = "expressions", weight_range=(0.6, 1.0), one_sided: float = 0.2,
                         second: float = 0.3,
                         leak: float = 0.25,
                         rotation_deg: float = 10.0, translation: float = 0.05, noise: float = 1e-4,
                         ) -> SyntheticActor:
    """Synthesise an actor from a generic model: identity, true blendshapes and scans.

    Parameters
    ----------
    model : GenericModel
        Generic rig, identity modes and rigid mask (:func:`rigkit.face.files.load_ict`, :func:`make_toy_generic`).
    seed : int
        Seed of every random choice.
    n_scans, n_holdout : int
        Scans for fitting, and extra scans held back for evaluation.
    identity_scale : float
        Standard deviation of the identity weights. 1 is ICT's own sampler
        (N(0, 1) per mode; ICT's modes are 1-sigma offsets), i.e. a typical
        member of ICT's population, not a scaled-down one.
    change : float
        Size of the actor-specific changes relative to each transferred shape.
    active : int
        Most blendshapes active in one scan.
    kind : {"expressions", "mixes"}
        ``expressions`` (default, the realistic set-up): every scan performs
        one expression unit (a ``X_L``/``X_R`` pair, or a single shape), with
        probability ``second`` a second one from the other half of the face
        (:func:`unit_regions`), at most ``active`` shapes in all; a pair is
        performed on one side only with probability ``one_sided``. Every unit
        is performed in some fitting scan: units are dealt out in a random
        order, and when there are more units than scans, a scan given two gets
        an upper-face and a lower-face one (a capture protocol combines
        expressions that do not interfere, as FACS's upper and lower action
        units). Held-back scans draw their units at random. ``mixes``: random mixes of
        exactly ``active`` shapes at weights in [0.2, 1] (the earlier set-up;
        far harder, and unlike a capture session).
    weight_range : (float, float)
        Range of an expression's weight (``expressions``); the two halves of
        a pair differ by up to 15 %.
    one_sided : float
        Probability that a pair is performed on one side only.
    second : float
        Probability that a scan dealt one unit performs a second one, from the
        other half of the face (``expressions``).
    leak : float
        Probability that a scan also shows a weak (weight in [0.05, 0.2])
        shape the actor was not asked for (``expressions``).
    rotation_deg, translation : float
        Largest head rotation (degrees) and translation (fraction of the bounding-box diagonal).
    noise : float
        Gaussian noise standard deviation, fraction of the bounding-box diagonal.

    Returns
    -------
    SyntheticActor
        With ``requested`` the weights the actor was asked for (1 for the
        performed shapes, 0 for the others): the initial guesses a capture
        session provides.

    Notes
    -----
    Why this set-up. Per-actor sample scans (Example-Based Facial Rigging,
    the thesis) are a capture session: the actor is asked for one expression
    per scan (a smile, a brow raise, a wink, a jaw opening, sometimes two at
    once), so few blendshapes are active per scan, at strong weights, and the
    operator knows which ones. The identity is drawn as ICT draws it; across
    ICT's population the transferred shapes differ from the generic ones by
    only a few per cent (``bench/face.py`` prints it). The actor-specific
    expression changes are what a per-actor rig is for: true shape ``i`` is
    ``T_i + C_i`` with ``T_i`` the generic shape transferred onto the actor and
    ``C_i = T_i a_i + |T_i| u_i`` (``a_i``, ``u_i`` smooth random scalar and
    vector fields with a length scale of 15 % of the head), so each change is
    smooth and lives where the shape moves (``|T_i|`` per vertex). ``C_i`` is
    made orthogonal to ``T_i`` and scaled to ``||C_i|| = change ||T_i||``: a
    pure rescaling of a shape cannot be told apart from a change of its weight
    in any scan, so it is left out of the truth.

    The random draws are made in the same order for both kinds, so the
    identity and the true shapes of a seed do not depend on ``kind``.
    """
    if kind not in ("expressions", "mixes"):
        raise InputError(f"unknown synthetic scan kind {kind!r}; use expressions or mixes")
    rng = np.random.default_rng(seed)
    g = model.rig
    k = g.n_shapes
    N, T, diag = _actor_identity(model, rng, identity_scale)
    true = np.empty_like(T)
    for i in range(k):  # k smooth fields (loop over shapes, not vertices)
        a = _smooth_field(N, rng, 6, 0.15 * diag, 1)
        u = _smooth_field(N, rng, 6, 0.15 * diag, 3)
        u /= np.linalg.norm(u, axis=1).max() or 1.0
        c = T[i] * a + np.linalg.norm(T[i], axis=1, keepdims=True) * u
        tt = float(np.sum(T[i] * T[i]))
        if tt > 0:
            c -= (float(np.sum(c * T[i])) / tt) * T[i]  # no pure rescaling: scans cannot tell it from a weight
            c *= change * np.sqrt(tt) / (np.linalg.norm(c) or 1.0)
        true[i] = T[i] + c
    total = n_scans + n_holdout
    if kind == "mixes":
        W = _mix_weights(k, n_scans, total, active, rng)
        requested = W > 0
    else:
        units = expression_units(g.names)
        W, requested = _expression_weights(units, unit_regions(g, units), k, n_scans, total, max(int(active), 1),
                                           weight_range, one_sided, second, leak, rng)
    poses = N + np.tensordot(W, true, axes=(1, 0))
    Rm = Rotation.from_rotvec(
        rng.normal(size=(total, 3)) / np.sqrt(3) * np.deg2rad(rotation_deg) * rng.uniform(0, 1, (total, 1))
    ).as_matrix()
    tm = rng.uniform(-1, 1, (total, 3)) * translation * diag
    scans = np.einsum("bij,bnj->bni", Rm, poses) + tm[:, None] + rng.normal(scale=noise * diag, size=poses.shape)
    return SyntheticActor(g, model.rigid, N, true, scans[:n_scans], W[:n_scans], Rm[:n_scans], tm[:n_scans],
                          scans[n_scans:], W[n_scans:], requested=requested[:n_scans].astype(float))


def write_toy_face(out) -> Path:
    """Write the toy face example that ``rigkit demo`` and the README run ``rigkit face`` on.

    The toy generic rig (:func:`make_toy_generic`) as ``generic/neutral.obj``
    plus one OBJ per blendshape, a synthetic actor's neutral ``actor.obj`` and
    its 8 scans ``scans/scan00.obj`` ... (seed 3, at most 3 shapes per scan),
    all as quad OBJs of one topology.

    Parameters
    ----------
    out : str or Path
        Folder to write into (created).

    Returns
    -------
    Path
        ``out``.
    """
    out = Path(out)
    (out / "generic").mkdir(parents=True, exist_ok=True)
    (out / "scans").mkdir(exist_ok=True)
    a = make_synthetic_actor(make_toy_generic(), seed=3, n_scans=8, n_holdout=0, active=3)
    g = a.generic
    mesh = Mesh(g.neutral, g.F, g.polygons, g.face_polygon)
    write_mesh(out / "generic" / "neutral.obj", mesh)
    for name, d in zip(g.names, g.deltas):
        write_mesh(out / "generic" / f"{name}.obj", mesh, g.neutral + d)
    write_mesh(out / "actor.obj", mesh, a.neutral)
    for j, s in enumerate(a.scans):
        write_mesh(out / "scans" / f"scan{j:02d}.obj", mesh, s)
    return out


def _varied_shapes(T, V, rng, diag, scale_range, gain, off):
    """True shapes ``s_i g_i(x) T_i + |T_i| o_i(x)``: per-shape scale, smooth gain, smooth offsets off ``T_i``."""
    k = len(T)
    true = np.empty_like(T)
    scales = rng.uniform(*scale_range, size=k)
    for i in range(k):  # k smooth fields (a loop over shapes, not vertices)
        g = 1.0 + gain * _smooth_field(V, rng, 6, 0.15 * diag, 1)
        u = _smooth_field(V, rng, 6, 0.15 * diag, 3)
        nt = np.linalg.norm(T[i], axis=1, keepdims=True)
        d = T[i] / np.maximum(nt, 1e-300)
        u -= np.sum(u * d, axis=1, keepdims=True) * d  # off the shape's own direction at every vertex
        u /= np.linalg.norm(u, axis=1).max() or 1.0
        true[i] = scales[i] * (g * T[i] + off * nt * u)
    return true, scales


def _session_weights(k, total, n_train, rng, weight_range, extra):
    """Capture-session weights: 1-2 requested shapes per scan, sometimes a weak extra one."""
    W = np.zeros((total, k))
    req = np.zeros((total, k), bool)
    cover = list(rng.permutation(k))
    for j in range(total):
        n_req = 1 + int(rng.uniform() < 0.5)
        idx = [cover.pop() for _ in range(min(n_req, len(cover)))] if j < n_train else []
        while len(idx) < n_req:
            c = int(rng.integers(k))
            if c not in idx:
                idx.append(c)
        W[j, idx] = rng.uniform(*weight_range, size=len(idx))
        req[j, idx] = True
        if rng.uniform() < extra:
            others = np.nonzero(~req[j])[0]
            W[j, others[rng.integers(len(others))]] = rng.uniform(0.05, 0.25)
    return W, req


def make_varied_actor(model: GenericModel, seed: int = 0, setup: str = "blind", noise: float = 0.01,
                      n_scans: int = 24, n_holdout: int = 12, identity_scale: float = 1.0,
                      scale_range=(0.76, 1.35), gain: float = 0.25, off: float = 0.2, mix=(2, 5),
                      weight_range=None, extra: float = 0.3, rotation_deg: float = 10.0,
                      translation: float = 0.05) -> SyntheticActor:
    """A held-out actor as a new user brings one: varied expressions, blind mixes or a session, absolute noise.

    Parameters
    ----------
    model : GenericModel
        Generic rig, identity modes (every mode is used) and rigid mask.
    seed : int
        Seed of every random choice.
    setup : {"blind", "session"}
        ``blind``: each scan a random mix of ``mix`` (2 to 5) shapes at weights
        in ``weight_range`` (default [0.3, 1]), nothing known about them.
        ``session``: each scan 1 or 2 requested shapes at weights in
        ``weight_range`` (default [0.6, 1]), with probability ``extra`` a weak
        (0.05-0.25) shape the actor was not asked for; ``requested`` holds the
        requested shapes (the guesses a session gives: 1 for each).
    noise : float
        Gaussian noise standard deviation per coordinate, in the model's units
        (ICT: cm, so 0.01 is 0.1 mm).
    n_scans, n_holdout : int
        Training scans and held-back scans.
    identity_scale : float
        Standard deviation of the identity weights (ICT's sampler: 1).
    scale_range : (float, float)
        Range of each true shape's overall scale relative to the transferred one.
    gain, off : float
        Spatially varying gain on each transferred offset (``1 + gain a(x)``,
        ``|a| <= 1``) and offsets off its direction (``off |T_i| u(x)``): the
        actor-specific changes, smooth with a length scale of 15 % of the head.
    rotation_deg, translation : float
        Largest head rotation (degrees) and translation (fraction of the head size).

    Returns
    -------
    SyntheticActor
        ``requested`` is set for ``session`` (None for ``blind``).

    Notes
    -----
    Unlike :func:`make_synthetic_actor` the actor-specific change is not made
    orthogonal to the transferred shape: each true shape also has its own
    overall scale (0.76-1.35), which scans cannot tell from its weights.
    """
    if setup not in ("blind", "session"):
        raise InputError(f"unknown set-up {setup!r}; use blind or session")
    rng = np.random.default_rng(seed)
    g = model.rig
    k = g.n_shapes
    N, T, diag = _actor_identity(model, rng, identity_scale)
    true, _ = _varied_shapes(T, N, rng, diag, scale_range, gain, off)
    total = n_scans + n_holdout
    if setup == "blind":
        lo, hi = weight_range or (0.3, 1.0)
        W = np.zeros((total, k))
        for j in range(total):
            idx = rng.choice(k, int(rng.integers(mix[0], mix[1] + 1)), replace=False)
            W[j, idx] = rng.uniform(lo, hi, size=len(idx))
        requested = None
    else:
        W, req = _session_weights(k, total, n_scans, rng, weight_range or (0.6, 1.0), extra)
        requested = req[:n_scans].astype(float)
    poses = N + np.tensordot(W, true, axes=(1, 0))
    Rm = Rotation.from_rotvec(
        rng.normal(size=(total, 3)) / np.sqrt(3) * np.deg2rad(rotation_deg) * rng.uniform(0, 1, (total, 1))
    ).as_matrix()
    tm = rng.uniform(-1, 1, (total, 3)) * translation * diag
    scans = np.einsum("bij,bnj->bni", Rm, poses) + tm[:, None] + rng.normal(scale=noise, size=poses.shape)
    return SyntheticActor(g, model.rigid, N, true, scans[:n_scans], W[:n_scans], Rm[:n_scans], tm[:n_scans],
                          scans[n_scans:], W[n_scans:], requested=requested)


def decimate_model(model: GenericModel, n_faces: int = 4000) -> GenericModel:
    """The same generic model on a decimated mesh (libigl's shortest-edge collapse through gpytoolbox).

    Every kept vertex keeps its original position, offsets and identity modes
    (the decimation's vertex map), so the decimated shapes are samples of the
    full ones; the rigid mask keeps the vertices that were rigid. Needs the
    ``gpytoolbox`` package (the ``sketch`` extra).

    Parameters
    ----------
    model : GenericModel
    n_faces : int
        Triangles wanted.
    """
    import gpytoolbox  # deferred: optional dependency (the sketch extra), only for the demo's real face

    g = model.rig
    _, G, _, J = gpytoolbox.decimate(g.neutral, g.F, num_faces=int(n_faces))
    J = np.asarray(J, dtype=np.int64)
    rig = BlendshapeRig(g.neutral[J], g.deltas[:, J], g.names, np.asarray(G, dtype=np.int64),
                        source=f"{g.source} (decimated)")
    inv = np.full(g.n_vertices, -1)
    inv[J] = np.arange(len(J))
    rigid = inv[model.rigid]
    return GenericModel(rig, model.identity_deltas[:, J], np.sort(rigid[rigid >= 0]))


def ict_path():
    """The shared ICT-FaceKit file (``../shared/data/faces/ict/ict_skin_blendshapes.npz``) if present, else None.

    Looked for beside the current folder and beside the source tree (a
    checkout next to ``shared/``); a plain ``pip install`` has neither.
    """
    rel = Path("shared") / "data" / "faces" / "ict" / "ict_skin_blendshapes.npz"
    for base in (Path.cwd().parent, Path.cwd(), Path(__file__).resolve().parents[3].parent):
        if (base / rel).is_file():
            return base / rel
    return None


def write_demo_face(out, n_faces: int = 4000) -> tuple[Path, str]:
    """The face example of ``rigkit demo``: the ICT face, decimated, when the shared data is there; else the toy.

    With the ICT file (:func:`ict_path`) and ``gpytoolbox``: the ICT generic
    model decimated to ``n_faces`` triangles, a held-out actor
    (:func:`make_varied_actor`, a capture session of 24 scans, 0.1 mm noise)
    and its requested expressions as ``guesses.json``. Otherwise
    :func:`write_toy_face`. Files as in :func:`write_toy_face`.

    Returns
    -------
    (Path, str)
        ``out`` and which face was written (``"ict"`` or ``"toy"``).
    """
    npz = ict_path()
    try:
        import gpytoolbox  # noqa: F401 - deferred: only to know whether decimation is available
    except ImportError:
        npz = None
    if npz is None:
        return write_toy_face(out), "toy"
    model = load_ict(npz)
    small = decimate_model(model, n_faces)
    a = make_varied_actor(small, seed=5, setup="session", noise=0.01, n_scans=24, n_holdout=0)
    out = Path(out)
    (out / "generic").mkdir(parents=True, exist_ok=True)
    (out / "scans").mkdir(exist_ok=True)
    g = a.generic
    mesh = Mesh(g.neutral, g.F)
    write_mesh(out / "generic" / "neutral.obj", mesh)
    for name, dl in zip(g.names, g.deltas):
        write_mesh(out / "generic" / f"{name}.obj", mesh, g.neutral + dl)
    write_mesh(out / "actor.obj", mesh, a.neutral)
    guesses = {}
    for j, s in enumerate(a.scans):
        write_mesh(out / "scans" / f"scan{j:02d}.obj", mesh, s)
        guesses[f"scan{j:02d}"] = {g.names[i]: 1.0 for i in np.nonzero(a.requested[j] > 0)[0]}
    (out / "guesses.json").write_text(json.dumps(guesses, indent=1))
    (out / "rigid.json").write_text(json.dumps(a.rigid.tolist()))
    return out, "ict"
