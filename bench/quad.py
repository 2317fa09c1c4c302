"""Rig-guided quad meshing (``rigkit.field.quad``) against Instant Meshes and QuadriFlow, in one run.

For the arm (libigl's, with its shipped weights), the example creature and the
armadillo (bone-heat weights), at two quad counts each, every method is run
at a matched quad count (within 5 %: each peer's target is rescaled and it is
rerun until its count is) and measured the same way:

* static quality: quad fraction, irregular vertices, mean corner-angle
  deviation from 90 degrees, scaled Jacobian (min / mean of each quad's min),
  inverted quads, valence-2 vertices (doublets), closed + edge-manifold,
  two-sided Hausdorff distance to the input (% of its bounding-box diagonal), time;
* deformation: every mesh (the input triangles too) gets the *same* skinning,
  the input mesh's weights interpolated at its vertices (barycentric, at the
  closest input point). For each main joint (every non-root bone whose blend
  zone holds at least 2 % of the input's vertices) the bone is bent by 75
  degrees about an axis across it (``d x e``: ``d`` the bone, ``e`` the
  coordinate axis least along it); the measure is the mean absolute change
  of the corner angles, rest to posed, over every corner of the faces *at
  the bent joint* (mean child-subtree weight of the face in [0.1, 0.9]; all
  faces, the peers' triangles and pentagons too), averaged over the joints,
  for LBS and DQS. ``*_across`` columns bend about the other direction
  across the bone (``d x (d x e)``).

Three rigkit rows per way to a pure-quad mesh (``QuadParams.pure_quad``:
the global split, the default, untagged; the T-join tagged ``(T-join)``;
in the same run): ``rigkit quad`` follows the rig field alone;
``rigkit quad + poses`` uses the deformation-aware alignment
(:mod:`rigkit.field.quad.strain`) with sample poses that bend each main joint
about the measure's axis by +-60 degrees (the animation's bend axes known,
not its angle); its ``*_across`` columns show what happens for a bend the
sample poses did not contain. ``rigkit quad + 2-axis poses`` uses
:func:`rigkit.field.quad.strain.bend_poses` (two axes across each bone, 90
degrees apart, not the measure's, +-60 degrees): the axes not known. The
peers take no poses.

The peers run in their own virtual environment (they are not rigkit
dependencies)::

    .venv/bin/python bench/quad.py --peers-venv /tmp/quadpeers

creates ``/tmp/quadpeers`` when it is missing (``python3 -m venv`` and ``pip
install pyinstantmeshes==1.0.0 pyquadriflow==0.0.4``) and calls it as a
subprocess per run. Instant Meshes runs in its default, ``extrinsic`` and
``pure_quad`` modes (``remesh_file``, deterministic); QuadriFlow with its
defaults (seed 0). ``--only arm`` limits the meshes, ``--counts 2500 5000``
sets the resolutions, ``--no-peers`` runs rigkit alone, ``--pure-quad split`` leaves the T-join rows out.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from rigkit.core.topology import fan_triangulate, is_closed_manifold
from rigkit.core.transforms import axis_angle_quat
from rigkit.datasets.examples import example_path
from rigkit.field import compute_rig_field
from rigkit.field.quad import QuadParams, quad_mesh
from rigkit.field.quad.base import normalized
from rigkit.field.quad.metrics import closest_points, corner_measures, surface_normals_at
from rigkit.field.quad.relax import joint_zone
from rigkit.field.quad.strain import bend_poses, blend_with_field, main_joints, strain_crosses, subtree_mask
from rigkit.io import read_dmat, read_mesh, read_tgf, write_mesh
from rigkit.skinning.deform import pose_vertices

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
PEERS = ("pyinstantmeshes==1.0.0", "pyquadriflow==0.0.4")
BEND_DEG = 75.0
#: the deformation-aware rows align with the measure's bend axes bent by +- this (the measure bends BEND_DEG)
SAMPLE_DEG = 60.0

#: runs in the peers' venv: python worker.py IN.obj OUT.npz METHOD TARGET
WORKER = r'''
import sys, time, numpy as np
inp, out, method, target = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
t = time.perf_counter()
def read_obj(path):
    Vs, Fs = [], []
    for ln in open(path):
        if ln.startswith("v "):
            Vs.append([float(x) for x in ln.split()[1:4]])
        elif ln.startswith("f "):
            Fs.append([int(x.split("/")[0]) - 1 for x in ln.split()[1:]])
    return Vs, Fs
if method.startswith("im"):
    import pyinstantmeshes as im
    # remesh_file returns triangles; the OBJ it writes has the quads
    im.remesh_file(inp, out + ".obj", target_face_count=target, extrinsic=method == "im-extrinsic",
                   pure_quad=method == "im-purequad", deterministic=True)
    t1 = time.perf_counter()
    V, polys = read_obj(out + ".obj")
    t -= time.perf_counter() - t1  # reading the file back is not the peer's time
else:
    from pyQuadriFlow.pyQuadriFlow import pyquadriflow
    t1 = time.perf_counter()
    Vs, Fs = read_obj(inp)
    t += time.perf_counter() - t1
    r = pyquadriflow(target, 0, Vs, Fs, False, False, False, False, False)
    V, polys = r["vertices"], r["faces"]
sizes = [len(p) for p in polys]
np.savez(out, V=np.asarray(V, float), flat=np.asarray([v for p in polys for v in p], np.int64),
         sizes=np.asarray(sizes, np.int64), time=time.perf_counter() - t)
'''


def ensure_peers(venv: Path) -> Path:
    """The peers' python, creating the venv (and installing the peers) when it is missing."""
    py = venv / "bin" / "python"
    if not py.exists():
        print(f"creating {venv} with {' '.join(PEERS)} ...", file=sys.stderr)
        subprocess.run(["python3", "-m", "venv", str(venv)], check=True)
        subprocess.run([str(venv / "bin" / "pip"), "install", "-q", *PEERS, "numpy"], check=True)
    return py


def run_peer(py: Path, method: str, obj: Path, target: int, work: Path) -> tuple[np.ndarray, list, float]:
    """One peer at ``target`` quads, rescaled and rerun (at most 4 tries) until within 5 %."""
    script = work / "worker.py"
    script.write_text(WORKER)
    ask, total_t = target, 0.0
    best = None
    for _ in range(4):
        out = work / f"{method}.npz"
        subprocess.run([str(py), str(script), str(obj), str(out), method, str(ask)], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        d = np.load(out)
        V, polys = d["V"], polygons_of(d["flat"], d["sizes"])
        n = len(polys)
        total_t = float(d["time"])
        if best is None or abs(n / target - 1) < abs(best[2] / target - 1):
            best = (V, polys, n, total_t)
        if abs(n / target - 1) <= 0.05:
            break
        ask = max(50, int(round(ask * target / n)))
    return best[0], best[1], best[3]


def polygons_of(flat: np.ndarray, sizes: np.ndarray) -> list:
    """A peer's polygons (a polygon with a repeated consecutive index loses the repeat: a degenerate quad is a triangle)."""
    out = []
    for row in np.split(flat, np.cumsum(sizes)[:-1]):
        row = row.tolist()
        out.append([v for i, v in enumerate(row) if v != row[i - 1]])
    return out


def interpolate_weights(V, F, W, X):
    """Input weights at points X (barycentric at the closest point on the input)."""
    import igl

    _, f, C = closest_points(V, F, X)
    B = igl.barycentric_coordinates(C, V[F[f, 0]], V[F[f, 1]], V[F[f, 2]])
    return np.einsum("kj,kjb->kb", B, W[F[f]])


def polygon_quality(X, polys, V, F) -> dict:
    """Static quality of a polygon mesh (quads measured as quads; other faces counted)."""
    quads = np.array([p for p in polys if len(p) == 4], np.int64).reshape(-1, 4)
    T, _ = fan_triangulate(polys)
    n = len(X)
    a = np.concatenate([np.asarray(p) for p in polys])
    b = np.concatenate([np.roll(np.asarray(p), -1) for p in polys])
    key = np.unique(np.minimum(a, b) * n + np.maximum(a, b))
    val = np.bincount(np.r_[key // n, key % n], minlength=n)
    used = val > 0
    ang, sj = corner_measures(X, quads, surface_normals_at(V, F, X, quads)) if len(quads) else (np.full((1, 4), np.nan),) * 2
    d2, _, _ = closest_points(V, F, X)
    back, _, _ = closest_points(X, T, V)
    diag = float(np.linalg.norm(V.max(0) - V.min(0)))
    return {
        "faces": len(polys), "quads": len(quads), "quad_pct": 100.0 * len(quads) / len(polys),
        "irregular": int(np.count_nonzero(used & (val != 4))), "valence2": int(np.count_nonzero(used & (val == 2))),
        "angle_dev": float(np.abs(ang - 90).mean()), "sj_min": float(sj.min()), "sj_mean": float(sj.min(1).mean()),
        "inverted": int(np.count_nonzero(sj.min(1) <= 0)), "closed_manifold": bool(is_closed_manifold(T)),
        "hausdorff_pct": 100.0 * float(np.sqrt(max(d2.max(), back.max()))) / diag,
    }


def joint_poses(skel, Wv, deg: float = BEND_DEG, across: bool = False, signs=(1.0,)) -> list:
    """(bone, quats, child-subtree mask) for each main joint (:func:`rigkit.field.quad.strain.main_joints`).

    The bone is bent by ``deg`` about ``axis = d x e`` (``d`` the bone, ``e``
    the coordinate axis least along it), or with ``across`` about ``d x axis``
    (the other bending direction); one entry per sign in ``signs``.
    """
    out = []
    heads, tails = skel.C[skel.tree.BE[:, 0]], skel.C[skel.tree.BE[:, 1]]
    for b in main_joints(skel, Wv):
        d = normalized((tails[b] - heads[b])[None])[0]
        e = np.eye(3)[np.argmin(np.abs(d))]
        axis = normalized(np.cross(d, e)[None])[0]
        if across:
            axis = np.cross(d, axis)
        for sign in signs:
            Q = np.tile([0.0, 0, 0, 1], (skel.n_bones, 1))
            Q[b] = axis_angle_quat(axis, sign * np.radians(deg))
            out.append((b, Q, subtree_mask(skel, b)))
    return out


def corner_angles(X, P):
    """Corner angles (degrees) of polygons P (k, d) of one width."""
    Xp = X[P]
    u = normalized((np.roll(Xp, -1, axis=1) - Xp).reshape(-1, 3)).reshape(Xp.shape)
    w = normalized((np.roll(Xp, 1, axis=1) - Xp).reshape(-1, 3)).reshape(Xp.shape)
    return np.degrees(np.arccos(np.clip((u * w).sum(2), -1, 1)))


def deformation(X, polys, V, F, W, skel, pose_sets: dict) -> dict:
    """Mean |corner angle change| over every corner of the faces at the bent joint (all faces, quads or not).

    Averaged over the joints of each pose set, for LBS and DQS; keys
    ``f"{deformer}{suffix}"`` for each ``suffix: poses`` of ``pose_sets``.
    """
    Wx = interpolate_weights(V, F, W, X)
    groups = {}
    for p in polys:
        groups.setdefault(len(p), []).append(p)
    groups = [np.asarray(g, np.int64) for g in groups.values()]
    rest = [corner_angles(X, P) for P in groups]
    out = {}
    for suffix, poses in pose_sets.items():
        for deformer in ("lbs", "dqs"):
            vals = []
            for _, Q, m in poses:
                Y = pose_vertices(X, Wx, skel, Q, deformer)
                diffs = []
                for P, r in zip(groups, rest):
                    wf = Wx[:, m].sum(1)[P].mean(1)
                    at = (wf >= 0.1) & (wf <= 0.9)
                    diffs.append(np.abs(corner_angles(Y, P[at]) - r[at]).ravel())
                diffs = np.concatenate(diffs)
                if len(diffs):
                    vals.append(float(diffs.mean()))
            out[deformer + suffix] = float(np.mean(vals)) if vals else float("nan")
    return out


def measured_quad_mesh(mesh, raw, params, W, skel, pose_sets):
    """``quad_mesh(mesh, raw, params)``: its time, :func:`polygon_quality` and :func:`deformation` under ``pose_sets``."""
    t = time.perf_counter()
    q = quad_mesh(mesh, raw, params, joint_zone=joint_zone(mesh.F, W))
    tm = time.perf_counter() - t
    polys = [list(x) for x in q.QF]
    return tm, polygon_quality(q.V, polys, mesh.V, mesh.F), deformation(q.V, polys, mesh.V, mesh.F, W, skel, pose_sets)


def cases(only):
    arm = DATA / "rigs" / "arm"
    dil = DATA / "rigs" / "armadillo"
    allc = {
        "arm": (arm / "arm.obj", arm / "arm.tgf", arm / "arm-weights.dmat"),
        "creature": (example_path("creature.obj"), example_path("creature.tgf"), None),
        "armadillo": (dil / "armadillo.obj", dil / "armadillo.tgf", None),
    }
    return {k: v for k, v in allc.items() if not only or k in only}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--peers-venv", type=Path, default=Path("/tmp/quadpeers"))
    ap.add_argument("--no-peers", action="store_true")
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--counts", nargs="*", type=int, default=[2500, 5000])
    ap.add_argument("--json", type=Path, help="also write every row as JSON")
    ap.add_argument("--pure-quad", nargs="*", default=["split", "tjoin"], choices=["split", "tjoin"],
                    help="rigkit's ways to a pure-quad mesh (QuadParams.pure_quad); rows of 'tjoin' are tagged")
    args = ap.parse_args(argv)
    py = None if args.no_peers else ensure_peers(args.peers_venv)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for name, (mp, rp, wp) in cases(args.only).items():
            mesh, skel = read_mesh(mp), read_tgf(rp)
            t = time.perf_counter()
            field = compute_rig_field(mesh, skel, W=read_dmat(wp) if wp else None, skinning="heat")
            W = field.W
            print(f"# {name}: {mesh.n_vertices} vertices, field + weights {time.perf_counter() - t:.1f} s, "
                  f"{field.sings.count} singularities", file=sys.stderr)
            obj = work / f"{name}.obj"
            write_mesh(obj, mesh)
            pose_sets = {"": joint_poses(skel, W), "_across": joint_poses(skel, W, across=True)}
            tri = deformation(mesh.V, mesh.F, mesh.V, mesh.F, W, skel, pose_sets)
            rows.append({"mesh": name, "count": 0, "method": "input triangles", **tri})
            # deformation-aware alignment: the bend axes of the measure known, bent +-SAMPLE_DEG (not BEND_DEG)
            t = time.perf_counter()
            kappa = QuadParams().strain_kappa
            sample = [Q for _, Q, _ in joint_poses(skel, W, SAMPLE_DEG, signs=(1.0, -1.0))]
            raw_strain, _ = blend_with_field(mesh.V, mesh.F, field.raw, strain_crosses(mesh.V, mesh.F, W, skel, sample),
                                             kappa)
            t_strain = time.perf_counter() - t
            # and without knowing the axes: two axes across each bone (not the measure's), +-SAMPLE_DEG
            around = bend_poses(skel, W, SAMPLE_DEG, axes=2)
            raw_around, _ = blend_with_field(mesh.V, mesh.F, field.raw, strain_crosses(mesh.V, mesh.F, W, skel, around),
                                             kappa)
            for count in args.counts:
                entries = []
                for how in args.pure_quad:
                    tag = "" if how == "split" else " (T-join)"
                    for label, r, extra in (("rigkit quad", field.raw, 0.0), ("rigkit quad + poses", raw_strain, t_strain),
                                            ("rigkit quad + 2-axis poses", raw_around, 0.0)):
                        t = time.perf_counter()
                        p = QuadParams(faces=count, pure_quad=how)
                        p = p if r is field.raw else p.with_poses()  # as rig_quad_mesh does with poses
                        q = quad_mesh(mesh, r, p, joint_zone=joint_zone(mesh.F, W))
                        entries.append((label + tag, q.V, [list(x) for x in q.QF], time.perf_counter() - t + extra))
                if py is not None:
                    for method in ("im-default", "im-extrinsic", "im-purequad", "quadriflow"):
                        try:
                            Xp, polys, tp = run_peer(py, method, obj, count, work)
                        except subprocess.CalledProcessError as err:
                            print(f"  {name} {count} {method}: failed ({err})", file=sys.stderr)
                            continue
                        entries.append((method, Xp, polys, tp))
                for method, X, polys, tm in entries:
                    stat = polygon_quality(X, polys, mesh.V, mesh.F)
                    dfm = deformation(X, polys, mesh.V, mesh.F, W, skel, pose_sets)
                    rows.append({"mesh": name, "count": count, "method": method, "time_s": tm, **stat, **dfm})
                    print(f"  {name} {count} {method}: {stat['quads']} quads, dqs {dfm['dqs']:.2f}", file=sys.stderr)
    print_table(rows)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    return 0


def print_table(rows):
    cols = ("mesh", "count", "method", "faces", "quad_pct", "irregular", "valence2", "angle_dev", "sj_min", "sj_mean",
            "inverted", "closed_manifold", "hausdorff_pct", "time_s", "lbs", "dqs", "dqs_vs_best_peer", "lbs_across",
            "dqs_across", "dqs_across_vs_best_peer")
    head = "| " + " | ".join(cols) + " |"
    print(head)
    print("|" + "---|" * len(cols))
    for r in rows:
        if r["method"].startswith("rigkit"):
            for key in ("dqs", "dqs_across"):
                peers = [x[key] for x in rows if x["mesh"] == r["mesh"] and x["count"] == r["count"]
                         and not x["method"].startswith(("rigkit", "input")) and np.isfinite(x[key])]
                r[key + "_vs_best_peer"] = r[key] / min(peers) if peers else float("nan")
        cells = []
        for c in cols:
            v = r.get(c, "")
            cells.append(f"{v:.3g}" if isinstance(v, float) else str(v))
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    sys.exit(main())
