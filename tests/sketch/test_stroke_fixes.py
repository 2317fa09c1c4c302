"""A loop closed past its start is trimmed (no spike, no extra bone); a tiny outline is refused with its minimum size."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.sketch.model import RiggedModel


def circle(cx, cy, r, turns=1.0, n=160, start=0.3):
    t = start + np.linspace(0, 2 * np.pi * turns, int(n * turns), endpoint=turns > 1)
    return np.stack([cx + r * np.cos(t), cy + 1.6 * r * np.sin(t)], axis=1).tolist()


@pytest.mark.parametrize("overshoot, drift", [(1.12, -0.06), (1.15, 0.05), (1.25, 0.12)])
def test_closing_past_the_start_leaves_no_spike(overshoot, drift):
    clean, over = RiggedModel((800, 600)), RiggedModel((800, 600))
    clean.add_part(circle(400, 300, 90))
    P = np.array(circle(400, 300, 90, turns=overshoot))
    # the pen runs on past the start, drifting in (the tail crosses the start) or out (it runs beside it)
    k = int(160 * (overshoot - 1.0)) + 8
    P[-k:] += np.linspace(0, 1, k)[:, None] * (P[-k:] - [400, 300]) * drift
    over.add_part(P.tolist())
    a, b = clean.parts[0], over.parts[0]
    assert b.skeleton.n_bones == a.skeleton.n_bones
    # the silhouette is the ellipse: no point beyond it (a spike would reach out by the tail's drift)
    S = 400.0
    X = b.mesh.V[:, :2] * S
    rr = np.hypot(X[:, 0] / 90.0, X[:, 1] / 144.0)
    assert rr.max() < 1.03


@pytest.mark.parametrize("r", [3, 6, 10])
def test_tiny_outlines_are_refused_with_the_minimum_size(r):
    m = RiggedModel((800, 600))
    with pytest.raises(InputError, match=r"too small .* at least 30 px across"):
        m.add_part(np.stack([400 + r * np.cos(np.linspace(0, 6.2, 40)), 300 + r * np.sin(np.linspace(0, 6.2, 40))], 1))
    assert not m.parts
    m.add_part(np.stack([400 + 20 * np.cos(np.linspace(0, 6.2, 40)), 300 + 20 * np.sin(np.linspace(0, 6.2, 40))], 1))
    assert len(m.parts) == 1  # 40 px across is fine
