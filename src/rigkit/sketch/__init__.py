"""Sketch-based rigged modeling (RigMesh): strokes to always-rigged parts; cut, merge, skeleton editing, posing.

The entry point is :class:`RiggedModel`::

    from rigkit.sketch import RiggedModel, load_session, save_session
    m = RiggedModel(canvas=(800, 600))
    m.add_part(stroke)                     # closed stroke, canvas pixels, y down
    m.cut([[400, 50], [400, 550]])         # plane through the line, along the view
    m.merge(1, 0)                          # part 1 into part 0
    m.split_bone(0); m.pose([[0, [0, 0, 0.26, 0.97]]])
    save_session(m, "session.json"); m.to_glb("model.glb")

Modules, bottom first (each imports only modules listed before it):
``part`` (Canvas, SketchParams, views, Part, part weights), ``surface``
(uniform averaging, rings, seam smoothing), ``chordal_axis`` (CDT, chords,
cap/pipe/junction), ``contour`` (stroke checks, repair, isodistance
resampling), ``inflate`` (surface), ``skeletonize`` (skeleton from the axis),
``weights`` (local weight updates of cut and merge), ``metrics`` (IoU,
Laplacian, self-intersections), ``skeleton_edit``, ``cut``, ``merge``,
``build`` (a part from a stroke or an imported rig), ``model``
(:class:`RiggedModel`), ``session`` (session files). Figures:
:mod:`rigkit.viz.sketch`.
"""

from rigkit.sketch.build import build_part
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.part import Canvas, Part, SketchParams, view_rotation
from rigkit.sketch.session import load_session, replay, save_session

__all__ = ["RiggedModel", "SketchParams", "Part", "Canvas", "build_part", "view_rotation", "load_session", "replay",
           "save_session"]
