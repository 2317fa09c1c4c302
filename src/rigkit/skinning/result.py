"""What every weight method returns, and the checks and row scaling they share.

The bottom module of :mod:`rigkit.skinning`: :mod:`~rigkit.skinning.bbw` and
:mod:`~rigkit.skinning.heat` import it, and :func:`rigkit.skinning.compute_weights`
dispatches to them; nothing here imports another skinning module.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.geometry import point_segment_distances
from rigkit.core.mesh import Mesh
from rigkit.core.params import ParamError
from rigkit.core.skeleton import Skeleton
from rigkit.core.topology import connected_components, is_closed_manifold


@dataclass
class SkinningResult:
    """Skinning weights and what it took to compute them.

    Attributes
    ----------
    W : (n, b) float64 array
        One column per bone (``skeleton.BE`` order), rows sum to 1, values in
        [0, 1].
    method : str
        ``"bbw"`` or ``"heat"``.
    unreached_vertices : int
        Bone heat: vertices whose nearest bone is hidden from them (their
        weights diffuse in from their neighbours); bbw: 0.
    rigid_islands, island_vertices : int
        Connected parts of the mesh that no bone reaches (no bone inside for
        BBW, no vertex with a heat source for bone heat), and their vertices:
        each part is bound rigidly to its nearest bone (:func:`rigid_islands`).
    raw_partition_error : float or None
        Largest ``|sum_j W_ij - 1|`` of the method's own solution, before
        clipping and row scaling (:func:`normalize_rows`): what the solver
        gives, as opposed to :attr:`max_partition_error`, what is returned.
    warnings : list of str
        Non-fatal problems (e.g. joints outside the mesh).
    timings : dict of str to float
        Seconds per stage (``"total"`` included).
    info : dict
        Method-specific numbers (tet mesh size, iteration counts, ...).

    Examples
    --------
    >>> r = SkinningResult(W=np.array([[1.0, 0.0], [0.25, 0.75]]), method="heat", timings={"solve": 0.5, "total": 0.75})
    >>> r.max_partition_error
    0.0
    >>> d = r.to_dict()
    >>> d["time_s"], d["time_solve_s"], d["max_weight"]
    (0.75, 0.5, 1.0)
    """

    W: np.ndarray
    method: str
    unreached_vertices: int = 0
    rigid_islands: int = 0
    island_vertices: int = 0
    raw_partition_error: float | None = None
    warnings: list = field(default_factory=list)
    timings: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)

    @property
    def max_partition_error(self) -> float:
        """Largest ``|sum_j W_ij - 1|`` over vertices."""
        return float(np.abs(self.W.sum(axis=1) - 1.0).max()) if self.W.size else 0.0

    def to_dict(self) -> dict:
        """The numbers a user wants, as plain JSON-able values.

        Keys: ``method``, ``time_s``, ``min_weight``, ``max_weight``,
        ``max_partition_error``, ``unreached_vertices``, ``rigid_islands``,
        ``island_vertices``, ``raw_partition_error`` (when known),
        ``bones_dominating_nowhere`` (bones that are the strongest influence
        on no vertex), ``capsule_bones`` (BBW's capsule handles, when any:
        per bone its scale, tet vertices and the vertices it dominates),
        ``warnings``, and one ``time_<stage>_s`` per timing stage.
        """
        out = {
            "method": self.method,
            "time_s": float(self.timings.get("total", sum(self.timings.values()))),
            "min_weight": float(self.W.min()) if self.W.size else 0.0,
            "max_weight": float(self.W.max()) if self.W.size else 0.0,
            "max_partition_error": self.max_partition_error,
            "unreached_vertices": int(self.unreached_vertices),
            "rigid_islands": int(self.rigid_islands),
            "island_vertices": int(self.island_vertices),
            "bones_dominating_nowhere": (np.setdiff1d(np.arange(self.W.shape[1]), np.argmax(self.W, axis=1)).tolist()
                                         if self.W.size else []),
            "warnings": list(self.warnings),
        }
        if self.info.get("capsule_bones"):
            out["capsule_bones"] = {str(j): dict(c) for j, c in self.info["capsule_bones"].items()}
        if self.raw_partition_error is not None:
            out["raw_partition_error"] = float(self.raw_partition_error)
        for k, v in self.timings.items():
            if k != "total":
                out[f"time_{k}_s"] = float(v)
        return out


def normalize_rows(W: np.ndarray, fallback: np.ndarray) -> tuple[np.ndarray, int]:
    """Clip to [0, 1] and scale rows to sum 1; rows with no positive entry get ``fallback``.

    Parameters
    ----------
    W : (n, b) float array
    fallback : (n,) int array
        Bone index used (weight 1) where a row has no positive weight.

    Returns
    -------
    W : (n, b) float array
        Rows sum to 1 to rounding (|error| < 1e-12), values in [0, 1].
    n_fallback : int
        How many rows used the fallback.

    Examples
    --------
    >>> W, dead = normalize_rows(np.array([[2.0, 2.0], [-1.0, 0.0]]), np.array([0, 1]))
    >>> W.tolist(), dead
    ([[0.5, 0.5], [0.0, 1.0]], 1)
    """
    W = np.clip(np.asarray(W, dtype=np.float64), 0.0, 1.0)
    s = W.sum(axis=1)
    dead = ~(s > 1e-300)
    if dead.any():
        W[dead] = 0.0
        W[np.flatnonzero(dead), fallback[dead]] = 1.0
        s[dead] = 1.0
    W /= s[:, None]
    # One more pass removes the last rounding of the division.
    W /= W.sum(axis=1, keepdims=True)
    np.clip(W, 0.0, 1.0, out=W)
    return W, int(dead.sum())


def check_skeleton(skeleton: Skeleton, what: str) -> None:
    """Raise :class:`InputError` (naming the skeleton's file) unless ``skeleton`` has a bone.

    ``what`` names the method in the message. Whether the bones lie inside
    the mesh is each method's own test (:mod:`~rigkit.skinning.bbw` samples
    them, :mod:`~rigkit.skinning.heat` casts rays).

    Examples
    --------
    >>> check_skeleton(Skeleton([[0.0, 0, 0]], np.zeros((0, 2), int), source="rig.tgf"), "bone heat")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: rig.tgf: bone heat needs a skeleton with at least one bone
    """
    if skeleton.n_bones == 0:
        raise InputError(f"{what} needs a skeleton with at least one bone", skeleton.source)


def outward_faces(mesh: Mesh) -> tuple[np.ndarray, bool]:
    """The faces of ``mesh``, reversed if it is a closed manifold whose faces point inward.

    Returns
    -------
    F : (m, 3) int array
    flipped : bool
        True when the signed volume was negative and ``F`` is reversed.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> outward_faces(Mesh(V, F))[1], outward_faces(Mesh(V, F[:, ::-1]))[1]
    (False, True)
    """
    F = mesh.F
    if not is_closed_manifold(F):
        return F, False
    V = mesh.V
    vol = np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6.0
    if vol < 0:
        return np.ascontiguousarray(F[:, ::-1]), True
    return F, False


def rigid_islands(F, n: int, reached: np.ndarray, V: np.ndarray, A: np.ndarray, B: np.ndarray, usable: np.ndarray | None = None):
    """Connected parts of a mesh that no bone reaches, and the bone nearest to each.

    The one rule both weight methods use for a part the method cannot weight
    (a bone-less island such as an eye or a prop, a vertex on no face): it
    moves rigidly with the bone nearest to it (the smallest vertex-to-bone
    distance over the part).

    Parameters
    ----------
    F : (m, 3) int array
    n : int
        Number of vertices.
    reached : (n,) bool array
        Vertices the method reaches (a part with none is an island).
    V : (n, 3) float array
    A, B : (b, 3) bone end points
    usable : (b,) bool array, optional
        Bones that may be chosen (default all).

    Returns
    -------
    island : (n,) bool array
        Vertices in an island.
    bone : (n,) int array
        Each island vertex's bone (-1 elsewhere).
    count : int
        Number of islands.

    Examples
    --------
    Two triangles; only the first is reached. The second goes to bone 1, the nearer one:

    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 0, 0], [6, 0, 0], [5, 1, 0]])
    >>> A, B = np.array([[0.0, 0, 1], [5, 0, 1]]), np.array([[1.0, 0, 1], [6, 0, 1]])
    >>> island, bone, count = rigid_islands([[0, 1, 2], [3, 4, 5]], 6, np.arange(6) < 3, V, A, B)
    >>> island.tolist(), bone.tolist(), count
    ([False, False, False, True, True, True], [-1, -1, -1, 1, 1, 1], 1)
    """
    _, comp = connected_components(F, n)
    seen = np.zeros(comp.max() + 1 if n else 0, bool)
    seen[comp[reached]] = True
    island = ~seen[comp]
    bone = np.full(n, -1, np.int64)
    if not island.any():
        return island, bone, 0
    idx = np.flatnonzero(island)
    D, _ = point_segment_distances(V[idx], A, B)
    if usable is not None:
        D = np.where(usable[None, :], D, np.inf)
    ids, local = np.unique(comp[idx], return_inverse=True)
    best = np.full((len(ids), A.shape[0]), np.inf)
    np.minimum.at(best, local, D)
    bone[idx] = np.argmin(best, axis=1)[local]
    return island, bone, len(ids)


def limit_influences(W: np.ndarray, k: int) -> np.ndarray:
    """Keep the ``k`` largest weights of each row and scale the row to sum 1.

    What a game engine or glTF player keeps (four influences per vertex,
    eight with a second ``JOINTS_1`` set), applied once so that the weights
    written, posed and exported are one rig.

    Parameters
    ----------
    W : (n, b) float array
        Non-negative weights.
    k : int
        Influences per vertex, at least 1 (``k >= b`` keeps every weight).

    Returns
    -------
    (n, b) float array
        At most ``k`` non-zero entries per row (the largest; of equal ones
        the lower bone index), rows summing to 1.

    Raises
    ------
    ParamError
        ``k`` below 1.

    Examples
    --------
    >>> limit_influences(np.array([[0.5, 0.25, 0.25], [0.0, 0.0, 1.0]]), 2).tolist()
    [[0.6666666666666666, 0.3333333333333333, 0.0], [0.0, 0.0, 1.0]]
    """
    if int(k) != k or k < 1:
        raise ParamError("max_influences", f"max influences must be a whole number of at least 1, got {k}")
    W = np.clip(np.asarray(W, dtype=np.float64), 0.0, None)
    if k >= W.shape[1]:
        return W.copy()
    drop = np.argsort(-W, axis=1, kind="stable")[:, int(k) :]
    out = W.copy()
    np.put_along_axis(out, drop, 0.0, axis=1)
    s = out.sum(axis=1, keepdims=True)
    return out / np.where(s > 0, s, 1.0)
