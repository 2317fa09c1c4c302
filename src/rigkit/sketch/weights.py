"""The local weight updates of cut and merge (a part's global weights are :func:`rigkit.sketch.part.part_weights`).

Global weights are the core's bone heat (:func:`rigkit.skinning.heat.heat_weights`,
Baran and Popovic 2007): for every bone ``i`` solve ``(-L + H M) w_i = H M p_i``
with ``L`` the cotangent Laplacian, ``M`` the lumped mass, ``H = c / d^2``
(``d`` the distance to the nearest visible bone) and ``p_i`` the indicator of
vertices whose nearest bone is ``i``.

The local updates solve the same kind of system on a *region* of the mesh
only, with the weights on the region's border as hard constraints:

* :func:`harmonic_fill` (cut patches): ``L w = 0`` inside, loop values fixed;
* :func:`local_heat` (merge seams): bone heat with the bones near the seam.

Both keep rows summing to one (the systems map constant rows to constant
rows) and leave every vertex outside the region exactly as it was.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from rigkit.core.geometry import point_segment_distances
from rigkit.core.operators import cotmatrix, massmatrix
from rigkit.core.solvers import factorize
from rigkit.sketch.part import prune


def _indicator(D, bones=None):
    """Nearest-bone indicator rows (ties split evenly) and the nearest distance."""
    if bones is not None:
        Dm = np.full_like(D, np.inf)
        Dm[:, bones] = D[:, bones]
    else:
        Dm = D
    dmin = Dm.min(axis=1)
    P = (Dm <= dmin[:, None] * (1 + 1e-9) + 1e-15).astype(np.float64)
    P /= P.sum(axis=1, keepdims=True)
    return P, dmin


def _region_system(V, F, free):
    """Cotangent Laplacian and mass restricted to the faces touching ``free`` vertices."""
    touch = free[F].any(axis=1)
    Fl = F[touch]
    L = cotmatrix(V, Fl)
    m = massmatrix(V, Fl).diagonal()
    return L, m


def harmonic_fill(V, F, W, free):
    """Harmonic weights on the ``free`` vertices with all other rows as hard constraints.

    Solves ``L_ff W_f = -L_fk W_k`` on the faces touching the free vertices
    only (a local solve). Rows of non-free vertices are returned unchanged.
    """
    free = np.asarray(free, bool)
    if not free.any():
        return W
    L, _ = _region_system(V, F, free)
    L = L.tocsr()
    fi = np.flatnonzero(free)
    ring = np.unique(L[fi].indices)
    ki = ring[~free[ring]]
    Aff = -L[fi][:, fi]
    rhs = L[fi][:, ki] @ W[ki]
    X = factorize(Aff.tocsc(), what="patch weights").solve(np.asarray(rhs))
    out = W.copy()
    out[fi] = np.clip(np.asarray(X).reshape(len(fi), -1), 0.0, None)
    s = out[fi].sum(axis=1, keepdims=True)
    out[fi] /= np.where(s > 0, s, 1.0)
    return out


def local_heat(V, F, W, free, C, BE, bones, c: float = 1.0):
    """Bone heat on the ``free`` vertices only, with the nearest bone among ``bones``.

    The rows of the vertices bordering the region are hard constraints; all
    other rows are returned unchanged.
    """
    free = np.asarray(free, bool)
    if not free.any():
        return W
    fi = np.flatnonzero(free)
    L, m = _region_system(V, F, free)
    L = L.tocsr()
    ring = np.unique(L[fi].indices)
    ki = ring[~free[ring]]
    D = point_segment_distances(V[fi], C[BE[:, 0]], C[BE[:, 1]])[0]
    P, dmin = _indicator(D, np.asarray(bones))
    scale = np.sqrt(np.mean(m[fi]))
    H = c / np.maximum(dmin, 1e-3 * scale) ** 2
    Aff = (-L[fi][:, fi] + sp.diags(H * m[fi])).tocsc()
    rhs = (H * m[fi])[:, None] * P + L[fi][:, ki] @ W[ki]
    X = np.asarray(factorize(Aff, what="seam weights").solve(np.asarray(rhs))).reshape(len(fi), -1)
    out = W.copy()
    out[fi] = prune(X)
    return out
