"""Shared fixtures of the sketch tests: the example strokes and the CDT outlines, built once."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.conftest import DATA, EXAMPLES

SHAPES = ["worm", "star", "animal", "hand", "self_touching", "kidney", "island"]


def stroke_of(name):
    if name in ("kidney", "island"):
        from rigkit.sketch.contour import fit_to_canvas, read_cdt_outline, stroke_from_loops

        loops = read_cdt_outline(DATA / "sketches" / "cdt" / f"{name}.txt")
        return fit_to_canvas(stroke_from_loops(loops)).tolist()
    data = json.loads((EXAMPLES / "sketches" / f"{name}.json").read_text())
    return data["operations"][0]["stroke"]


_cache = {}


def built_model(name):
    from rigkit.sketch.model import RiggedModel

    if name not in _cache:
        m = RiggedModel((800, 600))
        m.add_part(stroke_of(name))
        _cache[name] = m
    return _cache[name]


@pytest.fixture(params=SHAPES)
def shape(request):
    return request.param


def capsule_stroke(a, b, r, n=120):
    """A closed stroke around the capsule a-b of radius r (canvas pixels)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = (b - a) / np.linalg.norm(b - a)
    ang0 = np.arctan2(d[1], d[0])
    t1 = np.linspace(ang0 - np.pi / 2, ang0 + np.pi / 2, n // 2)
    t2 = np.linspace(ang0 + np.pi / 2, ang0 + 3 * np.pi / 2, n // 2)
    P = np.vstack([b + r * np.stack([np.cos(t1), np.sin(t1)], 1), a + r * np.stack([np.cos(t2), np.sin(t2)], 1)])
    # fill the long straight side back to the start, as a drawn stroke would
    s = np.linspace(0, 1, 20, endpoint=False)[1:, None]
    side = P[-1] + s * (P[0] - P[-1])
    return np.vstack([P, side]).tolist()
