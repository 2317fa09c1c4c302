"""Deformation-aware alignment: quads that follow the skin's principal stretch directions keep their corners better."""

from __future__ import annotations

import igl
import numpy as np

from rigkit.core.transforms import axis_angle_quat
from rigkit.field.quad import QuadParams, rig_quad_mesh
from rigkit.field.quad.metrics import closest_points
from rigkit.field.quad.strain import bend_poses, blend_with_field, main_joints, strain_crosses
from rigkit.skinning.deform import pose_vertices
from tests.field.quad.test_quad_mesh import check_valid


def bend(skel, deg, axis=(1.0, 0, 0)):
    """The capsule's second bone bent by ``deg`` about ``axis``."""
    Q = np.tile([0.0, 0, 0, 1], (skel.n_bones, 1))
    Q[1] = axis_angle_quat(np.asarray(axis), np.radians(deg))
    return Q


def corner_change(X, QF, V, F, W, skel, Q):
    """Mean |corner angle change| (degrees, DQS) of the quads at the joint, the input's weights interpolated."""
    _, f, C = closest_points(V, F, X)
    Wx = np.einsum("kj,kjb->kb", igl.barycentric_coordinates(C, V[F[f, 0]], V[F[f, 1]], V[F[f, 2]]), W[F[f]])

    def angles(Y):
        Yq = Y[QF]
        u, w = np.roll(Yq, -1, axis=1) - Yq, np.roll(Yq, 1, axis=1) - Yq
        c = (u * w).sum(2) / np.linalg.norm(u, axis=2) / np.linalg.norm(w, axis=2)
        return np.degrees(np.arccos(np.clip(c, -1, 1)))

    wf = Wx[:, 1][QF].mean(1)
    at = (wf > 0.1) & (wf < 0.9)
    Y = pose_vertices(X, Wx, skel, Q, "dqs")
    return float(np.abs(angles(Y)[at] - angles(X)[at]).mean())


def test_strain_is_zero_on_rigid_parts_and_at_rest(capsule_case):
    mesh, skel, field = capsule_case
    V, F, W = mesh.V, mesh.F, field.W
    assert main_joints(skel, W) == [1]
    assert np.abs(strain_crosses(V, F, W, skel, [bend(skel, 0)])).max() < 1e-9
    zs = strain_crosses(V, F, W, skel, [bend(skel, 60), bend(skel, -60)])
    wf = W[:, 1][F]
    rigid = (wf.max(1) < 1e-4) | (wf.min(1) > 1 - 1e-4)  # every corner moves with one bone
    joint = (wf.mean(1) > 0.3) & (wf.mean(1) < 0.7)
    assert np.abs(zs[rigid]).max() < 1e-6 < np.abs(zs[joint]).mean()
    raw, share = blend_with_field(V, F, field.raw, zs, QuadParams().strain_kappa)
    assert raw.shape == (len(F), 1, 3) and np.allclose(share[rigid], 0, atol=1e-4) and share[joint].mean() > 0.5


def test_poses_make_quads_keep_their_corners_at_the_bent_joint(capsule_case):
    mesh, skel, field = capsule_case
    params = QuadParams(faces=1500)
    plain = rig_quad_mesh(mesh, skel, raw=field.raw, W=field.W, params=params)
    poses = [bend(skel, 60), bend(skel, -60)]
    aware = rig_quad_mesh(mesh, skel, raw=field.raw, W=field.W, params=params, poses=poses)
    check_valid(aware.quad, 1500)
    assert aware.to_dict()["alignment"].startswith("rig field + strain") and aware.to_dict()["strain_faces"] > 0
    # measured at another angle than the sample poses
    Q = bend(skel, 75)
    before = corner_change(plain.quad.V, plain.quad.QF, mesh.V, mesh.F, field.W, skel, Q)
    after = corner_change(aware.quad.V, aware.quad.QF, mesh.V, mesh.F, field.W, skel, Q)
    assert after < 0.85 * before, (before, after)


def test_bend_poses_bend_every_main_joint_both_ways(capsule_case):
    _, skel, field = capsule_case
    poses = bend_poses(skel, field.W, 45.0, axes=3)
    assert len(poses) == 6
    ang = 2 * np.degrees(np.arccos(np.clip(np.array([Q[1, 3] for Q in poses]), -1, 1)))
    assert np.allclose(ang, 45.0) and all(np.allclose(Q[0], [0, 0, 0, 1]) for Q in poses)


def test_poses_smooth_the_blended_crosses_over_a_lattice_cell(capsule_case):
    """With poses, ``rig_quad_mesh`` meshes the blended field with ``orientation_smoothing`` raised to
    ``strain_smoothing`` (the same mesh as ``quad_mesh`` given those settings); at 0 the crosses are used exactly."""
    from rigkit.field.quad import quad_mesh
    from rigkit.field.quad.relax import joint_zone

    mesh, skel, field = capsule_case
    poses = [bend(skel, 60), bend(skel, -60)]
    raw, _ = blend_with_field(mesh.V, mesh.F, field.raw, strain_crosses(mesh.V, mesh.F, field.W, skel, poses),
                              QuadParams().strain_kappa)
    zone = joint_zone(mesh.F, field.W)
    meshes = {}
    for smoothing in (1.0, 0.0):
        params = QuadParams(faces=800, strain_smoothing=smoothing)
        aware = rig_quad_mesh(mesh, skel, raw=field.raw, W=field.W, params=params, poses=poses).quad
        assert aware.params.orientation_smoothing == smoothing
        direct = quad_mesh(mesh, raw, params.replace(orientation_smoothing=smoothing), joint_zone=zone)
        assert np.array_equal(aware.QF, direct.QF) and np.array_equal(aware.V, direct.V)
        meshes[smoothing] = aware
    assert not np.array_equal(meshes[0.0].V, meshes[1.0].V)  # the smoothing does something here
