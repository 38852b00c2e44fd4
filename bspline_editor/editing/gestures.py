"""One object per drag, holding the drag's whole state (no Qt).

A view creates a gesture when the mouse grabs a knot or a control point, feeds
it the mouse positions (data coordinates) and finishes it on release:

    gesture = PointDrag(document, index, press_xy)
    gesture.move(xy)        # every mouse move: one preview of the document
                            # (optionally snapped: move(xy, snap=Snapping(grid=0.5), constrain=shift))
    gesture.finish()        # release: one undo step (none if nothing changed)

Esc calls ``document.gesture.cancel()``: the curve goes back to where the drag
started and later moves of the same drag are ignored (``gesture.active`` is
False), so cancelling needs no help from the view or the plot item. The rules
of the moves are the pure functions of :mod:`.knot_drag` and :mod:`.point_drag`;
these classes only remember where the drag started. Being plain Python, they
are tested without a screen.
"""

from __future__ import annotations

import numpy as np

from .knot_drag import drag_knot, resolve_stack_index
from .limits import clamp_position
from .point_drag import drag_point, dragged_position
from .snapping import Snapping, constrained_offset

__all__ = ["Gesture", "KnotDrag", "PointDrag"]


class Gesture:
    """A drag in progress on ``document``: one undo step named ``label`` from begin to :meth:`finish`."""

    def __init__(self, document, label: str):
        self.document = document
        self.label = label
        self.cancelled = False
        document.begin_gesture(label, self)

    @property
    def active(self) -> bool:
        """True until the drag is finished or cancelled (or another gesture or edit ended it)."""
        return self.document.gesture is self

    def finish(self) -> None:
        """The mouse was released: one undo step if the curve changed."""
        if self.active:
            self.document.end_gesture()

    def cancel(self) -> None:
        """Esc: back to the curve the drag started from, no undo step; later moves are ignored."""
        if self.active:
            self.cancelled = True
            self.document.cancel_gesture()

    def _show(self, curve) -> None:
        if curve is not self.document.curve:
            self.document.preview(curve)


class PointDrag(Gesture):
    """Dragging control point ``index``, grabbed at ``press`` (data coordinates).

    The point keeps its offset from where it was grabbed, so it does not jump
    to the mouse; it stops at the editor's coordinate limit.
    """

    def __init__(self, document, index: int, press):
        self.index = int(index)
        self.start_point = np.array(document.curve.points[self.index])
        self.press = np.asarray(press, dtype=float)
        super().__init__(document, f"Move point p{self.index}")

    def target(self, xy, snap: Snapping | None = None, constrain: bool = False) -> np.ndarray:
        """Where the point goes for the mouse at ``xy``: snapped to ``snap``'s grid, and with
        ``constrain`` (Shift) moved only horizontally or vertically, whichever the mouse moved more."""
        axis = None
        if constrain:
            offset, axis = constrained_offset(self.press, xy)
            xy = self.press + offset
        position = dragged_position(self.start_point, self.press, xy)
        if snap is not None:
            position = snap.point(position, axis, self.start_point)
        return clamp_position(position)

    def move(self, xy, snap: Snapping | None = None, constrain: bool = False) -> None:
        """The mouse at ``xy`` (see :meth:`target` for ``snap`` and ``constrain``)."""
        if not self.active:
            return
        try:
            curve = drag_point(self.document.curve, self.index, self.target(xy, snap, constrain))
        except ValueError:
            return
        self._show(curve)


class KnotDrag(Gesture):
    """Dragging the knot dot ``stack_index`` of the basis plot, grabbed at ``press_x``.

    Of a stack of equal knots, the knot that moves is chosen by the first
    horizontal move (:func:`.knot_drag.resolve_stack_index`); ``index`` is
    ``None`` until then, and stays ``None`` if no knot of the stack may move.
    """

    def __init__(self, document, stack_index: int, press_x: float):
        self.stack_index = int(stack_index)
        self.index: int | None = None
        self.press_x = float(press_x)
        self.start_value = float(document.curve.knots[self.stack_index])
        super().__init__(document, "Move knot")

    def move(self, x: float, min_gap: float = 0.0, snap: Snapping | None = None) -> None:
        """The mouse at ``x`` on the t axis; a full neighbour stops the knot ``min_gap`` short;
        with ``snap`` the knot goes to a multiple of its knot step where the rules allow."""
        if not self.active:
            return
        curve = self.document.curve
        if self.index is None:
            direction = x - self.press_x
            if direction == 0:
                return
            self.index = resolve_stack_index(curve, self.stack_index, direction)
            if self.index is None:
                return
        try:
            target = self.start_value + (x - self.press_x)
            if snap is not None:
                target = snap.knot(curve, self.index, target, min_gap)
            new = drag_knot(curve, self.index, target, min_gap=min_gap)
        except ValueError:
            return
        self._show(new)
