"""Pure editing rules of the editor (no Qt): what a knot drag, a point drag or a
change of degree or kind does to a :class:`~bspline_editor.core.Curve`.

The views turn mouse positions into calls of these functions and hand the
resulting curve to the document, so every rule here is testable without a screen.
"""

from .knot_drag import drag_knot, knot_stack, movable_knot_mask, resolve_stack_index, stack_levels
from .point_drag import drag_point, dragged_position
from .structure import with_degree, with_kind, with_uniform_knots

__all__ = [
    "drag_knot",
    "drag_point",
    "dragged_position",
    "knot_stack",
    "movable_knot_mask",
    "resolve_stack_index",
    "stack_levels",
    "with_degree",
    "with_kind",
    "with_uniform_knots",
]
