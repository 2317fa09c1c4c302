"""Triangle mesh type, checked once at construction."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from rigkit.core.errors import InputError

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
    :meth:`require_closed_manifold`.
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
            area = 0.5 * np.linalg.norm(
                np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1
            )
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
        return int(self.V.shape[0])

    @property
    def n_faces(self) -> int:
        return int(self.F.shape[0])

    # -------------------------------------------------------------- topology
    @cached_property
    def _edge_data(self):
        F = self.F
        he = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])  # half-edges
        key = np.sort(he, axis=1)
        E, inv, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
        return E, inv.ravel(), counts

    @property
    def edges(self) -> np.ndarray:
        """Unique undirected edges (e, 2), sorted."""
        return self._edge_data[0]

    @property
    def edge_face_counts(self) -> np.ndarray:
        return self._edge_data[2]

    @property
    def boundary_edges(self) -> np.ndarray:
        E, _, c = self._edge_data
        return E[c == 1]

    @property
    def nonmanifold_edges(self) -> np.ndarray:
        E, _, c = self._edge_data
        return E[c > 2]

    @property
    def is_edge_manifold(self) -> bool:
        return bool((self._edge_data[2] <= 2).all()) and self._consistently_oriented

    @cached_property
    def _consistently_oriented(self) -> bool:
        F = self.F
        he = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
        _, c = np.unique(he, axis=0, return_counts=True)
        return bool((c == 1).all())

    @property
    def is_closed(self) -> bool:
        return bool((self._edge_data[2] == 2).all())

    @property
    def euler_characteristic(self) -> int:
        used = np.unique(self.F).size
        return int(used - self.edges.shape[0] + self.n_faces)

    def require_closed_manifold(self, what: str) -> None:
        """Raise :class:`InputError` unless the mesh is closed and edge-manifold."""
        nm = self.nonmanifold_edges
        if len(nm):
            a, b = nm[0]
            raise InputError(
                f"{what} needs an edge-manifold mesh; {len(nm)} edges have more than two faces "
                f"(first: vertices {a}-{b})",
                self.source,
            )
        if not self._consistently_oriented:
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
        V, F = self.V, self.F
        return np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])

    @property
    def face_areas(self) -> np.ndarray:
        return 0.5 * np.linalg.norm(self.face_normals_unnormalised, axis=1)

    @property
    def face_normals(self) -> np.ndarray:
        N = self.face_normals_unnormalised
        return N / np.linalg.norm(N, axis=1, keepdims=True)

    @property
    def bbox_diagonal(self) -> float:
        return float(np.linalg.norm(self.V.max(0) - self.V.min(0)))

    def with_vertices(self, V) -> "Mesh":
        """Same connectivity (and polygons), new positions."""
        return Mesh(V, self.F, self.polygons, self.face_polygon, self.source, check_degenerate=False)

    def polygon_faces(self) -> list:
        """The faces to write: original polygons if known, else triangles."""
        if self.polygons is not None:
            return self.polygons
        return list(self.F)
