"""Headless mesh rendering with matplotlib (Agg): orthographic, Lambert shaded,
painter's algorithm. No display, no OpenGL: works on any server.

Typical use::

    fig, ax = new_figure()
    render_mesh(ax, V, F, face_colors=colors, view=(15, -60))
    draw_skeleton(ax, C, BE, view=(15, -60))
    save_figure(fig, "out.png")
"""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402

from rigkit.io.atomic import write_bytes_atomic  # noqa: E402

#: faces drawn at most; larger meshes are drawn with a uniform subset of faces
#: sorted back to front (figures stay fast on 100k-face meshes)
MAX_DRAW_FACES = 60000


def view_matrix(view=(15.0, -60.0)) -> np.ndarray:
    """Rotation (3, 3) whose rows are screen x, screen y and the towards-viewer axis.

    ``view = (elevation, azimuth)`` in degrees, y is up in world space.
    """
    elev, azim = np.radians(view[0]), np.radians(view[1])
    ca, sa, ce, se = np.cos(azim), np.sin(azim), np.cos(elev), np.sin(elev)
    # camera direction (towards viewer) for y-up worlds
    d = np.array([ce * sa, se, ce * ca])
    up = np.array([0.0, 1.0, 0.0])
    x = np.cross(up, d)
    if np.linalg.norm(x) < 1e-9:
        x = np.array([1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(d, x)
    return np.stack([x, y, d])


def project(P, view) -> np.ndarray:
    """Screen coordinates of points.

    Parameters
    ----------
    P : (k, 3) float array
    view : (elevation, azimuth) in degrees (see :func:`view_matrix`).

    Returns
    -------
    (k, 3) float array
        Screen x, screen y and depth (larger is nearer), orthographic.
    """
    return np.asarray(P, dtype=np.float64) @ view_matrix(view).T


def new_figure(n: int = 1, size: float = 5.0, title: str | None = None):
    """A figure with ``n`` side-by-side square axes, axis lines off.

    Parameters
    ----------
    n : int
        Panels.
    size : float
        Inches per panel.
    title : str, optional
        Figure title.

    Returns
    -------
    fig, ax
        ``ax`` is one axes for ``n = 1``, else an array of ``n``.
    """
    fig, axes = plt.subplots(1, n, figsize=(size * n, size), dpi=110)
    for ax in np.atleast_1d(axes):
        ax.set_aspect("equal")
        ax.axis("off")
    if title:
        fig.suptitle(title)
    return fig, axes


def render_mesh(ax, V, F, face_colors=None, view=(15.0, -60.0), shade=True, alpha=1.0, edgecolor="none"):
    """Draw triangles ``(V, F)`` onto ``ax``.

    Parameters
    ----------
    face_colors : (m, 3) or (m, 4) RGB(A) in [0, 1], optional
        One colour per face (default light grey).
    view : (elevation, azimuth) in degrees.
    shade : bool
        Multiply colours by a Lambert term (head light, two-sided).
    """
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F)
    S = project(V, view)
    if face_colors is None:
        face_colors = np.full((len(F), 3), 0.8)
    face_colors = np.asarray(face_colors, dtype=np.float64)
    keep = np.arange(len(F))
    if len(F) > MAX_DRAW_FACES:
        keep = np.linspace(0, len(F) - 1, MAX_DRAW_FACES).astype(int)
    Fk = F[keep]
    tri = S[Fk]  # (m, 3, 3)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    nn = np.linalg.norm(n, axis=1)
    lam = np.abs(n[:, 2]) / np.where(nn > 0, nn, 1.0)
    col = face_colors[keep].copy()
    if shade:
        col[:, :3] *= (0.25 + 0.75 * lam)[:, None]
    order = np.argsort(tri[:, :, 2].mean(axis=1))  # far to near
    pc = PolyCollection(tri[order, :, :2], facecolors=np.clip(col[order], 0, 1), edgecolors=edgecolor,
                        linewidths=0.1, alpha=alpha, antialiased=False)
    ax.add_collection(pc)
    lo, hi = S[:, :2].min(0), S[:, :2].max(0)
    pad = 0.03 * (hi - lo).max()
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    return pc


def draw_skeleton(ax, C, BE, view=(15.0, -60.0), color="black", joint_color="gold", width=2.5):
    """Draw bones as lines and joints as dots over whatever is on ``ax``.

    Parameters
    ----------
    ax : matplotlib axes
    C : (j, 3) float array
        Joints; only those on a bone are drawn.
    BE : (b, 2) int array
        Bones.
    view : (elevation, azimuth) in degrees, the same as the mesh's.
    color, joint_color : matplotlib colours
    width : float
        Bone line width in points.
    """
    S = project(C, view)
    segs = S[np.asarray(BE)][:, :, :2]
    ax.add_collection(LineCollection(segs, colors=color, linewidths=width, zorder=5))
    used = np.unique(np.asarray(BE))
    ax.scatter(S[used, 0], S[used, 1], s=18, c=joint_color, edgecolors="black", linewidths=0.6, zorder=6)


def bone_colors(b: int) -> np.ndarray:
    """``b`` distinct RGB colours (b, 3) in [0, 1]: tab10, or tab20 beyond 10 bones (cycling after 20)."""
    cmap = plt.get_cmap("tab20" if b > 10 else "tab10")
    return np.asarray([cmap(i % cmap.N)[:3] for i in range(b)])


def save_figure(fig, path) -> None:
    """Write ``fig`` to ``path`` as a PNG (atomically: a reader never sees half a file) and close it."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight")
    plt.close(fig)
    write_bytes_atomic(path, buf.getvalue())
