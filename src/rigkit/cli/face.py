"""``rigkit face``: a per-actor blendshape rig from a generic rig, the actor's neutral and scans."""

from __future__ import annotations

import contextlib

import numpy as np

from rigkit.cli.common import Progress, add_parser, add_settings, write_json
from rigkit.core.errors import InputError
from rigkit.io import write_mesh
from rigkit.io.atomic import OutputSet
from rigkit.io.settings import load_params

FORMATS = """\
file formats:
  --generic DIR        neutral.obj + one OBJ per blendshape (the file stem is the name);
                       OBJs named as combos in --combos are the generic combo shapes
  --samples DIR        one OBJ per scan, same vertices and faces, any head pose
  --stationary-mask,   JSON list of 0-based vertex indices ([12, 13, 99]) or a text
  --rigid-mask FILE    file of whitespace/comma separated 0-based indices (# comments)
  --weights-init FILE  JSON {"scan": {"shape": weight in [0, 1]}} (scan = OBJ stem); by
                       default a scan listed there uses only the shapes listed for it
                       (exclusive_guesses), e.g. the expression the actor was asked for
  --combos FILE        JSON {"comboName": ["shapeA", "shapeB", ...]}
  --keep FILE          JSON list or text file (one per line) of shapes not to optimise
  --settings FILE      TOML or JSON with any FaceParams key: iterations, beta, beta_min,
                       beta_max, n_betas, cv_folds, untested_shapes, beta_untested,
                       noise_shrink, kappa, theta, sparseness, closeness, closeness_final,
                       refit_weights, exclusive_guesses, tolerance, rigid_threshold,
                       split_asymmetric, split_width, chunk, weight_solver
outputs (in -o OUTDIR): neutral.obj, <shape>.obj and <combo>.obj (input polygons kept; names must
  be plain file names, distinct ignoring case, not neutral/rig/weights/debug),
  rig.glb (morph targets), weights.json (per scan: weights, rotation R and translation t
  with v_rig = R v_scan + t, residual), debug/iterN/*.obj with --debug
"""


def register(sub):
    p = add_parser(
        sub,
        "face",
        "Build an actor's blendshape rig: deformation transfer, scan alignment and weights, "
        "gradient-space refinement (Example-Based Facial Rigging).",
        "rigkit face --generic generic/ --target actor_neutral.obj --samples scans/ -o out/ "
        "--combos combos.json --json out/stats.json",
    )
    p.epilog = FORMATS + "\n" + p.epilog  # add_parser's formatter keeps the layout
    p.add_argument("--generic", required=True, metavar="DIR", help="generic rig folder (neutral.obj + shapes)")
    p.add_argument("--target", required=True, metavar="NEUTRAL.obj", help="the actor's neutral")
    p.add_argument("--samples", required=True, metavar="DIR", help="folder of scans (OBJ)")
    p.add_argument("-o", "--output", required=True, metavar="OUTDIR", help="output folder")
    add_settings(p, "FaceParams")
    p.add_argument("--keep", metavar="FILE", help="blendshapes not to optimise")
    p.add_argument("--stationary-mask", metavar="FILE", help="vertices that never move")
    p.add_argument("--rigid-mask", metavar="FILE", help="vertices used to align the scans")
    p.add_argument("--weights-init", metavar="FILE", help="initial weight guesses per scan")
    p.add_argument("--combos", metavar="FILE", help="combination shapes to build")
    p.add_argument("--iterations", type=int, metavar="N", help="refinement iterations (overrides --settings)")
    p.add_argument("--debug", action="store_true", help="write the shapes of every iteration as OBJ")
    p.add_argument("--json", metavar="STATS.json", help="write statistics")
    p.add_argument("--png", metavar="FIG.png", help="figure: the shapes refinement changed most, before / after")
    p.set_defaults(func=run)


def run(args) -> int:
    # Deferred imports: the face pipeline (scipy, qpsolvers), the glTF writer (pygltflib, scipy.spatial) and
    # matplotlib load only when the command runs: with every system imported at module level `rigkit --help`
    # takes 0.95 s, not 0.3 s
    from rigkit.face import FaceParams, build_face_rig, files, split_asymmetric  # deferred, see above
    from rigkit.face.combos import check_combos, check_output_names  # deferred, see above
    from rigkit.face.pipeline import guesses_array  # deferred, see above
    from rigkit.io.gltf import write_glb  # deferred, see above

    outs = OutputSet()  # every output checked before any work, written together at the end (or not at all)
    out = outs.add(args.output, "-o", folder=True)
    png = outs.add(args.png, "--png", suffixes=(".png",)) if args.png else None
    json_out = outs.add(args.json, "--json", suffixes=(".json",)) if args.json else None
    outs.check_inputs(args.generic, args.target, args.samples, args.settings, args.combos, args.weights_init,
                      args.keep, args.stationary_mask, args.rigid_mask)
    prog = Progress(["read", "rig", "write"], args.quiet, desc="face")
    with outs, contextlib.closing(prog):
        stage = outs.stage(out)  # the folder's files are written here, then moved into out together
        with prog.step("read"):
            params = load_params(FaceParams, args.settings, iterations=args.iterations)
            combos = files.read_json(args.combos, "combos") if args.combos else None
            combo_names = list(combos) if isinstance(combos, dict) else []
            generic, combo_shapes = files.read_generic_dir(args.generic, combo_names)
            target = files.read_target(args.target, generic)
            scan_names, scans = files.read_scans(args.samples, generic)
            n = generic.n_vertices
            stationary = files.read_mask(args.stationary_mask, n) if args.stationary_mask else None
            rigid = files.read_mask(args.rigid_mask, n) if args.rigid_mask else None
            guesses = files.read_json(args.weights_init, "weights-init") if args.weights_init else None
            keep = files.read_keep(args.keep) if args.keep else ()
            # every option is checked here, naming its file, before anything is written
            # the names of the rig's shapes (split into halves first with split_asymmetric)
            shape_names = list(split_asymmetric(generic, 1.0).names if params.split_asymmetric else generic.names)
            check_output_names(shape_names, "blendshape", args.generic)
            if combos is not None:
                combos = check_combos(combos, shape_names, args.combos)
            if guesses is not None:
                guesses = guesses_array(guesses, scan_names, shape_names, args.weights_init)
            for k in keep:
                if k not in shape_names and not {k + "_L", k + "_R"} <= set(shape_names):
                    raise InputError(f"unknown blendshape {k!r}", args.keep)
        mesh = target

        def on_iteration(i, deltas, W):  # noqa: ARG001 - the pipeline's callback signature
            d = stage / "debug" / f"iter{i}"
            d.mkdir(parents=True, exist_ok=True)
            for name, delta in zip(shape_names, deltas):
                write_mesh(d / f"{name}.obj", mesh, mesh.V + delta)

        with prog.step("rig"):
            res = build_face_rig(generic, target.V, scans, params, scan_names=scan_names, keep=keep,
                                 stationary=stationary, rigid=rigid, weights_init=guesses, combos=combos,
                                 combo_shapes=combo_shapes, on_iteration=on_iteration if args.debug else None,
                                 progress=prog)
        with prog.step("write"):
            write_mesh(stage / "neutral.obj", mesh, res.rig.neutral)
            for name, delta in zip(res.rig.names, res.rig.deltas):
                write_mesh(stage / f"{name}.obj", mesh, mesh.V + delta)
            for name, delta in zip(res.combo_names, res.combo_deltas):
                write_mesh(stage / f"{name}.obj", mesh, mesh.V + delta)
            write_json(stage / "weights.json", res.weights_dict())
            glb = out / "rig.glb"  # the neutral with one morph target per blendshape, then one per combo
            write_glb(stage / "rig.glb", mesh.with_vertices(res.rig.neutral),
                      morph_deltas=np.concatenate([res.rig.deltas, res.combo_deltas]),
                      morph_names=list(res.rig.names) + list(res.combo_names), name="face")
        if args.png:
            from rigkit.viz.face import plot_face_rig  # deferred with the pipeline, see above

            plot_face_rig(outs.stage(png), res.rig.neutral, mesh.F, res.prior_deltas, res.rig.deltas, res.rig.names)
        stats = res.to_dict()
        stats["glb"] = str(glb)
        if json_out is not None:
            write_json(outs.stage(json_out), stats)
        outs.commit()
    if not args.quiet:
        r = stats["fit_residual_rms"]
        print(f"face: {res.rig.n_shapes} blendshapes, {len(res.combo_names)} combos, {len(scan_names)} scans; "
              f"fit residual {r[0]:.4g} -> {r[-1]:.4g} (RMS) in {res.iterations_run} iterations; wrote {out}")
    return 0

