"""Benchmark of ``rigkit face`` on synthetic ICT actors (accuracy and time per stage).

Actor: ICT-FaceKit skin (11248 vertices, 53 blendshapes) with a random identity
(20 identity modes, N(0, 1) weights, as ICT samples them), true blendshapes =
generic ones transferred onto it plus smooth actor-specific changes (30 % of
each shape, where it moves, orthogonal to it), 24 fitting scans and 8
held-back scans, moved rigidly (up to 10 degrees, 5 % of the head size) with
Gaussian noise (1e-4 of the head size). Two scan set-ups
(:func:`rigkit.datasets.face.make_synthetic_actor`):

* **realistic** (``kind="expressions"``): a capture session, one expression
  unit per scan (a ``_L``/``_R`` pair or a single shape; sometimes one-sided;
  with probability 0.3 a second unit from the other half of the face; weights
  in [0.6, 1]; with probability 0.25 a weak shape the actor was not asked
  for). The rough guesses are what the session knows: the requested shapes at
  weight 1.
* **old** (``kind="mixes"``): random mixes of 8 shapes at weights in [0.2, 1],
  no expression structure (much harder, and unlike a capture session).

Prints, per set-up, a markdown table of the relative blendshape error
``sqrt(sum ||B - B_true||^2 / sum ||B_true||^2)`` over the vertices some shape
moves, in the actor's frame (:func:`rigkit.face.metrics.blendshape_error`),
over all shapes and over the shapes active in some fitting scan, each also as
a ratio to the naive copy; and the RMS residual on the held-back scans
(aligned and weighted against each rig). Then seconds per stage, the fit
residual per iteration and, in the same run, the speed baseline: the same
per-face solve as a Python loop over triangles (timed on 1000 triangles,
extrapolated) and one factorisation per blendshape.

Run: ``.venv/bin/python bench/face.py [--seed N] [--no-old]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from rigkit.face.pipeline import FaceParams, build_face_rig, default_anchors, fit_scans
from rigkit.face.refine import prior_weights, refine_gradients
from rigkit.datasets.face import make_synthetic_actor
from rigkit.face.files import load_ict
from rigkit.face.metrics import blendshape_error, naive_copy
from rigkit.face.transfer import GradientOperator

ROOT = Path(__file__).resolve().parents[1]
NPZ = ROOT.parent / "shared" / "data" / "faces" / "ict" / "ict_skin_blendshapes.npz"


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


def timed(*args, **kw):
    t = time.perf_counter()
    r = build_face_rig(*args, **kw)
    return r, time.perf_counter() - t


def evaluate(a, title, params):
    """Run the pipeline variants on actor ``a``; print the table; return the main results."""
    g = a.generic
    obs = a.observed
    guesses = np.where(a.requested > 0, 1.0, np.nan)
    res_n, t_n = timed(g, a.neutral, a.scans, params, rigid=a.rigid)
    res_g, t_g = timed(g, a.neutral, a.scans, params, rigid=a.rigid, weights_init=guesses)
    # the oracle is held at the true weights (and their support) in every iteration
    oracle = build_face_rig(g, a.neutral, a.scans, FaceParams(closeness=100.0, closeness_final=100.0),
                            rigid=a.rigid, weights_init=np.where(a.weights > 0, a.weights, np.nan))

    def holdout(deltas):
        _, _, _, r = fit_scans(a.neutral, deltas, a.holdout_scans, a.rigid, params)
        return float(np.sqrt(np.mean(r**2)))

    naive = naive_copy(g, a.neutral)
    rows = [
        ("naive copy of the generic offsets", naive),
        ("deformation transfer only", res_n.prior_deltas),
        ("refined, no weight guesses", res_n.rig.deltas),
        ("refined, rough guesses (requested shapes at 1)", res_g.rig.deltas),
        ("refined, oracle: true weights as guesses (closeness 100 throughout)", oracle.rig.deltas),
    ]
    e0, o0 = blendshape_error(naive, a.true_deltas), blendshape_error(naive, a.true_deltas, obs)
    diag = float(np.linalg.norm(a.neutral.max(0) - a.neutral.min(0)))
    act = (a.weights > 0).sum(1)
    print(f"\n### {title}\n\n{g.n_vertices} vertices, {g.n_shapes} blendshapes ({obs.sum()} active in some fitting "
          f"scan), {len(a.scans)} scans (+{len(a.holdout_scans)} held back), {act.mean():.1f} shapes per scan "
          f"(1 to {act.max()}); noise RMS {1e-4 * diag * np.sqrt(3):.4f} (head size {diag:.1f})\n")
    print("| rig | error, all shapes | vs naive | error, observed shapes | vs naive | held-back residual RMS |")
    print("|---|---|---|---|---|---|")
    out = {}
    for name, D in rows:
        e, o = blendshape_error(D, a.true_deltas), blendshape_error(D, a.true_deltas, obs)
        out[name] = (e / e0, o / o0)
        print(f"| {name} | {e:.4f} | {e / e0:.2f} | {o:.4f} | {o / o0:.2f} | {holdout(D):.4f} |")
    print(f"| true blendshapes (noise floor) | 0 | 0 | 0 | 0 | {holdout(a.true_deltas):.4f} |")
    for tag, r in (("no guesses", res_n), ("rough guesses", res_g)):
        Rt = np.einsum("bij,bjk->bik", r.rotations, a.rotations)
        ang = np.degrees(np.arccos(np.clip((np.trace(Rt, axis1=1, axis2=2) - 1) / 2, -1, 1)))
        act = a.weights > 0
        spur = (r.weights > 0.05) & ~act
        print(f"\n{tag}: fit residual per iteration {', '.join(f'{x:.4f}' for x in r.residuals)}; "
              f"head rotation error max {ang.max():.3f} deg; weights: RMS error on the active ones "
              f"{np.sqrt(np.mean((r.weights[act] - a.weights[act]) ** 2)):.3f}, spurious (> 0.05) "
              f"{spur.sum() / len(r.weights):.1f} per scan")
    return res_n, t_n, res_g, t_g, out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-old", action="store_true", help="skip the old (random mixes) set-up")
    args = ap.parse_args()
    model = load_ict(NPZ)
    params = FaceParams()
    a = make_synthetic_actor(model, seed=args.seed, n_scans=24, n_holdout=8)
    print(f"## rigkit face on a synthetic ICT actor, seed {args.seed}")
    res, total, res_g, total_g, real = evaluate(a, "realistic set-up (capture session: one expression per scan)",
                                                params)
    old = None
    if not args.no_old:
        b = make_synthetic_actor(model, seed=args.seed, n_scans=24, n_holdout=8, active=8, kind="mixes")
        old = evaluate(b, "old set-up (random mixes of 8 shapes)", params)[4]
    g = a.generic

    print("\n### seconds per stage (realistic set-up)\n")
    print("| stage | no guesses | rough guesses |")
    print("|---|---|---|")
    for k in res.times:
        print(f"| {k} | {res.times[k]:.2f} | {res_g.times.get(k, 0):.2f} |")
    print(f"| **whole run, {res.iterations_run} / {res_g.iterations_run} iterations** | **{total:.2f}** | "
          f"**{total_g:.2f}** |")

    # speed baseline in the same run
    op = GradientOperator(a.neutral, g.F, fixed=default_anchors(g))
    t = time.perf_counter()
    GradientOperator(a.neutral, g.F, fixed=default_anchors(g))
    t_op = time.perf_counter() - t
    G = (np.einsum("bij,btjk->btik", res.rotations, op.gradients(a.scans) + np.eye(3)) - np.eye(3))
    Dstar = op.gradients(a.neutral + res.prior_deltas)
    beta = params.schedule("beta", params.iterations)
    t = time.perf_counter()  # batched solve timed next to the loop (the machine is shared)
    refine_gradients(res.weights, G, Dstar, beta, params.kappa, params.theta, chunk=params.chunk)
    t_batch = time.perf_counter() - t
    t_loop = loop_baseline(res.weights, G, Dstar, beta, params.kappa, params.theta)
    t_pos = res.times["positions"] / max(res.iterations_run, 1)
    print("\n| per iteration | batched (ours) | baseline | ratio |")
    print("|---|---|---|---|")
    print(f"| per-face gradient solve, {g.F.shape[0]} triangles | {t_batch:.2f} s | {t_loop:.2f} s "
          f"(Python loop, extrapolated from 1000) | {t_loop / t_batch:.1f}x |")
    print(f"| positions from gradients, {g.n_shapes} shapes | {t_pos:.2f} s (one factorisation, multi-RHS) | "
          f"{t_op * g.n_shapes + t_pos:.2f} s (refactorise per shape) | {(t_op * g.n_shapes + t_pos) / t_pos:.1f}x |")

    def verdict(r):
        return f"{'met' if r < 0.5 else 'NOT met'} ({r:.2f})"

    print("\n### goals (refined error < 0.5 x naive, all shapes; whole run < 30 s)\n")
    rg, rn = real["refined, rough guesses (requested shapes at 1)"][0], real["refined, no weight guesses"][0]
    print(f"- realistic set-up, rough guesses: {verdict(rg)}; no guesses: {verdict(rn)}")
    if old is not None:
        print(f"- old set-up, rough guesses: {verdict(old['refined, rough guesses (requested shapes at 1)'][0])}; "
              f"no guesses: {verdict(old['refined, no weight guesses'][0])}")
    print(f"- whole run < 30 s: {'met' if max(total, total_g) < 30 else 'NOT met'} "
          f"({total:.1f} s no guesses, {total_g:.1f} s with guesses)")


if __name__ == "__main__":
    main()
