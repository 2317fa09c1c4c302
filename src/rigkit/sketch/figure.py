"""Figure of a sketched model: shaded mesh coloured by dominant bone, skeleton on top, rest and posed."""

from __future__ import annotations

import numpy as np


def plot_model(path, model, view=(20.0, -25.0)) -> None:
    """Write a PNG of ``model`` (rest pose; a second panel when a pose is set)."""
    from rigkit.skinning.deform import forward_kinematics, posed_joints
    from rigkit.viz.rig import plot_rig

    V, F, C, BE, W = model._combined()
    Q = model.current_pose()
    posed = None
    if not np.allclose(Q, np.array([0.0, 0.0, 0.0, 1.0])):
        Vp = model.posed_vertices()
        Cs = []
        off = 0
        for p in model.parts:
            b = p.skeleton.n_bones
            R, T = forward_kinematics(p.skeleton, Q[off : off + b])
            Cs.append(posed_joints(p.skeleton, R, T))
            off += b
        posed = (Vp, np.vstack(Cs))
    plot_rig(path, V, F, W, C, BE, title=f"{len(model.parts)} part(s), {len(BE)} bones", posed=posed, view=view)
