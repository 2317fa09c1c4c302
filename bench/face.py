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

First, the issue-15 held-out actors (:func:`rigkit.datasets.face.make_varied_actor`,
seeds 2-4; defaults were chosen on seeds 1 and 5): blind mixes, a capture
session with guesses, a session whose expressions were performed in full
(0.9-1), and blind mixes at 0.5 mm noise; per rig the shape error (as is and
after the best per-shape scale) and the held-back scan fit as ratios to the
naive copy, the weights' error against the true ones, and for the sessions
the rig whose scale the guesses fix (``guess_scale = 1``).

Run: ``.venv/bin/python bench/face.py [--seed N] [--no-old] [--varied-seeds 2,3,4] [--only-varied]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from rigkit.face.pipeline import FaceParams, build_face_rig, default_anchors, fit_scans
from rigkit.face.refine import locality_weights, refine_offsets
from rigkit.datasets.face import make_synthetic_actor, make_varied_actor
from rigkit.face.files import load_ict
from rigkit.face.metrics import blendshape_error, naive_copy
from rigkit.face.transfer import GradientOperator

ROOT = Path(__file__).resolve().parents[1]
NPZ = ROOT.parent / "shared" / "data" / "faces" / "ict" / "ict_skin_blendshapes.npz"


def loop_baseline(W, R, lam, beta, n_vertices=500):
    """Seconds of the per-vertex refinement solve written as a Python loop over vertices, extrapolated."""
    n = R.shape[1]
    t = time.perf_counter()
    for v in range(n_vertices):
        M = W.T @ W + beta * np.diag(lam[:, v])
        np.linalg.solve(M, W.T @ R[:, v])
    return (time.perf_counter() - t) * n / n_vertices


def shape_errors(D, true, obs):
    """Mean over the observed shapes of ``||B - B_true|| / ||B_true||`` (all vertices), as is and best-scaled."""
    e, es = [], []
    for i in np.nonzero(obs)[0]:
        B, T = D[i], true[i]
        c = float(np.sum(B * T) / max(np.sum(B * B), 1e-300))
        e.append(np.linalg.norm(B - T) / np.linalg.norm(T))
        es.append(np.linalg.norm(c * B - T) / np.linalg.norm(T))
    return float(np.mean(e)), float(np.mean(es))


def weight_errors(W, true):
    """RMS weight error over the entries active in either, as is and after the best per-shape scale; spurious per scan."""
    act = (W > 0) | (true > 0)
    num, den = np.sum(W * true, axis=0), np.sum(W * W, axis=0)
    c = np.where(den > 0, num / np.where(den > 0, den, 1.0), 1.0)
    return (float(np.sqrt(np.mean((W - true)[act] ** 2))), float(np.sqrt(np.mean((c * W - true)[act] ** 2))),
            float(np.sum((W > 0.05) & (true == 0)) / len(W)))


def evaluate_varied(model, seed, setup, noise, params, weight_range=None, anchored=False):
    """One of the issue's held-out set-ups: table rows of shape error (as is, best-scaled) and held-back fit."""
    a = make_varied_actor(model, seed=seed, setup=setup, noise=noise, weight_range=weight_range)
    g, obs = a.generic, a.observed
    guesses = None if a.requested is None else np.where(a.requested > 0, 1.0, np.nan)
    res, t = timed(g, a.neutral, a.scans, params, rigid=a.rigid, weights_init=guesses)
    # the oracle is given the true weights and only them (no extra shapes), and their scale
    oracle = build_face_rig(g, a.neutral, a.scans, params.replace(closeness=100.0, extra_gain=1.0, guess_scale=1.0),
                            rigid=a.rigid, weights_init=np.where(a.weights > 0, a.weights, np.nan))

    def held(D):
        return float(np.sqrt(np.mean(fit_scans(a.neutral, D, a.holdout_scans, a.rigid, params)[3] ** 2)))

    naive = naive_copy(g, a.neutral)
    e0, s0 = shape_errors(naive, a.true_deltas, obs)
    h0 = held(naive)
    rows = [("naive copy", naive), ("deformation transfer", res.prior_deltas), ("refined (rigkit face)", res.rig.deltas)]
    if setup == "blind" and noise < 0.02:  # the weight QP's L1 per unit of offset (scale-free selection)
        scan = build_face_rig(g, a.neutral, a.scans, params.replace(l1_scale="scan", sparseness=0.05), rigid=a.rigid)
        rows.append(("refined, L1 per unit of offset (l1_scale scan, sparseness 0.05)", scan.rig.deltas))
        extra_w = weight_errors(scan.weights, a.weights)
    if anchored:  # the same session, its guesses taken as the full expressions (guess_scale 1)
        anc = build_face_rig(g, a.neutral, a.scans, params.replace(guess_scale=1.0), rigid=a.rigid,
                             weights_init=guesses)
        rows.append(("refined, guesses fix the scale (guess_scale 1)", anc.rig.deltas))
    rows += [("oracle: refined with the true weights", oracle.rig.deltas), ("true shapes", a.true_deltas)]
    out = {}
    for name, D in rows:
        e, es = shape_errors(D, a.true_deltas, obs)
        out[name] = (e / e0, es / s0, held(D) / h0)
    ref = res.refinement_dict()
    ref["weight_errors"] = weight_errors(res.weights, a.weights)
    if setup == "blind" and noise < 0.02:
        ref["weight_errors_scan_l1"] = extra_w
    return out, t, res, ref, int(obs.sum())


def print_varied(model, seeds, params):
    """The issue's three set-ups on held-out actors, one table per set-up, every seed a column group."""
    setups = [("blind: random mixes of 2-5 shapes at 0.3-1, no guesses, noise 0.1 mm", "blind", 0.01, None),
              ("capture session: 1-2 requested shapes at 0.6-1, guesses = requested at 1, noise 0.1 mm",
               "session", 0.01, None),
              ("capture session, full expressions: requested shapes at 0.9-1, guesses = requested at 1, noise 0.1 mm",
               "session", 0.01, (0.9, 1.0)),
              ("blind mixes, noise 0.5 mm", "blind", 0.05, None)]
    worst = {}
    for title, setup, noise, wr in setups:
        print(f"\n### {title}\n")
        print("ratios to the naive copy: shape error (all vertices, mean over the shapes some training scan uses) | "
              "the same after the best per-shape scale | held-back scan fit (12 scans, weights and alignment fitted "
              "blind against each rig)\n")
        results = {sd: evaluate_varied(model, sd, setup, noise, params, wr, anchored=setup == "session")
                   for sd in seeds}
        print("| rig | " + " | ".join(f"seed {sd}: shape / scaled / held-back" for sd in seeds) + " |")
        print("|---|" + "---|" * len(seeds))
        for name in results[seeds[0]][0]:
            cells = [" / ".join(f"{x:.3f}" for x in results[sd][0][name]) for sd in seeds]
            print(f"| {name} | " + " | ".join(cells) + " |")
        for sd in seeds:
            out, t, res, ref, nobs = results[sd]
            r = out["refined (rigkit face)"]
            tr = out["deformation transfer"]
            worst[(setup, wr, noise, sd)] = (r[0], r[2], r[0] / tr[0], r[2] / tr[2])
            we = ref["weight_errors"]
            print(f"\nseed {sd}: {t:.1f} s; {nobs} shapes in some training scan; beta {ref['beta']}; refined "
                  f"{len(ref['refined'])} shapes ({len(ref['untested'])} untested by the folds); cross-validated "
                  f"held-out fit {ref['heldout_fit_vs_transfer']:.3f}x transfer; rounds kept {ref['kept_round']}; "
                  f"weights vs truth: RMS {we[0]:.3f} (best per-shape scale {we[1]:.3f}), spurious (> 0.05) "
                  f"{we[2]:.1f} per scan" + ("" if "weight_errors_scan_l1" not in ref else
                                             "; with l1_scale scan: RMS {:.3f} ({:.3f}), spurious {:.1f}".format(
                                                 *ref["weight_errors_scan_l1"])))
    return worst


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
    oracle = build_face_rig(g, a.neutral, a.scans, params.replace(closeness=100.0, extra_gain=1.0),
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
    ap.add_argument("--varied-seeds", default="2,3,4", help="seeds of the held-out actors (seed 1 was used to tune)")
    ap.add_argument("--only-varied", action="store_true", help="only the issue-15 held-out set-ups")
    args = ap.parse_args()
    model = load_ict(NPZ)
    params = FaceParams()
    seeds = [int(x) for x in args.varied_seeds.split(",") if x]
    print("## held-out actors (identity from every ICT identity mode; per-shape scale 0.76-1.35, spatially varying "
          "gain, offsets off each shape's direction; 24 training + 12 held-back scans with head motion)")
    worst = print_varied(model, seeds, params)
    over = {k: v for k, v in worst.items() if max(v) > 1.0}
    print(f"\n- never above 1.0x naive or transfer (shape error and held-back fit): "
          f"{'met' if not over else 'NOT met: ' + str(over)}")
    if args.only_varied:
        return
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
    t = time.perf_counter()
    GradientOperator(a.neutral, g.F, fixed=default_anchors(g))
    t_op = time.perf_counter() - t
    lam = locality_weights(res.prior_deltas, params.kappa, params.theta)
    al = np.einsum("bij,bnj->bni", res.rotations, a.scans) + res.translations[:, None]
    Rs = al - a.neutral - np.tensordot(res.weights, res.prior_deltas, axes=(1, 0))
    t = time.perf_counter()  # batched solve timed next to the loop (the machine is shared)
    refine_offsets(res.weights, Rs, lam, 0.05, chunk=params.chunk)
    t_batch = time.perf_counter() - t
    t_loop = loop_baseline(res.weights, Rs, lam, 0.05)
    print("\n| per refinement solve | batched (ours) | baseline | ratio |")
    print("|---|---|---|---|")
    print(f"| per-vertex solve, {g.n_vertices} vertices, {g.n_shapes} shapes | {t_batch:.2f} s | {t_loop:.2f} s "
          f"(Python loop over vertices, extrapolated from 500) | {t_loop / t_batch:.1f}x |")
    print(f"| deformation transfer factorisation | {t_op:.2f} s once | {t_op * g.n_shapes:.2f} s (once per shape) | "
          f"{g.n_shapes:.0f}x |")

    def verdict(r):
        return f"{'met' if r < 0.5 else 'NOT met'} ({r:.2f})"

    print("\n### goals of the earlier issue (refined error < 0.5 x naive, all shapes; whole run < 30 s)\n")
    rg, rn = real["refined, rough guesses (requested shapes at 1)"][0], real["refined, no weight guesses"][0]
    print(f"- realistic set-up, rough guesses: {verdict(rg)}; no guesses: {verdict(rn)}")
    if old is not None:
        print(f"- old set-up, rough guesses: {verdict(old['refined, rough guesses (requested shapes at 1)'][0])}; "
              f"no guesses: {verdict(old['refined, no weight guesses'][0])}")
    print(f"- whole run < 30 s: {'met' if max(total, total_g) < 30 else 'NOT met'} "
          f"({total:.1f} s no guesses, {total_g:.1f} s with guesses)")


if __name__ == "__main__":
    main()
