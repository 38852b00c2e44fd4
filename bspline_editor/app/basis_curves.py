"""One graphics item that draws all basis functions, one path per colour.

Twelve ``PlotCurveItem`` cost about as much Python per repaint as drawing
the lines themselves; one item with one ``QPainterPath`` per colour halves the
repaint of a dense basis plot, and its device-coordinate cache makes a repaint
in which the functions did not change (a control-point drag) a single blit.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore, QtGui, QtWidgets

__all__ = ["BasisCurves"]


class BasisCurves(pg.GraphicsObject):
    """Draws ``len(pens)`` polylines, each broken into pieces by a connect array."""

    def __init__(self, pens):
        super().__init__()
        self.pens = list(pens)
        self._data = [(np.zeros(0), np.zeros(0))] * len(self.pens)
        self._paths = [QtGui.QPainterPath() for _ in self.pens]
        self._bounds = [None] * len(self.pens)
        self._rect = QtCore.QRectF()
        self.antialias = False
        self.setCacheMode(QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache)

    def set_colour(self, colour: int, x: np.ndarray, y: np.ndarray, connect: np.ndarray) -> None:
        """Set the points of colour ``colour``; ``connect[i]`` joins point ``i`` to ``i + 1``."""
        self._data[colour] = (x, y)
        if len(x) == 0:
            self._paths[colour] = QtGui.QPainterPath()
            self._bounds[colour] = None
        else:
            self._paths[colour] = pg.arrayToQPath(x, y, connect)
            self._bounds[colour] = (float(x.min()), float(x.max()), float(y.min()), float(y.max()))

    def finish(self) -> None:
        """Call after ``set_colour`` calls: new bounds if needed, and one repaint."""
        boxes = [b for b in self._bounds if b is not None]
        if boxes:
            b = np.array(boxes)
            rect = QtCore.QRectF(b[:, 0].min(), b[:, 2].min(), b[:, 1].max() - b[:, 0].min(), b[:, 3].max() - b[:, 2].min())
        else:
            rect = QtCore.QRectF()
        if rect != self._rect:
            self.prepareGeometryChange()
            self._rect = rect
            self.informViewBoundsChanged()
        self.update()

    def colour_data(self, colour: int):
        """``(x, y)`` of colour ``colour`` (for tests and overlays)."""
        return self._data[colour]

    # -- QGraphicsItem --------------------------------------------------------
    def boundingRect(self) -> QtCore.QRectF:
        return self._rect

    def dataBounds(self, ax, frac=1.0, orthoRange=None):
        if self._rect.isNull():
            return None, None
        if ax == 0:
            return self._rect.left(), self._rect.right()
        return self._rect.top(), self._rect.bottom()

    def paint(self, painter, option, widget=None):
        painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, self.antialias)
        for path, pen in zip(self._paths, self.pens):
            if not path.isEmpty():
                painter.setPen(pen)
                painter.drawPath(path)
