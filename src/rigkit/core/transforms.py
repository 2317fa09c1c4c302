"""Rotations as unit quaternions ``(x, y, z, w)`` (libigl's order), and rigid transforms as dual quaternions.

Every module that rotates (posing, sketch editing, the web studio, glTF) uses
these; none keeps its own copy.

A rigid transform ``x -> R x + t`` is the unit dual quaternion
``q0 + eps qe`` with ``q0`` the rotation's quaternion and
``qe = (t, 0) q0 / 2`` (Kavan et al. 2007); :func:`dual_quat_from_rigid` and
:func:`dual_quat_to_rigid` convert between the two.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError


def quat_normalize(Q, source=None) -> np.ndarray:
    """Unit quaternions; zero or non-finite ones are an error.

    Parameters
    ----------
    Q : (b, 4) float array
        Quaternions ``(x, y, z, w)``, of any non-zero length.
    source : str, optional
        File or argument named in errors.

    Returns
    -------
    (b, 4) float array
        ``Q`` divided by the row norms.

    Raises
    ------
    InputError
        Wrong shape, NaN or infinite values, or a zero quaternion.

    Examples
    --------
    >>> quat_normalize([[0.0, 0, 0, 2], [0, 3, 0, 4]]).tolist()
    [[0.0, 0.0, 0.0, 1.0], [0.0, 0.6, 0.0, 0.8]]
    """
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
    """Rotation matrices of unit quaternions.

    Parameters
    ----------
    Q : (..., 4) float array
        Unit quaternions ``(x, y, z, w)``.

    Returns
    -------
    (..., 3, 3) float array

    Examples
    --------
    A quarter turn about z maps x to y:

    >>> R = quat_to_matrix(axis_angle_quat([0, 0, 1], np.pi / 2))
    >>> np.round(R @ [1, 0, 0], 12).tolist()
    [0.0, 1.0, 0.0]
    """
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
    """Unit quaternions of rotation matrices (Shepperd's method).

    Parameters
    ----------
    R : (..., 3, 3) float array
        Rotation matrices.

    Returns
    -------
    (..., 4) float array
        Unit quaternions ``(x, y, z, w)``; of the two, ``q`` and ``-q``, the one
        whose largest component is positive.

    Notes
    -----
    The component with the largest square (``4 w^2 = 1 + tr R`` and three
    similar expressions) is taken from the diagonal and the others from the
    off-diagonal entries, so no square root of a small number is taken.

    Examples
    --------
    >>> np.round(matrix_to_quat(np.diag([-1.0, -1, 1])), 12).tolist()  # half turn about z
    [0.0, 0.0, 1.0, 0.0]
    """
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
    """Hamilton product ``a b`` of quaternions (broadcasting).

    Parameters
    ----------
    a, b : (..., 4) float arrays
        Quaternions ``(x, y, z, w)``.

    Returns
    -------
    (..., 4) float array
        The rotation ``b`` followed by ``a``, for unit quaternions.

    Examples
    --------
    ``i j = k``:

    >>> quat_mul([1.0, 0, 0, 0], [0.0, 1, 0, 0]).tolist()
    [0.0, 0.0, 1.0, 0.0]
    """
    ax, ay, az, aw = np.moveaxis(np.asarray(a), -1, 0)
    bx, by, bz, bw = np.moveaxis(np.asarray(b), -1, 0)
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        -1,
    )


def quat_conj(Q) -> np.ndarray:
    """Conjugate quaternions ``(-x, -y, -z, w)``: the inverse rotation of a unit quaternion.

    Parameters
    ----------
    Q : (..., 4) float array

    Returns
    -------
    (..., 4) float array

    Examples
    --------
    >>> q = axis_angle_quat([0, 1, 0], 0.3)
    >>> np.allclose(quat_mul(q, quat_conj(q)), [0, 0, 0, 1])
    True
    """
    return np.asarray(Q, dtype=np.float64) * np.array([-1.0, -1.0, -1.0, 1.0])

def quat_reflect(Q, normal) -> np.ndarray:
    """Rotations conjugated by the reflection ``M = I - 2 n n^T``: ``M R M`` is the rotation ``(-M v, w)``.

    Examples
    --------
    A quarter turn about ``z`` mirrored in the plane ``x = 0`` turns the other way:

    >>> s = np.sqrt(0.5)
    >>> (np.round(quat_reflect(np.array([[0, 0, s, s]]), [1.0, 0, 0]), 6) + 0.0).tolist()
    [[0.0, 0.0, -0.707107, 0.707107]]
    """
    n = np.asarray(normal, dtype=np.float64)
    n = n / np.linalg.norm(n)
    M = np.eye(3) - 2.0 * np.outer(n, n)
    Q = np.asarray(Q, dtype=np.float64).reshape(-1, 4)
    return np.column_stack([-(Q[:, :3] @ M.T), Q[:, 3]])


def quat_slerp(q0, q1, t: float) -> np.ndarray:
    """Per-row spherical linear interpolation of unit quaternions (the shorter arc), ``t`` in [0, 1].

    Examples
    --------
    >>> s = np.sqrt(0.5)
    >>> np.round(quat_slerp(np.array([[0, 0, 0, 1.0]]), np.array([[0, 0, 1.0, 0]]), 0.5), 6).tolist()
    [[0.0, 0.0, 0.707107, 0.707107]]
    """
    q0 = np.asarray(q0, dtype=np.float64)
    q1 = np.asarray(q1, dtype=np.float64).copy()
    d = np.einsum("ij,ij->i", q0, q1)
    q1[d < 0] *= -1.0
    d = np.abs(d)
    theta = np.arccos(np.clip(d, -1.0, 1.0))
    sin = np.sin(theta)
    small = sin < 1e-9
    a = np.where(small, 1.0 - t, np.sin((1.0 - t) * theta) / np.where(small, 1.0, sin))
    b = np.where(small, t, np.sin(t * theta) / np.where(small, 1.0, sin))
    out = a[:, None] * q0 + b[:, None] * q1
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def hemisphere_continuous(Qs) -> np.ndarray:
    """Key poses ``(k, b, 4)`` with each key's quaternion signs flipped to lie within 90 degrees of the previous.

    The same rotations; a player that interpolates the raw components or
    does not take the shorter arc then still turns the short way.

    Examples
    --------
    >>> hemisphere_continuous(np.array([[[0, 0, 0, 1.0]], [[0, 0, 0, -1.0]]])).tolist()
    [[[0.0, 0.0, 0.0, 1.0]], [[-0.0, -0.0, -0.0, 1.0]]]
    """
    Q = np.array(Qs, dtype=np.float64)
    for k in range(1, len(Q)):
        d = np.einsum("ij,ij->i", Q[k - 1], Q[k])
        Q[k][d < 0] *= -1.0
    return Q


def axis_angle_quat(axis, angle) -> np.ndarray:
    """Quaternion rotating by ``angle`` radians about ``axis`` (right-handed).

    Parameters
    ----------
    axis : (..., 3) float array
        Rotation axes, of any non-zero length.
    angle : float or (...,) float array
        Angles in radians.

    Returns
    -------
    (..., 4) float array
        ``(sin(angle/2) axis/|axis|, cos(angle/2))``.

    Examples
    --------
    >>> np.round(axis_angle_quat([0, 0, 2], np.pi), 12).tolist()
    [0.0, 0.0, 1.0, 0.0]
    """
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    half = 0.5 * np.asarray(angle, dtype=np.float64)
    return np.concatenate([axis * np.sin(half)[..., None], np.cos(half)[..., None]], -1)


def dual_quat_from_rigid(R, T) -> tuple[np.ndarray, np.ndarray]:
    """Unit dual quaternions of rigid transforms ``x -> R x + T``.

    Parameters
    ----------
    R : (b, 3, 3) float array
        Rotations.
    T : (b, 3) float array
        Translations.

    Returns
    -------
    q0 : (b, 4) float array
        Real parts: the rotations' unit quaternions (:func:`matrix_to_quat`).
    qe : (b, 4) float array
        Dual parts ``(T, 0) q0 / 2``.

    Examples
    --------
    A pure translation has the identity as real part:

    >>> q0, qe = dual_quat_from_rigid(np.eye(3)[None], [[2.0, 0, 0]])
    >>> q0.tolist(), qe.tolist()
    ([[0.0, 0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0, 0.0]])
    """
    q0 = matrix_to_quat(R)
    T = np.asarray(T, dtype=np.float64)
    t = np.concatenate([T, np.zeros((len(T), 1))], axis=1)
    return q0, 0.5 * quat_mul(t, q0)


def dual_quat_to_rigid(q0, qe) -> tuple[np.ndarray, np.ndarray]:
    """Rigid transforms ``x -> R x + t`` of unit dual quaternions ``q0 + eps qe``.

    Parameters
    ----------
    q0 : (n, 4) float array
        Real parts, unit length.
    qe : (n, 4) float array
        Dual parts.

    Returns
    -------
    R : (n, 3, 3) float array
    t : (n, 3) float array
        ``2 qe conj(q0)`` (its vector part).

    Examples
    --------
    The inverse of :func:`dual_quat_from_rigid`:

    >>> R = quat_to_matrix(axis_angle_quat([1, 2, 3], 0.7))[None]
    >>> R2, t2 = dual_quat_to_rigid(*dual_quat_from_rigid(R, [[1.0, -2, 0.5]]))
    >>> np.allclose(R2, R), np.allclose(t2, [[1, -2, 0.5]])
    (True, True)
    """
    return quat_to_matrix(q0), 2.0 * quat_mul(qe, quat_conj(q0))[:, :3]
