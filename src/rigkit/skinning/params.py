"""The weight methods' parameters as :class:`~rigkit.core.params.Params`, for settings files.

:func:`~rigkit.skinning.heat.heat_weights` and
:func:`~rigkit.skinning.bbw.bbw_weights` take these values as keyword
arguments; the classes give them the project's one parameter convention
(frozen, validated, ``to_dict()``, loadable with
:func:`rigkit.io.settings.load_params`), so that ``rigkit skin --settings``
works like the other commands'. Defaults are the functions' own.
"""

from __future__ import annotations

from dataclasses import dataclass

from rigkit.core.params import Params, check_choice, check_number

#: Bones within this factor of the nearest one share a vertex (Pinocchio's 1.0001, Blender's ``DISTANCE_EPSILON``).
TIE_RATIO = 1.0001
#: Default TetGen radius-edge quality bound for BBW's tet mesh (TetGen's own default).
TET_QUALITY = 2.0


@dataclass(frozen=True)
class HeatParams(Params):
    """Bone heat (:func:`rigkit.skinning.heat.heat_weights`).

    Attributes
    ----------
    c : float
        Heat weight, ``H_ii = c / d_i^2`` (Pinocchio and Blender: 1).
    tie_ratio : float
        Bones within this factor of the nearest distance share the source (>= 1).
    skip : float or None
        Surface crossings closer than this to a vertex do not hide a bone
        (default: a tenth of the mean edge length).
    fallback : {"diffuse", "nearest"}
        Vertices whose nearest bone is hidden: no source (Blender), or that bone anyway.
    weight_limit : bool
        Blender's weight limit (drop below 0.025, ramp up to 0.05).

    Examples
    --------
    >>> HeatParams(c=2).to_dict()["c"]
    2.0
    >>> HeatParams(fallback="ignore")
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: fallback: must be one of diffuse, nearest, got 'ignore'
    """

    c: float = 1.0
    tie_ratio: float = TIE_RATIO
    skip: float | None = None
    fallback: str = "diffuse"
    weight_limit: bool = True

    def validate(self) -> None:
        check_number("c", self.c, lo=0, lo_open=True)
        check_number("tie_ratio", self.tie_ratio, lo=1)
        if self.skip is not None:
            check_number("skip", self.skip, lo=0)
        check_choice("fallback", self.fallback, ("diffuse", "nearest"))


@dataclass(frozen=True)
class BBWParams(Params):
    """Bounded biharmonic weights (:func:`rigkit.skinning.bbw.bbw_weights`).

    Attributes
    ----------
    samples_per_bone : int or None
        Control segments per bone (default: two per mean surface edge length, at least 4).
    tet_quality : float or None
        TetGen radius-edge bound (> 1); None disables refinement.
    tol : float
        Active-set tolerance (> 0).
    max_iter : int
        Active-set iterations per bone at most (>= 1).

    Examples
    --------
    >>> BBWParams(max_iter=50).to_dict()
    {'samples_per_bone': None, 'tet_quality': 2.0, 'tol': 1e-07, 'max_iter': 50}
    >>> BBWParams(tol=0)
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: tol: must be > 0, got 0
    """

    samples_per_bone: int | None = None
    tet_quality: float | None = TET_QUALITY
    tol: float = 1e-7
    max_iter: int = 400

    def validate(self) -> None:
        if self.samples_per_bone is not None:
            check_number("samples_per_bone", self.samples_per_bone, lo=1, integer=True)
        if self.tet_quality is not None:
            check_number("tet_quality", self.tet_quality, lo=1, lo_open=True)
        check_number("tol", self.tol, lo=0, lo_open=True)
        check_number("max_iter", self.max_iter, lo=1, integer=True)


#: the parameter class of each weight method
PARAMS = {"bbw": BBWParams, "heat": HeatParams}
