"""The bottom plot, the page's Figure 6.7: the curve, its control polygon, the
control points (black pentagons, dragged with the left button) and the red
markers at the knot values ``C(t_d) .. C(t_N)``; equal scale on both axes.
In the through-points mode the control points and the polygon are drawn light
grey and cannot be dragged (the curve follows its data points, drawn by
:mod:`bspline_editor.app.through_points`).

The curve is one line through the samples of a :class:`LodSampler`, laid out by
the core's plan for the view (:func:`~bspline_editor.core.sampling.level_of_detail.curve_plan`):
each span gets samples over the part of it on screen, as many as keep every
chord within a fraction of a pixel of the curve, so it is smooth at any zoom
while the number of drawn points stays set by the screen; a point or knot move
recomputes only the spans it reaches. While changes leave the control points
where they are (a knot drag), the pentagons and the polygon are blitted from
their device cache (:meth:`PlotView._cache_still`).

A drag that moves every knot and control point (a data point dragged in the
through-points mode re-interpolates the whole curve) barely moves the pieces far
from the mouse: there the Bezier points of a span move by 10^-10 pixel. During
such a drag a span whose Bezier points all lie within :data:`STILL_PX` pixels of
those it was drawn from is left as drawn (the curve lies in the convex hull of
its Bezier points, so no drawn sample is farther from the curve than that, plus
the chords' own tolerance); only the other spans are evaluated, planned and
rebuilt. The first change that is not a drag's move (the release, a cancel)
lays everything out again exactly.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore

from ...colours import ACTIVE_CURVE
from ...core import Curve, LodSampler
from ...core.basis_functions.knots import merged_ranges
from ...core.curve.pieces import LOCAL_LIMIT
from ...core.sampling.level_of_detail import Plan, curve_plan
from ...document import Change, Document
from ...editing.gestures import PointDrag
from .markers import Markers
from .palette import ANTIALIAS_LIMIT, KNOT_RED, cosmetic_pen
from .plot_view import PlotView
from .polylines import ChunkedLine, Polylines

__all__ = ["CurveView", "CURVE_COLOUR", "STILL_PX"]

CURVE_COLOUR = ACTIVE_CURVE
#: Control points and polygon: black and draggable, or light grey while the curve follows data points.
POINT_LOOK = {True: dict(brush="k", size=13), False: dict(brush=(165, 165, 165), size=11)}
POLYGON_COLOUR = {True: "k", False: (185, 185, 185)}
#: During a drag that moves the whole curve, a span whose Bezier points moved by less than this many pixels
#: since it was drawn stays as drawn until the drag ends.
STILL_PX = 0.05


class CurveView(PlotView):
    """The curve plot: draws from the document, turns point drags into :class:`PointDrag` gestures."""

    def __init__(self, document: Document, parent=None):
        super().__init__(document, "Curve", "x", "y", parent)
        self.view_box.setAspectLocked(True, ratio=1.0)
        # The y axis's labels may widen but never narrow. With the aspect locked, a
        # narrower axis widens the view, which can change the y ticks' labels back to
        # wider ones: the layout then flipped between two widths at every paint (seen
        # with the basis plot collapsed), and a new curve moved under the mouse after
        # its first paint.
        self.plot_widget.getPlotItem().getAxis("left").setStyle(autoReduceTextSpace=False)

        self.polygon_item = Polylines([cosmetic_pen("k")])
        self.curve_item = ChunkedLine(cosmetic_pen(CURVE_COLOUR))
        self.knot_markers = Markers("o", 8, brush=KNOT_RED)
        self.point_markers = Markers("p", 13, brush="k", draggable=True)
        for z, item in enumerate([self.polygon_item, self.curve_item, self.knot_markers, self.point_markers]):
            item.setZValue(z)
            self.add_item(item)
        self._connect_drags(self.point_markers)
        self.still_items = (self.point_markers, self.polygon_item)

        self.sampler = LodSampler(document.curve, with_points=True)
        self._drawn_planes = None  # the sampler arrays whose samples the curve line shows
        self._drawn_pieces = None  # during a drag: (S, d+1, 2) the Bezier points each span was drawn from (None: all exact)
        self._follow_mode(document.drawing)
        self._draw_points(document.curve)
        self._set_title(document.curve)
        self.fit()
        self._relayout(force=True)
        self._start_following()

    # -- public -------------------------------------------------------------
    def fit(self, entries=None) -> None:
        """Fit the view to the control points of the active curve, or of the curves of ``entries`` (the
        drawing's :class:`~bspline_editor.drawing.CurveEntry`): a curve lies in their convex hull."""
        if entries is None:
            p = self.curve.points
            lo, hi = p.min(axis=0), p.max(axis=0)
        else:
            boxes = np.array([(e.curve.points.min(axis=0), e.curve.points.max(axis=0)) for e in entries])
            lo, hi = boxes[:, 0].min(axis=0), boxes[:, 1].max(axis=0)
        self.view_box.setRange(xRange=(lo[0], hi[0]), yRange=(lo[1], hi[1]), padding=0.06)
        self.view_box.disableAutoRange()

    def show_own_title(self) -> None:
        """The title of the B-spline drawn (after a layer such as :mod:`.erbs_view` showed its own)."""
        self._set_title(self.sampler.curve)

    def point_scene_position(self, index: int) -> QtCore.QPointF:
        """Where control point ``index`` is drawn, in scene coordinates (for tests and scripts)."""
        return self.point_markers.scene_position(index)

    # -- document -> plot ---------------------------------------------------
    def _on_change(self, change: Change) -> None:
        if change.kind != "saved":
            self._follow_mode(change.drawing)  # also while the plot has no pixels: drags depend on it
            self._follow_visibility(change.drawing)
        super()._on_change(change)

    def shows(self, curve) -> bool:
        """Whether the plot draws ``curve`` to the last bit (not while a drag leaves spans as drawn)."""
        return self._drawn_pieces is None and super().shows(curve)

    def _follow(self, change: Change) -> None:
        diff, curve = change.diff, change.curve
        if change.kind == "preview" and self._follow_visible_spans(change):
            return
        exact = self._drawn_pieces is not None  # a drag left spans as drawn: every span exactly now
        if diff.empty and not exact:
            return
        lo, hi = self.sampler.update(curve, diff)
        if diff.layout or diff.weights.size:
            self._set_title(curve)
        if diff.points_moved or diff.weights.size:
            self._draw_points(curve)
        if change.kind == "replace":
            self.fit()
        # without a new layout only the pieces of blocks lo .. hi-1 changed: plan those again
        laid_out = self._relayout(force=diff.layout or exact, changed=None if diff.layout else (lo, hi))
        if not laid_out and exact:
            self._resample()
        elif not laid_out:
            self._draw_curve([(lo, hi)])

    def _resample(self) -> None:
        """Every sample anew from the sampler's curve in the same layout, and drawn."""
        sampler = self.sampler
        sampler.set_counts(sampler.counts.copy(), sampler.windows.copy(), sampler.drawn.copy())
        self._laid_out()

    def _view_changed(self, *args) -> None:
        super()._view_changed(*args)
        if self._drawn_pieces is not None and self.pixel_size() is not None:
            self._resample()  # spans left as drawn are within STILL_PX of the old view's pixels only

    def _follow_visible_spans(self, change: Change) -> bool:
        """A drag's move that reaches the whole curve: recompute only the spans whose Bezier points moved by
        :data:`STILL_PX` pixels or more since they were drawn. False (nothing done) for any other change."""
        diff, curve, sampler = change.diff, change.curve, self.sampler
        pixel = self.pixel_size()
        drawn = self._drawn_pieces
        if (
            diff.layout or diff.weights.size or curve.rational or sampler.curve.rational or pixel is None
            or max(diff.knots.size, diff.points.size) <= LOCAL_LIMIT  # a local change costs little as it is
        ):  # fmt: skip
            return False
        Q = curve.pieces.bezier(0)
        if drawn is None:
            drawn = sampler.curve.pieces.bezier(0).copy()  # the sampler's curve is drawn exactly
        if drawn.shape != Q.shape:
            return False
        shift = np.hypot((Q[..., 0] - drawn[..., 0]) / pixel[0], (Q[..., 1] - drawn[..., 1]) / pixel[1])  # pixels
        moved = np.flatnonzero(shift.max(axis=1) >= STILL_PX)
        self._drawn_pieces = drawn
        drawn[moved] = Q[moved]
        ranges = merged_ranges(moved, moved + 1, len(Q))
        sampler.refresh(curve, ranges)
        if diff.points_moved:
            self._draw_points(curve)
        laid_out = bool(ranges) and self._relayout(changed=(ranges[0][0], ranges[-1][1]))
        if not laid_out:
            self._draw_curve(ranges)
        return True

    def _follow_mode(self, drawing) -> None:
        """Control points draggable (black) unless the drawing is in the through-points mode (grey, fixed)."""
        editable = drawing is None or drawing.fit is None
        if editable == self.point_markers.draggable:
            return
        self.point_markers.draggable = editable
        self.point_markers.set_style(**POINT_LOOK[editable])
        self.point_markers.unsetCursor()
        self.polygon_item.set_pens([cosmetic_pen(POLYGON_COLOUR[editable])])

    def _follow_visibility(self, drawing) -> None:
        """The active curve's items shown unless the drawing hides the active curve (its checkbox in the Curves dock)
        or it is a blending spline (:mod:`.erbs_view` draws it)."""
        shown = drawing is None or (drawing.entry.visible and drawing.entry.erbs is None)
        if shown != self.curve_item.isVisible():
            for item in (self.polygon_item, self.curve_item, self.knot_markers, self.point_markers):
                item.setVisible(shown)

    def _leaves_still(self, diff) -> bool:
        return not (diff.layout or diff.points_moved or diff.weights.size)  # (weights: the points are drawn anew)

    def _redraw_all(self) -> None:
        self._follow_mode(self.document.drawing)
        self.sampler.update(self.curve)  # after a time without pixels: the change is worked out here
        self._set_title(self.curve)
        self._draw_points(self.curve)
        self._relayout(force=True)

    def _set_title(self, curve: Curve) -> None:
        d, n = curve.degree, curve.n
        p, i = (f"p<sub>i mod {n}</sub>", f"i = 0..{n + d - 1}, closed") if curve.closed else ("p<sub>i</sub>", f"i = 0..{n - 1}, open")
        w = p.replace("p", "w", 1)
        if curve.rational:
            formula = f"C(t) = &Sigma; {w} {p} b<sub>{d},i</sub>(t) / &Sigma; {w} b<sub>{d},i</sub>(t), {i}, rational"
        else:
            formula = f"C(t) = &Sigma; {p} b<sub>{d},i</sub>(t), {i}"
        self.show_title(f"{formula}; red: C(t<sub>j</sub>) at the knots")

    def _draw_points(self, curve: Curve) -> None:
        p = curve.points
        self.point_markers.set_positions(p[:, 0], p[:, 1])
        polygon = np.vstack([p, p[:1]]) if curve.closed else p
        self.polygon_item.antialias = len(polygon) <= ANTIALIAS_LIMIT // 4
        self.polygon_item.set_data(polygon[:, 0], polygon[:, 1])

    def _draw_curve(self, ranges=None) -> None:
        """The curve line and the knot markers; with ``ranges`` (``(lo, hi)`` pairs) only those blocks changed (same layout)."""
        sampler = self.sampler
        if ranges is not None and self._drawn_planes is sampler.planes:  # the line holds views of the same samples
            for lo, hi in ranges:
                self.curve_item.samples_changed(int(sampler.offsets[lo]), int(sampler.offsets[hi]))
        else:
            xy = sampler.xy
            self.curve_item.antialias = len(xy) <= ANTIALIAS_LIMIT
            self.curve_item.set_data(xy[:, 0], xy[:, 1], sampler.connect)
            self._drawn_planes = sampler.planes
        knot_xy = self.sampler.knot_points()
        if self.curve.closed:
            knot_xy = knot_xy[:-1]  # C(t_{n+d}) = C(t_d)
        self.knot_markers.set_positions(knot_xy[:, 0], knot_xy[:, 1])

    # -- level of detail ------------------------------------------------------
    def _plan(self, view, pixel, previous: Plan | None, blocks) -> Plan:
        return curve_plan(self.sampler.curve, view, pixel, previous=previous, blocks=blocks)

    def _laid_out(self) -> None:
        self._drawn_pieces = None  # every span sampled from the sampler's curve
        self._draw_curve()

    # -- mouse -> gesture -----------------------------------------------------
    def _begin_gesture(self, index: int, x: float, y: float) -> PointDrag:
        return PointDrag(self.document, index, (x, y))

    def _move_gesture(self, gesture: PointDrag, x: float, y: float) -> None:
        shift = bool(self.drag_modifiers() & QtCore.Qt.KeyboardModifier.ShiftModifier)
        gesture.move((x, y), snap=self.snapping, constrain=shift)  # Shift: horizontal or vertical only
