"""The bottom of ``rigkit.sketch``: the canvas, the parameters, the views, a rigged part and its weights.

Every other sketch module imports from here; this module imports no other
sketch module.

Coordinates
-----------
Strokes are canvas pixels ``(x, y)`` with y pointing down. A view is a camera
orientation (orthographic); the default front view looks along world ``-z``
with canvas right = world ``+x`` and canvas up = world ``+y``. A canvas point
maps to the camera plane through the world origin as

``u = (x - width / 2) / S``, ``v = -(y - height / 2) / S``, ``S = max(width, height) / 2``,

and to the world as ``R @ (u, v, 0)`` with ``R`` the view's world-from-camera
rotation (identity for the front view). So the front view maps canvas
``(x, y)`` to world ``((x - w/2)/S, -(y - h/2)/S, 0)``: the canvas spans
``[-1, 1]`` along its longer side. Inflated parts are symmetric about that
plane (depth along the view direction).

Parameters in pixels (isodistance 10, remeshing length 10) are *reference
pixels* of a 800 x 600 canvas (diagonal 1000) and scale with the canvas
diagonal.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.params import Params, check_choice, check_number
from rigkit.core.rig import Rig
from rigkit.core.skeleton import Skeleton
from rigkit.core.transforms import quat_normalize, quat_to_matrix
from rigkit.skinning.heat import heat_weights

#: the diagonal (pixels) of the 800 x 600 reference canvas of the pixel parameters
REFERENCE_DIAGONAL = 1000.0

#: weights below this are set to zero (and rows renormalised) after a solve
PRUNE = 1e-4

REMESHERS = ("profile", "botsch")


@dataclass(frozen=True)
class SketchParams(Params):
    """Parameters of part creation and editing (RigMesh's defaults, reference pixels).

    Attributes
    ----------
    isodistance : float
        Arc length between resampled stroke points (10 px), > 0.
    laplacian_iterations, laplacian_rate : int, float
        Topological Laplacian smoothing of the chordal axis and of the lifted
        surface (10 iterations >= 0, rate 0.5 in [0, 1]).
    smoothing_factor : int
        Smoothing iterations of the inflated heights (away from the rim) and
        near a cut or merge seam (5, >= 0).
    remesh_iterations : int
        Botsch-Kobbelt isotropic remeshing iterations (3, >= 0), used when
        ``remesher == "botsch"``.
    remesh_length : float
        Target edge length (10 px), > 0.
    remesher : {"profile", "botsch"}
        ``"profile"`` (default): the interior samples are laid out at the
        remeshing length on the lifted surface (profile warp plus relaxation
        with exact re-projection), which gives near-isotropic triangles in a
        few milliseconds; ``"botsch"``: in addition run ``remesh_botsch``
        (slower: about 0.2 s for 5k faces).
    prune, spur, dp, contract : float
        Skeleton simplification thresholds (multiples of the local radius,
        see :mod:`rigkit.sketch.skeletonize`): ``prune`` and ``dp`` > 0,
        ``spur`` and ``contract`` >= 0.
    max_outline_points : int
        Most points of a resampled outline (2000, >= 12): a longer stroke is
        refused before any work (the outline's resolution is the isodistance,
        so this bounds the stroke's length to about 2000 isodistances).
    max_part_faces : int
        Most triangles of one part (100000, >= 100), estimated from the
        outline's area before inflating (about 7 triangles per square
        remeshing length): a larger part is refused before any work.
    max_parts : int
        Most parts of a model (64, >= 1).
    max_undo : int
        Most operations that can be undone (100, >= 1); older ones stay in the
        operation log (and the session file) but can no longer be undone.
    merge_snap_px : float
        A merged part joins the target where it was dropped (the closest
        point of the closest target bone, split there) unless a target joint
        is within this many pixels of that point (25, >= 0): then it joins
        that joint.

    Examples
    --------
    >>> SketchParams().replace(remesher="botsch").remesher
    'botsch'
    >>> SketchParams(laplacian_rate=1.5)
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: laplacian_rate: must be in [0, 1], got 1.5
    """

    isodistance: float = 10.0
    laplacian_iterations: int = 10
    laplacian_rate: float = 0.5
    smoothing_factor: int = 5
    remesh_iterations: int = 3
    remesh_length: float = 10.0
    remesher: str = "profile"
    prune: float = 1.1
    spur: float = 2.0
    dp: float = 0.5
    contract: float = 1.0
    max_outline_points: int = 2000
    max_part_faces: int = 100_000
    max_parts: int = 64
    max_undo: int = 100
    merge_snap_px: float = 25.0

    def validate(self) -> None:
        check_number("isodistance", self.isodistance, lo=0, lo_open=True)
        check_number("laplacian_iterations", self.laplacian_iterations, lo=0, integer=True)
        check_number("laplacian_rate", self.laplacian_rate, lo=0, hi=1)
        check_number("smoothing_factor", self.smoothing_factor, lo=0, integer=True)
        check_number("remesh_iterations", self.remesh_iterations, lo=0, integer=True)
        check_number("remesh_length", self.remesh_length, lo=0, lo_open=True)
        check_choice("remesher", self.remesher, REMESHERS)
        check_skeleton_thresholds(self.prune, self.spur, self.dp, self.contract)
        check_number("max_outline_points", self.max_outline_points, lo=12, integer=True)
        check_number("max_part_faces", self.max_part_faces, lo=100, integer=True)
        check_number("max_parts", self.max_parts, lo=1, integer=True)
        check_number("max_undo", self.max_undo, lo=1, integer=True)
        check_number("merge_snap_px", self.merge_snap_px, lo=0)


def check_skeleton_thresholds(prune, spur, dp, contract) -> None:
    """Raise :class:`~rigkit.core.params.ParamError` unless ``prune, dp > 0`` and ``spur, contract >= 0``."""
    check_number("prune", prune, lo=0, lo_open=True)
    check_number("spur", spur, lo=0)
    check_number("dp", dp, lo=0, lo_open=True)
    check_number("contract", contract, lo=0)


# ----------------------------------------------------------------------- views
def view_rotation(view, source="view") -> np.ndarray:
    """World-from-camera rotation (3, 3) of a view.

    ``view`` is ``None`` (front), ``{"quat": [x, y, z, w]}`` (camera
    orientation, as three.js' ``camera.quaternion``) or ``{"yaw": deg,
    "pitch": deg}`` (orbit about world ``y``, then about the camera's ``x``).
    """
    if view is None:
        return np.eye(3)
    if not isinstance(view, dict):
        raise InputError("view must be an object with 'quat' or 'yaw'/'pitch'", source)
    if "quat" in view:
        try:
            q = np.asarray(view["quat"], dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            q = np.zeros(0)
        if q.size != 4 or not np.isfinite(q).all():
            raise InputError("view quat must be 4 finite numbers [x, y, z, w]", source)
        big = float(np.abs(q).max())
        return quat_to_matrix(quat_normalize(q[None] / (big if big > 0 else 1.0), source))[0]
    try:
        yaw = np.deg2rad(float(view.get("yaw", 0.0)))
        pitch = np.deg2rad(float(view.get("pitch", 0.0)))
    except (TypeError, ValueError):
        raise InputError("view yaw/pitch must be numbers (degrees)", source) from None
    if not (np.isfinite(yaw) and np.isfinite(pitch)):
        raise InputError("view yaw/pitch must be finite", source)
    cy, sy, cp, sp_ = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rx = np.array([[1, 0, 0], [0, cp, -sp_], [0, sp_, cp]])
    return Ry @ Rx


@dataclass(frozen=True)
class Canvas:
    """Canvas size and the pixel <-> world mapping."""

    width: float = 800.0
    height: float = 600.0

    @property
    def S(self) -> float:
        return max(self.width, self.height) / 2.0

    @property
    def px_scale(self) -> float:
        """Canvas pixels per reference pixel."""
        return float(np.hypot(self.width, self.height)) / REFERENCE_DIAGONAL

    def to_camera(self, P) -> np.ndarray:
        """Canvas points (n, 2) -> camera-plane points (n, 2) in canvas pixels, y up, centred."""
        P = np.asarray(P, dtype=np.float64)
        return np.stack([P[:, 0] - self.width / 2.0, -(P[:, 1] - self.height / 2.0)], axis=1)

    def to_world(self, P, R=None) -> np.ndarray:
        """Canvas points (n, 2) -> world points (n, 3) on the view plane through the origin."""
        Q = self.to_camera(P) / self.S
        X = np.column_stack([Q, np.zeros(len(Q))])
        return X if R is None else X @ R.T


# ----------------------------------------------------------------------- parts
@dataclass(frozen=True, eq=False)
class Part(Rig):
    """One rigged piece of the model: a :class:`~rigkit.core.rig.Rig` with the stroke it was drawn from.

    Attributes
    ----------
    mesh : Mesh
        Closed manifold genus-0 surface (world coordinates).
    skeleton : Skeleton
        A tree of bones inside the mesh.
    W : (n, b) float array
        Weights, rows summing to one (read-only).
    outline : (k, 3) float array or None
        The stroke polygon in world coordinates (for the IoU), while the part
        is as it was drawn (dropped by cut and merge).
    view : (3, 3) float array
        The view it was drawn in.
    """

    outline: np.ndarray | None = None
    view: np.ndarray = field(default_factory=lambda: np.eye(3))


def prune(W, threshold=PRUNE):
    """Zero tiny weights and renormalise rows (rows that would vanish are kept)."""
    W = np.where(W < threshold, 0.0, W)
    W = np.clip(W, 0.0, None)
    s = W.sum(axis=1, keepdims=True)
    return W / np.where(s > 0, s, 1.0)


def part_weights(V, F, C, BE) -> np.ndarray:
    """Weights (n, b) of a part: bone heat (:func:`rigkit.skinning.heat.heat_weights`), tiny weights pruned."""
    res = heat_weights(Mesh(V, F, check_degenerate=False), Skeleton(C, BE))
    return prune(np.asarray(res.W))


def moved_part(part: Part, shift, R=None) -> Part:
    """A copy of ``part`` moved rigidly: ``x -> R x + shift`` (mesh, joints and outline; same weights).

    ``R`` (a rotation, default identity) also turns the part's view; the
    outline is kept only when ``R`` is the identity.
    """
    shift = np.asarray(shift, dtype=np.float64).reshape(3)
    if R is None:
        mesh = Mesh(part.mesh.V + shift, part.mesh.F, check_degenerate=False)
        skel = Skeleton(part.skeleton.C + shift, part.skeleton.BE)
        outline = None if part.outline is None else part.outline + shift
        return Part(mesh=mesh, skeleton=skel, W=part.W, outline=outline, view=part.view)
    R = np.asarray(R, dtype=np.float64).reshape(3, 3)
    mesh = Mesh(part.mesh.V @ R.T + shift, part.mesh.F, check_degenerate=False)
    skel = Skeleton(part.skeleton.C @ R.T + shift, part.skeleton.BE)
    return Part(mesh=mesh, skeleton=skel, W=part.W, outline=None, view=R @ part.view)


def mirrored_part(part: Part, normal) -> Part:
    """``part`` reflected in the plane through the origin with unit ``normal``; triangles stay outward.

    The winding of every triangle is reversed (a reflection turns it inside
    out), joints are reflected, bones and weights are unchanged. The outline
    is kept (reflected) when the plane contains the part's view direction (the
    silhouette is then the reflected outline), otherwise dropped.

    Examples
    --------
    >>> tet = Mesh([[0.1, 0, 0], [1, 0, 0], [0.1, 1, 0], [0.1, 0, 1]], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> p = Part(mesh=tet, skeleton=Skeleton([[0.2, 0.1, 0.1], [0.3, 0.1, 0.1]], [[0, 1]]), W=np.ones((4, 1)))
    >>> q = mirrored_part(p, [1.0, 0, 0])
    >>> float(q.mesh.V[1, 0]), float(q.skeleton.C[1, 0]), q.mesh.F[0].tolist()
    (-1.0, -0.3, [1, 2, 0])
    """
    n = np.asarray(normal, dtype=np.float64).reshape(3)
    n = n / np.linalg.norm(n)
    M = np.eye(3) - 2.0 * np.outer(n, n)
    mesh = Mesh(part.mesh.V @ M, part.mesh.F[:, ::-1], check_degenerate=False)
    skel = Skeleton(part.skeleton.C @ M, part.skeleton.BE)
    keep = part.outline is not None and abs(float(part.view[:, 2] @ n)) < 1e-9
    return Part(mesh=mesh, skeleton=skel, W=part.W, outline=part.outline @ M if keep else None, view=part.view)
