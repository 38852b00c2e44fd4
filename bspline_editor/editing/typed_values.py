"""Numbers typed into the tables: parsed, checked against the editor's rules, turned into a curve. No Qt.

A typed value is refused with a :class:`TypedValueError` whose message names the
row and the rule it breaks, and the curve stays as it was:

* the text must be one finite number (``1.25``, ``-3e-2``; a comma for the
  decimal point, ``1,25``, is read too, under any locale; a number with both a
  comma and a dot, ``1,234.5``, is refused: which one is the decimal point?),
  read to the last digit (no rounding to a few decimals);
* a coordinate may not go beyond ``±MAX_COORDINATE`` (:mod:`.limits`);
* a weight must lie in ``MIN_WEIGHT .. MAX_WEIGHT`` (the range of :mod:`.weights`);
* a knot must follow the knot-drag rules (:func:`.knot_drag.knot_range`): it
  stays between its neighbours, joins a neighbour only up to multiplicity ``d``,
  and the end knots of an open curve are fixed. On a closed curve its periodic
  copies move with it, as in a drag (:func:`.knot_drag.drag_knot` builds the
  curve).

A typed knot is never moved silently: where a drag would stop at a neighbour,
a typed value beyond it is refused.
"""

from __future__ import annotations

import numbers

from ..core import Curve
from ..notation import subscript
from ..typed_numbers import number_text, parse_number
from .knot_drag import drag_knot, knot_range
from .limits import MAX_COORDINATE
from .weights import MAX_WEIGHT, MIN_WEIGHT

__all__ = [
    "MAX_WEIGHT",
    "MIN_WEIGHT",
    "POINT_COLUMNS",
    "TypedValueError",
    "fixed_knot_message",
    "number_text",
    "parse_number",
    "point_label",
    "typed_knot",
    "typed_point_value",
]

#: The editable columns of a control point's row.
POINT_COLUMNS = ("x", "y", "w")


class TypedValueError(ValueError):
    """A typed value the editor refuses; the message names the row and the rule."""


def point_label(index: int, column: str) -> str:
    """The undo label of a typed point value: ``"Edit p3 x"``."""
    return f"Edit p{index} {column}"


def typed_point_value(curve: Curve, index: int, column: str, text) -> Curve:
    """``curve`` with coordinate ``column`` (``"x"``, ``"y"``) or weight (``"w"``) of point ``index`` typed as ``text``.

    Returns ``curve`` itself when the value is the one it has. Raises
    :class:`TypedValueError` naming the point and the rule.
    """
    if column not in POINT_COLUMNS:
        raise ValueError(f"a control point has the columns {', '.join(POINT_COLUMNS)}, not {column!r}")
    if isinstance(index, bool) or not isinstance(index, numbers.Integral) or not 0 <= index < curve.n:
        raise TypedValueError(f"there is no control point {index!r} among the {curve.n} points")
    name = f"p{subscript(int(index))} {column}"
    try:
        value = parse_number(text)
    except ValueError as exc:
        raise TypedValueError(f"{name}: {exc}") from None
    i = int(index)
    if column == "w":
        if not MIN_WEIGHT <= value <= MAX_WEIGHT:
            rule = "positive" if value <= 0 else f"at least {MIN_WEIGHT:g}" if value < MIN_WEIGHT else f"at most {MAX_WEIGHT:g}"
            raise TypedValueError(
                f"{name} = {value:g}: a weight must be {rule} "
                f"(the editor takes weights from {MIN_WEIGHT:g} to {MAX_WEIGHT:g})"
            )
        if value == float(curve.weights[i]):
            return curve
        return curve.with_weight(i, value)
    if abs(value) > MAX_COORDINATE:
        raise TypedValueError(
            f"{name} = {value:.6g} is beyond ±{MAX_COORDINATE:.0e}, the largest coordinate the editor works with"
        )
    xy = curve.points[i].copy()
    xy["xy".index(column)] = value
    if (xy == curve.points[i]).all():
        return curve
    return curve.with_point(i, xy)


def fixed_knot_message(curve: Curve, index: int) -> str:
    """Why knot ``index`` of an open curve cannot be typed: it is an end knot."""
    d = curve.degree
    return (
        f"t{subscript(index)} is an end knot of an open curve: t₀..t{subscript(d)} and "
        f"t{subscript(curve.n)}..t{subscript(curve.n + d)} stay fixed"
    )


def typed_knot(curve: Curve, index: int, text) -> Curve:
    """``curve`` with knot ``index`` typed as ``text`` (its periodic copies too on a closed curve).

    Returns ``curve`` itself when the value is the one it has. Raises
    :class:`TypedValueError` naming the knot and the rule it would break.
    """
    k = curve.knots
    if isinstance(index, bool) or not isinstance(index, numbers.Integral) or not 0 <= index < len(k):
        raise TypedValueError(f"there is no knot {index!r} among the {len(k)} knots")
    j = int(index)
    name = f"t{subscript(j)}"
    try:
        value = parse_number(text)
    except ValueError as exc:
        raise TypedValueError(f"{name}: {exc}") from None
    if value == float(k[j]):
        return curve
    d = curve.degree
    try:
        rules = knot_range(curve, j)
    except ValueError:
        raise TypedValueError(fixed_knot_message(curve, j)) from None
    if abs(value) > MAX_COORDINATE:
        raise TypedValueError(
            f"{name} = {value:.6g} is beyond ±{MAX_COORDINATE:.0e}, the largest knot value the editor works with"
        )
    left, right = f"t{subscript(j - 1)}", f"t{subscript(j + 1)}"
    if value < rules.left or value > rules.right:
        raise TypedValueError(
            f"{name} = {value:.6g}: knots stay in order, {name} must lie between "
            f"{left} = {rules.left:.6g} and {right} = {rules.right:.6g}"
        )
    for full, neighbour, at in ((rules.left_full, left, rules.left), (rules.right_full, right, rules.right)):
        if full and abs(value - at) < rules.gap:
            raise TypedValueError(
                f"{name} = {value:.6g}: {neighbour} = {at:.6g} already has multiplicity {d}; "
                f"inside the domain a knot repeats at most d = {d} times (the curve stays continuous)"
            )
    if rules.clamp(value) != value:
        near, at = (left, rules.left) if abs(value - rules.left) < abs(value - rules.right) else (right, rules.right)
        raise TypedValueError(
            f"{name} = {value!r} is too close to {near} = {at!r} to divide by: type {at!r} to join it, or keep them apart"
        )
    new = drag_knot(curve, j, value)
    if float(new.knots[j]) != value:  # the drag rules moved it elsewhere: never silently
        raise TypedValueError(f"{name} = {value:.6g} breaks the knot rules of this curve")
    return new
