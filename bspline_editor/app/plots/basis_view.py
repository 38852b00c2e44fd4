"""The top plot, the page's Figure 6.6: the basis functions ``b_{d,i}`` over the
domain, the knots as red dots (stacked where repeated) that the user drags.

Drawing is bounded by the screen, not by ``n``: the functions of one colour are
one path of one :class:`Polylines` item (a connect array breaks it between
functions), each span gets samples by its width on screen (the core's
:func:`~bspline_editor.core.sampling.level_of_detail.basis_plan` for a :class:`LodSampler`),
and a knot move recomputes only the spans it reaches and redraws only the
colours whose functions changed. A move of control points changes nothing here.

For a rational curve the plot draws the rational basis ``R_{d,j} = w_j b_{d,j} / sum_k w_k b_{d,k}``
(the sampler's ``rational_values``) unless :meth:`BasisView.set_rational_shown`
asks for the B-splines ``b_{d,j}``; a change of weights redraws the colours of
the functions it reaches (``R`` on the spans where ``b_{d,i}`` lives).
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore

from ...core import Curve, LodSampler
from ...core.sampling.level_of_detail import Plan, basis_plan
from ...document import Change, Document
from ...editing import movable_knot_mask, stack_levels
from ...editing.gestures import KnotDrag
from ...notation import subscript
from .domain_shade import DomainShade
from .markers import Markers
from .plain_label import PlainLabel
from .palette import (
    ANTIALIAS_LIMIT,
    BASIS_COLOURS,
    KNOT_RED,
    cosmetic_pen,
    function_colours,
)
from .plot_view import PlotView
from .polylines import Polylines

__all__ = ["BasisView", "STACK_STEP"]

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


class BasisView(PlotView):
    """The basis plot: draws from the document, turns knot drags into :class:`KnotDrag` gestures."""

    def __init__(self, document: Document, parent=None):
        super().__init__(document, "Basis functions", "t", "", parent)
        self.view_box.setMouseEnabled(x=True, y=False)
        self.view_box.disableAutoRange()

        self.domain_region = DomainShade(
            # an opaque light grey (on white): a translucent fill costs ~0.4 ms of blending per repaint
            brush=pg.mkBrush(241, 241, 241), pen=cosmetic_pen((90, 90, 90), style=QtCore.Qt.PenStyle.DashLine)
        )
        self.domain_region.setZValue(-10)
        self.add_item(self.domain_region)
        self.curves = Polylines([cosmetic_pen(colour) for colour in BASIS_COLOURS])
        self.add_item(self.curves)
        self.knot_dots = Markers("o", 9, brush=KNOT_RED, draggable=True, horizontal_only=True)
        self.knot_dots.setZValue(10)
        self.add_item(self.knot_dots)
        self.drag_label = PlainLabel(self.view_box, anchor=(0.5, 1.2))  # t_j = value above the dragged knot
        self.drag_label.setZValue(20)
        self.drag_label.hide()
        self._connect_drags(self.knot_dots)
        self.still_items = (self.curves, self.knot_dots)  # blitted while only points move

        self.rational_shown = True  #: draw R_{d,j} for a rational curve (False: the B-splines b_{d,j})
        self._show_layout(document.curve)
        self.show_domain()
        self._start_following()

    # -- public -------------------------------------------------------------
    def show_domain(self) -> None:
        """Fit the t axis to the knot vector, with the domain shaded in the middle."""
        k = self.curve.knots
        self.view_box.setRange(xRange=(float(k[0]), float(k[-1])), yRange=(-0.06, 1.1), padding=0.03)

    def shows(self, curve: Curve) -> bool:
        """The basis functions depend on the degree, the kind and the knots (and the weights of R), not on the points."""
        drawn = self.sampler.curve
        same = (drawn.degree, drawn.closed, drawn.n) == (curve.degree, curve.closed, curve.n) and np.array_equal(
            drawn.knots, curve.knots
        )
        if same and (self.draws_rational(drawn) or self.draws_rational(curve)):
            same = bool(np.array_equal(drawn.weights, curve.weights))
        return same

    def draws_rational(self, curve: Curve | None = None) -> bool:
        """Whether the plot draws the rational basis ``R_{d,j}`` of ``curve`` (default: the drawn one)."""
        curve = self.sampler.curve if curve is None else curve
        return self.rational_shown and curve.rational

    def set_rational_shown(self, shown: bool) -> None:
        """Draw the rational basis ``R_{d,j}`` of a rational curve (True, the default) or the B-splines ``b_{d,j}``."""
        shown = bool(shown)
        if shown == self.rational_shown:
            return
        before = self.draws_rational()
        self.rational_shown = shown
        if self.draws_rational() != before and self.pixel_size() is not None:
            self._relayout(force=True)
        self._set_title(self.sampler.curve)

    def drawn_values(self):
        """The basis values the plot draws, ``(M, d+1)`` as the sampler's ``values`` (``rational_values`` for R)."""
        return self.sampler.rational_values if self.draws_rational() else self.sampler.values

    def show_own_title(self) -> None:
        """The title of the basis drawn (after a layer such as :mod:`.erbs_basis_view` showed its own)."""
        self._set_title(self.sampler.curve)

    def knot_scene_position(self, index: int) -> QtCore.QPointF:
        """Where knot ``index``'s dot is drawn, in scene coordinates (for tests and scripts)."""
        return self.knot_dots.scene_position(index)

    # -- document -> plot ---------------------------------------------------
    def _leaves_still(self, diff) -> bool:
        return not (diff.layout or diff.knots.size or diff.weights.size)

    def _follow(self, change: Change) -> None:
        diff, curve = change.diff, change.curve
        if diff.layout:
            self._show_layout(curve)
            if change.kind != "preview":
                self.show_domain()
        elif diff.knots.size or diff.weights.size:
            was_rational = self.draws_rational()
            lo, hi = self.sampler.update(curve, diff)
            # without new weights only the pieces of blocks lo .. hi-1 changed: plan those again
            laid_out = self._relayout(changed=None if diff.weights.size else (lo, hi))
            if not laid_out and (diff.knots.size or was_rational or self.draws_rational()):
                self._draw_colours(self._colours_changed(diff, curve, was_rational != self.draws_rational()))
            if diff.knots.size:
                self._draw_knots(curve)
            self._set_title(curve)
        elif self.gesture is not None:
            self._draw_knots(curve)  # the drag label follows the gesture's state
        if self.gesture is not None and not self.gesture.active:
            self.drag_label.hide()

    def _redraw_all(self) -> None:
        self._show_layout(self.curve)

    def _show_layout(self, curve: Curve) -> None:
        self.colours = function_colours(curve.n, curve.degree, curve.closed)
        if self.sampler is None:
            self.sampler = LodSampler(curve, with_points=False)
        else:
            self.sampler.update(curve)  # a new layout, or catching up after a time without pixels
        self._relayout(force=True)
        self._draw_knots(curve)
        self._set_title(curve)

    def _set_title(self, curve: Curve) -> None:
        d, N, n = curve.degree, len(curve.coefficients), curve.n
        f = "R" if self.draws_rational(curve) else "b"
        share = f" ({f}<sub>{d},i+{n}</sub> in the colour of {f}<sub>{d},i</sub>)" if curve.closed else ""
        if f == "R":
            name = (
                f"Rational basis functions R<sub>{d},i</sub>(t) = w<sub>i</sub> b<sub>{d},i</sub>(t) / "
                f"&Sigma; w<sub>k</sub> b<sub>{d},k</sub>(t)"
            )
        else:
            name = f"{'B-spline b' if curve.rational else 'B'}asis functions b<sub>{d},i</sub>(t)"
        self.show_title(f"{name}, i = 0..{N - 1}{share}; domain [t<sub>{d}</sub>, t<sub>{N}</sub>] shaded")

    # -- level of detail ------------------------------------------------------
    def _plan(self, view, pixel, previous: Plan | None, blocks) -> Plan:
        (x0, x1, _, _), (px, py) = view, pixel
        return basis_plan(
            self.sampler.curve, (x0, x1), px, pixel_size_y=py, rational=self.draws_rational(), previous=previous, blocks=blocks
        )

    def _laid_out(self) -> None:
        self._build_groups()
        self._draw_colours(range(len(BASIS_COLOURS)))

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
        valid[valid] = s.drawn[blocks[valid]]  # only the pieces on screen (and next to it) are drawn
        functions, column, blocks = functions[valid], column[valid], blocks[valid]
        self.function_colour = np.asarray(self.colours)[np.arange(N) % n] % len(BASIS_COLOURS)
        self._groups = []
        parts = []
        for c in range(len(BASIS_COLOURS)):
            pick = self.function_colour[functions] == c
            f, col, b = functions[pick], column[pick], blocks[pick]
            lengths = s.counts[b]
            samples = _expand_ranges(s.offsets[b], lengths)
            values = samples * (d + 1) + np.repeat(col, lengths)
            connect = s.connect[samples].copy()  # not across a window's cut or a block out of view
            ends = np.flatnonzero(np.diff(f) != 0)  # last piece of each function
            piece_end = np.cumsum(lengths) - 1
            connect[piece_end[ends]] = False
            if len(piece_end):
                connect[piece_end[-1]] = False
            self._groups.append((samples, values, connect))
            parts.append(len(samples))
        # all colours' samples and values back to back: one gather per redraw, every colour a slice of it
        self._all_samples = np.concatenate([g[0] for g in self._groups])
        self._all_values = np.concatenate([g[1] for g in self._groups])
        self._colour_starts = np.concatenate([[0], np.cumsum(parts)]).tolist()

    def _colours_changed(self, diff, curve: Curve, everything: bool):
        """Colours of the functions that ``diff`` changes; all when R became b or back.

        A moved knot ``t_j`` changes ``b_{j-d-1} .. b_j``. With ``R`` drawn it also
        changes the weight function on their spans ``j-d-1 .. j+d``, so every
        ``R_k`` nonzero there: ``k = j-2d-1 .. j+d``. A new weight ``w_i`` changes
        the weight function where ``b_{d,i}`` lives, so ``R_{i-d} .. R_{i+d}``.
        """
        if everything:
            return range(len(BASIS_COLOURS))
        d = curve.degree
        N = len(self.function_colour)
        rational = self.draws_rational()
        reach = [(diff.knots[:, None] + np.arange(-2 * d - 1 if rational else -d - 1, d + 1 if rational else 1)).ravel()]
        if diff.weights.size and rational:
            reach.append((diff.coefficients(curve)[:, None] + np.arange(-d, d + 1)).ravel())
        functions = np.concatenate(reach)
        functions = functions[(functions >= 0) & (functions < N)]
        return np.flatnonzero(np.bincount(self.function_colour[functions], minlength=len(BASIS_COLOURS)))  # np.unique, cheaper

    def _draw_colours(self, colours) -> None:
        values = self.drawn_values().reshape(-1)
        self.curves.antialias = values.size <= 2 * ANTIALIAS_LIMIT  # all colours together
        x, y = self.sampler.t[self._all_samples], values[self._all_values]  # every colour's points in one go
        self.curves.set_lines(colours, x, y, self._colour_starts, [group[2] for group in self._groups])
        self.curves.finish()

    def _draw_knots(self, curve: Curve) -> None:
        k = curve.knots
        levels = stack_levels(k)
        self.knot_dots.set_positions(k, levels * STACK_STEP)
        self.knot_dots.pickable = movable_knot_mask(curve)
        lo, hi = curve.domain
        if self.domain_region.getRegion() != (lo, hi):
            self.domain_region.setRegion((lo, hi))
        gesture = self.gesture
        if gesture is not None and gesture.active and gesture.index is not None:
            j = gesture.index
            x = float(k[j])
            self.drag_label.setText(f"t{subscript(j)} = {x:.4g}")
            self.drag_label.set_data_pos(x, float(levels[j] * STACK_STEP + 0.03))
            if not self.drag_label.isVisible():
                self.drag_label.show()

    # -- mouse -> gesture -----------------------------------------------------
    def _begin_gesture(self, index: int, x: float, y: float) -> KnotDrag:
        return KnotDrag(self.document, index, x)

    def _move_gesture(self, gesture: KnotDrag, x: float, y: float) -> None:
        before = self.document.curve
        pixel = self.pixel_size()
        gesture.move(x, min_gap=FULL_STACK_GAP_PX * pixel[0] if pixel else 0.0, snap=self.snapping)
        if self.document.curve is before:
            self._draw_knots(before)  # the knot stopped (at a neighbour): the label still shows it

    def _gesture_ended(self) -> None:
        self.drag_label.hide()
