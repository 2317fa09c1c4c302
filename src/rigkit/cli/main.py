"""``rigkit`` entry point: one sub-command per module of :mod:`rigkit.cli`.

Each command module defines ``register(subparsers)``, which adds its parser
and sets ``func`` to a ``run(args) -> int``. Bad input
(:class:`~rigkit.core.errors.InputError`) becomes one line on stderr and exit
status 2; a bad parameter value is named by the flag or the settings file
key it came from (:func:`rigkit.cli.common.error_message`).
"""

from __future__ import annotations

import sys

from rigkit import __version__
from rigkit.cli import batch, demo, face, field, quad, serve, sketch, skin
from rigkit.cli.common import build_parser as build_command_parser
from rigkit.cli.common import dispatch

#: the command modules, in the order ``--help`` lists them
COMMANDS = (demo, skin, field, quad, sketch, face, serve, batch)


def build_parser():
    """The full ``rigkit`` parser (every command, ``--version``)."""
    parser = build_command_parser(COMMANDS, description="Meshes, sketches and face scans to animation-ready rigs.")
    parser.add_argument("--version", action="version", version=f"rigkit {__version__}")
    return parser


def main(argv=None) -> int:
    """Run ``rigkit`` with ``argv`` (default: the process's arguments); returns the exit status."""
    return dispatch(build_parser(), argv)


if __name__ == "__main__":
    sys.exit(main())
