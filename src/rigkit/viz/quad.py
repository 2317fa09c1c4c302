"""Figures of quad meshes: the quads with their edges, irregular vertices marked, inverted quads in red.

Headless (matplotlib Agg); returns PNG bytes and writes nothing. Takes a
result's arrays (:class:`rigkit.field.quad.QuadResult`), computes nothing but
the drawing.
"""

from __future__ import annotations

import io

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection

from rigkit.viz.render import new_figure, project
from rigkit.viz.rig import auto_view

#: quads drawn at most (a uniform subset beyond)
MAX_QUADS = 40000


def quad_figure(V, QF, *, inverted=None, view=None, title=None, zoom=None) -> bytes:
    """PNG of the quad mesh ``(V, QF)``: grey Lambert-shaded quads with dark edges, valence-3 vertices blue,
    valence-5+ red, ``inverted`` quads filled red.

    Parameters
    ----------
    V : (n, 3) float
    QF : (q, 4) int
    inverted : (q,) bool, optional
    view : (elevation, azimuth), optional
        Default: :func:`rigkit.viz.rig.auto_view`.
    title : str, optional
    zoom : (centre (3,), radius), optional
        Draw only the quads within ``radius`` of ``centre``.
    """
    V = np.asarray(V, dtype=np.float64)
    QF = np.asarray(QF, dtype=np.int64)
    view = auto_view(V) if view is None else view
    keep = np.arange(len(QF))
    if zoom is not None:
        c, r = np.asarray(zoom[0], float), float(zoom[1])
        keep = keep[np.linalg.norm(V[QF].mean(1) - c, axis=1) < r]
    if len(keep) > MAX_QUADS:
        keep = keep[np.linspace(0, len(keep) - 1, MAX_QUADS).astype(int)]
    S = project(V, view)
    poly = S[QF[keep]]
    n = np.cross(poly[:, 2] - poly[:, 0], poly[:, 3] - poly[:, 1])
    lam = np.abs(n[:, 2]) / np.maximum(np.linalg.norm(n, axis=1), 1e-30)
    col = np.full((len(keep), 3), 0.82)
    if inverted is not None:
        col[np.asarray(inverted, bool)[keep]] = (0.95, 0.2, 0.2)
    col *= (0.3 + 0.7 * lam)[:, None]
    order = np.argsort(poly[:, :, 2].mean(1))
    fig, ax = new_figure(title=title)
    ax.add_collection(PolyCollection(poly[order, :, :2], facecolors=np.clip(col[order], 0, 1),
                                     edgecolors=(0.15, 0.15, 0.2), linewidths=0.25))
    val = np.bincount(np.concatenate([QF.ravel(), np.roll(QF, -1, axis=1).ravel()]), minlength=len(V)) // 2
    shown = np.zeros(len(V), bool)
    shown[QF[keep].ravel()] = True
    front = np.zeros(len(V), bool)  # vertices of quads facing the viewer
    facing = n[:, 2] > 0
    front[QF[keep][facing].ravel()] = True
    for mask, color in ((val == 3, "tab:blue"), (val >= 5, "tab:red")):
        sel = mask & shown & front
        ax.scatter(S[sel, 0], S[sel, 1], s=4, c=color, zorder=3, linewidths=0)
    lo, hi = poly[:, :, :2].reshape(-1, 2).min(0), poly[:, :, :2].reshape(-1, 2).max(0)
    pad = 0.03 * float((hi - lo).max())
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight", dpi=150)
    plt.close(fig)
    return buf.getvalue()
