"""Figures of rig-guided fields: rig over mesh, bone confidence, crosses with singularities.

Headless (matplotlib Agg through :mod:`rigkit.viz.render`). Every function
returns PNG bytes and writes nothing: :func:`field_figures` renders the three
figures of a :class:`rigkit.field.FieldResult`, and the caller hands them to
:func:`rigkit.field.write_field_outputs` (``figures=``), which writes them
with the field's files once everything is rendered.
"""

from __future__ import annotations

import io

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection

from rigkit.core.geometry import face_areas
from rigkit.core.operators import vertex_normals
from rigkit.viz.render import draw_skeleton, new_figure, project, render_mesh, view_matrix
from rigkit.viz.rig import auto_view

#: crosses drawn at most
MAX_CROSSES = 1000


def _png(fig) -> bytes:
    """``fig`` as PNG bytes; closes it."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()


def rig_figure(V, F, C, BE, view=None, title=None) -> bytes:
    """Mesh (translucent grey) with the skeleton drawn over it.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    C : (j, 3) float array
        Joint positions.
    BE : (b, 2) int array
        Bones as joint index pairs.
    view : (elevation, azimuth) in degrees, optional
        Default :func:`rigkit.viz.rig.auto_view`.
    title : str, optional

    Returns
    -------
    bytes
        The PNG file.
    """
    view = auto_view(V) if view is None else view
    fig, ax = new_figure(title=title)
    render_mesh(ax, V, F, view=view, alpha=0.55)
    draw_skeleton(ax, C, BE, view=view)
    ax.set_title("rig over mesh", fontsize=9)
    return _png(fig)


def confidence_figure(V, F, confidence, view=None, title=None) -> bytes:
    """Faces coloured by their largest bone confidence ``max_b c_{b,f}`` (0 = no alignment).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    confidence : (m, b) float array
        Bone confidence per (face, bone), in [0, 1].
    view : (elevation, azimuth) in degrees, optional
    title : str, optional

    Returns
    -------
    bytes
        The PNG file.
    """
    view = auto_view(V) if view is None else view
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
    """The field as crosses on at most ``max_crosses`` front-facing faces; singularities coloured by index.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    N : (m, 3) float array
        Unit face normals (faces facing the viewer get crosses).
    raw : (m, 4, 3) float array
        The field's vectors (``u, v, -u, -v``); ``u`` is drawn red, ``v`` blue.
    sing_vertices : (k,) int array
    sing_indices : (k,) int array
        Singularity indices in units of 1/4.
    view : (elevation, azimuth) in degrees, optional
    title : str, optional
    max_crosses : int
        Faces drawn at most, picked at random (``seed``) when there are more.
    seed : int

    Returns
    -------
    bytes
        The PNG file.
    """
    view = auto_view(V) if view is None else view
    R = view_matrix(view)
    fig, ax = new_figure(title=title)
    render_mesh(ax, V, F, face_colors=np.full((len(F), 3), 0.85), view=view)
    front = np.flatnonzero(N @ R[2] > 0.2)
    rng = np.random.default_rng(seed)
    pick = front if len(front) <= max_crosses else np.sort(rng.choice(front, max_crosses, replace=False))
    cen = V[F[pick]].mean(axis=1)
    area = face_areas(V, F)
    # segment half-length: a fraction of the spacing between drawn crosses
    total = area[front].sum() if len(front) else area.sum()
    half = 0.45 * np.sqrt(total / max(len(pick), 1))
    segs = []
    for k in (0, 1):
        d = raw[pick, k]
        nrm = np.linalg.norm(d, axis=1, keepdims=True)
        d = np.divide(d, nrm, out=np.zeros_like(d), where=nrm > 0)
        segs.append(np.stack([cen - half * d, cen + half * d], axis=1))
    colors = ["tab:red", "tab:blue"]
    for k, s in enumerate(segs):
        P = project(s.reshape(-1, 3), view)[:, :2].reshape(-1, 2, 2)
        ax.add_collection(LineCollection(P, colors=colors[k], linewidths=0.7, zorder=4))
    sv = np.asarray(sing_vertices, dtype=np.int64)
    if len(sv):
        vis = vertex_normals(V, F)[sv] @ R[2] > 0.0
        S = project(V[sv[vis]], view)
        idx = np.asarray(sing_indices)[vis]
        sc = ax.scatter(S[:, 0], S[:, 1], c=idx / 4.0, cmap="coolwarm", vmin=-0.5, vmax=0.5, s=22,
                        edgecolors="black", linewidths=0.4, zorder=6)
        fig.colorbar(sc, ax=ax, fraction=0.04, pad=0.02, label="singularity index")
    ax.set_title(f"field ({len(pick)} crosses; u red, v blue), {len(sv)} singularities", fontsize=9)
    return _png(fig)


def field_figures(result) -> dict[str, bytes]:
    """The three figures of a field, from one view.

    Parameters
    ----------
    result : rigkit.field.FieldResult

    Returns
    -------
    dict
        ``{"rig.png": ..., "confidence.png": ..., "field.png": ...}``, PNG
        bytes, ready for :func:`rigkit.field.write_field_outputs`.
    """
    mesh, sk = result.mesh, result.skeleton
    V, F = mesh.V, mesh.F
    view = auto_view(V)
    name = mesh.source.split("/")[-1] if mesh.source else "mesh"
    return {
        "rig.png": rig_figure(V, F, sk.C, sk.BE, view=view, title=name),
        "confidence.png": confidence_figure(V, F, result.confidence, view=view, title=name),
        "field.png": cross_figure(V, F, result.frames.N, result.raw, result.sings.vertices, result.sings.indices,
                                  view=view, title=name),
    }
