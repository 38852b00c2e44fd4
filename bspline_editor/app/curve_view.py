"""The bottom plot, the page's Figure 6.7: the curve, its control polygon, the
control points (black pentagons, dragged with the left button) and the red
markers at the knot values ``C(t_d) .. C(t_N)``; equal scale on both axes.

The curve is one ``PlotCurveItem`` whose spans get samples by their on-screen
length (:class:`LodSampler`), so it is smooth at any zoom while the number of
drawn points stays bounded by the screen; a point or knot move recomputes only
the spans it reaches.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore

from ..core import Curve
from ..document import Change, Document
from ..editing import drag_point, dragged_position
from .draggable import DraggableMarkers
from ..core.lod_sampling import LodSampler, counts_for_lengths
from .palette import ANTIALIAS_LIMIT, KNOT_RED, cosmetic_pen
from .plot_style import book_plot

__all__ = ["CurveView"]

CURVE_COLOUR = (0, 70, 200)


class CurveView(QtCore.QObject):
    """Controller of the curve plot: draws from the document, turns point drags into edits.

    ``plot_widget`` is the ``pyqtgraph.PlotWidget``; :meth:`add_item` puts
    another item (a cursor point, a curvature comb) into it.
    """

    def __init__(self, document: Document, parent=None):
        super().__init__(parent)
        self.document = document
        self.plot_widget = book_plot("Curve", "x", "y")
        self.view_box = self.plot_widget.getPlotItem().getViewBox()
        self.view_box.setAspectLocked(True, ratio=1.0)

        self.curve_item = pg.PlotCurveItem(pen=cosmetic_pen(CURVE_COLOUR), skipFiniteCheck=True, antialias=True)
        self.polygon_item = pg.PlotCurveItem(pen=cosmetic_pen("k"), skipFiniteCheck=True, antialias=True)
        self.knot_markers = pg.ScatterPlotItem(symbol="o", size=8, pen=pg.mkPen(None), brush=pg.mkBrush(*KNOT_RED))
        self.point_markers = DraggableMarkers(symbol="p", size=13, pen=pg.mkPen(None), brush=pg.mkBrush("k"))
        for z, item in enumerate([self.polygon_item, self.curve_item, self.knot_markers, self.point_markers]):
            item.setZValue(z)
            self.add_item(item)
        self.point_markers.dragStarted.connect(self._drag_started)
        self.point_markers.dragMoved.connect(self._drag_moved)
        self.point_markers.dragFinished.connect(self._drag_finished)
        self._drag_start_point = None
        self._drag_press = None

        self.sampler = LodSampler(document.curve, with_points=True)
        self._draw_points(document.curve)
        self._set_title(document.curve)
        self.fit()
        self._relayout(force=True)
        self.view_box.sigRangeChanged.connect(self._view_changed)
        self.view_box.sigResized.connect(self._view_changed)
        document.subscribe(self._on_change)

    # -- public -------------------------------------------------------------
    def add_item(self, item) -> None:
        """Add a graphics item to the curve plot (data coordinates: x, y)."""
        self.plot_widget.addItem(item)

    @property
    def curve(self) -> Curve:
        return self.document.curve

    def fit(self) -> None:
        """Fit the view to the control points (the curve lies in their convex hull)."""
        p = self.curve.points
        lo, hi = p.min(axis=0), p.max(axis=0)
        self.view_box.setRange(xRange=(lo[0], hi[0]), yRange=(lo[1], hi[1]), padding=0.06)
        self.view_box.disableAutoRange()

    def point_scene_position(self, index: int) -> QtCore.QPointF:
        """Where control point ``index`` is drawn, in scene coordinates (for tests and scripts)."""
        x, y = self.curve.points[index]
        return self.point_markers.mapToScene(QtCore.QPointF(float(x), float(y)))

    # -- document -> plot ---------------------------------------------------
    def _on_change(self, change: Change) -> None:
        curve = change.curve
        old = self.sampler.curve
        points_moved = not np.array_equal(curve.points, old.points) or curve.closed != old.closed
        knots_moved = curve.knots.shape != old.knots.shape or not np.array_equal(curve.knots, old.knots)
        if not (points_moved or knots_moved or curve.degree != old.degree):
            return
        structural = (
            curve.degree != old.degree
            or curve.closed != old.closed
            or curve.n != old.n
            or curve.knots.shape != old.knots.shape
        )
        self.sampler.update(curve)
        if structural:
            self._set_title(curve)
        if points_moved:
            self._draw_points(curve)
        if change.kind == "replace":
            self.fit()
        if not self._relayout(force=structural):
            self._draw_curve()

    def _set_title(self, curve: Curve) -> None:
        d, n = curve.degree, curve.n
        if curve.closed:
            formula = f"C(t) = &Sigma; p<sub>i mod {n}</sub> b<sub>{d},i</sub>(t), i = 0..{n + d - 1}, closed"
        else:
            formula = f"C(t) = &Sigma; p<sub>i</sub> b<sub>{d},i</sub>(t), i = 0..{n - 1}, open"
        self.plot_widget.getPlotItem().setTitle(f"{formula}; red: C(t<sub>j</sub>) at the knots", color="k")

    def _draw_points(self, curve: Curve) -> None:
        p = curve.points
        self.point_markers.set_positions(p[:, 0], p[:, 1])
        polygon = np.vstack([p, p[:1]]) if curve.closed else p
        self.polygon_item.opts["antialias"] = len(polygon) <= ANTIALIAS_LIMIT // 4
        self.polygon_item.setData(polygon[:, 0], polygon[:, 1], skipFiniteCheck=True)

    def _draw_curve(self) -> None:
        xy = self.sampler.xy
        self.curve_item.opts["antialias"] = len(xy) <= ANTIALIAS_LIMIT
        self.curve_item.setData(xy[:, 0], xy[:, 1], skipFiniteCheck=True)
        knot_xy = self.sampler.knot_points()
        if self.curve.closed:
            knot_xy = knot_xy[:-1]  # C(t_{n+d}) = C(t_d)
        if len(self.knot_markers.data) == len(knot_xy):
            data = self.knot_markers.data
            data["x"], data["y"] = knot_xy[:, 0], knot_xy[:, 1]
            self.knot_markers.prepareGeometryChange()
            self.knot_markers.informViewBoundsChanged()
            self.knot_markers.bounds = [None, None]
            self.knot_markers.invalidate()
        else:
            self.knot_markers.setData(knot_xy[:, 0], knot_xy[:, 1])

    def _desired_counts(self) -> np.ndarray:
        """Samples per span from the on-screen length of its control polygon ``c_{s-d} .. c_s`` (2 out of view)."""
        curve = self.sampler.curve
        d = curve.degree
        c = curve.coefficients
        px, py = self.view_box.viewPixelSize()
        seg = np.hypot(np.diff(c[:, 0]) / max(px, 1e-300), np.diff(c[:, 1]) / max(py, 1e-300))
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        S = self.sampler.span_count
        length = cum[d : d + S] - cum[:S]
        windows = np.lib.stride_tricks.sliding_window_view(c, d + 1, axis=0)  # (S, 2, d+1)
        lo, hi = windows.min(axis=2), windows.max(axis=2)
        (x0, x1), (y0, y1) = self.view_box.viewRange()
        outside = (hi[:, 0] < x0) | (lo[:, 0] > x1) | (hi[:, 1] < y0) | (lo[:, 1] > y1)
        counts = counts_for_lengths(length, px_per_segment=3.0, most=256)
        counts[outside] = 2
        return counts

    def _relayout(self, force: bool = False) -> bool:
        """Lay the samples out anew when the screen asks for more (or far fewer); True if it did."""
        desired = self._desired_counts()
        counts = self.sampler.counts
        if not force and len(counts) == len(desired):
            if not (np.any(desired > counts) or np.any(counts > 3 * desired + 4)):
                return False
        self.sampler.set_counts(np.where(desired <= 2, 2, np.ceil(desired * 1.25).astype(np.int64) + 1))
        self._draw_curve()
        return True

    def _view_changed(self, *args) -> None:
        self._relayout()

    # -- mouse -> document --------------------------------------------------
    def _drag_started(self, index: int, x: float, y: float) -> None:
        self._drag_start_point = np.array(self.curve.points[index])
        self._drag_press = (x, y)
        self.document.begin_gesture(f"Move point p{index}")

    def _drag_moved(self, index: int, x: float, y: float) -> None:
        if self._drag_press is None:
            return
        target = dragged_position(self._drag_start_point, self._drag_press, (x, y))
        try:
            new = drag_point(self.curve, index, target)
        except ValueError:
            return
        if new is not self.curve:
            self.document.preview(new)

    def cancel_drag(self) -> bool:
        """Esc during a point drag: the point goes back, no undo step. True if a drag was cancelled."""
        if self.point_markers.cancel_drag() is None:
            return False
        self._drag_press = None
        self._drag_start_point = None
        self.document.cancel_gesture()
        return True

    def _drag_finished(self, index: int) -> None:
        self._drag_press = None
        self._drag_start_point = None
        self.document.end_gesture()
