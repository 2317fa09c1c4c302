"""Shape relaxation (``QuadParams.relax`` / ``relax_align``) off, squares only, and turned onto the field, in one run.

For each mesh and quad count, with the rig field alone and with sample poses
about the measure's bend axes (bench/quad.py's "+ poses"): mean corner
deviation, smallest scaled Jacobian, inverted quads, Hausdorff distance, time
and bench/quad.py's joint measure (DQS, 75-degree bends, the input's weights
interpolated)::

    .venv/bin/python bench/quad_relax.py --only arm creature armadillo --counts 5000
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # bench/quad.py's measures

from quad import SAMPLE_DEG, cases, joint_poses, measured_quad_mesh  # noqa: E402

from rigkit.field import compute_rig_field  # noqa: E402
from rigkit.field.quad import QuadParams  # noqa: E402
from rigkit.field.quad.strain import blend_with_field, strain_crosses  # noqa: E402
from rigkit.io import read_dmat, read_mesh, read_tgf  # noqa: E402

SETTINGS = {"off": (0, 0.0), "squares only": (30, 0.0), "align 0.5 (default)": (30, 0.5), "align 1": (30, 1.0)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--counts", nargs="*", type=int, default=[5000])
    ap.add_argument("--pure-quad", default="split", choices=["split", "tjoin"])
    args = ap.parse_args(argv)
    print("| mesh | asked | field | relaxation | quads | corner dev ° | SJ min | inverted | Hausdorff % | time s | DQS Δ° |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, (mp, rp, wp) in cases(args.only).items():
        mesh, skel = read_mesh(mp), read_tgf(rp)
        field = compute_rig_field(mesh, skel, W=read_dmat(wp) if wp else None, skinning="heat")
        W = field.W
        measure = {"": joint_poses(skel, W)}
        sample = [Q for _, Q, _ in joint_poses(skel, W, SAMPLE_DEG, signs=(1.0, -1.0))]
        strained, _ = blend_with_field(mesh.V, mesh.F, field.raw, strain_crosses(mesh.V, mesh.F, W, skel, sample),
                                       QuadParams().strain_kappa)
        for count in args.counts:
            for label, raw in (("rig", field.raw), ("+ poses", strained)):
                for how, (relax, align) in SETTINGS.items():
                    params = QuadParams(faces=count, pure_quad=args.pure_quad, relax=relax, relax_align=align)
                    dt, st, d = measured_quad_mesh(mesh, raw, params, W, skel, measure)
                    dqs = d["dqs"]
                    print(f"| {name} | {count} | {label} | {how} | {st['quads']} | {st['angle_dev']:.2f} | "
                          f"{st['sj_min']:.2f} | {st['inverted']} | {st['hausdorff_pct']:.2f} | {dt:.1f} | {dqs:.2f} |",
                          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
