"""Figures of rig-guided fields: rig over mesh, bone confidence, crosses with singularities.

Headless (matplotlib Agg through :mod:`rigkit.viz.render`). :func:`field_figures`
returns the PNG bytes so a caller can write all outputs only once everything
rendered.
"""

from __future__ import annotations

import io

import matplotlib.pyplot as plt
import numpy as np

from rigkit.viz.render import draw_skeleton, new_figure, project, render_mesh, view_matrix

#: crosses drawn at most
MAX_CROSSES = 1000


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()


def _view(V):
    from rigkit.viz.rig import auto_view

    return auto_view(V)


def rig_figure(V, F, C, BE, view=None, title=None) -> bytes:
    """Mesh (translucent grey) with the skeleton drawn over it."""
    view = _view(V) if view is None else view
    fig, ax = new_figure(title=title)
    render_mesh(ax, V, F, view=view, alpha=0.55)
    draw_skeleton(ax, C, BE, view=view)
    ax.set_title("rig over mesh", fontsize=9)
    return _png(fig)


def confidence_figure(V, F, confidence, view=None, title=None) -> bytes:
    """Faces coloured by their largest bone confidence ``max_b c_{b,f}`` (0 = no alignment)."""
    view = _view(V) if view is None else view
    cmax = confidence.max(axis=1) if confidence.size else np.zeros(len(F))
    cmap = plt.get_cmap("viridis")
    fig, ax = new_figure(title=title)
    render_mesh(ax, V, F, face_colors=cmap(np.clip(cmax, 0, 1))[:, :3], view=view)
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, 1))
    fig.colorbar(sm, ax=ax, fraction=0.04, pad=0.02, label="bone confidence (max over bones)")
    ax.set_title(f"bone confidence: {int((cmax > 0).sum())} of {len(F)} faces > 0", fontsize=9)
    return _png(fig)


def cross_figure(V, F, N, raw, sing_vertices, sing_indices, view=None, title=None, max_crosses=MAX_CROSSES,
                 seed=0) -> bytes:
    """The field as crosses on at most ``max_crosses`` front-facing faces; singularities coloured by index."""
    view = _view(V) if view is None else view
    R = view_matrix(view)
    fig, ax = new_figure(title=title)
    render_mesh(ax, V, F, face_colors=np.full((len(F), 3), 0.85), view=view)
    front = np.flatnonzero(N @ R[2] > 0.2)
    rng = np.random.default_rng(seed)
    pick = front if len(front) <= max_crosses else np.sort(rng.choice(front, max_crosses, replace=False))
    cen = V[F[pick]].mean(axis=1)
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    # segment half-length: a fraction of the spacing between drawn crosses
    total = area[front].sum() if len(front) else area.sum()
    half = 0.45 * np.sqrt(total / max(len(pick), 1))
    segs = []
    for k in (0, 1):
        d = raw[pick, k]
        nrm = np.linalg.norm(d, axis=1, keepdims=True)
        d = np.divide(d, nrm, out=np.zeros_like(d), where=nrm > 0)
        segs.append(np.stack([cen - half * d, cen + half * d], axis=1))
    from matplotlib.collections import LineCollection

    colors = ["tab:red", "tab:blue"]
    for k, s in enumerate(segs):
        P = project(s.reshape(-1, 3), view)[:, :2].reshape(-1, 2, 2)
        ax.add_collection(LineCollection(P, colors=colors[k], linewidths=0.7, zorder=4))
    sv = np.asarray(sing_vertices, dtype=np.int64)
    if len(sv):
        from rigkit.core.operators import vertex_normals

        vis = vertex_normals(V, F)[sv] @ R[2] > 0.0
        S = project(V[sv[vis]], view)
        idx = np.asarray(sing_indices)[vis]
        sc = ax.scatter(S[:, 0], S[:, 1], c=idx / 4.0, cmap="coolwarm", vmin=-0.5, vmax=0.5, s=22,
                        edgecolors="black", linewidths=0.4, zorder=6)
        fig.colorbar(sc, ax=ax, fraction=0.04, pad=0.02, label="singularity index")
    ax.set_title(f"field ({len(pick)} crosses; u red, v blue), {len(sv)} singularities", fontsize=9)
    return _png(fig)


def field_figures(result) -> dict:
    """The three figures of a :class:`rigkit.field.FieldResult` as ``{file name: PNG bytes}``."""
    mesh, sk = result.mesh, result.skeleton
    V, F = mesh.V, mesh.F
    view = _view(V)
    name = mesh.source.split("/")[-1] if mesh.source else "mesh"
    return {
        "rig.png": rig_figure(V, F, sk.C, sk.BE, view=view, title=name),
        "confidence.png": confidence_figure(V, F, result.confidence, view=view, title=name),
        "field.png": cross_figure(V, F, result.frames.N, result.raw, result.sings.vertices, result.sings.indices,
                                  view=view, title=name),
    }
