"""Shared builders for the field tests: small meshes, rigs and distance-based weights."""

from __future__ import annotations

import numpy as np
import pytest

from rigkit.core import Mesh, Skeleton


def grid_strip(nx=24, ny=6, lx=4.0, ly=1.0) -> Mesh:
    """An open flat strip in the xy-plane, triangulated with alternating diagonals."""
    x, y = np.meshgrid(np.linspace(0, lx, nx + 1), np.linspace(0, ly, ny + 1), indexing="ij")
    V = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    idx = np.arange(V.shape[0]).reshape(nx + 1, ny + 1)
    F = []
    for i in range(nx):
        for j in range(ny):
            a, b, c, d = idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]
            F += [[a, b, c], [a, c, d]] if (i + j) % 2 == 0 else [[a, b, d], [b, c, d]]
    return Mesh(V, np.asarray(F))


def open_cylinder(nu=24, nv=10, r=0.5, h=3.0) -> Mesh:
    """The side of a cylinder around the z axis (open at both ends), outward normals."""
    t = np.linspace(0, 2 * np.pi, nu, endpoint=False)
    z = np.linspace(0, h, nv + 1)
    V = np.array([[r * np.cos(a), r * np.sin(a), zz] for zz in z for a in t])
    F = []
    for j in range(nv):
        for i in range(nu):
            a, b = j * nu + i, j * nu + (i + 1) % nu
            c, d = a + nu, b + nu
            F += [[a, b, d], [a, d, c]]
    return Mesh(V, np.asarray(F))


def segment_distance(P, A, B):
    """Distance (k, b) from points P (k, 3) to the segments A[i]-B[i]."""
    d = B - A
    t = np.clip(np.einsum("kbj,bj->kb", P[:, None, :] - A[None], d) / np.einsum("bj,bj->b", d, d), 0, 1)
    Q = A[None] + t[..., None] * d[None]
    return np.linalg.norm(P[:, None, :] - Q, axis=2)


def distance_weights(V, skeleton: Skeleton, power=4.0):
    """Normalised inverse-distance weights to the bone segments (a smooth stand-in for BBW)."""
    D = segment_distance(V, skeleton.C[skeleton.BE[:, 0]], skeleton.C[skeleton.BE[:, 1]])
    W = 1.0 / np.maximum(D, 1e-9) ** power
    return W / W.sum(axis=1, keepdims=True)


def inner_point(mesh: Mesh, vertex: int, depth: float) -> np.ndarray:
    """A point ``depth`` behind the surface at ``vertex`` (along minus the vertex normal)."""
    from rigkit.core.operators import vertex_normals

    return mesh.V[vertex] - depth * vertex_normals(mesh.V, mesh.F)[vertex]


@pytest.fixture(scope="session")
def knight(data_dir):
    """decimated-knight with a two-bone rig through its inside and distance weights."""
    from rigkit.core.geometry import winding_number
    from rigkit.io import read_mesh

    mesh = read_mesh(data_dir / "meshes" / "small" / "decimated-knight.off")
    lo, hi = mesh.V.min(0), mesh.V.max(0)
    c = 0.5 * (lo + hi)
    e = np.array([0.0, 0.2 * (hi - lo)[1], 0.0])  # along the knight's height
    C = np.stack([c - 0.5 * e, c + 0.5 * e, c + 1.5 * e, c + 0.5 * e + [0.15 * (hi - lo)[0], 0, 0]])
    w = winding_number(mesh.V, mesh.F, C)
    assert (w > 0.5).all(), w  # the rig is inside
    sk = Skeleton(C, np.array([[0, 1], [1, 2], [1, 3]]))
    return mesh, sk, distance_weights(mesh.V, sk)


@pytest.fixture(scope="session")
def eight(data_dir):
    """eight.off (genus 2) with a short two-bone rig just inside the surface."""
    from rigkit.core.geometry import winding_number
    from rigkit.io import read_mesh

    mesh = read_mesh(data_dir / "meshes" / "polyvector" / "eight.off")
    depth = 0.02 * mesh.bbox_diagonal
    C = np.stack([inner_point(mesh, i, depth) for i in (0, 1000, 2000)])
    assert (winding_number(mesh.V, mesh.F, C) > 0.5).all()
    sk = Skeleton(C, np.array([[0, 1], [1, 2]]))
    return mesh, sk, distance_weights(mesh.V, sk)
