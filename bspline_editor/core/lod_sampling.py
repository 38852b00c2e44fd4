"""Samples of a curve with a chosen number of samples per span (level of detail). No Qt.

The views pick the count of each span from its size on screen, so the number
of points drawn is bounded by the screen, not by the number of control points:
span ``s`` (block ``b = s - d`` of the domain) gets ``counts[b] >= 2`` parameters
``t_s + (t_{s+1} - t_s) u``, ``u = 0, 1/(P-1), .., 1``, evaluated with span
``s``'s own polynomial piece (an empty span repeats the point at ``t_s``). The
blocks lie one after another in flat arrays (``offsets[b] .. offsets[b+1]``),
and :meth:`LodSampler.update` recomputes only the blocks that a moved knot or
point reaches, as :class:`bspline_editor.core.SpanSampler` does for a fixed count.
"""

from __future__ import annotations

import numpy as np

from .curve import Curve
from .knots import domain_spans
from .basis import basis_on_spans

__all__ = ["LodSampler", "counts_for_lengths"]

#: Above this many changed knots or points an update recomputes everything.
_LOCAL_LIMIT = 8


def counts_for_lengths(length_px: np.ndarray, px_per_segment: float = 3.0, most: int = 256) -> np.ndarray:
    """Samples per span for pieces ``length_px`` long on screen: one segment per few pixels, 2..``most``."""
    length_px = np.nan_to_num(np.asarray(length_px, float), nan=0.0, posinf=most * px_per_segment)
    return np.clip(np.ceil(length_px / px_per_segment).astype(np.int64) + 1, 2, most)


class LodSampler:
    """Parameters ``t`` (M,), basis values ``values`` (M, d+1) and, if wanted, points ``xy`` (M, 2).

    ``block[m]`` is the block of sample ``m``, ``spans[b] = b + d`` its span, and
    ``values[m, k]`` is ``b_{d, b + k}(t[m])`` with ``b = block[m]``, also in an
    empty span (the functions that are zero there get 0), so that a view can
    draw function ``i`` from column ``i - b`` of blocks ``i-d .. i``.
    """

    def __init__(self, curve: Curve, counts=None, with_points: bool = True, default_count: int = 16):
        self.with_points = with_points
        self.default_count = int(default_count)
        self._curve = curve
        self.set_counts(counts)

    # -- public -------------------------------------------------------------
    @property
    def curve(self) -> Curve:
        return self._curve

    @property
    def span_count(self) -> int:
        """Number of blocks ``S``: spans ``t_d .. t_N`` of the domain."""
        return len(self._curve.coefficients) - self._curve.degree

    @property
    def sample_count(self) -> int:
        return len(self.t)

    def set_counts(self, counts=None) -> None:
        """Lay the samples out anew with ``counts[b]`` samples in block ``b`` (all recomputed)."""
        S = self.span_count
        if counts is None:
            counts = np.full(S, self.default_count)
        counts = np.maximum(np.asarray(counts, dtype=np.int64), 2)
        if counts.shape != (S,):
            raise ValueError(f"expected {S} sample counts, got shape {counts.shape}")
        self.counts = counts
        self.offsets = np.concatenate([[0], np.cumsum(counts)])
        M = int(self.offsets[-1])
        self.block = np.repeat(np.arange(S), counts)
        self.u = (np.arange(M) - self.offsets[:-1][self.block]) / (counts[self.block] - 1)
        self._last = self.offsets[1:] - 1  # last sample of each block: exactly t_{s+1}
        d = self._curve.degree
        self.t = np.empty(M)
        self.spans = np.empty(S, dtype=np.intp)
        self.values = np.empty((M, d + 1))
        self.xy = np.empty((M, 2)) if self.with_points else None
        self._evaluate(0, S)
        self._combine(0, S)

    def update(self, curve: Curve, counts=None) -> tuple[int, int]:
        """Follow ``curve``; return the changed block range ``(lo, hi)`` (``(0, 0)``: nothing changed).

        Same degree, kind and size: only blocks reached by changed knots or
        points are recomputed, keeping the layout. Anything else lays the
        samples out anew, with ``counts`` if given.
        """
        old = self._curve
        if (
            curve.degree != old.degree
            or curve.closed != old.closed
            or curve.knots.shape != old.knots.shape
            or curve.points.shape != old.points.shape
        ):
            self._curve = curve
            self.set_counts(counts)
            return 0, self.span_count
        self._curve = curve
        d, S = curve.degree, self.span_count
        moved_knots = np.flatnonzero(curve.knots != old.knots)
        moved_coeffs = np.flatnonzero(np.any(curve.coefficients != old.coefficients, axis=1))
        if moved_knots.size == 0 and (moved_coeffs.size == 0 or not self.with_points):
            return 0, 0
        if moved_knots.size > _LOCAL_LIMIT or moved_coeffs.size > _LOCAL_LIMIT:
            if moved_knots.size:
                self._evaluate(0, S)
            self._combine(0, S)
            return 0, S
        # knot j reaches the pieces of spans j-d .. j+d-1 and the empty spans that
        # borrow them (up to d away, either side at the domain's end): blocks
        # j-3d .. j+d-1. Point c is multiplied by b_c, which block b holds in
        # column c-b: blocks c-d .. c.
        ranges = [(j - 3 * d, j + d) for j in moved_knots]
        ranges += [(c - d, c + 1) for c in moved_coeffs] if self.with_points else []
        lo = max(0, min(r[0] for r in ranges))
        hi = min(S, max(r[1] for r in ranges))
        if moved_knots.size:
            self._evaluate(lo, hi)
        self._combine(lo, hi)
        return lo, hi

    def knot_points(self) -> np.ndarray:
        """``C(t_d), .., C(t_N)``: the first sample of every block and the last sample."""
        return np.concatenate([self.xy[self.offsets[:-1]], self.xy[-1:]])

    def block_samples(self, lo: int, hi: int) -> slice:
        """The sample slice of blocks ``lo .. hi-1``."""
        return slice(int(self.offsets[lo]), int(self.offsets[hi]))

    # -- internals ----------------------------------------------------------
    def _evaluate(self, lo: int, hi: int) -> None:
        """Parameters and basis values of blocks ``lo .. hi-1`` (spans ``lo+d .. hi-1+d``)."""
        if hi <= lo:
            return
        curve = self._curve
        knots, d = curve.knots, curve.degree
        s, left, right, empty, piece = domain_spans(knots, d, lo, hi)  # an empty span borrows a piece
        self.spans[lo:hi] = s
        sl = self.block_samples(lo, hi)
        local = self.block[sl] - lo
        t = left[local] + (right - left)[local] * self.u[sl]
        t[self._last[lo:hi] - sl.start] = right  # exactly the knot, not left + (right - left) * 1
        self.t[sl] = t
        values = basis_on_spans(knots, d, t, piece[local], 0)[0]
        if np.any(empty):
            # keep column k = b_{s-d+k} in every block: shift the borrowed piece's
            # columns by (piece - s); functions that end or start at the knot are 0 there
            at = np.flatnonzero(empty[local])
            shift = (piece - s)[local[at]]
            cols = np.arange(d + 1) - shift[:, None]
            inside = (cols >= 0) & (cols <= d)
            moved = np.take_along_axis(values[at], np.clip(cols, 0, d), axis=1)
            values[at] = np.where(inside, moved, 0.0)
        self.values[sl] = values

    def _combine(self, lo: int, hi: int) -> None:
        """``xy[m] = sum_k values[m, k] c_{i-d+k}``, ``i = spans[block[m]]``, for blocks ``lo .. hi-1``."""
        if not self.with_points or hi <= lo:
            return
        curve = self._curve
        d = curve.degree
        sl = self.block_samples(lo, hi)
        first = self.spans[self.block[sl]] - d
        coeffs = curve.coefficients
        xy = self.values[sl, 0, None] * coeffs[first]
        for k in range(1, d + 1):
            xy += self.values[sl, k, None] * coeffs[first + k]
        self.xy[sl] = xy
