"""Write a tiny face-rig example (toy generic rig, a synthetic actor and 8 scans) for ``rigkit face``.

Usage::

    python examples/face/make_toy.py /tmp/toyface
    rigkit face --generic /tmp/toyface/generic --target /tmp/toyface/actor.obj \\
        --samples /tmp/toyface/scans -o /tmp/toyface/out --json /tmp/toyface/stats.json
"""

import sys
from pathlib import Path

from rigkit.core.mesh import Mesh
from rigkit.face.synthetic import make_synthetic_actor, make_toy_generic
from rigkit.io import write_mesh


def main(out):
    out = Path(out)
    (out / "generic").mkdir(parents=True, exist_ok=True)
    (out / "scans").mkdir(exist_ok=True)
    a = make_synthetic_actor(make_toy_generic(), seed=3, n_scans=8, n_holdout=0, active=3)
    g = a.generic
    mesh = Mesh(g.neutral, g.F, g.polygons, g.face_polygon)
    write_mesh(out / "generic" / "neutral.obj", mesh)
    for name, d in zip(g.names, g.deltas):
        write_mesh(out / "generic" / f"{name}.obj", mesh, g.neutral + d)
    write_mesh(out / "actor.obj", mesh, a.neutral)
    for j, s in enumerate(a.scans):
        write_mesh(out / "scans" / f"scan{j:02d}.obj", mesh, s)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "toyface")
