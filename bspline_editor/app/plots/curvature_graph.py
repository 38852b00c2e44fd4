"""The curvature graph: the signed curvature ``κ(t)`` of the active curve against ``t``, in the basis plot's place.

``κ = (x' y'' − y' x'') / |C'|³`` (positive where the curve turns left; see
:mod:`bspline_editor.core.sampling.differential`) at the samples of one
:class:`~bspline_editor.core.LodSampler` that keeps ``C'`` and ``C''``: each span
of the domain gets samples by its width on the t axis (one segment per
:data:`PX_PER_SEGMENT` pixels, the windows of :func:`~bspline_editor.core.sampling.level_of_detail.basis_plan`
when a span is far wider than the screen). A change of the document is handed
to the sampler with the document's own diff, so a point drag recomputes the
derivatives of the ``d + 1`` spans the point reaches and nothing else, and ``κ``
is worked out again from the kept derivatives (one vectorised expression). The
layout depends on the t axis only: a point drag never lays it out again.

The knots in the domain are red dots on the line ``κ = 0`` (as the basis plot's on the t axis) and, up
to :data:`KNOT_LINES_UP_TO` of them, thin vertical grey lines too (a multiple knot where ``κ`` may jump
shows a vertical step on one); a thousand full-height lines cost a repaint 5 ms, the dots a blit.
While a drag moves the curve the line is drawn without antialiasing (level of detail: its repaint costs
half as much), smooth again at the drag's end. The graph computes nothing while it is hidden (:attr:`CurvatureGraph.shown`
False) and catches up when shown.

:attr:`CurvatureGraph.stack` holds the basis plot and the graph, one shown at a
time; :attr:`CurvatureGraph.toggle` (object name ``curvatureGraphToggle``) picks
the graph. The y axis fits ``κ`` when the graph is shown and at the end of every
edit; during a drag it only widens, so the graph does not jump under the mouse.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from PySide6 import QtWidgets

from ...colours import ACTIVE_CURVE
from ...core import LodSampler
from ...core.sampling.differential import curvature, singular_speed
from ...core.sampling.level_of_detail import Plan, basis_plan, counts_for_lengths
from ...document import Change, Document
from .markers import Markers
from .palette import ANTIALIAS_LIMIT, KNOT_RED, cosmetic_pen
from .plot_view import PlotView
from .polylines import ChunkedLine, Polylines

__all__ = ["CurvatureGraph", "PX_PER_SEGMENT"]

#: One segment of the graph per this many pixels of the t axis.
PX_PER_SEGMENT = 2.0
#: The most samples a span gets.
MOST = 1024
#: The fitted y range leaves out this fraction of the samples at each end (a near-cusp's spike) ...
FIT_QUANTILE = 0.002
#: ... and is widened by this fraction of its height.
FIT_PADDING = 0.08
KNOT_GREY = (200, 200, 200)
#: The knots get vertical lines up to this many distinct ones (more: only their dots).
KNOT_LINES_UP_TO = 200


def _quantiles(values: np.ndarray, qs) -> np.ndarray:
    """``np.quantile(values, qs)`` (its default, linear method, to the bit) from one ``np.partition``: the
    same numbers without ``np.quantile``'s general machinery, which costs a drag step more than the work."""
    n = len(values)
    at = np.asarray(qs, dtype=float) * (n - 1)
    lower = np.floor(at).astype(int)
    upper = np.minimum(lower + 1, n - 1)
    part = np.partition(values, np.unique(np.concatenate([lower, upper])))
    a, b, t = part[lower], part[upper], at - lower
    diff = b - a
    return np.where(t >= 0.5, b - diff * (1 - t), a + diff * t)  # numpy's own lerp, from the nearer end


class CurvatureGraph(PlotView):
    """The signed curvature of ``document``'s active curve against t (see the module's docstring)."""

    def __init__(self, document: Document, basis_plot: QtWidgets.QWidget, parent=None):
        super().__init__(document, "Signed curvature \u03ba(t)", "t", "\u03ba", parent)
        self.plot_widget.setObjectName("curvatureGraph")
        self.view_box.setMouseEnabled(x=True, y=True)
        self.view_box.disableAutoRange()
        self.knot_lines = Polylines([cosmetic_pen(KNOT_GREY)], antialias=False)
        self.axis_line = Polylines([cosmetic_pen((150, 150, 150))], antialias=False)
        self.graph = ChunkedLine(cosmetic_pen(ACTIVE_CURVE))  # a drag rebuilds the chunks it reaches
        self.knot_dots = Markers("o", 6, brush=KNOT_RED)
        for z, item in enumerate((self.knot_lines, self.axis_line, self.graph, self.knot_dots)):
            item.setZValue(z)
            self.add_item(item, ignore_bounds=z != 2)
        self._knots = np.zeros(0)  # the distinct knots in the domain, marked
        self.kappa = np.zeros(0)  #: ``κ`` at the sampler's ``t`` (what the graph draws)
        self.still_items = (self.knot_lines, self.axis_line, self.knot_dots)  # blitted while only points move
        self._drawn_arrays = None  # the (t, κ) arrays the graph line holds
        self._drawn_cache = None  # (drawn, counts, the indices of the samples drawn)
        self._dragging = False  # a drag is moving the curve (the line is drawn without antialiasing)
        self.shown = False
        self.sampler = LodSampler(document.curve, with_points=True, derivatives=2)
        self._stale = True

        self.stack = QtWidgets.QStackedWidget()
        self.stack.setObjectName("basisOrCurvature")
        self.stack.addWidget(basis_plot)
        self.stack.addWidget(self.plot_widget)
        self.toggle = QtWidgets.QCheckBox("Curvature graph \u03ba(t)")
        self.toggle.setObjectName("curvatureGraphToggle")
        self.toggle.setToolTip(
            "In the basis plot's place: the signed curvature of the active curve against t "
            "(positive where it turns left), the knots as grey lines"
        )
        self.toggle.toggled.connect(self.set_shown)
        self.view_box.sigRangeChanged.connect(self._place_lines)
        self._start_following()

    # -- public -------------------------------------------------------------
    def set_shown(self, shown: bool) -> None:
        """Show the graph in the basis plot's place (True) or the basis plot again (False)."""
        shown = bool(shown)
        if self.toggle.isChecked() != shown:
            self.toggle.setChecked(shown)  # (comes back here)
            return
        self.shown = shown
        self.stack.setCurrentIndex(1 if shown else 0)
        if shown:
            self.sampler.update(self.curve)  # catch up: the changes while hidden were not followed
            self._stale = False
            self.show_domain(fit_y=False)
            self._redraw_all()

    def show_domain(self, fit_y: bool = True) -> None:
        """The t axis over the knot vector (as the basis plot's), and the y axis fitted to ``κ`` if ``fit_y``."""
        k = self.curve.knots
        self.view_box.setRange(xRange=(float(k[0]), float(k[-1])), padding=0.03)
        if fit_y:
            self.fit_y()

    def fit_y(self, widen_only: bool = False, samples: slice = slice(None)) -> None:
        """Fit the y axis to ``κ`` over the samples drawn (the extreme :data:`FIT_QUANTILE` left out); with
        ``widen_only`` only if ``κ`` of ``samples`` (e.g. the ones a drag step changed) leaves the range shown."""
        if widen_only:
            part = self.kappa[samples]
            (_, _), (y0, y1) = self.view_box.viewRange()
            if part.size == 0 or (part.min() >= y0 and part.max() <= y1):
                return
        kappa = self.kappa[self._drawn_samples()] if len(self.kappa) else self.kappa
        if kappa.size == 0:
            lo, hi = -1.0, 1.0
        else:
            lo, hi = (float(v) for v in _quantiles(kappa, (FIT_QUANTILE, 1.0 - FIT_QUANTILE)))
            lo, hi = min(lo, 0.0), max(hi, 0.0)  # κ = 0 always in view
            pad = FIT_PADDING * (hi - lo) or 1.0
            lo, hi = lo - pad, hi + pad
        if widen_only:
            if lo >= y0 and hi <= y1:
                return  # the fit lies inside the range shown (the samples beyond it are the spike left out)
            lo, hi = min(lo, y0), max(hi, y1)
        self.view_box.setYRange(lo, hi, padding=0.0)

    def data(self) -> tuple[np.ndarray, np.ndarray]:
        """``(t, κ)`` as drawn (copies)."""
        return self.sampler.t.copy(), self.kappa.copy()

    # -- document -> graph ----------------------------------------------------
    def _on_change(self, change: Change) -> None:
        if change.kind == "saved":
            return
        if not self.shown:
            self._stale = True  # computed when shown
            return
        super()._on_change(change)

    def _follow(self, change: Change) -> None:
        diff, curve = change.diff, change.curve
        self._set_dragging(change.kind == "preview")
        if diff.empty:
            return
        lo, hi = self.sampler.update(curve, diff)
        if diff.layout:
            self._relayout(force=True)
            if change.kind != "preview":
                self.show_domain()
            return
        laid_out = diff.knots.size and self._relayout(changed=(lo, hi))
        if not laid_out:
            self._draw(lo, hi)
        if diff.knots.size:
            self._mark_knots()
        if hi > lo:
            part = self.sampler.block_samples(lo, hi) if not laid_out else slice(None)
            self.fit_y(widen_only=change.kind == "preview", samples=part)

    def _set_dragging(self, dragging: bool) -> None:
        """Level of detail: while a drag moves the curve the graph's line is drawn without antialiasing (its
        repaint at every move costs half as much); the drag's end draws it smooth again."""
        self._dragging = dragging
        smooth = not dragging and len(self.kappa) <= ANTIALIAS_LIMIT
        if self.graph.antialias != smooth:
            self.graph.antialias = smooth
            self.graph.update()

    def _leaves_still(self, diff) -> bool:
        return not (diff.layout or diff.knots.size)

    def _redraw_all(self) -> None:
        if not self.shown:
            self._stale = True  # (the view changed while hidden)
            return
        self.sampler.update(self.curve)
        self._relayout(force=True)
        self.fit_y()

    # -- level of detail ------------------------------------------------------
    def _plan(self, view, pixel, previous: Plan | None, blocks) -> Plan:
        """The basis plot's windows and blocks drawn, with a segment every :data:`PX_PER_SEGMENT` pixels of each
        span's part on screen (the counts depend on the t axis only: a zoom of κ or a point drag keeps them)."""
        (t0, t1, _, _), (pt, _) = view, pixel
        plan = basis_plan(self.sampler.curve, (t0, t1), pt, previous=previous, blocks=blocks)
        if not plan.drawable:
            return plan
        width = self.sampler.curve.basis_pieces.width
        span_px = width / pt * (plan.windows[:, 1] - plan.windows[:, 0])
        counts = np.where(plan.visible, counts_for_lengths(span_px, PX_PER_SEGMENT, MOST), 2)
        return replace(plan, counts=counts)

    def _view_changed(self, *args) -> None:
        """A new y range alone (a fit of κ, a zoom of κ) keeps the samples: they depend on the t axis only."""
        last, pixel = self._plan_of, self.pixel_size()
        if not self._stale and last is not None and pixel is not None:
            x0, x1, _, _ = self.view_rect()
            if last[1][:2] == (x0, x1) and last[2][0] == pixel[0]:
                return
        super()._view_changed(*args)

    def _laid_out(self) -> None:
        self.kappa = np.zeros(self.sampler.sample_count)
        self._draw(0, self.sampler.span_count)
        self._mark_knots()

    def _drawn_samples(self) -> np.ndarray:
        """The indices of the samples drawn (kept while the layout's arrays stay: a drag's steps reuse them)."""
        s = self.sampler
        kept = self._drawn_cache
        if kept is None or kept[0] is not s.drawn or kept[1] is not s.counts:
            kept = self._drawn_cache = (s.drawn, s.counts, np.repeat(s.drawn, s.counts))
        return kept[2]

    def _draw(self, lo: int, hi: int) -> None:
        """κ on blocks ``lo .. hi-1`` from the sampler's derivatives, and the graph drawn."""
        s = self.sampler
        if len(self.kappa) != s.sample_count:
            self.kappa = np.zeros(s.sample_count)
            lo, hi = 0, s.span_count
        if hi > lo:
            part = s.block_samples(lo, hi)
            first, second = s.derivative_xy(1)[part], s.derivative_xy(2)[part]
            self.kappa[part], _ = curvature(first, second, singular_speed(s.curve))
        if self._drawn_arrays is not None and self._drawn_arrays[0] is s.t and self._drawn_arrays[1] is self.kappa:
            self.graph.samples_changed(int(s.offsets[lo]), int(s.offsets[hi]))  # the same arrays, new values
            return
        self.graph.antialias = len(self.kappa) <= ANTIALIAS_LIMIT and not self._dragging
        self.graph.set_data(s.t, self.kappa, s.connect)
        self._drawn_arrays = (s.t, self.kappa)

    def _mark_knots(self) -> None:
        """The knots' dots (and lines) for the sampler's curve."""
        self._knots = np.unique(self.sampler.curve.knot_values_in_domain())
        self.knot_dots.set_positions(self._knots, np.zeros(len(self._knots)))
        self._place_lines()

    def _place_lines(self, *_) -> None:
        """The knot lines over the y range shown, and the line ``κ = 0`` over the t range shown."""
        if not self.shown:
            return
        (x0, x1), (y0, y1) = self.view_box.viewRange()
        knots = self._knots if len(self._knots) <= KNOT_LINES_UP_TO else np.zeros(0)
        x = np.repeat(knots, 2)
        y = np.tile([y0, y1], len(knots))
        self.knot_lines.set_data(x, y, np.tile([True, False], len(knots)))
        self.axis_line.set_data(np.array([x0, x1]), np.zeros(2))
