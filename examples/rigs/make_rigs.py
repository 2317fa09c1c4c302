"""Build the TGF rigs of the thesis' test meshes from each mesh's medial structure.

For every mesh: sample a grid of points inside the surface (winding number >
0.5), keep the "deep" ones (distance to the surface at least 60 % of the
largest distance within two grid cells: a thinned medial set), choose the
joints by farthest-point sampling from the deepest point, connect them by a
minimum spanning tree over segments that stay inside the mesh, and close the
requested number of loops with the inside segments whose endpoints are
farthest apart along the tree (so loops go around handles, not across a limb).

Deterministic. Run from the repository root::

    .venv/bin/python examples/rigs/make_rigs.py

Writes examples/rigs/<name>.tgf; examples/rigs/README.md describes them.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import minimum_spanning_tree, shortest_path

HERE = Path(__file__).resolve().parent
DATA = HERE.parents[1].parent / "shared" / "data"

#: name -> (mesh path under shared/data, joints, bones)
RIGS = {
    "eight-high": ("meshes/polyvector/eight.off", 19, 20),
    "eight-low": ("meshes/polyvector/eight.off", 7, 8),
    "horsers": ("meshes/polyvector/horsers.off", 21, 20),
    "bunny": ("meshes/tet/bunny.off", 21, 20),
    "rocker-arm2500": ("meshes/polyvector/rocker-arm2500.obj", 22, 25),
    "teddy": ("meshes/polyvector/teddy.off", 11, 10),
    "bumpy-cube": ("meshes/polyvector/bumpy-cube.obj", 9, 8),
}


def inside_samples(V, F, res=48):
    import igl

    lo, hi = V.min(0), V.max(0)
    h = (hi - lo).max() / res
    axes = [np.arange(lo[k] + h / 2, hi[k], h) for k in range(3)]
    G = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    w = np.asarray(igl.fast_winding_number(V, F, np.ascontiguousarray(G))).ravel()
    P = G[w > 0.5]
    d2, _, _ = igl.point_mesh_squared_distance(P, V, F)
    return P, np.sqrt(np.asarray(d2).ravel()), h


def segment_inside(V, F, A, B, k=12, margin=0.0):
    import igl

    t = np.linspace(0.0, 1.0, k)
    Q = (A[:, None, :] * (1 - t)[None, :, None] + B[:, None, :] * t[None, :, None]).reshape(-1, 3)
    w = np.asarray(igl.fast_winding_number(V, F, np.ascontiguousarray(Q))).ravel().reshape(len(A), k)
    return (w > 0.5).all(axis=1)


def build_rig(V, F, n_joints, n_bones):
    from scipy.spatial import cKDTree

    P, d, h = inside_samples(V, F)
    tree = cKDTree(P)
    nb = tree.query_ball_point(P, 2.01 * h)
    local_max = np.array([d[n].max() for n in nb])
    deep = d >= 0.6 * local_max
    P, d = P[deep], d[deep]
    # farthest-point sampling, starting at the deepest point
    J = [int(np.argmax(d))]
    dist = np.linalg.norm(P - P[J[0]], axis=1)
    for _ in range(n_joints - 1):
        J.append(int(np.argmax(dist)))
        dist = np.minimum(dist, np.linalg.norm(P - P[J[-1]], axis=1))
    C = P[J]
    a, b = np.triu_indices(n_joints, 1)
    L = np.linalg.norm(C[a] - C[b], axis=1)
    ok = segment_inside(V, F, C[a], C[b])
    # outside segments stay possible, but cost far more (keeps the graph connected)
    cost = np.where(ok, L, 50.0 * L + 10.0 * L.max())
    M = sp.coo_matrix((cost, (a, b)), shape=(n_joints, n_joints)).tocsr()
    T = minimum_spanning_tree(M).tocoo()
    edges = {(min(i, j), max(i, j)) for i, j in zip(T.row, T.col)}
    # loops: inside segments joining joints far apart along the tree
    Tl = sp.coo_matrix((np.linalg.norm(C[T.row] - C[T.col], axis=1), (T.row, T.col)), shape=M.shape)
    D = shortest_path(Tl, directed=False)
    order = np.argsort(-(D[a, b] / L))
    for k in order:
        if len(edges) >= n_bones:
            break
        e = (int(a[k]), int(b[k]))
        if ok[k] and e not in edges and D[a[k], b[k]] > 2.5 * L[k]:
            edges.add(e)
    BE = np.array(sorted(edges))
    return C, BE


def main(names):
    sys.path.insert(0, str(HERE.parents[1] / "src"))
    from rigkit.core import Skeleton
    from rigkit.io import read_mesh, write_tgf

    for name in names or RIGS:
        path, nj, nb = RIGS[name]
        mesh = read_mesh(DATA / path)
        C, BE = build_rig(np.ascontiguousarray(mesh.V), np.ascontiguousarray(mesh.F), nj, nb)
        write_tgf(HERE / f"{name}.tgf", Skeleton(C, BE))
        print(f"{name}: {len(C)} joints, {len(BE)} bones")


if __name__ == "__main__":
    main(sys.argv[1:])
