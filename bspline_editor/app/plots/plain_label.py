"""One short label that changes at every mouse move: the dragged knot's ``t₅ = 3.42``.

A ``pg.TextItem`` lays its text out in a ``QTextDocument`` at each ``setText``
(``QGraphicsTextItem.setPlainText``: about 0.2 ms a knot-drag step, measured)
and maps its transform anew at each paint. :class:`PlainLabel` measures the
text with ``QFontMetricsF`` and paints it with one ``drawText`` on a light
background. It lives in the view box's own pixel coordinates (a child of the
``ViewBox``, clipped by it, not of its data group), so its size on screen is
fixed and Qt's scene index sees its true box; :meth:`PlainLabel.set_data_pos`
maps the data point to those pixels, again when the view moves. ``anchor``
places the text box around the point as ``pg.TextItem``'s anchor does
(``(0.5, 1.2)``: centred, just above).
"""

from __future__ import annotations

import pyqtgraph as pg
from PySide6 import QtCore, QtGui, QtWidgets

__all__ = ["PlainLabel"]

#: Space between the text and the edge of its background, in pixels.
_PAD = 2.0


class PlainLabel(pg.GraphicsObject):
    """A label ``text`` at its position (data coordinates), ``anchor`` fractions of its box from the point."""

    def __init__(self, view_box: pg.ViewBox, text: str = "", colour=(0, 0, 0), anchor=(0.5, 1.2), fill=(255, 255, 255, 220)):
        super().__init__(view_box)
        self.view_box = view_box
        self._data_pos = QtCore.QPointF()
        view_box.sigTransformChanged.connect(self._place)
        self.colour = QtGui.QColor(*colour)
        self.fill = QtGui.QColor(*fill)
        self.anchor = (float(anchor[0]), float(anchor[1]))
        self.font = QtWidgets.QApplication.font()
        self._metrics = QtGui.QFontMetricsF(self.font)
        self._text = ""
        self._box = QtCore.QRectF()
        self.setText(text)

    def data_pos(self) -> tuple[float, float]:
        """The data point the label is at."""
        return self._data_pos.x(), self._data_pos.y()

    def set_data_pos(self, x: float, y: float) -> None:
        """Put the label's point at data ``(x, y)``."""
        self._data_pos = QtCore.QPointF(float(x), float(y))
        self._place()

    def _place(self, *_) -> None:
        self.setPos(self.view_box.mapFromView(self._data_pos))

    def text(self) -> str:
        return self._text

    def setText(self, text: str) -> None:
        """Show ``text``; the box is measured again only when its size changes."""
        text = str(text)
        if text == self._text:
            return
        self._text = text
        width = self._metrics.horizontalAdvance(text) + 2 * _PAD
        height = self._metrics.height() + 2 * _PAD
        box = QtCore.QRectF(-self.anchor[0] * width, -self.anchor[1] * height, width, height)
        if box != self._box:
            self.prepareGeometryChange()
            self._box = box
        self.update()

    def boundingRect(self) -> QtCore.QRectF:
        return QtCore.QRectF(self._box)

    def paint(self, painter, option=None, widget=None) -> None:
        if not self._text:
            return
        painter.fillRect(self._box, self.fill)
        painter.setFont(self.font)
        painter.setPen(self.colour)
        painter.drawText(self._box, QtCore.Qt.AlignmentFlag.AlignCenter, self._text)
