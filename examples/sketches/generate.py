"""Generate the example stroke sessions in this folder (run: python examples/sketches/generate.py).

Each stroke is an outline on an 800 x 600 canvas (pixels, y down), built from
simple shapes (capsules, ellipses) united with manifold3d's CrossSection and
then sampled as a hand-drawn stroke would be (about 300 points).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import manifold3d as m3d

HERE = Path(__file__).resolve().parent
CANVAS = [800, 600]


def capsule(a, b, r):
    c = m3d.CrossSection.circle(r, 32)
    return m3d.CrossSection.batch_hull([c.translate(tuple(a)), c.translate(tuple(b))])


def ellipse(c, rx, ry):
    return m3d.CrossSection.circle(1.0, 64).scale((rx, ry)).translate(tuple(c))


def outline_of(cs):
    polys = [np.asarray(p) for p in cs.to_polygons()]
    return max(polys, key=len)


def sample(P, n):
    """n points at equal arc length along the closed polygon P, starting anywhere."""
    Q = np.vstack([P, P[:1]])
    s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(Q, axis=0), axis=1))])
    t = np.linspace(0, s[-1], n, endpoint=False)
    return np.stack([np.interp(t, s, Q[:, 0]), np.interp(t, s, Q[:, 1])], 1)


def to_canvas_list(P):
    return [[round(float(x), 2), round(float(y), 2)] for x, y in P]


def worm(n=300):
    x = np.linspace(120, 680, 60)
    y = 300 + 70 * np.sin((x - 120) / 560 * 3 * np.pi)
    cs = m3d.CrossSection.batch_boolean([capsule((x[i], y[i]), (x[i + 1], y[i + 1]), 32) for i in range(len(x) - 1)], m3d.OpType.Add)
    return sample(outline_of(cs.simplify(0.05)), n)


def star(n=300):
    ang = np.pi / 2 + np.arange(10) * np.pi / 5
    r = np.where(np.arange(10) % 2 == 0, 230, 95)
    P = np.stack([400 + r * np.cos(ang), 300 - r * np.sin(ang)], 1)
    return sample(P, n)


def animal(n=300):
    parts = [
        ellipse((400, 270), 190, 80),          # body
        ellipse((625, 190), 60, 45),           # head
        capsule((560, 240), (610, 200), 38),   # neck
        capsule((250, 250), (150, 190), 14),   # tail
    ]
    for x in (270, 330, 470, 530):             # legs
        parts.append(capsule((x, 300), (x + (8 if x < 400 else -8), 480), 22))
    cs = m3d.CrossSection.batch_boolean(parts, m3d.OpType.Add)
    return sample(outline_of(cs.simplify(0.05)), n)


def hand(n=300):
    parts = [capsule((400, 380), (400, 440), 105)]
    tips = [(250, 300), (320, 150), (395, 120), (470, 150), (535, 200)]
    bases = [(320, 400), (345, 320), (395, 310), (445, 320), (480, 350)]
    radii = [30, 24, 25, 24, 21]
    for a, b, r in zip(bases, tips, radii):
        parts.append(capsule(a, b, r))
    cs = m3d.CrossSection.batch_boolean(parts, m3d.OpType.Add)
    return sample(outline_of(cs.simplify(0.05)), n)


def pacman(n=300):
    """A disc whose mouth is a slit: its two sides are at most 1 px apart (self-touching)."""
    eps = np.arcsin(0.5 / 200)  # rim gap 1 px
    ang = np.linspace(eps, 2 * np.pi - eps, 220)
    rim = np.stack([400 + 200 * np.cos(ang), 300 - 200 * np.sin(ang)], 1)
    t = np.linspace(1, 0, 40, endpoint=False)[1:]
    lower = np.stack([400 + 200 * t * np.cos(-eps), 300 - 200 * t * np.sin(-eps)], 1)
    upper = np.stack([400 + 200 * t[::-1] * np.cos(eps), 300 - 200 * t[::-1] * np.sin(eps)], 1)
    P = np.vstack([rim, lower, [[400.0, 300.0]], upper])
    return P


def write(name, ops):
    (HERE / f"{name}.json").write_text(json.dumps({"version": 1, "canvas": CANVAS, "operations": ops}, indent=1) + "\n")


def main():
    strokes = {"worm": worm(), "star": star(), "animal": animal(), "hand": hand(), "self_touching": pacman()}
    for name, P in strokes.items():
        write(name, [{"op": "add_part", "stroke": to_canvas_list(P)}])
    # a full session: body, a second part (a tail blob) touching it, merge, cut, split a bone, pose
    body = sample(outline_of(ellipse((380, 300), 200, 70)), 300)
    arm = sample(outline_of(capsule((560, 300), (700, 180), 30)), 200)
    write(
        "session",
        [
            {"op": "add_part", "stroke": to_canvas_list(body)},
            {"op": "add_part", "stroke": to_canvas_list(arm)},
            {"op": "merge", "part": 1, "target": 0},
            {"op": "cut", "stroke": [[250, 150], [250, 450]], "keep": "larger"},
            {"op": "split_bone", "bone": 0},
            {"op": "pose", "rotations": [[0, [0.0, 0.0, 0.2588, 0.9659]]]},
        ],
    )


if __name__ == "__main__":
    main()
