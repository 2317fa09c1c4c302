"""Building parts: a rigged part from a closed stroke (the RigMesh pipeline), or from an imported rig.

:func:`build_part` runs the stages of the method (docs/sketch.md): the
stroke is checked, repaired and resampled (:mod:`~rigkit.sketch.contour`),
its chordal axis computed (:mod:`~rigkit.sketch.chordal_axis`), the outline
inflated around it (:mod:`~rigkit.sketch.inflate`), the axis simplified into a
skeleton (:mod:`~rigkit.sketch.skeletonize`) and the weights solved
(:func:`~rigkit.sketch.part.part_weights`). :func:`import_rig_part` checks an
existing rig instead.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.progress import Stages
from rigkit.core.rig import check_weights
from rigkit.core.skeleton import Skeleton
from rigkit.core.topology import is_closed_manifold
from rigkit.skinning.heat import heat_weights
from rigkit.sketch.chordal_axis import chordal_axis
from rigkit.sketch.contour import parse_stroke, prepare_outline, signed_area
from rigkit.sketch.inflate import InflateParams, inflate
from rigkit.sketch.part import Canvas, Part, SketchParams, part_weights, view_rotation
from rigkit.sketch.skeleton_edit import drop_idle_bones
from rigkit.sketch.skeletonize import SkeletonParams, skeleton_from_axis

#: the stages of :func:`build_part`, in order (the names passed to ``progress``)
BUILD_STAGES = ("outline", "chordal_axis", "inflate", "skeleton", "weights")

#: triangles of an inflated part per square remeshing length of its outline's area (measured: 6.9 to 7.2 on the
#: example strokes; both sides of the surface), for refusing a part over ``max_part_faces`` before building it
FACES_PER_AREA = 7.2


def build_part(stroke, canvas: Canvas, view=None, params: SketchParams = SketchParams(), source="stroke",
               progress=None) -> Part:
    """A rigged part from a closed stroke (canvas pixels).

    Parameters
    ----------
    stroke : (n, 2) array-like
        Closed stroke in canvas pixels, y down.
    canvas : Canvas
    view : dict or None
        View the stroke was drawn in (see :func:`~rigkit.sketch.part.view_rotation`).
    params : SketchParams
    source : str
        Name used in error messages.
    progress : callable(str), optional
        Called with each stage's name (:data:`BUILD_STAGES`) as it starts.

    Returns
    -------
    Part
    """
    st = Stages(progress)
    with st.stage("outline"):
        R = view_rotation(view, f"{source} view")
        P = parse_stroke(stroke, source)
        k = canvas.px_scale
        spacing = params.isodistance * k
        outline = prepare_outline(canvas.to_camera(P), spacing, source, max_points=params.max_outline_points)
        edge = spacing * params.remesh_length / params.isodistance
        faces = FACES_PER_AREA * abs(signed_area(outline.P)) / edge**2
        if faces > params.max_part_faces:
            raise InputError(
                f"stroke encloses too large an area: about {faces:.0f} triangles at the remeshing length of "
                f"{edge:g} px, more than the limit of {params.max_part_faces} (max_part_faces); draw it smaller",
                source,
            )
    with st.stage("chordal_axis"):
        axis = chordal_axis(outline.P, params.laplacian_iterations, params.laplacian_rate)
    with st.stage("inflate"):
        ip = InflateParams(
            laplacian_iterations=params.laplacian_iterations,
            laplacian_rate=params.laplacian_rate,
            height_smoothing=params.smoothing_factor,
            remesh_iterations=params.remesh_iterations if params.remesher == "botsch" else 0,
            remesh_length=params.remesh_length,
        )
        V, F = inflate(axis, spacing * params.remesh_length / params.isodistance, ip, scale=k)
    with st.stage("skeleton"):
        C2, BE = skeleton_from_axis(axis, SkeletonParams(params.prune, params.spur, params.dp, params.contract))
        S = canvas.S
        V = (V / S) @ R.T
        C = np.column_stack([C2 / S, np.zeros(len(C2))]) @ R.T
        if not is_closed_manifold(F):  # cannot happen by construction; never hand out a broken part
            raise RuntimeError("inflation produced a surface that is not closed and manifold")
        mesh = Mesh(V, F, source=source)
        skel = Skeleton(C, BE)
    with st.stage("weights"):
        W = part_weights(mesh.V, mesh.F, skel.C, skel.BE)
        if (np.bincount(np.argmax(W, axis=1), minlength=skel.n_bones) < 3).any():
            C2, BE2, W = drop_idle_bones(mesh.V, mesh.F, skel.C, skel.BE, W)
            skel = Skeleton(C2, BE2)
    raw = np.column_stack([outline.raw / S, np.zeros(len(outline.raw))]) @ R.T
    return Part(mesh=mesh, skeleton=skel, W=W, outline=raw, view=R)


def import_rig_part(mesh, skeleton, W=None, source="import_rig"):
    """Validate an imported rig; returns ``(Part, operation)`` (see :meth:`RiggedModel.add_rig`).

    The operation is the session-file object ``{"op": "import_rig", "V", "F",
    "C", "BE", "W"}`` with the arrays at full precision and ``W`` as given or
    computed (bone heat when ``W`` is None), before normalisation.
    """
    if not isinstance(mesh, Mesh):
        raise InputError(f"add_rig needs a rigkit Mesh, got {type(mesh).__name__}", source)
    if not isinstance(skeleton, Skeleton):
        raise InputError(f"add_rig needs a rigkit Skeleton, got {type(skeleton).__name__}", source)
    mesh.require_closed_manifold(f"{source} mesh")
    mesh = Mesh(mesh.V, mesh.F, source=mesh.source or source)  # triangles only, as replay rebuilds it
    if skeleton.n_bones == 0:
        raise InputError("the imported skeleton has no bones", source)
    tree = skeleton.tree
    if len(tree.cycle_bones):
        raise InputError(f"the imported skeleton has a cycle (bone {int(tree.cycle_bones[0])}); a part's skeleton must be a tree",
                         source)
    if len(tree.root_joints) != 1:
        raise InputError(f"the imported skeleton has {len(tree.root_joints)} separate pieces; a part's skeleton must be one tree",
                         source)
    if len(skeleton.point_handles):
        raise InputError(f"the imported skeleton has point handles (joints {skeleton.point_handles.tolist()[:5]} are on no bone)",
                         source)
    skeleton = Skeleton(skeleton.C, skeleton.BE, skeleton.names, source=skeleton.source)
    if W is None:
        W = heat_weights(mesh, skeleton).W
    Wraw = check_weights(W, mesh.n_vertices, skeleton.n_bones, f"{source} weights").copy()
    Wn = np.clip(Wraw, 0.0, None)
    s = Wn.sum(axis=1, keepdims=True)
    if (s <= 0).any():
        k = int(np.argmax(s[:, 0] <= 0))
        raise InputError(f"vertex {k} has no positive weight (rows must have a positive sum)", f"{source} weights")
    part = Part(mesh=mesh, skeleton=skeleton, W=Wn / s)
    op = {"op": "import_rig", "V": mesh.V.tolist(), "F": mesh.F.tolist(), "C": skeleton.C.tolist(),
          "BE": skeleton.BE.tolist(), "W": weights_json(Wraw)}
    return part, op


def weights_json(W: np.ndarray):
    """Weights for a session file: rows of numbers, or ``{"shape", "rows", "cols", "values"}`` when mostly zero.

    The sparse form keeps every non-zero entry exactly (it is what makes the
    session of a large imported rig about the size of its mesh instead of
    several times it: bone heat gives most vertices a few bones).

    Examples
    --------
    >>> weights_json(np.array([[1.0, 0.0], [0.25, 0.75]]))
    [[1.0, 0.0], [0.25, 0.75]]
    >>> weights_json(np.eye(4))
    {'shape': [4, 4], 'rows': [0, 1, 2, 3], 'cols': [0, 1, 2, 3], 'values': [1.0, 1.0, 1.0, 1.0]}
    """
    r, c = np.nonzero(W)
    if 3 * len(r) >= W.size:  # dense is smaller
        return W.tolist()
    return {"shape": list(W.shape), "rows": r.tolist(), "cols": c.tolist(), "values": W[r, c].tolist()}


def _sparse_weights(x) -> np.ndarray:
    """The dense weights of a sparse ``import_rig`` ``W`` object, or :class:`InputError`."""
    if set(x) != {"shape", "rows", "cols", "values"}:
        raise InputError('import_rig W must be rows of numbers or {"shape", "rows", "cols", "values"}')
    shape = x["shape"]
    if (not isinstance(shape, list) or len(shape) != 2 or not all(isinstance(k, int) and not isinstance(k, bool)
                                                                  and 0 < k <= 10**9 for k in shape)):
        raise InputError("import_rig W shape must be [vertices, bones]")
    if shape[0] * shape[1] > 10**9:
        raise InputError(f"import_rig W of shape {shape} is too large")
    try:
        r = np.asarray(x["rows"], dtype=np.int64).reshape(-1)
        c = np.asarray(x["cols"], dtype=np.int64).reshape(-1)
        v = np.asarray(x["values"], dtype=np.float64).reshape(-1)
    except (TypeError, ValueError, OverflowError):
        raise InputError("import_rig W rows, cols and values must be lists of numbers") from None
    if not len(r) == len(c) == len(v):
        raise InputError("import_rig W rows, cols and values must have the same length")
    if len(r) and (r.min() < 0 or r.max() >= shape[0] or c.min() < 0 or c.max() >= shape[1]):
        raise InputError("import_rig W has an entry outside its shape")
    if not np.isfinite(v).all():
        raise InputError("import_rig W has non-finite numbers")
    W = np.zeros(shape)
    W[r, c] = v
    return W


def _array(x, name, dtype, width=None):
    """A JSON list of number rows as a 2D array, or :class:`InputError`."""
    if not isinstance(x, list) or not x:
        raise InputError(f"import_rig {name} must be a non-empty list of rows")
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"import_rig {name} must be a list of equal-length rows of numbers") from None
    if a.ndim != 2 or (width is not None and a.shape[1] != width):
        want = f"(k, {width})" if width is not None else "(k, m)"
        raise InputError(f"import_rig {name} must have shape {want}, got {a.shape}")
    if not np.isfinite(a).all():
        raise InputError(f"import_rig {name} has non-finite numbers")
    if dtype is np.int64:
        if (a != np.round(a)).any():
            raise InputError(f"import_rig {name} must hold integers")
        a = a.astype(np.int64)
    return a


def import_rig_arrays(op: dict):
    """``(Mesh, Skeleton, W or None)`` from an ``import_rig`` operation object (the inverse of :func:`import_rig_part`)."""
    V = _array(op["V"], "V", np.float64, 3)
    F = _array(op["F"], "F", np.int64, 3)
    C = _array(op["C"], "C", np.float64, 3)
    BE = _array(op["BE"], "BE", np.int64, 2)
    w = op.get("W")
    W = None if w is None else _sparse_weights(w) if isinstance(w, dict) else _array(w, "W", np.float64)
    return Mesh(V, F, source="import_rig"), Skeleton(C, BE, source="import_rig"), W
