"""Bounding rectangles for items drawn in pixels on top of data: the data's box plus a margin in pixels.

A marker or a 1-px line sticks out of its data's box by a few pixels, and a
line of zero width or height has an empty box that Qt would never repaint.
:class:`PaddedBounds` keeps the data box and adds ``pad_px`` pixels on every
side, converted to data units from the current view (recomputed only when the
view's transform changes: pyqtgraph calls ``viewTransformChanged`` then).
"""

from __future__ import annotations

import math

import pyqtgraph as pg
from PySide6 import QtCore

__all__ = ["PaddedBounds"]


class PaddedBounds(pg.GraphicsObject):
    """A ``GraphicsObject`` whose ``boundingRect`` is its data box grown by ``pad_px`` pixels."""

    pad_px = 2.0

    def __init__(self):
        super().__init__()
        self._box = None  # (x0, x1, y0, y1) of the data, or None when empty
        self._padded = QtCore.QRectF()
        self._stale = False

    def set_box(self, box) -> None:
        """The data's box ``(x0, x1, y0, y1)`` (``None``: nothing to draw)."""
        if box == self._box:
            return
        self.prepareGeometryChange()
        self._box = box
        self._stale = True
        self.informViewBoundsChanged()

    def viewTransformChanged(self):
        super().viewTransformChanged()
        self.prepareGeometryChange()
        self._stale = True

    def boundingRect(self) -> QtCore.QRectF:
        if self._stale:
            self._stale = False
            self._padded = self._pad()
        return self._padded

    def pad_data(self) -> tuple[float, float]:
        """``pad_px`` pixels in data units along x and y in the current view (0 without a view)."""
        px, py = self.pixelVectors()
        dx = dy = 0.0
        if px is not None and py is not None:
            dx = self.pad_px * math.hypot(px.x(), px.y())
            dy = self.pad_px * math.hypot(py.x(), py.y())
        if not (math.isfinite(dx) and math.isfinite(dy)):
            dx = dy = 0.0
        return dx, dy

    def _pad(self) -> QtCore.QRectF:
        if self._box is None:
            return QtCore.QRectF()
        x0, x1, y0, y1 = self._box
        dx, dy = self.pad_data()
        return QtCore.QRectF(x0 - dx, y0 - dy, (x1 - x0) + 2 * dx, (y1 - y0) + 2 * dy)

    def dataBounds(self, ax, frac=1.0, orthoRange=None):
        if self._box is None:
            return None, None
        x0, x1, y0, y1 = self._box
        return (x0, x1) if ax == 0 else (y0, y1)
