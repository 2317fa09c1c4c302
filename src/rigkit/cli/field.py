"""``rigkit field``: rig-guided PolyVector directional field of a mesh."""

from __future__ import annotations


import numpy as np

from rigkit.cli.common import Progress, add_parser, add_settings, write_json
from rigkit.core.errors import InputError
from rigkit.core.rig import check_weights
from rigkit.io import read_dmat, read_mesh, read_tgf
from rigkit.io.atomic import OutputSet
from rigkit.io.settings import load_params

#: how far given skinning weights may stray from [0, 1] and from rows summing to 1 (BBW's solver tolerance)
WEIGHT_TOLERANCE = 1e-3


def check_partition_of_unity(W: np.ndarray, source) -> np.ndarray:
    """``W`` if its entries are in [0, 1] and its rows sum to 1 (within :data:`WEIGHT_TOLERANCE`), else InputError."""
    tol = WEIGHT_TOLERANCE
    lo, hi = float(W.min()), float(W.max())
    if lo < -tol or hi > 1 + tol:
        raise InputError(f"skinning weights must be in [0, 1]; these range over [{lo:.3g}, {hi:.3g}]", source)
    sums = W.sum(axis=1)
    bad = np.abs(sums - 1.0) > tol
    if bad.any():
        k = int(np.argmax(bad))
        raise InputError(f"skinning weights must sum to 1 at every vertex; vertex {k} sums to {sums[k]:.3g} "
                         f"({int(bad.sum())} vertices do not)", source)
    return W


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

    if args.preset and args.settings:
        raise InputError("give either --preset or --settings, not both", "--settings")
    outs = OutputSet()  # every output checked before any work, written together at the end (or not at all)
    out = outs.add(args.output, "-o", folder=True)
    json_out = outs.add(args.json, "--json", suffixes=(".json",)) if args.json else None
    outs.check_inputs(args.mesh, args.rig, args.weights, args.settings)
    prog = Progress(["read", "weights and field", "figures and output"], args.quiet, desc="field")
    with outs:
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
                    W = check_partition_of_unity(W, args.weights)
            with prog.step("weights and field"):
                res = compute_rig_field(mesh, skel, W=W, skinning=args.skinning or "bbw", params=params,
                                        progress=prog)
            with prog.step("figures and output"):
                figures = None
                if args.png:
                    from rigkit.viz.field import field_figures  # deferred: matplotlib loads only with --png

                    figures = field_figures(res)
                write_field_outputs(outs.stage(out), res, figures=figures)
                if json_out is not None:
                    write_json(outs.stage(json_out), res.to_dict())
                written = outs.commit()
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
