"""Sketch-based rigged modeling (RigMesh): strokes to always-rigged parts; cut, merge, skeleton editing, posing.

The entry point is :class:`RiggedModel`::

    from rigkit.sketch import RiggedModel
    m = RiggedModel(canvas=(800, 600))
    m.add_part(stroke)                     # closed stroke, canvas pixels, y down
    m.cut([[400, 50], [400, 550]])         # plane through the line, along the view
    m.merge(1, 0)                          # part 1 into part 0
    m.split_bone(0); m.pose([[0, [0, 0, 0.26, 0.97]]])
    m.save("session.json"); m.to_glb("model.glb")

Modules: ``contour`` (stroke checks, repair, isodistance resampling),
``chordal_axis`` (CDT, chords, cap/pipe/junction), ``inflate`` (surface),
``skeletonize`` (skeleton from the axis), ``weights`` (bone heat and local
updates), ``cut``, ``merge``, ``skeleton_edit``, ``model``, ``session``
(session files), ``metrics`` (IoU, Laplacian, self-intersections),
``figure`` (PNG).
"""

from rigkit.sketch.model import Part, RiggedModel, SketchParams, build_part, view_rotation
from rigkit.sketch.session import load_session, replay

__all__ = ["RiggedModel", "SketchParams", "Part", "build_part", "view_rotation", "load_session", "replay"]
