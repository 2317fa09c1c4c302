"""Bottom module of the quad mesher: its parameters and the tangent-plane helpers every stage uses.

Everything here works on plain arrays: ``V`` (n, 3) positions, ``N`` (n, 3)
unit normals, ``Q`` (n, 3) unit tangent directions (one representative of a
4-RoSy cross; the cross is ``{Q, N x Q, -Q, -N x Q}``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rigkit.core.params import ParamError, Params, check_choice, check_number
from rigkit.core.topology import graph_components


@dataclass(frozen=True)
class QuadParams(Params):
    """Constants of :func:`rigkit.field.quad.quad_mesh`.

    Attributes
    ----------
    faces : int
        Target number of quads (the result is within ``tolerance`` of it);
        0 means "use ``edge_length``".
    edge_length : float
        Target quad edge length in mesh units, used when ``faces`` is 0.
    tolerance : float
        Relative quad-count tolerance the scale calibration aims for.
    calibration_steps : int
        Most re-solves of the position field to hit the quad count.
    iterations : int
        Jacobi sweeps of the position field per hierarchy level.
    smoothing : int
        Tangential smoothing + projection steps on the final quad mesh.
    orientation_smoothing : float
        Diffuse the field's crosses over about this many lattice cells before
        the position field (4-RoSy averaging, ``(scale * s / edge)^2``
        Jacobi steps); 0 keeps the field exactly.
    strain_kappa : float
        With sample poses (deformation-aware alignment,
        :mod:`rigkit.field.quad.strain`): the stretch anisotropy
        ``sigma1 - sigma2`` at which the principal stretch directions and the
        rig field weigh equally (confidence ``a / (a + strain_kappa)``).
    strain_smoothing : float
        With sample poses: the crosses are diffused over about this many
        lattice cells, as ``orientation_smoothing`` does (the larger of the
        two applies; :meth:`with_poses`). The skin's principal stretch
        directions change from face to face faster than a lattice can turn;
        0 keeps them exactly.
    pure_quad : {"split", "tjoin"}
        How the extracted quad-dominant mesh becomes pure quad: ``"split"``
        extracts at twice the output's edge length and splits every face
        once (Catmull-Clark topology); ``"tjoin"`` extracts at the output's
        edge length and cuts only the quad strips of a minimum T-join between
        its odd faces (:mod:`rigkit.field.quad.tjoin`): better corners, more
        irregular vertices, slower (docs/quad.md).
    valence_cleanup : int
        Rounds of edge rotations on the pure-quad mesh before the smoothing
        (:mod:`rigkit.field.quad.cleanup`: each lowers ``sum |valence - 4|``
        and folds no quad); 0 turns the clean-up off.
    relax : int
        Shape-relaxation steps after the smoothing: the quads are pulled
        towards their best-fit squares, all at once (one sparse solve per
        step, :mod:`rigkit.field.quad.relax`), projected onto the input,
        folding nothing; 0 turns it off.
    relax_align : float
        How far (0..1) the relaxation's squares are turned onto the field's
        directions in the joints' blend zones (``joint_zone`` of
        :func:`~rigkit.field.quad.pipeline.quad_mesh`; everywhere when no
        zone is given); elsewhere they are only squared up.
    keep_detail : float
        A smoothing or relaxation step is not taken where it would leave an
        input vertex farther than this many mean quad edges from the quad
        mesh (or farther than it was): thin parts (toes, fingers) keep their
        quads; 0 turns the guard off.
    thin_parts : float
        Local density (:mod:`rigkit.field.quad.density`): the output's quad
        edges are kept below half this many times the radius of the largest
        ball inside the surface at each point (the split's lattice spacing
        below this many radii, the T-join's below half as many; down to a
        quarter of the uniform spacing), so that thin parts (fingers, toes,
        ears) get enough quads around them; 0 keeps the spacing uniform.
    """

    faces: int = 5000
    edge_length: float = 0.0
    tolerance: float = 0.04
    calibration_steps: int = 8
    iterations: int = 40
    smoothing: int = 10
    orientation_smoothing: float = 0.0
    strain_kappa: float = 0.05
    strain_smoothing: float = 1.0
    pure_quad: str = "split"
    valence_cleanup: int = 0
    relax: int = 10
    relax_align: float = 0.75
    keep_detail: float = 0.4
    thin_parts: float = 2.4

    def validate(self) -> None:
        check_number("faces", self.faces, lo=0)
        check_number("edge_length", self.edge_length, lo=0)
        if self.faces == 0 and self.edge_length == 0:
            raise ParamError("faces", "give a quad count (faces > 0) or an edge length (edge_length > 0)")
        if 0 < self.faces < 24:
            raise ParamError("faces", f"must be at least 24 (a pure-quad sphere needs 6), got {self.faces}")
        check_number("tolerance", self.tolerance, lo=0.001, hi=0.5)
        check_number("calibration_steps", self.calibration_steps, lo=1, hi=20)
        check_number("iterations", self.iterations, lo=1, hi=1000)
        check_number("smoothing", self.smoothing, lo=0, hi=100)
        check_number("relax", self.relax, lo=0, hi=500, integer=True)
        check_number("relax_align", self.relax_align, lo=0, hi=1)
        check_number("keep_detail", self.keep_detail, lo=0, hi=10)
        check_number("thin_parts", self.thin_parts, lo=0, hi=10)
        check_number("orientation_smoothing", self.orientation_smoothing, lo=0, hi=5)
        check_number("strain_kappa", self.strain_kappa, lo=1e-6, hi=10)
        check_number("strain_smoothing", self.strain_smoothing, lo=0, hi=5)
        check_choice("pure_quad", self.pure_quad, ("tjoin", "split"))
        check_number("valence_cleanup", self.valence_cleanup, lo=0, hi=100, integer=True)

    def with_poses(self) -> "QuadParams":
        """The settings for a field blended with sample poses' strain: ``orientation_smoothing`` at least
        ``strain_smoothing``.

        Examples
        --------
        >>> QuadParams().with_poses().orientation_smoothing, QuadParams(orientation_smoothing=2).with_poses().orientation_smoothing
        (1.0, 2.0)
        """
        return self.replace(orientation_smoothing=max(self.orientation_smoothing, self.strain_smoothing))


def normalized(X: np.ndarray) -> np.ndarray:
    """Rows of ``X`` scaled to unit length (zero rows stay zero).

    Examples
    --------
    >>> normalized(np.array([[3.0, 4.0, 0.0], [0.0, 0.0, 0.0]])).tolist()
    [[0.6, 0.8, 0.0], [0.0, 0.0, 0.0]]
    """
    n = np.linalg.norm(X, axis=1, keepdims=True)
    return np.divide(X, n, out=np.zeros_like(X), where=n > 0)


def tangent_basis(N: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """An orthonormal tangent basis ``(B1, B2)`` per unit normal, with ``B1 x B2 = N``.

    Examples
    --------
    >>> B1, B2 = tangent_basis(np.array([[0.0, 0.0, 1.0]]))
    >>> np.allclose(np.cross(B1, B2), [[0, 0, 1]])
    True
    """
    a = np.where(np.abs(N[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    B1 = normalized(a - (a * N).sum(1, keepdims=True) * N)
    return B1, np.cross(N, B1)


def project_tangent(X: np.ndarray, N: np.ndarray) -> np.ndarray:
    """``X`` with its component along ``N`` removed, row by row.

    Examples
    --------
    >>> project_tangent(np.array([[1.0, 2.0, 3.0]]), np.array([[0.0, 0.0, 1.0]])).tolist()
    [[1.0, 2.0, 0.0]]
    """
    return X - (X * N).sum(1, keepdims=True) * N


def rosy4_average(Q: np.ndarray, target: np.ndarray, NT: np.ndarray, weight: np.ndarray, n_target: int) -> np.ndarray:
    """Weighted 4-RoSy average of directions ``Q`` into the tangent planes of ``n_target`` points.

    Each ``Q[k]`` is projected into the plane of ``NT[target[k]]``, its angle
    ``theta`` measured in :func:`tangent_basis`, and ``exp(4 i theta)`` summed
    with ``weight``; the result is the direction of angle ``arg(sum) / 4``
    (any of the four is the same cross).

    Parameters
    ----------
    Q : (k, 3) float
    target : (k,) int
        Which point each direction is averaged into.
    NT : (n_target, 3) float
        Unit normals of the targets.
    weight : (k,) float
    n_target : int

    Returns
    -------
    (n_target, 3) float
        Unit tangent directions; ``B1`` where nothing (or a perfect cancellation) was averaged.

    Examples
    --------
    Directions 0 and 90 degrees are the same cross:

    >>> Q = np.array([[1.0, 0, 0], [0, 1.0, 0]])
    >>> out = rosy4_average(Q, np.array([0, 0]), np.array([[0.0, 0, 1]]), np.ones(2), 1)
    >>> round(abs(out[0] @ [1, 0, 0]), 6) in (0.0, 1.0)
    True
    """
    B1, B2 = tangent_basis(NT)
    x = (Q * B1[target]).sum(1)
    y = (Q * B2[target]).sum(1)
    z4 = (x + 1j * y) ** 4
    r = np.abs(z4)
    z4 = np.divide(z4, r, out=np.zeros_like(z4), where=r > 0) * weight
    s = np.bincount(target, weights=z4.real, minlength=n_target) + 1j * np.bincount(
        target, weights=z4.imag, minlength=n_target)
    th = np.angle(s) / 4.0
    return np.cos(th)[:, None] * B1 + np.sin(th)[:, None] * B2


def lookup_edge_points(edge_points, a: np.ndarray, b: np.ndarray, n: int, default: np.ndarray) -> np.ndarray:
    """The points stored for the undirected edges ``(a, b)``, ``default`` (rows) for edges without one.

    ``edge_points = (keys, positions)``: keys ``min * n + max``, sorted.

    Examples
    --------
    >>> pts = (np.array([0 * 3 + 1]), np.array([[0.5, 0.1, 0.0]]))
    >>> lookup_edge_points(pts, np.array([1, 1]), np.array([0, 2]), 3, np.zeros((2, 3))).tolist()
    [[0.5, 0.1, 0.0], [0.0, 0.0, 0.0]]
    """
    k, pos = edge_points
    key = np.minimum(a, b) * n + np.maximum(a, b)
    at = np.clip(np.searchsorted(k, key), 0, max(len(k) - 1, 0))
    found = k[at] == key if len(k) else np.zeros(len(key), bool)
    out = np.array(default, dtype=np.float64, copy=True)
    out[found] = pos[at[found]]
    return out


def polygon_defects(P: np.ndarray, n: int) -> dict:
    """Where a pure polygon mesh (all faces of one width) fails to be a closed, oriented 2-manifold.

    Parameters
    ----------
    P : (m, d) int array
        Faces, ``d`` vertices each, counter-clockwise.
    n : int
        Number of vertices.

    Returns
    -------
    dict
        ``bad_face`` (m,) bool: the face has a directed side used twice or a
        side with no reversed partner; ``bad_vertex`` (n,) bool: the vertex
        touches a bad face, or its faces form more than one fan (a pinch);
        ``open_edges``, ``duplicate_edges``, ``pinched_vertices``: counts.

    Examples
    --------
    Two quads of a cube are open along their outline:

    >>> d = polygon_defects(np.array([[0, 1, 2, 3], [1, 0, 4, 5]]), 6)
    >>> d["open_edges"], d["duplicate_edges"], d["pinched_vertices"]
    (6, 0, 0)
    """
    P = np.asarray(P, dtype=np.int64)
    m, d = P.shape
    bad_face = np.zeros(m, bool)
    bad_vertex = np.zeros(n, bool)
    if m == 0:
        return {"bad_face": bad_face, "bad_vertex": bad_vertex, "open_edges": 0, "duplicate_edges": 0,
                "pinched_vertices": 0}
    a = P.T.ravel()  # half-edge h = b * m + f goes from P[f, b] to P[f, (b + 1) % d]
    b = np.roll(P, -1, axis=1).T.ravel()
    key = a * n + b
    order = np.argsort(key, kind="stable")
    ks = key[order]
    dup = np.zeros(len(key), bool)
    same = ks[1:] == ks[:-1]
    dup[order[1:][same]] = True
    dup[order[:-1][same]] = True
    rkey = b * n + a
    pos = np.clip(np.searchsorted(ks, rkey), 0, len(ks) - 1)
    has_twin = ks[pos] == rkey
    twin = order[pos]
    bad_h = dup | ~has_twin
    face = np.arange(len(key)) % m
    bad_face[face[bad_h]] = True
    # fans: corner h (at vertex a[h]) joins the corner of the twin's face at the same vertex
    ok = ~bad_h & ~bad_h[twin]
    h = np.flatnonzero(ok)
    t = twin[h]
    nxt = ((t // m + 1) % d) * m + t % m
    _, comp = graph_components(np.stack([h, nxt], axis=1), len(key))
    pair = np.unique(a * len(key) + comp)
    fans = np.bincount(pair // len(key), minlength=n)
    pinched = fans > 1
    bad_vertex[P[bad_face].ravel()] = True
    bad_vertex |= pinched
    return {"bad_face": bad_face, "bad_vertex": bad_vertex, "open_edges": int(np.count_nonzero(~has_twin)),
            "duplicate_edges": int(np.count_nonzero(dup)), "pinched_vertices": int(np.count_nonzero(pinched))}
