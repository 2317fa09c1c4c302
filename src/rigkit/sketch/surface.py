"""Local surface operations shared by inflation, cut and merge: uniform averaging, rings, seam smoothing.

All are topological (the umbrella operator): the average of a vertex's
neighbours, with every neighbour weighted equally.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from rigkit.core.topology import vertex_adjacency


def uniform_average(F, n: int) -> sp.csr_matrix:
    """The umbrella averaging operator ``D^-1 A`` (n, n): row ``i`` averages vertex ``i``'s neighbours.

    ``A`` is the mesh's 0/1 vertex adjacency and ``D`` its degrees; rows of
    isolated vertices are zero.

    Examples
    --------
    >>> import numpy as np
    >>> A = uniform_average(np.array([[0, 1, 2], [0, 2, 3]]), 4)
    >>> A.toarray()[0].round(3).tolist()       # vertex 0 has neighbours 1, 2, 3
    [0.0, 0.333, 0.333, 0.333]
    >>> np.asarray(A.sum(axis=1)).ravel().tolist()
    [1.0, 1.0, 1.0, 1.0]
    """
    A = vertex_adjacency(F, n)
    deg = np.asarray(A.sum(axis=1)).ravel()
    return (sp.diags(1.0 / np.maximum(deg, 1)) @ A).tocsr()


def grow_ring(F, mask) -> np.ndarray:
    """``mask`` (n,) bool grown by one ring: every vertex of a face touching a masked vertex.

    Examples
    --------
    >>> import numpy as np
    >>> F = np.array([[0, 1, 2], [1, 3, 2], [3, 4, 2]])
    >>> grow_ring(F, np.array([True, False, False, False, False])).tolist()
    [True, True, True, False, False]
    """
    touch = mask[F].any(axis=1)
    out = mask.copy()
    out[F[touch].ravel()] = True
    return out


def smooth_vertices(V, F, move, iterations: int, rate: float = 0.5) -> np.ndarray:
    """``iterations`` topological Laplacian steps ``v += rate (mean(neighbours) - v)`` on the ``move`` vertices.

    The other vertices stay fixed; ``V`` is not modified (a copy is returned,
    or ``V`` itself when nothing moves).

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1]])
    >>> F = np.array([[0, 1, 2], [1, 3, 2]])
    >>> smooth_vertices(V, F, np.array([False, False, False, True]), 1)[3].tolist()
    [0.75, 0.75, 0.5]
    """
    if iterations <= 0 or not move.any():
        return V
    Avg = uniform_average(F, len(V))
    V = V.copy()
    for _ in range(iterations):
        V[move] += rate * ((Avg @ V)[move] - V[move])
    return V
