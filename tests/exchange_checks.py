"""Independent checks for the CAD exchange tests: random curves, dense samples, distances between point sets
and polylines (scipy's KD-tree is the oracle's index), and reading SVG path data with svgpathtools."""

from __future__ import annotations

import re

import numpy as np
from scipy.spatial import cKDTree

from bspline_editor.core import Curve


def size_of(curve: Curve) -> float:
    p = curve.points
    return float(np.hypot(*(p.max(axis=0) - p.min(axis=0)))) or 1.0


def random_curve(rng, degree: int, closed: bool, rational: bool, extra: int = 4, random_knots: bool = True) -> Curve:
    """A curve of ``degree`` with ``degree + 1 + [0, extra]`` points; open ones get random (unclamped) or clamped knots."""
    n = degree + 1 + int(rng.integers(0, extra + 1))
    points = rng.normal(size=(n, 2)) * 10.0
    weights = rng.uniform(0.3, 3.0, n) if rational else None
    if closed:
        gaps = rng.uniform(0.2, 2.0, n)  # a periodic vector from random gaps
        period = np.concatenate([[0.0], np.cumsum(gaps)])
        T = period[-1]
        knots = np.concatenate([period[n - degree : n] - T, period, period[1 : degree + 1] + T])
        return Curve(points, degree, knots, closed=True, weights=weights)
    if random_knots:
        knots = np.sort(rng.uniform(-3.0, 5.0, n + degree + 1))
        return Curve(points, degree, knots, weights=weights)
    return Curve(points, degree, weights=weights)


def periodic_knots(rng, n: int, d: int, repeat: float) -> np.ndarray:
    """A closed curve's ``n + 2d + 1`` knots: random gaps, some of them 0 (knots up to ``d``-fold), the domain
    starting anywhere in the periodic sequence (so a multiple seam knot's run may lie on either side of ``t_d``)."""
    gaps = _runs(rng, n, d, repeat)
    gaps[-1] = max(gaps[-1], 0.5)  # no run across the period's end
    base = np.concatenate([[0.0], np.cumsum(gaps)[:-1]])
    T = float(np.sum(gaps))
    shift = int(rng.integers(0, n))
    j = np.arange(shift, shift + n + 2 * d + 1)
    return base[j % n] + (j // n) * T


def _runs(rng, count: int, d: int, repeat: float) -> np.ndarray:
    """``count`` positive gaps of which some (with probability ``repeat``) are 0, never ``d`` zeros in a row."""
    gaps = rng.uniform(0.2, 2.0, count)
    gaps[rng.random(count) < repeat] = 0.0
    run = 0
    for i in range(count):
        run = run + 1 if gaps[i] == 0.0 else 0
        if run >= d:
            gaps[i], run = 1.0, 0
    return gaps


def open_knots(rng, n: int, d: int, repeat: float, clamped_ends: bool) -> np.ndarray:
    """``n + d + 1`` sorted knots, some repeated (at most ``d``-fold; ``d + 1``-fold at clamped ends); every
    control point acts on the domain ``[t_d, t_n]`` (``t_d < t_{d+1}``, ``t_{n-1} < t_n``)."""
    inner = np.cumsum(np.concatenate([rng.uniform(0.2, 2.0, 1), _runs(rng, max(0, n - d - 2), d, repeat)]))[: n - d - 1]
    b = (inner[-1] if inner.size else 0.0) + rng.uniform(0.2, 2.0)
    if clamped_ends:
        left, right = np.zeros(d), np.full(d, b)
    else:
        left = -np.cumsum(_runs(rng, d, d, repeat))[::-1]
        right = b + np.cumsum(_runs(rng, d, d, repeat))
    return np.concatenate([left, [0.0], inner, [b], right])


def dense(curve: Curve, per_span: int = 400) -> np.ndarray:
    """Points of the curve at ``per_span`` parameters per span of the domain (ends included)."""
    lo, hi = curve.domain
    edges = np.unique(curve.knots[(curve.knots >= lo) & (curve.knots <= hi)])
    s = np.linspace(0.0, 1.0, per_span, endpoint=False)
    t = np.concatenate([(edges[:-1, None] + s * np.diff(edges)[:, None]).ravel(), [hi]])
    return curve.evaluate(t)


def distance_to_polyline(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Exact distance of each point to the polyline through ``polyline`` (to its segments, not only its vertices).

    ``r``, the distance to the nearest vertex, bounds the answer; a segment that
    can be nearer has its midpoint within ``r + L/2`` (``L`` the longest
    segment), so only those segments are measured.
    """
    a_all, b_all = polyline[:-1], polyline[1:]
    if len(a_all) == 0:
        return np.hypot(*(points - polyline[0]).T)
    mid = 0.5 * (a_all + b_all)
    half = 0.5 * float(np.hypot(*(b_all - a_all).T).max())
    r, _ = cKDTree(polyline).query(points)
    candidates = cKDTree(mid).query_ball_point(points, r + half + 1e-300)
    counts = np.array([len(c) for c in candidates])
    who = np.repeat(np.arange(len(points)), counts)
    seg = np.concatenate([np.asarray(c, dtype=int) for c in candidates]) if who.size else np.zeros(0, int)
    p, a, b = points[who], a_all[seg], b_all[seg]
    ab = b - a
    length2 = np.sum(ab * ab, axis=1)
    t = np.clip(np.sum((p - a) * ab, axis=1) / np.where(length2 > 0, length2, 1.0), 0.0, 1.0)
    best = r.copy()
    np.minimum.at(best, who, np.hypot(*(p - a - t[:, None] * ab).T))
    return best


def _fine(evaluate, a: np.ndarray, b: np.ndarray, eps: float, cap: int = 4_000_000) -> np.ndarray:
    """Points on the parameter intervals ``[a_k, b_k]`` of a curve, evenly spaced in each, so close that the polyline
    through them is within ``eps`` of the curve: a chord of parameter length ``h`` sags at most ``h^2 M / 8``,
    ``M`` the largest ``|C''|`` (taken from 65 samples, times 4 for what lies between them)."""
    s = np.linspace(0.0, 1.0, 65)
    t = a[:, None] + s * (b - a)[:, None]
    second = np.hypot(*evaluate(t.ravel(), 2).T).reshape(t.shape).max(axis=1) * 4.0
    h = np.sqrt(8.0 * eps / np.maximum(second, 1e-300))
    count = np.clip(np.ceil((b - a) / h), 1, None).astype(np.int64)
    assert count.sum() <= cap, f"{count.sum()} samples needed to measure to {eps:.3g}"
    k = np.repeat(np.arange(len(a)), count)
    j = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    u = a[k] + (b - a)[k] * (j / count[k])
    return np.concatenate([evaluate(u, 0), evaluate(b[-1:], 0)])


def curve_fine(curve: Curve, eps: float) -> np.ndarray:
    """A polyline within ``eps`` of the curve, vertices on it (see :func:`_fine`)."""
    lo, hi = curve.domain
    edges = np.unique(curve.knots[(curve.knots >= lo) & (curve.knots <= hi)])
    return _fine(lambda t, r: curve.evaluate(t, r), edges[:-1], edges[1:], eps)


def bezier_values(ctrl: np.ndarray, s: np.ndarray, derivative: int = 0) -> np.ndarray:
    """Points (or derivatives) of Bézier curves ``ctrl`` ``(K, m+1, 2)`` at ``s`` ``(K,)`` by de Casteljau's
    algorithm on the differences: the ``r``-th derivative is ``m!/(m-r)!`` times the Bézier of the ``r``-th ones."""
    q = np.asarray(ctrl, dtype=float)
    m = q.shape[1] - 1
    if derivative > m:
        return np.zeros((len(s), 2))
    scale = 1.0
    for k in range(derivative):
        q = q[:, 1:] - q[:, :-1]
        scale *= m - k
    s = np.asarray(s, dtype=float)[:, None, None]
    while q.shape[1] > 1:
        q = (1.0 - s) * q[:, :-1] + s * q[:, 1:]
    return scale * q[:, 0]


def chain_fine(chain: list, eps: float) -> np.ndarray:
    """A polyline within ``eps`` of a chain of Bézier curves of any degrees, in order."""
    parts = []
    for c in chain:
        c = np.asarray(c, dtype=float)[None]
        parts.append(_fine(lambda u, r: bezier_values(np.repeat(c, len(u), 0), u, r), np.zeros(1), np.ones(1), eps)[:-1])
    return np.concatenate(parts + [np.asarray(chain[-1], dtype=float)[-1:]])


def curve_to_chain(curve: Curve, chain: list, eps: float) -> float:
    """The Hausdorff distance between the curve and a chain of Bézier curves, to ``2 eps``."""
    a, b = curve_fine(curve, eps), chain_fine(chain, eps)
    return float(max(distance_to_polyline(a, b).max(), distance_to_polyline(b, a).max()))


def curve_to_polyline(curve: Curve, vertices: np.ndarray, eps: float) -> float:
    """The Hausdorff distance between the curve and the polyline through ``vertices``, to ``eps``."""
    a = curve_fine(curve, eps)
    chain = [vertices[j : j + 2] for j in range(len(vertices) - 1)]
    b = chain_fine(chain, eps)  # the polyline's own points, densely
    return float(max(distance_to_polyline(a, vertices).max(), distance_to_polyline(b, a).max()))


def svg_path_data(text: str) -> str:
    return re.search(r'<path id="curve" d="([^"]+)"', text).group(1)


def svg_chain(d: str) -> list:
    """The segments of SVG path data ``d`` as Bézier control points, parsed by svgpathtools (zero-length closing
    lines left out)."""
    import svgpathtools

    out = []
    for seg in svgpathtools.parse_path(d):
        if isinstance(seg, svgpathtools.Line):
            z = [seg.start, seg.end]
            if seg.start == seg.end:
                continue
        elif isinstance(seg, svgpathtools.QuadraticBezier):
            z = [seg.start, seg.control, seg.end]
        elif isinstance(seg, svgpathtools.CubicBezier):
            z = [seg.start, seg.control1, seg.control2, seg.end]
        else:
            raise AssertionError(f"unexpected SVG segment {seg!r}")
        out.append(np.array([[p.real, p.imag] for p in z]))
    return out
