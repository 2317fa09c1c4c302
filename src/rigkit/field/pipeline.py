"""The rig-guided PolyVector field, end to end: normalise, confidence, solve, match.

``rig_field(mesh, skeleton, W, params)`` is the library entry point;
``compute_rig_field`` adds the skinning-weight computation and
``write_field_outputs`` writes what ``rigkit field`` writes.

Normalisation: mesh and rig are mapped together by ``x -> s (x - min V)`` with
``s = 1 / (largest bounding-box side of the mesh)``, so the mesh fits the unit
cube. The energies are reported in that scale. The field itself is
scale-invariant (every term scales with area) and is written in the original
coordinates (the frames of a uniformly scaled mesh are the same).

Boundary treatment: an open (edge-manifold, consistently oriented) mesh is
accepted; boundary edges carry no smoothness term (natural boundary
condition) and boundary vertices get no singularity index. The check that the
rig lies inside the mesh (winding number of bone midpoints > 0.5) is only
made on closed meshes.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.core.rig import check_weights
from rigkit.core.skeleton import Skeleton
from rigkit.field.confidence import bone_confidence
from rigkit.field.frames import FaceFrames, edge_topology, edge_vectors_in_frames, face_frames
from rigkit.field.matching import Singularities, principal_matching, singularities
from rigkit.field.polyvector import (
    FieldParams,
    SolveInfo,
    ccw_vectors,
    energies,
    polyvector_roots,
    solve_polyvector,
)

#: a bone counts as inside the mesh if the winding number at its midpoint exceeds this
INSIDE_WINDING = 0.5

N_DIRECTIONS = 4


@dataclass(eq=False)
class FieldResult:
    """A rig-guided PolyVector field and everything computed on the way.

    Attributes
    ----------
    X0, X2 : (m,) complex
        PolyVector coefficients per face (face frames).
    Z : (m, 4) complex
        The four vectors per face, counter-clockwise.
    raw : (m, 4, 3) float
        The same vectors in 3D, original mesh coordinates (Directional raw field).
    frames : FaceFrames
    matching, effort : (e,) int, (e,) float
        Principal matching and effort on interior edges (``topology.EF``).
    sings : Singularities
    energies : dict
        ``alignment``, ``smoothness``, ``orthogonality`` (unweighted, unit-cube scale)
        and ``total`` (weighted sum).
    confidence : (m, b) float
    face_weights : (m, b) float
    W : (n, b) float
        The vertex weights used.
    scale : float
        Normalisation factor ``s``.
    info : SolveInfo
    """

    mesh: Mesh
    skeleton: Skeleton
    params: FieldParams
    X0: np.ndarray
    X2: np.ndarray
    Z: np.ndarray
    raw: np.ndarray
    frames: FaceFrames
    topology: object
    matching: np.ndarray
    effort: np.ndarray
    sings: Singularities
    energies: dict
    confidence: np.ndarray
    face_weights: np.ndarray
    W: np.ndarray
    scale: float
    info: SolveInfo
    bones_inside: np.ndarray
    faces_undetermined: int
    time_field_s: float
    time_weights_s: float = 0.0
    weights_source: str = "given"
    timings: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        """The statistics ``rigkit field --json`` writes."""
        e = self.energies
        return {
            "vertices": self.mesh.n_vertices,
            "faces": self.mesh.n_faces,
            "joints": self.skeleton.n_joints,
            "bones": self.skeleton.n_bones,
            **self.params.to_dict(),
            "energy_alignment": e["alignment"],
            "energy_smoothness": e["smoothness"],
            "energy_orthogonality": e["orthogonality"],
            "energy_total": e["total"],
            "singularities": self.sings.count,
            "singularity_index_sum": self.sings.index_sum,
            "euler_characteristic": self.topology.euler_characteristic,
            "time_field_s": self.time_field_s,
            "time_weights_s": self.time_weights_s,
            "weights": self.weights_source,
            "alignment_active": self.info.alignment_active,
            "solve_mode": self.info.mode,
            "note": None if self.info.alignment_active else (
                "no alignment: lambda_align is 0 or every bone confidence is zero; the field is the "
                "smoothest cross field (smoothness and orthogonality only)"),
            "faces_with_confidence": int(np.count_nonzero(self.confidence.max(axis=1) > 0)) if self.confidence.size else 0,
            "faces_undetermined": self.faces_undetermined,
            "boundary_edges": int(self.topology.n_boundary_edges),
            "bones_inside": int(self.bones_inside.sum()),
            "unit_cube_scale": self.scale,
            "timings_s": self.timings,
        }


def winding_numbers(V: np.ndarray, F: np.ndarray, Q: np.ndarray, closed: bool = False) -> np.ndarray:
    """Winding number of a few points ``Q`` (k, 3) with respect to the triangle mesh ``(V, F)``.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    Q : (k, 3) float array
    closed : bool
        ``True`` promises a closed, consistently oriented mesh: the winding
        number is then an integer off the surface and is counted exactly along
        a ray (below). ``False``: the generalised winding number, exact
        Van Oosterom-Strackee solid angles summed over all faces.

    Returns
    -------
    (k,) float array

    Notes
    -----
    Ray count: the ray ``q + t (1, 0, 0)``, ``t > 0``, crosses the faces whose
    projection onto the ``yz`` plane contains ``(q_y, q_z)`` (a bounding-box
    filter, then the three 2D edge functions) at an ``x`` beyond ``q_x``; each
    crossing counts ``sign(n_x)``, the side the face's normal faces. For a
    closed oriented surface this sum equals the solid-angle winding number.
    A point whose ray grazes an edge or vertex (an edge function within
    rounding of zero) or that lies on the surface is evaluated with the exact
    solid angles instead, so the result never depends on a tie.
    """
    V = np.asarray(V, dtype=np.float64)
    Q = np.asarray(Q, dtype=np.float64).reshape(-1, 3)
    F = np.asarray(F)
    out = np.empty(len(Q))
    if not closed:
        for k, q in enumerate(Q):
            out[k] = _solid_angle_winding(V, F, q)
        return out
    X, Y, Z = (np.ascontiguousarray(V[:, j])[F] for j in range(3))  # (m, 3) coordinates of the corners
    ylo, yhi, zlo, zhi = Y.min(1), Y.max(1), Z.min(1), Z.max(1)
    ext = float(np.max(V.max(axis=0) - V.min(axis=0))) if len(V) else 1.0
    tol = 1e-10 * ext * ext
    for k, q in enumerate(Q):
        c = np.flatnonzero((ylo <= q[1]) & (yhi >= q[1]) & (zlo <= q[2]) & (zhi >= q[2]))
        y = Y[c] - q[1]
        z = Z[c] - q[2]
        # e_i: twice the signed area of (corner i+1, corner i+2, q) in the yz plane
        e = np.stack([y[:, (i + 1) % 3] * z[:, (i + 2) % 3] - z[:, (i + 1) % 3] * y[:, (i + 2) % 3]
                      for i in range(3)], axis=1)
        det = e.sum(axis=1)  # twice the signed projected area = n_x of the face (up to a factor)
        if (np.abs(e) <= tol).any():
            out[k] = _solid_angle_winding(V, F, q)
            continue
        hit = ((e > 0).all(axis=1) | (e < 0).all(axis=1))
        xs = np.einsum("ij,ij->i", e[hit], X[c[hit]]) / det[hit]
        dx = xs - q[0]
        if (np.abs(dx) <= 1e-10 * ext).any():  # on the surface
            out[k] = _solid_angle_winding(V, F, q)
            continue
        out[k] = float(np.sum(np.sign(det[hit])[dx > 0]))
    return out


def _solid_angle_winding(V: np.ndarray, F: np.ndarray, q: np.ndarray) -> float:
    """Generalised winding number of one point: signed solid angles of all faces over 4 pi."""
    A = V[F[:, 0]] - q
    B = V[F[:, 1]] - q
    C = V[F[:, 2]] - q
    la, lb, lc = (np.sqrt(np.einsum("ij,ij->i", X, X)) for X in (A, B, C))
    det = np.einsum("ij,ij->i", A, np.cross(B, C))
    den = (la * lb * lc + np.einsum("ij,ij->i", A, B) * lc + np.einsum("ij,ij->i", B, C) * la
           + np.einsum("ij,ij->i", C, A) * lb)
    return float(np.sum(np.arctan2(det, den)) / (2.0 * np.pi))


def normalise_to_unit_cube(V: np.ndarray) -> tuple[float, np.ndarray]:
    """``(s, offset)`` with ``s (V - offset)`` inside the unit cube, touching it."""
    lo = V.min(axis=0)
    ext = float(np.max(V.max(axis=0) - lo))
    if ext <= 0:
        raise InputError("mesh has zero extent")
    return 1.0 / ext, lo


def rig_field(mesh: Mesh, skeleton: Skeleton, W, params: FieldParams | None = None) -> FieldResult:
    """Rig-guided PolyVector field of ``mesh`` for ``skeleton`` with vertex weights ``W``.

    Parameters
    ----------
    mesh : Mesh
        Triangle mesh, edge-manifold and consistently oriented (closed, or
        open with the boundary treatment described in the module docstring).
    skeleton : Skeleton
    W : (n, b) float array
        Skinning weights, one column per bone.
    params : FieldParams, optional

    Returns
    -------
    FieldResult

    Raises
    ------
    InputError
        Non-manifold mesh, weights of the wrong shape, a closed mesh with no
        bone inside it, or weights for which no field is determined.
    """
    params = FieldParams() if params is None else params
    t0 = time.perf_counter()
    tm = {}
    W = check_weights(W, mesh.n_vertices, skeleton.n_bones, "weights")
    if skeleton.n_bones == 0:
        raise InputError("the rig has no bones", skeleton.source)
    topo = edge_topology(mesh)
    s, off = normalise_to_unit_cube(mesh.V)
    Vs = s * (mesh.V - off)
    Cs = s * (skeleton.C - off)
    sk = Skeleton(Cs, skeleton.BE, skeleton.names, skeleton.source)
    tm["topology"] = time.perf_counter() - t0

    t = time.perf_counter()
    if topo.is_closed:
        mid = 0.5 * (Cs[skeleton.BE[:, 0]] + Cs[skeleton.BE[:, 1]])
        inside = winding_numbers(Vs, mesh.F, mid, closed=True) > INSIDE_WINDING
        if not inside.any():
            raise InputError(
                f"no bone of the rig lies inside the mesh (winding number at every bone midpoint <= {INSIDE_WINDING}); "
                "are the mesh and the rig in the same coordinates?",
                skeleton.source,
            )
    else:
        inside = np.ones(skeleton.n_bones, bool)
    tm["inside_check"] = time.perf_counter() - t

    t = time.perf_counter()
    frames = face_frames(Vs, mesh.F)
    ef, eg = edge_vectors_in_frames(Vs, frames, topo, mesh.F)
    v, Wf, c = bone_confidence(frames, mesh.F, sk, np.clip(W, 0.0, 1.0))
    kappa = c * Wf * frames.area[:, None]
    tm["frames_confidence"] = time.perf_counter() - t

    t = time.perf_counter()
    X0, X2, info = solve_polyvector(params, area=frames.area, v=v, kappa=kappa, EF=topo.EF, ef=ef, eg=eg)
    tm["solve"] = time.perf_counter() - t

    t = time.perf_counter()
    u1, u2 = polyvector_roots(X0, X2)
    Z, theta = ccw_vectors(u1, u2, return_angles=True)
    matching, effort = principal_matching(Z, topo.EF, ef, eg, theta)
    interior = topo.used_vertex & ~topo.boundary_vertex
    sings = singularities(effort, topo.EV, topo.angle_defect, interior, N_DIRECTIONS)
    tm["matching"] = time.perf_counter() - t

    t = time.perf_counter()
    diam = (frames.area[topo.EF[:, 0]] + frames.area[topo.EF[:, 1]]) / 3.0
    E = energies(X0, X2, area=frames.area, v=v, kappa=kappa, EF=topo.EF, ef=ef, eg=eg, diam=diam)
    E["total"] = (params.lambda_align * E["alignment"] + params.lambda_smooth * E["smoothness"]
                  + params.lambda_orth * E["orthogonality"])
    if np.array_equal(Z[:, 2:], -Z[:, :2]):  # sorted u, v, -u, -v: the second pair is the first negated
        half = frames.to_3d(Z[:, :2])
        raw = np.concatenate([half, -half], axis=1)
    else:  # not antipodal pairs (cannot happen for sorted u, v, -u, -v; kept as the general path)
        raw = frames.to_3d(Z)
    # faces nothing but the regulariser constrains (only without smoothness): zero PolyVector
    undetermined = 0
    if info.mode == "linear" and params.lambda_smooth == 0:
        undetermined = int(np.count_nonzero(kappa.max(axis=1) <= 0)) if params.lambda_align > 0 else mesh.n_faces
    tm["energies_output"] = time.perf_counter() - t
    for name, arr in (("X0", X0), ("X2", X2), ("raw", raw)):
        if not np.isfinite(arr).all():  # pragma: no cover - guarded by the solver
            raise InputError(f"the field solve produced non-finite {name}")
    return FieldResult(
        mesh=mesh, skeleton=skeleton, params=params, X0=X0, X2=X2, Z=Z, raw=raw, frames=frames,
        topology=topo, matching=matching, effort=effort, sings=sings, energies=E, confidence=c,
        face_weights=Wf, W=W, scale=s, info=info, bones_inside=inside, faces_undetermined=undetermined,
        time_field_s=time.perf_counter() - t0, timings=tm,
    )


def compute_rig_field(mesh: Mesh, skeleton: Skeleton, *, W=None, skinning: str = "bbw",
                      params: FieldParams | None = None) -> FieldResult:
    """:func:`rig_field`, computing the weights first when ``W`` is None.

    ``skinning`` is ``"bbw"`` or ``"heat"`` (through
    ``rigkit.skinning.weights.compute_weights``). The weight time is reported
    separately (``time_weights_s``).
    """
    tw = 0.0
    source = "given"
    if W is None:
        if skinning not in ("bbw", "heat"):
            raise InputError(f"unknown skinning method {skinning!r}; choose bbw or heat", "--skinning")
        try:
            from rigkit.skinning.weights import compute_weights
        except ImportError:  # pragma: no cover - depends on the skinning module being installed
            raise InputError("skinning weights are not available in this build (rigkit.skinning.weights); "
                             "pass --weights W.dmat", "--skinning") from None
        t = time.perf_counter()
        W = compute_weights(mesh, skeleton, skinning)
        W = getattr(W, "W", W)
        tw = time.perf_counter() - t
        source = skinning
    res = rig_field(mesh, skeleton, W, params)
    res.time_weights_s = tw
    res.weights_source = source
    return res


def write_field_outputs(outdir, result: FieldResult, *, png: bool = False) -> list:
    """Write ``field.rawfield``, ``singularities.sings``, ``weights.dmat`` (and, with ``png``, figures).

    Everything is rendered in memory first, then each file is written
    atomically, so an error never leaves a partial set of outputs.

    Returns
    -------
    list of written paths
    """
    from pathlib import Path

    from rigkit.field.directional_io import rawfield_text, sings_text
    from rigkit.io.atomic import write_bytes_atomic, write_text_atomic
    from rigkit.io.dmat import write_dmat

    out = Path(outdir)
    texts = {
        out / "field.rawfield": rawfield_text(result.raw),
        out / "singularities.sings": sings_text(N_DIRECTIONS, result.sings.vertices, result.sings.indices),
    }
    pngs = {}
    if png:
        from rigkit.viz.field import field_figures

        pngs = {out / name: data for name, data in field_figures(result).items()}
    written = []
    for p, text in texts.items():
        write_text_atomic(p, text)
        written.append(p)
    write_dmat(out / "weights.dmat", result.W)
    written.append(out / "weights.dmat")
    for p, data in pngs.items():
        write_bytes_atomic(p, data)
        written.append(p)
    return written
