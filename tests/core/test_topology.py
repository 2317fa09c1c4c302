"""core.topology: edges, face counts, orientation, closedness, adjacency, components against brute force."""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest
import trimesh

from rigkit.core import Mesh
from rigkit.core.topology import (
    connected_components,
    edge_face_counts,
    edges,
    graph_components,
    half_edges,
    is_closed_manifold,
    is_consistently_oriented,
    vertex_adjacency,
)
from rigkit.io import read_mesh
from tests.conftest import DATA


@pytest.fixture(scope="module")
def sphere():
    s = trimesh.creation.icosphere(subdivisions=2)
    return np.asarray(s.vertices), np.asarray(s.faces, dtype=np.int64)


@pytest.fixture(scope="module")
def arm_faces():
    return read_mesh(DATA / "rigs/arm/arm.obj").F


def brute_edge_counts(F) -> Counter:
    return Counter(tuple(sorted((int(f[k]), int(f[(k + 1) % 3])))) for f in F for k in range(3))


def test_half_edges_are_the_face_boundaries_in_order(sphere):
    _, F = sphere
    he = half_edges(F)
    m = len(F)
    assert he.shape == (3 * m, 2)
    for k, (a, b) in enumerate(((0, 1), (1, 2), (2, 0))):
        np.testing.assert_array_equal(he[k * m:(k + 1) * m], F[:, [a, b]])


@pytest.mark.parametrize("which", ["sphere", "arm"])
def test_edges_of_a_closed_mesh_match_brute_force(which, sphere, arm_faces):
    F = sphere[1] if which == "sphere" else arm_faces
    E = edges(F)
    brute = brute_edge_counts(F)
    assert 2 * len(E) == 3 * len(F)  # closed: every edge on two faces
    assert (E[:, 0] < E[:, 1]).all()
    assert [tuple(e) for e in E.tolist()] == sorted(brute)  # each once, lexicographic order
    counts = edge_face_counts(F)
    assert counts.tolist() == [brute[tuple(e)] for e in E.tolist()]
    assert (counts == 2).all() and counts.sum() == 3 * len(F)


def test_edge_face_counts_find_boundary_and_nonmanifold_edges(sphere):
    _, F = sphere
    open_F = F[5:]  # five faces removed: a hole
    E, c = edges(open_F), edge_face_counts(open_F)
    brute = brute_edge_counts(open_F)
    assert {tuple(e) for e in E[c == 1].tolist()} == {e for e, k in brute.items() if k == 1}
    assert (c == 1).sum() > 0
    # three triangles on one edge (0, 1)
    Fn = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    assert edges(Fn)[edge_face_counts(Fn) == 3].tolist() == [[0, 1]]


def test_orientation_and_closedness(sphere):
    _, F = sphere
    assert is_consistently_oriented(F) and is_closed_manifold(F)
    # Relabelling corners cyclically or permuting faces changes neither.
    rng = np.random.default_rng(0)
    G = np.roll(F, 1, axis=1)[rng.permutation(len(F))]
    assert is_consistently_oriented(G) and is_closed_manifold(G)
    flipped = F.copy()
    flipped[7] = flipped[7, ::-1]
    assert not is_consistently_oriented(flipped) and not is_closed_manifold(flipped)
    holed = F[1:]
    assert is_consistently_oriented(holed) and not is_closed_manifold(holed)
    # Two closed tetrahedra sharing the edge (0, 1): every directed edge has
    # its reverse, but the shared edge has four faces.
    tet = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    other = np.where(tet >= 2, tet + 2, tet)
    assert is_closed_manifold(tet) and not is_closed_manifold(np.vstack([tet, other]))
    assert not is_closed_manifold(np.zeros((0, 3), int))


def test_vertex_adjacency_is_the_symmetric_edge_graph(sphere):
    V, F = sphere
    n = len(V) + 1  # one loose vertex
    A = vertex_adjacency(F, n)
    assert A.shape == (n, n) and (A != A.T).nnz == 0
    assert A.nnz == 2 * len(edges(F)) and set(np.unique(A.data)) == {1.0}
    assert A.diagonal().sum() == 0
    deg = Counter()
    for a, b in brute_edge_counts(F):
        deg[a] += 1
        deg[b] += 1
    np.testing.assert_array_equal(np.asarray(A.sum(axis=1)).ravel(), [deg[i] for i in range(n)])


def test_connected_components_label_whole_faces(sphere):
    V, F = sphere
    n = len(V)
    two = np.vstack([F, F + n])  # two disjoint spheres
    count, label = connected_components(two, 2 * n + 1)  # and a loose vertex
    assert count == 3
    assert (label[two] == label[two[:, :1]]).all()  # a face's corners share a component
    assert label[0] != label[n] and label[2 * n] not in (label[0], label[n])


def test_graph_components_match_a_union_find_on_random_graphs():
    """Same partition as a plain union-find, labels numbered by each component's smallest node."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        n = int(rng.integers(1, 60))
        E = rng.integers(0, n, size=(int(rng.integers(0, 2 * n)), 2))
        parent = list(range(n))

        def find(a):
            while parent[a] != a:
                a = parent[a]
            return a

        for a, b in E.tolist():
            parent[find(a)] = find(b)
        roots = [find(a) for a in range(n)]
        first = {}
        expected = [first.setdefault(r, len(first)) for r in roots]
        count, label = graph_components(E, n)
        assert count == len(first) and label.tolist() == expected
        assert graph_components(E[:, ::-1], n)[1].tolist() == expected  # direction does not matter


def test_mesh_reports_come_from_topology(sphere, arm_faces):
    V, F = sphere
    m = Mesh(V, F[1:])  # one face removed: a disc
    np.testing.assert_array_equal(m.edges, edges(m.F))
    np.testing.assert_array_equal(m.edge_face_counts, edge_face_counts(m.F))
    assert len(m.boundary_edges) == int((edge_face_counts(m.F) == 1).sum()) > 0
    assert not m.is_closed and m.is_edge_manifold and m.is_consistently_oriented
    assert m.euler_characteristic == 1
    assert not m.edges.flags.writeable  # cached: nobody may change it
