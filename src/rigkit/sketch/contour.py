"""Strokes: validation, repair and isodistance resampling of closed 2-D outlines.

A stroke is a sequence of canvas points ``[[x, y], ...]`` (pixels, y down). It
is turned into a simple, counter-clockwise polygon (in the y-up camera plane)
resampled at a fixed arc length, which is what the chordal axis and the
inflation need.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from rigkit.core.errors import InputError
from rigkit.sketch.chordal_axis import points_in_polygon

#: largest stroke coordinate accepted, in canvas pixels (beyond it areas and lengths lose their precision)
MAX_COORD = 1e6

#: the gap between a stroke's ends, as a fraction of its length, above which it is "open"
OPEN_GAP_FRACTION = 0.2

#: smallest outline accepted: the diameter of a disc of its area, in isodistances (3 x 10 px = 30 reference px)
MIN_SIZE_SPACINGS = 3.0

#: a crossing between the first and the last this fraction of a stroke is an overshoot past its start (trimmed)
OVERSHOOT_FRACTION = 0.25


def parse_stroke(stroke, source="stroke", min_points: int = 3) -> np.ndarray:
    """Check a stroke and return it as a (n, 2) float array.

    Parameters
    ----------
    stroke : array-like (n, 2)
        Points ``[x, y]``.
    source : str
        Name used in error messages.
    min_points : int
        Minimum number of distinct points.

    Returns
    -------
    P : (n, 2) float array with consecutive duplicates removed.
    """
    try:
        P = np.asarray(stroke, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError("stroke must be a list of [x, y] number pairs", source) from None
    if P.ndim != 2 or P.shape[1] != 2:
        raise InputError(f"stroke must be a list of [x, y] pairs, got shape {P.shape}", source)
    if not np.isfinite(P).all():
        raise InputError("stroke has non-finite coordinates", source)
    if len(P) and np.abs(P).max() > MAX_COORD:
        raise InputError(f"stroke has coordinates beyond +-{MAX_COORD:g} px", source)
    if len(P):
        keep = np.ones(len(P), bool)
        keep[1:] = np.any(np.abs(np.diff(P, axis=0)) > 1e-9, axis=1)
        P = P[keep]
    if len(P) > 1 and np.all(np.abs(P[0] - P[-1]) <= 1e-9):
        P = P[:-1]
    n_distinct = len(np.unique(np.round(P, 9), axis=0)) if len(P) else 0
    if n_distinct < min_points:
        raise InputError(f"stroke has {n_distinct} distinct points; at least {min_points} are needed", source)
    return P


def signed_area(P: np.ndarray) -> float:
    """Shoelace area of a closed polygon (positive when counter-clockwise, y up)."""
    x, y = P[:, 0], P[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


#: candidate segment pairs tested at once by :func:`segments_cross` (bounds its memory)
CROSS_CHUNK = 1 << 20


def _orient(p, q, r):
    return (q[:, 0] - p[:, 0]) * (r[:, 1] - p[:, 1]) - (q[:, 1] - p[:, 1]) * (r[:, 0] - p[:, 0])


def _pairs_cross(a, b, c, d) -> np.ndarray:
    """Whether segments ``a-b`` and ``c-d`` (rows) intersect, touching and collinear overlap included."""
    o1, o2, o3, o4 = _orient(a, b, c), _orient(a, b, d), _orient(c, d, a), _orient(c, d, b)
    hit = (o1 * o2 <= 0) & (o3 * o4 <= 0)
    # collinear, disjoint segments satisfy the test with all zeros: check overlap
    col = (o1 == 0) & (o2 == 0)
    if col.any():
        lo1, hi1 = np.minimum(a, b), np.maximum(a, b)
        lo2, hi2 = np.minimum(c, d), np.maximum(c, d)
        overlap = np.all((lo1 <= hi2) & (lo2 <= hi1), axis=1)
        hit = np.where(col, overlap, hit)
    return hit


def segments_cross(P: np.ndarray, first: bool = False) -> np.ndarray:
    """Pairs (i, j), ``i < j``, of non-adjacent edges of the closed polygon ``P`` that intersect.

    Edge ``i`` joins ``P[i]`` and ``P[i+1]``. A sort-and-sweep over the
    edges' x-extents: only pairs whose bounding boxes overlap are tested
    (exactly, vectorised, at most :data:`CROSS_CHUNK` at a time), so an outline
    of ``n`` edges costs O(n log n + k) for ``k`` overlapping pairs (about
    ``n`` for a resampled outline) instead of the n²/2 pairs of testing all.

    Parameters
    ----------
    P : (n, 2) float array
    first : bool
        Stop at the first chunk with a crossing (enough to know whether there is one).

    Returns
    -------
    (k, 2) int array, sorted by ``i`` then ``j``.

    Examples
    --------
    >>> square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    >>> segments_cross(square).tolist()
    []
    >>> bowtie = np.array([[0, 0], [1, 1], [1, 0], [0, 1]], float)
    >>> segments_cross(bowtie).tolist()
    [[0, 2]]
    """
    P = np.asarray(P, dtype=np.float64)
    n = len(P)
    if n < 4:
        return np.zeros((0, 2), np.int64)
    A, B = P, np.roll(P, -1, axis=0)
    lo, hi = np.minimum(A, B), np.maximum(A, B)
    order = np.argsort(lo[:, 0], kind="stable")
    xs = lo[order, 0]
    # in sorted order, edge order[s] overlaps in x the edges order[s+1 .. end[s]-1]
    end = np.searchsorted(xs, hi[order, 0], side="right")
    count = np.maximum(end - np.arange(n) - 1, 0)
    out = []
    s0 = 0
    csum = np.cumsum(count)
    while s0 < n:
        base = csum[s0 - 1] if s0 else 0
        s1 = max(int(np.searchsorted(csum, base + CROSS_CHUNK, side="right")), s0 + 1)
        s1 = min(s1, n)
        cnt = count[s0:s1]
        s = np.repeat(np.arange(s0, s1), cnt)
        if len(s):
            starts = np.repeat(np.cumsum(cnt) - cnt, cnt)
            t = s + 1 + (np.arange(len(s)) - starts)
            i, j = order[s], order[t]
            i, j = np.minimum(i, j), np.maximum(i, j)
            keep = (j - i >= 2) & ~((i == 0) & (j == n - 1))
            keep &= (lo[i, 1] <= hi[j, 1]) & (lo[j, 1] <= hi[i, 1])
            i, j = i[keep], j[keep]
            hit = _pairs_cross(A[i], B[i], A[j], B[j])
            if hit.any():
                out.append(np.stack([i[hit], j[hit]], axis=1))
                if first:
                    break
        s0 = s1
    if not out:
        return np.zeros((0, 2), np.int64)
    pairs = np.concatenate(out)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


def resample_closed(P: np.ndarray, spacing: float, min_points: int = 12) -> np.ndarray:
    """Resample a closed polyline at (nearly) equal arc length ``spacing``."""
    Q = np.vstack([P, P[:1]])
    seg = np.linalg.norm(np.diff(Q, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    L = s[-1]
    n = max(int(round(L / spacing)), min_points)
    t = np.linspace(0.0, L, n, endpoint=False)
    x = np.interp(t, s, Q[:, 0])
    y = np.interp(t, s, Q[:, 1])
    return np.stack([x, y], axis=1)


@dataclass(frozen=True)
class Outline:
    """A simple counter-clockwise polygon ready for the chordal axis.

    Attributes
    ----------
    P : (n, 2) float array
        Resampled outline, counter-clockwise, no self-intersections.
    raw : (k, 2) float array
        The (repaired) outline before resampling, counter-clockwise.
    repaired : str
        Empty, or what was repaired ("self-intersections", "touching").
    """

    P: np.ndarray
    raw: np.ndarray
    repaired: str = ""


def _cross_section_regions(P: np.ndarray, close: float):
    """Union (non-zero fill), closing by ``close``; returns the region polygons."""
    import manifold3d as m3d

    cs = m3d.CrossSection([np.ascontiguousarray(P)], m3d.FillRule.NonZero)
    if close > 0:
        cs = cs.offset(close, m3d.JoinType.Round, circular_segments=16).offset(
            -close, m3d.JoinType.Round, circular_segments=16
        )
    comps = cs.decompose()
    regions = []
    for c in comps:
        polys = [np.asarray(p, dtype=np.float64) for p in c.to_polygons()]
        regions.append((abs(c.area()), polys))
    regions.sort(key=lambda r: -r[0])
    return regions


def trim_overshoot(P: np.ndarray) -> np.ndarray:
    """A stroke closed past its start, cut at the crossing: the loop from the crossing back to it.

    A pen that closes an outline usually runs on past the start; the tail
    beyond the crossing would become a spike (and a bone). When an edge of
    the first :data:`OVERSHOOT_FRACTION` of the stroke crosses one of its
    last, the stroke is trimmed to the loop between them (the widest such
    loop). Without a crossing (the tail runs on beside the start), it is cut
    at the tail point closest to the start when that is less than half as
    far from it as the end. Otherwise it is returned unchanged.

    Examples
    --------
    >>> t = np.linspace(0, 2.3 * np.pi, 60)  # a circle drawn 15 % past its start
    >>> Q = trim_overshoot(np.stack([np.cos(t), np.sin(t)], axis=1))
    >>> len(Q) < 60, bool(np.abs(np.linalg.norm(Q, axis=1) - 1).max() < 0.01)
    (True, True)
    """
    P = np.asarray(P, dtype=np.float64)
    n = len(P)
    if n < 6:
        return P
    seg = np.linalg.norm(np.diff(P, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    L = s[-1]
    pairs = segments_cross(P).reshape(-1, 2)
    i, j = pairs[:, 0], pairs[:, 1]
    ok = (s[np.minimum(i + 1, n - 1)] <= OVERSHOOT_FRACTION * L) & (s[np.minimum(j, n - 1)] >= (1 - OVERSHOOT_FRACTION) * L)
    ok &= j < n - 1  # not the closing edge (last point back to the first)
    if not ok.any():
        tail = np.flatnonzero(s >= (1 - OVERSHOOT_FRACTION) * L)
        d = np.linalg.norm(P[tail] - P[0], axis=1)
        m = int(tail[np.argmin(d)])
        if m < n - 1 and d.min() < 0.5 * np.linalg.norm(P[-1] - P[0]) and m >= 3:
            return P[: m + 1]
        return P
    k = int(np.argmax(np.where(ok, j - i, -1)))
    a, b = int(i[k]), int(j[k])
    p, r = P[a], P[a + 1] - P[a]
    q, t = P[b], P[b + 1] - P[b]
    den = r[0] * t[1] - r[1] * t[0]
    if abs(den) < 1e-12:
        return P
    u = ((q - p)[0] * t[1] - (q - p)[1] * t[0]) / den
    X = p + u * r
    Q = np.vstack([X[None], P[a + 1 : b + 1]])
    return Q if len(Q) >= 3 else P


def prepare_outline(stroke_xy: np.ndarray, spacing: float, source="stroke", max_points: int | None = None) -> Outline:
    """Turn a (y-up) stroke into a simple resampled counter-clockwise outline.

    Parameters
    ----------
    stroke_xy : (n, 2) float array
        Closed stroke in a y-up plane (the last point is joined to the first).
    spacing : float
        Isodistance: arc length between resampled points.
    source : str
        Name for error messages.
    max_points : int, optional
        Refuse (before any work) a stroke whose resampled outline would have
        more points than this.

    Returns
    -------
    Outline

    Notes
    -----
    A stroke closed past its start is trimmed there (:func:`trim_overshoot`).
    An *open* stroke (ends apart by more than ``OPEN_GAP_FRACTION`` of its
    length) is refused, and so is one smaller than ``MIN_SIZE_SPACINGS``
    isodistances across (the diameter of a disc of the same area). A stroke that crosses or touches itself is repaired:
    the region it encloses (non-zero winding) is closed morphologically by
    half the spacing, which merges touching pieces; if that still leaves
    several separate regions of similar size, or a hole, the stroke is
    refused, because a part is one genus-0 solid.
    """
    P = trim_overshoot(np.asarray(stroke_xy, dtype=np.float64))
    seg = np.linalg.norm(np.diff(P, axis=0), axis=1)
    length = float(seg.sum())
    gap = float(np.linalg.norm(P[-1] - P[0]))
    if length <= 0:
        raise InputError("stroke has zero length", source)
    if max_points is not None and (length + gap) / spacing > max_points:
        raise InputError(
            f"stroke is {length + gap:.0f} px long: {(length + gap) / spacing:.0f} outline points at the isodistance "
            f"of {spacing:g} px, more than the limit of {max_points} (max_outline_points); draw it smaller",
            source,
        )
    if gap > OPEN_GAP_FRACTION * (length + gap):
        raise InputError(
            f"stroke is open: its ends are {gap:.1f} px apart ({100 * gap / (length + gap):.0f}% of its length); "
            "draw a closed outline",
            source,
        )
    area = signed_area(P)
    ext = float(np.linalg.norm(P.max(0) - P.min(0)))
    # crossings of the drawn polyline (densely drawn strokes: of its resampled version)
    crossing = len(segments_cross(P if len(P) <= 400 else resample_closed(P, spacing))) > 0
    if abs(area) < 1e-3 * ext * ext and not crossing:
        raise InputError("stroke encloses no area (it is a line or a scribble)", source)
    size = 2.0 * np.sqrt(abs(area) / np.pi)
    if size < MIN_SIZE_SPACINGS * spacing and not crossing:
        raise InputError(f"the outline is too small (about {size:.0f} px across); draw it at least "
                         f"{MIN_SIZE_SPACINGS * spacing:.0f} px across ({MIN_SIZE_SPACINGS:g} isodistances)", source)
    if area < 0:
        P = P[::-1]
    repaired = ""
    Q = resample_closed(P, spacing)
    bad = crossing or len(segments_cross(Q)) > 0
    if bad or _min_nonadjacent_gap(Q) < 0.25 * spacing:
        regions = _cross_section_regions(P, 0.5 * spacing)
        if not regions:
            raise InputError("stroke encloses no area after removing self-intersections", source)
        total = sum(r[0] for r in regions)
        if len(regions) > 1 and regions[1][0] > 0.05 * total:
            raise InputError(
                f"stroke crosses itself and encloses {len(regions)} separate regions; draw one simple outline",
                source,
            )
        polys = regions[0][1]
        if not polys:
            raise InputError("stroke encloses no area after removing self-intersections", source)
        outer = max(polys, key=lambda p: abs(signed_area(p)))
        holes = [p for p in polys if p is not outer]
        hole_area = sum(abs(signed_area(p)) for p in holes)
        if hole_area > 0.01 * abs(signed_area(outer)):
            raise InputError("stroke touches itself and encloses a hole; a part must be a single solid outline", source)
        P = outer if signed_area(outer) > 0 else outer[::-1]
        Q = resample_closed(P, spacing)
        if len(segments_cross(Q)):
            raise InputError("stroke crosses itself and could not be repaired", source)
        repaired = "self-intersections" if bad else "touching"
    return Outline(P=Q, raw=P, repaired=repaired)


def _min_nonadjacent_gap(Q: np.ndarray) -> float:
    """Smallest distance between vertices more than 3 steps apart along the outline."""
    n = len(Q)
    tree = cKDTree(Q)
    d, idx = tree.query(Q, k=min(8, n))
    steps = np.abs(idx - np.arange(n)[:, None])
    steps = np.minimum(steps, n - steps)
    far = steps > 3
    if not far.any():
        return np.inf
    return float(d[far].min())


def read_cdt_outline(path) -> list[np.ndarray]:
    """Read a CDT test outline (``nV nE`` then ``x y`` lines then ``i j`` lines).

    Returns the closed loops as (k, 2) arrays, in file order of their first vertex.
    """
    path = Path(path)
    try:
        tokens = path.read_text().split()
        nv, ne = int(tokens[0]), int(tokens[1])
        vals = np.asarray(tokens[2 : 2 + 2 * nv + 2 * ne], dtype=np.float64)
        V = vals[: 2 * nv].reshape(nv, 2)
        E = vals[2 * nv :].reshape(ne, 2).astype(np.int64)
    except (OSError, ValueError, IndexError) as exc:
        raise InputError(f"cannot read CDT outline ({exc})", path) from None
    nxt = {}
    for a, b in E.tolist():
        nxt.setdefault(a, []).append(b)
    seen: set = set()
    loops = []
    for start in range(nv):
        if start in seen or start not in nxt:
            continue
        loop = [start]
        seen.add(start)
        cur = nxt[start][0]
        while cur != start and cur not in seen:
            loop.append(cur)
            seen.add(cur)
            cur = nxt.get(cur, [start])[0]
        loops.append(V[loop])
    return loops


def fit_to_canvas(P: np.ndarray, canvas=(800, 600), margin: float = 0.15, flip_y: bool = True) -> np.ndarray:
    """Scale and translate 2-D points (y up) into canvas pixels (y down)."""
    P = np.asarray(P, dtype=np.float64)
    lo, hi = P.min(0), P.max(0)
    w, h = canvas
    s = (1 - 2 * margin) * min(w / max(hi[0] - lo[0], 1e-12), h / max(hi[1] - lo[1], 1e-12))
    Q = (P - (lo + hi) / 2) * s
    if flip_y:
        Q[:, 1] = -Q[:, 1]
    return Q + np.array([w / 2, h / 2])


def stroke_from_loops(loops, source="outline") -> np.ndarray:
    """The single loop of an outline, or :class:`InputError` if it has holes or several loops.

    Parts are genus-0 solids: an outline with a hole (a loop inside another,
    like the letter A) cannot be inflated into one.
    """
    if len(loops) == 0:
        raise InputError("outline has no closed loop", source)
    if len(loops) > 1:
        outer = max(loops, key=lambda L: abs(signed_area(L)))
        inside = sum(bool(points_in_polygon(L[:1], outer)[0]) for L in loops if L is not outer)
        what = f"{inside} hole(s) inside its outer loop" if inside else "several separate loops"
        raise InputError(
            f"outline has {len(loops)} closed loops ({what}); a sketched part must be one outline without holes",
            source,
        )
    return loops[0]
