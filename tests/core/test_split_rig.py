"""split_rig: a skeleton forest splits into one rig per tree; anything else comes back whole."""

from __future__ import annotations

import numpy as np

from rigkit.core.mesh import Mesh
from rigkit.core.rig import split_rig
from rigkit.core.skeleton import Skeleton

TET = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
T = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def _three_pieces():
    """Three disjoint tetrahedra at x = 0, 10, 20; two trees: a chain at x = 0, a bone at x = 20."""
    V = np.vstack([TET, TET + [10, 0, 0], TET + [20, 0, 0]])
    F = np.vstack([T, T + 4, T + 8])
    C = [[0.2, 0.2, 0.2], [0.3, 0.2, 0.2], [0.4, 0.2, 0.2], [20.2, 0.2, 0.2], [20.3, 0.2, 0.2]]
    return Mesh(V, F), Skeleton(C, [[0, 1], [3, 4], [1, 2]], ["a", "c", "b"])


def test_pieces_go_to_the_tree_with_most_weight():
    mesh, sk = _three_pieces()
    W = np.zeros((12, 3))
    W[:4, [0, 2]] = 0.5  # piece 0: the chain
    W[4:8, 1] = 1.0  # piece 1 (at x = 10, nearer the chain): weighted to the far tree
    W[8:, 1] = 1.0
    (m0, s0, w0), (m1, s1, w1) = split_rig(mesh, sk, W)
    assert m0.n_vertices == 4 and m1.n_vertices == 8
    np.testing.assert_array_equal(m1.V, mesh.V[4:])
    # bones keep their order and names, joints are renumbered
    assert s0.BE.tolist() == [[0, 1], [1, 2]] and s0.names == ("a", "b")
    assert s1.BE.tolist() == [[0, 1]] and s1.names == ("c",)
    np.testing.assert_array_equal(s1.C, sk.C[3:])
    np.testing.assert_array_equal(w0, W[:4][:, [0, 2]])
    np.testing.assert_array_equal(w1, W[4:, [1]])
    # every face survives, once
    assert m0.n_faces + m1.n_faces == mesh.n_faces


def test_without_weights_pieces_go_to_the_nearest_joint():
    mesh, sk = _three_pieces()
    (m0, s0, w0), (m1, _, _) = split_rig(mesh, sk)
    assert w0 is None
    assert m0.n_vertices == 8 and m1.n_vertices == 4  # x = 10 is nearer the chain's joints
    np.testing.assert_array_equal(m0.V, mesh.V[:8])


def test_one_tree_cycles_and_unmatched_trees_come_back_whole():
    mesh, _ = _three_pieces()
    one = Skeleton([[0.2, 0.2, 0.2], [0.3, 0.2, 0.2], [9, 0, 0]], [[0, 1]])  # joint 2 is a loose point
    assert split_rig(mesh, one)[0][1] is one and len(split_rig(mesh, one)) == 1
    cyc = Skeleton([[0, 0, 0], [1, 0, 0], [0, 1, 0], [20, 0, 0], [21, 0, 0]], [[0, 1], [1, 2], [2, 0], [3, 4]])
    assert len(split_rig(mesh, cyc)) == 1
    # three trees but the weights give every piece to one of them: nothing to split by
    three = Skeleton([[0, 0, 0], [0.1, 0, 0], [10, 0, 0], [10.1, 0, 0], [20, 0, 0], [20.1, 0, 0]],
                     [[0, 1], [2, 3], [4, 5]])
    W = np.zeros((12, 3))
    W[:, 0] = 1.0
    (m, s, w), = split_rig(mesh, three, W)
    assert m is mesh and s is three and w is W
