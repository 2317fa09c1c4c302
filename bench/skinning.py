"""Skinning-weight benchmark: bone heat and BBW against their peers and baselines, run in the same process.

Usage::

    .venv/bin/python bench/skinning.py [--quick] [--data DIR] [--skip-armadillo-bbw] [--armadillo-igl]
                                       [--blender auto|PYTHON|none] [--no-converged] [--baseline COMMIT|none]

For each rig it prints vertices, bones, the time of ``heat`` (and of the naive
heat baseline: the same system, one ``scipy.sparse.linalg.spsolve`` per bone,
no factor reuse), the time of ``bbw`` with its tetrahedralisation separately,
and libigl's ``igl.bbw`` called as-is on the same tet mesh and boundary
conditions: its time, our speed-up, the largest weight difference and both
partition-of-unity errors.

Blender's bone heat ("With Automatic Weights", Blender 5.0.1's ``bpy``) is the
peer for bone heat. ``bpy`` pins its own numpy, so it lives in its own venv,
outside the repository, created at run time (``--blender auto``: in the
system temp folder, ``pip install bpy==5.0.1``, about 400 MB, reused by later
runs) or given as an interpreter (``--blender /path/to/python``), and runs as
a subprocess on the same mesh and bones. For each rig the benchmark prints
Blender's time, the dominant-bone agreement, the share of vertices whose
weights differ from Blender's (rows scaled to 1, as Blender's armature
modifier does) by more than 0.1, the median largest weight per vertex (ours
and Blender's) and the bones that dominate no vertex (ours and Blender's).

``--quick`` runs the hand and the arm only, ``--rigs armadillo,arm`` the rigs named. BBW on the full armadillo (60k
tet vertices, minutes) can be skipped with ``--skip-armadillo-bbw``.
libigl's bbw runs on it only with ``--armadillo-igl``: it took 966 s here
(ours 25 s in the same run: bbw_solve, TetGen not included).

The previous BBW solver is the baseline measured in the same run: the
``bbw.py`` of commit ``--baseline`` (default :data:`BASELINE`, the solver
before MKL, METIS and ``xtol`` 2e-4), read with ``git show`` into a temporary
module and run on the same tet mesh and boundary conditions, with the
system's BLAS under its workers (``--baseline none`` skips it). ``bbw_weights
s`` is the whole of what ``rigkit skin --method bbw`` runs (tet mesh, solve,
capsule handles where needed; its workers start before TetGen). Every rig's BBW is also solved to full convergence (``xtol=0``,
``tol=1e-9``; ``--no-converged`` skips it), and the table gives the largest
weight difference of ours, of the previous solver and of ``igl.bbw`` to that
solve, with the active-set steps (all bones) and the KKT residual of ours.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
#: The commit whose BBW solver is the same-run baseline: the solver before MKL under the workers,
#: the METIS ordering and ``xtol`` 2e-4 (issue 16's last round). It runs with the system's BLAS
#: (``RIGKIT_WORKER_BLAS=system``), as it did then.
BASELINE = "9937dcc"

from rigkit.core import parallel  # noqa: E402
from rigkit.core.operators import cotmatrix, massmatrix  # noqa: E402
from rigkit.io import read_dmat, read_mesh, read_tgf  # noqa: E402
from rigkit.skinning.bbw import bbw_solve, bbw_weights, tetrahedralize_with_bones  # noqa: E402
from rigkit.skinning.heat import AREA_FACTOR, heat_sources, heat_weights  # noqa: E402
from rigkit.skinning.result import normalize_rows  # noqa: E402

RIGS = [
    ("hand", "rigs/hand/hand.mesh", "rigs/hand/hand.tgf", None),
    ("arm", "rigs/arm/arm.obj", "rigs/arm/arm.tgf", "rigs/arm/arm-weights.dmat"),
    ("elephant", "rigs/elephant/elephant.obj", "rigs/elephant/elephant.tgf", None),
    ("cheburashka", "rigs/cheburashka/cheburashka.off", "rigs/cheburashka/cheburashka.tgf", None),
    ("armadillo", "rigs/armadillo/armadillo.obj", "rigs/armadillo/armadillo.tgf", None),
]


def naive_heat(mesh, sk):
    """Bone heat with the same sources and matrix (no weight limit), but one spsolve per bone.

    For closed meshes with every bone inside and no bone-less island (the shared rigs).
    """
    t0 = time.perf_counter()
    V, F = mesh.V, mesh.F
    A, B = sk.C[sk.BE[:, 0]], sk.C[sk.BE[:, 1]]
    attach, dist, _ = heat_sources(mesh, A, B)
    L = cotmatrix(V, F)
    k = attach.sum(axis=1)
    MH = AREA_FACTOR * massmatrix(V, F, kind="voronoi").diagonal() * k / np.maximum(dist, 1e-6 * mesh.bbox_diagonal) ** 2
    Amat = (-L + sp.diags(MH)).tocsc()
    P = attach / np.maximum(k, 1)[:, None]
    W = np.column_stack([spla.spsolve(Amat, MH * P[:, j]) for j in range(sk.n_bones)])
    W, _ = normalize_rows(W, np.argmax(P, 1))
    return W, time.perf_counter() - t0


#: Run by Blender's Python: build the mesh and the armature, parent "With Automatic Weights", save the weights.
BLENDER_SCRIPT = r"""
import sys, time
import numpy as np
import bpy

d = np.load(sys.argv[1])
V, F, C, BE, par = d["V"], d["F"], d["C"], d["BE"], d["parent"]
bpy.ops.wm.read_factory_settings(use_empty=True)
sc = bpy.context.scene
me = bpy.data.meshes.new("m")
me.from_pydata(V.tolist(), [], F.tolist())
me.update()
ob = bpy.data.objects.new("m", me)
sc.collection.objects.link(ob)
arm = bpy.data.armatures.new("a")
ao = bpy.data.objects.new("a", arm)
sc.collection.objects.link(ao)
bpy.context.view_layer.objects.active = ao
bpy.ops.object.mode_set(mode="EDIT")
ebs = []
for j, (a, b) in enumerate(BE):
    eb = arm.edit_bones.new("b%d" % j)
    eb.head, eb.tail = C[a].tolist(), C[b].tolist()
    ebs.append(eb)
for j, p in enumerate(par):
    if p >= 0:
        ebs[j].parent, ebs[j].use_connect = ebs[p], False
bpy.ops.object.mode_set(mode="OBJECT")
for o in sc.objects:
    o.select_set(False)
ob.select_set(True)
ao.select_set(True)
bpy.context.view_layer.objects.active = ao
t0 = time.perf_counter()
bpy.ops.object.parent_set(type="ARMATURE_AUTO")
t = time.perf_counter() - t0
col = {g.index: int(g.name[1:]) for g in ob.vertex_groups}
W = np.zeros((len(V), len(BE)))
for v in me.vertices:
    for g in v.groups:
        W[v.index, col[g.group]] = g.weight
np.savez(sys.argv[2], W=W, time=t)
"""


def blender_python(choice: str):
    """The interpreter with ``bpy``: given, or a venv created (once) outside the repository; None if unavailable."""
    if choice == "none":
        return None
    if choice != "auto":
        return choice
    venv = Path(tempfile.gettempdir()) / "rigkit-bench-bpy"
    py = venv / "bin" / "python"
    if not py.exists() or subprocess.run([str(py), "-c", "import bpy"], capture_output=True).returncode != 0:
        print(f"creating {venv} with bpy 5.0.1 (about 400 MB, once) ...", flush=True)
        base = getattr(sys, "_base_executable", sys.executable)
        ok = subprocess.run([base, "-m", "venv", str(venv)]).returncode == 0 and subprocess.run(
            [str(py), "-m", "pip", "install", "-q", "bpy==5.0.1"]).returncode == 0
        if not ok:
            print("bpy could not be installed here: no Blender comparison", flush=True)
            return None
    return str(py)


def blender_heat(py, mesh, sk):
    """Blender's bone heat weights (rows as Blender stores them) and its time, or None."""
    with tempfile.TemporaryDirectory(prefix="rigkit-bench-") as tmp:
        src, out, script = Path(tmp, "in.npz"), Path(tmp, "out.npz"), Path(tmp, "heat.py")
        script.write_text(BLENDER_SCRIPT)
        t = sk.tree
        np.savez(src, V=mesh.V, F=mesh.F, C=sk.C, BE=t.BE, parent=t.P)
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        r = subprocess.run([py, str(script), str(src), str(out)], capture_output=True, text=True, env=env)
        if r.returncode != 0 or not out.exists():
            print("Blender failed:", r.stderr[-400:], flush=True)
            return None
        d = np.load(out)
        return d["W"], float(d["time"])


def compare_heat(W, Wb):
    """Agreement numbers between our weights and Blender's (its rows scaled to 1, as its armature modifier does)."""
    s = Wb.sum(1, keepdims=True)
    Wb = Wb / np.where(s > 0, s, 1.0)
    nodom = lambda X: sorted(set(range(X.shape[1])) - set(X.argmax(1).tolist()))  # noqa: E731
    return {
        "agree": float((W.argmax(1) == Wb.argmax(1)).mean()),
        "far": float((np.abs(W - Wb).max(1) > 0.1).mean()),
        "med": float(np.median(W.max(1))),
        "med_blender": float(np.median(Wb.max(1))),
        "nodom": nodom(W),
        "nodom_blender": nodom(Wb),
        "no_weight_blender": int((s[:, 0] <= 0).sum()),
    }


def baseline_solver(commit: str):
    """``bbw_solve`` of ``src/rigkit/skinning/bbw.py`` at ``commit`` (a temporary module), or None."""
    if commit == "none":
        return None
    r = subprocess.run(["git", "-C", str(ROOT), "show", f"{commit}:src/rigkit/skinning/bbw.py"], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"no baseline: git show {commit} failed ({r.stderr.strip()[:200]})", flush=True)
        return None
    tmp = Path(tempfile.mkdtemp(prefix="rigkit-bench-")) / "bbw_baseline.py"
    tmp.write_text(r.stdout)
    spec = importlib.util.spec_from_file_location("bbw_baseline", tmp)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["bbw_baseline"] = mod
    sys.path.append(str(tmp.parent))  # worker processes get this sys.path and unpickle its functions by module name
    spec.loader.exec_module(mod)
    return mod.bbw_solve


def fmt(x, spec=".2f"):
    return "—" if x is None else format(x, spec)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="hand and arm only")
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    ap.add_argument("--skip-armadillo-bbw", action="store_true", help="skip BBW on the full armadillo (about 3 minutes)")
    ap.add_argument("--armadillo-igl", action="store_true", help="also run libigl's bbw on the full armadillo (about 25 minutes)")
    ap.add_argument("--no-igl", action="store_true", help="skip libigl's bbw (the slow baseline)")
    ap.add_argument("--blender", default="auto", metavar="auto|PYTHON|none",
                    help="Blender's bone heat as the peer: a venv made at run time (auto), a Python with bpy, or none")
    ap.add_argument("--no-converged", action="store_true", help="skip the fully converged BBW solve (the accuracy reference)")
    ap.add_argument("--baseline", default=BASELINE, metavar="COMMIT|none",
                    help=f"commit whose BBW solver is the same-run baseline (default {BASELINE})")
    ap.add_argument("--rigs", metavar="NAME,...", help=f"only these rigs (of {', '.join(r[0] for r in RIGS)})")
    args = ap.parse_args(argv)
    import igl

    bpy_python = blender_python(args.blender)
    old_solve = baseline_solver(args.baseline)

    rigs = RIGS[:2] if args.quick else RIGS
    if args.rigs:
        rigs = [r for r in RIGS if r[0] in args.rigs.split(",")]
    rows = []
    for name, mf, sf, ref in rigs:
        mesh, sk = read_mesh(args.data / mf), read_tgf(args.data / sf)
        row = {"rig": name, "n": mesh.n_vertices, "b": sk.n_bones}
        # -------------------------------------------------------------- heat
        heat_weights(mesh, sk)  # warm-up (imports, caches), not timed
        t0 = time.perf_counter()
        rh = heat_weights(mesh, sk)
        row["heat"] = time.perf_counter() - t0
        Wn, row["heat_naive"] = naive_heat(mesh, sk)
        row["heat_pu"] = rh.max_partition_error
        row["unreached"] = rh.unreached_vertices
        row["heat_diff"] = float(np.abs(Wn - heat_weights(mesh, sk, weight_limit=False).W).max())
        if ref:
            R = read_dmat(args.data / ref)
            row["heat_agree"] = float((np.argmax(R, 1) == np.argmax(rh.W, 1)).mean())
            row["heat_far_ref"] = float((np.abs(rh.W - R).max(1) > 0.1).mean())
        print(f"[{name}] heat {row['heat']:.3f}s (naive {row['heat_naive']:.3f}s)", flush=True)
        if bpy_python:
            bl = blender_heat(bpy_python, mesh, sk)
            if bl is not None:
                row["blender"] = bl[1]
                row.update({f"bl_{k}": v for k, v in compare_heat(rh.W, bl[0]).items()})
                if ref:
                    Wb = bl[0] / np.maximum(bl[0].sum(1, keepdims=True), 1e-300)
                    row["bl_far_ref"] = float((np.abs(Wb - R).max(1) > 0.1).mean())
                    row["bl_agree_ref"] = float((np.argmax(R, 1) == np.argmax(Wb, 1)).mean())
                print(f"[{name}] blender heat {bl[1]:.3f}s", flush=True)
        # -------------------------------------------------------------- bbw
        if name == "armadillo" and args.skip_armadillo_bbw:
            rows.append(row)
            continue
        t0 = time.perf_counter()
        TV, TT, b, bc, _ = tetrahedralize_with_bones(mesh, sk)
        row["tet"] = time.perf_counter() - t0
        row["tet_n"] = TV.shape[0]
        t0 = time.perf_counter()
        W, stats = bbw_solve(TV, TT, b, bc)
        row["bbw_solve"] = time.perf_counter() - t0
        n = mesh.n_vertices
        Ws, _ = normalize_rows(W[:n], np.argmax(W[:n], 1))
        row["bbw_pu"] = float(np.abs(Ws.sum(1) - 1).max())
        row["bbw_pu_raw"] = float(np.abs(W[:n].sum(1) - 1).max())
        row["iters"] = int(np.sum(stats["iterations"]))
        row["kkt"] = max(stats["kkt_residual"])
        row["bbw_nodom"] = sorted(set(range(sk.n_bones)) - set(np.argmax(Ws, 1).tolist()))
        # What a user runs (`rigkit skin --method bbw`): every stage, the workers started before TetGen,
        # and the capsule handles where plain BBW leaves a bone without a region.
        t0 = time.perf_counter()
        rc = bbw_weights(mesh, sk)
        row["weights_s"] = time.perf_counter() - t0
        if row["bbw_nodom"]:
            row["capsule_bones"] = sorted(rc.info.get("capsule_bones", {}))
            row["capsule_nodom"] = sorted(set(range(sk.n_bones)) - set(np.argmax(rc.W, 1).tolist()))
        print(f"[{name}] bbw tet {row['tet']:.2f}s ({row['tet_n']} verts) solve {row['bbw_solve']:.2f}s, {row['iters']} steps", flush=True)
        if old_solve is not None:
            os.environ[parallel.BLAS_ENV] = "system"
            try:
                t0 = time.perf_counter()
                Wo, so = old_solve(TV, TT, b, bc)
                row["old"] = time.perf_counter() - t0
            finally:
                del os.environ[parallel.BLAS_ENV]
            row["old_iters"] = int(np.sum(so["iterations"]))
            print(f"[{name}] previous solver {row['old']:.2f}s, {row['old_iters']} steps", flush=True)
        if not args.no_converged:
            t0 = time.perf_counter()
            Wc, _ = bbw_solve(TV, TT, b, bc, xtol=0.0, tol=1e-9)
            row["converged_s"] = time.perf_counter() - t0
            row["diff_converged"] = float(np.abs(W - Wc).max())
            if old_solve is not None:
                row["old_diff_converged"] = float(np.abs(Wo - Wc).max())
        if ref:
            row["bbw_agree"] = float((np.argmax(R, 1) == np.argmax(Ws, 1)).mean())
        if not args.no_igl and (name != "armadillo" or args.armadillo_igl):
            t0 = time.perf_counter()
            Wi = np.asarray(igl.bbw(TV, TT, b, bc))
            row["igl"] = time.perf_counter() - t0
            row["speedup"] = row["igl"] / row["bbw_solve"]
            row["diff_raw"] = float(np.abs(W - Wi).max())
            Wi_s = Wi[:n] / Wi[:n].sum(1, keepdims=True)
            row["diff_norm"] = float(np.abs(Ws - Wi_s).max())
            row["igl_pu"] = float(np.abs(Wi[:n].sum(1) - 1).max())  # surface vertices, as returned
            row["igl_pu_all"] = float(np.abs(Wi.sum(1) - 1).max())  # all tet vertices
            row["igl_range"] = (float(Wi.min()), float(Wi.max()))
            if not args.no_converged:
                row["igl_diff_converged"] = float(np.abs(Wi - Wc).max())
            print(f"[{name}] igl.bbw {row['igl']:.2f}s speed-up {row['speedup']:.1f}x", flush=True)
        rows.append(row)

    print()
    print("| rig | vertices | bones | heat s | naive heat s | heat speed-up | tet s (tet verts) | bbw solve s | igl.bbw s | bbw speed-up | max abs(W - W_igl) | surface PU error: ours as solved / ours returned / igl as returned |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        tet = f"{r['tet']:.2f} ({r['tet_n']})" if "tet" in r else "—"
        pu = (f"{r['bbw_pu_raw']:.0e} / {r['bbw_pu']:.0e} / " + (f"{r['igl_pu']:.0e}" if "igl_pu" in r else "—")) if "bbw_pu" in r else "—"
        print(
            f"| {r['rig']} | {r['n']} | {r['b']} | {r['heat']:.3f} | {r['heat_naive']:.3f} | "
            f"{r['heat_naive'] / r['heat']:.1f}x | {tet} | {fmt(r.get('bbw_solve'))} | {fmt(r.get('igl'))} | "
            f"{fmt(r.get('speedup'), '.1f') + 'x' if 'speedup' in r else '—'} | {fmt(r.get('diff_raw'), '.1e')} | {pu} |"
        )
    print()
    print("| rig | tet verts | bbw_weights s (all stages) | bbw solve s (steps) | previous solver s (steps) | speed-up | igl.bbw s | "
          "speed-up | max abs(W - W_converged): ours / previous / igl | KKT residual (ours) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if "bbw_solve" not in r:
            continue
        old = f"{r['old']:.1f} ({r['old_iters']})" if "old" in r else "—"
        up = f"{r['old'] / r['bbw_solve']:.2f}x" if "old" in r else "—"
        iup = f"{r['speedup']:.1f}x" if "speedup" in r else "—"
        dc = " / ".join(fmt(r.get(k), ".1e") for k in ("diff_converged", "old_diff_converged", "igl_diff_converged"))
        print(f"| {r['rig']} | {r['tet_n']} | {r['weights_s']:.1f} | {r['bbw_solve']:.1f} ({r['iters']}) | {old} | {up} | {fmt(r.get('igl'), '.1f')} | "
              f"{iup} | {dc} | {r['kkt']:.1e} |")
    print()
    for r in rows:
        extra = []
        if "heat_agree" in r:
            extra.append(f"dominant bone agrees with shipped weights: heat {100 * r['heat_agree']:.1f} %")
        if "bbw_agree" in r:
            extra.append(f"bbw {100 * r['bbw_agree']:.1f} %")
        if "diff_norm" in r:
            extra.append(
                f"max diff vs row-normalised igl {r['diff_norm']:.1e}; igl range [{r['igl_range'][0]:.1e}, "
                f"{r['igl_range'][1]:.6f}]; igl row-sum error on all tet vertices {r['igl_pu_all']:.1e}; "
                f"ours before row scaling {r['bbw_pu_raw']:.1e}"
            )
        extra.append(f"heat unreached vertices {r['unreached']}, heat vs naive max diff {r['heat_diff']:.1e}")
        if "iters" in r:
            extra.append(f"active-set steps (all bones) {r['iters']}")
            extra.append(f"bbw bones dominating nowhere: {', '.join(map(str, r['bbw_nodom'])) or 'none'}")
        if "capsule_bones" in r:
            extra.append(f"with capsule handles on bones "
                         f"{', '.join(map(str, r['capsule_bones']))}: dominating nowhere "
                         f"{', '.join(map(str, r['capsule_nodom'])) or 'none'}")
        if "diff_converged" in r:
            extra.append(f"the fully converged solve took {r['converged_s']:.1f} s")
        if "heat_far_ref" in r:
            extra.append(f"heat vertices > 0.1 from the shipped weights {100 * r['heat_far_ref']:.1f} %")
        if "bl_far_ref" in r:
            extra.append(f"Blender: {100 * r['bl_agree_ref']:.1f} % same dominant bone as the shipped weights, "
                         f"{100 * r['bl_far_ref']:.1f} % vertices > 0.1 from them")
        print(f"- {r['rig']}: " + "; ".join(extra))
    if any("blender" in r for r in rows):
        print()
        print("| rig | heat s | Blender heat s | same dominant bone | vertices > 0.1 from Blender | median largest weight ours / Blender | bones dominating nowhere ours / Blender |")
        print("|---|---|---|---|---|---|---|")
        for r in rows:
            if "blender" not in r:
                continue
            nd = lambda x: ", ".join(map(str, x)) or "none"  # noqa: E731
            print(f"| {r['rig']} | {r['heat']:.3f} | {r['blender']:.3f} | {100 * r['bl_agree']:.1f} % | {100 * r['bl_far']:.1f} % | "
                  f"{r['bl_med']:.3f} / {r['bl_med_blender']:.3f} | {nd(r['bl_nodom'])} / {nd(r['bl_nodom_blender'])} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
