"""``rigkit sketch``: replay a sketch session into a rigged model (GLB), with stats and a figure."""

from __future__ import annotations

from rigkit.cli.common import Progress, add_parser, add_settings, write_json
from rigkit.io.atomic import OutputSet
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
    p.add_argument("--posed", action="store_true",
                   help="bake the session's final pose into the GLB (default: rest pose, with the keys as an animation)")
    p.add_argument("--obj", help="also write the mesh in the session's final pose as OBJ")
    p.add_argument("--png", help="write a figure of the mesh with its skeleton")
    p.add_argument("--json", help="write stats (per-operation times, final counts, iou, laplacian)")
    p.set_defaults(func=run)


def run(args) -> int:
    # Deferred imports: the sketch system (gpytoolbox, manifold3d) and matplotlib load only when the command runs, so
    # that `rigkit --help` takes 0.3 s, not the 0.95 s it takes with every system imported at module level
    from rigkit.sketch import SketchParams, load_session  # deferred, see above
    from rigkit.viz.sketch import plot_model  # deferred, see above

    outs = OutputSet()  # every output checked before any work, written together at the end (or not at all)
    glb = outs.add(args.output, "-o", suffixes=(".glb",))
    obj = outs.add(args.obj, "--obj", suffixes=(".obj",)) if args.obj else None
    png = outs.add(args.png, "--png", suffixes=(".png",)) if args.png else None
    stats = outs.add(args.json, "--json", suffixes=(".json",)) if args.json else None
    outs.check_inputs(args.session, args.settings)
    prog = Progress(["replay", "export"] + (["figure"] if png else []), quiet=args.quiet, desc="sketch")
    with outs:
        try:
            with prog.step("replay"):
                params = load_params(SketchParams, args.settings)
                model = load_session(args.session, params, progress=prog)
            with prog.step("export"):
                model.to_glb(outs.stage(glb), posed=args.posed)
                if obj is not None:
                    model.to_obj(outs.stage(obj))
            if png is not None:
                with prog.step("figure"):
                    plot_model(outs.stage(png), model)
            if stats is not None:
                write_json(outs.stage(stats), model.stats())
            outs.commit()
        finally:
            prog.close()
    return 0
