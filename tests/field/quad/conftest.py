"""Builders for the quad mesher tests: a closed capsule with a two-bone rig, and its rig-guided field."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core import Mesh, Skeleton


def capsule(radius=0.25, half_length=0.75, rings=40, sides=40, remesh=True) -> Mesh:
    """A closed capsule along z (cylinder ``|z| <= half_length`` with hemispherical caps), outward normals.

    With ``remesh`` the latitude-longitude triangulation is replaced by an
    isotropic one (gpytoolbox's Botsch-Kobbelt remesher), so that no edge
    direction of the input favours the tube's axis.
    """
    # latitude-longitude sphere, the two hemispheres pulled apart along z
    th = np.linspace(0, np.pi, rings + 1)[1:-1]
    ph = np.linspace(0, 2 * np.pi, sides, endpoint=False)
    T, P = np.meshgrid(th, ph, indexing="ij")
    z = radius * np.cos(T)
    z = z + np.where(z >= 0, half_length, -half_length)
    ring = np.stack([radius * np.sin(T) * np.cos(P), radius * np.sin(T) * np.sin(P), z], -1).reshape(-1, 3)
    V = np.vstack([ring, [[0, 0, half_length + radius], [0, 0, -half_length - radius]]])
    top, bot = len(ring), len(ring) + 1
    idx = np.arange(len(ring)).reshape(rings - 1, sides)
    a, b = idx[:-1], np.roll(idx[:-1], -1, axis=1)
    c, d = idx[1:], np.roll(idx[1:], -1, axis=1)
    F = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3), np.stack([b, c, d], -1).reshape(-1, 3),
                        np.stack([np.full(sides, top), idx[0], np.roll(idx[0], -1)], 1),
                        np.stack([np.full(sides, bot), np.roll(idx[-1], -1), idx[-1]], 1)])
    if remesh:
        import gpytoolbox

        h = 2 * np.pi * radius / sides * 1.1
        V, F = gpytoolbox.remesh_botsch(V, F.astype(np.int32), 10, h, True)
    return Mesh(np.asarray(V, float), np.asarray(F, np.int64))


def ball_with_finger(radius=0.5, finger_radius=0.05, edge=0.03) -> tuple[Mesh, Skeleton]:
    """A ball with a thin cylinder (a finger) sticking out along +z, remeshed isotropically, and a two-bone rig.

    At 600 quads a uniform lattice has under two cells around the finger.
    """
    import gpytoolbox
    import manifold3d

    body = manifold3d.Manifold.sphere(radius, 96) + manifold3d.Manifold.cylinder(0.7, finger_radius, finger_radius, 24).translate(
        [0, 0, 0.6 * radius])
    m = body.to_mesh()
    V, F = gpytoolbox.remesh_botsch(np.asarray(m.vert_properties)[:, :3].astype(float),
                                    np.asarray(m.tri_verts).astype(np.int32), 10, edge, True)
    skel = Skeleton(np.array([[0, 0, -0.6 * radius], [0, 0, 0.7 * radius], [0, 0, 0.6 * radius + 0.65]]),
                    np.array([[0, 1], [1, 2]]))
    return Mesh(np.asarray(V, float), np.asarray(F, np.int64)), skel


def two_bone_rig(radius=0.25, half_length=0.75) -> Skeleton:
    """Two bones along the capsule's axis, meeting at its middle."""
    e = half_length + 0.5 * radius
    return Skeleton(np.array([[0, 0, -e], [0, 0, 0.0], [0, 0, e]]), np.array([[0, 1], [1, 2]]))


@pytest.fixture(scope="session")
def capsule_case():
    """Capsule, rig, and the rig-guided field computed on it with bone-heat weights."""
    from rigkit.field import compute_rig_field

    mesh = capsule()
    skel = two_bone_rig()
    res = compute_rig_field(mesh, skel, skinning="heat")
    return mesh, skel, res
