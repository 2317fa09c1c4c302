"""Settings files (TOML/JSON) into parameter dataclasses, and flag overrides."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import pytest

from rigkit.core import InputError
from rigkit.core.params import Params as ParamsBase
from rigkit.core.params import ParamError, from_mapping
from rigkit.io.settings import load_params, load_settings


@dataclass(frozen=True)
class Params:
    lambda_align: float = 0.65
    iterations: int = 10
    method: str = "heat"
    verbose: bool = False
    seed: int | None = None
    scales: tuple[float, ...] = (1.0, 2.0)


def test_toml_and_json_load_the_same(tmp_path):
    (tmp_path / "s.toml").write_text('lambda_align = 0.5\niterations = 3\nmethod = "bbw"\nverbose = true\nscales = [1, 0.5]\n')
    (tmp_path / "s.json").write_text('{"lambda_align": 0.5, "iterations": 3, "method": "bbw", "verbose": true, "scales": [1, 0.5]}')
    a = load_settings(tmp_path / "s.toml", Params)
    b = load_settings(tmp_path / "s.json", Params)
    assert a == b == Params(lambda_align=0.5, iterations=3, method="bbw", verbose=True, scales=(1.0, 0.5))
    assert isinstance(a.scales, tuple) and all(isinstance(x, float) for x in a.scales)


def test_missing_keys_keep_defaults_and_int_is_accepted_for_float(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text("lambda_align = 1\n")
    s = load_settings(p, Params)
    assert s == Params(lambda_align=1.0)
    assert isinstance(s.lambda_align, float)
    p.write_text("seed = 7\n")
    assert load_settings(p, Params).seed == 7


def test_unknown_key_lists_valid_keys_with_types(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text("lambda_algin = 0.5\n")
    with pytest.raises(InputError) as exc:
        load_settings(p, Params)
    msg = str(exc.value)
    assert str(p) in msg and "lambda_algin" in msg
    for key, tname in [("lambda_align", "float"), ("iterations", "int"), ("method", "str"), ("verbose", "bool")]:
        assert f"{key} ({tname})" in msg


@pytest.mark.parametrize(
    "text, key",
    [
        ('iterations = "ten"\n', "iterations"),
        ("iterations = 2.5\n", "iterations"),
        ("lambda_align = true\n", "lambda_align"),  # a bool is not a number
        ('verbose = "yes"\n', "verbose"),
        ("method = 3\n", "method"),
        ('scales = [1, "a"]\n', "scales"),
        ('seed = "x"\n', "seed"),
    ],
)
def test_wrong_types_rejected(tmp_path, text, key):
    p = tmp_path / "s.toml"
    p.write_text(text)
    with pytest.raises(InputError) as exc:
        load_settings(p, Params)
    msg = str(exc.value)
    assert key in msg and "valid keys" in msg and str(p) in msg


def test_bad_files(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("lambda_align = = 1\n")
    with pytest.raises(InputError, match="bad.toml"):
        load_settings(bad, Params)
    badj = tmp_path / "bad.json"
    badj.write_text("{not json")
    with pytest.raises(InputError, match="bad.json"):
        load_settings(badj, Params)
    arr = tmp_path / "arr.json"
    arr.write_text("[1, 2]")
    with pytest.raises(InputError, match="table"):
        load_settings(arr, Params)
    empty = tmp_path / "e.json"  # an empty TOML file is a valid document (the defaults): tests/io/test_hardening.py
    empty.write_text("")
    with pytest.raises(InputError, match="empty"):
        load_settings(empty, Params)
    with pytest.raises(InputError, match="does not exist"):
        load_settings(tmp_path / "missing.toml", Params)
    with pytest.raises(InputError, match="yaml"):
        load_settings(tmp_path / "s.yaml", Params)


def test_dataclass_validation_error_becomes_input_error(tmp_path):
    @dataclass(frozen=True)
    class Checked:
        spacing: float = 1.0

        def __post_init__(self):
            if self.spacing <= 0:
                raise ValueError("spacing must be positive")

    p = tmp_path / "c.json"
    p.write_text('{"spacing": -1}')
    with pytest.raises(InputError, match="spacing must be positive"):
        load_settings(p, Checked)


@dataclass(frozen=True)
class Validated(ParamsBase):
    lambda_align: float = 0.65
    iterations: int = 10
    method: str = "heat"

    def validate(self):
        if self.iterations < 0:
            raise ParamError("iterations", f"must be >= 0, got {self.iterations}")


def test_replace_ignores_none_and_copies():
    base = Validated()
    out = base.replace(lambda_align=None, iterations=4, method=None)
    assert out == dataclasses.replace(base, iterations=4)
    assert base == Validated()  # unchanged
    assert base.replace() is base
    assert base.replace(lambda_align=2).lambda_align == 2.0
    assert isinstance(base.replace(lambda_align=2).lambda_align, float)
    with pytest.raises(ParamError, match="valid keys") as err:
        base.replace(lambda_algin=0.1)
    assert err.value.param == "lambda_algin"
    with pytest.raises(ParamError, match="iterations") as err:
        base.replace(iterations="many")
    assert err.value.param == "iterations"
    with pytest.raises(ParamError, match="must be >= 0") as err:
        base.replace(iterations=-1)


def test_load_params_file_then_flags(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text("iterations = 3\nlambda_align = 0.5\n")
    got = load_params(Validated, p, iterations=7, method=None)
    assert got == Validated(lambda_align=0.5, iterations=7)
    assert load_params(Validated) == Validated()
    assert load_params(Validated, base=Validated(method="bbw")).method == "bbw"
    p.write_text("iterations = -2\n")
    with pytest.raises(ParamError, match="s.toml") as err:
        load_params(Validated, p)
    assert err.value.param == "iterations"


def test_settings_from_dict_path_field():
    @dataclass
    class WithPath:
        out: Path = Path("x")

    assert from_mapping(WithPath, {"out": "a/b.glb"}).out == Path("a/b.glb")
