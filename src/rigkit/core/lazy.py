"""Package attributes loaded on first use (PEP 562), so importing one light submodule does not load SciPy.

``rigkit.core`` and ``rigkit.io`` export their main names this way: every
command line entry point imports ``rigkit.core.errors`` or
``rigkit.io.atomic``, and Python runs the package's ``__init__`` first; with
eager re-exports that alone loaded ``scipy.sparse`` (about 0.3 s of
``rigkit --help``).
"""

from __future__ import annotations

from importlib import import_module


def lazy_exports(package: str, namespace: dict, exports: dict):
    """A module ``__getattr__`` that imports ``exports[name]`` (a submodule) when ``name`` is first read.

    Parameters
    ----------
    package : str
        The package's name (for the error message).
    namespace : dict
        The package's ``globals()``; a loaded name is stored there, so later
        reads are plain attribute reads.
    exports : dict
        Public name -> the module that defines it.

    Examples
    --------
    >>> ns = {}
    >>> get = lazy_exports("demo", ns, {"sqrt": "math"})
    >>> get("sqrt")(9.0), "sqrt" in ns
    (3.0, True)
    >>> get("cbrt")
    Traceback (most recent call last):
    ...
    AttributeError: module 'demo' has no attribute 'cbrt'
    """

    def __getattr__(name: str):
        if name not in exports:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(import_module(exports[name]), name)
        namespace[name] = value
        return value

    return __getattr__
