"""Skinning-weight benchmark: bone heat and BBW against naive baselines run in the same process.

Usage::

    .venv/bin/python bench/skinning.py [--quick] [--data DIR] [--skip-armadillo-bbw] [--armadillo-igl]

For each rig it prints vertices, bones, the time of ``heat`` (and of the naive
heat baseline: one ``scipy.sparse.linalg.spsolve`` per bone, no factor
reuse), the time of ``bbw`` with its tetrahedralisation separately, and
libigl's ``igl.bbw`` called as-is on the same tet mesh and boundary
conditions: its time, our speed-up, the largest weight difference and both
partition-of-unity errors. The last output is a markdown table for the README.

``--quick`` runs the hand and the arm only. BBW on the full armadillo (60k
tet vertices, about 3 minutes) can be skipped with ``--skip-armadillo-bbw``.
libigl's bbw runs on it only with ``--armadillo-igl``: it took 1470 s here
(our solver 208 s in the same run).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from rigkit.core.operators import cotmatrix, massmatrix  # noqa: E402
from rigkit.io import read_dmat, read_mesh, read_tgf  # noqa: E402
from rigkit.skinning.bbw import bbw_solve, tetrahedralize_with_bones  # noqa: E402
from rigkit.skinning.heat import heat_weights, visible_nearest_bones  # noqa: E402
from rigkit.skinning.result import normalize_rows  # noqa: E402

RIGS = [
    ("hand", "rigs/hand/hand.mesh", "rigs/hand/hand.tgf", None),
    ("arm", "rigs/arm/arm.obj", "rigs/arm/arm.tgf", "rigs/arm/arm-weights.dmat"),
    ("elephant", "rigs/elephant/elephant.obj", "rigs/elephant/elephant.tgf", None),
    ("cheburashka", "rigs/cheburashka/cheburashka.off", "rigs/cheburashka/cheburashka.tgf", None),
    ("armadillo", "rigs/armadillo/armadillo.obj", "rigs/armadillo/armadillo.tgf", None),
]


def naive_heat(mesh, sk):
    """Bone heat with the same visibility and matrix, but one spsolve per bone."""
    t0 = time.perf_counter()
    V, F = mesh.V, mesh.F
    A, B = sk.C[sk.BE[:, 0]], sk.C[sk.BE[:, 1]]
    attach, dist, _ = visible_nearest_bones(mesh, A, B)
    L = cotmatrix(V, F)
    m = massmatrix(V, F).diagonal()
    MH = m / np.maximum(dist, 1e-6 * mesh.bbox_diagonal) ** 2
    Amat = (-L + sp.diags(MH)).tocsc()
    P = attach / attach.sum(axis=1, keepdims=True)
    W = np.column_stack([spla.spsolve(Amat, MH * P[:, j]) for j in range(sk.n_bones)])
    W, _ = normalize_rows(W, np.argmax(P, 1))
    return W, time.perf_counter() - t0


def fmt(x, spec=".2f"):
    return "—" if x is None else format(x, spec)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="hand and arm only")
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    ap.add_argument("--skip-armadillo-bbw", action="store_true", help="skip BBW on the full armadillo (about 3 minutes)")
    ap.add_argument("--armadillo-igl", action="store_true", help="also run libigl's bbw on the full armadillo (about 25 minutes)")
    ap.add_argument("--no-igl", action="store_true", help="skip libigl's bbw (the slow baseline)")
    args = ap.parse_args(argv)
    import igl

    rigs = RIGS[:2] if args.quick else RIGS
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
        row["heat_diff"] = float(np.abs(Wn - rh.W).max())
        row["heat_pu"] = rh.max_partition_error
        row["unreached"] = rh.unreached_vertices
        if ref:
            R = read_dmat(args.data / ref)
            row["heat_agree"] = float((np.argmax(R, 1) == np.argmax(rh.W, 1)).mean())
        print(f"[{name}] heat {row['heat']:.3f}s (naive {row['heat_naive']:.3f}s)", flush=True)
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
        if ref:
            row["bbw_agree"] = float((np.argmax(R, 1) == np.argmax(Ws, 1)).mean())
        print(f"[{name}] bbw tet {row['tet']:.2f}s ({row['tet_n']} verts) solve {row['bbw_solve']:.2f}s", flush=True)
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
            print(f"[{name}] igl.bbw {row['igl']:.2f}s speed-up {row['speedup']:.1f}x", flush=True)
        rows.append(row)

    print()
    print("| rig | vertices | bones | heat s | naive heat s | heat speed-up | tet s (tet verts) | bbw solve s | igl.bbw s | bbw speed-up | max abs(W - W_igl) | surface PU error ours / igl |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        tet = f"{r['tet']:.2f} ({r['tet_n']})" if "tet" in r else "—"
        pu = f"{r['bbw_pu']:.0e} / {r['igl_pu']:.0e}" if "igl_pu" in r else (f"{r['bbw_pu']:.0e} / —" if "bbw_pu" in r else "—")
        print(
            f"| {r['rig']} | {r['n']} | {r['b']} | {r['heat']:.3f} | {r['heat_naive']:.3f} | "
            f"{r['heat_naive'] / r['heat']:.1f}x | {tet} | {fmt(r.get('bbw_solve'))} | {fmt(r.get('igl'))} | "
            f"{fmt(r.get('speedup'), '.1f') + 'x' if 'speedup' in r else '—'} | {fmt(r.get('diff_raw'), '.1e')} | {pu} |"
        )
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
        print(f"- {r['rig']}: " + "; ".join(extra))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
