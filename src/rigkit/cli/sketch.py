"""``rigkit sketch``: replay a sketch session into a rigged model (GLB), with stats and a figure."""

from __future__ import annotations

from rigkit.cli.common import Progress, add_parser, add_settings, write_json
from rigkit.io.settings import load_params


def register(sub):
    p = add_parser(
        sub,
        "sketch",
        "replay a sketch session (strokes, cuts, merges, skeleton edits, pose) into a rigged GLB",
        "rigkit sketch examples/sketches/session.json -o model.glb --png model.png --json stats.json",
    )
    p.add_argument("session", help="session file (JSON, version 1; see docs/sketch.md)")
    p.add_argument("-o", "--output", required=True, help="output rigged model (.glb)")
    add_settings(p, "SketchParams")
    p.add_argument("--png", help="write a figure of the mesh with its skeleton")
    p.add_argument("--json", help="write stats (per-operation times, final counts, iou, laplacian)")
    p.set_defaults(func=run)


def run(args) -> int:
    # Deferred imports: the sketch system (gpytoolbox, manifold3d) and matplotlib load only when the command runs, so
    # that `rigkit --help` takes 0.3 s, not the 0.95 s it takes with every system imported at module level
    from rigkit.sketch import SketchParams, load_session  # deferred, see above
    from rigkit.viz.sketch import plot_model  # deferred, see above

    prog = Progress(["replay", "export"] + (["figure"] if args.png else []), quiet=args.quiet, desc="sketch")
    try:
        with prog.step("replay"):
            params = load_params(SketchParams, args.settings)
            model = load_session(args.session, params, progress=prog)
        with prog.step("export"):
            model.to_glb(args.output)
        if args.png:
            with prog.step("figure"):
                plot_model(args.png, model)
    finally:
        prog.close()
    if args.json:
        write_json(args.json, model.stats())
    return 0
