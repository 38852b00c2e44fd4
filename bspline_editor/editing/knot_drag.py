"""What dragging a knot does: the rules of issue 3, item 5, as pure functions.

* A knot moves only along the t axis and never passes its neighbours
  ``t_{j-1} <= t_j <= t_{j+1}``.
* It may be pulled onto a neighbour, making a multiple knot, up to
  multiplicity ``degree`` (the curve stays continuous, ``C^(d-m)`` at a knot of
  multiplicity ``m``); a neighbour that is already "full" stops it ``min_gap``
  short.
* The end knots ``t_0 .. t_d`` and ``t_n .. t_{n+d}`` of an open curve are fixed.
* On a closed curve the periodic copies ``t_{j+kn} = t_j + k T`` move with it, so
  the knot vector stays periodic and the curve closed and smooth.
* Of a stack of equal knots, the one that leaves it is the one at the end the
  drag goes to (the top dot of the stack in the picture).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core import Curve

__all__ = ["KnotRange", "drag_knot", "knot_range", "knot_stack", "movable_knot_mask", "resolve_stack_index", "stack_levels", "SAFE_GAP"]

#: A knot stopped short of a full neighbour stays at least this fraction of the
#: domain away from it: far above rounding, so periodic copies cannot cross, and
#: far from the subnormal gaps ``check_knots`` rejects.
SAFE_GAP = 1e-9


def movable_knot_mask(curve: Curve) -> np.ndarray:
    """Boolean mask over ``curve.knots``: True where a knot may be dragged.

    Open curve: the interior knots ``t_{d+1} .. t_{n-1}``; closed curve: every
    knot (each one is a copy of one of the ``n`` free knots of a period).
    """
    k, d = curve.knots, curve.degree
    mask = np.zeros(len(k), dtype=bool)
    if curve.closed:
        mask[:] = True
    else:
        mask[d + 1 : curve.n] = True
    return mask


def knot_stack(knots, index: int) -> tuple[int, int]:
    """The index range ``lo <= j < hi`` of the knots equal to ``knots[index]``."""
    k = np.asarray(knots)
    value = k[index]
    return int(np.searchsorted(k, value, side="left")), int(np.searchsorted(k, value, side="right"))


def stack_levels(knots) -> np.ndarray:
    """For each knot, its height in its stack of equal knots: 0 for the first, 1 for the next, ..."""
    k = np.asarray(knots)
    return np.arange(len(k)) - np.searchsorted(k, k, side="left")


def resolve_stack_index(curve: Curve, index: int, direction: float = 0.0) -> int | None:
    """Which knot of the stack containing ``index`` a drag moves, or ``None`` if none may move.

    Equal knots are interchangeable, so the one that leaves the stack is the
    last movable one when the drag goes right (or has not moved yet: the top
    dot), the first movable one when it goes left.
    """
    lo, hi = knot_stack(curve.knots, index)
    movable = np.flatnonzero(movable_knot_mask(curve)[lo:hi])
    if movable.size == 0:
        return None
    return int(lo + (movable[0] if direction < 0 else movable[-1]))


def _periodic_value(curve: Curve, i: int) -> float:
    """``t_i`` for any integer ``i`` of a closed curve's periodic knot sequence: ``t_{r+kn} = t_r + k T``."""
    k, n = curve.knots, curve.n
    if 0 <= i < len(k):
        return float(k[i])
    r = i % n
    return float(k[r]) + (i - r) // n * curve.period


def _value(curve: Curve, i: int) -> float:
    return _periodic_value(curve, i) if curve.closed else float(curve.knots[i])


def _run_length(curve: Curve, start: int, step: int, value: float) -> int:
    """How many consecutive knots from ``start`` (going by ``step``) equal ``value``.

    Beyond the stored vector of a closed curve the values ``t_r + kT`` carry
    rounding, so there "equal" means within a millionth of the safe gap.
    """
    count, i = 0, start
    limit = len(curve.knots) if not curve.closed else curve.n
    lo, hi = curve.domain
    tol = 1e-6 * SAFE_GAP * (hi - lo)
    while count < limit:
        if not curve.closed and not 0 <= i < len(curve.knots):
            break
        inside = 0 <= i < len(curve.knots)
        if (_value(curve, i) != value) if inside else abs(_value(curve, i) - value) > tol:
            break
        count += 1
        i += step
    return count


@dataclass(frozen=True)
class KnotRange:
    """Where knot ``index`` may go: ``lo <= value <= hi`` (``lo > hi``: nowhere, it cannot move).

    ``left`` and ``right`` are its neighbours' values (a closed curve's periodic
    neighbours beyond the stored vector included); ``left_full`` / ``right_full``
    say that a neighbour's stack already has ``degree`` knots, so the knot stops
    ``gap`` short of it instead of joining it.
    """

    index: int
    left: float
    right: float
    left_full: bool
    right_full: bool
    gap: float

    @property
    def lo(self) -> float:
        return self.left + self.gap if self.left_full else self.left

    @property
    def hi(self) -> float:
        return self.right - self.gap if self.right_full else self.right

    def clamp(self, target: float) -> float:
        """``target`` moved into ``[lo, hi]``; closer to a neighbour than ``gap``, it joins it (or stops short)."""
        lo, hi = self.lo, self.hi
        new = min(max(target, lo), hi)
        # a knot closer to a neighbour than the safe gap joins it (a full one is >= gap away already)
        if self.left < new < self.right:
            if new - self.left < self.gap:
                new = lo
            elif self.right - new < self.gap:
                new = hi
        return new


def knot_range(curve: Curve, index: int, min_gap: float = 0.0) -> KnotRange:
    """The rules of a move of knot ``index`` (see :func:`drag_knot`), or ``ValueError`` for an index out of
    range, a fixed end knot of an open curve, or a bad ``min_gap``."""
    k, d = curve.knots, curve.degree
    if isinstance(index, bool) or not isinstance(index, (int, np.integer)):
        raise ValueError(f"knot index must be an integer, got {index!r}")
    index = int(index)
    if not 0 <= index < len(k):
        raise ValueError(f"knot index {index} is out of range for {len(k)} knots")
    if not movable_knot_mask(curve)[index]:
        raise ValueError(
            f"knot {index} is an end knot of an open curve (t_0..t_{d} and t_{curve.n}..t_{curve.n + d} stay fixed)"
        )
    if not (min_gap >= 0 and math.isfinite(min_gap)):
        raise ValueError(f"min_gap must be a finite number >= 0, got {min_gap}")
    left, right = _value(curve, index - 1), _value(curve, index + 1)
    left_full = _run_length(curve, index - 1, -1, left) + 1 > d
    right_full = _run_length(curve, index + 1, +1, right) + 1 > d
    lo_domain, hi_domain = curve.domain
    gap = max(min_gap, SAFE_GAP * (hi_domain - lo_domain))
    return KnotRange(index, left, right, left_full, right_full, gap)


def drag_knot(curve: Curve, index: int, target: float, min_gap: float = 0.0) -> Curve:
    """The curve with knot ``index`` moved as close to ``target`` as the rules allow.

    ``target`` is clamped to ``[t_{index-1}, t_{index+1}]``; landing on a
    neighbour is allowed while the resulting multiplicity stays ``<= degree``,
    otherwise the knot stops ``min_gap`` (at least ``SAFE_GAP`` times the
    domain's length) short of it. A target closer to a neighbour than that
    joins the neighbour (or stops short of it), so no gap is ever too small to
    divide by (:class:`KnotRange`).
    Returns ``curve`` itself when the knot cannot move. Raises ``ValueError``
    for an index out of range, a fixed end knot of an open curve, or a target
    that is not a finite number.
    """
    rules = knot_range(curve, index, min_gap)
    index = rules.index
    try:
        target = float(target)
    except (TypeError, ValueError):
        raise ValueError(f"knot target must be a number, got {target!r}") from None
    if not math.isfinite(target):
        raise ValueError(f"knot target must be finite, got {target}")
    if rules.lo > rules.hi:
        return curve
    k = curve.knots
    current = float(k[index])
    new = rules.clamp(target)
    if new == current:
        return curve
    left, right = rules.left, rules.right

    knots = np.array(k)
    if not curve.closed:
        knots[index] = new
        return curve.with_knots(knots)
    # the periodic copies t_{index + m n} move with it; a copy landing on its own
    # neighbour takes that neighbour's stored value exactly, so stacks stay exact
    n, delta = curve.n, new - current
    for j in range(index % n, len(k), n):
        below, above = _periodic_value(curve, j - 1), _periodic_value(curve, j + 1)
        if new == left:
            knots[j] = below
        elif new == right:
            knots[j] = above
        else:  # the copy's own neighbours bound it too (rounding of + delta)
            knots[j] = min(max(k[j] + delta, below), above)
    return curve.with_knots(knots)
