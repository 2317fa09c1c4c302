"""``rigkit skin``: skinning weights for a mesh and a skeleton, GLB export, posing."""

from __future__ import annotations

import contextlib
import time
from pathlib import Path

from rigkit.cli.common import Progress, add_parser, write_json
from rigkit.core.errors import InputError
from rigkit.core.rig import Rig
from rigkit.io import read_mesh, read_tgf, write_dmat, write_mesh
from rigkit.io.atomic import OutputSet
from rigkit.io.meshes import WRITE_SUFFIXES
from rigkit.io.settings import load_params


def register(sub):
    p = add_parser(
        sub,
        "skin",
        "Compute skinning weights (BBW or bone heat) and export a skinned GLB.",
        "rigkit skin examples/creature.obj examples/creature.tgf -o out/creature.glb --skinning heat "
        "--pose examples/creature-pose.dmat --posed-out out/posed.obj --png out/creature.png --json out/stats.json",
    )
    p.add_argument("mesh", help="closed triangle mesh (OBJ, OFF, PLY, STL, MEDIT .mesh)")
    p.add_argument("rig", help="skeleton (libigl TGF)")
    p.add_argument("-o", "--output", required=True, help="skinned glTF binary (.glb) to write")
    # --method: the flag's earlier name, still accepted (scripts and batch manifests use it)
    p.add_argument("--skinning", "--method", dest="method", choices=("bbw", "heat"), default="bbw",
                   help="weights method (default: bbw); --method is the same flag")
    p.add_argument("--weights-out", metavar="W.dmat", help="also write the weights as DMAT")
    p.add_argument("--pose", metavar="POSE.dmat", help="per-bone quaternions (x y z w), libigl layout")
    p.add_argument("--posed-out", metavar="POSED.obj", help="write the posed mesh (needs --pose)")
    p.add_argument("--deformer", choices=("lbs", "dqs"), default="lbs",
                   help="posing: linear blend (default: what glTF players such as Blender and three.js play with "
                        "the GLB) or dual quaternion skinning")
    p.add_argument("--png", metavar="FIG.png", help="figure: mesh coloured by dominant bone, skeleton over it")
    p.add_argument("--bone", type=int, help="in the figure, show this bone's weight instead")
    p.add_argument("--json", metavar="STATS.json", help="write statistics")
    p.add_argument("--max-influences", type=int, default=4, metavar="K",
                   help="bones per vertex kept (the strongest, renormalised) in the weights written, posed and "
                        "exported (default 4, what glTF players read from JOINTS_0; above 4 the GLB gets JOINTS_1...)")
    p.add_argument("--settings", metavar="FILE",
                   help="the weight method's parameters as TOML or JSON (heat: c, tie_ratio, skip, fallback, "
                        "weight_limit; bbw: samples_per_bone, tet_quality, tol, max_iter)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="BBW: worker processes for the bones (default: one per available core; 1: none)")
    p.set_defaults(func=run)


def run(args) -> int:
    # Deferred imports: the skinning methods (scipy, libigl, TetGen) and the glTF writer (pygltflib, scipy.spatial)
    # load only when the command runs: with every system imported at module level `rigkit --help` takes 0.95 s,
    # not 0.3 s
    from rigkit.io.gltf import write_glb  # deferred, see above
    from rigkit.skinning import (  # deferred, see above
        PARAMS,
        compute_weights,
        dqs,
        forward_kinematics,
        lbs,
        limit_influences,
        posed_joints,
        read_pose,
    )

    if Path(args.output).suffix.lower() != ".glb":
        raise InputError("output must be a .glb file", args.output)
    if args.posed_out and not args.pose:
        raise InputError("--posed-out needs --pose", "--posed-out")
    if args.max_influences < 1:
        raise InputError(f"--max-influences must be at least 1, got {args.max_influences}", "--max-influences")
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers must be at least 1, got {args.workers}", "--workers")
    outs = OutputSet()  # every output checked before any work, written together at the end (or not at all)
    glb = outs.add(args.output, "-o", suffixes=(".glb",))
    w_out = outs.add(args.weights_out, "--weights-out", suffixes=(".dmat",)) if args.weights_out else None
    posed_out = outs.add(args.posed_out, "--posed-out", suffixes=WRITE_SUFFIXES) if args.posed_out else None
    png = outs.add(args.png, "--png", suffixes=(".png",)) if args.png else None
    json_out = outs.add(args.json, "--json", suffixes=(".json",)) if args.json else None
    params = load_params(PARAMS[args.method], args.settings)
    outs.check_inputs(args.mesh, args.rig, args.pose, args.settings)
    t0 = time.perf_counter()
    steps = ["read", "weights", "export"] + (["pose"] if args.pose else []) + (["figure"] if args.png else [])
    prog = Progress(steps, args.quiet, desc="skin")
    with outs, contextlib.closing(prog):
        with prog.step("read"):
            mesh = read_mesh(args.mesh)
            skel = read_tgf(args.rig)
            quats = read_pose(args.pose, skel.n_bones) if args.pose else None
            if args.bone is not None and not 0 <= args.bone < skel.n_bones:
                raise InputError(f"bone {args.bone} out of range 0..{skel.n_bones - 1}", "--bone")
        with prog.step("weights"):
            extra = {"workers": args.workers} if args.method == "bbw" and args.workers is not None else {}
            res = compute_weights(mesh, skel, method=args.method, progress=prog, **params.to_dict(), **extra)
        # One rig for every output: the weights written, posed, drawn and exported keep the same K influences.
        rig = Rig(mesh, skel, limit_influences(res.W, args.max_influences))
        with prog.step("export"):
            write_glb(outs.stage(glb), mesh, skeleton=skel, W=rig.W, max_influences=args.max_influences)
            if w_out is not None:
                write_dmat(outs.stage(w_out), rig.W)
        posed = None
        if quats is not None:
            with prog.step("pose"):
                R, T = forward_kinematics(skel, quats)
                V2 = (dqs if args.deformer == "dqs" else lbs)(mesh.V, rig.W, R, T)
                posed = (V2, posed_joints(skel, R, T))
                if posed_out is not None:
                    write_mesh(outs.stage(posed_out), mesh, V=V2)
        if args.png:
            from rigkit.viz.rig import plot_rig  # deferred with the skinning methods, see above

            with prog.step("figure"):
                plot_rig(outs.stage(png), mesh.V, mesh.F, rig.W, skel.C, skel.tree.BE, bone=args.bone, posed=posed,
                         title=f"{Path(args.mesh).name}: {args.method} weights")
        stats = {
            "vertices": mesh.n_vertices,
            "faces": mesh.n_faces,
            "bones": skel.n_bones,
            **res.to_dict(),
            "max_influences": args.max_influences,
            "params": params.to_dict(),
            "time_total_s": time.perf_counter() - t0,
        }
        if json_out is not None:
            write_json(outs.stage(json_out), stats)
        outs.commit()
    for w in res.warnings:
        print(f"rigkit skin: warning: {w}", flush=True)
    if not args.quiet:
        print(
            f"{args.output}: {mesh.n_vertices} vertices, {skel.n_bones} bones, {args.method} weights in "
            f"{res.timings.get('total', stats['time_s']):.2f} s, partition error {stats['max_partition_error']:.1e}, "
            f"{stats['unreached_vertices']} unreached vertices"
            + (f", {stats['rigid_islands']} rigid islands" if stats["rigid_islands"] else "")
        )
    return 0
