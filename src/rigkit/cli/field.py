"""``rigkit field``: rig-guided PolyVector directional field of a mesh."""

from __future__ import annotations

from pathlib import Path

from rigkit.cli.common import Progress, add_parser, add_settings, check_output_folder, write_json
from rigkit.core.errors import InputError
from rigkit.core.rig import check_weights
from rigkit.io import read_dmat, read_mesh, read_tgf
from rigkit.io.settings import load_params


def register(sub):
    p = add_parser(
        sub,
        "field",
        "Rig-guided 4-direction (PolyVector) field: Directional raw field, singularities, weights, figures.",
        "rigkit field ../shared/data/rigs/arm/arm.obj ../shared/data/rigs/arm/arm.tgf "
        "--weights ../shared/data/rigs/arm/arm-weights.dmat -o out/arm-field --png --json out/arm-field.json",
    )
    p.add_argument("mesh", help="closed triangle mesh (OBJ, OFF, PLY, STL, MEDIT .mesh)")
    p.add_argument("rig", help="skeleton (libigl TGF)")
    w = p.add_mutually_exclusive_group()
    w.add_argument("--weights", metavar="W.dmat", help="skinning weights, one column per bone (DMAT)")
    w.add_argument("--skinning", choices=("bbw", "heat"), default=None,
                   help="weights method, when no --weights are given (default: bbw)")
    p.add_argument("-o", "--output", required=True, metavar="OUTDIR", help="folder for the outputs")
    p.add_argument("--preset", choices=("default", "alignment", "smoothness", "orthogonality"),
                   help="energy weights: thesis default (0.65/0.2/0.15) or one energy dominant (0.999)")
    add_settings(p, "FieldParams (lambda_align, lambda_smooth, lambda_orth)")
    p.add_argument("--lambda-align", type=float, metavar="A", help="weight of the alignment energy")
    p.add_argument("--lambda-smooth", type=float, metavar="S", help="weight of the smoothness energy")
    p.add_argument("--lambda-orth", type=float, metavar="O", help="weight of the orthogonality energy")
    p.add_argument("--png", action="store_true", help="also write rig.png, confidence.png and field.png")
    p.add_argument("--json", metavar="STATS.json", help="write statistics")
    p.set_defaults(func=run)


def run(args) -> int:
    # Deferred imports: the field pipeline (and the skinning methods it calls) load only when the command runs, so that
    # `rigkit --help` takes 0.3 s, not the 0.95 s it takes with every system imported at module level
    from rigkit.field import FieldParams, compute_rig_field, write_field_outputs  # deferred, see above

    out = Path(args.output)
    check_output_folder(out)
    if args.preset and args.settings:
        raise InputError("give either --preset or --settings, not both", "--settings")
    prog = Progress(["read", "weights and field", "figures and output"], args.quiet, desc="field")
    try:
        with prog.step("read"):
            params = load_params(FieldParams, args.settings, base=FieldParams.preset(args.preset or "default"),
                                 lambda_align=args.lambda_align, lambda_smooth=args.lambda_smooth,
                                 lambda_orth=args.lambda_orth)
            mesh = read_mesh(args.mesh)
            skel = read_tgf(args.rig)
            W = None
            if args.weights:
                W = check_weights(read_dmat(args.weights), mesh.n_vertices, skel.n_bones, args.weights)
        with prog.step("weights and field"):
            res = compute_rig_field(mesh, skel, W=W, skinning=args.skinning or "bbw", params=params, progress=prog)
        with prog.step("figures and output"):
            figures = None
            if args.png:
                from rigkit.viz.field import field_figures  # deferred: matplotlib loads only with --png

                figures = field_figures(res)
            written = write_field_outputs(out, res, figures=figures)
            if args.json:
                write_json(args.json, res.to_dict())
    finally:
        prog.close()
    if not args.quiet:
        st = res.to_dict()
        print(
            f"{out}: {st['faces']} faces, {st['bones']} bones, {st['singularities']} singularities "
            f"(index sum {st['singularity_index_sum']:g}), field {st['time_field_s']:.2f} s, "
            f"weights ({st['weights']}) {st['time_weights_s']:.2f} s, energy {st['energy_total']:.3e}"
            + ("" if st["alignment_active"] else "; no alignment (zero confidence), smoothest field")
        )
        for p in written:
            print(f"  wrote {p}")
    return 0
