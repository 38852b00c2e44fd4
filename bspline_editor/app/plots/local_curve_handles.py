"""The handle of a blending spline's local curve at its knot point: move it, turn it, scale it.

One :class:`LocalCurveHandle` per local curve ``c_k``, placed at the blend's point
``c(t_k)`` (where the blend takes ``c_k``'s position and derivatives). It is drawn in
the local curve's colour with a thin pen, a fixed size in pixels whatever the zoom,
and has three parts, like the handles of a drawing program:

* an open square round the knot point: drag it by its outline to **move** the whole local curve
  (inside it, a control point on the knot point, often a neighbour's end point, stays reachable);
* a small circle at the end of an arm along the tangent ``c'(t_k)``: drag it round
  to **turn** the local curve about the knot point (the arm follows the mouse);
* a small diamond on a shorter arm along the normal: drag it away from or towards
  the knot point to **scale** the local curve about it.

The parts keep their size in pixels, as pyqtgraph's ``TargetItem`` does: the item lives in data
coordinates, its parts' data positions follow the view's transform, and it paints in pixels.
The item keeps its own drag state: at the press it picks the part under the mouse, unless a
local control point is nearer the press (``competitor``), else the press goes on to the items
below and the view box. Then it reports the drag in data coordinates by its signals
``dragStarted(j, kind, x, y)``, ``dragMoved(j, x, y)`` and ``dragFinished(j)``
(``kind`` one of ``"move"``, ``"turn"``, ``"scale"``). It changes nothing itself: the
view makes a :class:`~bspline_editor.editing.erbs_drag.LocalCurveDrag` of the reports.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore, QtGui

__all__ = ["CACHE_KB", "LocalCurveHandle", "TIP"]

#: The arms' lengths (pixels) and the parts' size and pick radius.
TURN_ARM, SCALE_ARM, SIZE, PICK = 30.0, 20.0, 7.0, 6.0
#: Kilobytes of the device cache of one handle (its bounding square, 32-bit pixels, at a device pixel ratio of 1).
CACHE_KB = 4 * (2 * (TURN_ARM + PICK + 2.0) + 2) ** 2 / 1024
#: Half the side of the open square round the knot point (pixels): it is grabbed on its outline.
FRAME = 7.0
#: The tooltip of every handle.
TIP = ("Local curve at its knot point: drag the square to move the whole local curve, the circle to turn it "
       "about the knot point, the diamond to scale it about the knot point (one undo step each; Esc cancels)")  # fmt: skip
_CURSORS = {
    "move": QtCore.Qt.CursorShape.SizeAllCursor,
    "turn": QtCore.Qt.CursorShape.CrossCursor,
    "scale": QtCore.Qt.CursorShape.SizeFDiagCursor,
}


class LocalCurveHandle(pg.GraphicsObject):
    """The handle of local curve ``j`` in ``colour`` (module docstring); :meth:`place` puts it at a knot point."""

    dragStarted = QtCore.Signal(int, str, float, float)
    dragMoved = QtCore.Signal(int, float, float)
    dragFinished = QtCore.Signal(int)

    def __init__(self, j: int, colour):
        super().__init__()
        self.j = int(j)
        self.pen = pg.mkPen(colour, width=1.0)
        self.fill = pg.mkBrush(255, 255, 255, 200)
        self.dragging: str | None = None
        self._hover: str | None = None
        self._direction = (1.0, 0.0)  # the tangent on the screen (y down)
        self._parts = None  # the parts in item coordinates, for the current view
        self._outline = None  # (bounding rect, shape) in item coordinates, for the current view
        #: ``competitor(scene_pos)``: how far (pixels) the nearest item that a press there could also take is;
        #: the handle takes the press only when one of its parts is nearer
        self.competitor = None
        self.setToolTip(TIP)

    # -- placement ------------------------------------------------------------
    def place(self, xy, tangent) -> None:
        """At the data point ``xy``, the turning arm along the data direction ``tangent`` (the view has aspect 1)."""
        self.setPos(float(xy[0]), float(xy[1]))
        length = float(np.hypot(*tangent))
        direction = (float(tangent[0]) / length, -float(tangent[1]) / length) if length > 0 else (1.0, 0.0)
        if direction != self._direction:
            self._direction = direction
            self._changed()

    def part_offsets(self) -> dict[str, QtCore.QPointF]:
        """Where each part is drawn, in pixels from the knot point (the screen's y down)."""
        dx, dy = self._direction
        return {
            "move": QtCore.QPointF(0.0, 0.0),
            "turn": QtCore.QPointF(TURN_ARM * dx, TURN_ARM * dy),
            "scale": QtCore.QPointF(SCALE_ARM * dy, -SCALE_ARM * dx),  # a quarter turn anticlockwise on the screen
        }

    def _item_parts(self) -> dict[str, QtCore.QPointF]:
        """The parts in item (data) coordinates: the pixel offsets mapped back through the view's transform."""
        if self._parts is None:
            dt = self.deviceTransform_()
            inverse, ok = (None, False) if dt is None else dt.inverted()
            if not ok:
                return {kind: QtCore.QPointF(0.0, 0.0) for kind in _CURSORS}
            origin = dt.map(QtCore.QPointF(0.0, 0.0))
            self._parts = {kind: inverse.map(origin + offset) for kind, offset in self.part_offsets().items()}
        return self._parts

    def scene_position(self, kind: str) -> QtCore.QPointF:
        """Where part ``kind`` is drawn, in scene coordinates (for tests and scripts)."""
        return self.mapToScene(self._item_parts()[kind])

    def grab_position(self, kind: str) -> QtCore.QPointF:
        """A scene position that grabs part ``kind`` (the square on its outline, across from the arms)."""
        if kind != "move":
            return self.scene_position(kind)
        dx, dy = self._direction
        return self.scene_position("move") + QtCore.QPointF(-FRAME * dx, -FRAME * dy) / max(abs(dx), abs(dy))

    def part_at(self, scene_pos: QtCore.QPointF) -> str | None:
        """The part nearest ``scene_pos`` (the plot's scene is in pixels) or ``None``: a satellite within
        :data:`PICK` pixels of its centre, the square within ``PICK / 2`` of its outline or anywhere inside.
        ``None`` also when ``competitor(scene_pos)`` (the nearest control point's distance) is smaller, so
        that a control point on the knot point is taken at its centre, the square by its outline."""
        best, kind = np.inf, None
        for name in ("turn", "scale", "move"):
            d = self.scene_position(name) - scene_pos
            if name == "move":
                edge = max(abs(d.x()), abs(d.y()))
                distance = abs(edge - FRAME) if edge <= FRAME + PICK / 2 else np.inf
            else:
                distance = float(np.hypot(d.x(), d.y()))
                distance = distance if distance <= PICK else np.inf
            if distance < best:
                best, kind = distance, name
        if kind is not None and self.competitor is not None and self.competitor(scene_pos) < best:
            return None
        return kind

    def _changed(self) -> None:
        self.prepareGeometryChange()
        self._parts = self._outline = None
        self.update()

    def viewTransformChanged(self):
        """A zoom or pan: the parts keep their size in pixels, so their data positions change."""
        super().viewTransformChanged()
        self._changed()

    # -- drawing (in pixels: the painter's transform put aside) ---------------
    def boundingRect(self) -> QtCore.QRectF:
        return self._outlines()[0]

    def shape(self) -> QtGui.QPainterPath:
        """The parts only (with a pick margin): a press elsewhere goes on to the items below."""
        return self._outlines()[1]

    def _outlines(self) -> tuple[QtCore.QRectF, QtGui.QPainterPath]:
        """The bounding rect and the shape in item coordinates, kept until the view's transform or the arm's
        direction changes (Qt asks for them at every repaint and hover search: a thousand handles would
        map them through the device transform thousands of times a frame)."""
        if self._outline is not None:
            return self._outline
        dt = self.deviceTransform_()
        inverse, ok = (None, False) if dt is None else dt.inverted()
        if not ok:
            return QtCore.QRectF(), QtGui.QPainterPath()  # no view yet: nothing kept
        origin = dt.map(QtCore.QPointF(0.0, 0.0))
        r = TURN_ARM + PICK + 2.0
        rect = inverse.mapRect(QtCore.QRectF(origin.x() - r, origin.y() - r, 2 * r, 2 * r))
        path = QtGui.QPainterPath()
        for kind, offset in self.part_offsets().items():
            if kind == "move":
                r = FRAME + PICK / 2
                path.addRect(QtCore.QRectF(origin.x() - r, origin.y() - r, 2 * r, 2 * r))
            else:
                path.addEllipse(origin + offset, PICK, PICK)
        self._outline = rect, inverse.map(path)
        return self._outline

    def paint(self, painter, option, widget=None):
        origin = painter.transform().map(QtCore.QPointF(0.0, 0.0))
        painter.save()
        painter.resetTransform()
        parts = {kind: origin + offset for kind, offset in self.part_offsets().items()}
        centre, turn, scale = parts["move"], parts["turn"], parts["scale"]
        pen = QtGui.QPen(self.pen)
        pen.setCosmetic(True)
        painter.setPen(pen)
        painter.drawLine(_on_frame(centre, turn), turn)
        painter.drawLine(_on_frame(centre, scale), scale)
        r = SIZE / 2.0
        for kind in ("move", "turn", "scale"):
            pen.setWidthF(2.0 if kind in (self._hover, self.dragging) else 1.0)
            painter.setPen(pen)
            p = parts[kind]
            if kind == "move":
                painter.setBrush(QtCore.Qt.BrushStyle.NoBrush)
                painter.drawRect(QtCore.QRectF(p.x() - FRAME, p.y() - FRAME, 2 * FRAME, 2 * FRAME))
                painter.setBrush(self.fill)
            elif kind == "turn":
                painter.drawEllipse(p, r, r)
            else:
                diamond = [QtCore.QPointF(p.x() + a, p.y() + b) for a, b in ((0, -r), (r, 0), (0, r), (-r, 0))]
                painter.drawPolygon(QtGui.QPolygonF(diamond))
        painter.restore()

    # -- mouse ----------------------------------------------------------------
    def _data(self, scene_pos: QtCore.QPointF) -> tuple[float, float]:
        p = self.parentItem().mapFromScene(scene_pos)  # the view box's child group: data coordinates
        return p.x(), p.y()

    def mouseDragEvent(self, ev):
        if ev.button() != QtCore.Qt.MouseButton.LeftButton:
            ev.ignore()
            return
        if ev.isStart():
            kind = self.part_at(ev.buttonDownScenePos())
            if kind is None:
                ev.ignore()
                return
            self.dragging = kind
            self.update()
            self.dragStarted.emit(self.j, kind, *self._data(ev.buttonDownScenePos()))
        if self.dragging is None:
            ev.ignore()
            return
        ev.accept()  # all of a drag we started, cancelled or not: the view box does not pan
        self.dragMoved.emit(self.j, *self._data(ev.scenePos()))
        if ev.isFinish():
            self.dragging = None
            self.update()
            self.dragFinished.emit(self.j)

    def hoverEvent(self, ev):
        if not ev.isExit() and ev.buttons():
            return  # mid-drag: keep the cursor as it is
        kind = None if ev.isExit() else self.part_at(ev.scenePos())
        if kind is not None:
            ev.acceptDrags(QtCore.Qt.MouseButton.LeftButton)
        if kind != self._hover:
            self._hover = kind
            if kind is None:
                self.unsetCursor()
            else:
                self.setCursor(_CURSORS[kind])
            self.update()


def _on_frame(centre: QtCore.QPointF, tip: QtCore.QPointF) -> QtCore.QPointF:
    """Where the arm from ``centre`` to ``tip`` leaves the square (the square stays open inside)."""
    d = tip - centre
    edge = max(abs(d.x()), abs(d.y()))
    return centre + d * (FRAME / edge) if edge > FRAME else tip
