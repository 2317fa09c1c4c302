"""Combinatorics of triangle meshes: edges, closedness, orientation, components.

Functions take the face array ``F`` (m, 3) (and the vertex count ``n`` where
isolated vertices matter) and never look at positions. Half-edge keys are 1-D
integers ``a * n + b``, which sort and search far faster than
``np.unique(..., axis=0)`` on pairs.

The examples use the closed tetrahedron ``F = [[0, 2, 1], [0, 1, 3], [0, 3, 2],
[1, 2, 3]]`` (outward oriented) and the same tetrahedron without its last face.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components as _csgraph_components

from rigkit.core.errors import InputError


def half_edges(F) -> np.ndarray:
    """Directed edges of the faces, face by face within each of three blocks.

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    (3m, 2) int64 array
        ``(F[:,0],F[:,1])`` for all faces, then ``(F[:,1],F[:,2])``, then
        ``(F[:,2],F[:,0])``.

    Examples
    --------
    >>> half_edges([[0, 1, 2]]).tolist()
    [[0, 1], [1, 2], [2, 0]]
    """
    F = np.asarray(F, dtype=np.int64)
    return np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])


def _sorted_unique(key: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.unique(key, return_counts=True)`` for 1-D integer keys, by one sort.

    (numpy 2.4's ``np.unique`` took 50x longer than a sort on 260k keys.)
    """
    s = np.sort(key)
    first = np.empty(len(s), bool)
    first[:1] = True
    np.not_equal(s[1:], s[:-1], out=first[1:])
    start = np.flatnonzero(first)
    return s[start], np.diff(np.append(start, len(s)))


def _undirected_keys(F) -> tuple[np.ndarray, int]:
    """Keys ``min * n + max`` (3m,) of the half-edges, and the ``n`` used."""
    n = int(F.max()) + 1
    he = np.sort(half_edges(F), axis=1)
    return he[:, 0] * n + he[:, 1], n


def edges(F) -> np.ndarray:
    """Undirected edges, each once.

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    (e, 2) int64 array
        Rows ``(a, b)`` with ``a < b``, sorted lexicographically.

    Examples
    --------
    A closed triangle mesh has ``E = 3 F / 2`` edges:

    >>> edges([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]).tolist()
    [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]
    """
    F = np.asarray(F, dtype=np.int64)
    if F.size == 0:
        return np.zeros((0, 2), np.int64)
    key, n = _undirected_keys(F)
    k, _ = _sorted_unique(key)
    return np.stack([k // n, k % n], axis=1)


def edge_face_counts(F) -> np.ndarray:
    """Number of faces on each undirected edge, in the order of :func:`edges`.

    1 marks a boundary edge, 2 an interior manifold edge, more a non-manifold
    edge.

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    (e,) int64 array
        ``counts[i]`` faces use ``edges(F)[i]``.

    Examples
    --------
    The tetrahedron without its face ``(1, 2, 3)``: the edges of that face are
    on the boundary.

    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2]])
    >>> edge_face_counts(F).tolist()
    [2, 2, 2, 1, 1, 1]
    >>> edges(F)[edge_face_counts(F) == 1].tolist()
    [[1, 2], [1, 3], [2, 3]]
    """
    F = np.asarray(F, dtype=np.int64)
    if F.size == 0:
        return np.zeros(0, np.int64)
    key, _ = _undirected_keys(F)
    return _sorted_unique(key)[1].astype(np.int64)


def is_consistently_oriented(F) -> bool:
    """Whether no directed edge is used twice (neighbouring faces agree on orientation).

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    bool
        True when every directed edge ``(a, b)`` occurs in at most one face.

    Examples
    --------
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> is_consistently_oriented(F)
    True
    >>> is_consistently_oriented(np.vstack([F[:3], F[3, ::-1]]))  # one face flipped
    False
    """
    F = np.asarray(F, dtype=np.int64)
    if F.size == 0:
        return True
    n = int(F.max()) + 1
    he = half_edges(F)
    key = np.sort(he[:, 0] * n + he[:, 1])
    return not bool((key[1:] == key[:-1]).any())


def is_closed_manifold(F) -> bool:
    """Closed, edge-manifold and consistently oriented: every directed edge once, with its reverse.

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    bool
        True when every directed edge ``(a, b)`` occurs in exactly one face
        and ``(b, a)`` in exactly one other, so every edge has two faces that
        agree on orientation. False for an empty ``F``.

    Examples
    --------
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> is_closed_manifold(F), is_closed_manifold(F[:3])
    (True, False)
    """
    F = np.asarray(F, dtype=np.int64)
    if F.size == 0:
        return False
    n = int(F.max()) + 1
    he = half_edges(F)
    key = np.sort(he[:, 0] * n + he[:, 1])
    if (key[1:] == key[:-1]).any():  # a directed edge used twice
        return False
    # Every directed edge once and the reversed edges the same set: each edge
    # has exactly its reverse as partner.
    return bool(np.array_equal(key, np.sort(he[:, 1] * n + he[:, 0])))


def vertex_adjacency(F, n: int) -> sp.csr_matrix:
    """Symmetric 0/1 vertex adjacency of the mesh's edges.

    Parameters
    ----------
    F : (m, 3) int array
    n : int
        Number of vertices (at least ``F.max() + 1``).

    Returns
    -------
    (n, n) scipy.sparse.csr_matrix
        1.0 at ``(a, b)`` and ``(b, a)`` for every edge, nothing on the
        diagonal.

    Examples
    --------
    >>> vertex_adjacency([[0, 1, 2]], 4).toarray().astype(int).tolist()
    [[0, 1, 1, 0], [1, 0, 1, 0], [1, 1, 0, 0], [0, 0, 0, 0]]
    """
    E = edges(F)
    A = sp.coo_matrix((np.ones(len(E)), (E[:, 0], E[:, 1])), shape=(n, n))
    A = (A + A.T).tocsr()
    A.data[:] = 1.0
    return A


def connected_components(F, n: int) -> tuple[int, np.ndarray]:
    """Edge-connected vertex components.

    Parameters
    ----------
    F : (m, 3) int array
    n : int
        Number of vertices; vertices on no face are components of their own.

    Returns
    -------
    count : int
    label : (n,) int array
        Component of each vertex, in ``0 .. count - 1``.

    Examples
    --------
    Two triangles sharing no vertex, and a loose vertex 6:

    >>> count, label = connected_components([[0, 1, 2], [3, 4, 5]], 7)
    >>> count, label.tolist()
    (3, [0, 0, 0, 1, 1, 1, 2])
    """
    return graph_components(edges(F), n)


def graph_components(E, n: int) -> tuple[int, np.ndarray]:
    """Connected components of the undirected graph on ``n`` nodes with the edges ``E``.

    Parameters
    ----------
    E : (e, 2) int array
        Edges as node pairs; repeated edges and either direction are fine.
    n : int
        Number of nodes; nodes on no edge are components of their own.

    Returns
    -------
    count : int
    label : (n,) int array
        Component of each node, in ``0 .. count - 1``, numbered in the order
        of each component's smallest node.

    Examples
    --------
    The bones 0-1, 1-2 and 4-3 of a five-joint skeleton:

    >>> count, label = graph_components([[0, 1], [1, 2], [4, 3]], 5)
    >>> count, label.tolist()
    (2, [0, 0, 0, 1, 1])
    >>> graph_components(np.zeros((0, 2), int), 3)[1].tolist()
    [0, 1, 2]
    """
    E = np.asarray(E, dtype=np.int64).reshape(-1, 2)
    G = sp.coo_matrix((np.ones(len(E)), (E[:, 0], E[:, 1])), shape=(n, n))
    count, label = _csgraph_components(G, directed=False)
    return int(count), label

def fan_triangulate(polygons) -> tuple[np.ndarray, np.ndarray]:
    """Fan-triangulate polygons: ``(v0, v1, ..., vk)`` gives the triangles ``(v0, vi, vi+1)``, ``i = 1..k-1``.

    Parameters
    ----------
    polygons : (p, k) int array, or a sequence of p index sequences
        Polygons (quads, n-gons, or a mix), each with at least 3 vertices.

    Returns
    -------
    F : (t, 3) int64 array
        Triangles, those of each polygon consecutive and in fan order.
    owner : (t,) int64 array
        The polygon each triangle comes from.

    Raises
    ------
    InputError
        A polygon with fewer than 3 vertices.

    Examples
    --------
    >>> F, owner = fan_triangulate([[0, 1, 2, 3], [3, 2, 4]])
    >>> F.tolist(), owner.tolist()
    ([[0, 1, 2], [0, 2, 3], [3, 2, 4]], [0, 0, 1])
    >>> fan_triangulate(np.array([[0, 1, 2, 3]]))[0].shape
    (2, 3)
    """
    if isinstance(polygons, np.ndarray) and polygons.ndim == 2:
        P = polygons.astype(np.int64)
        sizes = np.full(len(P), P.shape[1], dtype=np.int64)
        flat = P.ravel()
    else:
        sizes = np.fromiter((len(p) for p in polygons), dtype=np.int64, count=len(polygons))
        flat = (np.concatenate([np.asarray(p, dtype=np.int64).ravel() for p in polygons]) if len(polygons)
                else np.zeros(0, np.int64))
    if (sizes < 3).any():
        k = int(np.argmax(sizes < 3))
        raise InputError(f"polygon {k} has {sizes[k]} vertices, need at least 3")
    start = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
    ntri = sizes - 2
    owner = np.repeat(np.arange(len(sizes), dtype=np.int64), ntri)
    k = np.arange(ntri.sum(), dtype=np.int64) - np.repeat(np.cumsum(ntri) - ntri, ntri)  # 0..ntri-1 per polygon
    s = start[owner]
    F = np.stack([flat[s], flat[s + k + 1], flat[s + k + 2]], axis=1)
    return F.reshape(-1, 3), owner
