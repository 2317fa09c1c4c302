"""Commands that write a folder refuse an output path that is an existing file."""

import subprocess
import sys

import pytest

from tests.conftest import EXAMPLES


@pytest.mark.parametrize("argv", [
    ["field", EXAMPLES / "creature.obj", EXAMPLES / "creature.tgf", "--skinning", "heat"],
    ["face", "--generic", EXAMPLES, "--target", EXAMPLES / "creature.obj", "--samples", EXAMPLES],
])
def test_output_that_is_a_file_is_refused(tmp_path, argv):
    out = tmp_path / "taken"
    out.write_text("keep me")
    p = subprocess.run([sys.executable, "-m", "rigkit.cli.main", *map(str, argv), "-o", str(out)],
                       capture_output=True, text=True)
    assert p.returncode == 2
    assert "output exists and is not a folder" in p.stderr and str(out) in p.stderr
    assert out.read_text() == "keep me"
