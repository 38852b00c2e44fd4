"""Example curves: the page's Figure 6.7, an exact circle, and a few others for tests and demos.

:data:`EXAMPLES` maps a name to a factory of no arguments (for the command line
and the File > Examples menu).
"""

from __future__ import annotations

import math

import numpy as np

from .core import Curve, clamped_uniform_knots

__all__ = ["EXAMPLES", "TITLES", "circle", "figure_6_7", "wave"]


def figure_6_7() -> Curve:
    """The page's curve: degree 2, knots {0,0,0,1,...,7,8,8,8}, 10 control points in a wave."""
    x = np.linspace(0.0, 9.0, 10)
    y = np.array([0.0, 2.2, -1.0, 2.6, -0.6, 2.4, -1.2, 2.0, -0.4, 1.4])
    return Curve(np.column_stack([x, y]), 2, clamped_uniform_knots(10, 2))


def circle(radius: float = 1.0, center=(0.0, 0.0)) -> Curve:
    """An exact circle: a closed rational quadratic of 8 points, the corners and edge midpoints of its square.

    Each quarter is the rational quadratic Bezier arc from one edge midpoint,
    over the corner between (weight ``sqrt(2)/2``, ``cos 45°``), to the next edge
    midpoint (weight 1). The closed knot vector ``{-1, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5}``
    (period 4, every knot double) makes each span one such arc, so the curve is
    exactly the circle, ``C^0`` in its parameter and ``G^2`` (tangent and curvature
    continuous) where the quarters meet; ``t`` runs once around counter-clockwise
    from ``(center_x + radius, center_y)`` as ``t`` goes from 0 to 4 (a quarter per
    unit, though not at constant speed).
    """
    r = float(radius)
    if not (math.isfinite(r) and r > 0):
        raise ValueError(f"radius must be a finite number > 0, got {radius!r}")
    cx, cy = (float(c) for c in center)
    unit = np.array([(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)], dtype=float)
    weights = np.where(np.arange(8) % 2 == 1, math.sqrt(0.5), 1.0)
    knots = np.array([-1, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5], dtype=float)
    return Curve(unit * r + (cx, cy), 2, knots, closed=True, weights=weights)


def wave(n: int, degree: int = 3, closed: bool = False) -> Curve:
    """``n`` control points on a sine wave (open) or a wobbly circle (closed), uniform knots."""
    if closed:
        a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
        r = 4.0 + 0.8 * np.sin(3 * a)
        return Curve(np.column_stack([r * np.cos(a), r * np.sin(a)]), degree, closed=True)
    x = np.linspace(0.0, n - 1.0, n)
    return Curve(np.column_stack([x, 2.0 * np.sin(x * 0.9)]), degree)


#: The examples by name: the page's curve and the circle (factories of no arguments).
EXAMPLES = {
    "figure-6.7": figure_6_7,
    "circle": circle,
}

#: What the File > Examples menu calls each example.
TITLES = {
    "figure-6.7": "The page's curve (Figure 6.7)",
    "circle": "Circle (rational quadratic, exact)",
}
