"""The curve plot of a blending spline (an ERBS curve): the blend, its local curves and their control points.

While the active curve is a blending spline, the curve view's B-spline items (the
approximation's line, polygon and pentagons) are hidden (:class:`CurveView` hides them
for an ERBS entry) and this layer draws instead:

* the blended curve ``c(t) = (1 - B(w)) c_{k-1}(t) + B(w) c_k(t)``, sampled span by span
  (:func:`~bspline_editor.core.sample_erbs`, the same parameters in every span, so a
  change of one local curve changes the samples of its two spans only, bit for bit);
* each local curve ``c_k`` on its interval ``[t_{k-1}, t_{k+1}]`` in its own colour
  (the basis plot's colours, :data:`~bspline_editor.colours.BASIS_COLOURS`, round),
  with its control polygon and its control points (squares, in its colour);
* the red dots ``c(t_k)`` at the knots;
* at each knot point the local curve's handle (:mod:`.local_curve_handles`, all handles one item):
  its square moves the whole local curve, the circle on its tangent arm turns it about the knot
  point, the diamond scales it about the knot point (a
  :class:`~bspline_editor.editing.erbs_drag.LocalCurveDrag`, what it does said in the status bar
  during the drag).

A left-button drag of a local control point is a
:class:`~bspline_editor.editing.erbs_drag.LocalPointDrag`: one undo step, Esc puts it back;
so is a drag of a handle. Only the handles whose knot point or tangent changed are placed again.
The drawing follows the document's ERBS curve (the entry's ``erbs``), redrawn whenever it
is another object. When a blending spline comes into the plot, the view fits the blend and
all local control points (a local curve's points may lie far beyond the blend).
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtGui

from ...colours import ACTIVE_CURVE, BASIS_COLOURS, lighter
from ...core import sample_erbs
from ...core.basis_functions.bernstein import bernstein_matrix
from ...document import Change
from ...editing.erbs_drag import LocalCurveDrag, LocalPointDrag
from ...editing.erbs_moves import knot_points
from .chunked_items import ChunkedLines, joined
from .local_curve_handles import LocalCurveHandles
from .markers import Markers
from .palette import ANTIALIAS_LIMIT, KNOT_RED, cosmetic_pen

__all__ = ["ErbsView", "LOCAL_SAMPLES", "SPAN_SAMPLES", "local_curve_points"]

#: Samples of the blend per span, and of each local curve over its interval.
SPAN_SAMPLES = 48
LOCAL_SAMPLES = 64
#: Spans of the blend, and local curves, drawn by one item: a drag rebuilds and repaints one or two of them.
CHUNK = 32
_GROUPS = len(BASIS_COLOURS)


def local_curve_points(erbs, samples: int = LOCAL_SAMPLES, which=None) -> np.ndarray:
    """``(K, samples, 2)``: each local curve (or each of the local curves ``which``, indices) at ``samples`` even
    parameters of its own domain.

    Bézier local curves of one degree (what ``from_curve`` makes) in one product with the
    Bernstein matrix; others curve by curve (a loop over curves, never over samples)."""
    curves = erbs.local_curves
    which = np.arange(len(curves)) if which is None else np.asarray(which, dtype=int)
    s = np.linspace(0.0, 1.0, samples)
    stack = erbs.bezier_stack()
    if stack is not None:
        d, points = stack  # (K, d + 1, 2)
        return np.matmul(bernstein_matrix(d, s)[None], points[which])  # (len(which), samples, 2), curve by curve
    out = np.empty((len(which), samples, 2))
    for row, j in enumerate(which.tolist()):
        lo, hi = curves[j].domain
        out[row] = curves[j].evaluate(lo + s * (hi - lo))
    return out


def _owners(curves: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """``(sum(counts), 2)``: ``(j, i)`` for every point ``i`` of every curve ``j`` of ``curves``, in order."""
    total = int(counts.sum())
    begin = np.repeat(np.cumsum(counts) - counts, counts)
    return np.column_stack([np.repeat(curves, counts), np.arange(total) - begin]).astype(int)


class _Polygons:
    """The control polygons of ``curves`` as a sequence, each fetched when asked (a drag asks for a few)."""

    def __init__(self, curves):
        self.curves = curves

    def __len__(self) -> int:
        return len(self.curves)

    def __getitem__(self, j: int) -> np.ndarray:
        return self.curves[j].points


class ErbsView(QtCore.QObject):
    """The blending spline layer of ``curve_view`` (a :class:`CurveView`) on ``document``."""

    def __init__(self, document, curve_view, parent=None, status_bar=None):
        super().__init__(parent)
        self.document = document
        self.view = curve_view
        self.status_bar = status_bar
        self.gesture = None
        self._placed = None  # the ErbsCurve the handles were placed for
        self.drawn = None  #: the ErbsCurve drawn, or None
        self._samples = np.zeros((0, SPAN_SAMPLES, 2))  # the blend drawn, span by span
        self._lines = np.zeros((0, LOCAL_SAMPLES, 2))  # the local curves drawn
        dashed = [cosmetic_pen(lighter(c, 0.35), style=QtCore.Qt.PenStyle.DashLine) for c in BASIS_COLOURS]
        # over the B-spline items (hidden meanwhile), under the selection ring
        self.polygon_chunks = ChunkedLines(curve_view, dashed, 3.5, CHUNK)
        self.local_chunks = ChunkedLines(curve_view, [cosmetic_pen(c) for c in BASIS_COLOURS], 3.51, CHUNK)
        self.blend_chunks = ChunkedLines(curve_view, [cosmetic_pen(ACTIVE_CURVE)], 3.52, CHUNK, continuous=True)
        self._chunks = (self.polygon_chunks, self.local_chunks, self.blend_chunks)
        self.knot_markers = Markers("o", 8, brush=KNOT_RED)
        self.point_markers = [Markers("s", 9, brush=c, pen="k", draggable=True) for c in BASIS_COLOURS]
        self._owners: list[np.ndarray] = [np.zeros((0, 2), dtype=int)] * _GROUPS  # (j, i) of each marker
        #: one handle per local curve, at its knot point: over the local curves' items (a nearer control point
        #: takes a press)
        self.handles = LocalCurveHandles(BASIS_COLOURS)
        self.handles.competitor = self._point_distance
        items = [self.knot_markers, *self.point_markers, self.handles]
        for z, item in enumerate(items, start=3):
            item.setZValue(3.5 + 0.01 * z)
            item.hide()
            curve_view.add_item(item, ignore_bounds=item is self.handles)
        self.handles.dragStarted.connect(self._handle_started)
        self.handles.dragMoved.connect(self._drag_moved)
        self.handles.dragFinished.connect(self._drag_finished)
        for group, markers in enumerate(self.point_markers):
            markers.dragStarted.connect(lambda index, x, y, g=group: self._drag_started(g, index, x, y))
            markers.dragMoved.connect(self._drag_moved)
            markers.dragFinished.connect(self._drag_finished)
        curve_view.view_box.sigRangeChanged.connect(self._view_changed)
        curve_view.view_box.sigResized.connect(self._view_changed)
        self._follow(document.drawing)
        document.subscribe(self._on_change)

    # -- public -------------------------------------------------------------
    @property
    def shown(self) -> bool:
        return self.blend_chunks.visible

    def fit(self) -> None:
        """Fit the view to the blend and every local control point (a local curve reaches beyond the blend)."""
        if self.drawn is None:
            return
        p = np.concatenate([self.blend_samples().reshape(-1, 2), *(c.points for c in self.drawn.local_curves)])
        lo, hi = p.min(axis=0), p.max(axis=0)
        self.view.view_box.setRange(xRange=(lo[0], hi[0]), yRange=(lo[1], hi[1]), padding=0.06)

    def local_point_scene_position(self, j: int, i: int) -> QtCore.QPointF:
        """Where point ``i`` of local curve ``j`` is drawn, in scene coordinates (for tests and scripts)."""
        group = j % _GROUPS
        owners = self._owners[group]
        index = int(np.flatnonzero((owners[:, 0] == j) & (owners[:, 1] == i))[0])
        return self.point_markers[group].scene_position(index)

    def blend_samples(self) -> np.ndarray:
        """The drawn samples of the blend, ``(S, SPAN_SAMPLES, 2)`` (span by span)."""
        return self._samples

    # -- document -> plot ---------------------------------------------------
    def _on_change(self, change: Change) -> None:
        if change.kind != "saved":
            self._follow(change.drawing)

    def _view_changed(self, *args) -> None:
        for chunks in self._chunks:
            chunks.uncache()  # a zoom or pan would render every cache anew at every step

    def _follow(self, drawing) -> None:
        entry = drawing.entry
        erbs = entry.erbs if entry.visible else None
        if erbs is None:
            if self.shown:
                self._set_shown(False)
                self.view.show_own_title()
            self.drawn = None
            return
        if erbs is not self.drawn:
            self._draw(erbs)
        if not self.shown:
            self._set_shown(True)
            self.fit()
        self.view.show_title("c(t) = (1 &minus; B(&omega;)) c<sub>k&minus;1</sub>(t) + B(&omega;) c<sub>k</sub>(t), "
                             "&omega; = (t &minus; t<sub>k</sub>) / (t<sub>k+1</sub> &minus; t<sub>k</sub>); "
                             "local curves c<sub>k</sub> in colour; red: c(t<sub>k</sub>)")  # fmt: skip

    def _set_shown(self, shown: bool) -> None:
        for chunks in self._chunks:
            chunks.set_visible(shown)
        for item in (self.knot_markers, *self.point_markers, self.handles):
            item.setVisible(shown)

    def _place_handles(self, erbs) -> None:
        """A handle per local curve at its knot point, its arm along the tangent there. Only the handles of the
        local curves that are other objects or whose knot or interval moved are placed again (the knot point
        ``c_j(t_j)`` depends on nothing else: every derivative of ``B`` vanishes at the knots)."""
        count = len(erbs.local_curves)
        self._make_cache_room()
        old, self._placed = self._placed, erbs
        if old is None or len(self.handles) != count or old.knots.shape != erbs.knots.shape:
            self.handles.set_handles(*knot_points(erbs))
            return
        other = np.array([a is not b for a, b in zip(old.local_curves, erbs.local_curves)])
        moved = old.knots != erbs.knots
        changed = np.flatnonzero(other | moved[:count] | moved[1 : count + 1] | moved[2 : count + 2])
        if changed.size:
            self.handles.move_handles(changed, *knot_points(erbs, changed))

    def _make_cache_room(self) -> None:
        """Room in Qt's pixmap cache (10 MB by default) for the device caches of the blend's, the local curves'
        and their polygons' chunks (about the plot's area each), or they evict each other."""
        ratio = self.view.plot_widget.devicePixelRatioF()
        viewport = self.view.plot_widget.viewport()
        needed = int(10240 + 3 * 4 * viewport.width() * viewport.height() / 1024 * ratio * ratio)
        if QtGui.QPixmapCache.cacheLimit() < needed:
            QtGui.QPixmapCache.setCacheLimit(needed)

    def _draw(self, erbs) -> None:
        """Draw ``erbs``; of the blend only the items of the spans whose samples changed since the last one,
        of the local curves only the items and colour groups of those that are other objects."""
        old, self.drawn = self.drawn, erbs
        curves = erbs.local_curves
        changed = None
        if old is not None and len(old.local_curves) == len(curves):  # e.g. a drag: one local curve is another
            changed = [j for j, (a, b) in enumerate(zip(old.local_curves, curves)) if a is not b]
        samples, spans = self._sampled(old, erbs, changed)
        self._samples = samples
        self.blend_chunks.antialias = samples.size <= 2 * ANTIALIAS_LIMIT
        if spans is None or spans.size:
            self.blend_chunks.draw(samples, np.zeros(len(samples), dtype=int), spans)
        flat = samples.reshape(-1, 2)
        at = flat[::SPAN_SAMPLES] if erbs.closed else np.vstack([flat[::SPAN_SAMPLES], flat[-1:]])  # c(t_k)
        self.knot_markers.set_positions(at[:, 0], at[:, 1])
        self._place_handles(erbs)
        if changed is not None and not changed:
            return
        if changed is None or self._lines.shape[0] != len(curves):
            self._lines = local_curve_points(erbs)
        else:
            self._lines = self._lines.copy()
            self._lines[changed] = local_curve_points(erbs, which=changed)
        lines = self._lines
        colours = np.arange(len(curves)) % _GROUPS
        self.local_chunks.antialias = self.polygon_chunks.antialias = lines.size <= ANTIALIAS_LIMIT
        self.local_chunks.draw(lines, colours, changed)
        self.polygon_chunks.draw(_Polygons(curves), colours, changed)
        groups = range(_GROUPS) if changed is None else sorted({j % _GROUPS for j in changed})
        for group in groups:
            mine = range(group, len(curves), _GROUPS)
            xy, _ = joined([curves[j].points for j in mine])
            self.point_markers[group].set_positions(xy[:, 0], xy[:, 1])
            self._owners[group] = _owners(np.asarray(mine), np.array([curves[j].n for j in mine], dtype=int))

    def _sampled(self, old, erbs, changed) -> tuple[np.ndarray, np.ndarray | None]:
        """The blend's samples ``(S, SPAN_SAMPLES, 2)`` and the spans whose samples are not the drawn ones (``None``:
        draw all). When only local curves ``changed`` are other objects (the knots and ``B`` the same) only their
        spans ``j - 1`` and ``j`` are sampled again (each span is sampled alone, so the others are the same bit for
        bit); else every span, compared with the drawn samples when there are as many."""
        S = erbs.span_count
        same = changed is not None and len(self._samples) == S and old.closed == erbs.closed
        if same and np.array_equal(old.knots, erbs.knots) and old.parameters == erbs.parameters:
            around = np.array(changed, dtype=int)
            around = np.concatenate([around - 1, around])
            around = np.unique(around % S if erbs.closed else around[(around >= 0) & (around < S)])
            samples = self._samples.copy()
            if around.size:
                samples[around] = sample_erbs(erbs, SPAN_SAMPLES, spans=around).xy[0]
            return samples, around[(samples[around] != self._samples[around]).any(axis=(1, 2))]
        samples = sample_erbs(erbs, SPAN_SAMPLES).flat_xy().reshape(-1, SPAN_SAMPLES, 2)
        if changed is not None and samples.shape == self._samples.shape:  # the same parameters: bit for bit elsewhere
            return samples, np.flatnonzero((samples != self._samples).any(axis=(1, 2)))
        return samples, None

    # -- mouse -> gesture -----------------------------------------------------
    def _drag_started(self, group: int, index: int, x: float, y: float) -> None:
        # the colour group on top took the press; the point nearest it of all groups is the one dragged
        # (a neighbour's end point often lies on a knot point, a few pixels from another curve's point)
        j, i = (int(v) for v in self._nearest_owner(group, index, x, y))
        try:
            self.gesture = LocalPointDrag(self.document, j, i, (x, y))
        except ValueError:
            self.gesture = None

    def _nearest_owner(self, group: int, index: int, x: float, y: float) -> np.ndarray:
        """``(j, i)`` of the local control point nearest ``(x, y)`` (data; the view's aspect is 1), of all the
        groups' points; marker ``index`` of ``group`` on a tie."""
        mine = self._owners[group][index]
        if self.drawn is None:
            return mine
        curves = self.drawn.local_curves
        points = np.concatenate([c.points for c in curves])
        distance = np.hypot(points[:, 0] - x, points[:, 1] - y)
        first = np.concatenate([[0], np.cumsum([c.n for c in curves])])
        own = distance[first[mine[0]] + mine[1]]
        best = int(np.argmin(distance))
        if not distance[best] < own:
            return mine
        j = int(np.searchsorted(first, best, side="right") - 1)
        return np.array([j, best - first[j]])

    def _point_distance(self, scene_pos: QtCore.QPointF) -> float:
        """How far (pixels) the local control point that a press at ``scene_pos`` would take is (inf: none)."""
        best = np.inf
        for markers in self.point_markers:
            index = markers.marker_near(scene_pos)
            if index is not None:
                p = markers.scene_position(index)
                best = min(best, float(np.hypot(p.x() - scene_pos.x(), p.y() - scene_pos.y())))
        return best

    def _handle_started(self, j: int, kind: str, x: float, y: float) -> None:
        try:
            self.gesture = LocalCurveDrag(self.document, j, kind, (x, y))
        except ValueError:
            self.gesture = None

    def _drag_moved(self, index: int, x: float, y: float) -> None:
        gesture = self.gesture
        if gesture is not None and gesture.active:
            if isinstance(gesture, LocalPointDrag):
                gesture.move((x, y), snap=self.view.snapping)  # a point snaps as a B-spline's does
            else:
                gesture.move((x, y))
            if isinstance(gesture, LocalCurveDrag) and self.status_bar is not None:
                self.status_bar.showMessage(_said(gesture), 8000)

    def _drag_finished(self, index: int) -> None:
        gesture, self.gesture = self.gesture, None
        if gesture is not None:
            gesture.finish()


def _said(gesture: LocalCurveDrag) -> str:
    """What a handle drag does, for the status bar."""
    j = gesture.j
    if gesture.kind == "move":
        dx, dy = gesture.offset
        return f"Move local curve {j} by ({dx:.4g}, {dy:.4g}) (Esc puts it back)"
    if gesture.kind == "turn":
        return f"Turn local curve {j} by {gesture.angle:.1f}° about its knot point (Esc puts it back)"
    return f"Scale local curve {j} ×{gesture.factor:.3g} about its knot point (Esc puts it back)"
