"""``rigkit demo``: run every system on the bundled example data.

Each step is an ordinary rigkit command on files under ``examples/``, so the
demo doubles as a tour: the commands it runs are printed and can be copied.
"""

from __future__ import annotations

import runpy
import shlex
import time
from pathlib import Path

from rigkit.cli.common import add_parser
from rigkit.core.errors import InputError

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def steps(out: Path) -> list[tuple[str, list[str]]]:
    ex = EXAMPLES
    s = [
        (
            "skin the example creature (BBW) and pose it",
            ["skin", f"{ex}/creature.obj", f"{ex}/creature.tgf", "-o", f"{out}/creature.glb", "--method", "bbw",
             "--weights-out", f"{out}/creature-weights.dmat", "--pose", f"{ex}/creature-pose.dmat",
             "--posed-out", f"{out}/creature-posed.obj", "--png", f"{out}/creature.png",
             "--json", f"{out}/creature-skin.json"],
        ),
    ]
    if (Path(__file__).parent / "field.py").exists():
        s.append((
            "rig-guided PolyVector field on the creature",
            ["field", f"{ex}/creature.obj", f"{ex}/creature.tgf", "--weights", f"{out}/creature-weights.dmat",
             "-o", f"{out}/field", "--png", "--json", f"{out}/field/stats.json"],
        ))
    session = ex / "sketches" / "session.json"
    if (Path(__file__).parent / "sketch.py").exists() and session.exists():
        s.append((
            "replay a sketch session (RigMesh)",
            ["sketch", str(session), "-o", f"{out}/sketch.glb", "--png", f"{out}/sketch.png",
             "--json", f"{out}/sketch.json"],
        ))
    if (Path(__file__).parent / "face.py").exists() and (ex / "face" / "make_toy.py").exists():
        face = out / "face"
        s.append((
            "personalised facial rig from a toy generic rig, an actor and 8 scans",
            ["face", "--generic", f"{face}/input/generic", "--target", f"{face}/input/actor.obj",
             "--samples", f"{face}/input/scans", "-o", f"{face}/rig", "--png", f"{face}/face.png", "--json", f"{face}/stats.json"],
        ))
    return s


def prepare(out: Path) -> None:
    """Inputs that are generated rather than stored: the toy face rig and its scans."""
    maker = EXAMPLES / "face" / "make_toy.py"
    if maker.exists():
        runpy.run_path(str(maker))["main"](out / "face" / "input")


def register(sub):
    p = add_parser(sub, "demo", "Run every rigkit system on the bundled example data.", "rigkit demo -o out/demo")
    p.add_argument("-o", "--output", default="out/demo", help="output folder (default: out/demo)")
    p.set_defaults(func=run)


def run(args) -> int:
    from rigkit.cli.main import main

    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    prepare(out)
    for title, argv in steps(out):
        if args.quiet:
            argv = argv + ["--quiet"]
        print(f"\n== {title}\n$ rigkit {shlex.join(argv)}", flush=True)
        t = time.perf_counter()
        code = main(argv)
        if code:
            raise InputError(f"demo step failed with exit status {code}: rigkit {argv[0]}")
        print(f"   ({time.perf_counter() - t:.1f} s)")
    print(f"\ndemo outputs in {out}/")
    return 0
