"""Drags on a blending spline (no Qt): a local curve's control point, a whole local curve, a knot.

One gesture, one undo step (see :mod:`.gestures`): made at the press, ``move(..)`` at every
mouse move, ``finish()`` on release; Esc's ``cancel()`` puts the curve back.

* :class:`LocalPointDrag` ``(document, j, i, press)``: point ``i`` of local curve ``j`` keeps its
  offset from where it was grabbed (on the grid's nearest crossing when points snap) and stops at
  the editor's coordinate limit;
* :class:`LocalCurveDrag` ``(document, j, kind, press)``: the whole local curve ``j`` moved, turned
  or scaled about its knot point (``kind``; the rule is :mod:`.erbs_moves`);
* :class:`ErbsKnotDrag` ``(document, k, press_t)``: domain knot ``k`` between its neighbours
  (:func:`~.erbs_moves.moved_erbs_knot`), on the nearest multiple of the knot step when knots snap
  (or as near it as the neighbours allow).

``snap`` is the views' :class:`~.snapping.Snapping` (or ``None``), as for a B-spline's drags.

The first two change only local curve ``j``, so the blend changes only on the two spans
around its knot (:meth:`~bspline_editor.core.ErbsCurve.with_local_curve`). The previews change
only the ERBS curve; the entry's B-spline approximation (what the B-spline views and the
exports use) is made anew once, at the release, on the spans that changed
(:func:`~bspline_editor.core.erbs.approximation.updated_bspline`; all of them after a knot
drag), so a move costs the blend's change alone.
"""

from __future__ import annotations

import numpy as np

from ..core.erbs.approximation import updated_bspline
from .erbs_moves import erbs_knot_range, knot_point, local_curve_transform, moved_erbs_knot, transformed_local_curve
from .gestures import Gesture
from .limits import clamp_position
from .snapping import Snapping, nearest_multiple

__all__ = ["ErbsGesture", "active_erbs", "ErbsKnotDrag", "LocalCurveDrag", "LocalPointDrag"]


def active_erbs(document):
    """The active curve's ERBS curve; ``ValueError`` if it is not a blending spline."""
    erbs = document.drawing.entry.erbs
    if erbs is None:
        raise ValueError("the active curve is not a blending spline")
    return erbs


class ErbsGesture(Gesture):
    """A drag that changes the active blending spline (``ValueError`` if the active curve is not one)."""

    def __init__(self, document, label: str):
        self.start_erbs = active_erbs(document)
        self.start = document.drawing
        super().__init__(document, label)

    def _preview(self, erbs) -> None:
        drawing = self.document.drawing
        entry = drawing.entry
        if erbs is not entry.erbs:
            self.document.preview_drawing(drawing.with_entry(drawing.active, entry.with_erbs(erbs, entry.curve)))

    def finish(self) -> None:
        """The release: the B-spline approximation of the new blend, then one undo step (none if nothing moved)."""
        if not self.active:
            return
        drawing = self.document.drawing
        entry = drawing.entry
        if entry.erbs is not self.start.entry.erbs:
            try:
                start = self.start.entry
                curve = updated_bspline(start.erbs, start.curve, entry.erbs)  # the spans that changed solved again
                self.document.preview_drawing(drawing.with_entry(drawing.active, entry.with_erbs(entry.erbs, curve)))
            except ValueError:
                self.cancel()
                return
        self.document.end_gesture()


class LocalPointDrag(ErbsGesture):
    """Dragging point ``i`` of local curve ``j`` of the active blending spline, grabbed at ``press``."""

    def __init__(self, document, j: int, i: int, press):
        self.j, self.i = int(j), int(i)
        erbs = active_erbs(document)
        self.start_point = np.array(erbs.local_curves[self.j].points[self.i])
        self.press = np.asarray(press, dtype=float)
        super().__init__(document, f"Move point {self.i} of local curve {self.j}")

    def move(self, xy, snap: Snapping | None = None) -> None:
        """The mouse at ``xy``: the point moved by ``xy - press`` from where it was at the press
        (with ``snap``, to the grid's nearest crossing)."""
        if not self.active:
            return
        position = self.start_point + (np.asarray(xy, dtype=float) - self.press)
        if snap is not None and np.isfinite(position).all():
            position = snap.point(position)
        position = clamp_position(position)
        if not np.isfinite(position).all():
            return
        try:
            self._preview(self.document.drawing.entry.erbs.with_local_point(self.j, self.i, position))
        except ValueError:
            return


class LocalCurveDrag(ErbsGesture):
    """Moving (``kind`` ``"move"``), turning (``"turn"``) or scaling (``"scale"``) local curve ``j`` about its
    knot point, grabbed at ``press``. After each move, ``matrix``/``offset`` hold the map applied, and
    ``angle`` (degrees) and ``factor`` describe it."""

    LABELS = {"move": "Move", "turn": "Turn", "scale": "Scale"}

    def __init__(self, document, j: int, kind: str, press):
        erbs = active_erbs(document)
        self.j = int(j) % len(erbs.local_curves)
        local_curve_transform(kind, (0, 0), (1, 0), (1, 0))  # checks the kind
        self.kind = kind
        self.centre = knot_point(erbs, self.j)
        self.press = np.asarray(press, dtype=float)
        self.matrix, self.offset = np.eye(2), np.zeros(2)
        super().__init__(document, f"{self.LABELS[kind]} local curve {self.j}")

    @property
    def angle(self) -> float:
        return float(np.degrees(np.arctan2(self.matrix[1, 0], self.matrix[0, 0])))

    @property
    def factor(self) -> float:
        return float(np.hypot(*self.matrix[:, 0]))

    def move(self, xy) -> None:
        """The mouse at ``xy``: the local curve as it was at the press, mapped by the drag from ``press`` to ``xy``."""
        if not self.active:
            return
        try:
            matrix, offset = local_curve_transform(self.kind, self.centre, self.press, xy)
            erbs = transformed_local_curve(self.start_erbs, self.j, matrix, offset)
        except ValueError:
            return
        self.matrix, self.offset = matrix, offset
        self._preview(erbs)


class ErbsKnotDrag(ErbsGesture):
    """Dragging domain knot ``k`` of the active blending spline, grabbed at ``press_t`` on the t axis
    (``ValueError`` for a knot that may not move: an end of the domain)."""

    def __init__(self, document, k: int, press_t: float):
        erbs = active_erbs(document)
        erbs_knot_range(erbs, k)
        self.k = int(k)
        self.start_value = float(erbs.domain_knots[self.k])
        self.press_t = float(press_t)
        super().__init__(document, f"Move knot {self.k} of the blending spline")

    def move(self, t: float, snap: Snapping | None = None) -> None:
        """The mouse at ``t``: the knot moved by ``t - press_t`` from where it was, kept between its neighbours
        (with ``snap`` and a knot step, on the nearest multiple of the step, or as near it as they allow)."""
        if not self.active:
            return
        target = self.start_value + (float(t) - self.press_t)
        if snap is not None and snap.knot_step is not None and np.isfinite(target):
            target = nearest_multiple(target, snap.knot_step)  # clamped between the neighbours below, as a B-spline's
        try:
            self._preview(moved_erbs_knot(self.start_erbs, self.k, target))
        except ValueError:
            return
