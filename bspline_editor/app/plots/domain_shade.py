"""The shaded domain of the basis plot: a fill between two parameters over the
whole height of the view, with a dashed line at each end.

It draws what a fixed ``pg.LinearRegionItem`` with its two lines draws, but
pyqtgraph's region maps the view rectangle into its coordinates at every
``boundingRect`` call (the scene asks several times per repaint and per mouse
move); this item works its rectangle out once per change of the view or of
the region.
"""

from __future__ import annotations

import pyqtgraph as pg
from PySide6 import QtCore, QtGui

__all__ = ["DomainShade"]


class DomainShade(pg.GraphicsObject):
    """A vertical band ``[lo, hi]`` filled with ``brush`` (no outline), with ``pen`` lines at ``lo`` and ``hi``."""

    def __init__(self, brush, pen):
        super().__init__()
        self.brush = pg.mkBrush(brush)
        self.pen = QtGui.QPen(pen)
        self.pen.setJoinStyle(QtCore.Qt.PenJoinStyle.MiterJoin)
        self._region = (0.0, 1.0)
        self._rect: QtCore.QRectF | None = None  # the band over the view's height, in data coordinates
        self._bounds: QtCore.QRectF | None = None  # the band and a pixel or two either side (the lines)

    # -- public ---------------------------------------------------------------
    def setRegion(self, region) -> None:
        """Shade ``region = (lo, hi)`` (in either order)."""
        lo, hi = sorted((float(region[0]), float(region[1])))
        if (lo, hi) == self._region:
            return
        self.prepareGeometryChange()
        self._region = (lo, hi)
        self._rect = self._bounds = None
        self.informViewBoundsChanged()
        self.update()

    def getRegion(self) -> tuple[float, float]:
        """``(lo, hi)``, as ``pg.LinearRegionItem.getRegion`` gives it."""
        return self._region

    # -- view -------------------------------------------------------------------
    def viewRangeChanged(self):
        self.prepareGeometryChange()
        self._rect = self._bounds = None

    def viewTransformChanged(self):
        super().viewTransformChanged()
        self.prepareGeometryChange()
        self._rect = self._bounds = None

    def _band(self) -> QtCore.QRectF:
        if self._rect is None:
            view = self.viewRect()
            lo, hi = self._region
            self._rect = QtCore.QRectF() if view is None else QtCore.QRectF(lo, view.top(), hi - lo, view.height())
        return self._rect

    # -- QGraphicsItem ------------------------------------------------------------
    def boundingRect(self) -> QtCore.QRectF:
        if self._bounds is None:
            band = self._band()
            px = 0.0 if band.isNull() else (self.pixelWidth() or 0.0)  # the lines are 1 px wide
            self._bounds = band.adjusted(-2.0 * px, 0.0, 2.0 * px, 0.0)
        return self._bounds

    def shape(self) -> QtGui.QPainterPath:
        return QtGui.QPainterPath()  # never under the mouse: hover and click searches skip it

    def dataBounds(self, ax, frac=1.0, orthoRange=None):
        return self._region if ax == 0 else None

    def paint(self, painter, option, widget=None):
        band = self._band()
        if band.isNull():
            return
        painter.setPen(QtGui.QPen(QtCore.Qt.PenStyle.NoPen))
        painter.setBrush(self.brush)
        painter.drawRect(band)
        painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, False)
        painter.setPen(self.pen)
        top, bottom = band.top(), band.bottom()
        for x in self._region:
            painter.drawLine(QtCore.QPointF(x, top), QtCore.QPointF(x, bottom))
