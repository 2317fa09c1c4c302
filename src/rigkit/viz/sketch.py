"""Figure of a sketched model: shaded mesh coloured by dominant bone, skeleton on top, rest and posed."""

from __future__ import annotations

import numpy as np

from rigkit.sketch.model import RiggedModel
from rigkit.viz.rig import plot_rig


def plot_model(path, model: RiggedModel, view=(20.0, -25.0)) -> None:
    """Write a PNG of ``model`` (rest pose; a second panel when a pose is set).

    Uses the model's public API only: :attr:`~rigkit.sketch.model.RiggedModel.rig`,
    ``current_pose``, ``posed_vertices`` and ``posed_joints``.
    """
    rig = model.rig
    posed = None
    if not np.allclose(model.current_pose(), np.array([0.0, 0.0, 0.0, 1.0])):
        posed = (model.posed_vertices(), model.posed_joints())
    C, BE = rig.skeleton.C, rig.skeleton.BE
    plot_rig(path, rig.mesh.V, rig.mesh.F, rig.W, C, BE, title=f"{len(model.parts)} part(s), {len(BE)} bones",
             posed=posed, view=view)
