"""Combinatorics of triangle meshes: edges, closedness, orientation, components.

Functions take the face array ``F`` (m, 3) (and the vertex count ``n`` where
isolated vertices matter) and never look at positions. Half-edge keys are 1-D
integers ``a * n + b``, which sort and search far faster than
``np.unique(..., axis=0)`` on pairs.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components as _csgraph_components


def half_edges(F) -> np.ndarray:
    """Directed edges (3m, 2) of the faces: ``(F[:,0],F[:,1]), (F[:,1],F[:,2]), (F[:,2],F[:,0])``."""
    F = np.asarray(F, dtype=np.int64)
    return np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])


def edges(F) -> np.ndarray:
    """Undirected edges (e, 2) with ``a < b``, each once, sorted."""
    F = np.asarray(F, dtype=np.int64)
    if F.size == 0:
        return np.zeros((0, 2), np.int64)
    n = int(F.max()) + 1
    he = np.sort(half_edges(F), axis=1)
    k = np.unique(he[:, 0] * n + he[:, 1])
    return np.stack([k // n, k % n], axis=1)


def is_closed_manifold(F) -> bool:
    """Closed, edge-manifold and consistently oriented: every directed edge once, with its reverse."""
    F = np.asarray(F, dtype=np.int64)
    if F.size == 0:
        return False
    n = int(F.max()) + 1
    he = half_edges(F)
    key = he[:, 0] * n + he[:, 1]
    u = np.unique(key)
    if len(u) != len(key):
        return False
    rev = he[:, 1] * n + he[:, 0]
    pos = np.minimum(np.searchsorted(u, rev), len(u) - 1)
    return bool((u[pos] == rev).all())


def vertex_adjacency(F, n: int) -> sp.csr_matrix:
    """Symmetric 0/1 vertex adjacency (n, n) of the mesh's edges."""
    E = edges(F)
    A = sp.coo_matrix((np.ones(len(E)), (E[:, 0], E[:, 1])), shape=(n, n))
    A = (A + A.T).tocsr()
    A.data[:] = 1.0
    return A


def connected_components(F, n: int) -> tuple[int, np.ndarray]:
    """Edge-connected vertex components: ``(count, label)`` with ``label`` (n,); isolated vertices are their own."""
    return _csgraph_components(vertex_adjacency(F, n), directed=False)
