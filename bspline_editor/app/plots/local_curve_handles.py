"""The handles of a blending spline's local curves at their knot points: move, turn or scale a local curve.

Local curve ``c_j`` has a handle at the blend's point ``c(t_j)`` (where the blend takes ``c_j``'s
position and derivatives), drawn in the local curve's colour with a thin pen, a fixed size in
pixels whatever the zoom, in three parts, like the handles of a drawing program:

* an open square round the knot point: drag it by its outline to **move** the whole local curve
  (inside it, a control point on the knot point, often a neighbour's end point, stays reachable);
* a small circle at the end of an arm along the tangent ``c'(t_j)``: drag it round
  to **turn** the local curve about the knot point (the arm follows the mouse);
* a small diamond on a shorter arm along the normal: drag it away from or towards
  the knot point to **scale** the local curve about it.

All handles are one item, :class:`LocalCurveHandles`, as :class:`~.markers.Markers` draws all
points: a thousand separate items would cost Qt a walk over all of them at every repaint and
pyqtgraph's hover search a test of each one near the mouse at every move. On screen a paint is
one ``drawLines`` of the arms per colour and one ``drawPixmapFragments`` of every square, circle
and diamond from a small atlas of the glyphs (one row per colour, a thin and a bold column per
part); a vector device (the SVG export) gets each part as a path. The item keeps its own drag
state as pyqtgraph's ``TargetItem`` does: at the press it picks the part nearest the mouse of
all handles, unless a local control point is nearer the press (``competitor``), else the press
goes on to the items below and the view box. Then it reports the drag in data coordinates by its
signals ``dragStarted(j, kind, x, y)``, ``dragMoved(j, x, y)`` and ``dragFinished(j)`` (``kind``
one of ``"move"``, ``"turn"``, ``"scale"``). It changes nothing itself: the view makes a
:class:`~bspline_editor.editing.erbs_drag.LocalCurveDrag` of the reports.
"""

from __future__ import annotations

import math

import numpy as np
import pyqtgraph as pg
import shiboken6
from PySide6 import QtCore, QtGui

from .bounds import PaddedBounds
from .markers import VECTOR_ENGINES

__all__ = ["KINDS", "LocalCurveHandles", "TIP"]

#: The arms' lengths (pixels) and the parts' size and pick radius.
TURN_ARM, SCALE_ARM, SIZE, PICK = 30.0, 20.0, 7.0, 6.0
#: Half the side of the open square round the knot point (pixels): it is grabbed on its outline.
FRAME = 7.0
#: The parts, in the order a tie between two parts of one handle is decided, and their cursors.
KINDS = ("turn", "scale", "move")
#: The tooltip over a handle's part.
TIP = ("Local curve at its knot point: drag the square to move the whole local curve, the circle to turn it "
       "about the knot point, the diamond to scale it about the knot point (one undo step each; Esc cancels)")  # fmt: skip
_CURSORS = {
    "move": QtCore.Qt.CursorShape.SizeAllCursor,
    "turn": QtCore.Qt.CursorShape.CrossCursor,
    "scale": QtCore.Qt.CursorShape.SizeFDiagCursor,
}
_DRAWN = ("move", "turn", "scale")  # the order the parts of one handle are painted in
_CELL = 2 * FRAME + 5.0  # an atlas cell (pixels): the square with a bold pen and a margin


class LocalCurveHandles(PaddedBounds):
    """The handles of the local curves (module docstring), handle ``j`` in ``colours[j % len(colours)]``;
    :meth:`set_handles` places all of them, :meth:`move_handles` a few."""

    dragStarted = QtCore.Signal(int, str, float, float)
    dragMoved = QtCore.Signal(int, float, float)
    dragFinished = QtCore.Signal(int)

    def __init__(self, colours):
        super().__init__()
        self.pens = [pg.mkPen(c, width=1.0) for c in colours]
        for pen in self.pens:
            pen.setCosmetic(True)
        self.fill = pg.mkBrush(255, 255, 255, 200)
        self.pad_px = TURN_ARM + PICK + 2.0
        self.dragging: tuple[int, str] | None = None  #: ``(j, kind)`` of the part dragged
        self.hovered: tuple[int, str] | None = None  #: ``(j, kind)`` of the part under the mouse
        #: ``competitor(scene_pos)``: how far (pixels) the nearest item that a press there could also take is;
        #: a handle takes the press only when one of its parts is nearer
        self.competitor = None
        self._xy = np.zeros((0, 2))  # the knot points (data)
        self._direction = np.zeros((0, 2))  # the tangents on the screen (y down), unit
        self._atlas: dict[float, QtGui.QPixmap] = {}
        self._drawn = None  # (key, lines per colour, fragments) of the last paint on screen

    def __len__(self) -> int:
        return len(self._xy)

    # -- placement ------------------------------------------------------------
    def set_handles(self, points, tangents) -> None:
        """One handle at each data point ``points[j]``, its turning arm along the data direction ``tangents[j]``
        (the view has aspect 1)."""
        self._xy = np.array(points, dtype=float).reshape(-1, 2)
        self._direction = _screen_directions(np.asarray(tangents, dtype=float).reshape(-1, 2))
        self._changed(None)

    def move_handles(self, which, points, tangents) -> None:
        """Place handles ``which`` (indices) again at ``points``, along ``tangents``; only their region is repainted."""
        which = np.asarray(which, dtype=int)
        before = self._xy[which].copy()
        self._xy[which] = points
        self._direction[which] = _screen_directions(np.asarray(tangents, dtype=float).reshape(-1, 2))
        self._changed(np.vstack([before, self._xy[which]]))

    def _changed(self, region) -> None:
        """The handles changed; repaint around the data points ``region`` (``None``: everywhere)."""
        self._drawn = None
        if len(self._xy):
            lo, hi = self._xy.min(axis=0), self._xy.max(axis=0)
            self.set_box((float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1])))
        else:
            self.set_box(None)
        if region is None or not np.isfinite(region).all():
            self.update()
            return
        dx, dy = self.pad_data()
        (x0, y0), (x1, y1) = region.min(axis=0), region.max(axis=0)
        self.update(QtCore.QRectF(x0 - dx, y0 - dy, x1 - x0 + 2 * dx, y1 - y0 + 2 * dy))

    def _update_handle(self, j: int) -> None:
        if 0 <= j < len(self._xy):
            self._changed(self._xy[j : j + 1])

    # -- geometry (pixels, the screen's y down) -------------------------------
    def _offsets(self, direction: np.ndarray) -> dict[str, np.ndarray]:
        """Where each part of the handles along ``direction`` (``(m, 2)``) lies, in pixels from the knot point."""
        dx, dy = direction[:, 0], direction[:, 1]
        return {
            "move": np.zeros_like(direction),
            "turn": TURN_ARM * direction,
            "scale": SCALE_ARM * np.column_stack([dy, -dx]),  # a quarter turn anticlockwise on the screen
        }

    def _scene_centres(self) -> np.ndarray:
        tr = self.sceneTransform()
        x, y = self._xy[:, 0], self._xy[:, 1]
        return np.column_stack([tr.m11() * x + tr.m21() * y + tr.m31(), tr.m12() * x + tr.m22() * y + tr.m32()])

    def scene_position(self, j: int, kind: str) -> QtCore.QPointF:
        """Where part ``kind`` of handle ``j`` is drawn, in scene coordinates (the plot's scene is in pixels)."""
        centre = self.mapToScene(QtCore.QPointF(*self._xy[j]))
        offset = self._offsets(self._direction[j : j + 1])[kind][0]
        return centre + QtCore.QPointF(*offset)

    def grab_position(self, j: int, kind: str) -> QtCore.QPointF:
        """A scene position that grabs part ``kind`` of handle ``j`` (the square on its outline, across from the arms)."""
        if kind != "move":
            return self.scene_position(j, kind)
        dx, dy = self._direction[j]
        return self.scene_position(j, "move") + QtCore.QPointF(-FRAME * dx, -FRAME * dy) / max(abs(dx), abs(dy))

    def part_at(self, scene_pos: QtCore.QPointF) -> tuple[int, str] | None:
        """``(j, kind)`` of the part nearest ``scene_pos`` of all handles, or ``None``: a satellite within
        :data:`PICK` pixels of its centre, the square within ``PICK / 2`` of its outline or anywhere inside (of
        two handles at the same distance the later, drawn on top). ``None`` also when ``competitor(scene_pos)``
        (the nearest control point's distance) is smaller, so that a control point on the knot point is taken at
        its centre, the square by its outline."""
        if len(self._xy) == 0:
            return None
        centres = self._scene_centres() - (scene_pos.x(), scene_pos.y())
        offsets = self._offsets(self._direction)
        distance = np.empty((len(centres), len(KINDS)))
        for column, kind in enumerate(KINDS):
            d = centres + offsets[kind]
            if kind == "move":
                edge = np.abs(d).max(axis=1)
                distance[:, column] = np.where(edge <= FRAME + PICK / 2, np.abs(edge - FRAME), np.inf)
            else:
                r = np.hypot(d[:, 0], d[:, 1])
                distance[:, column] = np.where(r <= PICK, r, np.inf)
        distance[~np.isfinite(centres).all(axis=1)] = np.inf
        flat = distance[::-1].reshape(-1)  # the last handle first: it is on top
        best = int(np.argmin(flat))
        if not np.isfinite(flat[best]):
            return None
        j = len(distance) - 1 - best // len(KINDS)
        if self.competitor is not None and self.competitor(scene_pos) < flat[best]:
            return None
        return j, KINDS[best % len(KINDS)]

    # -- drawing (in pixels: the painter's transform put aside) ---------------
    def paint(self, painter, option, widget=None):
        if len(self._xy) == 0:
            return
        tr = painter.transform()
        engine = painter.paintEngine()
        vector = engine is not None and engine.type() in VECTOR_ENGINES
        dpr = float(widget.devicePixelRatioF()) if widget is not None else 1.0
        key = (tr.m11(), tr.m12(), tr.m21(), tr.m22(), tr.m31(), tr.m32(), dpr, self.hovered, self.dragging)
        if widget is not None and not vector and self._drawn is not None and self._drawn[0] == key:
            lines, fragments = self._drawn[1:]
        else:
            x, y = self._xy[:, 0], self._xy[:, 1]
            centres = np.column_stack([tr.m11() * x + tr.m21() * y + tr.m31(), tr.m12() * x + tr.m22() * y + tr.m32()])
            seen = np.isfinite(centres).all(axis=1)
            if widget is not None:  # on screen: only the handles in the widget and a margin
                m = self.pad_px
                seen &= (centres > -m).all(axis=1) & (centres < (widget.width() + m, widget.height() + m)).all(axis=1)
            which = np.flatnonzero(seen)
            if vector:
                self._paint_vector(painter, which, centres[which])
                return
            lines, fragments = self._lines(which, centres[which]), self._fragments(which, centres[which], dpr)
            if widget is not None:
                self._drawn = (key, lines, fragments)
        painter.save()
        painter.resetTransform()
        for pen, points in zip(self.pens, lines):
            if len(points):
                painter.setPen(pen)
                painter.drawLines(shiboken6.wrapInstance(points.ctypes.data, QtCore.QPointF), len(points) // 2)
        if len(fragments):
            first = shiboken6.wrapInstance(fragments.ctypes.data, QtGui.QPainter.PixmapFragment)
            painter.drawPixmapFragments(first, len(fragments), self._glyphs(dpr))
        painter.restore()

    def _lines(self, which: np.ndarray, centres: np.ndarray) -> list[np.ndarray]:
        """Per colour, the arms of handles ``which`` (device centres ``centres``) as point pairs ``(2 m, 2)``,
        each from where it leaves the square to its part."""
        offsets = self._offsets(self._direction[which])
        pairs = np.empty((len(which), 2, 2, 2))
        for arm, kind in enumerate(("turn", "scale")):
            d = offsets[kind]
            edge = np.abs(d).max(axis=1, keepdims=True)
            start = np.where(edge > FRAME, d * (FRAME / np.where(edge > 0, edge, 1.0)), d)
            pairs[:, arm, 0] = centres + start
            pairs[:, arm, 1] = centres + d
        groups = which % len(self.pens)
        return [np.ascontiguousarray(pairs[groups == g].reshape(-1, 2)) for g in range(len(self.pens))]

    def _fragments(self, which: np.ndarray, centres: np.ndarray, dpr: float) -> np.ndarray:
        """``QPainter::PixmapFragment``s of every part of handles ``which``, handle by handle (the later on top):
        x, y, sx, sy, sw, sh, scaleX, scaleY, rotation, opacity; the part hovered or dragged bold."""
        offsets = self._offsets(self._direction[which])
        side = math.ceil(_CELL * dpr)
        fragments = np.empty((len(which), len(_DRAWN), 10))
        for column, kind in enumerate(_DRAWN):
            fragments[:, column, 0:2] = centres + offsets[kind]
            fragments[:, column, 2] = 2 * column * side
        fragments[:, :, 3] = (which % len(self.pens))[:, None] * side
        fragments[:, :, 4:6] = side
        fragments[:, :, 6:10] = (1.0 / dpr, 1.0 / dpr, 0.0, 1.0)
        for bold in {self.hovered, self.dragging} - {None}:
            row = np.flatnonzero(which == bold[0])
            if row.size:
                fragments[row[0], _DRAWN.index(bold[1]), 2] += side
        return fragments.reshape(-1, 10)

    def _glyphs(self, dpr: float) -> QtGui.QPixmap:
        """The atlas: a row per colour, columns thin and bold square, circle, diamond, each centred in its cell."""
        atlas = self._atlas.get(dpr)
        if atlas is None:
            side = math.ceil(_CELL * dpr)
            image = QtGui.QImage(2 * len(_DRAWN) * side, len(self.pens) * side, QtGui.QImage.Format.Format_ARGB32_Premultiplied)
            image.fill(QtCore.Qt.GlobalColor.transparent)
            painter = QtGui.QPainter(image)
            for row, pen in enumerate(self.pens):
                for column in range(2 * len(_DRAWN)):
                    painter.save()
                    painter.translate((column + 0.5) * side, (row + 0.5) * side)
                    painter.scale(dpr, dpr)
                    _draw_part(painter, _DRAWN[column // 2], QtCore.QPointF(0.0, 0.0), pen, self.fill, column % 2 == 1)
                    painter.restore()
            painter.end()
            atlas = self._atlas[dpr] = QtGui.QPixmap.fromImage(image)
        return atlas

    def _paint_vector(self, painter, which: np.ndarray, centres: np.ndarray) -> None:
        """Each handle's arms and parts as paths (a vector device: the SVG export)."""
        offsets = self._offsets(self._direction[which])
        painter.save()
        painter.resetTransform()
        for row, j in enumerate(which.tolist()):
            pen = self.pens[j % len(self.pens)]
            centre = QtCore.QPointF(*centres[row])
            parts = {kind: centre + QtCore.QPointF(*offsets[kind][row]) for kind in _DRAWN}
            painter.setPen(pen)
            for kind in ("turn", "scale"):
                painter.drawLine(_on_frame(centre, parts[kind]), parts[kind])
            for kind in _DRAWN:
                _draw_part(painter, kind, parts[kind], pen, self.fill, (j, kind) in (self.hovered, self.dragging))
        painter.restore()

    # -- mouse ----------------------------------------------------------------
    def _data(self, scene_pos: QtCore.QPointF) -> tuple[float, float]:
        p = self.mapFromScene(scene_pos)  # the item lies in the view box's child group: data coordinates
        return p.x(), p.y()

    def mouseDragEvent(self, ev):
        if ev.button() != QtCore.Qt.MouseButton.LeftButton:
            ev.ignore()
            return
        if ev.isStart():
            hit = self.part_at(ev.buttonDownScenePos())
            if hit is None:
                ev.ignore()
                return
            self.dragging = hit
            self._update_handle(hit[0])
            self.dragStarted.emit(hit[0], hit[1], *self._data(ev.buttonDownScenePos()))
        if self.dragging is None:
            ev.ignore()
            return
        ev.accept()  # all of a drag we started, cancelled or not: the view box does not pan
        j = self.dragging[0]
        self.dragMoved.emit(j, *self._data(ev.scenePos()))
        if ev.isFinish():
            self.dragging = None
            self._update_handle(j)
            self.dragFinished.emit(j)

    def hoverEvent(self, ev):
        if not ev.isExit() and ev.buttons():
            return  # mid-drag: keep the cursor as it is
        hit = None if ev.isExit() else self.part_at(ev.scenePos())
        if hit is not None:
            ev.acceptDrags(QtCore.Qt.MouseButton.LeftButton)
        if hit != self.hovered:
            old, self.hovered = self.hovered, hit
            if hit is None:
                self.unsetCursor()
                self.setToolTip("")
            else:
                self.setCursor(_CURSORS[hit[1]])
                self.setToolTip(TIP)
            for part in (old, hit):
                if part is not None:
                    self._update_handle(part[0])


def _screen_directions(tangents: np.ndarray) -> np.ndarray:
    """Unit directions on the screen (y down) of data directions ``tangents``; ``(1, 0)`` for a zero tangent."""
    length = np.hypot(tangents[:, 0], tangents[:, 1])
    ok = (length > 0) & np.isfinite(length)
    out = np.tile([1.0, 0.0], (len(tangents), 1))
    out[ok, 0] = tangents[ok, 0] / length[ok]
    out[ok, 1] = -tangents[ok, 1] / length[ok]
    return out


def _draw_part(painter, kind: str, p: QtCore.QPointF, pen: QtGui.QPen, fill: QtGui.QBrush, bold: bool) -> None:
    """Part ``kind`` centred at ``p`` (pixels): the open square, the filled circle or the filled diamond."""
    pen = QtGui.QPen(pen)
    pen.setWidthF(2.0 if bold else 1.0)
    painter.setPen(pen)
    r = SIZE / 2.0
    if kind == "move":
        painter.setBrush(QtCore.Qt.BrushStyle.NoBrush)
        painter.drawRect(QtCore.QRectF(p.x() - FRAME, p.y() - FRAME, 2 * FRAME, 2 * FRAME))
        return
    painter.setBrush(fill)
    if kind == "turn":
        painter.drawEllipse(p, r, r)
    else:
        diamond = [QtCore.QPointF(p.x() + a, p.y() + b) for a, b in ((0, -r), (r, 0), (0, r), (-r, 0))]
        painter.drawPolygon(QtGui.QPolygonF(diamond))


def _on_frame(centre: QtCore.QPointF, tip: QtCore.QPointF) -> QtCore.QPointF:
    """Where the arm from ``centre`` to ``tip`` leaves the square (the square stays open inside)."""
    d = tip - centre
    edge = max(abs(d.x()), abs(d.y()))
    return centre + d * (FRAME / edge) if edge > FRAME else tip

