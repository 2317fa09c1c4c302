"""DMAT matrices: both shared variants, round trips, libigl as reference, bad input."""

from __future__ import annotations

import igl
import numpy as np
import pytest

from rigkit.core import InputError
from rigkit.io import read_dmat, write_dmat


def test_ascii_weights_match_readme_and_libigl(data_dir):
    p = data_dir / "rigs" / "arm" / "arm-weights.dmat"
    W = read_dmat(p)
    assert W.shape == (8311, 4)
    np.testing.assert_allclose(W.sum(axis=1), 1.0, atol=1e-6)
    assert 0 < W.min() < 1e-7 and W.max() <= 1.0
    np.testing.assert_array_equal(W, igl.readDMAT(str(p)))


def test_ascii_pose_is_unit_quaternions(data_dir):
    q = read_dmat(data_dir / "rigs" / "hand" / "hand-pose.dmat")
    assert q.shape == (80, 1)
    np.testing.assert_allclose(np.linalg.norm(q.reshape(20, 4), axis=1), 1.0, atol=1e-6)


def test_binary_variants_match_readme_and_libigl(data_dir):
    p = data_dir / "rigs" / "elephant" / "elephant-weights.dmat"
    assert p.read_bytes()[:4] == b"0 0\n"  # the binary variant
    W = read_dmat(p)
    assert W.shape == (6034, 24)
    np.testing.assert_allclose(W.sum(axis=1), 1.0, atol=1e-8)
    assert W.min() > -1e-9
    np.testing.assert_array_equal(W, igl.readDMAT(str(p)))
    anim = read_dmat(data_dir / "rigs" / "elephant" / "elephant-anim.dmat")
    assert anim.shape == (288, 457)
    # each column is a (4*24)x3 matrix stored column-major, stacking 24 transposed
    # 3x4 affines; their rotation blocks are orthonormal in every frame
    M = anim.T.reshape(457, 3, 96).transpose(0, 2, 1).reshape(457, 24, 4, 3)
    R = M[:, :, :3, :]
    np.testing.assert_allclose(np.einsum("fbij,fbkj->fbik", R, R), np.broadcast_to(np.eye(3), R.shape), atol=1e-6)
    bc = read_dmat(data_dir / "meshes" / "polyvector" / "bumpy-cube.dmat")
    assert bc.shape == (22224, 7)
    ids = bc[:, 0]
    np.testing.assert_array_equal(ids, np.round(ids))
    assert ids.min() == 4 and ids.max() == 38783 and len(np.unique(ids)) == len(ids)


@pytest.mark.parametrize("binary", [False, True])
def test_round_trip_exact(tmp_path, binary):
    rng = np.random.default_rng(0)
    A = rng.standard_normal((37, 5)) * 10.0 ** rng.integers(-12, 12, (37, 5))
    p = tmp_path / "a.dmat"
    write_dmat(p, A, binary=binary)
    assert (p.read_bytes()[:4] == b"0 0\n") == binary
    np.testing.assert_array_equal(read_dmat(p), A)
    np.testing.assert_array_equal(igl.readDMAT(str(p)), A)  # libigl reads what we write
    write_dmat(p, A[:, 0], binary=binary)  # vectors become one column
    np.testing.assert_array_equal(read_dmat(p), A[:, :1])


def test_reads_what_libigl_writes(tmp_path):
    A = np.arange(12.0).reshape(4, 3) / 7
    for ascii_ in (True, False):
        p = tmp_path / f"igl{ascii_}.dmat"
        igl.writeDMAT(str(p), A, ascii_)
        np.testing.assert_allclose(read_dmat(p), A, rtol=1e-15 if not ascii_ else 1e-6)


BAD = {
    "empty.dmat": (b"", "empty"),
    "noheader.dmat": (b"3 2", "no header"),
    "badheader.dmat": (b"three two\n1 2 3\n", "bad DMAT header"),
    "truncated.dmat": (b"2 3\n1 2 3 4 5\n", "truncated"),
    "toomany.dmat": (b"2 3\n1 2 3 4 5 6 7\n", "expected 6"),
    "nan.dmat": (b"1 2\n1 nan\n", "NaN"),
    "word.dmat": (b"1 2\n1 x\n", "not a number"),
    "negative.dmat": (b"-1 2\n", "absurd"),
    "bin_nosize.dmat": (b"0 0\n", "no size line"),
    "bin_truncated.dmat": (b"0 0\n2 3\n" + np.arange(5.0).tobytes(), "truncated"),
    "bin_extra.dmat": (b"0 0\n2 3\n" + np.arange(7.0).tobytes(), "expected 48"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_input(tmp_path, name):
    content, words = BAD[name]
    p = tmp_path / name
    p.write_bytes(content)
    with pytest.raises(InputError) as exc:
        read_dmat(p)
    assert str(p) in str(exc.value) and words in str(exc.value)
