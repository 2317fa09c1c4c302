"""The rig-guided PolyVector field, end to end: normalise, confidence, solve, match.

``rig_field(mesh, skeleton, W, params)`` is the library entry point;
``compute_rig_field`` adds the skinning-weight computation and
``write_field_outputs`` writes what ``rigkit field`` writes (the figures,
which :mod:`rigkit.viz.field` draws, are passed in by the caller: viz sits
above field).

Normalisation: mesh and rig are mapped together by ``x -> s (x - min V)`` with
``s = 1 / (largest bounding-box side of the mesh)``, so the mesh fits the unit
cube. The energies are reported in that scale. The field itself is
scale-invariant (every term scales with area) and is written in the original
coordinates (the frames of a uniformly scaled mesh are the same).

Boundary treatment: an open (edge-manifold, consistently oriented) mesh is
accepted; boundary edges carry no smoothness term (natural boundary
condition) and boundary vertices get no singularity index. The check that the
rig lies inside the mesh (winding number of bone midpoints > 0.5,
:func:`rigkit.core.geometry.winding_number`) is only made on closed meshes.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.geometry import winding_number
from rigkit.core.mesh import Mesh
from rigkit.core.params import check_choice
from rigkit.core.progress import ProgressFn, Stages
from rigkit.core.rig import check_weights
from rigkit.core.skeleton import Skeleton
from rigkit.field.confidence import bone_confidence
from rigkit.field.frames import EdgeTopology, FaceFrames, edge_topology, edge_vectors_in_frames, face_frames
from rigkit.field.matching import Singularities, principal_matching, singularities
from rigkit.field.polyvector import (
    FieldParams,
    SolveInfo,
    ccw_vectors,
    energies,
    polyvector_roots,
    solve_polyvector,
)
from rigkit.io.atomic import write_bytes_atomic
from rigkit.io.directional import write_rawfield, write_singularities
from rigkit.io.dmat import write_dmat
from rigkit.skinning import compute_weights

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
    topology : EdgeTopology
        Interior edges, boundary, angle defects, Euler characteristic.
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
    bones_inside : (b,) bool
        Bones whose midpoint has winding number > 0.5 (all, on an open mesh).
    faces_undetermined : int
        Faces only the regulariser constrains (zero PolyVector).
    time_field_s, time_weights_s : float
        Seconds for :func:`rig_field` and for the weights (0 when given).
    weights_source : str
        ``"given"``, ``"bbw"`` or ``"heat"``.
    timings : dict
        Seconds per stage of :func:`rig_field`.
    """

    mesh: Mesh
    skeleton: Skeleton
    params: FieldParams
    X0: np.ndarray
    X2: np.ndarray
    Z: np.ndarray
    raw: np.ndarray
    frames: FaceFrames
    topology: EdgeTopology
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
        """The statistics ``rigkit field --json`` writes (a JSON-ready flat dict)."""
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


def normalise_to_unit_cube(V: np.ndarray) -> tuple[float, np.ndarray]:
    """Scale and offset that map ``V`` into the unit cube.

    Parameters
    ----------
    V : (n, 3) float array

    Returns
    -------
    s : float
        ``1 / (largest bounding-box side)``.
    offset : (3,) float array
        The bounding box's lower corner; ``s (V - offset)`` lies in the unit
        cube and touches it.

    Raises
    ------
    InputError
        A mesh of zero extent.
    """
    lo = V.min(axis=0)
    ext = float(np.max(V.max(axis=0) - lo))
    if ext <= 0:
        raise InputError("mesh has zero extent")
    return 1.0 / ext, lo


def rig_field(mesh: Mesh, skeleton: Skeleton, W, params: FieldParams | None = None,
              progress: ProgressFn = None) -> FieldResult:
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
    progress : callable(str), optional
        Called with the name of each stage as it starts
        (:mod:`rigkit.core.progress`).

    Returns
    -------
    FieldResult
        Its ``timings`` hold the seconds of the stages ``topology``,
        ``inside_check``, ``frames_confidence``, ``solve``, ``matching`` and
        ``energies_output``.

    Raises
    ------
    InputError
        Non-manifold mesh, weights of the wrong shape, a closed mesh with no
        bone inside it, or weights for which no field is determined.
    """
    params = FieldParams() if params is None else params
    t0 = time.perf_counter()
    st = Stages(progress)
    with st.stage("topology"):
        W = check_weights(W, mesh.n_vertices, skeleton.n_bones, "weights")
        if skeleton.n_bones == 0:
            raise InputError("the rig has no bones", skeleton.source)
        topo = edge_topology(mesh)
        s, off = normalise_to_unit_cube(mesh.V)
        Vs = s * (mesh.V - off)
        Cs = s * (skeleton.C - off)
        sk = Skeleton(Cs, skeleton.BE, skeleton.names, skeleton.source)

    with st.stage("inside_check"):
        if topo.is_closed:
            mid = 0.5 * (Cs[skeleton.BE[:, 0]] + Cs[skeleton.BE[:, 1]])
            inside = winding_number(Vs, mesh.F, mid) > INSIDE_WINDING
            if not inside.any():
                raise InputError(
                    f"no bone of the rig lies inside the mesh (winding number at every bone midpoint <= "
                    f"{INSIDE_WINDING}); are the mesh and the rig in the same coordinates?",
                    skeleton.source,
                )
        else:
            inside = np.ones(skeleton.n_bones, bool)

    with st.stage("frames_confidence"):
        frames = face_frames(Vs, mesh.F)
        ef, eg = edge_vectors_in_frames(Vs, frames, topo, mesh.F)
        v, Wf, c = bone_confidence(frames, mesh.F, sk, np.clip(W, 0.0, 1.0))
        kappa = c * Wf * frames.area[:, None]

    with st.stage("solve"):
        X0, X2, info = solve_polyvector(params, area=frames.area, v=v, kappa=kappa, EF=topo.EF, ef=ef, eg=eg)

    with st.stage("matching"):
        u1, u2 = polyvector_roots(X0, X2)
        Z, theta = ccw_vectors(u1, u2, return_angles=True)
        matching, effort = principal_matching(Z, topo.EF, ef, eg, theta)
        interior = topo.used_vertex & ~topo.boundary_vertex
        sings = singularities(effort, topo.EV, topo.angle_defect, interior, N_DIRECTIONS)

    with st.stage("energies_output"):
        diam = (frames.area[topo.EF[:, 0]] + frames.area[topo.EF[:, 1]]) / 3.0
        E = energies(X0, X2, area=frames.area, v=v, kappa=kappa, EF=topo.EF, ef=ef, eg=eg, diam=diam)
        E["total"] = (params.lambda_align * E["alignment"] + params.lambda_smooth * E["smoothness"]
                      + params.lambda_orth * E["orthogonality"])
        if np.array_equal(Z[:, 2:], -Z[:, :2]):  # sorted u, v, -u, -v: the second pair is the first negated
            half = frames.to_3d(Z[:, :2])
            raw = np.concatenate([half, -half], axis=1)
        else:  # an angle tie broken differently for a vector and its opposite: map all four
            raw = frames.to_3d(Z)
        # faces nothing but the regulariser constrains (only without smoothness): zero PolyVector
        undetermined = 0
        if info.mode == "linear" and params.lambda_smooth == 0:
            undetermined = int(np.count_nonzero(kappa.max(axis=1) <= 0)) if params.lambda_align > 0 else mesh.n_faces
    for name, arr in (("X0", X0), ("X2", X2), ("raw", raw)):
        if not np.isfinite(arr).all():  # pragma: no cover - guarded by the solver
            raise InputError(f"the field solve produced non-finite {name}")
    return FieldResult(
        mesh=mesh, skeleton=skeleton, params=params, X0=X0, X2=X2, Z=Z, raw=raw, frames=frames,
        topology=topo, matching=matching, effort=effort, sings=sings, energies=E, confidence=c,
        face_weights=Wf, W=W, scale=s, info=info, bones_inside=inside, faces_undetermined=undetermined,
        time_field_s=time.perf_counter() - t0, timings=st.timings,
    )


def compute_rig_field(mesh: Mesh, skeleton: Skeleton, *, W=None, skinning: str = "bbw",
                      params: FieldParams | None = None, progress: ProgressFn = None) -> FieldResult:
    """:func:`rig_field`, computing the skinning weights first when ``W`` is None.

    Parameters
    ----------
    mesh : Mesh
    skeleton : Skeleton
    W : (n, b) float array, optional
        Given weights; ``None`` computes them.
    skinning : {"bbw", "heat"}
        The weight method (:func:`rigkit.skinning.compute_weights`), used
        only when ``W`` is None.
    params : FieldParams, optional
    progress : callable(str), optional
        Called with the name of each stage (``weights``, the weight method's
        stages, then :func:`rig_field`'s).

    Returns
    -------
    FieldResult
        With ``time_weights_s`` (0 for given weights) and ``weights_source``
        (``"given"`` or the method).

    Raises
    ------
    ParamError
        An unknown ``skinning`` method.
    InputError
        See :func:`rig_field` and the weight method.
    """
    tw = 0.0
    source = "given"
    if W is None:
        check_choice("skinning", skinning, ("bbw", "heat"))
        st = Stages(progress)
        with st.stage("weights"):
            W = compute_weights(mesh, skeleton, skinning, progress=progress).W
        tw = st.timings["weights"]
        source = skinning
    res = rig_field(mesh, skeleton, W, params, progress=progress)
    res.time_weights_s = tw
    res.weights_source = source
    return res


def write_field_outputs(outdir, result: FieldResult, *, figures: Mapping[str, bytes] | None = None) -> list[Path]:
    """Write what ``rigkit field`` writes into the folder ``outdir``.

    Parameters
    ----------
    outdir : str or Path
        Created if missing.
    result : FieldResult
    figures : mapping of file name to PNG bytes, optional
        Figures rendered beforehand, e.g. by
        :func:`rigkit.viz.field.field_figures` (``rig.png``,
        ``confidence.png``, ``field.png``); written beside the data.

    Returns
    -------
    list of Path
        ``field.rawfield`` and ``singularities.sings`` (Directional's formats,
        :mod:`rigkit.io.directional`), ``weights.dmat``, then the figures.

    Notes
    -----
    Every file is written atomically; the figures come rendered, so nothing
    that can fail runs between the first and the last file written.
    """
    out = Path(outdir)
    written = [out / "field.rawfield", out / "singularities.sings", out / "weights.dmat"]
    write_rawfield(written[0], result.raw)
    write_singularities(written[1], N_DIRECTIONS, result.sings.vertices, result.sings.indices)
    write_dmat(written[2], result.W)
    for name, data in (figures or {}).items():
        write_bytes_atomic(out / name, data)
        written.append(out / name)
    return written
