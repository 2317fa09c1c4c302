"""The blendshape rig type: a neutral and named per-vertex offsets on one mesh."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rigkit.core.errors import InputError


@dataclass(frozen=True, eq=False)
class BlendshapeRig:
    """A linear blendshape model ``V(w) = neutral + sum_i w_i deltas[i]``.

    Parameters
    ----------
    neutral : (n, 3) float array
        Rest (neutral expression) vertex positions.
    deltas : (k, n, 3) float array
        One offset field per blendshape (shape minus neutral).
    names : sequence of str
        ``k`` distinct blendshape names.
    F : (m, 3) int array
        Triangles shared by the neutral and every shape.
    polygons, face_polygon : optional
        The original polygons (e.g. quads) and the polygon of each triangle,
        as in :class:`rigkit.core.Mesh`, so shapes can be written back as quads.
    source : str, optional
        Name used in error messages.

    Notes
    -----
    Arrays are validated once (shapes, finiteness, index range, unique names)
    and made read-only.
    """

    neutral: np.ndarray
    deltas: np.ndarray
    names: tuple
    F: np.ndarray
    polygons: list | None = field(default=None, repr=False)
    face_polygon: np.ndarray | None = field(default=None, repr=False)
    source: str | None = None

    def __post_init__(self):
        src = self.source
        N = np.asarray(self.neutral, dtype=np.float64)
        if N.ndim != 2 or N.shape[1] != 3 or len(N) == 0:
            raise InputError(f"neutral must be (n, 3), got {N.shape}", src)
        D = np.asarray(self.deltas, dtype=np.float64)
        if D.ndim == 2 and D.size == 0:
            D = D.reshape(0, len(N), 3)
        if D.ndim != 3 or D.shape[1:] != N.shape:
            raise InputError(f"deltas must be (k, {len(N)}, 3), got {D.shape}", src)
        if not np.isfinite(N).all():
            raise InputError("neutral has non-finite coordinates", src)
        if not np.isfinite(D).all():
            k = int(np.argmax(~np.isfinite(D).reshape(len(D), -1).all(axis=1)))
            raise InputError(f"blendshape {k} has non-finite offsets", src)
        names = tuple(str(s) for s in self.names)
        if len(names) != len(D):
            raise InputError(f"{len(names)} names for {len(D)} blendshapes", src)
        if len(set(names)) != len(names):
            dup = sorted({s for s in names if names.count(s) > 1})
            raise InputError(f"duplicate blendshape names: {', '.join(dup)}", src)
        F = np.asarray(self.F)
        if F.ndim != 2 or F.shape[1] != 3 or len(F) == 0:
            raise InputError(f"F must be (m, 3), got {F.shape}", src)
        F = F.astype(np.int64)
        if F.min() < 0 or F.max() >= len(N):
            raise InputError(f"F has indices outside [0, {len(N)})", src)
        for a in (N, D, F):
            a.setflags(write=False)
        object.__setattr__(self, "neutral", N)
        object.__setattr__(self, "deltas", D)
        object.__setattr__(self, "names", names)
        object.__setattr__(self, "F", F)

    @property
    def n_vertices(self) -> int:
        return int(self.neutral.shape[0])

    @property
    def n_shapes(self) -> int:
        return int(self.deltas.shape[0])

    def index(self, name: str) -> int:
        """Position of blendshape ``name``; :class:`InputError` if unknown."""
        try:
            return self.names.index(name)
        except ValueError:
            raise InputError(f"no blendshape named {name!r}", self.source) from None

    def evaluate(self, w) -> np.ndarray:
        """Vertex positions for weights ``w`` (k,) or a batch (s, k) -> (s, n, 3)."""
        w = np.asarray(w, dtype=np.float64)
        if w.shape[-1] != self.n_shapes:
            raise InputError(f"need {self.n_shapes} weights, got {w.shape[-1]}", self.source)
        return self.neutral + np.tensordot(w, self.deltas, axes=(-1, 0))

    def shape(self, name: str) -> np.ndarray:
        """Full vertex positions of one blendshape."""
        return self.neutral + self.deltas[self.index(name)]

    def replace(self, **kw) -> "BlendshapeRig":
        """A copy with some fields replaced (re-validated)."""
        d = dict(neutral=self.neutral, deltas=self.deltas, names=self.names, F=self.F,
                 polygons=self.polygons, face_polygon=self.face_polygon, source=self.source)
        d.update(kw)
        return BlendshapeRig(**d)


@dataclass(frozen=True, eq=False)
class GenericModel:
    """A generic blendshape rig with what a new actor is made from: identity modes and a rigid mask.

    Parameters
    ----------
    rig : BlendshapeRig
        The generic neutral and expression blendshapes.
    identity_deltas : (d, n, 3) float array
        Identity modes: offsets of the neutral that change who the face is
        (ICT-FaceKit's modes are 1-sigma offsets of its population).
    rigid : int array
        Vertices no expression moves (used to align scans).
    """

    rig: BlendshapeRig
    identity_deltas: np.ndarray
    rigid: np.ndarray
