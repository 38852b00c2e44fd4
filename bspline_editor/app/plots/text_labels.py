"""Our own label item: many short texts beside data positions, painted in one pass.

Forty ``pg.TextItem``s cost a drag about 3 ms a step at the 95th percentile
(measured: each is a Python ``boundingRect`` and ``updateTransform`` the scene
calls several times a paint). :class:`TextLabels` is one item, as :class:`.markers.Markers`
is for symbols: the texts are drawn once, with their light background, into one
pixmap (an atlas, made again only when the texts change), and a paint is one
``QPainter.drawPixmapFragments`` call that puts each label at its device
position, offset by a fixed number of pixels from its point, so a label keeps its
size at any zoom. A label that would run off the plot's right or bottom edge goes
to the other side of its point (:func:`placed`), so the circle's bottom labels are
read whole. A vector device (the SVG export) gets real text. Moving a label is one
array assignment.
"""

from __future__ import annotations

import numpy as np
import shiboken6
from PySide6 import QtCore, QtGui, QtWidgets

from .bounds import PaddedBounds

__all__ = ["TextLabels", "placed"]

_VECTOR_ENGINES = (QtGui.QPaintEngine.Type.SVG, QtGui.QPaintEngine.Type.Pdf, QtGui.QPaintEngine.Type.Picture)
#: Device coordinates are clipped to this range before Qt sees them (Qt misbehaves beyond).
_DEVICE_LIMIT = 2.0**30


def placed(x, y, w, h, offset, clip=None):
    """Top-left corners of labels ``w x h`` for points ``(x, y)``, all in device pixels.

    A label sits ``offset = (ox, oy)`` right of and below its point; where it would
    cross the right (bottom) edge of ``clip = (x0, y0, x1, y1)`` and fits on the
    other side, it sits as far left of (above) the point instead.
    """
    ox, oy = offset
    left, top = x + ox, y + oy
    if clip is not None:
        x0, y0, x1, y1 = clip
        left = np.where((left + w > x1) & (x - ox - w >= x0), x - ox - w, left)
        top = np.where((top + h > y1) & (y - oy - h >= y0), y - oy - h, top)
    return left, top


class TextLabels(PaddedBounds):
    """Labels ``texts[k]`` at data positions ``(x[k], y[k])``, the text's top-left ``offset_px`` from its point."""

    def __init__(self, colour=(30, 30, 30), offset_px=(9.0, 1.0), background=(255, 255, 255, 190), pad_px: float = 90.0):
        super().__init__()
        self.colour = QtGui.QColor(*colour)
        self.background = QtGui.QColor(*background)
        self.offset = (float(offset_px[0]), float(offset_px[1]))
        self.pad_px = float(pad_px)  # a label reaches this far from its point (its text's width and more)
        self.font = QtWidgets.QApplication.font()
        self._x = np.zeros(0)
        self._y = np.zeros(0)
        self.texts: list[str] = []
        self._atlas = None  # (device pixel ratio, pixmap, (m, 4) source rectangles in device pixels)

    # -- data ---------------------------------------------------------------
    def set_labels(self, x, y, texts) -> None:
        """Show ``texts[k]`` beside ``(x[k], y[k])`` (any number of labels; none hides them all)."""
        self._x = np.array(x, dtype=float).reshape(-1)
        self._y = np.array(y, dtype=float).reshape(-1)
        self.texts = [str(t) for t in texts]
        if not (self._x.shape == self._y.shape == (len(self.texts),)):
            raise ValueError(f"need one x and one y per text, got {self._x.size}, {self._y.size} and {len(self.texts)}")
        if self._atlas is not None and self._atlas[3] != self.texts:
            self._atlas = None
        self._update_box()

    def move(self, slots, x, y) -> None:
        """Move labels ``slots`` to ``(x, y)`` (their texts stay)."""
        self._x[slots] = x
        self._y[slots] = y
        self._update_box()

    def positions(self) -> np.ndarray:
        """The labels' data positions, shape ``(m, 2)``."""
        return np.column_stack([self._x, self._y])

    def __len__(self) -> int:
        return len(self.texts)

    def _update_box(self) -> None:
        if self._x.size:
            self.set_box((float(self._x.min()), float(self._x.max()), float(self._y.min()), float(self._y.max())))
        else:
            self.set_box(None)
        self.update()

    # -- drawing --------------------------------------------------------------
    def _atlas_for(self, dpr: float):
        """The pixmap of all the texts, one under the other, and where each is in it (device pixels)."""
        if self._atlas is None or self._atlas[0] != dpr:
            metrics = QtGui.QFontMetricsF(self.font)
            sizes = [(metrics.horizontalAdvance(t) + 4.0, metrics.height() + 2.0) for t in self.texts]
            width = max(w for w, _ in sizes)
            tops = np.cumsum([0.0] + [np.ceil(h) for _, h in sizes])
            image = QtGui.QImage(int(np.ceil(width * dpr)), int(tops[-1] * dpr), QtGui.QImage.Format.Format_ARGB32_Premultiplied)
            image.setDevicePixelRatio(dpr)
            image.fill(QtCore.Qt.GlobalColor.transparent)
            painter = QtGui.QPainter(image)
            for text, (w, h), top in zip(self.texts, sizes, tops.tolist()):
                self._draw_text(painter, QtCore.QPointF(0.0, top), text, w, h, metrics.ascent())
            painter.end()
            source = np.array([(0.0, top, w, h) for (w, h), top in zip(sizes, tops.tolist())]) * dpr
            self._atlas = (dpr, QtGui.QPixmap.fromImage(image), source, list(self.texts))
        return self._atlas

    def _draw_text(self, painter, at: QtCore.QPointF, text: str, w: float, h: float, ascent: float) -> None:
        painter.setRenderHint(QtGui.QPainter.RenderHint.TextAntialiasing, True)
        painter.fillRect(QtCore.QRectF(at.x(), at.y(), w, h), self.background)
        painter.setFont(self.font)
        painter.setPen(self.colour)
        painter.drawText(QtCore.QPointF(at.x() + 2.0, at.y() + 1.0 + ascent), text)

    def paint(self, painter, option, widget=None):
        if not self.texts:
            return
        tr = painter.transform()
        px = np.clip(tr.m11() * self._x + tr.m21() * self._y + tr.m31(), -_DEVICE_LIMIT, _DEVICE_LIMIT)
        py = np.clip(tr.m12() * self._x + tr.m22() * self._y + tr.m32(), -_DEVICE_LIMIT, _DEVICE_LIMIT)
        painter.save()
        painter.resetTransform()
        clip = None
        if painter.hasClipping():  # the view box's rectangle, in device pixels now
            r = painter.clipBoundingRect()
            clip = (r.left(), r.top(), r.right(), r.bottom())
        engine = painter.paintEngine()
        if engine is not None and engine.type() in _VECTOR_ENGINES:
            metrics = QtGui.QFontMetricsF(self.font)
            w = np.array([metrics.horizontalAdvance(text) + 4.0 for text in self.texts])
            h = metrics.height() + 2.0
            dx, dy = placed(px, py, w, h, self.offset, clip)
            for x, y, text, width in zip(dx.tolist(), dy.tolist(), self.texts, w.tolist()):
                self._draw_text(painter, QtCore.QPointF(x, y), text, width, h, metrics.ascent())
        else:
            dpr = float(widget.devicePixelRatioF()) if widget is not None else 1.0
            _, pixmap, source, _ = self._atlas_for(dpr)
            dx, dy = placed(px, py, source[:, 2] / dpr, source[:, 3] / dpr, self.offset, clip)
            n = len(self.texts)
            fragments = np.empty((n, 10))  # QPainter::PixmapFragment: x, y (the centre), sx, sy, sw, sh, scales, rotation, opacity
            fragments[:, 0] = dx + 0.5 * source[:, 2] / dpr
            fragments[:, 1] = dy + 0.5 * source[:, 3] / dpr
            fragments[:, 2:6] = source
            fragments[:, 6:10] = (1.0 / dpr, 1.0 / dpr, 0.0, 1.0)
            first = shiboken6.wrapInstance(fragments.ctypes.data, QtGui.QPainter.PixmapFragment)
            painter.drawPixmapFragments(first, n, pixmap)
        painter.restore()

    def shape(self) -> QtGui.QPainterPath:
        return QtGui.QPainterPath()  # never under the mouse: hover and click searches skip it
