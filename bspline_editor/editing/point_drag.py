"""What dragging a control point does: the point follows the mouse, keeping the
offset between the point and where it was grabbed, so it does not jump."""

from __future__ import annotations

import numpy as np

from ..core import Curve

__all__ = ["drag_point", "dragged_position"]


def dragged_position(start_point, press_position, mouse_position) -> np.ndarray:
    """``p_start + (mouse - press)``: where a point grabbed at ``press_position`` goes."""
    return np.asarray(start_point, float) + (np.asarray(mouse_position, float) - np.asarray(press_position, float))


def drag_point(curve: Curve, index: int, position) -> Curve:
    """The curve with control point ``index`` at ``position``; ``curve`` itself if it is already there.

    Raises ``ValueError`` for an index out of range or a position that is not
    two finite numbers (the curve is left as it is).
    """
    p = np.asarray(position, dtype=float)
    if p.shape != (2,):
        raise ValueError(f"a point position needs two coordinates, got shape {p.shape}")
    if isinstance(index, bool) or not isinstance(index, (int, np.integer)):
        raise ValueError(f"point index must be an integer, got {index!r}")
    if not -curve.n <= int(index) < curve.n:
        raise ValueError(f"point index {index} is out of range for {curve.n} points")
    if np.array_equal(curve.points[index], p):
        return curve
    return curve.with_point(int(index), p)
