"""The conventions every command shares: a bad parameter names its flag or its settings key, flag names
mean one thing everywhere, --settings wherever there are parameters, the demo's inputs are package data."""

import argparse
import fnmatch
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import rigkit
from rigkit.cli.common import build_parser, error_message
from rigkit.cli.demo import steps
from rigkit.cli.main import build_parser as rigkit_parser
from rigkit.cli.main import main
from rigkit.core.errors import InputError
from rigkit.core.params import ParamError
from rigkit.datasets import EXAMPLE_FILES, example_path
from rigkit.skinning import DEFORMERS, METHODS
from tests.conftest import EXAMPLES, ROOT


def test_a_bad_flag_value_is_named_by_the_flag(tmp_path, capsys):
    argv = ["field", str(EXAMPLES / "creature.obj"), str(EXAMPLES / "creature.tgf"), "-o", str(tmp_path / "f"),
            "--quiet", "--lambda-align", "-1"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err == "rigkit field: error: --lambda-align: must be a finite non-negative number, got -1", err
    assert not (tmp_path / "f").exists()


def test_a_bad_settings_value_is_named_by_the_file_and_the_key(tmp_path, capsys):
    s = tmp_path / "field.toml"
    s.write_text("lambda_orth = -2\n")
    argv = ["field", str(EXAMPLES / "creature.obj"), str(EXAMPLES / "creature.tgf"), "-o", str(tmp_path / "f"),
            "--quiet", "--settings", str(s)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"rigkit field: error: {s}: setting 'lambda_orth': must be") and "--" not in err


def test_error_message_maps_a_parameter_to_the_flag_with_that_dest():
    class Cmd:
        @staticmethod
        def register(sub):
            p = sub.add_parser("cmd")
            p.add_argument("-n", "--max-steps", dest="iterations", type=int)
            p.add_argument("--rate", type=float)

    parser = build_parser([Cmd])
    args = parser.parse_args(["cmd", "-n", "3"])
    assert error_message(parser, args, ParamError("iterations", "must be >= 0, got -1")) == \
        "rigkit cmd: error: --max-steps: must be >= 0, got -1"
    assert error_message(parser, args, ParamError("rate", "must be > 0")) == "rigkit cmd: error: --rate: must be > 0"
    # no flag sets it: the parameter's own name; from a file: the file; a plain input error: as it is
    assert error_message(parser, args, ParamError("kappa", "must be > 0")) == "rigkit cmd: error: kappa: must be > 0"
    assert error_message(parser, args, ParamError("rate", "must be > 0", "s.toml")) == \
        "rigkit cmd: error: s.toml: must be > 0"
    assert error_message(parser, args, InputError("no faces", "m.obj")) == "rigkit cmd: error: m.obj: no faces"


def _subparsers():
    parser = rigkit_parser()
    return parser.commands


def _flags(p: argparse.ArgumentParser) -> dict:
    return {s: a for a in p._actions for s in a.option_strings}  # noqa: SLF001 - no public list of actions


def test_skinning_means_the_weights_method_in_every_command():
    cmds = _subparsers()
    for name in ("skin", "field"):
        action = _flags(cmds[name])["--skinning"]
        assert tuple(action.choices) == METHODS, name  # the library's names
    skin = _flags(cmds["skin"])
    assert skin["--method"] is skin["--skinning"]  # the old name, still accepted
    assert set(skin["--deformer"].choices) == set(DEFORMERS) and skin["--deformer"].default == "lbs"  # what GLB players play
    base = ["skin", "m.obj", "r.tgf", "-o", "x.glb"]
    parser = rigkit_parser()
    assert parser.parse_args(base + ["--method", "heat"]).method == "heat"
    assert parser.parse_args(base + ["--skinning", "heat", "--deformer", "lbs"]).deformer == "lbs"
    assert parser.parse_args(base).method == "bbw"


def test_settings_on_every_command_with_parameters():
    cmds = _subparsers()
    for name in ("field", "sketch", "face"):
        assert "--settings" in _flags(cmds[name]), name


def test_help_lists_every_command(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    for name in ("demo", "skin", "field", "sketch", "face", "serve"):
        assert name in out


def _package_data_globs():
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())
    return cfg["tool"]["setuptools"]["package-data"]["rigkit"]


def test_demo_inputs_are_package_data(tmp_path):
    pkg = Path(rigkit.__file__).parent
    globs = _package_data_globs()
    paths = [example_path(n) for n in EXAMPLE_FILES]
    for p in paths:
        rel = p.relative_to(pkg).as_posix()
        assert p.is_file() and not p.is_symlink(), p
        assert any(fnmatch.fnmatch(rel, g.replace("**/", "*")) for g in globs), (rel, globs)
    # every input of every step that is not the demo's own output is one of them
    out = tmp_path / "demo"
    for _, argv in steps(out, example_path):
        for a in argv:
            if a.startswith(str(pkg)):
                assert Path(a) in paths
            elif a.startswith("/"):
                assert a.startswith(str(out)), a
    # examples/ in the repository links to the same files (one copy each)
    for n in EXAMPLE_FILES:
        assert (EXAMPLES / n).resolve() == example_path(n).resolve()


def test_demo_inputs_are_found_in_a_copy_of_the_package_outside_the_repository(tmp_path):
    site = tmp_path / "site"
    shutil.copytree(Path(rigkit.__file__).parent, site / "rigkit",
                    ignore=shutil.ignore_patterns("__pycache__", "static"))
    code = ("from pathlib import Path; from rigkit.cli.demo import steps; from rigkit.datasets import example_path; "
            "import rigkit; print(rigkit.__file__); "
            "print('\\n'.join(a for _, argv in steps(Path('out'), example_path) for a in argv if a.startswith('/')))")
    env = dict(os.environ, PYTHONPATH=str(site))
    p = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.split()
    assert lines[0] == str(site / "rigkit" / "__init__.py")
    assert {Path(ln).name for ln in lines[1:]} == {Path(n).name for n in EXAMPLE_FILES}
    assert all(ln.startswith(str(site / "rigkit" / "datasets" / "examples")) for ln in lines[1:])
