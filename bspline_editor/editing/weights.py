"""The weights of the control points as the editor changes them (no Qt).

A rational curve ``C(t) = sum w_i p_i b_{d,i}(t) / sum w_i b_{d,i}(t)`` pulls
towards a point whose weight ``w_i`` is above 1 and away from one below 1; all
weights equal give the polynomial B-spline. The editor takes weights between
:data:`MIN_WEIGHT` and :data:`MAX_WEIGHT` (six decades, enough to pull the curve
onto a point or all but away from it) and refuses anything else with a message
naming the value, so a bad weight never reaches the document.

The side menu's spin box and Alt + wheel change a weight by steps of
:data:`STEP_FACTOR` (multiplicative: the same feel at 0.01 as at 100). A run of
steps on one point is one :class:`WeightChange`, a gesture like a drag: its
moves preview, :meth:`~.gestures.Gesture.finish` makes one undo step, Esc
(``document.gesture.cancel()``) puts the weight back.
"""

from __future__ import annotations

import math
import numbers

from ..core import Curve
from ..notation import subscript
from .gestures import Gesture

__all__ = [
    "MAX_WEIGHT",
    "MIN_WEIGHT",
    "STEP_FACTOR",
    "WeightChange",
    "scaled_weight",
    "weight_problem",
    "weight_text",
    "with_point_weight",
]

#: The smallest and the largest weight the editor takes.
MIN_WEIGHT = 1e-3
MAX_WEIGHT = 1e3
#: One step of the spin box's arrows or of the wheel multiplies (or divides) a weight by this.
STEP_FACTOR = 1.1


def weight_problem(value) -> str | None:
    """Why ``value`` cannot be a weight (not a number, not finite, outside the range), or ``None``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return f"a weight must be a number, got {value!r}"
    w = float(value)
    if not math.isfinite(w):
        return f"a weight must be a finite number, got {w}"
    if not MIN_WEIGHT <= w <= MAX_WEIGHT:
        return f"a weight must be between {MIN_WEIGHT:g} and {MAX_WEIGHT:g}, got {w:g}"
    return None


def with_point_weight(curve: Curve, index: int, weight) -> Curve:
    """``curve`` with the weight of control point ``index`` set to ``weight``; ``ValueError`` naming the problem."""
    if isinstance(index, bool) or not isinstance(index, numbers.Integral) or not 0 <= index < curve.n:
        raise ValueError(f"there is no control point {index!r} among the {curve.n} points")
    problem = weight_problem(weight)
    if problem:
        raise ValueError(f"weight of p{int(index)}: {problem}")
    w = float(weight)
    if w == float(curve.weights[index]):
        return curve
    return curve.with_weight(int(index), w)


def scaled_weight(weight: float, steps: float, factor: float = STEP_FACTOR) -> float:
    """``weight * factor ** steps``, kept inside ``[MIN_WEIGHT, MAX_WEIGHT]`` (a weight from outside is first
    brought to the nearer end). Any number of steps: beyond the range's width they only reach its end."""
    w = min(max(float(weight), MIN_WEIGHT), MAX_WEIGHT)
    width = math.log(MAX_WEIGHT / MIN_WEIGHT) / math.log(float(factor))  # steps from one end to the other
    s = min(max(float(steps), -width - 1.0), width + 1.0) if math.isfinite(steps) else math.copysign(width + 1.0, steps)
    return min(max(w * float(factor) ** s, MIN_WEIGHT), MAX_WEIGHT)


def weight_text(index: int, weight: float) -> str:
    """What the status bar shows: ``w\u2083 = 1.21`` (4 significant digits)."""
    return f"w{subscript(index)} = {float(weight):.4g}"


class WeightChange(Gesture):
    """A run of weight changes of control point ``index``: previews, then one undo step named ``Weight w_i``."""

    def __init__(self, document, index: int):
        curve = document.curve
        if isinstance(index, bool) or not isinstance(index, numbers.Integral) or not 0 <= index < curve.n:
            raise ValueError(f"there is no control point {index!r} among the {curve.n} points")
        self.index = int(index)
        self.start_curve = curve
        self.start_weight = float(curve.weights[self.index])
        super().__init__(document, f"Weight w{self.index}")

    @property
    def weight(self) -> float:
        """The point's weight now."""
        return float(self.document.curve.weights[self.index])

    def set(self, weight) -> None:
        """Show the curve with the weight ``weight`` (``ValueError`` for a bad weight; the document stays)."""
        if not self.active:
            return
        # from the curve the run started on: back at the first weight it is that very curve again
        self._show(with_point_weight(self.start_curve, self.index, weight))

    def scale(self, steps: float) -> float:
        """Multiply the weight by ``STEP_FACTOR ** steps`` (kept in range); returns the new weight."""
        self.set(scaled_weight(self.weight, steps))
        return self.weight
