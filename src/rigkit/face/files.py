"""Reading and writing the face pipeline's files: generic folder, scans folder, masks, guesses, combos.

File formats
------------
generic folder
    ``neutral.obj`` plus one OBJ per blendshape, named by its file stem
    (``jawOpen.obj`` is the shape ``jawOpen``); OBJs named as combos in the
    combos file are the generic combo shapes. All share the neutral's vertex
    count and faces.
samples folder
    One OBJ per scan (``*.obj``), same topology; the stem names the scan.
vertex mask (stationary, rigid)
    Either a JSON list of 0-based vertex indices (``[12, 13, 99]``) or a text
    file with whitespace/comma separated 0-based indices (``#`` starts a comment).
weights-init
    JSON ``{"scanName": {"shapeName": weight, ...}, ...}``, weights in [0, 1];
    scans or shapes left out have no guess.
combos
    JSON ``{"comboName": ["shapeA", "shapeB", ...], ...}``.
keep
    Blendshape names not to optimise: a JSON list or a text file with one name per line.
ICT-FaceKit skin (``ict_skin_blendshapes.npz``)
    The generic model of the benchmarks and tests, see :func:`load_ict`.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.topology import fan_triangulate
from rigkit.face.blendshapes import BlendshapeRig, GenericModel
from rigkit.io import read_mesh
from rigkit.io.text import read_text


def _same_topology(mesh, ref, path):
    if mesh.n_vertices != ref.n_vertices:
        raise InputError(f"has {mesh.n_vertices} vertices, the neutral has {ref.n_vertices}", path)
    if mesh.F.shape != ref.F.shape or not np.array_equal(mesh.F, ref.F):
        raise InputError("has a different face list from the neutral (all meshes must share one topology)", path)


def _obj_files(folder, what) -> list[Path]:
    d = Path(folder)
    if not d.exists():
        raise InputError(f"{what} folder does not exist", d)
    if not d.is_dir():
        raise InputError(f"{what} must be a folder", d)
    return sorted(p for p in d.iterdir() if p.is_file() and p.suffix.lower() == ".obj")


def read_generic_dir(folder, combo_names=()) -> tuple[BlendshapeRig, dict]:
    """Read a generic rig folder; returns the rig and the generic combo shapes found ``{name: (n,3)}``."""
    files = _obj_files(folder, "generic")
    neutral_path = Path(folder) / "neutral.obj"
    if not neutral_path.is_file():
        raise InputError("no neutral.obj in the generic folder", folder)
    ref = read_mesh(neutral_path)
    names, deltas, combos = [], [], {}
    for p in files:
        if p.name == "neutral.obj":
            continue
        m = read_mesh(p)
        _same_topology(m, ref, p)
        if p.stem in combo_names:
            combos[p.stem] = m.V
        else:
            names.append(p.stem)
            deltas.append(m.V - ref.V)
    if not names:
        raise InputError("the generic folder has no blendshape OBJs besides neutral.obj", folder)
    rig = BlendshapeRig(ref.V, np.stack(deltas), names, ref.F, ref.polygons, ref.face_polygon, source=str(folder))
    return rig, combos


def read_target(path, generic: BlendshapeRig):
    """The actor's neutral mesh, checked against the generic topology."""
    m = read_mesh(path)
    if m.n_vertices != generic.n_vertices:
        raise InputError(f"has {m.n_vertices} vertices, the generic neutral has {generic.n_vertices}", path)
    if not np.array_equal(m.F, generic.F):
        raise InputError("has a different face list from the generic neutral", path)
    return m


def read_scans(folder, generic: BlendshapeRig) -> tuple[list[str], np.ndarray]:
    """All scans (``*.obj``) of a folder, checked against the generic topology: names and (s, n, 3)."""
    files = _obj_files(folder, "samples")
    if not files:
        raise InputError("samples folder has no .obj scans", folder)
    names, V = [], []
    for p in files:
        m = read_mesh(p)
        if m.n_vertices != generic.n_vertices:
            raise InputError(f"has {m.n_vertices} vertices, the generic neutral has {generic.n_vertices}", p)
        if not np.array_equal(m.F, generic.F):
            raise InputError("has a different face list from the generic neutral", p)
        names.append(p.stem)
        V.append(m.V)
    return names, np.stack(V)


def read_mask(path, n: int) -> np.ndarray:
    """A vertex index mask (JSON list or text of 0-based indices), checked against ``n`` vertices."""
    p = Path(path)
    text = read_text(p)
    if p.suffix.lower() == ".json" or text.lstrip().startswith("["):
        try:
            data = json.loads(text)
        except ValueError as exc:
            raise InputError(f"cannot parse JSON mask: {exc}", p) from None
        if not isinstance(data, list) or not all(isinstance(i, int) and not isinstance(i, bool) for i in data):
            raise InputError("JSON mask must be a list of integer vertex indices", p)
        idx = np.asarray(data, dtype=np.int64)
    else:
        toks = " ".join(ln.split("#", 1)[0] for ln in text.splitlines()).replace(",", " ").split()
        try:
            idx = np.asarray([int(t) for t in toks], dtype=np.int64)
        except ValueError:
            raise InputError("mask must hold integer vertex indices (0-based)", p) from None
    if idx.size == 0:
        raise InputError("mask is empty", p)
    bad = idx[(idx < 0) | (idx >= n)]
    if bad.size:
        raise InputError(f"{bad.size} vertex indices out of range [0, {n}) (first: {int(bad[0])})", p)
    return np.unique(idx)


def read_json(path, what):
    """Parse a JSON file; ``what`` names it in the error (``"combos"``, ``"weights-init"``)."""
    p = Path(path)
    try:
        return json.loads(read_text(p))
    except ValueError as exc:
        raise InputError(f"cannot parse {what} JSON: {exc}", p) from None


def read_keep(path) -> list[str]:
    """Names of blendshapes not to optimise (JSON list, or one name per line)."""
    p = Path(path)
    text = read_text(p)
    if text.lstrip().startswith("["):
        data = read_json(p, "keep")
        if not all(isinstance(s, str) for s in data):
            raise InputError("keep list must hold blendshape names", p)
        return list(data)
    return [ln.split("#", 1)[0].strip() for ln in text.splitlines() if ln.split("#", 1)[0].strip()]


def load_ict(path) -> GenericModel:
    """The ICT-FaceKit skin crop (``ict_skin_blendshapes.npz``) as a :class:`GenericModel`.

    The file holds ``neutral`` (n, 3), quad ``faces`` (p, 4), ``expression_deltas``
    (53, n, 3) with ``expression_names``, ``identity_deltas`` (d, n, 3) and
    ``rigid_verts``. Quads are fan-triangulated (as the OBJ reader does) and
    kept as the rig's polygons. The rigid mask is ICT's ``rigid_verts`` minus
    the few that an expression moves by more than 2 % of the largest offset
    (e.g. near the jaw).
    """
    p = Path(path)
    if not p.is_file():
        raise InputError("ICT blendshape file not found", p)
    d = np.load(p)
    V = d["neutral"].astype(np.float64)
    Q = d["faces"].astype(np.int64)
    F, owner = fan_triangulate(Q)
    E = d["expression_deltas"].astype(np.float64)
    rig = BlendshapeRig(V, E, [str(s) for s in d["expression_names"]], F, [q for q in Q], owner, source=str(p))
    motion = np.linalg.norm(E, axis=2).max(axis=0)
    rv = d["rigid_verts"].astype(np.int64)
    rigid = rv[motion[rv] <= 0.02 * motion.max()]
    return GenericModel(rig, d["identity_deltas"].astype(np.float64), rigid)
