"""Pure editing rules of the editor (no Qt): what a knot drag, a point drag or a
change of degree or kind does to a :class:`~bspline_editor.core.Curve` (or, in
the through-points mode, to the data the curve interpolates: :mod:`.through_points`).

The views turn mouse positions into calls of these functions and hand the
resulting curve to the document, so every rule here is testable without a screen.
"""

from .knot_drag import drag_knot, knot_stack, movable_knot_mask, resolve_stack_index, stack_levels
from .point_drag import drag_point, dragged_position
from .structure import (
    drawing_with_degree,
    drawing_with_kind,
    drawing_with_uniform_knots,
    with_degree,
    with_kind,
    with_uniform_knots,
)

__all__ = [
    "drag_knot",
    "drag_point",
    "dragged_position",
    "drawing_with_degree",
    "drawing_with_kind",
    "drawing_with_uniform_knots",
    "knot_stack",
    "movable_knot_mask",
    "resolve_stack_index",
    "stack_levels",
    "with_degree",
    "with_kind",
    "with_uniform_knots",
]
