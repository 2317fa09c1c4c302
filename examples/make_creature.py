"""Build the bundled example: a four-legged creature and its skeleton.

Written for rigkit (no external data): the body is the union of capsules
around the skeleton's bones (manifold3d), remeshed to near-equilateral
triangles, so the mesh is closed, manifold and genus 0, and every joint lies
inside it. Run ``python examples/make_creature.py`` to regenerate
``examples/creature.obj`` and ``examples/creature.tgf`` (deterministic).
"""

from __future__ import annotations

from pathlib import Path

import manifold3d as m3d
import numpy as np

HERE = Path(__file__).resolve().parent

# joints (x forward, y up, z left); radius of the body around each joint
JOINTS = {
    "hips": ((-0.6, 1.0, 0.0), 0.34),
    "chest": ((0.6, 1.05, 0.0), 0.38),
    "neck": ((1.05, 1.45, 0.0), 0.22),
    "head": ((1.45, 1.6, 0.0), 0.27),
    "snout": ((1.85, 1.5, 0.0), 0.15),
    "tail1": ((-1.2, 1.1, 0.0), 0.18),
    "tail2": ((-1.8, 1.3, 0.0), 0.11),
    "tail3": ((-2.3, 1.6, 0.0), 0.07),
}
for side, z in (("l", 0.26), ("r", -0.26)):
    for end, x in (("f", 0.62), ("b", -0.6)):
        JOINTS[f"{end}{side}_hip"] = ((x, 0.9, z), 0.17)
        JOINTS[f"{end}{side}_knee"] = ((x + 0.05, 0.5, z * 1.1), 0.12)
        JOINTS[f"{end}{side}_foot"] = ((x + 0.0, 0.1, z * 1.1), 0.10)

BONES = [
    ("hips", "chest", "spine"),
    ("chest", "neck", "neck"),
    ("neck", "head", "head"),
    ("head", "snout", "snout"),
    ("hips", "tail1", "tail_base"),
    ("tail1", "tail2", "tail_mid"),
    ("tail2", "tail3", "tail_tip"),
]
for side in "lr":
    for end, root in (("f", "chest"), ("b", "hips")):
        BONES += [
            (root, f"{end}{side}_hip", f"{end}{side}_shoulder" if end == "f" else f"{end}{side}_pelvis"),
            (f"{end}{side}_hip", f"{end}{side}_knee", f"{end}{side}_upper"),
            (f"{end}{side}_knee", f"{end}{side}_foot", f"{end}{side}_lower"),
        ]


def capsule(a, b, ra, rb, segments=24) -> m3d.Manifold:
    a, b = np.asarray(a), np.asarray(b)
    return m3d.Manifold.batch_hull(
        [m3d.Manifold.sphere(ra, segments).translate(tuple(a)), m3d.Manifold.sphere(rb, segments).translate(tuple(b))]
    )


def build():
    names = list(JOINTS)
    solid = m3d.Manifold.batch_boolean(
        [capsule(JOINTS[a][0], JOINTS[b][0], JOINTS[a][1], JOINTS[b][1]) for a, b, _ in BONES], m3d.OpType.Add
    )
    mesh = solid.to_mesh()
    V = np.asarray(mesh.vert_properties[:, :3], dtype=np.float64)
    F = np.asarray(mesh.tri_verts, dtype=np.int64)
    import gpytoolbox as gpy

    V, F = gpy.remesh_botsch(V, F, 8, 0.045, True)
    C = np.asarray([JOINTS[n][0] for n in names])
    BE = np.asarray([[names.index(a), names.index(b)] for a, b, _ in BONES])
    return V, F, C, BE, [n for _, _, n in BONES]


def write_pose(bone_names):
    """A walking pose: one relative rotation per bone, libigl's pose DMAT layout."""
    from rigkit.io import write_dmat
    from rigkit.core.transforms import axis_angle_quat

    angles = {  # bone: (axis, degrees)
        "neck": ((0, 0, 1), -20), "head": ((0, 0, 1), 25), "tail_base": ((0, 1, 0), 25),
        "tail_mid": ((0, 1, 0), 30), "tail_tip": ((0, 0, 1), -30),
        "fl_upper": ((0, 0, 1), 35), "fl_lower": ((0, 0, 1), -45),
        "br_upper": ((0, 0, 1), -30), "br_lower": ((0, 0, 1), 40),
    }
    Q = np.tile([0.0, 0.0, 0.0, 1.0], (len(bone_names), 1))
    for i, name in enumerate(bone_names):
        if name in angles:
            axis, deg = angles[name]
            Q[i] = axis_angle_quat(axis, np.radians(deg))
    write_dmat(HERE / "creature-pose.dmat", Q.reshape(-1, 1))


def main():
    V, F, C, BE, bone_names = build()
    with open(HERE / "creature.obj", "w") as fh:
        fh.write("# rigkit example creature (examples/make_creature.py)\n")
        fh.write("".join(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in V))
        fh.write("".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F))
    with open(HERE / "creature.tgf", "w") as fh:
        fh.write("".join(f"{i + 1} {x:.6f} {y:.6f} {z:.6f}\n" for i, (x, y, z) in enumerate(C)))
        fh.write("#\n")
        fh.write("".join(f"{a + 1} {b + 1} 1 0 0 0 0\n" for a, b in BE))
        fh.write("#\n")
    write_pose(bone_names)
    print(f"creature: {len(V)} vertices, {len(F)} faces, {len(C)} joints, {len(BE)} bones")


if __name__ == "__main__":
    main()
