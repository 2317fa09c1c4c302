"""Importing a rig whose skeleton is a forest (libigl's armadillo: two trees and two point handles).

The pieces are joined into one tree by connecting bones (a minimum spanning tree
over the pieces, each bone from a joint of one piece to the root of another),
point handles are dropped, and
what was done is reported; the imported part then cuts, merges, splits, poses,
keys, exports and replays like any other.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.spatial.distance import cdist

from rigkit.core.errors import InputError
from rigkit.core.skeleton import Skeleton
from rigkit.core.topology import graph_components
from rigkit.io.meshes import read_mesh
from rigkit.io.tgf import read_tgf
from rigkit.sketch.build import join_forest
from rigkit.sketch.model import RiggedModel
from rigkit.sketch.session import load_session, save_session


@pytest.fixture(scope="module")
def armadillo(data_dir):
    d = data_dir / "rigs" / "armadillo"
    return read_mesh(d / "armadillo.obj"), read_tgf(d / "armadillo.tgf")


@pytest.fixture(scope="module")
def imported(armadillo):
    """The armadillo imported with bone heat weights (a few seconds, once per module)."""
    mesh, skel = armadillo
    m = RiggedModel()
    m.add_rig(mesh, skel)
    return m


def _spanning_length(C, label, k, roots):
    """Least total length of k - 1 bones joining k trees, each from a joint of one to the root of the other
    (brute force over every tree of pairs of pieces)."""
    best = np.full((k, k), np.inf)
    for a, b in itertools.combinations(range(k), 2):
        best[a, b] = best[b, a] = min(cdist(C[[roots[a]]], C[label == b]).min(), cdist(C[[roots[b]]], C[label == a]).min())
    least = np.inf
    for edges in itertools.combinations(list(itertools.combinations(range(k), 2)), k - 1):
        if graph_components(np.array(edges), k)[0] == 1:
            least = min(least, sum(best[a, b] for a, b in edges))
    return least


def test_join_forest_makes_the_shortest_tree_and_keeps_the_bones():
    rng = np.random.default_rng(7)
    # four chains at random places, with point handles between them
    chains = [rng.normal(size=3) * 3 + np.cumsum(rng.normal(size=(n, 3)), axis=0) for n in (3, 4, 2, 5)]
    handles = rng.normal(size=(3, 3))
    C = np.vstack([handles[:1], chains[0], handles[1:2], chains[1], chains[2], handles[2:], chains[3]])
    is_handle = np.zeros(len(C), bool)
    is_handle[[0, 4, 11]] = True
    idx = np.flatnonzero(~is_handle)
    BE, start = [], 0
    for ch in chains:
        BE += [[idx[start + i], idx[start + i + 1]] for i in range(len(ch) - 1)]
        start += len(ch)
    sk = Skeleton(C, BE, names=tuple(f"b{i}" for i in range(len(BE))))
    W = rng.random((10, sk.n_bones))
    one, W2, report = join_forest(sk, W)
    assert report == {"pieces": 4, "connecting_bones": 3, "dropped_joints": 3}
    t = one.tree
    assert len(t.root_joints) == 1 and len(t.cycle_bones) == 0 and one.n_joints == one.n_bones + 1
    assert len(one.point_handles) == 0
    # the given bones first, in order and with their names and positions; the connecting bones after them
    np.testing.assert_array_equal(one.C, C[~is_handle])
    np.testing.assert_array_equal(one.C[one.BE[: sk.n_bones]], C[sk.BE])
    assert one.names[: sk.n_bones] == sk.names and one.names[sk.n_bones:] == ("bone10", "bone11", "bone12")
    # the connecting bones are the minimum spanning tree over the pieces
    k, label = graph_components(one.BE[: sk.n_bones], one.n_joints)
    links = one.BE[sk.n_bones:]
    assert (label[links[:, 0]] != label[links[:, 1]]).all()
    own = Skeleton(one.C, one.BE[: sk.n_bones]).tree.root_joints  # each piece's own root
    roots = np.empty(k, dtype=np.int64)
    roots[label[own]] = own
    assert set(links[:, 1].tolist()) <= set(own.tolist())  # every connecting bone ends at a piece's root ...
    assert not t.flipped[: sk.n_bones].any()  # ... so no given bone changes direction
    np.testing.assert_allclose(one.bone_lengths[sk.n_bones:].sum(), _spanning_length(one.C, label, k, roots), rtol=1e-12)
    # ... pointing away from the piece of the first joint (which stays the root)
    assert t.root_joints.tolist() == [0] or label[t.root_joints[0]] == label[0]
    # given weights: unchanged, plus a zero column per connecting bone
    np.testing.assert_array_equal(W2[:, : sk.n_bones], W)
    assert W2.shape == (10, sk.n_bones + 3) and not W2[:, sk.n_bones:].any()


def test_join_forest_leaves_a_tree_alone_and_refuses_what_it_cannot_join():
    sk = Skeleton([[0.0, 0, 0], [1, 0, 0], [1, 1, 0]], [[0, 1], [1, 2]])
    same, W, report = join_forest(sk)
    assert same is sk and W is None and report == {"pieces": 1, "connecting_bones": 0, "dropped_joints": 0}
    with pytest.raises(InputError, match="no bones"):
        join_forest(Skeleton([[0.0, 0, 0], [1, 0, 0]], []))
    with pytest.raises(InputError, match="cycle"):
        join_forest(Skeleton([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [5, 5, 5], [6, 5, 5]], [[0, 1], [1, 2], [2, 0], [3, 4]]))
    with pytest.raises(InputError, match="joints 1 and 2 of separate pieces .* same place"):
        join_forest(Skeleton([[0.0, 0, 0], [1, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1], [2, 3]]))


def test_the_armadillo_imports_as_one_tree(armadillo, imported):
    mesh, skel = armadillo
    assert skel.n_bones == 15 and len(skel.tree.root_joints) == 2 and skel.point_handles.tolist() == [17, 18]
    (p,) = imported.parts
    sk = p.skeleton
    assert sk.n_joints == 17 and sk.n_bones == 16
    assert len(sk.tree.root_joints) == 1 and len(sk.tree.cycle_bones) == 0
    np.testing.assert_array_equal(sk.C, skel.C[:17])
    np.testing.assert_array_equal(sk.BE[:15], skel.BE)
    # the connecting bone joins the upper body (TGF joints 1, 3, 12-17) to the lower body (2, 4-11)
    upper = {0, 2, 11, 12, 13, 14, 15, 16}
    a, b = sk.BE[15].tolist()
    assert (a in upper) != (b in upper)
    assert (a, b) == (0, 1)  # from the upper body's root (TGF joint 1) to the lower body's (2, the pelvis): a spine
    op = imported.stats()["operations"][0]
    assert op["op"] == "import_rig" and (op["pieces"], op["connecting_bones"], op["dropped_joints"]) == (2, 1, 2)
    # bone heat weights every bone, the connecting one included, and every vertex
    assert (p.W.max(axis=0) > 0.5).all()
    np.testing.assert_allclose(p.W.sum(axis=1), 1.0, atol=1e-12)
    assert p.mesh.n_vertices == mesh.n_vertices


def test_given_weights_get_a_zero_column_for_the_connecting_bone(armadillo, imported):
    mesh, skel = armadillo
    W = imported.parts[0].W[:, :15] + 1e-3  # 15 columns, as a file of weights for the TGF would have
    m = RiggedModel()
    m.add_rig(mesh, skel, W)
    p = m.parts[0]
    assert p.W.shape == (mesh.n_vertices, 16) and not p.W[:, 15].any()
    np.testing.assert_allclose(p.W[:, :15], W / W.sum(axis=1, keepdims=True), rtol=1e-12)
    with pytest.raises(InputError, match="shape"):
        m.add_rig(mesh, skel, W[:, :14])
    assert len(m.parts) == 1


def test_the_imported_armadillo_poses_keys_exports_and_replays(tmp_path, imported, gltf_validate):
    m = RiggedModel()
    m.apply(imported.operations[0])  # the recorded import: no second bone heat solve
    p = m.parts[0]
    np.testing.assert_array_equal(p.W, imported.parts[0].W)
    V0 = m.mesh.V
    # bend the left thigh (TGF bone 2-4 is bone 3): the foot moves, the head does not
    q = np.tile([0.0, 0.0, 0.0, 1.0], (16, 1))
    q[3] = [np.sin(0.3), 0.0, 0.0, np.cos(0.3)]
    m.key(0.0)
    V = m.pose(q)
    m.key(1.0)
    moved = np.linalg.norm(V - V0, axis=1)
    head = p.W[:, 10] > 0.99  # TGF bone 1-3: the neck and head
    foot = p.W[:, 5] > 0.99  # TGF bone 6-7: the left foot
    assert head.sum() > 100 and foot.sum() > 100
    assert moved[head].max() < 1e-4 and moved[foot].min() > 0.05
    out = tmp_path / "armadillo.glb"
    m.to_glb(out)
    report = gltf_validate(out)
    assert report["numErrors"] == 0, report["errors"]
    session = tmp_path / "armadillo.json"
    save_session(m, session)
    again = load_session(session)
    assert [o["op"] for o in again.operations] == ["import_rig", "key", "pose", "key"]
    np.testing.assert_array_equal(again.parts[0].W, p.W)
    np.testing.assert_array_equal(again.posed_vertices(), m.posed_vertices())
    assert again.to_glb() == m.to_glb()


def test_the_imported_armadillo_splits_cuts_and_merges(imported):
    m = RiggedModel()
    m.apply(imported.operations[0])
    m.split_bone(15)  # the connecting bone
    assert m.parts[0].skeleton.n_bones == 17 and len(m.parts[0].skeleton.tree.root_joints) == 1
    m.cut([[100, 400], [700, 400]])  # across both legs, below the knees
    assert len(m.parts) >= 3
    for p in m.parts:
        sk = p.skeleton
        assert p.mesh.is_closed and p.mesh.is_edge_manifold
        assert len(sk.tree.root_joints) == 1 and len(sk.tree.cycle_bones) == 0 and sk.n_joints == sk.n_bones + 1
    body = int(np.argmax([p.mesh.n_vertices for p in m.parts]))
    leg = next(i for i, p in enumerate(m.parts) if i != body and p.skeleton.n_bones >= 2)
    nb = sum(p.skeleton.n_bones for p in m.parts)
    n = len(m.parts)
    k = m.merge(leg, body)
    assert len(m.parts) == n - 1
    sk = m.parts[k].skeleton
    assert len(sk.tree.root_joints) == 1 and len(sk.tree.cycle_bones) == 0
    assert sum(p.skeleton.n_bones for p in m.parts) >= nb - 1
