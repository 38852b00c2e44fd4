"""The curve parameter nearest a point (for a double-click on the curve). No Qt.

Only the spans that can hold the nearest point are sampled: span ``[t_i, t_{i+1})``
lies in the box of its control points ``c_{i-d} .. c_i`` (convex hull property),
so a span whose box is farther from ``q`` than the nearest knot point ``C(t_j)``
is skipped. Dense samples of the remaining spans (vectorised through the core
evaluator) give the nearest sample; a few Newton steps on
``f(t) = (C(t) - q) . C'(t) = 0`` refine it between the neighbouring samples.
Distances can be measured on screen: give ``scale = (data units per pixel in x,
in y)`` and the distance comes back in pixels.
"""

from __future__ import annotations

import numpy as np

from ..core import Curve, sample_parameters

__all__ = ["nearest_parameter", "dense_parameters", "candidate_parameters"]

#: Samples per span of the coarse pass over many candidate spans.
COARSE = 8
#: Newton runs from this many of the best local minima of the samples.
STARTS = 6


def dense_parameters(curve: Curve, samples_per_span: int = 64) -> np.ndarray:
    """``samples_per_span`` even parameters in each non-empty span of the domain, plus its right end."""
    return sample_parameters(curve, samples_per_span)


def _speed_bounds(curve: Curve, scale: np.ndarray) -> np.ndarray:
    """For each span ``i = d .. N-1``: the largest ``|q_j|``, ``q_j = d (c_j - c_{j-1}) / (t_{j+d} - t_j)``
    over ``j = i-d+1 .. i``, the derivative's coefficients; ``|C'(t)|`` is at most that on the span."""
    d = curve.degree
    c = curve.coefficients / scale
    k = curve.knots
    N = len(c)
    j = np.arange(1, N)
    width = k[j + d] - k[j]
    q = np.where(width[:, None] > 0, d * np.diff(c, axis=0) / np.where(width > 0, width, 1.0)[:, None], 0.0)
    speed = np.hypot(q[:, 0], q[:, 1])  # speed[j-1] = |q_j|
    if d == 1:
        return speed[d - 1 : N - 1]
    return np.lib.stride_tricks.sliding_window_view(speed, d).max(axis=1)  # window j = i-d+1 .. i


def candidate_parameters(curve: Curve, q: np.ndarray, scale: np.ndarray, samples_per_span: int = 64) -> np.ndarray:
    """Dense parameters in the spans that may hold the point nearest ``q`` (ascending, both domain ends included)."""
    d = curve.degree
    N = len(curve.coefficients)
    k = curve.knots
    starts = np.flatnonzero(k[d:N] < k[d + 1 : N + 1]) + d  # non-empty spans i: t_i < t_{i+1}
    left, right = k[starts], k[starts + 1]
    windows = np.lib.stride_tricks.sliding_window_view(curve.coefficients, d + 1, axis=0)[starts - d]  # (S, 2, d+1)
    box_lo, box_hi = windows.min(axis=2), windows.max(axis=2)
    gap = np.maximum(np.maximum(box_lo - q, q - box_hi), 0.0) / scale
    box_distance = np.hypot(gap[:, 0], gap[:, 1])
    ends = np.concatenate([left, right[-1:]])
    upper = np.min(np.hypot(*((curve.evaluate(ends) - q) / scale).T))
    keep = np.flatnonzero(box_distance <= upper)
    if keep.size > 8:  # many candidates (a tangled curve): a coarse pass first narrows them down
        u = np.linspace(0.0, 1.0, COARSE + 1)
        tc = left[keep, None] + u[None, :] * (right - left)[keep, None]  # (K, COARSE+1)
        pts = curve.evaluate(tc.reshape(-1)).reshape(len(keep), COARSE + 1, 2)
        dist = np.hypot(*np.moveaxis((pts - q) / scale, -1, 0))  # (K, COARSE+1)
        # |C'| <= V on a span (V: its largest derivative coefficient), so the span's
        # nearest point is within V h / 2 of a coarse sample, h the sample spacing
        reach = 0.5 * _speed_bounds(curve, scale)[starts[keep] - d] * (right - left)[keep] / COARSE
        keep = keep[dist.min(axis=1) - reach <= dist.min()]
    u = np.arange(samples_per_span) / samples_per_span
    t = (left[keep, None] + u[None, :] * (right - left)[keep, None]).reshape(-1)
    return np.unique(np.concatenate([t, right[keep], [ends[0], ends[-1]]]))


def nearest_parameter(
    curve: Curve, xy, scale=(1.0, 1.0), samples_per_span: int = 64, newton_steps: int = 6
) -> tuple[float, float]:
    """``(t, distance)``: the parameter in the domain whose point ``C(t)`` is nearest ``xy``.

    Distances are ``|((C - q)_x / sx, (C - q)_y / sy)|`` with ``scale = (sx, sy)``.
    For a closed curve the search wraps around the seam and ``t`` is reduced to
    the domain; for an open one ``t`` stays in ``[t_d, t_n]``.
    """
    q = np.asarray(xy, dtype=float).reshape(2)
    s = np.asarray(scale, dtype=float).reshape(2)
    if not (np.all(np.isfinite(q)) and np.all(np.isfinite(s)) and np.all(s > 0)):
        raise ValueError(f"need a finite point and positive scales, got xy={xy!r}, scale={scale!r}")
    lo, hi = curve.domain
    t = candidate_parameters(curve, q, s, samples_per_span)
    d2 = np.sum(((curve.evaluate(t) - q) / s) ** 2, axis=1)
    m = len(t)
    # Newton from the best few local minima of the samples (two arcs may pass almost equally near)
    prev, nxt = np.roll(d2, 1), np.roll(d2, -1)
    if not curve.closed:
        prev[0], nxt[-1] = np.inf, np.inf
    minima = np.flatnonzero((d2 <= prev) & (d2 <= nxt))
    i = minima[np.argsort(d2[minima])[:STARTS]] if minima.size else np.array([int(np.argmin(d2))])
    if curve.closed:  # C(t_0) = C(t_end): the brackets wrap around the seam
        left = np.where(i > 0, t[i - 1], t[i] - (t[-1] - t[-2]))
        right = np.where(i + 1 < m, t[np.minimum(i + 1, m - 1)], t[i] + (t[1] - t[0]))
    else:
        left, right = t[np.maximum(i - 1, 0)], t[np.minimum(i + 1, m - 1)]
    best_t, best_d2 = t[i].copy(), d2[i].copy()
    x = best_t.copy()
    qs = q / s
    for _ in range(newton_steps):
        c0, c1, c2 = (curve.evaluate(x, r) / s for r in (0, 1, 2))
        e = c0 - qs
        f = np.einsum("ij,ij->i", e, c1)
        fp = np.einsum("ij,ij->i", c1, c1) + np.einsum("ij,ij->i", e, c2)
        step = np.where(fp > 0, f / np.where(fp > 0, fp, 1.0), 0.0)
        x = np.clip(x - step, left, right)
        dist2 = np.sum((curve.evaluate(x) / s - qs) ** 2, axis=1)
        better = dist2 < best_d2
        best_t, best_d2 = np.where(better, x, best_t), np.where(better, dist2, best_d2)
    k = int(np.argmin(best_d2))
    best_t, best_d2 = float(best_t[k]), float(best_d2[k])
    if curve.closed:
        best_t = float(curve.reduce_parameters([best_t])[0])
    else:
        best_t = float(np.clip(best_t, lo, hi))
    return best_t, float(np.sqrt(best_d2))
