"""Edge-rotation valence clean-up (``QuadParams.valence_cleanup``) off and on, in one run.

For each mesh and quad count: irregular vertices, mean corner deviation,
smallest scaled Jacobian, inverted quads, time, and bench/quad.py's joint
measure (DQS, 75-degree bends, the input's weights interpolated), with the
clean-up off (0 rounds) and on (``--rounds``), the rig field alone::

    .venv/bin/python bench/quad_cleanup.py --only arm --counts 2500 5000 --pure-quad split
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # bench/quad.py's measures

from quad import cases, joint_poses, measured_quad_mesh  # noqa: E402

from rigkit.field import compute_rig_field  # noqa: E402
from rigkit.field.quad import QuadParams  # noqa: E402
from rigkit.io import read_dmat, read_mesh, read_tgf  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--counts", nargs="*", type=int, default=[2500, 5000])
    ap.add_argument("--rounds", type=int, default=20)
    ap.add_argument("--pure-quad", nargs="*", default=["split"], choices=["split", "tjoin"])
    args = ap.parse_args(argv)
    print("| mesh | asked | pure_quad | cleanup | quads | irregular | corner dev ° | SJ min | inverted | time s | DQS Δ° |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, (mp, rp, wp) in cases(args.only).items():
        mesh, skel = read_mesh(mp), read_tgf(rp)
        field = compute_rig_field(mesh, skel, W=read_dmat(wp) if wp else None, skinning="heat")
        poses = {"": joint_poses(skel, field.W)}
        for count in args.counts:
            for how in args.pure_quad:
                for rounds in (0, args.rounds):
                    tm, s, d = measured_quad_mesh(mesh, field.raw, QuadParams(faces=count, pure_quad=how,
                                                                              valence_cleanup=rounds),
                                                  field.W, skel, poses)
                    print(f"| {name} | {count} | {how} | {rounds} | {s['quads']} | {s['irregular']} | "
                          f"{s['angle_dev']:.2f} | {s['sj_min']:.2f} | {s['inverted']} | {tm:.1f} | {d['dqs']:.2f} |",
                          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
