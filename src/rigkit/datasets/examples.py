"""The example inputs shipped inside the package (package data), so ``rigkit demo`` works after ``pip install``.

``examples/`` at the top of the repository links to these same files (one
copy of each), so the README's commands and the tests read them there.

Files
-----
``creature.obj``, ``creature.tgf``, ``creature-pose.dmat``
    A closed four-legged creature, its 19-bone skeleton and a pose (one
    quaternion per bone), written by ``examples/make_creature.py``.
``sketches/session.json``
    A sketch session (strokes, merge, cut, skeleton edit, pose), written by
    ``examples/sketches/generate.py``.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from rigkit.core.errors import InputError

#: the bundled example files, relative to the package's ``examples`` folder
EXAMPLE_FILES = ("creature.obj", "creature.tgf", "creature-pose.dmat", "sketches/session.json")


def example_path(name: str) -> Path:
    """Path of a bundled example file, found through the package's resources (not the repository).

    Parameters
    ----------
    name : str
        One of :data:`EXAMPLE_FILES`, e.g. ``"creature.obj"``.

    Returns
    -------
    Path
        A file inside the installed ``rigkit.datasets`` package.

    Raises
    ------
    InputError
        An unknown name, or a package installed without its data.

    Examples
    --------
    >>> p = example_path("creature.tgf")
    >>> p.name, p.parent.name, p.is_file()
    ('creature.tgf', 'examples', True)
    """
    if name not in EXAMPLE_FILES:
        raise InputError(f"no bundled example {name!r}; there are: {', '.join(EXAMPLE_FILES)}", "name")
    res = resources.files(__package__).joinpath("examples", *name.split("/"))
    # rigkit is installed as files (setuptools, not zipped), so the resource is a real path
    path = Path(str(res))
    if not path.is_file():
        raise InputError("bundled example missing: the package was installed without its data files", path)
    return path
