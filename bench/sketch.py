"""Benchmark of the sketch system: new part, cut, merge and pose update, on strokes of 100, 300 and 1000 points.

Run: .venv/bin/python bench/sketch.py [--repeat 5]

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
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rigkit.core.transforms import axis_angle_quat  # noqa: E402
from rigkit.sketch import RiggedModel, SketchParams  # noqa: E402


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


if __name__ == "__main__":
    main()
