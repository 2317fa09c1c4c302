"""The rigs written for the thesis' meshes: joints inside the mesh, the advertised sizes."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from rigkit.core.geometry import winding_number
from rigkit.io import read_mesh, read_tgf

from tests.conftest import EXAMPLES

sys.path.insert(0, str(EXAMPLES / "rigs"))
from make_rigs import RIGS  # noqa: E402


@pytest.mark.parametrize("name", sorted(RIGS))
def test_rig_joints_are_inside_the_mesh(data_dir, name):
    path, nj, nb = RIGS[name]
    mesh = read_mesh(data_dir / path)
    sk = read_tgf(EXAMPLES / "rigs" / f"{name}.tgf")
    assert (sk.n_joints, sk.n_bones) == (nj, nb)
    assert (winding_number(mesh.V, mesh.F, sk.C) > 0.5).all()
    mid = 0.5 * (sk.C[sk.BE[:, 0]] + sk.C[sk.BE[:, 1]])
    assert (winding_number(mesh.V, mesh.F, mid) > 0.5).mean() >= 0.9
    # loops: bones - joints + 1 independent cycles (one connected rig)
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    A = coo_matrix((np.ones(nb), (sk.BE[:, 0], sk.BE[:, 1])), shape=(nj, nj))
    assert connected_components(A, directed=False)[0] == 1
