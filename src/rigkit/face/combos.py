"""Combination shapes (correctives for sets of base shapes) and left/right splitting."""

from __future__ import annotations

import re

import numpy as np

from rigkit.core.errors import InputError
from rigkit.face.blendshapes import BlendshapeRig
from rigkit.face.transfer import shape_gradients


#: names the rig's outputs use besides its shapes (``neutral.obj``, ``rig.glb``, ``weights.json``, ``debug/``)
RESERVED_NAMES = ("neutral", "rig", "weights", "debug")
_PLAIN = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.+-]*")


def check_output_names(names, what: str = "blendshape", source=None) -> None:
    """Refuse names that cannot be written as ``<name>.obj`` inside the output folder without surprises.

    A name must be plain (letters, digits, ``_ . + -``; no path separator, not
    starting with a dot), at most 200 characters, not one of
    :data:`RESERVED_NAMES`, and distinct from every other name even ignoring
    case (two files on a case-insensitive file system).

    Examples
    --------
    >>> check_output_names(["jawOpen", "smile_L"])
    >>> check_output_names(["../../x"], "combo")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: combo name '../../x' is not a plain file name (letters, digits, _ . + - only)
    """
    seen = {}
    for nm in names:
        if not isinstance(nm, str) or not _PLAIN.fullmatch(nm) or len(nm) > 200:
            raise InputError(f"{what} name {nm!r} is not a plain file name (letters, digits, _ . + - only)", source)
        low = nm.lower()
        if low in RESERVED_NAMES:
            raise InputError(f"{what} name {nm!r} is reserved for another output ({low}.*)", source)
        if low in seen:
            raise InputError(f"{what} names {seen[low]!r} and {nm!r} would write the same file", source)
        seen[low] = nm


def check_combos(combos: dict, names, source=None) -> dict:
    """Validate a combos mapping ``{combo: [base, ...]}`` against blendshape ``names``.

    A base name may also be a shape that was split into ``name_L``/``name_R``.
    Combo names must be plain output names that collide with no shape
    (:func:`check_output_names`). Returns the mapping with lists of str.
    """
    if not isinstance(combos, dict):
        raise InputError('combos must be a JSON object {"comboName": ["shapeA", "shapeB"], ...}', source)
    check_output_names(list(names) + list(combos), "combo", source)
    names = set(names)
    out = {}
    for c, bases in combos.items():
        if not isinstance(bases, (list, tuple)) or len(bases) < 2 or not all(isinstance(b, str) for b in bases):
            raise InputError(f"combo {c!r} must list at least two blendshape names", source)
        if c in names:
            raise InputError(f"combo {c!r} has the name of a blendshape", source)
        for b in bases:
            if b not in names and not {b + "_L", b + "_R"} <= names:
                raise InputError(f"combo {c!r} names unknown blendshape {b!r}", source)
        out[str(c)] = [str(b) for b in bases]
    return out


def expand_bases(bases, names) -> list[int]:
    """Indices in ``names`` of the base shapes (a split shape stands for both halves)."""
    names = list(names)
    idx = []
    for b in bases:
        if b in names:
            idx.append(names.index(b))
        else:
            idx += [names.index(b + "_L"), names.index(b + "_R")]
    return idx


def corrective_gradients(generic: BlendshapeRig, combos: dict, combo_shapes: dict) -> np.ndarray:
    """Source delta gradients of the correctives, (c, m, 3, 3), one per combo in ``combos`` order.

    The corrective of a combo is its own delta gradient minus the sum of its
    base shapes' delta gradients (zero when ``combo_shapes`` has no shape for
    it: the combo is then just the sum of its bases).
    """
    m = len(generic.F)
    out = np.zeros((len(combos), m, 3, 3))
    have = [c for c in combos if c in combo_shapes]
    if not have:
        return out
    base_all = sorted({i for c in have for i in expand_bases(combos[c], generic.names)})
    Gb = dict(zip(base_all, shape_gradients(generic.neutral, generic.neutral + generic.deltas[base_all], generic.F)))
    Gc = shape_gradients(generic.neutral, np.stack([combo_shapes[c] for c in have]), generic.F)
    order = list(combos)
    for c, g in zip(have, Gc):
        out[order.index(c)] = g - sum(Gb[i] for i in expand_bases(combos[c], generic.names))
    return out


def split_weights(x, width: float) -> np.ndarray:
    """Left weight per vertex: a smooth step across ``x = 0`` of half-width ``width`` (left is ``+x``).

    ``0.5 (1 + tanh(x / width))``; left plus right weight is 1 everywhere.
    """
    x = np.asarray(x, dtype=np.float64)
    if width <= 0:
        return (x > 0).astype(float) + 0.5 * (x == 0)
    return 0.5 * (1.0 + np.tanh(x / width))


def split_asymmetric(rig: BlendshapeRig, width: float, names=None) -> BlendshapeRig:
    """Split symmetric blendshapes into ``name_L`` (``+x``) and ``name_R`` halves that sum to the original.

    Parameters
    ----------
    rig : BlendshapeRig
        Generic rig, symmetric about the plane ``x = 0``.
    width : float
        Half-width of the falloff across the midline, in the rig's units.
    names : list of str, optional
        Shapes to split; default every shape whose name does not already end
        with ``_L`` or ``_R``.
    """
    if names is None:
        names = [s for s in rig.names if not (s.endswith("_L") or s.endswith("_R"))]
    for s in names:
        rig.index(s)
    wl = split_weights(rig.neutral[:, 0], width)[:, None]
    new_names, new_deltas = [], []
    for s, d in zip(rig.names, rig.deltas):
        if s in names:
            new_names += [s + "_L", s + "_R"]
            new_deltas += [wl * d, (1.0 - wl) * d]
        else:
            new_names.append(s)
            new_deltas.append(d)
    return rig.replace(deltas=np.stack(new_deltas) if new_deltas else rig.deltas, names=new_names)
