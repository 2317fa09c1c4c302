"""``rigkit quad``: rig-guided pure-quad remeshing (the quad mesh the field exists for)."""

from __future__ import annotations

import contextlib

from rigkit.cli.common import Progress, add_parser, add_settings, write_json
from rigkit.core.errors import InputError
from rigkit.core.rig import check_weights
from rigkit.io import read_dmat, read_mesh, read_tgf, write_mesh
from rigkit.io.atomic import OutputSet, write_bytes_atomic
from rigkit.io.settings import load_params


def register(sub):
    p = add_parser(
        sub,
        "quad",
        "Pure-quad, closed, manifold remesh whose quads follow the rig-guided field (OBJ quads, skinned GLB).",
        "rigkit quad ../shared/data/rigs/arm/arm.obj ../shared/data/rigs/arm/arm.tgf "
        "--weights ../shared/data/rigs/arm/arm-weights.dmat --faces 5000 -o out/arm-quad.obj "
        "--glb out/arm-quad.glb --png --json out/arm-quad.json",
    )
    p.add_argument("mesh", help="closed triangle mesh of one piece (OBJ, OFF, PLY, STL)")
    p.add_argument("rig", help="skeleton (libigl TGF)")
    w = p.add_mutually_exclusive_group()
    w.add_argument("--weights", metavar="W.dmat", help="skinning weights of MESH for the field (DMAT)")
    p.add_argument("--skinning", choices=("bbw", "heat"), default="bbw",
                   help="weights method for the field (without --weights) and for --glb (default: bbw)")
    w.add_argument("--field", metavar="FIELD.rawfield",
                   help="use this field (Directional raw field, as `rigkit field` writes it) instead of computing it")
    p.add_argument("-o", "--output", required=True, metavar="OUT.obj", help="the quad mesh (OBJ keeps the quads)")
    n = p.add_mutually_exclusive_group()
    n.add_argument("--faces", type=int, metavar="N", help="target number of quads (default 5000; result within 5%%)")
    n.add_argument("--edge-length", type=float, metavar="L", help="target quad edge length instead of a count")
    p.add_argument("--pose", action="append", metavar="POSE.dmat",
                   help="a sample pose (DMAT, 4 values per bone) the mesh will be animated with; repeat it. Near "
                        "the joints the quads then follow the directions in which the skin stretches under these "
                        "poses (blended with the rig field)")
    p.add_argument("--bend-poses", type=float, metavar="DEG",
                   help="when the animation's poses are not known: sample poses bending every main joint by +-DEG "
                        "about two axes across its bone (e.g. 60), with or instead of --pose")
    add_settings(p, "QuadParams (faces, edge_length, tolerance, calibration_steps, iterations, smoothing, "
                    "strain_kappa)")
    p.add_argument("--glb", metavar="OUT.glb", help="also write the quad mesh skinned (weights computed on it)")
    p.add_argument("--png", action="store_true", help="also write OUT.png, a figure of the quads")
    p.add_argument("--json", metavar="STATS.json", help="write statistics")
    p.set_defaults(func=run)


def run(args) -> int:
    # Deferred imports: the field and quad pipelines load only when the command runs (`rigkit --help` stays fast)
    from rigkit.field.quad import QuadParams, rig_quad_mesh  # deferred, see above
    from rigkit.io.directional import read_rawfield  # deferred, see above
    from rigkit.skinning.deform import read_pose  # deferred, see above

    if not str(args.output).lower().endswith(".obj"):
        raise InputError("the quad mesh is written as OBJ (the format that keeps quads): give OUT.obj", args.output)
    outs = OutputSet()  # every output checked before any work, written together at the end (or not at all)
    obj = outs.add(args.output, "-o", suffixes=(".obj",))
    glb = outs.add(args.glb, "--glb", suffixes=(".glb",)) if args.glb else None
    png = outs.add(str(args.output)[:-4] + ".png", "--png", suffixes=(".png",)) if args.png else None
    json_out = outs.add(args.json, "--json", suffixes=(".json",)) if args.json else None
    outs.check_inputs(args.mesh, args.rig, args.weights, args.field, args.settings, *(args.pose or []))
    prog = Progress(["read", "field and quads", "output"], args.quiet, desc="quad")
    with outs, contextlib.closing(prog):
        with prog.step("read"):
            base = QuadParams()
            if args.edge_length is not None:
                base = base.replace(faces=0, edge_length=args.edge_length)
            params = load_params(QuadParams, args.settings, base=base, faces=args.faces)
            mesh = read_mesh(args.mesh)
            skel = read_tgf(args.rig)
            W = raw = None
            if args.weights:
                W = check_weights(read_dmat(args.weights), mesh.n_vertices, skel.n_bones, args.weights)
            if args.field:
                raw = read_rawfield(args.field)
            poses = [read_pose(p, skel.n_bones) for p in args.pose or []]
            if args.bend_poses is not None and not 0 < args.bend_poses <= 180:
                raise InputError(f"--bend-poses must be an angle in (0, 180] degrees, got {args.bend_poses:g}",
                                 "--bend-poses")
        with prog.step("field and quads"):
            res = rig_quad_mesh(mesh, skel, raw=raw, W=W, skinning=args.skinning, params=params,
                                field_source=args.field, skin_result=bool(args.glb), poses=poses or None,
                                bend_deg=args.bend_poses, progress=prog)
        with prog.step("output"):
            qmesh = res.quad.mesh()
            write_mesh(outs.stage(obj), qmesh)
            written = [obj]
            if glb is not None:
                from rigkit.io.gltf import write_glb  # deferred: pygltflib loads only with --glb

                write_glb(outs.stage(glb), qmesh, skeleton=skel, W=res.W)
                written.append(glb)
            if png is not None:
                from rigkit.viz.quad import quad_figure  # deferred: matplotlib loads only with --png

                write_bytes_atomic(outs.stage(png), quad_figure(res.quad.V, res.quad.QF, title=f"{len(res.quad.QF)} quads"))
                written.append(png)
            if json_out is not None:
                write_json(outs.stage(json_out), res.to_dict())
                written.append(json_out)
            outs.commit()
    if not args.quiet:
        st = res.quad.stats
        print(f"{args.output}: {st['quads']} quads (target {params.faces or 'by edge length'}), "
              f"{st['irregular_vertices']} irregular vertices, {st['inverted_quads']} inverted, "
              f"closed manifold: {st['closed_manifold']}, angle deviation {st['angle_deviation_mean_deg']:.2f} deg, "
              f"Hausdorff {100 * st['hausdorff_rel']:.2f} % of the diagonal, {res.timings['total']:.1f} s")
        for p in written:
            print(f"  wrote {p}")
    return 0
