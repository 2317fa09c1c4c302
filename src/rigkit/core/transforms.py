"""Rotations as unit quaternions ``(x, y, z, w)`` (libigl's order) and rigid transforms.

Every module that rotates (posing, sketch editing, the web studio, glTF) uses
these; none keeps its own copy.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError


def quat_normalize(Q, source=None) -> np.ndarray:
    """Unit quaternions ``(x, y, z, w)``; zero or non-finite ones are an error."""
    Q = np.asarray(Q, dtype=np.float64)
    if Q.ndim != 2 or Q.shape[1] != 4:
        raise InputError(f"quaternions must be (b, 4), got {Q.shape}", source)
    if not np.isfinite(Q).all():
        raise InputError("pose contains NaN or infinite values", source)
    n = np.linalg.norm(Q, axis=1, keepdims=True)
    if (n < 1e-12).any():
        raise InputError(f"quaternion {int(np.argmin(n))} has zero length", source)
    return Q / n


def quat_to_matrix(Q) -> np.ndarray:
    """Rotation matrices (b, 3, 3) of unit quaternions ``(x, y, z, w)``."""
    x, y, z, w = np.moveaxis(np.asarray(Q, dtype=np.float64), -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )


def matrix_to_quat(R) -> np.ndarray:
    """Unit quaternions ``(x, y, z, w)`` of rotation matrices (b, 3, 3) (Shepperd's method)."""
    R = np.asarray(R, dtype=np.float64)
    tr = np.trace(R, axis1=-2, axis2=-1)
    diag = np.diagonal(R, axis1=-2, axis2=-1)
    # candidates: 4*w^2, 4*x^2, 4*y^2, 4*z^2 (one of them is at least 1)
    cand = np.stack([1 + tr, 1 + 2 * diag[..., 0] - tr, 1 + 2 * diag[..., 1] - tr, 1 + 2 * diag[..., 2] - tr], -1)
    k = np.argmax(cand, axis=-1)
    s = np.sqrt(np.maximum(np.take_along_axis(cand, k[..., None], -1)[..., 0], 1e-300))
    q = np.empty(R.shape[:-2] + (4,))
    r = lambda i, j: R[..., i, j]  # noqa: E731
    # w largest
    qw = np.stack([r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1), s * s], -1) / (2 * s)[..., None]
    qx = np.stack([s * s, r(0, 1) + r(1, 0), r(0, 2) + r(2, 0), r(2, 1) - r(1, 2)], -1) / (2 * s)[..., None]
    qy = np.stack([r(0, 1) + r(1, 0), s * s, r(1, 2) + r(2, 1), r(0, 2) - r(2, 0)], -1) / (2 * s)[..., None]
    qz = np.stack([r(0, 2) + r(2, 0), r(1, 2) + r(2, 1), s * s, r(1, 0) - r(0, 1)], -1) / (2 * s)[..., None]
    for idx, cand_q in enumerate((qw, qx, qy, qz)):
        sel = k == idx
        q[sel] = cand_q[sel]
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def quat_mul(a, b) -> np.ndarray:
    """Hamilton product of quaternions ``(x, y, z, w)`` (broadcasting)."""
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        -1,
    )


def axis_angle_quat(axis, angle) -> np.ndarray:
    """Quaternion ``(x, y, z, w)`` rotating by ``angle`` radians about ``axis``."""
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    half = 0.5 * np.asarray(angle, dtype=np.float64)
    return np.concatenate([axis * np.sin(half)[..., None], np.cos(half)[..., None]], -1)
