"""What the command modules share: the parser, dispatch and error report, progress, JSON stats.

:func:`build_parser` and :func:`dispatch` are the whole of ``rigkit``'s entry
point (:mod:`rigkit.cli.main`); ``rigkit demo`` uses them too, to run its
steps as ordinary commands.

Errors: an :class:`~rigkit.core.errors.InputError` ends the command with one
line on stderr and exit status 2. A :class:`~rigkit.core.params.ParamError`
from a value given on the command line names the flag that set it (the
library names the parameter, e.g. ``lambda_align``; the flag with that
``dest`` is ``--lambda-align``); one from a settings file names the file and
the key.
"""

from __future__ import annotations

import argparse
import json
import sys
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.params import ParamError
from rigkit.io.atomic import write_text_atomic


def add_parser(sub, name: str, help: str, example: str) -> argparse.ArgumentParser:
    """A sub-parser whose ``--help`` ends with a real example."""
    p = sub.add_parser(
        name,
        help=help,
        description=help,
        epilog=f"example:\n  {example}",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--quiet", action="store_true", help="no progress output")
    return p


def add_settings(p: argparse.ArgumentParser, cls_name: str) -> None:
    """The ``--settings FILE`` option of a command whose library call takes parameters (``cls_name``)."""
    p.add_argument("--settings", metavar="FILE",
                   help=f"{cls_name} as TOML or JSON (any of its keys; flags given too override the file)")


def build_parser(commands, **kw) -> argparse.ArgumentParser:
    """The ``rigkit`` parser with one sub-command per module in ``commands`` (each has ``register(sub)``)."""
    parser = argparse.ArgumentParser(prog="rigkit", **kw)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for mod in commands:
        mod.register(sub)
    parser.commands = sub.choices  # name -> sub-parser, for error_message
    return parser


def flag_for(parser: argparse.ArgumentParser, args: argparse.Namespace, param: str) -> str | None:
    """The flag of ``args.command`` whose ``dest`` is ``param`` (``lambda_align`` -> ``--lambda-align``), if any."""
    cmd = getattr(parser, "commands", {}).get(getattr(args, "command", None))
    # argparse has no public list of a parser's actions: _actions is the one place they are
    for action in (cmd._actions if cmd is not None else ()):  # noqa: SLF001
        if action.dest == param and action.option_strings:
            longs = [s for s in action.option_strings if s.startswith("--")]
            return (longs or action.option_strings)[0]
    return None


def error_message(parser: argparse.ArgumentParser, args: argparse.Namespace, err: InputError) -> str:
    """The one line ``rigkit CMD: error: ...`` for a bad input; a parameter given by a flag is named by the flag."""
    text = str(err)
    if isinstance(err, ParamError) and err.source == err.param:  # not from a settings file (that names the file)
        flag = flag_for(parser, args, err.param)
        if flag is not None:
            text = f"{flag}: {err.reason}"
    return f"rigkit {args.command}: error: {text}"


def dispatch(parser: argparse.ArgumentParser, argv=None) -> int:
    """Parse ``argv``, run the command; bad input gives one line on stderr and status 2."""
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except InputError as err:
        print(error_message(parser, args, err), file=sys.stderr)
        return 2
    except KeyboardInterrupt as err:  # Ctrl+C, or SIGTERM inside an OutputSet (rigkit.io.atomic.Interrupted)
        signum = getattr(err, "signum", 2)
        print("interrupted" if signum == 2 else f"terminated (signal {signum})", file=sys.stderr)
        return 128 + signum
    except OSError as err:  # the system refused a read or write the readers and writers did not see coming
        if err.filename is None:
            raise
        print(f"rigkit {args.command}: error: {err.filename}: {err.strerror or err}", file=sys.stderr)
        return 2
    except RecursionError:
        print(f"rigkit {args.command}: error: an input is nested too deeply", file=sys.stderr)
        return 2


def check_output_folder(path) -> None:
    """Refuse an output folder path that names an existing file."""
    if Path(path).exists() and not Path(path).is_dir():
        raise InputError("output exists and is not a folder", path)


class Progress:
    """The command line's side of the progress protocol: a bar on stderr over a command's steps.

    ``progress(message)`` shows ``message`` on the bar: the object is what a
    command passes to the library as ``progress=`` (:mod:`rigkit.core.progress`).
    ``with progress.step(name):`` shows a step of the command and advances
    the bar when it ends. Timings come from the library's results, not from here.

    Parameters
    ----------
    steps : list of str or int
        The command's steps (their number sets the bar's length).
    quiet : bool
        No bar.
    desc : str
        The bar's label (the command).
    """

    def __init__(self, steps: list[str] | int, quiet: bool = False, desc: str = "rigkit"):
        from tqdm import tqdm  # deferred: tqdm loads only when a command runs, not for `rigkit --help`

        total = steps if isinstance(steps, int) else len(steps)
        self.bar = tqdm(total=total, desc=desc, disable=quiet or None, file=sys.stderr, leave=False,
                        bar_format="{desc}: {percentage:3.0f}%|{bar:20}| {n_fmt}/{total_fmt} {postfix}")

    def __call__(self, message: str) -> None:
        self.bar.set_postfix_str(message)

    @contextmanager
    def step(self, name: str):
        self(name)
        try:
            yield
        finally:
            self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


def jsonable(x):
    """``x`` with numpy arrays and scalars as lists and numbers, non-finite floats as ``None``."""
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist())
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, float) and not np.isfinite(x):
        return None
    return x


def write_json(path, data: dict) -> None:
    """Write ``data`` as indented JSON, atomically (numpy values converted)."""
    write_text_atomic(path, json.dumps(jsonable(data), indent=2) + "\n")
