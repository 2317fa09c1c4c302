"""Projected bones, per-face bone weights and bone confidence.

For face ``f`` and bone ``b`` (unit direction ``b^``):

* projected bone ``v_{b,f}``: ``b^`` projected onto the face plane, normalised,
  as a complex number in the face frame (zero when the bone is normal to the
  face; such a pair has zero confidence anyway);
* face weight ``w_{b,f}``: mean of the three vertex weights of bone ``b``;
* perpendicularity ``p_{b,f} = 1 - |b^ . n_f|`` (the absolute value makes it
  independent of the normal's orientation);
* dominance ``d_f = 1 - (w_(1) - w_(2))``, one minus the gap between the largest
  and second largest face weight;
* confidence ``c_{b,f} = p_{b,f} d_f`` where both are ``>= 0.5``, else 0.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.skeleton import Skeleton
from rigkit.field.frames import FaceFrames

#: both perpendicularity and dominance must reach this for a non-zero confidence
CONFIDENCE_THRESHOLD = 0.5


def bone_directions(skeleton: Skeleton) -> np.ndarray:
    """Unit direction of every bone, from its first joint to its second.

    Parameters
    ----------
    skeleton : Skeleton

    Returns
    -------
    D : (b, 3) float array
        ``(C[BE[:, 1]] - C[BE[:, 0]]) / |...|``.
    """
    D = skeleton.C[skeleton.BE[:, 1]] - skeleton.C[skeleton.BE[:, 0]]
    return D / np.linalg.norm(D, axis=1)[:, None]


def project_bones(frames: FaceFrames, skeleton: Skeleton) -> tuple[np.ndarray, np.ndarray]:
    """Bones projected into every face.

    Parameters
    ----------
    frames : FaceFrames
    skeleton : Skeleton

    Returns
    -------
    v : (m, b) complex array
        Unit projected bone direction in each face frame (0 where undefined).
    p : (m, b) float array
        Perpendicularity ``1 - |b^ . n_f|`` in [0, 1].
    """
    D = bone_directions(skeleton)

    def dots(X):  # (m, 3) x (b, 3) -> (m, b); elementwise: BLAS threads cost more than they give at inner size 3
        out = X[:, 0:1] * D[:, 0]
        out += X[:, 1:2] * D[:, 1]
        out += X[:, 2:3] * D[:, 2]
        return out

    x = dots(frames.B1)  # in-plane components
    y = dots(frames.B2)
    r = np.sqrt(x * x + y * y)
    inv = np.divide(1.0, r, out=np.zeros_like(r), where=r > 1e-12)
    v = np.empty(x.shape, np.complex128)
    np.multiply(x, inv, out=v.real)
    np.multiply(y, inv, out=v.imag)
    p = np.abs(dots(frames.N))
    np.subtract(1.0, p, out=p)
    return v, np.clip(p, 0.0, 1.0, out=p)


def face_weights(F: np.ndarray, W: np.ndarray) -> np.ndarray:
    """Per-face bone weights: the mean of the face's three vertex weights.

    Parameters
    ----------
    F : (m, 3) int array
    W : (n, b) float array
        Per-vertex weights.

    Returns
    -------
    Wf : (m, b) float array
    """
    W = np.asarray(W)
    F = np.asarray(F)
    return (W[F[:, 0]] + W[F[:, 1]] + W[F[:, 2]]) / 3.0


def dominance(Wf: np.ndarray) -> np.ndarray:
    """Dominance ``1 - (largest - second largest)`` face weight, per face.

    Parameters
    ----------
    Wf : (m, b) float array
        Face weights.

    Returns
    -------
    d : (m,) float array
        ``1 - (w_(1) - w_(2))``; with one bone, ``1 - w``.
    """
    if Wf.shape[1] == 1:
        return 1.0 - Wf[:, 0]
    top2 = -np.partition(-Wf, 1, axis=1)[:, :2]
    return 1.0 - (top2[:, 0] - top2[:, 1])


def bone_confidence(frames: FaceFrames, F: np.ndarray, skeleton: Skeleton, W: np.ndarray):
    """Projected bones, face weights and confidence for every (face, bone) pair.

    Parameters
    ----------
    frames : FaceFrames
    F : (m, 3) int array
    skeleton : Skeleton
    W : (n, b) float array
        Per-vertex skinning weights.

    Returns
    -------
    v : (m, b) complex array
        Unit projected bones.
    Wf : (m, b) float array
        Face weights.
    c : (m, b) float array
        Confidence ``p d`` where ``p >= 0.5`` and ``d >= 0.5``, else 0.
    """
    v, p = project_bones(frames, skeleton)
    Wf = face_weights(F, W)
    d = dominance(Wf)[:, None]
    # v = 0 exactly where the bone is normal to the face (then p = 0 < threshold as well)
    keep = (p >= CONFIDENCE_THRESHOLD) & (d >= CONFIDENCE_THRESHOLD) & ((v.real != 0) | (v.imag != 0))
    c = np.where(keep, p * d, 0.0)
    return v, Wf, c
