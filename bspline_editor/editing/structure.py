"""Changes of the curve's structure from the side menu: degree, open/closed,
uniform knots. Each keeps the control points (with their weights) and builds the uniform knot vector
of the curve's kind (:func:`~bspline_editor.core.clamped_uniform_knots` for open,
:func:`~bspline_editor.core.periodic_uniform_knots` for closed curves)."""

from __future__ import annotations

import numbers

from ..core import Curve

__all__ = ["with_degree", "with_kind", "with_uniform_knots", "degree_range"]


def degree_range(curve: Curve) -> tuple[int, int]:
    """The degrees the side menu offers for ``curve``'s ``n`` points: ``1 .. n-1``."""
    return 1, max(1, curve.n - 1)


def with_degree(curve: Curve, degree: int) -> Curve:
    """The same points and kind with degree ``degree`` and uniform knots.

    Raises ``ValueError`` unless ``1 <= degree <= n - 1``.
    """
    if isinstance(degree, bool) or not isinstance(degree, numbers.Integral):
        raise ValueError(f"degree must be an integer, got {degree!r}")
    lo, hi = degree_range(curve)
    if not lo <= degree <= hi:
        raise ValueError(f"degree {degree} is out of range {lo}..{hi} for {curve.n} control points")
    return Curve(curve.points, int(degree), closed=curve.closed, weights=curve.weights)


def with_kind(curve: Curve, closed: bool) -> Curve:
    """The same points and degree, open (``closed=False``) or closed, with uniform knots."""
    return Curve(curve.points, curve.degree, closed=bool(closed), weights=curve.weights)


def with_uniform_knots(curve: Curve) -> Curve:
    """The same points, degree and kind with the uniform knot vector."""
    return Curve(curve.points, curve.degree, closed=curve.closed, weights=curve.weights)
