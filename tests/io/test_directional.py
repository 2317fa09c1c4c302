"""Directional's raw-field and singularity formats: round trips through paths, bytes and file objects."""

from __future__ import annotations

import io

import numpy as np
import pytest

from rigkit.core.errors import InputError
from rigkit.io.directional import read_rawfield, read_singularities, write_rawfield, write_singularities

RNG = np.random.default_rng(5)


def test_rawfield_round_trip_path_bytes_and_file_objects(tmp_path):
    raw = RNG.normal(size=(30, 4, 3))
    p = tmp_path / "f.rawfield"
    write_rawfield(p, raw)
    text, binary = io.StringIO(), io.BytesIO()
    write_rawfield(text, raw)
    write_rawfield(binary, raw.reshape(30, 12))  # the flat (F, 3N) layout writes the same file
    data = p.read_bytes()
    assert text.getvalue().encode() == binary.getvalue() == data
    assert data.splitlines()[0] == b"4 30"
    with open(p, "rb") as fh:
        for src in (p, str(p), data, io.BytesIO(data), io.StringIO(data.decode()), fh):
            got = read_rawfield(src)
            assert got.shape == (30, 4, 3)
            assert np.allclose(got, raw, rtol=1e-11, atol=0)  # 12 significant digits
    assert not list(tmp_path.glob(".*part"))


def test_rawfield_of_the_written_values_reads_back_exactly():
    raw = np.round(RNG.normal(size=(5, 2, 3)), 6)  # exactly representable in 12 digits
    buf = io.BytesIO()
    write_rawfield(buf, raw)
    assert np.array_equal(read_rawfield(buf.getvalue()), raw)


@pytest.mark.parametrize("data,needle", [
    (b"4\n", "bad raw-field header"),
    (b"four 2\n", "bad raw-field header"),
    (b"0 2\n", "N >= 1"),
    (b"2 1\n1 0 0 0 x 0\n", "not a number"),
    (b"2 2\n1 0 0 0 1 0\n", "has 6 numbers, expected 12"),
    (b"", "empty"),
])
def test_rawfield_errors_name_the_input(data, needle):
    with pytest.raises(InputError, match=needle) as err:
        read_rawfield(data)
    assert err.value.source == "<bytes>"


def test_rawfield_writer_rejects_bad_shapes(tmp_path):
    for bad in (np.zeros((3, 4, 2)), np.zeros((3, 5)), np.zeros(6)):
        with pytest.raises(InputError, match="raw"):
            write_rawfield(tmp_path / "x.rawfield", bad)
    assert not list(tmp_path.iterdir())


def test_singularities_round_trip(tmp_path):
    verts = np.array([3, 17, 230, 231])
    idx = np.array([1, -1, 2, -2])
    p = tmp_path / "s.sings"
    write_singularities(p, 4, verts, idx)
    buf = io.StringIO()
    write_singularities(buf, 4, verts, idx)
    assert p.read_text() == buf.getvalue() == "4 4\n3 1\n17 -1\n230 2\n231 -2\n"
    for src in (p, p.read_bytes(), io.StringIO(buf.getvalue())):
        N, v, i = read_singularities(src)
        assert N == 4 and np.array_equal(v, verts) and np.array_equal(i, idx)
    write_singularities(p, 4, [], [])
    N, v, i = read_singularities(p)
    assert N == 4 and v.size == 0 and i.size == 0


def test_singularities_errors():
    with pytest.raises(InputError, match="header says 3"):
        read_singularities(b"4 3\n1 1\n")
    with pytest.raises(InputError, match="expected 'N count'"):
        read_singularities(b"4 1\n1 x\n")
    with pytest.raises(InputError, match="2 vertices but 1 indices"):
        write_singularities(io.StringIO(), 4, [1, 2], [1])
