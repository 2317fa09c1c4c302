"""Per-face tangent frames, edge topology and the discrete Levi-Civita connection.

A tangent vector ``t`` of face ``f`` is stored as the complex number
``(t . B1_f) + i (t . B2_f)`` where ``B1_f`` is the face's first edge
``V[F[f,1]] - V[F[f,0]]`` normalised, ``N_f`` the unit normal and
``B2_f = N_f x B1_f``. Every frame is right-handed around the normal, so
multiplying by ``i`` turns a vector counter-clockwise seen from outside.

Across an interior edge the two faces are unfolded about the hinge: the unit
edge vector ``E`` lies in both planes, with complex coordinates ``e_f`` and
``e_g``. Transport from ``f`` to ``g`` keeps the angle to the edge,
``z_g = z_f * e_g / e_f`` (the connection Directional and libigl use).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rigkit.core.errors import InputError
from rigkit.core.mesh import Mesh


@dataclass(frozen=True, eq=False)
class FaceFrames:
    """Orthonormal per-face frames.

    Attributes
    ----------
    B1, B2, N : (m, 3) float arrays
        First tangent axis, second tangent axis (``N x B1``) and unit normal.
    area : (m,) float array
        Face areas.
    """

    B1: np.ndarray
    B2: np.ndarray
    N: np.ndarray
    area: np.ndarray

    def to_complex(self, T: np.ndarray) -> np.ndarray:
        """Complex coordinates of 3D vectors in each face's frame.

        Parameters
        ----------
        T : (m, 3) or (m, k, 3) float array
            One vector (or ``k`` vectors) per face.

        Returns
        -------
        (m,) or (m, k) complex array
            ``T . B1 + i T . B2``; the normal component is dropped (this *is*
            the projection onto the face plane).
        """
        T = np.asarray(T, dtype=np.float64)
        if T.ndim == 2:
            return np.einsum("ij,ij->i", T, self.B1) + 1j * np.einsum("ij,ij->i", T, self.B2)
        return np.einsum("ikj,ij->ik", T, self.B1) + 1j * np.einsum("ikj,ij->ik", T, self.B2)

    def to_3d(self, Z: np.ndarray) -> np.ndarray:
        """3D vectors from complex coordinates in each face's frame.

        Parameters
        ----------
        Z : (m,) or (m, k) complex array

        Returns
        -------
        (m, 3) or (m, k, 3) float array
            ``Re(Z) B1 + Im(Z) B2``.
        """
        Z = np.asarray(Z)
        if Z.ndim == 1:
            return Z.real[:, None] * self.B1 + Z.imag[:, None] * self.B2
        return Z.real[:, :, None] * self.B1[:, None, :] + Z.imag[:, :, None] * self.B2[:, None, :]


def face_frames(V: np.ndarray, F: np.ndarray) -> FaceFrames:
    """Frames ``B1`` (first edge), ``B2 = N x B1`` and normals ``N`` of every face.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array

    Returns
    -------
    FaceFrames
        A zero-area face gets a zero normal (and a zero frame where its first
        edge has zero length), never NaN.

    Examples
    --------
    >>> fr = face_frames(np.array([[0.0, 0, 0], [2, 0, 0], [0, 1, 0], [4, 0, 0]]), np.array([[0, 1, 2], [0, 1, 3]]))
    >>> fr.N.tolist(), fr.B2[1].tolist(), fr.area.tolist()
    ([[0.0, 0.0, 1.0], [0.0, 0.0, 0.0]], [0.0, 0.0, 0.0], [1.0, 0.0])
    """
    V = np.asarray(V, dtype=np.float64)
    e1 = V[F[:, 1]] - V[F[:, 0]]
    e2 = V[F[:, 2]] - V[F[:, 0]]
    n = np.cross(e1, e2)
    nn = np.linalg.norm(n, axis=1)
    N = _unit_rows(n, nn)
    B1 = _unit_rows(e1, np.linalg.norm(e1, axis=1))
    B2 = np.cross(N, B1)
    return FaceFrames(B1=B1, B2=B2, N=N, area=0.5 * nn)


def _unit_rows(X: np.ndarray, length: np.ndarray) -> np.ndarray:
    """Rows of ``X`` divided by ``length``; zero rows (a zero-area face's normal, a zero-length edge) stay zero, not NaN."""
    return np.divide(X, length[:, None], out=np.zeros_like(X), where=length[:, None] > 0)


@dataclass(frozen=True, eq=False)
class EdgeTopology:
    """Interior edges with their two faces, and per-vertex angle defects.

    Attributes
    ----------
    EV : (e, 2) int array
        Interior edges ``(a, b)`` oriented so that face ``EF[:, 0]`` contains
        the half-edge ``a -> b`` and ``EF[:, 1]`` contains ``b -> a``.
    EF : (e, 2) int array
        The two faces of each interior edge (``f`` left of ``a -> b``, ``g`` right).
    boundary_vertex : (n,) bool array
        Vertices on a boundary edge (their index is not defined).
    n_boundary_edges : int
    angle_defect : (n,) float array
        ``2 pi - sum of corner angles`` at interior vertices, ``pi - sum`` at
        boundary vertices (geodesic curvature), 0 at unused vertices.
    used_vertex : (n,) bool array
        Vertices referenced by a face.
    euler_characteristic : int
        ``V - E + F`` over the used vertices.
    EH : (e, 2) int array or None
        The half-edges of every interior edge, ``3 f + k`` standing for
        ``F[f, k] -> F[f, (k + 1) % 3]``: column 0 is ``a -> b`` (in
        ``EF[:, 0]``), column 1 is ``b -> a`` (in ``EF[:, 1]``).
    """

    EV: np.ndarray
    EF: np.ndarray
    boundary_vertex: np.ndarray
    n_boundary_edges: int
    angle_defect: np.ndarray
    used_vertex: np.ndarray
    euler_characteristic: int
    EH: np.ndarray | None = None

    @property
    def is_closed(self) -> bool:
        """No boundary edges."""
        return self.n_boundary_edges == 0


def corner_angles(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Interior angle at each corner of each triangle.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array

    Returns
    -------
    A : (m, 3) float array
        ``A[f, k]``: the angle at vertex ``F[f, k]``, in ``[0, pi]``.

    Notes
    -----
    ``atan2(|a x b|, a . b)``; ``|a x b|`` is twice the face area at every
    corner, so one cross product serves all three corners.
    """
    V = np.asarray(V, dtype=np.float64)
    P = [V[F[:, k]] for k in range(3)]
    E = [P[(k + 2) % 3] - P[(k + 1) % 3] for k in range(3)]  # E[k]: the edge opposite corner k
    c = E[1][:, [1, 2, 0]] * E[2][:, [2, 0, 1]] - E[1][:, [2, 0, 1]] * E[2][:, [1, 2, 0]]
    twice_area = np.sqrt(np.einsum("ij,ij->i", c, c))
    A = np.empty(F.shape, dtype=np.float64)
    for k in range(3):
        # corner k: a = P[k+1] - P[k] = E[k+2], b = P[k+2] - P[k] = -E[k+1]
        A[:, k] = np.arctan2(twice_area, -np.einsum("ij,ij->i", E[(k + 2) % 3], E[(k + 1) % 3]))
    return A


def edge_topology(mesh: Mesh, what: str = "the field") -> EdgeTopology:
    """Interior edges, their faces and the angle defects of ``mesh``.

    Parameters
    ----------
    mesh : Mesh
        Must be edge-manifold and consistently oriented; boundary edges are
        allowed (they carry no smoothness term and their vertices no index).
    what : str
        Named in the error message.

    Returns
    -------
    EdgeTopology

    Raises
    ------
    InputError
        Non-manifold edges or inconsistent orientation.

    Notes
    -----
    One sort of the ``3 m`` half-edges by their undirected key
    ``min(a, b) n + max(a, b)`` groups every edge's half-edges next to each
    other: a group of one is a boundary edge, of two an interior edge (whose
    half-edges must point opposite ways), of more a non-manifold edge.
    Interior edges are listed in the order of their ``a < b`` half-edge
    (face by face).
    """
    F = mesh.F
    n, m = mesh.n_vertices, mesh.n_faces
    a = F.reshape(-1)  # half-edge k of face f starts at F[f, k]
    b = F[:, [1, 2, 0]].reshape(-1)
    h = a.size
    lo = np.minimum(a, b)
    key = lo * n + (a + b - lo)
    order = np.argsort(key)  # the order inside a group does not matter (twins are symmetric)
    sk = key[order]
    same = sk[1:] == sk[:-1]  # half-edges order[i], order[i+1] share an edge
    if h > 2 and (same[1:] & same[:-1]).any():
        cnt = np.diff(np.flatnonzero(np.concatenate([[True], ~same, [True]])))
        raise InputError(
            f"{what} needs an edge-manifold mesh; {int((cnt > 2).sum())} edges have more than two faces",
            mesh.source,
        )
    i = np.flatnonzero(same)
    h1, h2 = order[i], order[i + 1]
    flipped = a[h1] == a[h2]
    if flipped.any():
        j = int(np.flatnonzero(flipped)[0])
        raise InputError(
            f"{what} needs consistently oriented faces; edge {int(a[h1[j]])}-{int(b[h1[j]])} is used twice "
            "in the same direction",
            mesh.source,
        )
    twin = np.full(h, -1, np.int64)
    twin[h1] = h2
    twin[h2] = h1
    has_twin = twin >= 0
    sel = np.flatnonzero(has_twin & (a < b))
    face = np.arange(h) // 3
    EV = np.stack([a[sel], b[sel]], axis=1)
    EF = np.stack([face[sel], face[twin[sel]]], axis=1)
    bnd = ~has_twin
    boundary_vertex = np.zeros(n, bool)
    boundary_vertex[a[bnd]] = True
    boundary_vertex[b[bnd]] = True
    used = np.zeros(n, bool)
    used[a] = True
    angsum = np.bincount(a, weights=corner_angles(mesh.V, F).ravel(), minlength=n)
    defect = np.where(boundary_vertex, np.pi, 2.0 * np.pi) - angsum
    defect[~used] = 0.0
    n_boundary = int(bnd.sum())
    n_edges = len(EV) + n_boundary
    euler = int(used.sum()) - n_edges + m
    return EdgeTopology(EV=EV, EF=EF, boundary_vertex=boundary_vertex, n_boundary_edges=n_boundary,
                        angle_defect=defect, used_vertex=used, euler_characteristic=euler,
                        EH=np.stack([sel, twin[sel]], axis=1))


def edge_vectors_in_frames(V: np.ndarray, frames: FaceFrames, topo: EdgeTopology,
                           F: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Unit interior-edge vector ``V[b] - V[a]`` in the frames of its two faces.

    Parameters
    ----------
    V : (n, 3) float array
    frames : FaceFrames
    topo : EdgeTopology
    F : (m, 3) int array, optional
        The faces. With them (and ``topo.EH``) the three edges of every face
        are expressed in its frame once and each interior edge picks its two
        half-edges, instead of gathering 3D vectors and frames per edge.

    Returns
    -------
    ef, eg : (e,) complex arrays of modulus 1.
    """
    if F is not None and topo.EH is not None:
        V = np.asarray(V, dtype=np.float64)
        m = len(F)
        Ec = np.empty((m, 3), np.complex128)
        for k in range(3):  # half-edge k of every face, in its frame
            e = V[F[:, (k + 1) % 3]] - V[F[:, k]]
            Ec[:, k].real = np.einsum("ij,ij->i", e, frames.B1)
            Ec[:, k].imag = np.einsum("ij,ij->i", e, frames.B2)
        Ec = Ec.reshape(-1)
        ef = Ec[topo.EH[:, 0]]
        eg = -Ec[topo.EH[:, 1]]  # the twin half-edge runs b -> a
        return ef / np.abs(ef), eg / np.abs(eg)
    E = V[topo.EV[:, 1]] - V[topo.EV[:, 0]]
    E = E / np.linalg.norm(E, axis=1)[:, None]
    f, g = topo.EF[:, 0], topo.EF[:, 1]
    ef = np.einsum("ij,ij->i", E, frames.B1[f]) + 1j * np.einsum("ij,ij->i", E, frames.B2[f])
    eg = np.einsum("ij,ij->i", E, frames.B1[g]) + 1j * np.einsum("ij,ij->i", E, frames.B2[g])
    # E lies in both planes, so |ef| = |eg| = 1 up to rounding; renormalise.
    return ef / np.abs(ef), eg / np.abs(eg)
