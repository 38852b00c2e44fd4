"""Example curves: the page's Figure 6.7 and a few others for tests and demos."""

from __future__ import annotations

import numpy as np

from .core import Curve, clamped_uniform_knots


def figure_6_7() -> Curve:
    """The page's curve: degree 2, knots {0,0,0,1,...,7,8,8,8}, 10 control points in a wave."""
    x = np.linspace(0.0, 9.0, 10)
    y = np.array([0.0, 2.2, -1.0, 2.6, -0.6, 2.4, -1.2, 2.0, -0.4, 1.4])
    return Curve(np.column_stack([x, y]), 2, clamped_uniform_knots(10, 2))


def wave(n: int, degree: int = 3, closed: bool = False) -> Curve:
    """``n`` control points on a sine wave (open) or a wobbly circle (closed), uniform knots."""
    if closed:
        a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
        r = 4.0 + 0.8 * np.sin(3 * a)
        return Curve(np.column_stack([r * np.cos(a), r * np.sin(a)]), degree, closed=True)
    x = np.linspace(0.0, n - 1.0, n)
    return Curve(np.column_stack([x, 2.0 * np.sin(x * 0.9)]), degree)
