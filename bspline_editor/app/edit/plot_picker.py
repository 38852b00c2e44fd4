"""Picking on the curve plot, as a CAD program asks "pick the end": while a pick is on, the thing under
the mouse (a curve's end, a point of the curve) is ringed as the mouse comes near it, and a left click
picks it.

A pick is started with a ``find(xy, pixel)`` rule (the plot point under the mouse and the data units a
pixel, to ``(target, (x, y))``: what would be picked and where to draw the ring, or ``None``) and an
``on_pick(target)`` callback. The rules are plain functions of the editing layer
(:func:`~bspline_editor.editing.end_picking.nearest_end`,
:func:`~bspline_editor.editing.nearest.nearest_parameter`); this module only turns mouse events into
plot points and draws the ring (``pickRing``: a small circle, a thin cosmetic pen, so the same size at
any zoom).

While a pick is on, the left button in the plot's view box belongs to it: presses, releases and
double-clicks there go no further, so a click at a curve's end (where a control point lies too) picks
the end instead of dragging the point or making another curve active. The wheel, the middle button
(pan) and the right button (zoom) work as always, and mouse moves still reach the plot (the status
bar's readouts follow them).
"""

from __future__ import annotations

from typing import Callable

import pyqtgraph as pg
from PySide6 import QtCore, QtGui

from ..plots.palette import cosmetic_pen

__all__ = ["PlotPicker", "RING_PX", "RING_COLOUR"]

#: The ring's diameter in pixels.
RING_PX = 16
#: Its colour: the join preview's dark orange.
RING_COLOUR = (200, 90, 0)
LEFT = QtCore.Qt.MouseButton.LeftButton
_EVENTS = QtCore.QEvent.Type


class PlotPicker(QtCore.QObject):
    """Picks on ``curve_view``'s plot (a :class:`~bspline_editor.app.plots.curve_view.CurveView`).

    :attr:`ring` is the highlight, :attr:`hovered` what it rings (``None`` when hidden); :attr:`active`
    whether a pick is on. ``on_miss(xy)`` (optional) is called for a click that picks nothing.
    """

    def __init__(self, curve_view, parent=None):
        super().__init__(parent)
        self.view = curve_view
        self.ring = pg.ScatterPlotItem(
            size=RING_PX, symbol="o", pen=cosmetic_pen(RING_COLOUR, 1.5), brush=QtGui.QBrush(QtCore.Qt.BrushStyle.NoBrush), pxMode=True
        )
        self.ring.setObjectName("pickRing")
        self.ring.setZValue(60)
        self.ring.hide()
        curve_view.add_item(self.ring, ignore_bounds=True)
        self.hovered = None
        self._find: Callable | None = None
        self._on_pick: Callable | None = None
        self._on_miss: Callable | None = None
        self._pressed = False
        self._viewport = curve_view.plot_widget.viewport()

    @property
    def active(self) -> bool:
        return self._find is not None

    def start(self, find: Callable, on_pick: Callable, on_miss: Callable | None = None) -> None:
        """Pick with the rule ``find`` until :meth:`stop`; each pick calls ``on_pick(target)``."""
        if not self.active:
            self._viewport.installEventFilter(self)
            self._viewport.setCursor(QtCore.Qt.CursorShape.CrossCursor)
        self._find, self._on_pick, self._on_miss = find, on_pick, on_miss
        self._pressed = False
        self._show(None)

    def stop(self) -> None:
        """End the pick: the ring goes, the left button is the plot's again."""
        if self.active:
            self._viewport.removeEventFilter(self)
            self._viewport.unsetCursor()
        self._find = self._on_pick = self._on_miss = None
        self._pressed = False
        self._show(None)

    # -- the mouse ------------------------------------------------------------------
    def plot_point(self, pos) -> tuple[float, float] | None:
        """The plot (data) point under the viewport position ``pos``, or ``None`` outside the view box."""
        scene = self.view.plot_widget.mapToScene(QtCore.QPointF(pos).toPoint())
        box = self.view.view_box
        if not box.sceneBoundingRect().contains(scene):
            return None
        p = box.mapSceneToView(scene)
        return float(p.x()), float(p.y())

    def target_at(self, pos):
        """``(target, (x, y))`` the rule finds under the viewport position ``pos``, or ``None``."""
        xy, pixel = self.plot_point(pos), self.view.pixel_size()
        if xy is None or pixel is None or self._find is None:
            return None
        return self._find(xy, pixel)

    def eventFilter(self, watched, event) -> bool:
        if watched is not self._viewport or not self.active:
            return False
        kind = event.type()
        if kind == _EVENTS.MouseMove:
            self._show(self.target_at(event.position()))
            return False
        if kind == _EVENTS.Leave:
            self._show(None)
            return False
        if kind in (_EVENTS.MouseButtonPress, _EVENTS.MouseButtonDblClick) and event.button() == LEFT:
            if self.plot_point(event.position()) is None:
                return False  # on an axis: its own drag
            self._pressed = True
            return True
        if kind == _EVENTS.MouseButtonRelease and event.button() == LEFT and self._pressed:
            self._pressed = False
            self._click(event.position())
            return True
        return False

    def _click(self, pos) -> None:
        found = self.target_at(pos)
        if found is None:
            if self._on_miss is not None:
                self._on_miss(self.plot_point(pos))
            return
        self._show(found)
        self._on_pick(found[0])

    def _show(self, found) -> None:
        if found is None:
            self.hovered = None
            self.ring.hide()
            return
        self.hovered = found[0]
        x, y = found[1]
        self.ring.setData([float(x)], [float(y)])
        self.ring.show()
