"""Figures of rigs: mesh coloured by dominant bone or one bone's weight, skeleton over it."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from rigkit.viz.render import bone_colors, draw_skeleton, new_figure, render_mesh, save_figure


def auto_view(V) -> tuple[float, float]:
    """A front-ish view looking along the mesh's thinnest axis, slightly raised.

    Parameters
    ----------
    V : (n, 3) float array

    Returns
    -------
    (elevation, azimuth) in degrees, for :func:`rigkit.viz.render.view_matrix`.
    """
    ext = np.ptp(np.asarray(V), axis=0)
    thin = int(np.argmin(ext))
    return {0: (10.0, 80.0), 1: (80.0, 0.0), 2: (10.0, -10.0)}[thin]


def weight_face_colors(F, W, bone=None) -> np.ndarray:
    """Per-face colours: the bones' colours blended by weight, or a heatmap of one bone.

    Parameters
    ----------
    F : (m, 3) int array
    W : (n, b) float array
        Skinning weights; a face takes the mean of its corners' rows.
    bone : int, optional
        Show this bone's weight on the ``inferno`` colour map instead.

    Returns
    -------
    (m, 3) float array
        RGB in [0, 1] (for ``bone=None``, when rows sum to 1).
    """
    Wf = np.asarray(W)[np.asarray(F)].mean(axis=1)  # (m, b)
    if bone is None:
        return Wf @ bone_colors(Wf.shape[1])
    return plt.get_cmap("inferno")(np.clip(Wf[:, bone], 0, 1))[:, :3]


def plot_rig(path, V, F, W, C, BE, *, bone=None, title=None, posed=None, view=None) -> None:
    """Write a PNG of the rig: the mesh coloured by weights with the skeleton over it.

    Parameters
    ----------
    path : str or path-like
        The PNG to write (atomically).
    V : (n, 3) float array
    F : (m, 3) int array
    W : (n, b) float array
    C : (j, 3) float array
    BE : (b, 2) int array
        The rest mesh, weights and skeleton.
    bone : int, optional
        Show one bone's weight (see :func:`weight_face_colors`).
    title : str, optional
    posed : tuple (V2, C2), optional
        Posed vertices and joints, drawn in a second panel with the rest
        pose's colours.
    view : (elevation, azimuth), optional
        Default :func:`auto_view` of ``V``.
    """
    view = auto_view(V) if view is None else view
    colors = weight_face_colors(F, W, bone)
    fig, axes = new_figure(2 if posed is not None else 1, title=title)
    axes = np.atleast_1d(axes)
    render_mesh(axes[0], V, F, colors, view=view, alpha=0.85)
    draw_skeleton(axes[0], C, BE, view=view)
    axes[0].set_title("rest pose, " + ("dominant bone" if bone is None else f"weight of bone {bone}"), fontsize=9)
    if posed is not None:
        V2, C2 = posed
        render_mesh(axes[1], V2, F, colors, view=view, alpha=0.85)
        draw_skeleton(axes[1], C2, BE, view=view)
        axes[1].set_title("posed", fontsize=9)
    save_figure(fig, path)
