"""Quad-mesher settings compared in one run: shape relaxation, local density or the valence clean-up (``--study``).

For each mesh and quad count, with the rig field alone and with sample poses
about the measure's bend axes (bench/quad.py's "+ poses"): quads, irregular
vertices, mean corner deviation, smallest scaled Jacobian, inverted quads,
Hausdorff distance, time and bench/quad.py's joint measure (DQS, 75-degree
bends, the input's weights interpolated)::

    .venv/bin/python bench/quad_settings.py --study relax --only arm creature armadillo --counts 5000
    .venv/bin/python bench/quad_settings.py --study thin_parts --counts 2500 5000
    .venv/bin/python bench/quad_settings.py --study valence_cleanup --only arm creature --pure-quad tjoin
    .venv/bin/python bench/quad_settings.py --study strain_smoothing --counts 2500 5000

``relax``: off, squares only, turned 0.5, 0.75 and fully onto the field in
the joints' blend zones (``QuadParams.relax`` / ``relax_align``; the zone from
the input's weights, as ``rigkit quad`` does). ``thin_parts``: a uniform
lattice (0) against the default 2.4 (``QuadParams.thin_parts``).
``valence_cleanup``: the edge-rotation clean-up off (the default) and at
``--rounds`` rounds. ``strain_smoothing``: the poses' crosses used exactly
(0), diffused over half a lattice cell and over one (the default); the rig
field's rows do not use it.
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

def studies(rounds: int) -> dict:
    """The settings each study compares, as QuadParams keywords."""
    r = QuadParams().relax
    return {
        "relax": {"off": dict(relax=0, relax_align=0.0), "squares only": dict(relax=r, relax_align=0.0),
                  "align 0.5": dict(relax=r, relax_align=0.5), "align 0.75": dict(relax=r, relax_align=0.75),
                  "align 1": dict(relax=r, relax_align=1.0)},
        "thin_parts": {"uniform (0)": dict(thin_parts=0.0), "2.4 (default)": dict(thin_parts=2.4)},
        "strain_smoothing": {"0": dict(strain_smoothing=0.0), "0.5": dict(strain_smoothing=0.5),
                             "1 (default)": dict(strain_smoothing=1.0)},
        "valence_cleanup": {"off (default)": dict(valence_cleanup=0), f"{rounds} rounds": dict(valence_cleanup=rounds)},
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--study", choices=sorted(studies(0)), default="relax")
    ap.add_argument("--rounds", type=int, default=20, help="clean-up rounds of --study valence_cleanup")
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--counts", nargs="*", type=int, default=[5000])
    ap.add_argument("--pure-quad", default="split", choices=["split", "tjoin"])
    args = ap.parse_args(argv)
    print(f"| mesh | asked | field | {args.study} | quads | irregular | corner dev ° | SJ min | inverted | Hausdorff % | time s | DQS Δ° |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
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
                if args.study == "strain_smoothing" and raw is field.raw:
                    continue  # the rig field alone is not smoothed
                for how, setting in studies(args.rounds)[args.study].items():
                    params = QuadParams(faces=count, pure_quad=args.pure_quad, **setting)
                    params = params if raw is field.raw else params.with_poses()  # as rig_quad_mesh does
                    dt, st, d = measured_quad_mesh(mesh, raw, params, W, skel, measure)
                    dqs = d["dqs"]
                    print(f"| {name} | {count} | {label} | {how} | {st['quads']} | {st['irregular']} | {st['angle_dev']:.2f} | "
                          f"{st['sj_min']:.2f} | {st['inverted']} | {st['hausdorff_pct']:.2f} | {dt:.1f} | {dqs:.2f} |",
                          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
