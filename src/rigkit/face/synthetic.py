"""Synthetic actors for tests and benchmarks: an identity, actor-specific blendshapes and scans.

No public set of real per-actor scans in a generic model's topology exists, so
the face pipeline is checked against actors synthesised from a generic model
(ICT-FaceKit by default): the actor's neutral is the generic neutral plus a
random combination of identity modes, its "true" blendshapes are the generic
ones transferred onto it plus smooth actor-specific changes, and its scans are
exact mixes of the true blendshapes, moved rigidly, plus noise.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from rigkit.core.errors import InputError
from rigkit.face.blendshapes import BlendshapeRig
from rigkit.face.transfer import GradientOperator, deformation_transfer


def quads_to_triangles(Q) -> tuple[np.ndarray, np.ndarray]:
    """Fan-triangulate quads (p, 4) as the OBJ reader does: triangles (2p, 3) and their quad."""
    Q = np.asarray(Q, dtype=np.int64)
    F = np.stack([Q[:, [0, 1, 2]], Q[:, [0, 2, 3]]], axis=1).reshape(-1, 3)
    return F, np.repeat(np.arange(len(Q)), 2)


@dataclass
class GenericModel:
    """A generic blendshape rig plus what a synthetic actor needs: identity modes and a rigid mask."""

    rig: BlendshapeRig
    identity_deltas: np.ndarray
    rigid: np.ndarray


def load_ict(path) -> GenericModel:
    """The ICT-FaceKit skin crop (``ict_skin_blendshapes.npz``) as a :class:`GenericModel`.

    The rigid mask is ICT's ``rigid_verts`` minus the few that an expression
    moves by more than 2 % of the largest offset (e.g. near the jaw).
    """
    p = Path(path)
    if not p.is_file():
        raise InputError("ICT blendshape file not found", p)
    d = np.load(p)
    V = d["neutral"].astype(np.float64)
    Q = d["faces"].astype(np.int64)
    F, owner = quads_to_triangles(Q)
    E = d["expression_deltas"].astype(np.float64)
    rig = BlendshapeRig(V, E, [str(s) for s in d["expression_names"]], F, [q for q in Q], owner, source=str(p))
    motion = np.linalg.norm(E, axis=2).max(axis=0)
    rv = d["rigid_verts"].astype(np.int64)
    rigid = rv[motion[rv] <= 0.02 * motion.max()]
    return GenericModel(rig, d["identity_deltas"].astype(np.float64), rigid)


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
    F, owner = quads_to_triangles(Q)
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


def _smooth_field(V, rng, n_centres, sigma, dim):
    c = V[rng.choice(len(V), n_centres, replace=False)]
    K = np.exp(-np.sum((V[:, None] - c[None]) ** 2, axis=2) / (2 * sigma**2))  # (n, L)
    f = K @ rng.normal(size=(n_centres, dim))
    return f / (np.abs(f).max() or 1.0)


def make_synthetic_actor(model: GenericModel, seed: int = 0, n_scans: int = 24, n_holdout: int = 6,
                         identity_scale: float = 1.0, change: float = 0.3, active: int = 8,
                         rotation_deg: float = 10.0, translation: float = 0.05, noise: float = 1e-4,
                         ) -> SyntheticActor:
    """Synthesise an actor from a generic model.

    Parameters
    ----------
    model : GenericModel
        Generic rig, identity modes and rigid mask (:func:`load_ict`, :func:`make_toy_generic`).
    seed : int
        Seed of every random choice.
    n_scans, n_holdout : int
        Scans for fitting, and extra scans held back for evaluation.
    identity_scale : float
        Standard deviation of the identity weights (ICT's sampler uses 1).
    change : float
        Size of the actor-specific changes relative to each transferred shape.
    active : int
        Blendshapes active in each scan (weights uniform in [0.2, 1]).
    rotation_deg, translation : float
        Largest head rotation (degrees) and translation (fraction of the bounding-box diagonal).
    noise : float
        Gaussian noise standard deviation, fraction of the bounding-box diagonal.

    Notes
    -----
    True shape ``i`` is ``T_i + C_i`` with ``T_i`` the generic shape
    transferred onto the actor and ``C_i = T_i a_i + |T_i| u_i`` (``a_i``,
    ``u_i`` smooth random scalar and vector fields), made orthogonal to ``T_i``
    and scaled to ``||C_i|| = change ||T_i||``, so the changes stay where the
    shape acts and are not a mere rescaling of it (which no scan can tell
    apart from a change of weight). Every shape is active in at least one fitting scan
    when ``n_scans * active >= k``.
    """
    rng = np.random.default_rng(seed)
    g = model.rig
    k, n = g.n_shapes, g.n_vertices
    nid = len(model.identity_deltas)
    N = g.neutral + np.tensordot(rng.normal(scale=identity_scale, size=nid), model.identity_deltas, axes=(0, 0))
    from rigkit.face.pipeline import default_anchors

    op = GradientOperator(N, g.F, fixed=default_anchors(g))
    T, _ = deformation_transfer(g.neutral, g.deltas, N, g.F, operator=op)
    diag = float(np.linalg.norm(N.max(0) - N.min(0)))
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
    W = np.zeros((total, k))
    cover = rng.permutation(k)
    for j in range(total):
        idx = rng.choice(k, min(active, k), replace=False)
        if j < n_scans:  # make sure every shape shows up in a fitting scan
            lo = (j * active) % k
            forced = cover[lo: lo + active] if j * active < k else []
            idx = np.unique(np.concatenate([forced, idx]).astype(int))[: max(active, len(forced))]
        W[j, idx] = rng.uniform(0.2, 1.0, size=len(idx))
    poses = N + np.tensordot(W, true, axes=(1, 0))
    Rm = Rotation.from_rotvec(
        rng.normal(size=(total, 3)) / np.sqrt(3) * np.deg2rad(rotation_deg) * rng.uniform(0, 1, (total, 1))
    ).as_matrix()
    tm = rng.uniform(-1, 1, (total, 3)) * translation * diag
    scans = np.einsum("bij,bnj->bni", Rm, poses) + tm[:, None] + rng.normal(scale=noise * diag, size=poses.shape)
    return SyntheticActor(g, model.rigid, N, true, scans[:n_scans], W[:n_scans], Rm[:n_scans], tm[:n_scans],
                          scans[n_scans:], W[n_scans:])
