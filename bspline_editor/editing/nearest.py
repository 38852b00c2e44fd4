"""The curve parameter nearest a point (for a double-click on the curve). No Qt.

Dense samples of ``C(t)`` (vectorised through the core evaluator) give the
nearest sample; a few Newton steps on ``f(t) = (C(t) - q) . C'(t) = 0`` refine
it inside the neighbouring samples. Distances can be measured on screen: give
``scale = (data units per pixel in x, in y)`` and the distance comes back in pixels.
"""

from __future__ import annotations

import numpy as np

from ..core import Curve

__all__ = ["nearest_parameter", "dense_parameters"]


def dense_parameters(curve: Curve, samples_per_span: int = 64) -> np.ndarray:
    """``samples_per_span`` even parameters in each non-empty span of the domain, plus its right end."""
    edges = np.unique(curve.knot_values_in_domain())
    s = np.arange(samples_per_span) / samples_per_span
    t = (edges[:-1, None] + s[None, :] * np.diff(edges)[:, None]).reshape(-1)
    return np.concatenate([t, edges[-1:]])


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
    t = dense_parameters(curve, samples_per_span)
    d2 = np.sum(((curve.evaluate(t) - q) / s) ** 2, axis=1)
    i = int(np.argmin(d2))
    if curve.closed:
        left = t[i - 1] if i > 0 else t[i] - (t[-1] - t[-2])  # C(t_0) = C(t_end): wrap the bracket
        right = t[i + 1] if i + 1 < len(t) else t[i] + (t[1] - t[0])
    else:
        left, right = t[max(i - 1, 0)], t[min(i + 1, len(t) - 1)]
    best_t, best_d2 = float(t[i]), float(d2[i])
    x = best_t
    for _ in range(newton_steps):
        c0, c1, c2 = (curve.evaluate([x], r)[0] / s for r in (0, 1, 2))
        e = c0 - q / s
        f = float(e @ c1)
        fp = float(c1 @ c1 + e @ c2)
        if not fp > 0:
            break
        x_new = float(np.clip(x - f / fp, left, right))
        if x_new == x:
            break
        x = x_new
        dist2 = float(np.sum((curve.evaluate([x])[0] / s - q / s) ** 2))
        if dist2 < best_d2:
            best_t, best_d2 = x, dist2
    if curve.closed:
        best_t = float(curve.reduce_parameters([best_t])[0])
    else:
        best_t = float(np.clip(best_t, lo, hi))
    return best_t, float(np.sqrt(best_d2))
