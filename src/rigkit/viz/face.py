"""Figures of facial rigs: what the refinement changed, shape by shape."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rigkit.viz.render import render_mesh, save_figure


def plot_face_rig(path, neutral, F, prior, refined, names, *, k: int = 3, view=(5.0, 0.0)) -> None:
    """PNG of the ``k`` blendshapes that refinement changed most.

    One row per shape: the transferred shape (before), the refined shape
    (after), both on the actor's neutral, and a heatmap of the per-vertex
    change ``|refined - prior|`` (colour scale shared across rows).

    Parameters
    ----------
    neutral : (n, 3) array
    F : (m, 3) int array
    prior, refined : (s, n, 3) arrays
        Blendshape offsets before and after refinement.
    names : sequence of str
    """
    prior, refined = np.asarray(prior), np.asarray(refined)
    change = np.linalg.norm(refined - prior, axis=2)  # (s, n)
    k = min(k, len(names))
    rows = np.argsort(-change.sum(axis=1))[:k]
    vmax = float(change[rows].max()) or 1.0
    fig, axes = plt.subplots(k, 3, figsize=(9, 3.1 * k), dpi=100, squeeze=False)
    cmap = plt.get_cmap("YlOrRd")  # light where nothing changed, so the shading shows the face
    for r, s in enumerate(rows):
        for c, (title, V, colors) in enumerate((
            ("transferred", neutral + prior[s], None),
            ("refined", neutral + refined[s], None),
            ("change", neutral + refined[s], cmap(np.clip(change[s][F].mean(1) / vmax, 0, 1))[:, :3]),
        )):
            ax = axes[r, c]
            ax.set_aspect("equal")
            ax.axis("off")
            render_mesh(ax, V, F, colors, view=view)
            ax.set_title(f"{names[s]}: {title}", fontsize=9)
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, vmax))
    fig.colorbar(sm, ax=axes[:, 2].tolist(), shrink=0.6, label="|refined - transferred|")
    save_figure(fig, path)
