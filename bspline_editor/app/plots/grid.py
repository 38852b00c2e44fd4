"""The snapping grid of the curve plot: thin light lines at multiples of the spacing, only those in view.

Level of detail: lines closer than :data:`MIN_LINE_PX` pixels would grey the
plot out, so then only every ``k``-th line is drawn, ``k`` from 1, 2, 5, 10,
20, 50, ... (:func:`line_every`); the lines drawn stay at multiples of
``k * spacing``, so panning does not make them jump. The lines are one
``QPainterPath`` built when the view or the spacing changes, drawn with a
1-px cosmetic pen; a drag of a point or a knot changes neither, so it costs
one path stroke per repaint.
"""

from __future__ import annotations

import math

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore, QtGui

from .palette import cosmetic_pen

__all__ = ["GridLines", "MIN_LINE_PX", "grid_values", "line_every"]

#: Drawn lines are at least this many pixels apart.
MIN_LINE_PX = 6.0
GRID_COLOUR = (200, 208, 222)


def line_every(spacing: float, pixel: float, min_px: float = MIN_LINE_PX) -> int:
    """The smallest ``k`` of 1, 2, 5, 10, 20, 50, ... with ``k * spacing`` at least ``min_px`` pixels of size ``pixel``."""
    if not (spacing > 0 and pixel > 0):
        return 1
    ratio = min_px * pixel / spacing
    if ratio <= 1:
        return 1
    decade = 10.0 ** math.floor(math.log10(ratio))
    for m in (1, 2, 5, 10):
        if m * decade >= ratio:
            return int(round(m * decade))
    return int(round(10 * decade))


def grid_values(lo: float, hi: float, step: float) -> np.ndarray:
    """The multiples of ``step`` in ``[lo, hi]``."""
    first, last = math.ceil(lo / step), math.floor(hi / step)
    if last < first:
        return np.zeros(0)
    return np.arange(first, last + 1, dtype=float) * step


class GridLines(pg.GraphicsObject):
    """Vertical and horizontal lines at the multiples of ``spacing`` that are in the plot's view."""

    def __init__(self, spacing: float = 1.0):
        super().__init__()
        self.pen = cosmetic_pen(GRID_COLOUR)
        self.spacing = float(spacing)
        self.every = 1  #: the level of detail: every k-th line is drawn
        self._path = QtGui.QPainterPath()
        self._rect = QtCore.QRectF()
        self.x_values = self.y_values = np.zeros(0)

    def set_spacing(self, spacing: float) -> None:
        self.spacing = float(spacing)
        self._rebuild()

    def viewRangeChanged(self):
        self._rebuild()

    def itemChange(self, change, value):
        result = super().itemChange(change, value)
        if change == self.GraphicsItemChange.ItemVisibleHasChanged and self.isVisible():
            self._rebuild()  # hidden, it followed no view change
        return result

    def _rebuild(self) -> None:
        box = self.getViewBox()
        if box is None or not self.isVisible():
            return
        (x0, x1), (y0, y1) = box.viewRange()
        px, py = box.viewPixelSize()
        if not all(math.isfinite(v) for v in (x0, x1, y0, y1, px, py)) or px <= 0 or py <= 0:
            return
        self.every = line_every(self.spacing, max(px, py))
        step = self.every * self.spacing
        xs, ys = grid_values(x0, x1, step), grid_values(y0, y1, step)
        self.x_values, self.y_values = xs, ys
        # each line is two points joined; the connect array breaks the path between lines
        lx = np.concatenate([np.repeat(xs, 2), np.tile([x0, x1], len(ys))])
        ly = np.concatenate([np.tile([y0, y1], len(xs)), np.repeat(ys, 2)])
        connect = np.tile([True, False], len(xs) + len(ys))
        self.prepareGeometryChange()
        self._path = pg.arrayToQPath(lx, ly, connect) if len(lx) else QtGui.QPainterPath()
        self._rect = QtCore.QRectF(x0, y0, x1 - x0, y1 - y0)
        self.update()

    def boundingRect(self) -> QtCore.QRectF:
        return self._rect

    def shape(self) -> QtGui.QPainterPath:
        return QtGui.QPainterPath()  # never under the mouse

    def dataBounds(self, ax, frac=1.0, orthoRange=None):
        return None, None  # the grid never widens an auto range

    def paint(self, painter, option, widget=None):
        if self._path.isEmpty():
            return
        painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, False)
        painter.setPen(self.pen)
        painter.drawPath(self._path)
