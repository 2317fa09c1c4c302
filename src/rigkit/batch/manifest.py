"""The batch manifest: one ``[[job]]`` per job, each an ``id`` and the single command's own ``args``.

::

    [[job]]
    id = "arm-heat"
    args = ["skin", "rigs/arm/arm.obj", "rigs/arm/arm.tgf", "-o", "{out}/arm.glb", "--method", "heat"]

``{out}`` stands for the job's output folder. Relative paths are relative to
the manifest's folder: :func:`plan_jobs` finds the path-valued arguments with
the commands' own parser (every string option without ``choices`` or a
``type`` is a path in rigkit's commands) and makes them absolute, so that a
worker reads the same files whatever its working directory.

Everything here runs before any job does: a malformed manifest (TOML error,
missing or duplicate ``id``, an ``id`` that is not a plain folder name, an
unknown command, arguments the command's parser refuses) raises
:class:`~rigkit.core.errors.InputError` naming the manifest and the job.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

from rigkit.core.errors import InputError

#: what ``{out}`` is replaced by: the job's output folder (a staging folder while it runs)
OUT = "{out}"

#: a job id: a plain folder name (letters, digits, ``.``, ``_``, ``-``; not starting with ``.`` or ``-``)
JOB_ID = re.compile(r"[A-Za-z0-9_][A-Za-z0-9._-]{0,99}")


@dataclass(frozen=True)
class Job:
    """One job as the manifest gives it.

    Attributes
    ----------
    id : str
        Unique; names the job's folder in the output folder.
    args : tuple of str
        The single command's argument list (``args[0]`` is the command).
    """

    id: str
    args: tuple[str, ...]

    @property
    def command(self) -> str:
        return self.args[0]


@dataclass(frozen=True)
class JobSpec:
    """A job ready to run: its arguments with absolute paths, and what the runner needs to know of them.

    Attributes
    ----------
    id : str
    args : tuple of str
        The manifest's arguments, unchanged (recorded with the outputs).
    argv : tuple of str
        The arguments to run, paths made absolute, ``{out}`` still in place.
    inputs : tuple of str
        The absolute paths of the existing files and folders the job reads (hashed for ``--resume``).
    stats : str or None
        The job's ``--json`` output relative to ``{out}`` (``"stats.json"``), if it writes one there.
    """

    id: str
    args: tuple[str, ...]
    argv: tuple[str, ...]
    inputs: tuple[str, ...]
    stats: str | None


def read_manifest(path, commands) -> list[Job]:
    """The jobs of a manifest, checked: a TOML table ``job`` of ``{id, args}`` tables.

    Parameters
    ----------
    path : str or path-like
        The manifest (TOML).
    commands : collection of str
        The commands a job may run.

    Returns
    -------
    list of Job

    Raises
    ------
    InputError
        Naming the manifest (and the job) for any of: unreadable file, TOML
        error, no jobs, a job without ``id`` or ``args``, a duplicate ``id``,
        an ``id`` that is not a plain folder name, an unknown command, an
        unknown key.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError("no such manifest", path) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the manifest ({exc})", path) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"not valid TOML: {exc}", path) from None
    unknown = sorted(set(data) - {"job"})
    if unknown:
        raise InputError(f"unknown top-level key {unknown[0]!r} (a manifest has [[job]] tables only)", path)
    tables = data.get("job")
    if not isinstance(tables, list) or not tables:
        raise InputError("no jobs: give one [[job]] table per job", path)
    jobs, seen = [], set()
    for k, t in enumerate(tables, 1):
        where = f"job {k}"
        if not isinstance(t, dict):
            raise InputError(f"{where}: not a table", path)
        if "id" not in t:
            raise InputError(f"{where}: missing 'id'", path)
        jid = t["id"]
        if not isinstance(jid, str) or not JOB_ID.fullmatch(jid) or jid in (".", ".."):
            raise InputError(f"{where}: id {jid!r} is not a plain folder name (letters, digits, '.', '_', '-')", path)
        where = f"job {jid!r}"
        if jid in seen:
            raise InputError(f"{where}: duplicate id", path)
        seen.add(jid)
        extra = sorted(set(t) - {"id", "args"})
        if extra:
            raise InputError(f"{where}: unknown key {extra[0]!r} (a job has 'id' and 'args')", path)
        args = t.get("args")
        if not isinstance(args, list) or not args or not all(isinstance(a, str) for a in args):
            raise InputError(f"{where}: 'args' must be a non-empty list of strings", path)
        if args[0] not in commands:
            raise InputError(f"{where}: unknown command {args[0]!r} (one of: {', '.join(commands)})", path)
        jobs.append(Job(jid, tuple(args)))
    return jobs


def path_dests(parser) -> set[str]:
    """The ``dest`` of every path-valued argument of a (sub-)parser: one string value, no ``choices``, no ``type``."""
    # argparse has no public list of a parser's actions: _actions is the one place they are
    return {a.dest for a in parser._actions  # noqa: SLF001
            if a.nargs is None and a.type is None and a.choices is None and a.const is None
            and not isinstance(a.default, bool)}


def _absolute(value: str, base: Path) -> str:
    if OUT in value or os.path.isabs(value):
        return value
    return os.path.normpath(os.path.join(base, value))


def plan_jobs(jobs, parser, base, manifest="manifest") -> list[JobSpec]:
    """Check each job's arguments with the commands' parser and make its paths absolute.

    Parameters
    ----------
    jobs : list of Job
    parser : argparse.ArgumentParser
        A parser with one sub-command per command a job may run, whose
        ``commands`` attribute maps a name to its sub-parser
        (:func:`rigkit.cli.common.build_parser`).
    base : path-like
        The folder relative paths are relative to (the manifest's).
    manifest : str
        The manifest's name, for error messages.

    Returns
    -------
    list of JobSpec

    Raises
    ------
    InputError
        If the parser refuses a job's arguments (its message, naming the job).
    """
    base = Path(base).resolve()
    specs = []
    for job in jobs:
        err = io.StringIO()
        try:
            with contextlib.redirect_stderr(err):
                ns = parser.parse_args(list(job.args))
        except SystemExit:
            lines = [ln for ln in err.getvalue().splitlines() if ln.strip()]
            msg = lines[-1] if lines else "bad arguments"
            raise InputError(f"job {job.id!r}: {msg}", manifest) from None
        dests = path_dests(parser.commands[job.command])
        values = {getattr(ns, d) for d in dests if isinstance(getattr(ns, d, None), str)}
        argv = []
        for a in job.args:
            if a in values:
                a = _absolute(a, base)
            elif a.startswith("--") and "=" in a and a.split("=", 1)[1] in values:
                flag, value = a.split("=", 1)
                a = f"{flag}={_absolute(value, base)}"
            argv.append(a)
        inputs = sorted({_absolute(v, base) for v in values if OUT not in v and os.path.exists(_absolute(v, base))})
        stats = getattr(ns, "json", None)
        prefix = OUT + "/"
        stats = stats[len(prefix):] if isinstance(stats, str) and stats.startswith(prefix) else None
        specs.append(JobSpec(job.id, job.args, tuple(argv), tuple(inputs), stats))
    return specs
