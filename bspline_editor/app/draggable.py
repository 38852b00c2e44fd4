"""Markers the user drags with the left mouse button: the knots' red dots and the control points.

A :class:`DraggableMarkers` is a pyqtgraph ``ScatterPlotItem`` (pixel-sized
symbols, drawn from a pre-rendered atlas) that also handles ``mouseDragEvent``
the way pyqtgraph's ``TargetItem`` does: at the start of a drag it picks the
marker nearest the press within a few pixels (the top one of overlapping
markers), then reports every move in data coordinates. It changes nothing
itself: the view turns the reports into document edits and redraws from the
document.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore

__all__ = ["DraggableMarkers"]


class DraggableMarkers(pg.ScatterPlotItem):
    """Scatter markers with drag reports.

    Signals (``index`` is the marker's position in the data arrays, ``x, y`` data coordinates):
    ``dragStarted(index, x, y)`` with the press position, ``dragMoved(index, x, y)``
    for every mouse move (horizontal-only items report the press's ``y``),
    ``dragFinished(index)`` on release.
    """

    dragStarted = QtCore.Signal(int, float, float)
    dragMoved = QtCore.Signal(int, float, float)
    dragFinished = QtCore.Signal(int)

    def __init__(self, pick_radius_px: float = 8.0, horizontal_only: bool = False, **kwargs):
        super().__init__(**kwargs)
        self.pick_radius_px = float(pick_radius_px)
        self.horizontal_only = horizontal_only
        self.pickable = None  #: optional boolean mask: markers that may be dragged
        self.dragging: int | None = None
        self._press_y = 0.0
        self._hovering = False
        self._cancelled = False

    # -- data ---------------------------------------------------------------
    def set_positions(self, x, y) -> None:
        """Move the markers; same count as before: in place (no re-styling), otherwise ``setData``."""
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        if len(self.data) == len(x) and len(x) > 0:
            self.data["x"] = x
            self.data["y"] = y
            self.prepareGeometryChange()
            self.informViewBoundsChanged()
            self.bounds = [None, None]
            self.invalidate()
        else:
            self.setData(x=x, y=y)

    def positions(self) -> np.ndarray:
        """The markers' data positions, shape ``(m, 2)``."""
        return np.column_stack([self.data["x"], self.data["y"]])

    # -- picking ------------------------------------------------------------
    def marker_near(self, scene_pos: QtCore.QPointF) -> int | None:
        """Index of the pickable marker nearest ``scene_pos`` within the pick radius, or ``None``.

        Of markers at the same distance the last (drawn on top) wins.
        """
        if len(self.data) == 0:
            return None
        tr = self.sceneTransform()
        x, y = self.data["x"], self.data["y"]
        sx = tr.m11() * x + tr.m21() * y + tr.m31()
        sy = tr.m12() * x + tr.m22() * y + tr.m32()
        dist = np.hypot(sx - scene_pos.x(), sy - scene_pos.y())
        if self.pickable is not None and len(self.pickable) == len(dist):
            dist = np.where(self.pickable, dist, np.inf)
        rev = int(np.argmin(dist[::-1]))
        index = len(dist) - 1 - rev
        return index if dist[index] <= self.pick_radius_px else None

    # -- mouse --------------------------------------------------------------
    def mouseDragEvent(self, ev):
        if ev.button() != QtCore.Qt.MouseButton.LeftButton:
            ev.ignore()
            return
        if ev.isStart():
            index = self.marker_near(ev.buttonDownScenePos())
            if index is None:
                ev.ignore()
                return
            self.dragging = index
            self._cancelled = False
            press = ev.buttonDownPos()
            self._press_y = press.y()
            self.dragStarted.emit(index, press.x(), press.y())
        if self.dragging is None:
            if self._cancelled:  # swallow the rest of a cancelled drag (no panning either)
                ev.accept()
                self._cancelled = not ev.isFinish()
            else:
                ev.ignore()
            return
        ev.accept()
        pos = ev.pos()
        index = self.dragging
        self.dragMoved.emit(index, pos.x(), self._press_y if self.horizontal_only else pos.y())
        if ev.isFinish():
            self.dragging = None
            self.dragFinished.emit(index)

    def cancel_drag(self) -> int | None:
        """Stop reporting the current drag (Esc); returns the marker that was dragged, if any."""
        index, self.dragging = self.dragging, None
        self._cancelled = index is not None
        return index

    def hoverEvent(self, ev):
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
