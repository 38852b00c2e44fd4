"""The top plot, the page's Figure 6.6: the basis functions ``b_{d,i}`` over the
domain, the knots as red dots (stacked where repeated) that the user drags.

Drawing is bounded by the screen, not by ``n``: the functions of one colour are
one path of one :class:`BasisCurves` item (a connect array breaks it between
functions), each span
gets samples by its on-screen width (:class:`LodSampler`), and a knot move
recomputes only the spans it reaches and redraws only the colours whose
functions changed.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore

from ..core import Curve
from ..document import Change, Document
from ..editing import drag_knot, movable_knot_mask, resolve_stack_index, stack_levels
from .basis_curves import BasisCurves
from .draggable import DraggableMarkers
from ..core.lod_sampling import LodSampler, counts_for_lengths
from .palette import ANTIALIAS_LIMIT, BASIS_COLOURS, KNOT_RED, cosmetic_pen, function_colours
from .plot_style import book_plot

__all__ = ["BasisView"]

#: Height between the dots of a stack of equal knots (basis values are in [0, 1]).
STACK_STEP = 0.055
#: A knot stops this many pixels short of a neighbour it may not join.
FULL_STACK_GAP_PX = 4.0


def _expand_ranges(starts: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """``concatenate([arange(s, s + l) for s, l in zip(starts, lengths)])``, vectorised."""
    total = int(lengths.sum())
    if total == 0:
        return np.zeros(0, dtype=np.int64)
    begin = np.cumsum(lengths) - lengths
    return np.repeat(starts - begin, lengths) + np.arange(total)


class BasisView(QtCore.QObject):
    """Controller of the basis plot: draws from the document, turns knot drags into edits.

    ``plot_widget`` is the ``pyqtgraph.PlotWidget``; :meth:`add_item` puts
    another item (a cursor line, a highlight) into it.
    """

    def __init__(self, document: Document, parent=None):
        super().__init__(parent)
        self.document = document
        self.plot_widget = book_plot("Basis functions", "t", "")
        self.view_box = self.plot_widget.getPlotItem().getViewBox()
        self.view_box.setMouseEnabled(x=True, y=False)
        self.view_box.disableAutoRange()

        self.domain_region = pg.LinearRegionItem(
            # an opaque light grey (on white): a translucent fill costs ~0.4 ms of blending per repaint
            movable=False, brush=pg.mkBrush(241, 241, 241), pen=cosmetic_pen((90, 90, 90), style=QtCore.Qt.PenStyle.DashLine)
        )
        self.domain_region.setZValue(-10)
        self.add_item(self.domain_region)
        self.curves = BasisCurves([cosmetic_pen(colour) for colour in BASIS_COLOURS])
        self.add_item(self.curves)
        self.knot_dots = DraggableMarkers(
            horizontal_only=True, symbol="o", size=9, pen=pg.mkPen(None), brush=pg.mkBrush(*KNOT_RED)
        )
        self.knot_dots.setZValue(10)
        self.add_item(self.knot_dots)
        self.drag_label = pg.TextItem("", color="k", anchor=(0.5, 1.2), fill=pg.mkBrush(255, 255, 255, 220))
        self.drag_label.setZValue(20)
        self.drag_label.hide()
        self.add_item(self.drag_label)

        self.knot_dots.dragStarted.connect(self._drag_started)
        self.knot_dots.dragMoved.connect(self._drag_moved)
        self.knot_dots.dragFinished.connect(self._drag_finished)
        self._drag_stack: int | None = None
        self._drag_index: int | None = None
        self._drag_press_x = 0.0
        self._drag_start_value = 0.0

        self.sampler: LodSampler | None = None
        self._show(document.curve, structural=True)
        self.view_box.sigRangeChanged.connect(self._view_changed)
        self.view_box.sigResized.connect(self._view_changed)
        document.subscribe(self._on_change)

    # -- public -------------------------------------------------------------
    def add_item(self, item) -> None:
        """Add a graphics item to the basis plot (data coordinates: t, value)."""
        self.plot_widget.addItem(item)

    @property
    def curve(self) -> Curve:
        return self.document.curve

    def show_domain(self) -> None:
        """Fit the t axis to the knot vector, with the domain shaded in the middle."""
        k = self.curve.knots
        self.view_box.setRange(xRange=(float(k[0]), float(k[-1])), yRange=(-0.06, 1.1), padding=0.03)

    def knot_scene_position(self, index: int) -> QtCore.QPointF:
        """Where knot ``index``'s dot is drawn, in scene coordinates (for tests and scripts)."""
        x, y = self.knot_dots.data["x"][index], self.knot_dots.data["y"][index]
        return self.knot_dots.mapToScene(QtCore.QPointF(float(x), float(y)))

    # -- document -> plot ---------------------------------------------------
    def _on_change(self, change: Change) -> None:
        old = self.sampler.curve
        new = change.curve
        structural = (
            new.degree != old.degree
            or new.closed != old.closed
            or new.knots.shape != old.knots.shape
            or new.points.shape != old.points.shape
        )
        self._show(new, structural)
        if change.kind == "replace" or (structural and change.kind != "preview"):
            self.show_domain()

    def _show(self, curve: Curve, structural: bool) -> None:
        if structural or self.sampler is None:
            self.colours = function_colours(curve.n, curve.degree, curve.closed)
            if self.sampler is None:
                self.sampler = LodSampler(curve, with_points=False)
                self.show_domain()
            else:
                self.sampler.update(curve)
            self._relayout(force=True)
            self._draw_knots(curve)
            self._set_title(curve)
            return
        moved = np.flatnonzero(curve.knots != self.sampler.curve.knots)
        self.sampler.update(curve)
        if moved.size == 0:
            return
        if not self._relayout():
            self._draw_colours(self._colours_of_knots(moved))
        self._draw_knots(curve)

    def _set_title(self, curve: Curve) -> None:
        d, N, n = curve.degree, len(curve.coefficients), curve.n
        share = f" (b<sub>{d},i+{n}</sub> in the colour of b<sub>{d},i</sub>)" if curve.closed else ""
        self.plot_widget.getPlotItem().setTitle(
            f"Basis functions b<sub>{d},i</sub>(t), i = 0..{N - 1}{share}; "
            f"domain [t<sub>{d}</sub>, t<sub>{N}</sub>] shaded",
            color="k",
        )

    def _desired_counts(self) -> np.ndarray:
        """Samples per span from its on-screen width (2 for spans out of view)."""
        curve = self.sampler.curve
        d = curve.degree
        k = curve.knots
        left, right = k[d : len(curve.coefficients)], k[d + 1 : len(curve.coefficients) + 1]
        px, _ = self.view_box.viewPixelSize()
        (x0, x1), _ = self.view_box.viewRange()
        width_px = (right - left) / max(px, 1e-300)
        counts = counts_for_lengths(width_px, px_per_segment=2.5, most=160)
        counts[(right < x0) | (left > x1)] = 2
        return counts

    def _relayout(self, force: bool = False) -> bool:
        """Lay the samples out anew when the screen asks for more (or far fewer) of them; True if it did."""
        desired = self._desired_counts()
        counts = self.sampler.counts
        if not force and len(counts) == len(desired):
            if not (np.any(desired > counts) or np.any(counts > 3 * desired + 4)):
                return False
        self.sampler.set_counts(_with_headroom(desired))
        self._build_groups()
        self._draw_colours(range(len(BASIS_COLOURS)))
        return True

    def _view_changed(self, *args) -> None:
        self._relayout()

    def _build_groups(self) -> None:
        """For each colour: which samples and basis values its functions' pieces are, in order."""
        s = self.sampler
        curve = s.curve
        d, n, S = curve.degree, curve.n, s.span_count
        N = len(curve.coefficients)
        functions = np.repeat(np.arange(N), d + 1)
        column = np.tile(np.arange(d, -1, -1), N)  # blocks i-d .. i ascending: column d .. 0
        blocks = functions - column
        valid = (blocks >= 0) & (blocks < S)
        functions, column, blocks = functions[valid], column[valid], blocks[valid]
        self.function_colour = np.asarray(self.colours)[np.arange(N) % n] % len(BASIS_COLOURS)
        self._groups = []
        for c in range(len(BASIS_COLOURS)):
            pick = self.function_colour[functions] == c
            f, col, b = functions[pick], column[pick], blocks[pick]
            lengths = s.counts[b]
            samples = _expand_ranges(s.offsets[b], lengths)
            values = samples * (d + 1) + np.repeat(col, lengths)
            connect = np.ones(len(samples), dtype=bool)
            ends = np.flatnonzero(np.diff(f) != 0)  # last piece of each function
            piece_end = np.cumsum(lengths) - 1
            connect[piece_end[ends]] = False
            if len(piece_end):
                connect[piece_end[-1]] = False
            self._groups.append((samples, values, connect))

    def _colours_of_knots(self, moved: np.ndarray):
        """Colours of the functions that a move of knots ``moved`` changes: ``b_{j-d-1} .. b_j`` for each ``j``."""
        d = self.sampler.curve.degree
        N = len(self.function_colour)
        functions = (moved[:, None] + np.arange(-d - 1, 1)).ravel()
        functions = functions[(functions >= 0) & (functions < N)]
        return np.unique(self.function_colour[functions])

    def _draw_colours(self, colours) -> None:
        t = self.sampler.t
        values = self.sampler.values.reshape(-1)
        self.curves.antialias = values.size <= 2 * ANTIALIAS_LIMIT  # all colours together
        for c in colours:
            samples, vidx, connect = self._groups[c]
            self.curves.set_colour(c, t[samples], values[vidx], connect)
        self.curves.finish()

    def _draw_knots(self, curve: Curve) -> None:
        k = curve.knots
        self.knot_dots.set_positions(k, stack_levels(k) * STACK_STEP)
        self.knot_dots.pickable = movable_knot_mask(curve)
        lo, hi = curve.domain
        if self.domain_region.getRegion() != (lo, hi):
            self.domain_region.setRegion((lo, hi))
        if self._drag_index is not None:
            x = float(k[self._drag_index])
            self.drag_label.setText(f"t{_subscript(self._drag_index)} = {x:.4g}")
            self.drag_label.setPos(x, float(stack_levels(k)[self._drag_index] * STACK_STEP + 0.03))

    # -- mouse -> document --------------------------------------------------
    def _drag_started(self, index: int, x: float, y: float) -> None:
        self._drag_stack = index
        self._drag_index = None
        self._drag_press_x = x
        self._drag_start_value = float(self.curve.knots[index])
        self.document.begin_gesture("Move knot")

    def _drag_moved(self, index: int, x: float, y: float) -> None:
        if self._drag_stack is None:
            return
        curve = self.curve
        if self._drag_index is None:
            direction = x - self._drag_press_x
            if direction == 0:
                return
            self._drag_index = resolve_stack_index(curve, self._drag_stack, direction)
            if self._drag_index is None:
                return
            self.drag_label.show()
            self.drag_label.updateTransform(force=True)  # skipped while it was hidden
        target = self._drag_start_value + (x - self._drag_press_x)
        gap = FULL_STACK_GAP_PX * self.view_box.viewPixelSize()[0]
        try:
            new = drag_knot(curve, self._drag_index, target, min_gap=gap)
        except ValueError:
            return
        if new is curve:
            self._draw_knots(curve)  # keep the label on the knot
        else:
            self.document.preview(new)

    def cancel_drag(self) -> bool:
        """Esc during a knot drag: the knot goes back, no undo step. True if a drag was cancelled."""
        if self.knot_dots.cancel_drag() is None:
            return False
        self._drag_stack = None
        self._drag_index = None
        self.drag_label.hide()
        self.document.cancel_gesture()
        return True

    def _drag_finished(self, index: int) -> None:
        self._drag_stack = None
        self._drag_index = None
        self.drag_label.hide()
        self.document.end_gesture()


def _with_headroom(desired: np.ndarray) -> np.ndarray:
    """Counts a little above ``desired`` so that a span growing under a drag does not re-lay out at once."""
    return np.where(desired <= 2, 2, np.ceil(desired * 1.25).astype(np.int64) + 1)


def _subscript(i: int) -> str:
    return str(i).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))
