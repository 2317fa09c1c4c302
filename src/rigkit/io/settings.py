"""Parameter dataclasses from TOML or JSON settings files.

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

import json
import tomllib
from pathlib import Path

from rigkit.core.errors import InputError
from rigkit.core.params import from_mapping
from rigkit.io.text import read_text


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
        Missing file, an empty JSON file, syntax error, unknown key or value of the wrong
        type; the message names the file and lists the valid keys with their
        types.

    Notes
    -----
    Integers are accepted for ``float`` fields; booleans are not accepted as
    numbers. Nested dataclasses are not supported.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class P:
    ...     beta: float = 0.1
    ...     iterations: int = 3
    >>> with tempfile.TemporaryDirectory() as d:
    ...     f = pathlib.Path(d) / "s.toml"
    ...     _ = f.write_text("beta = 0.05\\n")
    ...     load_settings(f, P)
    P(beta=0.05, iterations=3)
    """
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix not in (".toml", ".json"):
        raise InputError(f"unknown settings format {suffix!r}; use .toml or .json", p)
    # an empty file is a valid (empty) TOML document: every parameter keeps its default
    text = "" if suffix == ".toml" and p.is_file() and p.stat().st_size == 0 else read_text(p)
    try:
        data = tomllib.loads(text) if suffix == ".toml" else json.loads(text)
    except (tomllib.TOMLDecodeError, ValueError) as exc:
        raise InputError(f"cannot parse {suffix[1:].upper()} settings: {exc}", p) from None
    return from_mapping(cls, data, source=p)


def load_params(cls, settings=None, base=None, **overrides):
    """The one override path: defaults (or ``base``), then a settings file, then flags.

    Parameters
    ----------
    cls : subclass of :class:`rigkit.core.params.Params`
    settings : str or Path, optional
        TOML/JSON settings file; its keys replace the defaults.
    base : cls instance, optional
        Start from this instead of ``cls()`` (e.g. a preset) when no
        settings file is given.
    **overrides
        Values from command-line flags; ``None`` means "not given".

    Returns
    -------
    A ``cls`` instance.

    Examples
    --------
    >>> from rigkit.field import FieldParams
    >>> load_params(FieldParams, lambda_orth=0.5, lambda_align=None).to_dict()
    {'lambda_align': 0.65, 'lambda_smooth': 0.2, 'lambda_orth': 0.5}
    """
    params = load_settings(settings, cls) if settings else (base if base is not None else cls())
    return params.replace(**overrides)
