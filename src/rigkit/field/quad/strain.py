"""Deformation-aware alignment: the directions in which the skin stretches when the joints bend.

A quad whose sides follow the principal stretch directions of a deformation
keeps its right angles to first order (the principal directions of the right
Cauchy-Green tensor ``C = J^T J`` stay orthogonal after the map); the
bone-projection field only approximates them (skinning shears the neutral
sides of a bent joint, where axis-aligned quads lose their right angles).

:func:`bend_poses` bends every main joint (a non-root bone whose blend zone
holds a share of the vertices) about a few axes across the bone, both ways;
:func:`strain_crosses` measures, per face and pose, the principal stretch
direction ``theta`` and the anisotropy ``sigma1 - sigma2`` of the skinned
deformation and sums ``(sigma1 - sigma2) exp(4 i theta)`` over the poses (a
stretch and a compression along the same line give the same cross);
:func:`blend_with_field` mixes that with the rig field, face by face, with
the confidence ``|z| / (|z| + kappa)``: near the joints the strain decides,
on rigid parts (no strain) the bone projection does.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.skeleton import Skeleton
from rigkit.core.transforms import axis_angle_quat
from rigkit.field.frames import face_frames
from rigkit.field.quad.base import normalized, tangent_basis
from rigkit.skinning.deform import pose_vertices


def subtree_mask(skeleton: Skeleton, b: int) -> np.ndarray:
    """Bone ``b`` and its descendants, as a mask over the bones.

    Examples
    --------
    >>> skel = Skeleton([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], [[0, 1], [1, 2], [2, 3]])
    >>> subtree_mask(skel, 1).tolist()
    [False, True, True]
    """
    P = skeleton.tree.P
    m = np.zeros(skeleton.n_bones, bool)
    m[b] = True
    for _ in range(skeleton.n_bones):  # over bones (a few dozen), not vertices
        m |= (P >= 0) & m[np.maximum(P, 0)]
    return m


def main_joints(skeleton: Skeleton, W: np.ndarray, share: float = 0.02) -> list[int]:
    """Non-root bones whose blend zone (child-subtree weight in (0.1, 0.9)) holds at least ``share`` of the vertices.

    Examples
    --------
    >>> skel = Skeleton([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1], [1, 2]])
    >>> W = np.array([[1.0, 0], [0.5, 0.5], [0, 1.0]])
    >>> main_joints(skel, W)
    [1]
    """
    out = []
    for b in range(skeleton.n_bones):
        if skeleton.tree.P[b] < 0:
            continue
        w = W[:, subtree_mask(skeleton, b)].sum(1)
        if np.mean((w > 0.1) & (w < 0.9)) >= share:
            out.append(b)
    return out


def bend_poses(skeleton: Skeleton, W: np.ndarray, angle_deg: float = 60.0, axes: int = 2) -> list[np.ndarray]:
    """Sample poses: each main joint bent by ``+-angle_deg`` about ``axes`` directions across its bone.

    The axes are spread evenly (180 / ``axes`` degrees apart) in the plane
    perpendicular to the bone, starting from an arbitrary one.

    Returns
    -------
    list of (b, 4) float
        Relative bone rotations (identity except the bent bone).

    Examples
    --------
    >>> skel = Skeleton([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1], [1, 2]])
    >>> W = np.array([[1.0, 0], [0.5, 0.5], [0, 1.0]])
    >>> poses = bend_poses(skel, W)
    >>> len(poses), poses[0].shape
    (4, (2, 4))
    """
    heads, tails = skeleton.C[skeleton.tree.BE[:, 0]], skeleton.C[skeleton.tree.BE[:, 1]]
    out = []
    for b in main_joints(skeleton, W):
        d = normalized((tails[b] - heads[b])[None])
        B1, B2 = tangent_basis(d)
        for k in range(axes):
            phi = np.pi * k / axes
            axis = np.cos(phi) * B1[0] + np.sin(phi) * B2[0]
            for sign in (1.0, -1.0):
                Q = np.tile([0.0, 0, 0, 1], (skeleton.n_bones, 1))
                Q[b] = axis_angle_quat(axis, sign * np.radians(angle_deg))
                out.append(Q)
    return out


def strain_crosses(V: np.ndarray, F: np.ndarray, W: np.ndarray, skeleton: Skeleton, poses,
                   deformers=("lbs", "dqs")) -> np.ndarray:
    """Sum over poses (and deformers) of ``(sigma1 - sigma2) exp(4 i theta)`` per face.

    ``theta`` is the principal stretch direction of the skinned deformation
    in the face's frame (:func:`~rigkit.field.frames.face_frames`), ``sigma1 >= sigma2`` its
    principal stretches.

    Returns
    -------
    (m,) complex
        Divided by the number of poses per joint and deformers (so a face
        deformed by one joint's poses gets about its mean anisotropy).

    Examples
    --------
    The rest pose does not stretch anything:

    >>> skel = Skeleton([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1], [1, 2]])
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> W = np.array([[1.0, 0], [1, 0], [1, 0]])
    >>> z = strain_crosses(V, F, W, skel, [np.tile([0.0, 0, 0, 1], (2, 1))])
    >>> bool(abs(z[0]) < 1e-12)
    True
    """
    fr = face_frames(V, F)
    T1, T2 = fr.B1, fr.B2
    e1 = V[F[:, 1]] - V[F[:, 0]]
    e2 = V[F[:, 2]] - V[F[:, 0]]
    R = np.stack([np.stack([(e1 * T1).sum(1), (e1 * T2).sum(1)], 1),
                  np.stack([(e2 * T1).sum(1), (e2 * T2).sum(1)], 1)], 2)  # (m, 2, 2): columns = rest sides in 2D
    det = R[:, 0, 0] * R[:, 1, 1] - R[:, 0, 1] * R[:, 1, 0]
    ok = np.abs(det) > 1e-300
    Rinv = np.zeros_like(R)
    Rinv[ok] = np.linalg.inv(R[ok])
    z = np.zeros(len(F), complex)
    joints = max(1, len(main_joints(skeleton, W)))
    n = 0
    for Q in poses:
        for deformer in deformers:
            Y = pose_vertices(V, W, skeleton, Q, deformer)
            D = np.stack([Y[F[:, 1]] - Y[F[:, 0]], Y[F[:, 2]] - Y[F[:, 0]]], 2)  # (m, 3, 2)
            J = D @ Rinv  # (m, 3, 2): rest 2D -> posed 3D
            C = np.einsum("mki,mkj->mij", J, J)
            a, b, c = C[:, 0, 0], C[:, 0, 1], C[:, 1, 1]
            tr, dif = a + c, np.hypot(a - c, 2 * b)
            s1 = np.sqrt(np.maximum(0.5 * (tr + dif), 0))
            s2 = np.sqrt(np.maximum(0.5 * (tr - dif), 0))
            theta = 0.5 * np.arctan2(2 * b, a - c)
            z += np.where(ok, (s1 - s2) * np.exp(4j * theta), 0)
            n += 1
    return z * joints / max(n, 1)


def field_crosses(V: np.ndarray, F: np.ndarray, raw: np.ndarray) -> np.ndarray:
    """A per-face field (``raw``, (m, k, 3)) as unit ``exp(4 i theta)`` in the faces' frames.

    The frames are those of :func:`~rigkit.field.frames.face_frames`.

    Examples
    --------
    >>> raw = np.array([[[0.0, 1, 0], [-1, 0, 0], [0, -1, 0], [1, 0, 0]]])
    >>> z = field_crosses(np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]]), raw)
    >>> np.round(z, 6).tolist()
    [(1+0j)]
    """
    fr = face_frames(V, F)
    T1, T2 = fr.B1, fr.B2
    x = np.einsum("mkd,md->mk", raw, T1)
    y = np.einsum("mkd,md->mk", raw, T2)
    z4 = (x + 1j * y) ** 4
    r = np.abs(z4)
    s = np.divide(z4, r, out=np.zeros_like(z4), where=r > 0).sum(1)
    r = np.abs(s)
    return np.divide(s, r, out=np.ones_like(s), where=r > 0)


def blend_with_field(V: np.ndarray, F: np.ndarray, raw: np.ndarray, zs: np.ndarray, kappa: float) -> tuple[np.ndarray, np.ndarray]:
    """Per face, the cross ``c zs/|zs| + (1 - c) z_field`` with ``c = |zs| / (|zs| + kappa)``, as a (m, 1, 3) field.

    Returns
    -------
    raw : (m, 1, 3) float
        One unit direction per face (the cross it spans).
    c : (m,) float
        The strain's share per face.

    Examples
    --------
    No strain: the field is kept.

    >>> raw = np.array([[[0.0, 1, 0], [-1, 0, 0], [0, -1, 0], [1, 0, 0]]])
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> out, c = blend_with_field(V, np.array([[0, 1, 2]]), raw, np.zeros(1, complex), 0.1)
    >>> float(c[0]), bool(np.isclose(np.abs(out[0, 0] @ raw[0].T).max(), 1))
    (0.0, True)
    """
    fr = face_frames(V, F)
    T1, T2 = fr.B1, fr.B2
    zf = field_crosses(V, F, raw)
    r = np.abs(zs)
    c = r / (r + kappa)
    zu = np.divide(zs, r, out=np.zeros_like(zs), where=r > 0)
    z = c * zu + (1 - c) * zf
    z = np.where(np.abs(z) > 1e-9, z, zf)
    th = np.angle(z) / 4.0
    return (np.cos(th)[:, None] * T1 + np.sin(th)[:, None] * T2)[:, None, :], c
