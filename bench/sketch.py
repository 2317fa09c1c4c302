"""Benchmark of the sketch system: new part, cut, merge and pose update, on strokes of 100, 300 and 1000 points.

Run: .venv/bin/python bench/sketch.py [--repeat 5] [--blender auto|none|PYTHON]

``--blender auto`` (or the path of a Python with ``bpy``) also plays the
example session's animation, exported as a GLB with three keys, in Blender
5.0.1 (its glTF importer, ``bpy`` in its own venv as in bench/skinning.py) and
reports the largest distance between Blender's evaluated mesh and
``RiggedModel.pose_at`` at key and in-between times, relative to the
bounding-box diagonal.

Prints a markdown table (median wall-clock milliseconds over the repeats,
then the median process CPU time of the same runs) and, as a
baseline measured in the same run, the same new-part pipeline with the
report's Botsch-Kobbelt remeshing (3 iterations of gpytoolbox.remesh_botsch)
in place of the default profile layout: the "ratio" column is
baseline / ours.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.skinning import blender_python  # noqa: E402
from rigkit.core.transforms import axis_angle_quat  # noqa: E402
from rigkit.sketch import RiggedModel, SketchParams, load_session  # noqa: E402

#: run by Blender's Python: import the GLB, evaluate the skinned mesh at the given times, save the vertices
BLENDER_PLAY = """
import sys, bpy, numpy as np
glb, times, out = sys.argv[-3], [float(t) for t in sys.argv[-2].split(",")], sys.argv[-1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
scene = bpy.context.scene
fps = scene.render.fps / scene.render.fps_base
obj = [o for o in scene.objects if o.type == "MESH"][0]
frames = []
for t in times:
    f = t * fps
    scene.frame_set(int(np.floor(f)), subframe=float(f - np.floor(f)))
    ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    me = ev.to_mesh()
    frames.append([(ev.matrix_world @ v.co)[:] for v in me.vertices])
    ev.to_mesh_clear()
np.save(out, np.array(frames))
"""


def blender_playback(py: str) -> None:
    """Play the example session with three keys in Blender; print the largest deviation from pose_at."""
    m = load_session(ROOT / "examples/sketches/session.json")
    b = sum(p.skeleton.n_bones for p in m.parts)
    z, x = np.tile([[0.0, 0.0, 1.0]], (b, 1)), np.tile([[1.0, 0.0, 0.0]], (b, 1))
    for t, Q in ((0.0, np.tile([0.0, 0.0, 0.0, 1.0], (b, 1))), (1.0, axis_angle_quat(z, np.linspace(0.3, 0.6, b))),
                 (2.0, axis_angle_quat(x, np.linspace(-0.4, 0.2, b)))):
        m.pose(Q)
        m.key(t)
    times = [0.0, 0.5, 1.0, 1.25, 2.0]
    with tempfile.TemporaryDirectory(prefix="rigkit-bench-") as tmp:
        glb, script, out = Path(tmp, "anim.glb"), Path(tmp, "play.py"), Path(tmp, "frames.npy")
        m.to_glb(glb)
        script.write_text(BLENDER_PLAY)
        r = subprocess.run([py, str(script), str(glb), ",".join(map(str, times)), str(out)], capture_output=True, text=True)
        if r.returncode != 0 or not out.exists():
            print(f"Blender playback failed: {r.stderr[-400:]}")
            return
        frames = np.load(out)
    worst = {}
    for t, P in zip(times, frames):
        V = m.pose(m.pose_at(t), record=False)
        V = np.c_[V[:, 0], -V[:, 2], V[:, 1]]  # glTF y-up -> Blender z-up, as its importer converts
        diag = float(np.linalg.norm(V.max(0) - V.min(0)))
        worst[t] = float(np.abs(P - V).max()) / diag
    at_keys = max(worst[t] for t in (0.0, 1.0, 2.0))
    between = max(worst[t] for t in (0.5, 1.25))
    print(f"\nBlender 5.0.1 playing the exported animation (3 keys, {len(V)} vertices), largest deviation from "
          f"pose_at relative to the diagonal: {at_keys:.1e} at the keys, {between:.1e} between them")


def resample(P, n):
    Q = np.vstack([P, P[:1]])
    s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(Q, axis=0), axis=1))])
    t = np.linspace(0, s[-1], n, endpoint=False)
    return np.stack([np.interp(t, s, Q[:, 0]), np.interp(t, s, Q[:, 1])], 1).tolist()


def capsule(a, b, r, n):
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = (b - a) / np.linalg.norm(b - a)
    g = np.arctan2(d[1], d[0])
    t1 = np.linspace(g - np.pi / 2, g + np.pi / 2, 64)
    t2 = np.linspace(g + np.pi / 2, g + 3 * np.pi / 2, 64)
    P = np.vstack([b + r * np.stack([np.cos(t1), np.sin(t1)], 1), a + r * np.stack([np.cos(t2), np.sin(t2)], 1)])
    return resample(P, n)


CPU = {}


def timed(fn, repeat, key=None):
    """Median wall-clock milliseconds (and, under ``key``, median process CPU milliseconds)."""
    out, cpu = [], []
    for _ in range(repeat):
        t, c = time.perf_counter(), time.process_time()
        fn()
        out.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    if key is not None:
        CPU[key] = 1000 * statistics.median(cpu)
    return 1000 * statistics.median(out)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--blender", default="none", metavar="auto|none|PYTHON",
                    help="play the exported animation in Blender (auto: a bpy venv in the temp folder)")
    args = ap.parse_args(argv)
    animal = np.asarray(json.loads((ROOT / "examples/sketches/animal.json").read_text())["operations"][0]["stroke"])
    worm = np.asarray(json.loads((ROOT / "examples/sketches/worm.json").read_text())["operations"][0]["stroke"])
    ours, botsch = SketchParams(), SketchParams(remesher="botsch")
    RiggedModel().add_part(resample(worm, 300))  # warm-up (imports, first calls)
    rows = []
    for n in (100, 300, 1000):
        for name, shape in (("worm", worm), ("animal", animal)):
            stroke = resample(shape, n)
            m = RiggedModel(params=ours)
            t_part = timed(lambda: m.add_part(stroke), args.repeat, (n, name, 'part'))
            mb = RiggedModel(params=botsch)
            t_base = timed(lambda: mb.add_part(stroke), max(1, args.repeat // 2))
            p = m.parts[-1]
            # cut across the middle of the part
            mc = RiggedModel()
            mc.add_part(stroke)

            def do_cut():
                mc.cut([[400, 50], [400, 550]])
                mc.undo()

            t_cut = timed(do_cut, args.repeat, (n, name, 'cut'))
            # merge: a small capsule overlapping the part's top
            mm = RiggedModel()
            mm.add_part(stroke)
            S = np.asarray(stroke)
            top = float(np.min(S[np.abs(S[:, 0] - 400) < 30, 1]))  # the outline's top above x = 400
            mm.add_part(capsule((400, top + 10), (400, top - 90), 25, n))

            def do_merge():
                mm.merge(1, 0)
                mm.undo()

            t_merge = timed(do_merge, args.repeat, (n, name, 'merge'))
            b = p.skeleton.n_bones
            q = axis_angle_quat(np.tile([[0.0, 0.0, 1.0]], (b, 1)), np.full(b, 0.2))
            mp = RiggedModel()
            mp.add_part(stroke)
            t_pose = timed(lambda: mp.pose(q, record=False), max(args.repeat, 20))
            rows.append((n, name, p.mesh.n_vertices, p.mesh.n_faces, b, t_part, t_base, t_cut, t_merge, t_pose))
    print("| stroke points | shape | vertices | faces | bones | new part (ms) | baseline: botsch remesh (ms) | ratio | cut (ms) | merge (ms) | pose update (ms) |")
    print("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n, name, nv, nf, b, tp, tb, tc, tm, tpo in rows:
        print(f"| {n} | {name} | {nv} | {nf} | {b} | {tp:.0f} | {tb:.0f} | {tb / tp:.1f}x | {tc:.0f} | {tm:.0f} | {tpo:.2f} |")
    print("\nprocess CPU time (ms, median; less sensitive to other load on a shared machine):\n")
    print("| stroke points | shape | new part | cut | merge |")
    print("|---:|---|---:|---:|---:|")
    for n, name, *_ in rows:
        print(f"| {n} | {name} | {CPU[(n, name, 'part')]:.0f} | {CPU[(n, name, 'cut')]:.0f} | {CPU[(n, name, 'merge')]:.0f} |")
    print(f"\nload average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("targets: new part < 150 ms at 300 points, cut or merge < 100 ms, pose update < 10 ms")
    py = blender_python(args.blender)
    if py is not None:
        blender_playback(py)


if __name__ == "__main__":
    main()
