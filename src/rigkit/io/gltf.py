"""glTF 2.0 binary (GLB) export and import of skinned meshes with morph targets.

:func:`write_glb` writes one triangle mesh (positions, vertex normals), and
optionally

* a **skin**: one glTF node per *bone* of the skeleton, placed at the bone's
  start joint (``skeleton.tree.BE[:, 0]``, bones oriented away from the root),
  nested by the spanning tree's parent bones ``skeleton.tree.P``, with identity
  rest rotations; the bone's end joint (its *tail*) in the node's
  ``extras.tail`` (``[x, y, z]`` in the node's local frame, so leaf bones keep
  their tips); inverse bind matrices (pure translations by ``-head``);
  ``JOINTS_0`` / ``WEIGHTS_0`` with the 4 strongest influences per vertex
  renormalised to sum 1 (``max_influences=K``: the K strongest, four per
  ``JOINTS_n`` / ``WEIGHTS_n`` set);
* **morph targets**: ``POSITION`` deltas per target, names in
  ``mesh.extras.targetNames``, default weights 0.

:func:`read_glb` loads such a file back into plain arrays (:class:`GlbData`).
Files written here pass the Khronos glTF validator with no errors and no
warnings.

The GLB container is assembled by this module (so byte alignment and padding
are under our control); the JSON document is built with :mod:`pygltflib`.
"""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass

import numpy as np
import pygltflib as g
from scipy.spatial import cKDTree

from rigkit.core.errors import InputError
from rigkit.core.geometry import point_segment_distances
from rigkit.core.mesh import Mesh
from rigkit.core.operators import vertex_normals
from rigkit.core.rig import Rig, check_weights
from rigkit.core.skeleton import Skeleton
from rigkit.core.topology import graph_components
from rigkit.core.transforms import hemisphere_continuous, quat_normalize, quat_to_matrix
from rigkit.io.atomic import write_output
from rigkit.io.text import read_bytes, source_name

#: glTF ``JOINTS_n`` are unsigned bytes or shorts, so bone indices stop here.
MAX_BONES = 65535
#: Influences per vertex written by default (one ``JOINTS_0`` / ``WEIGHTS_0`` set).
MAX_INFLUENCES = 4

_GLB_MAGIC = b"glTF"
_CHUNK_JSON = 0x4E4F534A
_CHUNK_BIN = 0x004E4942

_COMPONENT = {  # componentType -> numpy dtype
    g.BYTE: np.dtype("<i1"),
    g.UNSIGNED_BYTE: np.dtype("<u1"),
    g.SHORT: np.dtype("<i2"),
    g.UNSIGNED_SHORT: np.dtype("<u2"),
    g.UNSIGNED_INT: np.dtype("<u4"),
    g.FLOAT: np.dtype("<f4"),
}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


# --------------------------------------------------------------------- writing
class _Builder:
    """Accumulates the binary chunk: one 4-byte aligned buffer view per accessor."""

    def __init__(self, gltf: g.GLTF2):
        self.gltf = gltf
        self.parts: list[bytes] = []
        self.offset = 0

    def add(self, array: np.ndarray, type_: str, *, target=None, minmax=False, normalized=None) -> int:
        arr = np.ascontiguousarray(array)
        ctype = next(k for k, v in _COMPONENT.items() if v == arr.dtype.newbyteorder("<"))
        data = arr.astype(arr.dtype.newbyteorder("<"), copy=False).tobytes()
        view = g.BufferView(buffer=0, byteOffset=self.offset, byteLength=len(data), target=target)
        self.parts.append(data)
        pad = -len(data) % 4
        if pad:
            self.parts.append(b"\0" * pad)
        self.offset += len(data) + pad
        self.gltf.bufferViews.append(view)
        count = arr.shape[0]
        acc = g.Accessor(
            bufferView=len(self.gltf.bufferViews) - 1,
            byteOffset=0,
            componentType=ctype,
            count=int(count),
            type=type_,
            normalized=normalized,
        )
        if minmax:
            flat = arr.reshape(count, -1)
            # float(np.float32) is exact, so the JSON bounds equal the stored values.
            acc.min = [v.item() for v in flat.min(axis=0)]
            acc.max = [v.item() for v in flat.max(axis=0)]
        self.gltf.accessors.append(acc)
        return len(self.gltf.accessors) - 1

    def blob(self) -> bytes:
        return b"".join(self.parts)


def _pack_glb(json_bytes: bytes, blob: bytes) -> bytes:
    json_bytes = json_bytes + b" " * (-len(json_bytes) % 4)
    blob = blob + b"\0" * (-len(blob) % 4)
    length = 12 + 8 + len(json_bytes) + (8 + len(blob) if blob else 0)
    out = [_GLB_MAGIC, struct.pack("<II", 2, length), struct.pack("<II", len(json_bytes), _CHUNK_JSON), json_bytes]
    if blob:
        out += [struct.pack("<II", len(blob), _CHUNK_BIN), blob]
    return b"".join(out)


def _safe_normals(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Unit float32 vertex normals; +Z where undefined (isolated vertices)."""
    N = vertex_normals(V, F)
    norm = np.linalg.norm(N, axis=1)
    N[norm < 0.5] = (0.0, 0.0, 1.0)
    N = N.astype(np.float32)
    # renormalise in float32 so the validator's unit-length check holds
    N /= np.linalg.norm(N.astype(np.float64), axis=1, keepdims=True).astype(np.float32)
    return N


def _nearest_segment(X, A, B) -> np.ndarray:
    """Index of the segment ``A-B`` nearest to each point; of equally near ones (to 1e-9 relative) the first."""
    D = point_segment_distances(X, A, B)[0]
    return np.argmax(D <= D.min(axis=1, keepdims=True) * (1 + 1e-9), axis=1)


def skin_influences(mesh: Mesh, skeleton: Skeleton, W, k: int = MAX_INFLUENCES, source=None):
    """The ``k`` strongest bones per vertex with weights renormalised to sum 1.

    Parameters
    ----------
    mesh : Mesh
    skeleton : Skeleton
    W : (n, b) array
        Skinning weights; negative values count as 0.
    k : int
        Influences per vertex; columns beyond the number of bones are padded
        with joint 0 and weight 0.

    Returns
    -------
    joints : (n, k) int64
        Bone indices, 0 wherever the weight is 0.
    weights : (n, k) float32
        Non-negative, each row sums to 1 (to float32 rounding, corrected on
        the largest entry).
    fallback : (n,) bool
        Vertices whose weights were all zero: they are bound fully to the
        bone nearest to them (point-to-segment distance; of bones equally
        near to a relative ``1e-9``, e.g. two bones meeting at the joint
        nearest to the vertex, the first).

    Examples
    --------
    >>> from rigkit.core.mesh import Mesh
    >>> from rigkit.core.skeleton import Skeleton
    >>> tet = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> chain = Skeleton([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1], [1, 2]])
    >>> W = [[1, 0], [0.25, 0.75], [0, 0], [1, 1]]  # vertex 2 has no weight
    >>> joints, weights, fallback = skin_influences(tet, chain, W, k=2)
    >>> joints.tolist(), weights.tolist(), fallback.tolist()
    ([[0, 0], [1, 0], [0, 0], [0, 1]], [[1.0, 0.0], [0.75, 0.25], [1.0, 0.0], [0.5, 0.5]], [False, False, True, False])
    """
    W = check_weights(W, mesh.n_vertices, skeleton.n_bones, source)
    idx, w = Rig(mesh, skeleton, W).top_influences(k)
    fallback = np.clip(W, 0.0, None).sum(axis=1) <= 0
    if fallback.any():
        C, BE = skeleton.C, skeleton.BE
        X = mesh.V[fallback]
        step = max(1, 2**20 // skeleton.n_bones)  # bound the (points, bones) temporaries
        nearest = np.concatenate([_nearest_segment(X[i : i + step], C[BE[:, 0]], C[BE[:, 1]])
                                  for i in range(0, len(X), step)])
        idx[fallback] = 0
        idx[fallback, 0] = nearest
        w[fallback] = 0.0
        w[fallback, 0] = 1.0
    n, kk = idx.shape
    joints = np.zeros((n, k), np.int64)
    weights = np.zeros((n, k), np.float64)
    joints[:, :kk] = idx
    weights[:, :kk] = w
    joints[weights <= 0] = 0
    weights = weights.astype(np.float32)
    # make every float32 row sum to 1: put the rounding residual on the largest weight
    rest = weights[:, 1:].astype(np.float64).sum(axis=1)
    weights[:, 0] = (1.0 - rest).astype(np.float32)
    return joints, weights, fallback


def _check_skeleton_tree(tree, source) -> None:
    P = np.asarray(tree.P)
    seen = np.zeros(len(P), bool)
    for e in np.asarray(tree.order):
        if P[e] >= 0 and not seen[P[e]]:
            raise InputError(f"skeleton tree lists bone {e} before its parent {P[e]}", source)
        seen[e] = True
    if not seen.all():
        raise InputError("skeleton tree does not reach every bone", source)


def write_glb(target, mesh: Mesh, *, skeleton: Skeleton | None = None, W=None, morph_deltas=None,
              morph_names=None, name: str = "rigkit", max_influences: int = MAX_INFLUENCES,
              animation=None) -> None:
    """Write ``mesh`` as a binary glTF 2.0 file, optionally skinned and with morph targets.

    Parameters
    ----------
    target : str, path-like or binary file object
        Output ``.glb`` file, replaced atomically, or an open binary file
        object (e.g. :class:`io.BytesIO`), written in place.
    mesh : Mesh
        Triangles ``mesh.F`` and positions ``mesh.V`` (stored as float32), with
        area-weighted vertex normals.
    skeleton : Skeleton, optional
        With ``W``, adds a skin: one joint node per bone (named
        ``skeleton.names``), placed at the bone's start joint in
        ``skeleton.tree.BE``, parented by ``skeleton.tree.P`` under one scene
        root node named ``name``; rest rotations are identity.
    W : (n, b) array, optional
        Skinning weights, one column per bone. The ``max_influences``
        strongest influences per vertex are kept and renormalised to sum 1;
        vertices whose weights are all zero (or negative) are bound fully to
        their nearest bone.
    morph_deltas : (k, n, 3) array, optional
        Per-target vertex displacements, written as float32 ``POSITION``
        morph targets with exact accessor bounds (default weights 0). A
        single (n, 3) array is taken as one target.
    morph_names : sequence of str, optional
        One name per target (default ``target0``, ...), stored in the glTF
        mesh's ``extras.targetNames``.
    name : str
        Name of the glTF scene, mesh and skeleton root node.
    max_influences : int
        Influences per vertex (default 4, in ``JOINTS_0`` / ``WEIGHTS_0``);
        above 4 they continue in ``JOINTS_1`` / ``WEIGHTS_1`` and so on, four
        per set, the weights of all sets summing to 1.
    animation : (times, rotations), optional
        With a skin: key times ``(k,)`` in seconds (increasing, >= 0) and
        ``(k, b, 4)`` relative bone rotations ``(x, y, z, w)`` (the convention
        of :func:`rigkit.skinning.deform.forward_kinematics`: about the bone's
        start joint, composed down the tree). Written as one glTF animation
        with one ``LINEAR`` rotation channel per bone that is not the identity
        at every key. Since a bone node's rest rotation is the identity and
        its translation is relative to its parent's head, the node's local
        rotation is exactly the bone's relative rotation.

    Raises
    ------
    InputError
        Skeleton without weights (or the reverse), weights of the wrong shape
        or with NaNs, more than 65535 bones, morph deltas of the wrong shape
        or with NaNs, a wrong number of target names, an animation without a
        skin, of the wrong shape, with non-finite values or times that do not
        increase.

    Notes
    -----
    Node ``0`` is the mesh node (a scene root without transform, as the spec
    requires for skinned meshes). Node translations are relative to the
    parent bone's head, so a node's world position is its bone's head, and
    the inverse bind matrix of bone ``i`` is the translation by ``-head_i``.
    Each bone node's ``extras`` holds ``{"tail": [x, y, z]}``, the bone's end
    joint in the node's local frame (``tail - head``): glTF has no bone
    lengths, and without it a leaf bone's tip would be lost. Importers that
    do not know the key ignore it (``extras`` is application data).
    Cycle bones of the skeleton (``skeleton.tree.cycle_bones``) become nodes
    too, children of the tree bone reaching their start joint.

    Examples
    --------
    >>> import io
    >>> from rigkit.core.mesh import Mesh
    >>> from rigkit.core.skeleton import Skeleton
    >>> tet = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> buf = io.BytesIO()
    >>> write_glb(buf, tet, skeleton=Skeleton([[0, 0, 0], [0, 0, 1]], [[0, 1]]), W=[[1.0]] * 4)
    >>> data = buf.getvalue()
    >>> data[:4], len(data) % 4
    (b'glTF', 0)
    >>> g = read_glb(data)
    >>> g.bone_names, g.bone_tails.tolist(), g.W.ravel().tolist()
    (('bone0',), [[0.0, 0.0, 1.0]], [1.0, 1.0, 1.0, 1.0])

    A bone turning a quarter turn about ``x`` in one second:

    >>> buf = io.BytesIO()
    >>> turn = [[[0, 0, 0, 1.0]], [[0.7071068, 0, 0, 0.7071068]]]
    >>> write_glb(buf, tet, skeleton=Skeleton([[0, 0, 0], [0, 0, 1]], [[0, 1]]), W=[[1.0]] * 4,
    ...           animation=([0.0, 1.0], turn))
    >>> doc = _parse_container(buf.getvalue(), "anim.glb")[0]
    >>> [(c["target"]["path"], c["target"]["node"]) for c in doc["animations"][0]["channels"]]
    [('rotation', 2)]
    """
    source = str(source_name(target))
    if not isinstance(mesh, Mesh):
        raise InputError(f"write_glb needs a rigkit Mesh, got {type(mesh).__name__}", source)
    if (skeleton is None) != (W is None):
        raise InputError("a skin needs both a skeleton and weights W", source)
    n = mesh.n_vertices
    V32 = mesh.V.astype(np.float32)
    if not np.isfinite(V32).all():
        raise InputError("vertex coordinates overflow float32", source)

    gltf = g.GLTF2(asset=g.Asset(version="2.0", generator="rigkit"))
    b = _Builder(gltf)
    attrs = {  # the primitive's attributes (g.Attributes fields)
        "POSITION": b.add(V32, "VEC3", target=g.ARRAY_BUFFER, minmax=True),
        "NORMAL": b.add(_safe_normals(mesh.V, mesh.F), "VEC3", target=g.ARRAY_BUFFER),
    }

    nodes = [g.Node(name=f"{name}_mesh", mesh=0)]
    scene_nodes = [0]
    skin_index = None
    if skeleton is not None:
        if not isinstance(skeleton, Skeleton):
            raise InputError(f"skeleton must be a rigkit Skeleton, got {type(skeleton).__name__}", source)
        nb = skeleton.n_bones
        if nb == 0:
            raise InputError("skeleton has no bones to skin to", source)
        if nb > MAX_BONES:
            raise InputError(f"skeleton has {nb} bones; glTF joints allow at most {MAX_BONES}", source)
        if int(max_influences) != max_influences or max_influences < 1:
            raise InputError(f"max_influences must be a whole number of at least 1, got {max_influences}", source)
        k = int(max_influences)
        n_sets = -(-k // 4)
        jk, wk, _ = skin_influences(mesh, skeleton, W, k=k, source=f"{source} (weights)")
        # Padding up to whole sets of 4: joint 0, no weight.
        joints = np.zeros((n, 4 * n_sets), np.int64)
        weights = np.zeros((n, 4 * n_sets), np.float32)
        joints[:, :k], weights[:, :k] = jk, wk
        tree = skeleton.tree
        _check_skeleton_tree(tree, source)
        heads = skeleton.C[tree.BE[:, 0]]
        P = np.asarray(tree.P)
        rel = np.where((P >= 0)[:, None], heads - heads[np.maximum(P, 0)], heads)
        first = len(nodes) + 1  # node index of bone 0 (after the skeleton root)
        children: list[list[int]] = [[] for _ in range(nb)]
        for e in range(nb):
            if P[e] >= 0:
                children[P[e]].append(first + e)
        root = g.Node(name=name, children=[first + e for e in np.flatnonzero(P < 0).tolist()])
        nodes.append(root)
        scene_nodes.append(first - 1)
        tails = skeleton.C[tree.BE[:, 1]] - heads  # in the bone's local frame (identity rest rotations)
        for e in range(nb):
            nodes.append(g.Node(name=skeleton.names[e], translation=[float(x) for x in rel[e]],
                                children=children[e] or [], extras={"tail": [float(x) for x in tails[e]]}))
        ibm = np.tile(np.eye(4, dtype=np.float64), (nb, 1, 1))
        ibm[:, 3, :3] = -heads  # column-major storage: the translation is the 4th column
        ibm_acc = b.add(ibm.astype(np.float32).reshape(nb, 16), "MAT4")
        jdtype = np.uint8 if nb <= 256 else np.uint16
        for k in range(n_sets):
            attrs[f"JOINTS_{k}"] = b.add(np.ascontiguousarray(joints[:, 4 * k : 4 * k + 4].astype(jdtype)), "VEC4",
                                         target=g.ARRAY_BUFFER)
            attrs[f"WEIGHTS_{k}"] = b.add(np.ascontiguousarray(weights[:, 4 * k : 4 * k + 4]), "VEC4",
                                          target=g.ARRAY_BUFFER)
        gltf.skins.append(g.Skin(name=f"{name}_skin", inverseBindMatrices=ibm_acc, skeleton=first - 1,
                                 joints=list(range(first, first + nb))))
        skin_index = 0
        if animation is not None:
            _add_animation(gltf, b, animation, nb, first, name, source)
    elif animation is not None:
        raise InputError("an animation needs a skeleton and weights", source)
    nodes[0].skin = skin_index

    targets, target_names = [], None
    if morph_deltas is not None:
        D = np.asarray(morph_deltas, dtype=np.float64)
        if D.ndim == 2 and D.shape == (n, 3):
            D = D[None]
        if D.ndim != 3 or D.shape[1:] != (n, 3):
            raise InputError(f"morph deltas have shape {D.shape}, expected (targets, {n}, 3)", source)
        bad = ~np.isfinite(D).all(axis=(1, 2))
        if bad.any():
            raise InputError(f"morph target {int(np.argmax(bad))} has NaN or infinite deltas", source)
        k = D.shape[0]
        target_names = [f"target{i}" for i in range(k)] if morph_names is None else [str(s) for s in morph_names]
        if len(target_names) != k:
            raise InputError(f"{len(target_names)} morph target names for {k} targets", source)
        D32 = D.astype(np.float32)
        for t in range(k):
            targets.append(g.Attributes(POSITION=b.add(D32[t], "VEC3", target=g.ARRAY_BUFFER, minmax=True)))
    elif morph_names is not None:
        raise InputError("morph target names given without morph deltas", source)

    F = mesh.F
    itype = np.uint16 if n <= 65535 else np.uint32  # 65535 is primitive restart, so only below it
    indices = b.add(F.astype(itype).reshape(-1), "SCALAR", target=g.ELEMENT_ARRAY_BUFFER)

    prim = g.Primitive(attributes=g.Attributes(**attrs), indices=indices, mode=g.TRIANGLES, targets=targets)
    gmesh = g.Mesh(name=name, primitives=[prim])
    if targets:
        gmesh.weights = [0.0] * len(targets)
        gmesh.extras = {"targetNames": target_names}
    gltf.meshes.append(gmesh)
    gltf.nodes = nodes
    gltf.scenes.append(g.Scene(name=name, nodes=scene_nodes))
    gltf.scene = 0
    blob = b.blob()
    gltf.buffers.append(g.Buffer(byteLength=len(blob)))
    text = gltf.to_json(separators=(",", ":"), allow_nan=False)
    write_output(target, _pack_glb(text.encode("utf-8"), blob))


def _add_animation(gltf, b, animation, nb: int, first: int, name: str, source) -> None:
    """One glTF animation: a LINEAR rotation channel per bone node that is not the identity at every key."""
    try:
        times, rotations = animation
        T = np.asarray(times, dtype=np.float64).reshape(-1)
        Q = np.asarray(rotations, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError("animation must be (times, rotations)", source) from None
    if Q.shape != (len(T), nb, 4) or len(T) == 0:
        raise InputError(f"animation rotations have shape {Q.shape}, expected ({len(T)}, {nb}, 4)", source)
    if not (np.isfinite(T).all() and np.isfinite(Q).all()) or (T < 0).any() or (np.diff(T) <= 0).any():
        raise InputError("animation times must be finite, >= 0 and increasing, rotations finite", source)
    Q = quat_normalize(Q.reshape(-1, 4), source).reshape(Q.shape)
    Q = hemisphere_continuous(Q)  # the shorter arc between keys, whatever the player does with signs
    moving = np.flatnonzero(~np.all(np.isclose(np.abs(Q[:, :, 3]), 1.0, rtol=0, atol=1e-12), axis=0))
    if len(moving) == 0:
        return
    t_acc = b.add(T.astype(np.float32), "SCALAR", minmax=True)
    samplers, channels = [], []
    for e in moving.tolist():
        out = b.add(np.ascontiguousarray(Q[:, e].astype(np.float32)), "VEC4")
        channels.append(g.AnimationChannel(sampler=len(samplers), target=g.AnimationChannelTarget(node=first + e,
                                                                                                 path="rotation")))
        samplers.append(g.AnimationSampler(input=t_acc, output=out, interpolation="LINEAR"))
    gltf.animations.append(g.Animation(name=f"{name}_animation", samplers=samplers, channels=channels))


# --------------------------------------------------------------------- reading
@dataclass(frozen=True, eq=False)
class GlbData:
    """What :func:`read_glb` returns.

    Attributes
    ----------
    V : (n, 3) float64
        Rest positions.
    F : (m, 3) int64
        Triangles.
    bone_names : tuple of str
        Names of the skin's joint nodes, in skin order (empty without a skin).
    bone_heads : (b, 3) float64
        World rest positions of the joint nodes.
    bone_parents : (b,) int64
        Parent bone (index into the skin's joints) of each bone, -1 for roots.
    bone_tails : (b, 3) float64
        World rest positions of the bones' end joints: from the node's
        ``extras.tail`` (written by :func:`write_glb`) where present, else
        the head of the bone's first child joint, else an estimate
        (:func:`estimate_bone_tails`).
    bone_tails_estimated : (b,) bool
        Bones whose tail is the estimate (neither stored nor a child's head).
    W : (n, b) float64 or None
        Dense weights rebuilt from ``JOINTS_0/WEIGHTS_0`` (and ``_1``...).
    morph_deltas : (k, n, 3) float64 or None
        ``POSITION`` morph target displacements.
    morph_names : tuple of str
        Target names from ``mesh.extras.targetNames`` (``target<i>`` if absent).

    Examples
    --------
    >>> import numpy as np
    >>> g = GlbData(V=np.zeros((3, 3)), F=np.array([[0, 1, 2]]), bone_names=(), bone_heads=np.zeros((0, 3)),
    ...             bone_parents=np.zeros(0, np.int64), W=None, morph_deltas=None, morph_names=())
    >>> g.bone_tails.shape, g.bone_tails_estimated.shape
    ((0, 3), (0,))
    """

    V: np.ndarray
    F: np.ndarray
    bone_names: tuple
    bone_heads: np.ndarray
    bone_parents: np.ndarray
    W: np.ndarray | None
    morph_deltas: np.ndarray | None
    morph_names: tuple
    bone_tails: np.ndarray = None
    bone_tails_estimated: np.ndarray = None

    def __post_init__(self):
        if self.bone_tails is None:
            object.__setattr__(self, "bone_tails", np.zeros((len(self.bone_heads), 3)))
        if self.bone_tails_estimated is None:
            object.__setattr__(self, "bone_tails_estimated", np.zeros(len(self.bone_heads), bool))


def _parse_container(data: bytes, p) -> tuple[dict, bytes]:
    if len(data) < 12 or data[:4] != _GLB_MAGIC:
        raise InputError("not a binary glTF (GLB) file: no 'glTF' magic", p)
    version, length = struct.unpack_from("<II", data, 4)
    if version != 2:
        raise InputError(f"GLB version {version}; only glTF 2 is supported", p)
    if length > len(data):
        raise InputError(f"truncated GLB: header says {length} bytes, file has {len(data)}", p)
    pos, doc, blob = 12, None, b""
    while pos < length:
        if pos + 8 > length:
            raise InputError("truncated GLB: incomplete chunk header", p)
        clen, ctype = struct.unpack_from("<II", data, pos)
        pos += 8
        if pos + clen > length:
            raise InputError("truncated GLB: a chunk runs past the end of the file", p)
        chunk = data[pos : pos + clen]
        if doc is None:
            if ctype != _CHUNK_JSON:
                raise InputError("GLB's first chunk is not JSON", p)
            try:
                doc = json.loads(chunk.decode("utf-8"))
            except (UnicodeDecodeError, ValueError) as exc:
                raise InputError(f"GLB JSON chunk is not valid JSON ({exc})", p) from None
        elif ctype == _CHUNK_BIN and not blob:
            blob = chunk
        pos += clen
    if not isinstance(doc, dict):
        raise InputError("GLB has no JSON document", p)
    return doc, blob


class _Reader:
    def __init__(self, doc: dict, blob: bytes, p):
        self.doc, self.blob, self.p = doc, blob, p

    def _get(self, key, i):
        items = self.doc.get(key, [])
        if not isinstance(i, int) or not 0 <= i < len(items):
            raise InputError(f"glTF refers to {key}[{i}], which does not exist", self.p)
        return items[i]

    def _view(self, vi, offset, count, elem_bytes):
        view = self._get("bufferViews", vi)
        if view.get("buffer", 0) != 0 or self.doc["buffers"][view.get("buffer", 0)].get("uri") is not None:
            raise InputError("only GLB-embedded buffers are supported", self.p)
        start = view.get("byteOffset", 0) + offset
        stride = view.get("byteStride") or elem_bytes
        need = start + (count - 1) * stride + elem_bytes if count else start
        if need > len(self.blob) or need > view.get("byteOffset", 0) + view["byteLength"]:
            raise InputError(f"accessor data runs past bufferView {vi} (truncated file?)", self.p)
        return start, stride

    def accessor(self, ai) -> np.ndarray:
        acc = self._get("accessors", ai)
        try:
            dt = _COMPONENT[acc["componentType"]]
            width = _WIDTH[acc["type"]]
            count = int(acc["count"])
        except KeyError:
            raise InputError(f"accessor {ai} has an unknown component type or type", self.p) from None
        elem = dt.itemsize * width
        if "bufferView" in acc:
            start, stride = self._view(acc["bufferView"], acc.get("byteOffset", 0), count, elem)
            if stride == elem:
                out = np.frombuffer(self.blob, dtype=dt, count=count * width, offset=start).reshape(count, width)
            else:
                raw = np.frombuffer(self.blob, dtype=np.uint8, count=(count - 1) * stride + elem, offset=start)
                rows = np.lib.stride_tricks.as_strided(raw, shape=(count, elem), strides=(stride, 1))
                out = np.ascontiguousarray(rows).view(dt).reshape(count, width)
            out = out.copy()
        else:
            out = np.zeros((count, width), dt)
        sparse = acc.get("sparse")
        if sparse:
            sc = int(sparse["count"])
            ii, vv = sparse["indices"], sparse["values"]
            idt = _COMPONENT[ii["componentType"]]
            s0, _ = self._view(ii["bufferView"], ii.get("byteOffset", 0), sc, idt.itemsize)
            idx = np.frombuffer(self.blob, dtype=idt, count=sc, offset=s0).astype(np.int64)
            s1, _ = self._view(vv["bufferView"], vv.get("byteOffset", 0), sc, elem)
            vals = np.frombuffer(self.blob, dtype=dt, count=sc * width, offset=s1).reshape(sc, width)
            if len(idx) and (idx.min() < 0 or idx.max() >= count):
                raise InputError(f"sparse accessor {ai} has an index out of range", self.p)
            out[idx] = vals
        if acc.get("normalized") and dt.kind in "iu":
            info = np.iinfo(dt)
            out = np.maximum(out.astype(np.float64) / info.max, -1.0)
        return out


def _node_matrix(node: dict) -> np.ndarray:
    if "matrix" in node:
        return np.asarray(node["matrix"], dtype=np.float64).reshape(4, 4).T
    M = np.eye(4)
    R = quat_to_matrix(node.get("rotation", [0.0, 0.0, 0.0, 1.0]))
    M[:3, :3] = R * np.asarray(node.get("scale", [1.0, 1.0, 1.0]))[None, :]
    M[:3, 3] = node.get("translation", [0.0, 0.0, 0.0])
    return M


def read_glb(src) -> GlbData:
    """Read a GLB file: the first mesh, its skin (if any) and morph targets.

    Parameters
    ----------
    src : str, path-like, bytes or binary file object
        The ``.glb`` file, its content, or an open binary file.

    Returns
    -------
    GlbData

    Raises
    ------
    InputError
        The file is missing, empty, not GLB, truncated, refers to missing
        objects, has no triangle mesh, or its data is inconsistent.

    Notes
    -----
    All triangle primitives of the first mesh are concatenated (vertices are
    not merged between primitives). The skin is the one of the first node
    that instances that mesh with a skin.

    Examples
    --------
    >>> import io
    >>> from rigkit.core.mesh import Mesh
    >>> tet = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> buf = io.BytesIO()
    >>> write_glb(buf, tet, morph_deltas=[[0, 0, 0.5]] * 4, morph_names=["up"])
    >>> g = read_glb(io.BytesIO(buf.getvalue()))  # bytes or a path work the same
    >>> g.F.tolist() == tet.F.tolist(), g.morph_names, g.morph_deltas[0, 3].tolist(), g.W
    (True, ('up',), [0.0, 0.0, 0.5], None)
    >>> read_glb(b"solid cube")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: <bytes>: not a binary glTF (GLB) file: no 'glTF' magic
    """
    p = source_name(src)
    data = read_bytes(src)
    doc, blob = _parse_container(data, p)
    try:
        return _read_doc(doc, blob, p)
    except InputError:
        raise
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise InputError(f"malformed glTF document ({type(exc).__name__}: {exc})", p) from None


def _read_doc(doc: dict, blob: bytes, p) -> GlbData:
    r = _Reader(doc, blob, p)
    meshes = doc.get("meshes", [])
    if not meshes:
        raise InputError("glTF file has no mesh", p)
    gm = meshes[0]
    Vs, Fs, Ws, Ds = [], [], [], []
    offset = 0
    for prim in gm.get("primitives", []):
        if prim.get("mode", 4) != 4:
            raise InputError(f"primitive mode {prim.get('mode')} is not triangles", p)
        at = prim.get("attributes", {})
        if "POSITION" not in at:
            raise InputError("primitive has no POSITION attribute", p)
        V = r.accessor(at["POSITION"]).astype(np.float64)
        if "indices" in prim:
            F = r.accessor(prim["indices"]).astype(np.int64).reshape(-1)
        else:
            F = np.arange(len(V), dtype=np.int64)
        if F.size % 3:
            raise InputError(f"triangle index count {F.size} is not a multiple of 3", p)
        F = F.reshape(-1, 3)
        if F.size and (F.min() < 0 or F.max() >= len(V)):
            raise InputError("triangle index out of range of the vertices", p)
        sets = sorted(int(k.split("_")[1]) for k in at if k.startswith("JOINTS_"))
        Ws.append([(r.accessor(at[f"JOINTS_{s}"]).astype(np.int64), r.accessor(at[f"WEIGHTS_{s}"]).astype(np.float64))
                   for s in sets if f"WEIGHTS_{s}" in at])
        Ds.append([r.accessor(t["POSITION"]).astype(np.float64) if "POSITION" in t else np.zeros_like(V)
                   for t in prim.get("targets", [])])
        Vs.append(V)
        Fs.append(F + offset)
        offset += len(V)
    if not Vs:
        raise InputError("glTF mesh has no primitives", p)
    V, F = np.concatenate(Vs), np.concatenate(Fs)
    if not np.isfinite(V).all():
        raise InputError("glTF positions contain NaN or infinite values", p)

    # morph targets
    k = {len(d) for d in Ds}
    if len(k) != 1:
        raise InputError("primitives of the mesh have different numbers of morph targets", p)
    k = k.pop()
    deltas = np.stack([np.concatenate([d[t] for d in Ds]) for t in range(k)]) if k else None
    names = (gm.get("extras") or {}).get("targetNames") if isinstance(gm.get("extras"), dict) else None
    if k and (not isinstance(names, list) or len(names) != k):
        names = [f"target{i}" for i in range(k)]
    morph_names = tuple(str(s) for s in names) if k else ()

    # skin
    nodes = doc.get("nodes", [])
    skin = None
    for node in nodes:
        if node.get("mesh") == 0 and "skin" in node:
            skin = r._get("skins", node["skin"])
            break
    bone_names: tuple = ()
    heads = np.zeros((0, 3))
    parents = np.zeros(0, np.int64)
    W = None
    if skin is not None:
        joints = [int(j) for j in skin["joints"]]
        parent_node = np.full(len(nodes), -1)
        for i, node in enumerate(nodes):
            for c in node.get("children", []):
                if not 0 <= c < len(nodes):
                    raise InputError(f"node {i} has a child {c} that does not exist", p)
                if parent_node[c] >= 0:
                    raise InputError(f"node {c} has two parents", p)
                parent_node[c] = i
        world: dict[int, np.ndarray] = {}

        def world_of(i: int) -> np.ndarray:
            chain = []
            while i >= 0 and i not in world:
                if len(chain) > len(nodes):
                    raise InputError("node hierarchy has a cycle", p)
                chain.append(i)
                i = int(parent_node[i])
            M = world[i] if i >= 0 else np.eye(4)
            for j in reversed(chain):
                M = M @ _node_matrix(nodes[j])
                world[j] = M
            return M

        for j in joints:
            if not 0 <= j < len(nodes):
                raise InputError(f"skin joint node {j} does not exist", p)
        heads = np.array([world_of(j)[:3, 3] for j in joints]).reshape(-1, 3)
        bone_names = tuple(str(nodes[j].get("name", f"joint{i}")) for i, j in enumerate(joints))
        slot = {j: i for i, j in enumerate(joints)}
        parents = np.full(len(joints), -1, np.int64)
        for i, j in enumerate(joints):
            a = int(parent_node[j])
            while a >= 0 and a not in slot:
                a = int(parent_node[a])
            parents[i] = slot.get(a, -1)
        nb = len(joints)
        tails = np.zeros((nb, 3))
        known = np.zeros(nb, bool)
        for i, j in enumerate(joints):
            t = _stored_tail(nodes[j])
            if t is not None:
                tails[i] = (world_of(j) @ np.append(t, 1.0))[:3]
                known[i] = True
        first_child = np.full(nb, -1)
        for i in range(nb):
            if parents[i] >= 0 and first_child[parents[i]] < 0:
                first_child[parents[i]] = i
        use_child = ~known & (first_child >= 0)
        tails[use_child] = heads[first_child[use_child]]
        known |= use_child
        W = np.zeros((len(V), nb))
        start = 0
        for prim_sets, Vp in zip(Ws, Vs):
            rows = np.arange(start, start + len(Vp))
            for J, Wt in prim_sets:
                if J.shape != Wt.shape or len(J) != len(Vp):
                    raise InputError("JOINTS/WEIGHTS accessors do not match the vertices", p)
                if J.size and (J.min() < 0 or J.max() >= nb):
                    raise InputError(f"JOINTS index out of range of the skin's {nb} joints", p)
                np.add.at(W, (np.repeat(rows, J.shape[1]), J.ravel()), Wt.ravel())
            start += len(Vp)
    if skin is not None:
        estimated = ~known
        if estimated.any():
            tails[estimated] = estimate_bone_tails(heads, parents, V, W)[estimated]
    else:
        tails, estimated = np.zeros((0, 3)), np.zeros(0, bool)
    return GlbData(V=V, F=F, bone_names=bone_names, bone_heads=heads, bone_parents=parents, W=W,
                   morph_deltas=deltas, morph_names=morph_names, bone_tails=tails, bone_tails_estimated=estimated)


def _stored_tail(node: dict):
    """A node's ``extras.tail`` as a (3,) array, or None when absent or not three finite numbers."""
    extras = node.get("extras")
    t = extras.get("tail") if isinstance(extras, dict) else None
    if not isinstance(t, list) or len(t) != 3 or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in t):
        return None
    t = np.asarray(t, dtype=np.float64)
    return t if np.isfinite(t).all() else None


def estimate_bone_tails(heads, parents, V, W=None) -> np.ndarray:
    """Guess where bones end when a file does not say (glTF stores joint positions only).

    Parameters
    ----------
    heads : (b, 3) array
        Bone start positions.
    parents : (b,) int array
        Parent bone, -1 for roots.
    V : (n, 3) array
        Mesh vertices.
    W : (n, b) array, optional
        Skinning weights.

    Returns
    -------
    tails : (b, 3) float64
        A bone with children ends at its first child's head. A leaf bone ends
        at 90 % of the extent, from its head towards their centroid, of the
        vertices it dominates in ``W`` (at least 3 of them); otherwise along
        its parent's direction (towards the mesh centre for a lone root), at
        80 % of the mesh's reach in that direction.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0, 0, 0], [0, 1, 0], [0, 2, 0], [0, 3, 0]], float)
    >>> heads, parents = [[0, 0, 0], [0, 1, 0]], [-1, 0]  # a root bone and its leaf child
    >>> estimate_bone_tails(heads, parents, V).tolist()  # the root ends at the child; the leaf at 80 % of the reach
    [[0.0, 1.0, 0.0], [0.0, 2.6, 0.0]]
    """
    heads = np.asarray(heads, dtype=np.float64).reshape(-1, 3)
    parents = np.asarray(parents, dtype=np.int64).reshape(-1)
    V = np.asarray(V, dtype=np.float64)
    b = len(heads)
    diag = float(np.linalg.norm(V.max(0) - V.min(0))) if len(V) else 1.0
    dominant = None if W is None or b == 0 else np.argmax(np.asarray(W), axis=1)
    first_child = np.full(b, -1)
    for i in range(b):
        if parents[i] >= 0 and first_child[parents[i]] < 0:
            first_child[parents[i]] = i
    tails = np.empty((b, 3))
    for i in range(b):
        h = heads[i]
        if first_child[i] >= 0:
            tails[i] = heads[first_child[i]]
            continue
        if dominant is not None and (dominant == i).sum() >= 3:
            X = V[dominant == i] - h
            d = X.mean(axis=0)
            n = float(np.linalg.norm(d))
            if n > 1e-9 * diag:
                d = d / n
                tails[i] = h + 0.9 * max(float((X @ d).max()), n) * d
                continue
        p = parents[i]
        d = h - heads[p] if p >= 0 else V.mean(axis=0) - h
        n = float(np.linalg.norm(d))
        d = d / n if n > 0 else np.array([0.0, 1.0, 0.0])
        reach = float(((V - h) @ d).max()) if len(V) else 0.0
        tails[i] = h + 0.8 * max(reach, 1e-3 * diag) * d
    return tails


def skeleton_from_glb(heads, parents, mesh, source, W=None, tails=None) -> Skeleton:
    """The skeleton of a glTF skin: one bone per skin joint node, from its head to its tail.

    Parameters
    ----------
    heads, parents : (b, 3), (b,) arrays
        :attr:`GlbData.bone_heads` / :attr:`GlbData.bone_parents`.
    mesh : Mesh
        The skinned mesh (for tail estimates and the merge tolerance).
    source : str
        Name used in error messages.
    W : (n, b) array, optional
        The file's weights (for tail estimates).
    tails : (b, 3) array, optional
        The bones' end points (:attr:`GlbData.bone_tails`, exact for files
        written by :func:`write_glb`). Without them, a bone ends at its first
        child's head and a leaf bone's tip is estimated
        (:func:`estimate_bone_tails`).

    Returns
    -------
    Skeleton
        Bones in the skin's order (so the file's weights apply unchanged);
        heads and tails closer than ``1e-9`` of the mesh's diagonal are one
        joint, numbered in order of first appearance.

    Examples
    --------
    >>> from rigkit.core.mesh import Mesh
    >>> tet = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> heads, parents, tails = [[0, 0, 0], [0, 0, 0.5]], [-1, 0], [[0, 0, 0.5], [0, 0, 1]]
    >>> s = skeleton_from_glb(heads, parents, tet, "m.glb", tails=tails)
    >>> s.C.tolist(), s.BE.tolist()  # the shared joint is one joint
    ([[0.0, 0.0, 0.0], [0.0, 0.0, 0.5], [0.0, 0.0, 1.0]], [[0, 1], [1, 2]])
    """
    heads = np.asarray(heads, dtype=np.float64).reshape(-1, 3)
    b = len(heads)
    if tails is None:
        tails = estimate_bone_tails(heads, parents, mesh.V, W)
    tails = np.asarray(tails, dtype=np.float64).reshape(b, 3)
    tol = 1e-9 * max(mesh.bbox_diagonal, 1e-300)
    P = np.empty((2 * b, 3))
    P[0::2], P[1::2] = heads, tails
    # coincident points (within tol, transitively) are one joint
    pairs = cKDTree(P).query_pairs(tol, output_type="ndarray") if b else np.zeros((0, 2), int)
    label = graph_components(pairs, 2 * b)[1]
    _, first, inv = np.unique(label, return_index=True, return_inverse=True)
    order = np.argsort(first)  # joints numbered by first appearance
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    C = P[first[order]]
    BE = rank[inv].reshape(b, 2)
    return Skeleton(C, BE, source=source)
