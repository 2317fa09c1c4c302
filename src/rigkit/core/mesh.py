"""Triangle mesh type, checked once at construction."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from rigkit.core import topology
from rigkit.core.errors import InputError
from rigkit.core.geometry import face_areas

#: A triangle whose area is below this fraction of the squared bounding-box
#: diagonal counts as degenerate.
DEGENERATE_AREA = 1e-16


def _as_vertices(V, source) -> np.ndarray:
    V = np.asarray(V, dtype=np.float64)
    if V.ndim != 2 or V.shape[1] != 3:
        raise InputError(f"vertex array must be (n, 3), got {V.shape}", source)
    if V.shape[0] == 0:
        raise InputError("mesh has no vertices", source)
    bad = ~np.isfinite(V).all(axis=1)
    if bad.any():
        raise InputError(
            f"{int(bad.sum())} vertices have non-finite coordinates (first: vertex {int(np.argmax(bad))})",
            source,
        )
    return V


def _as_faces(F, n, source, width=3) -> np.ndarray:
    F = np.asarray(F)
    if F.size == 0:
        raise InputError("mesh has no faces", source)
    if F.ndim != 2 or F.shape[1] != width:
        raise InputError(f"face array must be (m, {width}), got {F.shape}", source)
    if not np.issubdtype(F.dtype, np.integer):
        if not np.all(np.isfinite(F)) or np.any(F != np.round(F)):
            raise InputError("face indices must be integers", source)
    F = F.astype(np.int64)
    bad = (F < 0) | (F >= n)
    if bad.any():
        row = int(np.argmax(bad.any(axis=1)))
        raise InputError(
            f"face {row} has index {int(F[row][bad[row]][0])} out of range [0, {n})", source
        )
    return F


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh ``(V, F)``, validated at construction.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, counter-clockwise seen from outside.
    polygons : list of int arrays, optional
        The original polygons (quads, n-gons) the triangles came from, kept so
        outputs can be written back as polygons. ``face_polygon[i]`` is the
        polygon triangle ``i`` belongs to.
    source : str, optional
        File or argument name used in error messages.

    Notes
    -----
    Construction raises :class:`InputError` for non-finite coordinates,
    out-of-range indices, triangles with a repeated vertex, zero-area and
    duplicate triangles. Edge-manifoldness and closedness are *reported*
    (``is_edge_manifold``, ``is_closed``); algorithms that need them call
    :meth:`require_closed_manifold`. The combinatorics come from
    :mod:`rigkit.core.topology`, computed once per mesh.

    Examples
    --------
    A closed tetrahedron, and the same without one face:

    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> m = Mesh(V, F)
    >>> m.n_vertices, m.n_faces, len(m.edges), m.euler_characteristic
    (4, 4, 6, 2)
    >>> m.is_closed, m.is_edge_manifold
    (True, True)
    >>> Mesh(V, F[:3]).boundary_edges.tolist()
    [[1, 2], [1, 3], [2, 3]]
    >>> Mesh(V, [[0, 1, 1]], source="bad.obj")
    Traceback (most recent call last):
    ...
    rigkit.core.errors.InputError: bad.obj: face 0 repeats a vertex (degenerate)
    """

    V: np.ndarray
    F: np.ndarray
    polygons: list | None = None
    face_polygon: np.ndarray | None = None
    source: str | None = None
    check_degenerate: bool = field(default=True, repr=False)

    def __post_init__(self):
        src = self.source
        V = _as_vertices(self.V, src)
        F = _as_faces(self.F, V.shape[0], src)
        rep = (F[:, 0] == F[:, 1]) | (F[:, 1] == F[:, 2]) | (F[:, 0] == F[:, 2])
        if rep.any():
            raise InputError(f"face {int(np.argmax(rep))} repeats a vertex (degenerate)", src)
        if self.check_degenerate:
            diag2 = float(np.sum((V.max(0) - V.min(0)) ** 2)) or 1.0
            area = face_areas(V, F)
            zero = area <= DEGENERATE_AREA * diag2
            if zero.any():
                raise InputError(
                    f"{int(zero.sum())} faces have zero area (first: face {int(np.argmax(zero))})", src
                )
        key = np.sort(F, axis=1)
        _, first, counts = np.unique(key, axis=0, return_index=True, return_counts=True)
        if (counts > 1).any():
            raise InputError(
                f"{int((counts > 1).sum())} duplicate faces (first: face {int(first[np.argmax(counts > 1)])})",
                src,
            )
        V.setflags(write=False)
        F.setflags(write=False)
        object.__setattr__(self, "V", V)
        object.__setattr__(self, "F", F)
        if self.polygons is not None and self.face_polygon is None:
            raise InputError("polygons given without face_polygon", src)

    # ----------------------------------------------------------------- sizes
    @property
    def n_vertices(self) -> int:
        """Number of vertices ``n``."""
        return int(self.V.shape[0])

    @property
    def n_faces(self) -> int:
        """Number of triangles ``m``."""
        return int(self.F.shape[0])

    # -------------------------------------------------------------- topology
    @cached_property
    def edges(self) -> np.ndarray:
        """Unique undirected edges (e, 2), ``a < b``, sorted (:func:`rigkit.core.topology.edges`)."""
        E = topology.edges(self.F)
        E.setflags(write=False)
        return E

    @cached_property
    def edge_face_counts(self) -> np.ndarray:
        """Faces per edge (e,), aligned with :attr:`edges` (:func:`rigkit.core.topology.edge_face_counts`)."""
        c = topology.edge_face_counts(self.F)
        c.setflags(write=False)
        return c

    @property
    def boundary_edges(self) -> np.ndarray:
        """Edges (k, 2) with one face."""
        return self.edges[self.edge_face_counts == 1]

    @property
    def nonmanifold_edges(self) -> np.ndarray:
        """Edges (k, 2) with more than two faces."""
        return self.edges[self.edge_face_counts > 2]

    @cached_property
    def is_consistently_oriented(self) -> bool:
        """No directed edge is used by two faces (:func:`rigkit.core.topology.is_consistently_oriented`)."""
        return topology.is_consistently_oriented(self.F)

    @property
    def is_edge_manifold(self) -> bool:
        """At most two faces per edge, and consistently oriented."""
        return bool((self.edge_face_counts <= 2).all()) and self.is_consistently_oriented

    @property
    def is_closed(self) -> bool:
        """Every edge has exactly two faces."""
        return bool((self.edge_face_counts == 2).all())

    @property
    def euler_characteristic(self) -> int:
        """``V - E + F`` over the vertices used by faces."""
        used = np.unique(self.F).size
        return int(used - self.edges.shape[0] + self.n_faces)

    def require_closed_manifold(self, what: str) -> None:
        """Raise :class:`InputError` unless the mesh is closed, edge-manifold and consistently oriented.

        ``what`` names the algorithm in the message (``"BBW needs a closed mesh; ..."``).
        """
        nm = self.nonmanifold_edges
        if len(nm):
            a, b = nm[0]
            raise InputError(
                f"{what} needs an edge-manifold mesh; {len(nm)} edges have more than two faces "
                f"(first: vertices {a}-{b})",
                self.source,
            )
        if not self.is_consistently_oriented:
            raise InputError(f"{what} needs consistently oriented faces; some edges are used twice in the same direction", self.source)
        be = self.boundary_edges
        if len(be):
            a, b = be[0]
            raise InputError(
                f"{what} needs a closed mesh; it has {len(be)} boundary edges "
                f"(first: vertices {a}-{b})",
                self.source,
            )

    # -------------------------------------------------------------- geometry
    @cached_property
    def face_normals_unnormalised(self) -> np.ndarray:
        """Face normals (m, 3) of length twice the face area."""
        V, F = self.V, self.F
        return np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])

    @property
    def face_areas(self) -> np.ndarray:
        """Triangle areas (m,)."""
        return 0.5 * np.linalg.norm(self.face_normals_unnormalised, axis=1)

    @property
    def face_normals(self) -> np.ndarray:
        """Unit face normals (m, 3)."""
        N = self.face_normals_unnormalised
        return N / np.linalg.norm(N, axis=1, keepdims=True)

    @property
    def bbox_diagonal(self) -> float:
        """Length of the bounding box's diagonal."""
        return float(np.linalg.norm(self.V.max(0) - self.V.min(0)))

    def with_vertices(self, V) -> "Mesh":
        """Same connectivity (and polygons), new positions."""
        return Mesh(V, self.F, self.polygons, self.face_polygon, self.source, check_degenerate=False)

    def polygon_faces(self) -> list:
        """The faces to write: original polygons if known, else triangles."""
        if self.polygons is not None:
            return self.polygons
        return list(self.F)
