"""Changes of the curve's structure from the side menu: degree, open/closed,
uniform knots.

On a curve edited by its control points each keeps the control points (with
their weights) and builds
the uniform knot vector of the curve's kind
(:func:`~bspline_editor.core.clamped_uniform_knots` for open,
:func:`~bspline_editor.core.periodic_uniform_knots` for closed curves): the
``with_*`` functions on a :class:`Curve`. The side menu works on the whole
drawing through the ``drawing_with_*`` functions, which know the modes: in the
through-points mode a new degree or kind re-interpolates the same data points
(:func:`.through_points.refit`) and uniform knots do not apply (the knots come
from the data's parameters).
"""

from __future__ import annotations

import numbers

from ..core import Curve
from ..drawing import Drawing
from .through_points import refit

__all__ = [
    "with_degree",
    "with_kind",
    "with_uniform_knots",
    "degree_range",
    "drawing_with_degree",
    "drawing_with_kind",
    "drawing_with_uniform_knots",
]


def degree_range(curve: Curve) -> tuple[int, int]:
    """The degrees the side menu offers for ``curve``'s ``n`` points: ``1 .. n-1``.

    In the through-points mode ``n`` is the number of data points, so the range is the same.
    """
    return 1, max(1, curve.n - 1)


def _checked_degree(curve: Curve, degree) -> int:
    if isinstance(degree, bool) or not isinstance(degree, numbers.Integral):
        raise ValueError(f"degree must be an integer, got {degree!r}")
    lo, hi = degree_range(curve)
    if not lo <= degree <= hi:
        raise ValueError(f"degree {degree} is out of range {lo}..{hi} for {curve.n} control points")
    return int(degree)


def with_degree(curve: Curve, degree: int) -> Curve:
    """The same points and kind with degree ``degree`` and uniform knots.

    Raises ``ValueError`` unless ``1 <= degree <= n - 1``.
    """
    return Curve(curve.points, _checked_degree(curve, degree), closed=curve.closed, weights=curve.weights)


def with_kind(curve: Curve, closed: bool) -> Curve:
    """The same points and degree, open (``closed=False``) or closed, with uniform knots."""
    return Curve(curve.points, curve.degree, closed=bool(closed), weights=curve.weights)


def with_uniform_knots(curve: Curve) -> Curve:
    """The same points, degree and kind with the uniform knot vector."""
    return Curve(curve.points, curve.degree, closed=curve.closed, weights=curve.weights)


def drawing_with_degree(drawing: Drawing, degree: int) -> Drawing:
    """Degree ``degree``: uniform knots for the control points, or the data re-interpolated."""
    if drawing.fit is None:
        return drawing.with_curve(with_degree(drawing.curve, degree))
    return refit(drawing, degree=_checked_degree(drawing.curve, degree))


def drawing_with_kind(drawing: Drawing, closed: bool) -> Drawing:
    """Open or closed: uniform knots for the control points, or the data re-interpolated."""
    if drawing.fit is None:
        return drawing.with_curve(with_kind(drawing.curve, closed))
    return refit(drawing, closed=bool(closed))


def drawing_with_uniform_knots(drawing: Drawing) -> Drawing:
    """Uniform knots for the control points; refused in the through-points mode."""
    if drawing.fit is not None:
        raise ValueError("uniform knots do not apply to a curve through points: its knots come from the data")
    return drawing.with_curve(with_uniform_knots(drawing.curve))
