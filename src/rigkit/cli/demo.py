"""``rigkit demo``: run every system on the example data shipped with rigkit.

Each step is an ordinary rigkit command, so the demo doubles as a tour: the
commands it runs are printed and can be copied. Its inputs are package data
(:mod:`rigkit.datasets.examples`: the creature, its skeleton and pose, a
sketch session) or generated (:func:`rigkit.datasets.face.write_toy_face`), so
the demo works from any folder after ``pip install``.
"""

from __future__ import annotations

import shlex
import time
from pathlib import Path

from rigkit.cli import face, field, quad, sketch, skin
from rigkit.cli.common import add_parser, build_parser, dispatch
from rigkit.core.errors import InputError

#: the commands the demo runs
STEP_COMMANDS = (skin, field, quad, sketch, face)


def steps(out: Path, examples, face_kind: str = "toy") -> list[tuple[str, list[str]]]:
    """The demo's commands as ``(title, argv)``; ``examples(name)`` gives a bundled input's path.

    ``face_kind`` is what :func:`rigkit.datasets.write_demo_face` wrote: ``"ict"`` (a decimated ICT face, a
    capture session with its requested expressions as guesses) or ``"toy"``.
    """
    creature, tgf, pose = (str(examples(n)) for n in ("creature.obj", "creature.tgf", "creature-pose.dmat"))
    face_dir = out / "face"
    return [
        (
            "skin the example creature (BBW) and pose it",
            ["skin", creature, tgf, "-o", f"{out}/creature.glb", "--skinning", "bbw",
             "--weights-out", f"{out}/creature-weights.dmat", "--pose", pose,
             "--posed-out", f"{out}/creature-posed.obj", "--png", f"{out}/creature.png",
             "--json", f"{out}/creature-skin.json"],
        ),
        (
            "rig-guided PolyVector field on the creature",
            ["field", creature, tgf, "--weights", f"{out}/creature-weights.dmat",
             "-o", f"{out}/field", "--png", "--json", f"{out}/field-stats.json"],
        ),
        (
            "a pure-quad mesh of the creature that follows the rig-guided field, skinned",
            ["quad", creature, tgf, "--weights", f"{out}/creature-weights.dmat", "--faces", "2000",
             "-o", f"{out}/creature-quad.obj",
             "--glb", f"{out}/creature-quad.glb", "--png", "--json", f"{out}/creature-quad.json"],
        ),
        (
            "replay a sketch session (RigMesh)",
            ["sketch", str(examples("sketches/session.json")), "-o", f"{out}/sketch.glb", "--png",
             f"{out}/sketch.png", "--json", f"{out}/sketch.json"],
        ),
        (
            "personalised facial rig from the ICT face (decimated), an actor and 24 scans" if face_kind == "ict"
            else "personalised facial rig from a toy generic rig, an actor and 8 scans",
            ["face", "--generic", f"{face_dir}/input/generic", "--target", f"{face_dir}/input/actor.obj",
             "--samples", f"{face_dir}/input/scans", "-o", f"{face_dir}/rig", "--png", f"{face_dir}/face.png",
             "--json", f"{face_dir}/stats.json"]
            + (["--weights-init", f"{face_dir}/input/guesses.json", "--rigid-mask", f"{face_dir}/input/rigid.json"]
               if face_kind == "ict" else []),
        ),
    ]


def register(sub):
    p = add_parser(sub, "demo", "Run every rigkit system on the example data shipped with it.",
                   "rigkit demo -o out/demo")
    p.add_argument("-o", "--output", default="out/demo", help="output folder (default: out/demo)")
    p.set_defaults(func=run)


def run(args) -> int:
    # Deferred imports: rigkit.datasets loads the face system (scipy), which `rigkit --help` does not need
    from rigkit.datasets import example_path, write_demo_face  # deferred, see above

    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    # generated rather than stored: the ICT face decimated (with ../shared) or the toy face, and scans
    _, face_kind = write_demo_face(out / "face" / "input")
    parser = build_parser(STEP_COMMANDS)
    for title, argv in steps(out, example_path, face_kind):
        if args.quiet:
            argv = argv + ["--quiet"]
        print(f"\n== {title}\n$ rigkit {shlex.join(argv)}", flush=True)
        t = time.perf_counter()
        code = dispatch(parser, argv)
        if code:
            raise InputError(f"demo step failed with exit status {code}: rigkit {argv[0]}")
        print(f"   ({time.perf_counter() - t:.1f} s)")
    print(f"\ndemo outputs in {out}/")
    return 0
