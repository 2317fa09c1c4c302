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

import base64

import numpy as np
from scipy.sparse.csgraph import breadth_first_order, minimum_spanning_tree
from scipy.spatial.distance import cdist

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.progress import Stages
from rigkit.core.rig import check_weights
from rigkit.core.skeleton import Skeleton
from rigkit.core.topology import graph_components, is_closed_manifold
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


def join_forest(skeleton: Skeleton, W=None, source="import_rig"):
    """A forest skeleton made one tree: ``(Skeleton, W or None, report)``.

    Joints on no bone (point handles: they carry no weights) are dropped and
    the other joints renumbered in their order. Separate trees are then
    joined by *connecting bones*, each from a joint of one tree to the root
    joint of another (so every tree keeps its bones' directions), chosen as a
    minimum spanning tree over the trees and pointing away from the tree of
    the first joint.
    The skeleton's bones keep their order and names; connecting bones follow,
    with the default names (``bone<index>``, as a replayed session names
    them). Given weights get a zero column for each;
    without weights they take part in bone heat like any bone.

    Parameters
    ----------
    skeleton : Skeleton
    W : (n, b) array, optional
        Weights, one column per bone of ``skeleton``.
    source : str
        Name used in error messages.

    Returns
    -------
    skeleton : Skeleton
        One tree (unchanged when it already was one, with no point handle).
    W : (n, b + k) array or None
    report : dict
        ``{"pieces", "connecting_bones", "dropped_joints"}``: the number of
        trees found, of bones added and of joints dropped.

    Raises
    ------
    InputError
        No bone at all, or a cycle.

    Examples
    --------
    Two bones apart and a point handle (joint 4):

    >>> sk = Skeleton([[0.0, 0, 0], [0, 1, 0], [0, 3, 0], [0, 4, 0], [9, 9, 9]], [[0, 1], [2, 3]])
    >>> one, _, report = join_forest(sk)
    >>> one.BE.tolist(), one.names[-1], report
    ([[0, 1], [2, 3], [1, 2]], 'bone2', {'pieces': 2, 'connecting_bones': 1, 'dropped_joints': 1})
    """
    if skeleton.n_bones == 0:
        raise InputError("the imported skeleton has no bones", source)
    if len(skeleton.tree.cycle_bones):
        raise InputError(f"the imported skeleton has a cycle (bone {int(skeleton.tree.cycle_bones[0])}); "
                         "a part's skeleton must be a tree", source)
    keep = np.zeros(skeleton.n_joints, bool)
    keep[skeleton.BE.ravel()] = True
    new_index = np.cumsum(keep) - 1
    C, BE = skeleton.C[keep], new_index[skeleton.BE]
    k, label = graph_components(BE, len(C))
    report = {"pieces": k, "connecting_bones": k - 1, "dropped_joints": int((~keep).sum())}
    if k == 1 and keep.all():
        return skeleton, W, report
    links = np.zeros((0, 2), dtype=np.int64)
    if k > 1:
        tree_roots = Skeleton(C, BE).tree.root_joints  # one per tree
        roots = np.empty(k, dtype=np.int64)
        roots[label[tree_roots]] = tree_roots
        links = _spanning_links(C, label, k, roots)
        short = np.linalg.norm(C[links[:, 1]] - C[links[:, 0]], axis=1) <= 1e-12 * (float(np.linalg.norm(np.ptp(C, axis=0))) or 1.0)
        if short.any():
            a, b = np.flatnonzero(keep)[links[int(np.argmax(short))]]
            raise InputError(f"joints {a} and {b} of separate pieces of the skeleton are at the same place; "
                             "join the pieces with one joint", source)
    names = tuple(skeleton.names) + tuple(f"bone{i}" for i in range(len(BE), len(BE) + len(links)))
    joined = Skeleton(C, np.vstack([BE, links]), names, source=skeleton.source)
    if W is not None:
        W = np.asarray(W, dtype=np.float64)
        W = np.hstack([W, np.zeros((W.shape[0], len(links)))])
    return joined, W, report


def _spanning_links(C: np.ndarray, label: np.ndarray, k: int, roots: np.ndarray) -> np.ndarray:
    """Bones (k - 1, 2) joining the ``k`` trees of joints ``C`` (tree ``label``), outward from tree 0.

    Each link runs from a joint of one tree to the root joint (``roots[t]``)
    of the next, so every tree keeps its own bones' directions (libigl's
    armadillo: the upper body's root to the pelvis, a spine bone). Which trees
    are linked is a minimum spanning tree over the trees, the distance of two
    trees being the shorter of "root of one to the closest joint of the other".
    """
    R = cdist(C[roots], C)  # (k, n): each tree's root to every joint
    R[label[roots][:, None] == label[None, :]] = np.inf
    order = np.argsort(label, kind="stable")
    starts = np.searchsorted(label[order], np.arange(k))
    to_root = np.minimum.reduceat(R[:, order], starts, axis=1)  # [b, a]: root of b to the closest joint of a
    G = np.minimum(to_root, to_root.T)
    # every spanning tree has k - 1 edges, so a constant shift keeps the minimum one and keeps 0 apart from "no edge"
    G = G + 1.0 + G[np.isfinite(G)].max()
    np.fill_diagonal(G, 0.0)  # no edge
    _, pred = breadth_first_order(minimum_spanning_tree(G), 0, directed=False)
    child = np.flatnonzero(pred >= 0)
    parent = pred[child]
    out = np.empty((len(child), 2), dtype=np.int64)
    for i, (a, b) in enumerate(zip(parent.tolist(), child.tolist())):  # k - 1 pairs of trees, not joints
        ja = np.flatnonzero(label == a)
        out[i] = (ja[int(np.argmin(R[b, ja]))], roots[b])
    return out


def import_rig_part(mesh, skeleton, W=None, source="import_rig"):
    """Validate an imported rig; returns ``(Part, operation, report)`` (see :meth:`RiggedModel.add_rig`).

    A forest skeleton is made one tree by :func:`join_forest` (``report`` is
    its report). The operation is the session-file object ``{"op":
    "import_rig", "V", "F", "C", "BE", "W"}`` of the joined rig, with the
    arrays at full precision and ``W`` as given (with the connecting bones'
    zero columns) or computed (bone heat when ``W`` is None), before
    normalisation: replaying it gives the same part.
    """
    if not isinstance(mesh, Mesh):
        raise InputError(f"add_rig needs a rigkit Mesh, got {type(mesh).__name__}", source)
    if not isinstance(skeleton, Skeleton):
        raise InputError(f"add_rig needs a rigkit Skeleton, got {type(skeleton).__name__}", source)
    mesh.require_closed_manifold(f"{source} mesh")
    mesh = Mesh(mesh.V, mesh.F, source=mesh.source or source)  # triangles only, as replay rebuilds it
    if W is not None:
        check_weights(W, mesh.n_vertices, skeleton.n_bones, f"{source} weights")
    skeleton, W, report = join_forest(skeleton, W, source)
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
    op = {"op": "import_rig", "V": encode_array(mesh.V, "<f8"), "F": encode_array(mesh.F, "<i4"),
          "C": encode_array(skeleton.C, "<f8"), "BE": encode_array(skeleton.BE, "<i4"), "W": weights_json(Wraw)}
    return part, op, report


#: the dtypes of an encoded array (:func:`encode_array`): little-endian float64 and int32
ARRAY_DTYPES = ("<f8", "<i4")

#: most elements of one encoded or listed array of a session file
MAX_ARRAY_ELEMENTS = 10**9


def encode_array(a, dtype: str) -> dict:
    """An array as ``{"dtype", "shape", "b64"}``: its bytes (``"<f8"`` or ``"<i4"``), base64 (exact, 4/3 the raw size).

    Examples
    --------
    >>> d = encode_array(np.array([[0.1, 2.0]]), "<f8")
    >>> d["dtype"], d["shape"], decode_array(d, "V").tolist()
    ('<f8', [1, 2], [[0.1, 2.0]])
    """
    arr = np.asarray(a)
    if dtype == "<i4" and arr.size and (arr.min() < -(2**31) or arr.max() >= 2**31):
        raise InputError("an index does not fit 32 bits", "import_rig")
    return {"dtype": dtype, "shape": list(arr.shape),
            "b64": base64.b64encode(np.ascontiguousarray(arr, dtype=dtype).tobytes()).decode("ascii")}


def decode_array(d: dict, name: str) -> np.ndarray:
    """The array of :func:`encode_array`'s object (float64 or int64), or :class:`InputError` naming ``name``."""
    if set(d) != {"dtype", "shape", "b64"}:
        raise InputError(f'import_rig {name} must be rows of numbers or {{"dtype", "shape", "b64"}}')
    dtype, shape, text = d["dtype"], d["shape"], d["b64"]
    if dtype not in ARRAY_DTYPES:
        raise InputError(f"import_rig {name} dtype must be one of {', '.join(ARRAY_DTYPES)}, got {dtype!r}")
    if (not isinstance(shape, list) or not 1 <= len(shape) <= 2
            or not all(isinstance(k, int) and not isinstance(k, bool) and 0 <= k <= MAX_ARRAY_ELEMENTS for k in shape)
            or int(np.prod(shape)) > MAX_ARRAY_ELEMENTS):
        raise InputError(f"import_rig {name} shape must be a list of one or two sizes")
    if not isinstance(text, str):
        raise InputError(f"import_rig {name} b64 must be a base64 string")
    try:
        raw = base64.b64decode(text, validate=True)
    except (ValueError, TypeError):
        raise InputError(f"import_rig {name} b64 is not valid base64") from None
    dt = np.dtype(dtype)
    if len(raw) != int(np.prod(shape)) * dt.itemsize:
        raise InputError(f"import_rig {name} holds {len(raw)} bytes, not the {int(np.prod(shape)) * dt.itemsize} "
                         f"of shape {shape} and dtype {dtype}")
    a = np.frombuffer(raw, dtype=dt).reshape(shape)
    return a.astype(np.float64 if dt.kind == "f" else np.int64)


def weights_json(W: np.ndarray):
    """Weights for a session file: an :func:`encode_array` object, or ``{"shape", "rows", "cols", "values"}``.

    The sparse form (when fewer than half the entries are non-zero, so that
    it is smaller: 16 bytes per entry against 8 per element) keeps every
    non-zero entry exactly, its index and value arrays encoded too: bone heat
    gives most vertices a few bones, so the session of a large imported rig
    is about the size of its mesh.

    Examples
    --------
    >>> weights_json(np.array([[1.0, 0.0], [0.25, 0.75]]))["shape"]
    [2, 2]
    >>> w = weights_json(np.eye(4))
    >>> w["shape"], _sparse_weights(w).tolist() == np.eye(4).tolist()
    ([4, 4], True)
    """
    r, c = np.nonzero(W)
    if 2 * len(r) >= W.size:  # dense is smaller
        return encode_array(W, "<f8")
    return {"shape": list(W.shape), "rows": encode_array(r, "<i4"), "cols": encode_array(c, "<i4"),
            "values": encode_array(W[r, c], "<f8")}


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
        r, c, v = (decode_array(x[k], f"W {k}").reshape(-1) if isinstance(x[k], dict)
                   else np.asarray(x[k], dtype=dt).reshape(-1)
                   for k, dt in (("rows", np.int64), ("cols", np.int64), ("values", np.float64)))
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
    """A JSON list of number rows (or an :func:`encode_array` object) as a 2D array, or :class:`InputError`."""
    if isinstance(x, dict):
        a = decode_array(x, name)
        if a.ndim != 2 or a.size == 0 or (width is not None and a.shape[1] != width):
            raise InputError(f"import_rig {name} must have shape (k, {width or 'm'}), got {a.shape}")
        if dtype is np.int64 and a.dtype != np.int64:
            raise InputError(f"import_rig {name} must hold integers (dtype <i4)")
        if dtype is np.float64:
            a = a.astype(np.float64)
        if not np.isfinite(a).all():
            raise InputError(f"import_rig {name} has non-finite numbers")
        return a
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
    sparse = isinstance(w, dict) and "b64" not in w
    W = None if w is None else _sparse_weights(w) if sparse else _array(w, "W", np.float64)
    return Mesh(V, F, source="import_rig"), Skeleton(C, BE, source="import_rig"), W
