"""Benchmark of ``rigkit face`` on a synthetic ICT actor (accuracy and time per stage).

Actor: ICT-FaceKit skin (11248 vertices, 53 blendshapes) with a random identity
(20 identity modes, N(0, 1) weights), true blendshapes = generic ones
transferred onto it plus smooth actor-specific changes (30 % of each shape,
orthogonal to it), 24 fitting scans and 8 held-back scans, each an exact mix of
8 true shapes (weights in [0.2, 1]), moved rigidly (up to 10 degrees, 5 % of the
head size) with Gaussian noise (1e-4 of the head size).

Prints a markdown table: relative blendshape error ``||B - B_true|| / ||B_true||``
of the naive copy of the generic offsets, of deformation transfer alone and of
the refined rig (with no weight guesses, with rough guesses: the true
active shapes at 0.6, and, as an upper bound, with the true weights), the RMS residual on the held-back scans (aligned and
weighted against each rig), and seconds per stage. The speed baseline, measured
in the same run, is the same per-face solve as a Python loop over triangles
(timed on 1000 triangles, extrapolated) and one factorisation per blendshape.

Run: ``.venv/bin/python bench/face.py [--seed N]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from rigkit.face.pipeline import FaceParams, build_face_rig, default_anchors, fit_scans
from rigkit.face.refine import prior_weights, refine_gradients
from rigkit.face.synthetic import load_ict, make_synthetic_actor
from rigkit.face.transfer import GradientOperator

ROOT = Path(__file__).resolve().parents[1]
NPZ = ROOT.parent / "shared" / "data" / "faces" / "ict" / "ict_skin_blendshapes.npz"


def rel(A, B):
    return float(np.linalg.norm(A - B) / np.linalg.norm(B))


def loop_baseline(W, G, Dstar, beta, kappa, theta, n_faces=1000):
    """Seconds per iteration of the per-face solve written as a Python loop, extrapolated."""
    k = Dstar.shape[0]
    m = Dstar.shape[1]
    w = beta * prior_weights(Dstar[:, :n_faces], kappa, theta)
    P = W.T @ W
    t = time.perf_counter()
    for f in range(n_faces):
        M = P + np.diag(w[:, f])
        rhs = W.T @ G[:, f].reshape(len(W), 9) + w[:, f, None] * Dstar[:, f].reshape(k, 9)
        np.linalg.solve(M, rhs)
    return (time.perf_counter() - t) * m / n_faces


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    model = load_ict(NPZ)
    a = make_synthetic_actor(model, seed=args.seed, n_scans=24, n_holdout=8, active=8)
    g = a.generic
    params = FaceParams()

    t = time.perf_counter()
    res = build_face_rig(g, a.neutral, a.scans, params, rigid=a.rigid)
    total = time.perf_counter() - t
    guesses = np.where(a.weights > 0, 0.6, np.nan)
    t = time.perf_counter()
    res_g = build_face_rig(g, a.neutral, a.scans, params, rigid=a.rigid, weights_init=guesses)
    total_g = time.perf_counter() - t
    oracle = build_face_rig(g, a.neutral, a.scans, FaceParams(closeness=100.0), rigid=a.rigid, weights_init=a.weights)

    def holdout(deltas):
        _, _, _, r = fit_scans(a.neutral, deltas, a.holdout_scans, a.rigid, params)
        return float(np.sqrt(np.mean(r**2)))

    rows = [
        ("naive copy of generic offsets", g.deltas),
        ("deformation transfer only", res.prior_deltas),
        ("refined, no weight guesses", res.rig.deltas),
        ("refined, rough guesses (active set at 0.6)", res_g.rig.deltas),
        ("refined, oracle: true weights as guesses (closeness 100)", oracle.rig.deltas),
    ]
    naive = rel(g.deltas, a.true_deltas)
    diag = float(np.linalg.norm(a.neutral.max(0) - a.neutral.min(0)))
    noise_rms = 1e-4 * diag * np.sqrt(3)
    print(f"synthetic ICT actor: {g.n_vertices} vertices, {g.n_shapes} blendshapes, {len(a.scans)} scans "
          f"(+{len(a.holdout_scans)} held back), seed {args.seed}; noise RMS {noise_rms:.4f} "
          f"(head size {diag:.1f})\n")
    print("| rig | blendshape error (rel.) | vs naive | held-back residual RMS |")
    print("|---|---|---|---|")
    for name, D in rows:
        e = rel(D, a.true_deltas)
        print(f"| {name} | {e:.4f} | {e / naive:.2f} | {holdout(D):.4f} |")
    print(f"| true blendshapes (noise floor) | 0 | 0 | {holdout(a.true_deltas):.4f} |")

    print("\n| stage | seconds (no guesses) | seconds (guesses) |")
    print("|---|---|---|")
    for k in res.times:
        print(f"| {k} | {res.times[k]:.2f} | {res_g.times.get(k, 0):.2f} |")
    print(f"| **whole run, {res.iterations_run} iterations** | **{total:.2f}** | **{total_g:.2f}** |")
    print(f"\nfit residual per iteration (no guesses): {', '.join(f'{r:.4f}' for r in res.residuals)}")

    # speed baseline in the same run
    op = GradientOperator(a.neutral, g.F, fixed=default_anchors(g))
    t = time.perf_counter()
    GradientOperator(a.neutral, g.F, fixed=default_anchors(g))
    t_op = time.perf_counter() - t
    G = (np.einsum("bij,btjk->btik", res.rotations, op.gradients(a.scans) + np.eye(3)) - np.eye(3))
    Dstar = op.gradients(a.neutral + res.prior_deltas)
    t = time.perf_counter()  # batched solve timed next to the loop (the machine is shared)
    refine_gradients(res.weights, G, Dstar, params.beta, params.kappa, params.theta, chunk=params.chunk)
    t_batch = time.perf_counter() - t
    t_loop = loop_baseline(res.weights, G, Dstar, params.beta, params.kappa, params.theta)
    t_pos = res.times["positions"] / max(res.iterations_run, 1)
    print("\n| per iteration | batched (ours) | baseline | ratio |")
    print("|---|---|---|---|")
    print(f"| per-face gradient solve, {g.F.shape[0]} triangles | {t_batch:.2f} s | {t_loop:.2f} s "
          f"(Python loop, extrapolated from 1000) | {t_loop / t_batch:.1f}x |")
    print(f"| positions from gradients, {g.n_shapes} shapes | {t_pos:.2f} s (one factorisation, multi-RHS) | "
          f"{t_op * g.n_shapes + t_pos:.2f} s (refactorise per shape) | {(t_op * g.n_shapes + t_pos) / t_pos:.1f}x |")
    goal_err = rel(res.rig.deltas, a.true_deltas) < 0.5 * naive
    print(f"\ngoal refined error < half of naive: {'met' if goal_err else 'NOT met'} without guesses "
          f"({rel(res.rig.deltas, a.true_deltas) / naive:.2f}), "
          f"{'met' if rel(res_g.rig.deltas, a.true_deltas) < 0.5 * naive else 'NOT met'} with rough guesses "
          f"({rel(res_g.rig.deltas, a.true_deltas) / naive:.2f}); "
          f"whole run < 30 s: {'met' if total < 30 else 'NOT met'} ({total:.1f} s)")


if __name__ == "__main__":
    main()
