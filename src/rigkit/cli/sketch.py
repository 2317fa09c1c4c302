"""``rigkit sketch``: replay a sketch session into a rigged model (GLB), with stats and a figure."""

from __future__ import annotations

from rigkit.cli.common import Progress, add_parser, write_json


def register(sub):
    p = add_parser(
        sub,
        "sketch",
        "replay a sketch session (strokes, cuts, merges, skeleton edits, pose) into a rigged GLB",
        "rigkit sketch examples/sketches/session.json -o model.glb --png model.png --json stats.json",
    )
    p.add_argument("session", help="session file (JSON, version 1; see docs/sketch.md)")
    p.add_argument("-o", "--output", required=True, help="output rigged model (.glb)")
    p.add_argument("--png", help="write a figure of the mesh with its skeleton")
    p.add_argument("--json", help="write stats (per-operation times, final counts, iou, laplacian)")
    p.set_defaults(func=run)


def run(args) -> int:
    from rigkit.sketch.session import load_session
    from rigkit.sketch.figure import plot_model

    prog = Progress(["replay", "export"] + (["figure"] if args.png else []), quiet=args.quiet, desc="sketch")
    try:
        with prog.stage("replay"):
            model = load_session(args.session)
        with prog.stage("export"):
            model.to_glb(args.output)
        if args.png:
            with prog.stage("figure"):
                plot_model(args.png, model)
    finally:
        prog.close()
    if args.json:
        write_json(args.json, model.stats())
    return 0
