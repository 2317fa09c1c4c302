"""How close an estimated blendshape rig is to the truth: the naive copy baseline and the blendshape error.

The benchmark metric (``bench/face.py``, the tests) is the relative
blendshape error over the vertices some true shape moves,

``e(B, B*) = sqrt(sum_i ||B_i - B*_i||^2 / sum_i ||B*_i||^2)``,

with both rigs' offsets in the actor's frame; the baseline is the generic
offsets copied onto the actor (:func:`naive_copy`).
"""

from __future__ import annotations

import numpy as np

from rigkit.face.align import procrustes
from rigkit.face.blendshapes import BlendshapeRig


def naive_copy(generic: BlendshapeRig, neutral) -> np.ndarray:
    """The generic offsets copied onto an actor, turned into the actor's frame (rotation of the best similarity).

    Parameters
    ----------
    generic : BlendshapeRig
    neutral : (n, 3) float array
        The actor's neutral.

    Returns
    -------
    (k, n, 3) float array
    """
    R, _, _ = procrustes(generic.neutral, np.asarray(neutral, dtype=np.float64), scale=True)
    return generic.deltas @ R.T


def moving_vertices(deltas, threshold: float = 0.01) -> np.ndarray:
    """Vertices some shape moves by more than ``threshold`` times that shape's largest offset.

    Parameters
    ----------
    deltas : (k, n, 3) float array
    threshold : float

    Returns
    -------
    int array of vertex indices, sorted
    """
    nrm = np.linalg.norm(np.asarray(deltas), axis=2)  # (k, n)
    return np.nonzero((nrm > threshold * nrm.max(axis=1, keepdims=True)).any(axis=0))[0]


def blendshape_error(estimate, true, shapes=None, vertices=None) -> float:
    """Relative blendshape error ``sqrt(sum_i ||B_i - B*_i||^2 / sum_i ||B*_i||^2)``.

    Parameters
    ----------
    estimate, true : (k, n, 3) float arrays
        Estimated and true offsets, both in the actor's frame.
    shapes : int or bool array, optional
        Shapes to include (default all), e.g. those active in some scan.
    vertices : int array, optional
        Vertices to include (default :func:`moving_vertices` of ``true``: the
        face, not the back of the head that no shape moves).

    Returns
    -------
    float (0 when the true offsets are all zero)

    Notes
    -----
    The ratio of norms, not of squared norms (which would make "half" easier).
    """
    E, T = np.asarray(estimate, dtype=np.float64), np.asarray(true, dtype=np.float64)
    if shapes is not None:
        E, T = E[shapes], T[shapes]
    v = moving_vertices(true) if vertices is None else vertices
    den = float(np.sum(T[:, v] ** 2))
    return float(np.sqrt(np.sum((E[:, v] - T[:, v]) ** 2) / den)) if den > 0 else 0.0
