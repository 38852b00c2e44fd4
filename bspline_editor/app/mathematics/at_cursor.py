"""What the curve plot shows at the cursor's ``t``: the point ``C(t)`` and the arrows of ``C'(t)`` and ``C''(t)``.

Neither item evaluates the curve: the math layer evaluates ``C``, ``C'`` and
``C''`` at ``t`` once per change (:class:`CursorPoint`) and hands the numbers
to both, and to the matrix panel.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore, QtWidgets

from ...core import Curve
from ..plots.markers import Markers
from ..plots.palette import cosmetic_pen
from ..plots.polylines import Polylines
from ..plots.pg_compat import text_item

__all__ = ["CursorPoint", "DerivativeArrows", "PointMarker", "cursor_point"]


@dataclass(frozen=True)
class CursorPoint:
    """``C(t)``, ``C'(t)`` and ``C''(t)`` of one curve at one ``t`` (``t`` as the curve takes it: clamped or reduced)."""

    t: float
    point: np.ndarray
    first: np.ndarray
    second: np.ndarray


def cursor_point(curve: Curve, t: float) -> CursorPoint:
    """Evaluate ``curve`` and its first two derivatives at ``t`` (clamped to an open curve's domain)."""
    lo, hi = curve.domain
    tt = float(t) if curve.closed else min(max(float(t), lo), hi)
    point, first, second = curve.derivatives([tt], 2)
    return CursorPoint(tt, point[0], first[0], second[0])


#: The label's anchor: right of and above the point; the other side where that would leave the plot.
LABEL_RIGHT, LABEL_LEFT, LABEL_ABOVE, LABEL_BELOW = -0.15, 1.15, 1.1, -0.1


class PointMarker(Markers):
    """The point ``C(t)`` on the curve plot: a ring with an optional label ``C(t)``.

    The label sits right of and above the point; near the plot's right (top) edge,
    where it would be cut off, it goes to the left (below), as the weight labels do.
    """

    def __init__(self, colour=(220, 0, 0), size: float = 12.0, label: str | None = "C(t)"):
        super().__init__("o", size, brush=None, pen=cosmetic_pen(colour))
        self.setZValue(40)
        self.point = np.array([np.nan, np.nan])
        self.text = None
        if label:
            self.text = pg.TextItem(label, color=colour, anchor=(LABEL_RIGHT, LABEL_ABOVE))
            text_item(self.text).setCacheMode(QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache)  # a blit a repaint
            self.text.setParentItem(self)

    def set_point(self, point) -> None:
        """Put the ring at ``point`` (``C(t)``)."""
        self.point = np.asarray(point, dtype=float)
        self.set_positions([self.point[0]], [self.point[1]])
        if self.text is not None:
            self.text.setPos(*self.point)
            self._place_label()

    def viewTransformChanged(self):
        super().viewTransformChanged()
        self._place_label()

    def _place_label(self) -> None:
        """Flip the label to the point's left or below it where it would cross the view's right or top edge."""
        box = self.getViewBox()
        if self.text is None or box is None or not np.isfinite(self.point).all():
            return
        at = self.mapToScene(QtCore.QPointF(float(self.point[0]), float(self.point[1])))
        view = box.sceneBoundingRect()
        size = text_item(self.text).boundingRect()  # in pixels: the label ignores the view's scale
        w, h = size.width(), size.height()
        ax = LABEL_LEFT if at.x() + (1 - LABEL_RIGHT) * w > view.right() and at.x() - LABEL_LEFT * w >= view.left() else LABEL_RIGHT
        ay = LABEL_BELOW if at.y() - LABEL_ABOVE * h < view.top() and at.y() + (1 - LABEL_BELOW) * h <= view.bottom() else LABEL_ABOVE
        if (ax, ay) != tuple(self.text.anchor):
            self.text.setAnchor((ax, ay))


class DerivativeArrows(pg.ItemGroup):
    """The tangent ``C'(t)`` and the second derivative ``C''(t)`` drawn as arrows from ``C(t)``.

    The vectors are drawn as the Taylor terms over one span,
    ``h C'(t)`` and ``h^2/2 C''(t)`` (``C(t + h) ~ C(t) + h C'(t) + h^2/2 C''(t)``),
    with one ``h`` for the whole curve, the mean width of the non-empty knot
    spans, so that directions and relative sizes compare along the curve;
    :meth:`set_scale` multiplies them. Degree 1 has no second derivative to show.
    """

    def __init__(self, tangent_colour=(0, 140, 60), second_colour=(200, 0, 160), labels: bool = True):
        super().__init__()
        self.setZValue(35)
        self.scale = 1.0
        self.second_factor = 1.0  #: an extra factor for the C'' arrow only
        self._degree = 0
        self._state: CursorPoint | None = None
        self.tangent_vector = np.zeros(2)  #: what is drawn for C'(t)
        self.second_vector = np.zeros(2)  #: what is drawn for C''(t)
        self.first_scale = 1.0
        self.second_scale = 1.0
        self.show_first = True
        self.show_second = True
        self.shafts = Polylines([cosmetic_pen(tangent_colour), cosmetic_pen(second_colour)])
        self.shafts.setParentItem(self)
        self.heads, self.labels = [], []
        for colour, name in ((tangent_colour, "C'(t)"), (second_colour, "C''(t)")):
            head = pg.ArrowItem(headLen=11, tipAngle=28, tailLen=None, pen=cosmetic_pen(colour), brush=pg.mkBrush(colour))
            head.setParentItem(self)
            self.heads.append(head)
            label = pg.TextItem(name, color=colour, anchor=(-0.1, 0.5)) if labels else None
            if label is not None:
                label.setParentItem(self)
            self.labels.append(label)

    @property
    def point(self) -> np.ndarray:
        return np.zeros(2) if self._state is None else self._state.point

    @property
    def tangent(self) -> np.ndarray:
        """``C'(t)``."""
        return np.zeros(2) if self._state is None else self._state.first

    @property
    def second_derivative(self) -> np.ndarray:
        """``C''(t)``."""
        return np.zeros(2) if self._state is None else self._state.second

    @property
    def t(self) -> float | None:
        return None if self._state is None else self._state.t

    def set_scale(self, scale: float, second_factor: float | None = None) -> None:
        """Multiply both drawn vectors by ``scale`` (> 0), and the ``C''`` one also by ``second_factor`` if given."""
        values = [scale] if second_factor is None else [scale, second_factor]
        for v in values:
            if not (isinstance(v, (int, float, np.floating)) and math.isfinite(v) and v > 0):
                raise ValueError(f"the arrow scale must be a positive number, got {v!r}")
        self.scale = float(scale)
        if second_factor is not None:
            self.second_factor = float(second_factor)
        self._redraw()

    def set_shown(self, first: bool, second: bool) -> None:
        """Show or hide the tangent and the second-derivative arrow."""
        self.show_first, self.show_second = bool(first), bool(second)
        self._redraw()

    def set_curve(self, curve: Curve) -> None:
        """Take the span width ``h`` of ``curve`` (the arrows' scale)."""
        self._degree = curve.degree
        inner = np.diff(curve.knot_values_in_domain())
        h = float(np.mean(inner[inner > 0]))
        self.first_scale = h
        self.second_scale = 0.5 * h * h if curve.degree > 1 else 0.0

    def set_state(self, state: CursorPoint) -> None:
        """Draw the arrows of ``state`` (``C``, ``C'``, ``C''`` at the cursor)."""
        self._state = state
        self._redraw()

    def _redraw(self) -> None:
        state = self._state
        if state is None:
            return
        self.tangent_vector = self.scale * self.first_scale * state.first
        self.second_vector = self.scale * self.second_factor * self.second_scale * state.second
        shown = [self.show_first, self.show_second and self._degree > 1]
        for k, vector in enumerate((self.tangent_vector, self.second_vector)):
            tip = state.point + vector
            visible = shown[k] and bool(np.hypot(*vector) > 0)
            self.heads[k].setVisible(visible)
            if self.labels[k] is not None:
                self.labels[k].setVisible(visible)
            if not visible:
                self.shafts.set_line(k, [], [])
                continue
            self.shafts.set_line(k, [state.point[0], tip[0]], [state.point[1], tip[1]])
            self.heads[k].setPos(*tip)
            self.heads[k].setStyle(angle=self._screen_angle(vector))
            if self.labels[k] is not None:
                self.labels[k].setPos(*tip)
        self.shafts.finish()

    def _screen_angle(self, vector: np.ndarray) -> float:
        """The ArrowItem angle (0 points left, screen y down) for a data-space direction."""
        sx, sy = 1.0, 1.0
        box = self.getViewBox()
        if box is not None:
            px = box.viewPixelSize()  # data units per pixel
            if px[0] > 0 and px[1] > 0 and math.isfinite(px[0]) and math.isfinite(px[1]):
                sx, sy = 1.0 / px[0], 1.0 / px[1]
        phi = math.degrees(math.atan2(vector[1] * sy, vector[0] * sx))
        return 180.0 - phi

    def viewTransformChanged(self):
        # the heads are pixel-sized: their screen angle changes if the aspect ratio does
        self._redraw()
