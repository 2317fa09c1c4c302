"""Reproduce Table 5.1 of the rig-guided PolyVector thesis with rigkit.

For every mesh of the table that is in ../shared/data: vertices, faces,
joints, bones, weight time, field time (everything after the weights:
normalisation, inside check, confidence, assembly, solve, matching,
singularities, energies), the three energies (unit-cube scale) and the number
of singularities, with the thesis' numbers beside ours where it gives them.
A second table shows how the field time grows with the faces (armadillo
decimated to 5k and 20k faces by libigl's edge-collapse ``igl.decimate``, and
full), as time per 10k faces relative to the 5k mesh.

    .venv/bin/python bench/field_table.py [--weights heat|bbw] [--only NAME ...] [--repeat 3]

Default weights: bone heat (``rigkit.skinning.compute_weights(...,
"heat")``); BBW needs a tet mesh and took minutes on the larger meshes here.
Where a mesh ships its own weights they are not used, so every row has the same
kind of weights. Field times are the best of ``--repeat`` runs (the machine is
shared).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
RIGS = ROOT / "examples" / "rigs"

#: thesis' Table 5.1 numbers we know: name -> (time s, singularities)
THESIS = {
    "armadillo": ("130.6", "160-223"),
    "eight (high rig)": ("4.9", "16"),
    "eight (low rig)": ("4.9", "32"),
}


def rows():
    """(name, mesh path, rig path, decimate-to faces or None)."""
    arm = (DATA / "rigs/armadillo/armadillo.obj", DATA / "rigs/armadillo/armadillo.tgf")
    return [
        ("armadillo 5k", *arm, 5000),
        ("armadillo 20k", *arm, 20000),
        ("armadillo", *arm, None),
        ("bumpy-cube", DATA / "meshes/polyvector/bumpy-cube.obj", RIGS / "bumpy-cube.tgf", None),
        ("eight (high rig)", DATA / "meshes/polyvector/eight.off", RIGS / "eight-high.tgf", None),
        ("eight (low rig)", DATA / "meshes/polyvector/eight.off", RIGS / "eight-low.tgf", None),
        ("horsers", DATA / "meshes/polyvector/horsers.off", RIGS / "horsers.tgf", None),
        ("hand", DATA / "rigs/hand/hand.mesh", DATA / "rigs/hand/hand.tgf", None),
        ("bunny", DATA / "meshes/tet/bunny.off", RIGS / "bunny.tgf", None),
        ("rocker-arm2500", DATA / "meshes/polyvector/rocker-arm2500.obj", RIGS / "rocker-arm2500.tgf", None),
        ("teddy", DATA / "meshes/polyvector/teddy.off", RIGS / "teddy.tgf", None),
    ]


def decimate(mesh, faces):
    """Deterministic edge-collapse decimation (libigl) to about ``faces`` triangles."""
    import igl

    from rigkit.core import Mesh

    U, G, _, _ = igl.decimate(np.asfortranarray(mesh.V), np.asfortranarray(mesh.F.astype(np.int32)), faces)
    used = np.unique(G)
    remap = np.full(U.shape[0], -1)
    remap[used] = np.arange(used.size)
    return Mesh(U[used], remap[G], source=f"{mesh.source} decimated to {faces}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--weights", choices=("heat", "bbw"), default="heat")
    ap.add_argument("--only", nargs="*", help="row names to run (substring match)")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT / "src"))
    from rigkit.field import rig_field
    from rigkit.io import read_mesh, read_tgf
    from rigkit.skinning import compute_weights

    out = []
    for name, mpath, rpath, dec in rows():
        if args.only and not any(o in name for o in args.only):
            continue
        mesh = read_mesh(mpath)
        if dec:
            mesh = decimate(mesh, dec)
        sk = read_tgf(rpath)
        t = time.perf_counter()
        W = compute_weights(mesh, sk, args.weights).W
        tw = time.perf_counter() - t
        best = None
        for _ in range(args.repeat):
            res = rig_field(mesh, sk, W)
            if best is None or res.time_field_s < best.time_field_s:
                best = res
        r = best
        out.append((name, mesh.n_vertices, mesh.n_faces, sk.n_joints, sk.n_bones, tw, r.time_field_s, r.energies,
                    r.sings.count, r.sings.index_sum, mesh.euler_characteristic, r.timings))
        print(f"# {name}: field {r.time_field_s:.2f} s ({', '.join(f'{k} {v:.2f}' for k, v in r.timings.items())})",
              flush=True)

    print(f"\nweights: {args.weights} (rigkit.skinning); energies in the unit-cube scale; field time = best of "
          f"{args.repeat}\n")
    print("| mesh | V | F | joints | bones | time weights (s) | time field (s) | thesis time (s) | E align | "
          "E smooth | E orth | singularities | thesis singularities | index sum = χ |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, nv, nf, nj, nb, tw, tf, E, ns, isum, chi, _ in out:
        th = THESIS.get(name, ("-", "-"))
        print(f"| {name} | {nv} | {nf} | {nj} | {nb} | {tw:.2f} | {tf:.2f} | {th[0]} | {E['alignment']:.3e} | "
              f"{E['smoothness']:.3e} | {E['orthogonality']:.3e} | {ns} | {th[1]} | {isum:g} = {chi} |")
    arm = [o for o in out if o[0].startswith("armadillo")]
    if len(arm) > 1:
        base = arm[0][6] / arm[0][2]
        print("\n| armadillo | F | time field (s) | s per 10k faces | ratio to 5k |")
        print("|---|---|---|---|---|")
        for name, nv, nf, *_rest in arm:
            tf = _rest[3]
            print(f"| {name} | {nf} | {tf:.2f} | {1e4 * tf / nf:.3f} | {(tf / nf) / base:.2f} |")


if __name__ == "__main__":
    main()
