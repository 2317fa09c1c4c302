"""A large imported rig saves to a compact session (base64 arrays) that reloads bit for bit; the old list form still loads."""

from __future__ import annotations

import json

import gpytoolbox as gpy
import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.session import load_session, replay, save_session


@pytest.fixture(scope="module")
def big_arm(arm):
    """libigl's arm subdivided three times (midpoint upsampling): about 530k vertices, weights interpolated."""
    mesh, skel, W = arm
    V, F, S = gpy.subdivide(mesh.V, mesh.F, method="upsample", iters=3, return_matrix=True)
    return Mesh(V, F), skel, np.asarray(S @ np.asarray(W))


def test_big_import_session_is_compact_and_exact(tmp_path, big_arm):
    mesh, skel, W = big_arm
    assert mesh.n_vertices > 200_000
    m = RiggedModel()
    m.add_rig(mesh, skel, W)
    path = tmp_path / "big.json"
    save_session(m, path)
    p = m.parts[0]
    nnz = int(np.count_nonzero(p.W))
    raw = p.mesh.V.size * 8 + p.mesh.F.size * 4 + min(p.W.size * 8, nnz * 16)
    assert path.stat().st_size <= 1.5 * raw, (path.stat().st_size, raw)
    again = load_session(path)
    q = again.parts[0]
    np.testing.assert_array_equal(q.mesh.V, p.mesh.V)
    np.testing.assert_array_equal(q.mesh.F, p.mesh.F)
    np.testing.assert_array_equal(q.skeleton.C, p.skeleton.C)
    np.testing.assert_array_equal(q.skeleton.BE, p.skeleton.BE)
    np.testing.assert_array_equal(q.W, p.W)


def test_old_list_form_still_loads_and_bad_encodings_are_refused(arm):
    mesh, skel, W = arm
    m = RiggedModel()
    m.add_rig(mesh, skel, W)
    op = m.operations[0]
    assert op["V"]["dtype"] == "<f8" and op["F"]["dtype"] == "<i4"
    old = dict(op, V=m.parts[0].mesh.V.tolist(), F=m.parts[0].mesh.F.tolist(), C=skel.C.tolist(), BE=skel.BE.tolist())
    again = replay({"version": 1, "operations": [json.loads(json.dumps(old))]})
    np.testing.assert_array_equal(again.parts[0].mesh.V, m.parts[0].mesh.V)
    np.testing.assert_array_equal(again.parts[0].W, m.parts[0].W)
    for bad in ({"dtype": "<f8", "shape": [3, 3], "b64": "AAAA"},  # too few bytes
                {"dtype": "|O", "shape": [1, 3], "b64": ""},
                {"dtype": "<f8", "shape": [1, 3], "b64": "not base64!"},
                {"dtype": "<f8", "shape": [1, True], "b64": ""}):
        with pytest.raises(InputError, match="import_rig V"):
            replay({"version": 1, "operations": [dict(op, V=bad)]})
