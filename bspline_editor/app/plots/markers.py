"""Our own marker item: symbols of a fixed size in pixels at data positions, optionally dragged.

The red knot dots, the black control-point pentagons, the red knot markers
on the curve, selection rings: all are :class:`Markers`. The symbol is drawn
once into a pixmap, and all markers are painted with one
``QPainter.drawPixmapFragments`` call from a numpy array of device positions
(1000 markers repaint in well under a millisecond); a vector device (the SVG
export) gets each symbol as a path instead. Moving markers is one array
assignment: no per-marker objects, no re-styling.

With ``draggable=True`` the item handles ``mouseDragEvent`` the way pyqtgraph's
``TargetItem`` does: at the start of a drag it picks the marker nearest the
press within a few pixels (the top one of overlapping markers) and then reports
every move in data coordinates. It changes nothing itself: the view turns the
reports into a gesture (:mod:`bspline_editor.editing.gestures`) and redraws
from the document.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
import shiboken6
from PySide6 import QtCore, QtGui

from .bounds import PaddedBounds

__all__ = ["Markers", "VECTOR_ENGINES", "symbol_path"]

#: Device coordinates are clipped to this range before Qt sees them (Qt misbehaves beyond).
_DEVICE_LIMIT = 2.0**30
#: Paint engines of vector devices (the SVG export): they get each symbol as a path.
VECTOR_ENGINES = (QtGui.QPaintEngine.Type.SVG, QtGui.QPaintEngine.Type.Pdf, QtGui.QPaintEngine.Type.Picture)


def symbol_path(symbol: str, size: float) -> QtGui.QPainterPath:
    """The outline of ``symbol`` (``"o"`` circle, ``"p"`` pentagon, ``"s"`` square), ``size`` pixels across, centred at 0."""
    path = QtGui.QPainterPath()
    r = size / 2.0
    if symbol == "o":
        path.addEllipse(QtCore.QPointF(0.0, 0.0), r, r)
    elif symbol == "s":
        path.addRect(QtCore.QRectF(-r, -r, size, size))
    elif symbol == "p":
        a = np.pi / 2 + 2 * np.pi * np.arange(5) / 5
        points = [QtCore.QPointF(r * np.cos(v), -r * np.sin(v)) for v in a]
        path.addPolygon(QtGui.QPolygonF(points))
        path.closeSubpath()
    else:
        raise ValueError(f"unknown marker symbol {symbol!r} (use 'o', 'p' or 's')")
    return path


class Markers(PaddedBounds):
    """Markers of one style. Signals (``index`` into the positions, ``x, y`` data coordinates):
    ``dragStarted(index, x, y)`` with the press position, ``dragMoved(index, x, y)``
    for every mouse move (a ``horizontal_only`` item reports the press's ``y``),
    ``dragFinished(index)`` on release. While a signal of a drag is emitted,
    ``drag_modifiers`` holds the keyboard modifiers of the mouse event it reports
    (Shift, Ctrl, ...).
    """

    dragStarted = QtCore.Signal(int, float, float)
    dragMoved = QtCore.Signal(int, float, float)
    dragFinished = QtCore.Signal(int)

    def __init__(
        self,
        symbol: str = "o",
        size: float = 8.0,
        brush=None,
        pen=None,
        draggable: bool = False,
        horizontal_only: bool = False,
        pick_radius_px: float = 8.0,
    ):
        super().__init__()
        self.draggable = bool(draggable)
        self.horizontal_only = bool(horizontal_only)
        self.pick_radius_px = float(pick_radius_px)
        self.pickable: np.ndarray | None = None  #: optional boolean mask: markers that may be dragged
        self.dragging: int | None = None
        self.drag_modifiers = QtCore.Qt.KeyboardModifier.NoModifier
        self._press_y = 0.0
        self._hovering = False
        self._x = np.zeros(0)
        self._y = np.zeros(0)
        self._pixmaps: dict[float, QtGui.QPixmap] = {}
        self._fragments = None  # (key, fragments) of the last paint on screen: a repaint of the same state reuses them
        self.set_style(symbol, size, brush, pen)

    # -- style --------------------------------------------------------------
    def set_style(self, symbol=None, size=None, brush=None, pen=None) -> None:
        """Change the symbol, its size in pixels, its fill (``None``: none) or outline (``None``: none)."""
        if symbol is not None:
            self.symbol = symbol
        if size is not None:
            self.size = float(size)
        self.brush = pg.mkBrush(brush) if brush is not None else QtGui.QBrush(QtCore.Qt.BrushStyle.NoBrush)
        self.pen = pg.mkPen(pen) if pen is not None else QtGui.QPen(QtCore.Qt.PenStyle.NoPen)
        self.pen.setCosmetic(True)
        self._path = symbol_path(self.symbol, self.size)
        self._pixmaps.clear()
        self._fragments = None
        self.pad_px = self.size / 2.0 + 2.0
        self._stale = True
        self.update()

    def _pixmap(self, dpr: float) -> QtGui.QPixmap:
        pixmap = self._pixmaps.get(dpr)
        if pixmap is None:
            side = int(np.ceil((self.size + self.pen.widthF() + 3) * dpr))
            image = QtGui.QImage(side, side, QtGui.QImage.Format.Format_ARGB32_Premultiplied)
            image.fill(QtCore.Qt.GlobalColor.transparent)
            painter = QtGui.QPainter(image)
            painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, True)
            painter.translate(side / 2.0, side / 2.0)
            painter.scale(dpr, dpr)
            painter.setPen(self.pen)
            painter.setBrush(self.brush)
            painter.drawPath(self._path)
            painter.end()
            pixmap = QtGui.QPixmap.fromImage(image)
            self._pixmaps[dpr] = pixmap
        return pixmap

    # -- data ---------------------------------------------------------------
    def set_positions(self, x, y) -> None:
        """Put the markers at ``(x[i], y[i])`` (any number of them)."""
        self._x = np.array(x, dtype=float).reshape(-1)
        self._y = np.array(y, dtype=float).reshape(-1)
        if self._x.shape != self._y.shape:
            raise ValueError(f"x and y must have the same length, got {self._x.size} and {self._y.size}")
        if self._x.size:
            self.set_box((float(self._x.min()), float(self._x.max()), float(self._y.min()), float(self._y.max())))
        else:
            self.set_box(None)
        self._fragments = None
        self.update()

    def positions(self) -> np.ndarray:
        """The markers' data positions, shape ``(m, 2)``."""
        return np.column_stack([self._x, self._y])

    def getData(self):
        """``(x, y)`` of the markers, as pyqtgraph's scatter item has it."""
        return self._x, self._y

    def __len__(self) -> int:
        return int(self._x.size)

    # -- drawing --------------------------------------------------------------
    def paint(self, painter, option, widget=None):
        if self._x.size == 0:
            return
        tr = painter.transform()
        engine = painter.paintEngine()
        vector = engine is not None and engine.type() in VECTOR_ENGINES
        if widget is not None and not vector:
            self._paint_fragments(painter, tr, widget)
            return
        dx = tr.m11() * self._x + tr.m21() * self._y + tr.m31()
        dy = tr.m12() * self._x + tr.m22() * self._y + tr.m32()
        dx = np.clip(dx, -_DEVICE_LIMIT, _DEVICE_LIMIT)
        dy = np.clip(dy, -_DEVICE_LIMIT, _DEVICE_LIMIT)
        painter.save()
        painter.resetTransform()
        if vector:
            painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, True)
            painter.setPen(self.pen)
            painter.setBrush(self.brush)
            for x, y in zip(dx.tolist(), dy.tolist()):
                painter.drawPath(self._path.translated(x, y))
        else:
            self._draw_fragments(painter, self._fragment_array(dx, dy, 1.0), 1.0)
        painter.restore()

    def _paint_fragments(self, painter, tr, widget) -> None:
        """On screen: only the markers in the widget (and a margin); the same markers, transform and widget
        size as the last paint reuse its fragments (e.g. the control points while a knot is dragged)."""
        dpr = float(widget.devicePixelRatioF())
        key = (tr.m11(), tr.m12(), tr.m21(), tr.m22(), tr.m31(), tr.m32(), widget.width(), widget.height(), dpr)
        cached = self._fragments
        if cached is not None and cached[0] == key:
            fragments = cached[1]
        else:
            dx = tr.m11() * self._x + tr.m21() * self._y + tr.m31()
            dy = tr.m12() * self._x + tr.m22() * self._y + tr.m32()
            seen = self._on_screen(dx, dy, widget.width(), widget.height(), dpr)
            if seen is not None:
                dx, dy = dx[seen], dy[seen]
            fragments = self._fragment_array(dx, dy, dpr)
            self._fragments = (key, fragments)
        if len(fragments) == 0:
            return
        painter.save()
        painter.resetTransform()
        self._draw_fragments(painter, fragments, dpr)
        painter.restore()

    def _on_screen(self, dx, dy, width: int, height: int, dpr: float) -> np.ndarray | None:
        """Which markers at device positions ``(dx, dy)`` to draw in a widget ``width`` by ``height``: those in it
        and a margin, as indices (``None``: all)."""
        margin = self.size
        seen = (dx > -margin) & (dx < width + margin) & (dy > -margin) & (dy < height + margin)
        return None if seen.all() else np.flatnonzero(seen)

    def _fragment_array(self, dx, dy, dpr: float) -> np.ndarray:
        """``QPainter::PixmapFragment``s: x, y, sx, sy, sw, sh, scaleX, scaleY, rotation, opacity."""
        side = float(self._pixmap(dpr).width())
        fragments = np.empty((dx.size, 10))
        fragments[:, 0] = dx
        fragments[:, 1] = dy
        fragments[:, 2:6] = (0.0, 0.0, side, side)
        fragments[:, 6:10] = (1.0 / dpr, 1.0 / dpr, 0.0, 1.0)
        return fragments

    def _draw_fragments(self, painter, fragments: np.ndarray, dpr: float) -> None:
        first = shiboken6.wrapInstance(fragments.ctypes.data, QtGui.QPainter.PixmapFragment)
        painter.drawPixmapFragments(first, len(fragments), self._pixmap(dpr))

    def shape(self) -> QtGui.QPainterPath:
        if self.draggable:
            return super().shape()
        return QtGui.QPainterPath()  # never under the mouse: hover and click searches skip it

    # -- picking ------------------------------------------------------------
    def marker_near(self, scene_pos: QtCore.QPointF) -> int | None:
        """Index of the pickable marker nearest ``scene_pos`` within the pick radius, or ``None``.

        Of markers at the same distance the last (drawn on top) wins.
        """
        if self._x.size == 0:
            return None
        tr = self.sceneTransform()
        sx = tr.m11() * self._x + tr.m21() * self._y + tr.m31()
        sy = tr.m12() * self._x + tr.m22() * self._y + tr.m32()
        dist = np.hypot(sx - scene_pos.x(), sy - scene_pos.y())
        if self.pickable is not None and len(self.pickable) == len(dist):
            dist = np.where(self.pickable, dist, np.inf)
        index = len(dist) - 1 - int(np.argmin(dist[::-1]))
        return index if dist[index] <= self.pick_radius_px else None

    def scene_position(self, index: int) -> QtCore.QPointF:
        """Where marker ``index`` is drawn, in scene coordinates."""
        return self.mapToScene(QtCore.QPointF(float(self._x[index]), float(self._y[index])))

    # -- mouse --------------------------------------------------------------
    def mouseDragEvent(self, ev):
        if not self.draggable or ev.button() != QtCore.Qt.MouseButton.LeftButton:
            ev.ignore()
            return
        self.drag_modifiers = ev.modifiers()
        if ev.isStart():
            index = self.marker_near(ev.buttonDownScenePos())
            if index is None:
                ev.ignore()
                return
            self.dragging = index
            press = ev.buttonDownPos()
            self._press_y = press.y()
            self.dragStarted.emit(index, press.x(), press.y())
        if self.dragging is None:
            ev.ignore()
            return
        ev.accept()  # all of a drag we started, cancelled or not: the view box does not pan
        index = self.dragging
        pos = ev.pos()
        self.dragMoved.emit(index, pos.x(), self._press_y if self.horizontal_only else pos.y())
        if ev.isFinish():
            self.dragging = None
            self.dragFinished.emit(index)

    def hoverEvent(self, ev):
        if not self.draggable or (not ev.isExit() and ev.buttons()):
            return  # mid-drag: nothing to decide, keep the cursor as it is
        # claim left-button drags near a marker, so that the view box does not pan
        # instead, and show by the cursor that the marker can be moved (and how)
        near = not ev.isExit() and self.marker_near(ev.scenePos()) is not None
        if near:
            ev.acceptDrags(QtCore.Qt.MouseButton.LeftButton)
        if near != self._hovering:
            self._hovering = near
            if near:
                shape = QtCore.Qt.CursorShape.SizeHorCursor if self.horizontal_only else QtCore.Qt.CursorShape.OpenHandCursor
                self.setCursor(shape)
            else:
                self.unsetCursor()
