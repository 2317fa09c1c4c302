"""Shared test fixtures: where the shared data lives."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: ../shared/data beside the repository (present in CI and in every session).
DATA = ROOT.parent / "shared" / "data"
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="session")
def data_dir() -> Path:
    assert DATA.is_dir(), f"shared data not found at {DATA}"
    return DATA


@pytest.fixture(scope="session")
def gltf_validate():
    """The Khronos glTF validator as a function ``validate(path) -> report dict``.

    See ``tests/gltf_tools.py`` for the report's keys (``numErrors``,
    ``numWarnings``, ``messages``, ``errors``, ``warnings``, ...). Fails (never
    skips) when Node.js or the npm package ``gltf-validator`` is missing.
    """
    from tests.gltf_tools import require_validator, validate_glb

    require_validator()  # fail early, with install instructions, if node or the package is missing
    return validate_glb


@pytest.fixture(scope="session")
def arm(data_dir):
    """libigl's arm: mesh, skeleton and the shipped weights (read once per run)."""
    from rigkit.io import read_dmat, read_mesh, read_tgf

    d = data_dir / "rigs" / "arm"
    return read_mesh(d / "arm.obj"), read_tgf(d / "arm.tgf"), read_dmat(d / "arm-weights.dmat")
