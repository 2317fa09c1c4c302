"""Parameter dataclasses from TOML or JSON settings files, and flag overrides.

A settings file is a flat table whose keys are the fields of a parameter
dataclass, e.g. for ``FieldParams``::

    # field.toml
    lambda_align = 0.65
    lambda_smooth = 0.2

Unknown keys and values of the wrong type are rejected with an
:class:`~rigkit.core.InputError` that lists every valid key with its type, so
a typo never passes silently.
"""

from __future__ import annotations

import dataclasses
import json
import numbers
import tomllib
import types
import typing
from pathlib import Path

import numpy as np

from rigkit.core.errors import InputError
from rigkit.io._text import read_text


def _type_name(tp) -> str:
    if isinstance(tp, type):
        return tp.__name__
    return str(tp).replace("typing.", "")


def _field_types(cls) -> dict:
    try:
        hints = typing.get_type_hints(cls)
    except Exception:  # noqa: BLE001 - unresolvable annotations: fall back to the raw ones
        hints = {}
    return {f.name: hints.get(f.name, f.type) for f in dataclasses.fields(cls) if f.init}


def _valid_keys(cls) -> str:
    return ", ".join(f"{k} ({_type_name(t)})" for k, t in _field_types(cls).items())


def _coerce(value, tp, key, source, cls):
    """Return ``value`` converted to ``tp`` or raise InputError."""

    def fail():
        raise InputError(
            f"setting {key!r} = {value!r} is {type(value).__name__}, expected {_type_name(tp)}; "
            f"valid keys: {_valid_keys(cls)}",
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
                return _coerce(value, a, key, source, cls)
            except InputError:
                continue
        fail()
    if origin is typing.Literal:
        if value in typing.get_args(tp):
            return value
        raise InputError(
            f"setting {key!r} = {value!r} is not one of {list(typing.get_args(tp))}; valid keys: {_valid_keys(cls)}",
            source,
        )
    if origin in (tuple, list):
        if not isinstance(value, (list, tuple)):
            fail()
        args = [a for a in typing.get_args(tp) if a is not Ellipsis]
        if origin is tuple and args and Ellipsis not in typing.get_args(tp):
            if len(args) != len(value):
                fail()
            items = [_coerce(v, a, key, source, cls) for v, a in zip(value, args)]
        else:
            items = [_coerce(v, args[0], key, source, cls) if args else v for v in value]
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


def settings_from_dict(data: dict, cls, source=None):
    """Build ``cls(**data)`` after checking keys and value types.

    Parameters
    ----------
    data : dict
        Flat mapping of field names to values (as parsed from TOML/JSON).
    cls : dataclass type
        The parameter dataclass; fields not in ``data`` keep their defaults.
    source : str, optional
        File or argument name for error messages.

    Returns
    -------
    An instance of ``cls``.
    """
    if not dataclasses.is_dataclass(cls) or not isinstance(cls, type):
        raise TypeError(f"{cls!r} is not a dataclass type")
    if not isinstance(data, dict):
        raise InputError(f"settings must be a table of key = value pairs, got {type(data).__name__}", source)
    types_ = _field_types(cls)
    unknown = [k for k in data if k not in types_]
    if unknown:
        raise InputError(
            f"unknown setting{'s' if len(unknown) > 1 else ''} {', '.join(map(repr, unknown))} for "
            f"{cls.__name__}; valid keys: {_valid_keys(cls)}",
            source,
        )
    values = {k: _coerce(v, types_[k], k, source, cls) for k, v in data.items()}
    try:
        return cls(**values)
    except InputError as err:
        raise InputError(err.reason, source) from None
    except (TypeError, ValueError) as exc:
        raise InputError(f"invalid settings for {cls.__name__}: {exc}", source) from None


def load_settings(path, cls):
    """Read a TOML (``.toml``) or JSON (``.json``) settings file into the dataclass ``cls``.

    Parameters
    ----------
    path : str or Path
        Settings file; the suffix picks the parser.
    cls : dataclass type
        Parameter dataclass; keys absent from the file keep their defaults.

    Returns
    -------
    An instance of ``cls``.

    Raises
    ------
    InputError
        Missing/empty file, syntax error, unknown key or value of the wrong
        type; the message names the file and lists the valid keys with their
        types.

    Notes
    -----
    Integers are accepted for ``float`` fields; booleans are not accepted as
    numbers. Nested dataclasses are not supported.
    """
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix not in (".toml", ".json"):
        raise InputError(f"unknown settings format {suffix!r}; use .toml or .json", p)
    text = read_text(p)
    try:
        data = tomllib.loads(text) if suffix == ".toml" else json.loads(text)
    except (tomllib.TOMLDecodeError, ValueError) as exc:
        raise InputError(f"cannot parse {suffix[1:].upper()} settings: {exc}", p) from None
    return settings_from_dict(data, cls, source=p)


def apply_overrides(params, **overrides):
    """A copy of ``params`` with the given fields replaced; ``None`` values are ignored.

    Meant for command-line flags whose default is ``None`` ("not given").

    Parameters
    ----------
    params : dataclass instance
    **overrides
        Field values; unknown names raise :class:`InputError`.

    Returns
    -------
    A new instance (``dataclasses.replace``); ``params`` is unchanged.
    """
    given = {k: v for k, v in overrides.items() if v is not None}
    if not given:
        return params
    cls = type(params)
    types_ = _field_types(cls)
    unknown = [k for k in given if k not in types_]
    if unknown:
        raise InputError(
            f"unknown parameter{'s' if len(unknown) > 1 else ''} {', '.join(map(repr, unknown))} for "
            f"{cls.__name__}; valid keys: {_valid_keys(cls)}"
        )
    values = {k: _coerce(v, types_[k], k, None, cls) for k, v in given.items()}
    try:
        return dataclasses.replace(params, **values)
    except (TypeError, ValueError) as exc:
        if isinstance(exc, InputError):
            raise
        raise InputError(f"invalid parameters for {cls.__name__}: {exc}") from None
