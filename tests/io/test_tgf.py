"""libigl TGF skeletons: 2- and 7-column edge forms, point handles, round trip, bad input."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core import InputError, Skeleton
from rigkit.io import read_tgf, write_tgf


def test_two_column_arm(data_dir):
    s = read_tgf(data_dir / "rigs" / "arm" / "arm.tgf")
    assert (s.n_joints, s.n_bones) == (5, 4)
    np.testing.assert_array_equal(s.BE, [[0, 1], [1, 2], [2, 3], [3, 4]])
    np.testing.assert_allclose(s.C[0], [-0.72962893, 0.011729617, -0.1327604])
    np.testing.assert_allclose(s.C[4], [0.73572894, -0.17523362, 0.090210152])
    assert len(s.point_handles) == 0
    np.testing.assert_array_equal(s.tree.P, [-1, 0, 1, 2])


@pytest.mark.parametrize("rig, joints, bones", [("hand", 21, 20), ("elephant", 25, 24), ("cheburashka", 12, 11)])
def test_two_column_counts(data_dir, rig, joints, bones):
    s = read_tgf(data_dir / "rigs" / rig / f"{rig}.tgf")
    assert (s.n_joints, s.n_bones) == (joints, bones)
    assert len(s.point_handles) == 0


def test_seven_column_armadillo_point_handles(data_dir):
    s = read_tgf(data_dir / "rigs" / "armadillo" / "armadillo.tgf")
    assert (s.n_joints, s.n_bones) == (19, 15)
    np.testing.assert_array_equal(s.point_handles, [17, 18])  # file's vertices 18, 19
    np.testing.assert_allclose(s.C[17], [0.129257, 0.422406, 0.196763])
    assert [15 - 1, 16 - 1] == s.BE[0].tolist()  # first edge line "15 16 1 0 0 0 34"
    # a forest: upper body hangs off joint 1, the legs off joint 2 (no edge joins them)
    assert len(s.tree.cycle_bones) == 0
    np.testing.assert_array_equal(s.tree.root_joints, [0, 1])


def test_non_bone_edges_are_dropped(tmp_path):
    p = tmp_path / "mixed.tgf"
    p.write_text("1 0 0 0\n2 1 0 0\n3 2 0 0\n4 0 1 0\n#\n1 2 1 0 0\n2 3 1 0 0\n3 4 0 1 0\n#\n")
    s = read_tgf(p)
    np.testing.assert_array_equal(s.BE, [[0, 1], [1, 2]])
    np.testing.assert_array_equal(s.point_handles, [3])  # joint 4 is only on a pseudo-edge


@pytest.mark.parametrize("rig", ["armadillo", "elephant"])
def test_round_trip(tmp_path, data_dir, rig):
    s = read_tgf(data_dir / "rigs" / rig / f"{rig}.tgf")
    out = tmp_path / "again.tgf"
    write_tgf(out, s)
    t = read_tgf(out)
    np.testing.assert_array_equal(t.C, s.C)  # %.17g: exact
    np.testing.assert_array_equal(t.BE, s.BE)
    np.testing.assert_array_equal(t.point_handles, s.point_handles)


def test_round_trip_with_cycle(tmp_path):
    s = Skeleton([[0, 0, 0], [1, 0, 0], [1, 1, 0], [5, 5, 5]], [[0, 1], [1, 2], [2, 0]])
    write_tgf(tmp_path / "c.tgf", s)
    t = read_tgf(tmp_path / "c.tgf")
    np.testing.assert_array_equal(t.BE, s.BE)
    np.testing.assert_array_equal(t.point_handles, [3])
    assert len(t.tree.cycle_bones) == 1


BAD = {
    "missing_joint.tgf": ("1 0 0 0\n2 1 0 0\n#\n1 3\n#\n", "names joint 3, but joints are 1..2"),
    "zero_joint.tgf": ("1 0 0 0\n2 1 0 0\n#\n0 1\n#\n", "names joint 0"),
    "no_hash.tgf": ("1 0 0 0\n2 1 0 0\n", "no '#'"),
    "no_bones.tgf": ("1 0 0 0\n2 1 0 0\n#\n#\n", "no bones"),
    "only_pseudo.tgf": ("1 0 0 0\n2 1 0 0\n#\n1 2 0 1 0\n#\n", "no bones"),
    "short_joint.tgf": ("1 0 0\n2 1 0 0\n#\n1 2\n#\n", "expected 'index x y z'"),
    "bad_number.tgf": ("1 0 x 0\n2 1 0 0\n#\n1 2\n#\n", "not a number"),
    "nan_joint.tgf": ("1 0 nan 0\n2 1 0 0\n#\n1 2\n#\n", "NaN"),
    "bad_edge.tgf": ("1 0 0 0\n2 1 0 0\n#\n1 b\n#\n", "not integers"),
    "one_index.tgf": ("1 0 0 0\n2 1 0 0\n#\n1\n#\n", "two joint indices"),
    "no_joints.tgf": ("#\n1 2\n#\n", "no joints"),
    "empty.tgf": ("", "empty"),
    "self_loop.tgf": ("1 0 0 0\n2 1 0 0\n#\n1 1\n#\n", "itself"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_input(tmp_path, name):
    text, words = BAD[name]
    p = tmp_path / name
    p.write_text(text)
    with pytest.raises(InputError) as exc:
        read_tgf(p)
    assert str(p) in str(exc.value) and words in str(exc.value)
