"""``rigkit`` entry point: dispatches to one module per command.

Each command module defines ``register(subparsers)``, which adds its parser
and sets ``func`` to a ``run(args) -> int``. :class:`InputError` becomes one
line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from rigkit import __version__
from rigkit.core.errors import InputError

#: command modules under rigkit.cli, in the order ``--help`` lists them
COMMANDS = ("demo", "skin", "field", "sketch", "face", "serve")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="rigkit",
        description="Meshes, sketches and face scans to animation-ready rigs.",
    )
    parser.add_argument("--version", action="version", version=f"rigkit {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        try:
            mod = importlib.import_module(f"rigkit.cli.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"rigkit.cli.{name}":
                continue  # command not built yet
            raise
        mod.register(sub)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except InputError as err:
        print(f"rigkit {args.command}: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
