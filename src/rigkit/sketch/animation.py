"""Poses across editing and time: carry bone rotations through an operation, mirror them, interpolate keys.

A pose is one relative rotation per global bone, ``(b, 4)`` unit quaternions
``(x, y, z, w)`` (libigl convention: about the bone's start joint, composed
down the tree). An editing operation describes where each bone of its result
comes from with a *source* array: ``src[k]`` is the old global bone that
new bone ``k`` continues, or ``-1`` for a new bone (identity rotation).
Keyframes are ``(time, pose)`` pairs sorted by time; :func:`pose_at`
interpolates them per bone by spherical linear interpolation (glTF's
``LINEAR`` for rotations), clamped outside the keyed range.
"""

from __future__ import annotations

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.transforms import quat_reflect, quat_slerp

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])


def carry(Q, src, flip=None, normal=None) -> np.ndarray:
    """The pose of an edited model: ``Q[src]``, identity where ``src < 0``, mirrored where ``flip``.

    Parameters
    ----------
    Q : (b, 4) float array
        The old pose (may have no rows).
    src : (k,) int array
        Old bone of each new bone, ``-1`` for new bones.
    flip : (k,) bool array, optional
        New bones whose rotation is reflected by the plane with unit ``normal``.

    Examples
    --------
    >>> carry(np.array([[0, 0, 1.0, 0]]), np.array([0, -1])).tolist()
    [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    """
    src = np.asarray(src, dtype=np.int64)
    out = np.tile(IDENTITY, (len(src), 1))
    Q = np.asarray(Q, dtype=np.float64).reshape(-1, 4)
    ok = (src >= 0) & (src < len(Q))
    out[ok] = Q[src[ok]]
    if flip is not None and np.any(flip):
        out[flip] = quat_reflect(out[flip], normal)
    return out




def check_time(time, source="key") -> float:
    """A key time: a finite number of seconds >= 0, or :class:`InputError`.

    Examples
    --------
    >>> check_time(1)
    1.0
    """
    if isinstance(time, (bool, np.bool_)):
        raise InputError(f"time must be a number of seconds, got {time!r}", source)
    try:
        t = float(time)
    except (TypeError, ValueError):
        raise InputError(f"time must be a number of seconds, got {time!r}", source) from None
    if not np.isfinite(t) or t < 0:
        raise InputError(f"time must be a finite number of seconds >= 0, got {time!r}", source)
    return t


def pose_at(keys, t: float, default) -> np.ndarray:
    """The pose at time ``t`` from sorted ``(time, pose)`` keys (``default`` when there are none).

    Examples
    --------
    >>> keys = [(0.0, np.array([[0, 0, 0, 1.0]])), (2.0, np.array([[0, 0, 1.0, 0]]))]
    >>> np.round(pose_at(keys, 1.0, None), 6).tolist(), pose_at(keys, 5.0, None).tolist()
    ([[0.0, 0.0, 0.707107, 0.707107]], [[0.0, 0.0, 1.0, 0.0]])
    """
    if not keys:
        return np.array(default, dtype=np.float64)
    times = np.array([k[0] for k in keys])
    if t <= times[0]:
        return np.array(keys[0][1])
    if t >= times[-1]:
        return np.array(keys[-1][1])
    i = int(np.searchsorted(times, t, side="right")) - 1
    (t0, q0), (t1, q1) = keys[i], keys[i + 1]
    return quat_slerp(q0, q1, (t - t0) / (t1 - t0))

