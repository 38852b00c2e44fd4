"""Snapping and the Shift constraint of drags, as plain rules (no Qt).

* :func:`snap_to_grid` puts a position on the nearest crossing of a square grid
  of spacing ``s`` (multiples of ``s`` on both axes).
* :func:`constrained_offset` is the Shift rule of a point drag: the mouse's
  offset from the press keeps only its larger component, so the point moves
  horizontally or vertically, whichever way the mouse went further.
* :func:`snap_knot` puts a knot on the nearest multiple of the knot step, within
  the knot rules (:func:`.knot_drag.knot_range`): a multiple that would break
  them falls back to the nearest allowed value.

A :class:`Snapping` holds the settings and is what the gestures take
(:meth:`.gestures.PointDrag.move`, :meth:`.gestures.KnotDrag.move`). Snapped
values are the multiples rounded to 15 significant digits when that is within
rounding of them, so ``3 x 0.1`` gives ``0.3``, the number a user would type.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core import Curve
from .knot_drag import knot_range
from .limits import MAX_COORDINATE

__all__ = ["Snapping", "constrained_offset", "nearest_multiple", "snap_knot", "snap_to_grid", "check_step"]


def check_step(step, name: str = "grid spacing") -> float:
    """``step`` as a positive finite float, or ``ValueError`` naming it."""
    try:
        value = float(step)
    except (TypeError, ValueError):
        raise ValueError(f"the {name} must be a number, got {step!r}") from None
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"the {name} must be a positive finite number, got {value}")
    return value


def nearest_multiple(value: float, step: float) -> float:
    """The multiple of ``step`` nearest ``value`` (the shortest decimal of it when that is within rounding)."""
    exact = round(value / step) * step
    tidy = float(f"{exact:.15g}")
    return tidy if abs(tidy - exact) <= 1e-9 * step else exact


def snap_to_grid(xy, spacing: float) -> np.ndarray:
    """``xy`` on the nearest grid crossing (multiples of ``spacing``), within the editor's coordinate limit."""
    s = check_step(spacing)
    p = np.asarray(xy, dtype=float).reshape(2)
    out = np.array([nearest_multiple(float(v), s) for v in p])
    return np.clip(out, -MAX_COORDINATE, MAX_COORDINATE)


def constrained_offset(press, mouse) -> tuple[np.ndarray, int | None]:
    """The Shift rule: ``(offset, axis)`` with ``offset = mouse - press`` keeping only its larger component.

    ``axis`` is the axis kept (0: horizontal, 1: vertical; ``None`` before the
    mouse moved). A tie goes to the horizontal.
    """
    offset = np.asarray(mouse, dtype=float).reshape(2) - np.asarray(press, dtype=float).reshape(2)
    dx, dy = abs(offset[0]), abs(offset[1])
    if dx == 0 and dy == 0:
        return offset, None
    axis = 0 if dx >= dy else 1
    kept = np.zeros(2)
    kept[axis] = offset[axis]
    return kept, axis


def snap_knot(curve: Curve, index: int, target: float, step: float, min_gap: float = 0.0) -> float:
    """Where knot ``index`` goes for a drag to ``target`` with snapping to multiples of ``step``.

    The nearest multiple of ``step`` if the knot rules allow it there; otherwise
    the nearest value they allow (the neighbour it may join, or where it stops
    short of a full one). Raises ``ValueError`` for a knot that may not move.
    """
    s = check_step(step, "knot step")
    rules = knot_range(curve, index, min_gap)
    value = nearest_multiple(float(target), s)
    if rules.lo <= value <= rules.hi:
        return value
    return min(max(value, rules.lo), rules.hi)


@dataclass(frozen=True)
class Snapping:
    """What drags snap to: points to a grid of ``grid`` spacing, knots to multiples of ``knot_step``
    (``None``: that kind of drag does not snap)."""

    grid: float | None = None
    knot_step: float | None = None

    def __post_init__(self):
        if self.grid is not None:
            object.__setattr__(self, "grid", check_step(self.grid))
        if self.knot_step is not None:
            object.__setattr__(self, "knot_step", check_step(self.knot_step, "knot step"))

    def point(self, xy, moving_axis: int | None = None, start=None) -> np.ndarray:
        """``xy`` snapped to the grid. With ``moving_axis`` (a Shift drag along that axis) only that
        coordinate snaps; the other stays ``start``'s."""
        p = np.asarray(xy, dtype=float).reshape(2)
        if self.grid is None:
            return p
        out = snap_to_grid(p, self.grid)
        if moving_axis is not None:
            other = 1 - moving_axis
            out[other] = float(np.asarray(start, dtype=float).reshape(2)[other])
        return out

    def knot(self, curve: Curve, index: int, target: float, min_gap: float = 0.0) -> float:
        """The knot's snapped target (:func:`snap_knot`), or ``target`` when knots do not snap."""
        if self.knot_step is None:
            return float(target)
        return snap_knot(curve, index, target, self.knot_step, min_gap)
