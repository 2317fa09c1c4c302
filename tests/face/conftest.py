"""Shared fixtures for the face tests: the ICT generic model (from the shared data) and a toy model."""

from __future__ import annotations

import pytest

from rigkit.datasets.face import make_toy_generic
from rigkit.face.files import load_ict


@pytest.fixture(scope="session")
def ict(data_dir):
    return load_ict(data_dir / "faces" / "ict" / "ict_skin_blendshapes.npz")


@pytest.fixture(scope="session")
def toy():
    return make_toy_generic()
