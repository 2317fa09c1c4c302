"""Parameter objects: frozen, validated dataclasses with one override path.

Every pipeline's constants live in one frozen dataclass that derives from
:class:`Params` (``FieldParams``, ``FaceParams``, ``SketchParams``, ...):

- defaults come from the papers and are documented in the class docstring;
- construction coerces each value to its annotated type (an ``int`` for a
  ``float`` field is fine, a ``bool`` for a number is not) and then calls
  :meth:`Params.validate`, which raises :class:`ParamError` naming the
  parameter;
- :meth:`Params.replace` is the one override path (settings file values,
  then command-line flags; ``None`` means "not given");
- :meth:`Params.to_dict` gives the values for statistics and settings files.

Reading settings files (TOML/JSON) is :func:`rigkit.io.settings.load_settings`;
it builds the object with :meth:`Params.from_dict`.
"""

from __future__ import annotations

import dataclasses
import numbers
import types
import typing
from pathlib import Path

import numpy as np

from rigkit.core.errors import InputError


class ParamError(InputError):
    """A parameter value that is out of range or of the wrong type.

    ``param`` is the parameter's name, so that the command line can name the
    flag or settings key it came from.

    Examples
    --------
    >>> err = ParamError("iterations", "must be >= 0, got -1")
    >>> err.param, str(err)
    ('iterations', 'iterations: must be >= 0, got -1')
    """

    def __init__(self, param: str, message: str, source=None):
        self.param = param
        super().__init__(message, source if source is not None else param)


def _type_name(tp) -> str:
    if isinstance(tp, type):
        return tp.__name__
    return str(tp).replace("typing.", "")


def field_types(cls) -> dict:
    """The init fields of the dataclass ``cls`` and their resolved annotations.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass
    ... class Opts:
    ...     scale: float = 1.0
    ...     name: str = "a"
    >>> field_types(Opts)
    {'scale': <class 'float'>, 'name': <class 'str'>}
    """
    try:
        hints = typing.get_type_hints(cls)
    except Exception:  # noqa: BLE001 - unresolvable annotations: fall back to the raw ones
        hints = {}
    return {f.name: hints.get(f.name, f.type) for f in dataclasses.fields(cls) if f.init}


def valid_keys(cls) -> str:
    """The fields of the dataclass ``cls`` with their types, for error messages.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass
    ... class Opts:
    ...     scale: float = 1.0
    ...     iterations: int = 2
    >>> valid_keys(Opts)
    'scale (float), iterations (int)'
    """
    return ", ".join(f"{k} ({_type_name(t)})" for k, t in field_types(cls).items())


def coerce(value, tp, key, source, cls):
    """Return ``value`` converted to the annotation ``tp`` or raise InputError.

    ``key``, ``source`` and the dataclass ``cls`` only name the setting in
    the error. An ``int`` is accepted for a ``float``, never a ``bool`` for a
    number; lists become tuples where ``tp`` says so.

    Examples
    --------
    >>> coerce(2, float, "scale", None, None), coerce([1, 2], tuple[int, int], "size", None, None)
    (2.0, (1, 2))
    """

    def fail():
        raise InputError(
            f"setting {key!r} = {value!r} is {type(value).__name__}, expected {_type_name(tp)}; "
            f"valid keys: {valid_keys(cls)}",
            source,
        )

    if tp is typing.Any or isinstance(tp, str):  # Any, or an annotation we cannot resolve
        return value
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = typing.get_args(tp)
        if value is None and type(None) in args:
            return None
        for a in args:
            if a is type(None):
                continue
            try:
                return coerce(value, a, key, source, cls)
            except InputError:
                continue
        fail()
    if origin is typing.Literal:
        if value in typing.get_args(tp):
            return value
        raise InputError(
            f"setting {key!r} = {value!r} is not one of {list(typing.get_args(tp))}; valid keys: {valid_keys(cls)}",
            source,
        )
    if origin in (tuple, list):
        if not isinstance(value, (list, tuple)):
            fail()
        args = [a for a in typing.get_args(tp) if a is not Ellipsis]
        if origin is tuple and args and Ellipsis not in typing.get_args(tp):
            if len(args) != len(value):
                fail()
            items = [coerce(v, a, key, source, cls) for v, a in zip(value, args)]
        else:
            items = [coerce(v, args[0], key, source, cls) if args else v for v in value]
        return origin(items)
    if tp is bool:
        if isinstance(value, (bool, np.bool_)):
            return bool(value)
        fail()
    if tp is int:
        if isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_)):
            return int(value)
        fail()
    if tp is float:
        if isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_)):
            return float(value)
        fail()
    if tp is str:
        if isinstance(value, str):
            return value
        fail()
    if tp is Path:
        if isinstance(value, str):
            return Path(value)
        fail()
    if isinstance(tp, type):
        if isinstance(value, tp):
            return value
        fail()
    return value


def check_number(name: str, value, *, lo=None, hi=None, lo_open: bool = False, hi_open: bool = False,
                 integer: bool = False):
    """Return ``value`` as a float (or int) after checking it is finite and in range.

    Parameters
    ----------
    name : str
        The parameter's name (for the error).
    value : number
    lo, hi : number, optional
        Bounds; ``lo_open``/``hi_open`` make them strict.
    integer : bool
        Require an integer.

    Raises
    ------
    ParamError

    Examples
    --------
    >>> check_number("rate", 0.5, lo=0, hi=1)
    0.5
    >>> check_number("iterations", 3, lo=0, integer=True)
    3
    >>> check_number("rate", 2, lo=0, hi=1)
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: rate: must be in [0, 1], got 2
    """
    ok_type = isinstance(value, numbers.Integral if integer else numbers.Real) and not isinstance(
        value, (bool, np.bool_))
    if not ok_type:
        raise ParamError(name, f"must be {'an integer' if integer else 'a number'}, got {value!r}")
    value = int(value) if integer else float(value)
    if not np.isfinite(value):
        raise ParamError(name, f"must be finite, got {value}")
    bad_lo = lo is not None and (value <= lo if lo_open else value < lo)
    bad_hi = hi is not None and (value >= hi if hi_open else value > hi)
    if bad_lo or bad_hi:
        if lo is not None and hi is not None:
            rng = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
            msg = f"must be in {rng}"
        elif lo is not None:
            msg = f"must be {'>' if lo_open else '>='} {lo:g}"
        else:
            msg = f"must be {'<' if hi_open else '<='} {hi:g}"
        raise ParamError(name, f"{msg}, got {value:g}")
    return value


def check_choice(name: str, value, choices):
    """Return ``value`` if it is one of ``choices``, else raise :class:`ParamError`.

    Examples
    --------
    >>> check_choice("method", "heat", ("bbw", "heat"))
    'heat'
    >>> check_choice("method", "magic", ("bbw", "heat"))
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: method: must be one of bbw, heat, got 'magic'
    """
    if value not in choices:
        raise ParamError(name, f"must be one of {', '.join(map(str, choices))}, got {value!r}")
    return value


@dataclasses.dataclass(frozen=True)
class Params:
    """Base of every parameter dataclass: coerce, validate, override, export.

    Subclasses are ``@dataclass(frozen=True)`` with annotated, defaulted
    fields, and override :meth:`validate` to check ranges (raising
    :class:`ParamError`).

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Demo(Params):
    ...     rate: float = 0.5
    ...     iterations: int = 3
    ...     def validate(self):
    ...         check_number("rate", self.rate, lo=0, hi=1)
    >>> p = Demo(rate=1)                      # an int for a float field is coerced
    >>> p.rate, p.replace(iterations=None).iterations, p.replace(iterations=5).iterations
    (1.0, 3, 5)
    >>> p.to_dict()
    {'rate': 1.0, 'iterations': 3}
    >>> Demo.from_dict({"rate": 0.25}).rate
    0.25
    >>> Demo(rate=2.0)
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: rate: must be in [0, 1], got 2
    >>> p.replace(rat=0.1)
    Traceback (most recent call last):
    ...
    rigkit.core.params.ParamError: rat: unknown parameter for Demo; valid keys: rate (float), iterations (int)
    """

    def __post_init__(self):
        types_ = field_types(type(self))
        for name, tp in types_.items():
            value = getattr(self, name)
            try:
                value = coerce(value, tp, name, None, type(self))
            except ParamError:
                raise
            except InputError as err:
                raise ParamError(name, err.reason) from None
            object.__setattr__(self, name, value)
        self.validate()

    def validate(self) -> None:
        """Check ranges and combinations; raise :class:`ParamError`. The default checks nothing."""

    def to_dict(self) -> dict:
        """The parameters as a plain dict (tuples become lists, paths strings)."""
        out = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if isinstance(v, tuple):
                v = list(v)
            elif isinstance(v, Path):
                v = str(v)
            out[f.name] = v
        return out

    def replace(self, **overrides):
        """A copy with the given parameters replaced; ``None`` values mean "not given".

        Unknown names and bad values raise :class:`ParamError`.
        """
        given = {k: v for k, v in overrides.items() if v is not None}
        if not given:
            return self
        types_ = field_types(type(self))
        for k in given:
            if k not in types_:
                raise ParamError(k, f"unknown parameter for {type(self).__name__}; valid keys: {valid_keys(type(self))}")
        return dataclasses.replace(self, **given)

    @classmethod
    def from_dict(cls, data: dict, source=None):
        """Build from a flat mapping (a parsed settings file); absent keys keep their defaults.

        Errors name ``source`` (the file) and the key; see :func:`from_mapping`.
        """
        return from_mapping(cls, data, source)


def from_mapping(cls, data: dict, source=None):
    """Build the dataclass ``cls(**data)`` after checking keys and coercing value types.

    Parameters
    ----------
    cls : dataclass type
        Fields not in ``data`` keep their defaults.
    data : dict
        Flat mapping of field names to values (as parsed from TOML/JSON).
    source : str, optional
        File or argument name for error messages.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Opts:
    ...     scale: float = 1.0
    ...     name: str = "a"
    >>> from_mapping(Opts, {"scale": 2})
    Opts(scale=2.0, name='a')
    >>> from_mapping(Opts, {"scael": 2}, "opts.toml")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: opts.toml: unknown setting 'scael' for Opts; valid keys: scale (float), name (str)
    """
    if not dataclasses.is_dataclass(cls) or not isinstance(cls, type):
        raise TypeError(f"{cls!r} is not a dataclass type")
    if not isinstance(data, dict):
        raise InputError(f"settings must be a table of key = value pairs, got {type(data).__name__}", source)
    types_ = field_types(cls)
    unknown = [k for k in data if k not in types_]
    if unknown:
        raise InputError(
            f"unknown setting{'s' if len(unknown) > 1 else ''} {', '.join(map(repr, unknown))} for "
            f"{cls.__name__}; valid keys: {valid_keys(cls)}",
            source,
        )
    values = {k: coerce(v, types_[k], k, source, cls) for k, v in data.items()}
    try:
        return cls(**values)
    except ParamError as err:
        if source is None:
            raise
        raise ParamError(err.param, f"setting {err.param!r}: {err.reason}", source) from None
    except InputError as err:
        raise InputError(err.reason, source) from None
    except (TypeError, ValueError) as exc:
        raise InputError(f"invalid settings for {cls.__name__}: {exc}", source) from None
