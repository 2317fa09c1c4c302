"""``rigkit demo`` end to end: the main job of the README's first command.

Every step must succeed and write what its command line names, and the
results must be sound: a rig with one joint per bone, a field whose
singularity indices sum to the Euler characteristic, a closed manifold sketch
model, a face rig with a neutral and its blendshapes.
"""

from __future__ import annotations

import json

from rigkit.cli.main import main
from rigkit.io.gltf import read_glb


def test_demo_runs_every_step_and_writes_sound_results(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["demo", "-o", str(out)]) == 0, capsys.readouterr().err
    skin = json.loads((out / "creature-skin.json").read_text())
    assert skin["bones"] == 19 and skin["max_partition_error"] < 1e-8
    glb = read_glb(out / "creature.glb")
    assert len(glb.bone_names) == 19 and glb.W.shape == (skin["vertices"], 19)
    field = json.loads((out / "field-stats.json").read_text())
    assert field["singularity_index_sum"] == field["euler_characteristic"] == 2
    assert (out / "field" / "field.rawfield").is_file() and (out / "field" / "field.png").is_file()
    quad = json.loads((out / "creature-quad.json").read_text())
    assert quad["quads"] > 0 and quad["closed_manifold"] and quad["inverted_quads"] == 0
    assert (out / "creature-quad.glb").is_file() and (out / "creature-quad.png").is_file()
    sketch = json.loads((out / "sketch.json").read_text())
    assert sketch["closed"] and sketch["manifold"] and sketch["bones"] >= 2
    face = json.loads((out / "face" / "stats.json").read_text())
    shapes = sorted(p.stem for p in (out / "face" / "rig").glob("*.obj"))
    assert "neutral" in shapes and len(shapes) - 1 == face["n_blendshapes"] >= 6
    assert (out / "face" / "face.png").is_file()
