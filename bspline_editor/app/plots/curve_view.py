"""The bottom plot, the page's Figure 6.7: the curve, its control polygon, the
control points (black pentagons, dragged with the left button) and the red
markers at the knot values ``C(t_d) .. C(t_N)``; equal scale on both axes.
In the through-points mode the control points and the polygon are drawn light
grey and cannot be dragged (the curve follows its data points, drawn by
:mod:`bspline_editor.app.through_points`).

The curve is one line whose spans get samples by their on-screen length
(:class:`LodSampler`), so it is smooth at any zoom while the number of drawn
points stays bounded by the screen; a point or knot move recomputes only the
spans it reaches.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore

from ...core import Curve
from ...core.lod_sampling import LodSampler, counts_for_lengths
from ...document import Change, Document
from ...editing.gestures import PointDrag
from .markers import Markers
from .palette import ANTIALIAS_LIMIT, KNOT_RED, cosmetic_pen
from .plot_view import PlotView
from .polylines import Polylines

__all__ = ["CurveView", "CURVE_COLOUR"]

CURVE_COLOUR = (0, 70, 200)
#: Control points and polygon: black and draggable, or light grey while the curve follows data points.
POINT_LOOK = {True: dict(brush="k", size=13), False: dict(brush=(165, 165, 165), size=11)}
POLYGON_COLOUR = {True: "k", False: (185, 185, 185)}


class CurveView(PlotView):
    """The curve plot: draws from the document, turns point drags into :class:`PointDrag` gestures."""

    def __init__(self, document: Document, parent=None):
        super().__init__(document, "Curve", "x", "y", parent)
        self.view_box.setAspectLocked(True, ratio=1.0)

        self.polygon_item = Polylines([cosmetic_pen("k")])
        self.curve_item = Polylines([cosmetic_pen(CURVE_COLOUR)])
        self.knot_markers = Markers("o", 8, brush=KNOT_RED)
        self.point_markers = Markers("p", 13, brush="k", draggable=True)
        for z, item in enumerate([self.polygon_item, self.curve_item, self.knot_markers, self.point_markers]):
            item.setZValue(z)
            self.add_item(item)
        self._connect_drags(self.point_markers)

        self.sampler = LodSampler(document.curve, with_points=True)
        self._follow_mode(document.drawing)
        self._draw_points(document.curve)
        self._set_title(document.curve)
        self.fit()
        self._relayout(force=True)
        self._start_following()

    # -- public -------------------------------------------------------------
    def fit(self) -> None:
        """Fit the view to the control points (the curve lies in their convex hull)."""
        p = self.curve.points
        lo, hi = p.min(axis=0), p.max(axis=0)
        self.view_box.setRange(xRange=(lo[0], hi[0]), yRange=(lo[1], hi[1]), padding=0.06)
        self.view_box.disableAutoRange()

    def point_scene_position(self, index: int) -> QtCore.QPointF:
        """Where control point ``index`` is drawn, in scene coordinates (for tests and scripts)."""
        return self.point_markers.scene_position(index)

    # -- document -> plot ---------------------------------------------------
    def _on_change(self, change: Change) -> None:
        if change.kind != "saved":
            self._follow_mode(change.drawing)  # also while the plot has no pixels: drags depend on it
        super()._on_change(change)

    def _follow(self, change: Change) -> None:
        diff, curve = change.diff, change.curve
        if diff.empty:
            return
        self.sampler.update(curve)
        if diff.layout:
            self._set_title(curve)
        if diff.points_moved:
            self._draw_points(curve)
        if change.kind == "replace":
            self.fit()
        if not self._relayout(force=diff.layout):
            self._draw_curve()

    def _follow_mode(self, drawing) -> None:
        """Control points draggable (black) unless the drawing is in the through-points mode (grey, fixed)."""
        editable = drawing is None or drawing.fit is None
        if editable == self.point_markers.draggable:
            return
        self.point_markers.draggable = editable
        self.point_markers.set_style(**POINT_LOOK[editable])
        self.point_markers.unsetCursor()
        self.polygon_item.set_pens([cosmetic_pen(POLYGON_COLOUR[editable])])

    def _redraw_all(self) -> None:
        self._follow_mode(self.document.drawing)
        self.sampler.update(self.curve)
        self._set_title(self.curve)
        self._draw_points(self.curve)
        self._relayout(force=True)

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
        self.polygon_item.antialias = len(polygon) <= ANTIALIAS_LIMIT // 4
        self.polygon_item.set_data(polygon[:, 0], polygon[:, 1])

    def _draw_curve(self) -> None:
        xy = self.sampler.xy
        self.curve_item.antialias = len(xy) <= ANTIALIAS_LIMIT
        self.curve_item.set_data(xy[:, 0], xy[:, 1])
        knot_xy = self.sampler.knot_points()
        if self.curve.closed:
            knot_xy = knot_xy[:-1]  # C(t_{n+d}) = C(t_d)
        self.knot_markers.set_positions(knot_xy[:, 0], knot_xy[:, 1])

    # -- level of detail ------------------------------------------------------
    def _desired_counts(self) -> np.ndarray:
        """Samples per span from the on-screen length of its control polygon ``c_{s-d} .. c_s`` (2 out of view)."""
        curve = self.sampler.curve
        d = curve.degree
        c = curve.coefficients
        px, py = self.pixel_size()
        seg = np.hypot(np.diff(c[:, 0]) / px, np.diff(c[:, 1]) / py)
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

    def _lay_out(self, counts: np.ndarray) -> None:
        self.sampler.set_counts(counts)
        self._draw_curve()

    # -- mouse -> gesture -----------------------------------------------------
    def _begin_gesture(self, index: int, x: float, y: float) -> PointDrag:
        return PointDrag(self.document, index, (x, y))

    def _move_gesture(self, gesture: PointDrag, x: float, y: float) -> None:
        gesture.move((x, y))
