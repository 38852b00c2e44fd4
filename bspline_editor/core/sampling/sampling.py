"""The one span-by-span sampler the editor draws from: a count (and a window) per span, derivatives, local updates.

Block ``b`` is span ``s = b + d`` of the domain; :class:`.sample_layout.SampleLayout`
says where its samples lie (``counts[b]`` of them over the window ``[u0, u1]`` of
the span: the whole span by default, only the part on screen when a view is
zoomed far in, see :mod:`.level_of_detail`) and evaluates Bezier pieces there.

Every piece comes from the curve's cached Bezier form (:mod:`.pieces`), so the
sampler computes no basis itself: moved control points redo only the products of
the blocks they reach (``d + 1`` per point); a moved knot redoes ``2d`` blocks
(more next to empty spans), and the curve's pieces themselves were updated just
as locally when the new curve was made. :meth:`LodSampler.update` takes the
:class:`~bspline_editor.core.curve.changes.CurveChange` the document computed (or
computes it once).

A rational curve is sampled in homogeneous coordinates ``A^(k)`` and projected
by the quotient rule (Piegl & Tiller eq. 4.8). The weight function ``w(t)`` and
its derivatives do not change when only points move, so they are kept: a point
drag costs what it costs on a polynomial curve, plus one division.

:class:`~bspline_editor.core.sampling.span_sampler.SpanSampler` is the fixed-count
front of the same sampler, with ``(spans, P, ...)``-shaped views.
"""

from __future__ import annotations

from math import comb

import numpy as np

from ..basis_functions.knots import merged_ranges, parameter_grid
from ..basis_functions.rational import weight_scale
from ..checks import check_integer
from ..curve.changes import CurveChange
from ..curve.curve import Curve, check_curve
from ..curve.pieces import LOCAL_LIMIT, knot_blocks, own_columns, point_blocks
from .sample_layout import SampleLayout

__all__ = ["LodSampler", "sample_parameters"]


def sample_parameters(curve: Curve, samples_per_span: int) -> np.ndarray:
    """``samples_per_span`` even parameters in each non-empty span of the domain, plus its right end."""
    return parameter_grid(np.unique(check_curve(curve).knot_values_in_domain()), samples_per_span)


class LodSampler:
    """Samples of a :class:`Curve` with a chosen count (and window) per span.

    Arrays, ``M`` samples in all: ``t`` ``(M,)`` the parameters, ``block`` ``(M,)``
    the block of each sample, ``xy`` ``(M, 2)`` the curve (``None`` when
    ``with_points`` is False), :meth:`derivative_xy` its derivatives up to
    ``derivatives``, ``values`` ``(M, d+1)`` the B-spline basis values with column
    ``k`` of block ``b`` the function ``b_{d,b+k}`` (also in an empty span, where
    the functions that are zero get 0), so that a view can draw function ``i``
    from column ``i - b`` of blocks ``i-d .. i``; ``rational_values`` the same
    columns of the rational basis ``R_{d,b+k}`` (``values`` for a polynomial
    curve). ``spans[b] = b + d``. ``connect`` ``(M,)`` says which sample joins the
    next one in a drawn polyline (not across a window's cut nor within blocks
    laid out as not drawn).
    """

    def __init__(self, curve: Curve, counts=None, with_points: bool = True, default_count: int = 16,
                 derivatives: int = 0, windows=None, drawn=None):
        self.with_points = bool(with_points)
        self.default_count = check_integer("default_count", default_count, 2)
        self.derivatives = check_integer("derivatives", derivatives, 0)
        self._curve = check_curve(curve)
        self.set_counts(counts, windows, drawn)

    # -- the layout -----------------------------------------------------------
    @property
    def curve(self) -> Curve:
        return self._curve

    @property
    def span_count(self) -> int:
        """Number of blocks ``S``: spans ``t_d .. t_N`` of the domain."""
        return self._curve.span_count

    @property
    def sample_count(self) -> int:
        return len(self.t)

    @property
    def spans(self) -> np.ndarray:
        """``spans[b] = b + d``: the span of each block."""
        return np.arange(self.span_count) + self._curve.degree

    counts = property(lambda self: self.layout.counts, doc="``(S,)`` samples per block.")
    windows = property(lambda self: self.layout.windows, doc="``(S, 2)`` the part ``[u0, u1]`` of each span sampled.")
    drawn = property(lambda self: self.layout.drawn, doc="``(S,)`` the blocks a view draws.")
    offsets = property(lambda self: self.layout.offsets, doc="``(S+1,)``: block ``b`` is samples ``offsets[b] ..``.")
    block = property(lambda self: self.layout.block, doc="``(M,)`` the block of each sample.")
    connect = property(lambda self: self.layout.connect, doc="``(M,)`` whether sample ``m`` joins ``m + 1``.")

    def block_samples(self, lo: int, hi: int) -> slice:
        """The sample slice of blocks ``lo .. hi-1``."""
        return self.layout.block_samples(lo, hi)

    def set_counts(self, counts=None, windows=None, drawn=None) -> None:
        """Lay the samples out anew: ``counts[b]`` samples over ``windows[b]`` of block ``b`` (all recomputed).

        ``drawn[b] = False`` marks a block the view does not draw (its samples
        are not joined in :attr:`connect`).
        """
        S = self.span_count
        self.layout = SampleLayout(S, np.full(S, self.default_count) if counts is None else counts, windows, drawn)
        M = self.layout.sample_count
        self.t = np.empty(M)
        self._allocate_planes()
        self._values = self._rational_values = None
        self._values_dirty, self._rational_dirty = [], []  # block ranges to recompute when next asked for
        self._parameters(0, S)
        if self.with_points:
            self._points(0, S, weights=True)

    def _allocate_planes(self) -> None:
        """``planes`` ``(R+1, 2, M)``: x and y of ``C^(r)``; for a rational curve a view of ``(R+1, 3, M)``
        whose third row holds the weight function ``w^(r)(t)`` (kept while only points move)."""
        R, d = self.derivatives, self._curve.degree
        rows = 3 if self._curve.rational else 2
        M = self.layout.sample_count if self.with_points else 0
        self._homogeneous = (np.empty if R <= d else np.zeros)((R + 1, rows, M))
        self.planes = self._homogeneous[:, :2]
        if rows == 3:
            self._inverse_weight = np.empty(M)

    # -- samples --------------------------------------------------------------
    @property
    def xy(self) -> np.ndarray | None:
        """``(M, 2)``: ``xy[m] = C(t[m])`` (a view of :attr:`planes`; ``xy[:, 0]`` is contiguous)."""
        return self.planes[0].T if self.with_points else None

    def derivative_xy(self, r: int) -> np.ndarray:
        """``(M, 2)``: the ``r``-th derivative ``C^(r)`` at the samples, ``r <= derivatives``."""
        r = check_integer("derivative", r, 0)
        if r > self.derivatives or not self.with_points:
            raise ValueError(f"this sampler keeps derivatives up to {self.derivatives}, asked for {r}")
        return self.planes[r].T

    @property
    def values(self) -> np.ndarray:
        """``(M, d+1)`` B-spline basis values (computed when first asked for after a change)."""
        if self._values is None:
            self._values = np.empty((self.sample_count, self._curve.degree + 1))
            self._values_dirty = [(0, self.span_count)]
        for lo, hi in self._values_dirty:
            self._basis_blocks(0, lo, hi, self._values, own=True)
        self._values_dirty = []
        return self._values

    @property
    def rational_values(self) -> np.ndarray:
        """``(M, d+1)`` rational basis values ``R_{d,b+k} = w_{b+k} b_{d,b+k} / sum_j w_{b+j} b_{d,b+j}``.

        Computed when first asked for, then only on the blocks a change reached
        (``R`` does not depend on the weights' common scale).
        """
        curve = self._curve
        if not curve.rational:
            return self.values
        values = self.values
        if self._rational_values is None:
            self._rational_values = np.empty_like(values)
            self._rational_dirty = [(0, self.span_count)]
        d = curve.degree
        w = curve.coefficient_weights * weight_scale(curve.weights) if self._rational_dirty else None
        for lo, hi in self._rational_dirty:
            sl = self.block_samples(lo, hi)
            columns = np.repeat(np.arange(lo, hi), self.counts[lo:hi])[:, None] + np.arange(d + 1)
            weighted = values[sl] * w[columns]
            np.divide(weighted, weighted.sum(axis=1, keepdims=True), out=self._rational_values[sl])
        self._rational_dirty = []
        return self._rational_values

    def knot_points(self) -> np.ndarray:
        """``C(t_d), .., C(t_N)``: the ends of every span's piece (exact, whatever the windows)."""
        Q = self._curve.pieces.bezier(0)
        ends = np.concatenate([Q[:, 0], Q[-1:, -1]])
        return ends[:, :2] / ends[:, 2:] if self._curve.rational else ends

    def basis_values(self, lo: int = 0, hi: int | None = None, derivative: int = 0) -> np.ndarray:
        """The ``r``-th derivative of the non-zero basis functions at the samples of blocks ``lo .. hi-1``, ``(m, d+1)``.

        Column ``k`` is ``b_{d,w+k}`` with ``w`` the block, or for an empty block the
        block of the piece it repeats (``curve.basis_pieces.window_start``).
        """
        S = self.span_count
        hi = S if hi is None else hi
        if not (0 <= lo <= hi <= S):
            raise ValueError(f"block range {lo}..{hi} is outside 0..{S}")
        r = check_integer("derivative", derivative, 0)
        out = np.zeros((self.sample_count, self._curve.degree + 1))
        if r <= self._curve.degree:
            self._basis_blocks(r, lo, hi, out, own=False)
        return out[self.block_samples(lo, hi)]

    # -- following the curve --------------------------------------------------
    def update(self, curve: Curve, change: CurveChange | None = None, counts=None) -> tuple[int, int]:
        """Follow ``curve``; return the changed block range ``(lo, hi)`` (``(0, 0)``: nothing changed).

        ``change`` is the :class:`CurveChange` from the sampler's curve to
        ``curve`` (computed here when not given). Same layout: only blocks that
        changed knots, points or weights reach are recomputed. A new layout
        (degree, kind, size) lays the samples out anew, with ``counts`` if given.
        """
        curve = check_curve(curve)
        old = self._curve
        if change is None:
            change = CurveChange.between(old, curve)
        self._curve = curve
        if change.layout:
            self.set_counts(counts)
            return 0, self.span_count
        d, S = curve.degree, self.span_count
        ranges = []
        if change.knots.size > LOCAL_LIMIT:
            ranges = [(0, S)]
        elif change.knots.size:
            ranges = curve.basis_pieces.changed_from(old.basis_pieces)  # known when the curve was made from old
            if ranges is None:
                ranges = knot_blocks(d, change.knots, old.basis_pieces.empty, curve.basis_pieces.empty)
        for lo, hi in ranges:
            self._parameters(lo, hi)
        if ranges and self._values is not None:
            self._values_dirty = _union(self._values_dirty, ranges, S)
        weighted = ranges  # blocks whose weight function changed
        if curve.rational != old.rational:  # the planes change their shape: everything anew
            self._rational_values = None
            self._allocate_planes()
            weighted = [(0, S)]
        elif change.weights.size:
            reach = _union(ranges, self._coefficient_blocks(curve, change.weights), S)
            self._mark_rational(reach)
            # a new common scale changes every homogeneous row, not R
            weighted = [(0, S)] if weight_scale(curve.weights) != weight_scale(old.weights) else reach
        else:
            self._mark_rational(ranges)
        if self.with_points:
            moved = change.coefficients(curve)
            if moved.size > LOCAL_LIMIT:
                ranges = [(0, S)]
            elif moved.size:
                ranges = _union(ranges, point_blocks(curve.basis_pieces, moved), S)
            ranges = _union(ranges, weighted, S) if weighted is not ranges else ranges
            for lo, hi in ranges:
                self._points(lo, hi, weights=any(a < hi and lo < b for a, b in weighted))
        if not ranges:
            return 0, 0
        return ranges[0][0], ranges[-1][1]

    def refresh(self, curve: Curve, ranges) -> None:
        """Follow ``curve`` (the same layout, polynomial like the sampler's) recomputing only the blocks of
        ``ranges`` (``(lo, hi)`` pairs); every other block keeps the samples of the curve it was computed from.

        For a view that knows those blocks' pieces moved by less than it can show
        (a drag that moves every knot and point by a fraction of a pixel far away);
        it must recompute them later (``refresh(curve, [(0, span_count)])``).
        """
        curve = check_curve(curve)
        old = self._curve
        same = (old.degree, old.closed, old.n, old.knots.shape) == (curve.degree, curve.closed, curve.n, curve.knots.shape)
        if not same or curve.rational or old.rational:
            raise ValueError("refresh needs two polynomial curves of the same layout")
        self._curve = curve
        S = self.span_count
        ranges = [(max(0, int(lo)), min(S, int(hi))) for lo, hi in ranges if hi > lo]
        for lo, hi in ranges:
            self._parameters(lo, hi)
            if self.with_points:
                self._points(lo, hi, weights=False)
        if ranges and self._values is not None:
            self._values_dirty = _union(self._values_dirty, ranges, S)

    def _coefficient_blocks(self, curve: Curve, points: np.ndarray):
        """The blocks that the coefficients of points ``points`` (with their wrapped copies) reach."""
        moved = CurveChange(False, points=points).coefficients(curve)
        if moved.size > LOCAL_LIMIT:
            return [(0, self.span_count)]
        return point_blocks(curve.basis_pieces, moved)

    # -- internals ------------------------------------------------------------
    def _mark_rational(self, ranges: list) -> None:
        """Recompute the rational basis values of block ``ranges`` when next asked for."""
        if ranges and self._rational_values is not None:
            self._rational_dirty = _union(self._rational_dirty, ranges, self.span_count)

    def _parameters(self, lo: int, hi: int) -> None:
        basis = self._curve.basis_pieces
        d = self._curve.degree
        self.layout.parameters(basis.left, basis.width, self._curve.knots[d + 1 :], lo, hi, self.t)

    def _basis_blocks(self, r: int, lo: int, hi: int, out: np.ndarray, own: bool) -> None:
        """Basis values (``r``-th derivatives) of blocks ``lo .. hi-1``; with ``own`` an empty block's in its own columns."""
        if hi <= lo:
            return
        basis = self._curve.basis_pieces
        Z = basis.bezier(r)[lo:hi]
        empty = basis.empty[lo:hi] if basis.empty_count else None
        if own and empty is not None and empty.any():
            at = np.flatnonzero(empty)
            Z = Z.copy()
            Z[at] = own_columns(Z[at], basis, lo + at)
        self.layout.evaluate(Z, lo, hi, out, True, empty)

    def _points(self, lo: int, hi: int, weights: bool) -> None:
        """The curve and its derivatives on blocks ``lo .. hi-1`` (a rational curve's weight function too if ``weights``)."""
        if hi <= lo:
            return
        curve = self._curve
        pieces, d = curve.pieces, curve.degree
        basis = pieces.basis
        empty = basis.empty[lo:hi] if basis.empty_count else None
        top = min(self.derivatives, d)
        if not curve.rational:
            for r in range(top + 1):
                self.layout.evaluate(pieces.bezier(r)[lo:hi], lo, hi, self.planes[r], False, empty)
            return
        H = self._homogeneous
        for r in range(top + 1):
            Q = pieces.bezier(r)[lo:hi]
            if weights:  # x, y and the weight function in one product
                self.layout.evaluate(Q, lo, hi, H[r], False, empty)
            else:
                self.layout.evaluate(Q[..., :2], lo, hi, self.planes[r], False, empty)
        sl = self.block_samples(lo, hi)
        w = H[:, 2, sl]
        if weights:
            np.divide(1.0, w[0], out=self._inverse_weight[sl])
        inverse = self._inverse_weight[sl]
        for k in range(self.derivatives + 1):  # C^(k) = (A^(k) - sum_i C(k,i) w^(i) C^(k-i)) / w
            c = self.planes[k][:, sl]
            if k > d:
                c[...] = 0.0
            for i in range(1, min(k, d) + 1):
                c -= comb(k, i) * w[i] * self.planes[k - i][:, sl]
            c *= inverse


def _union(a: list, b: list, limit: int) -> list:
    """The union of two lists of block ranges, merged."""
    both = a + b
    return merged_ranges([r[0] for r in both], [r[1] for r in both], limit)
