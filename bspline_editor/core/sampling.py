"""Span-by-span sampling of a curve for drawing, with a cached basis and local updates.

Every knot span ``[t_s, t_{s+1}]`` of the domain gets the same number ``P`` of
parameters ``t_s + (t_{s+1} - t_s) u``, ``u = 0, 1/(P-1), .., 1``, evaluated with
span ``s``'s own polynomial piece (an empty span, ``t_s = t_{s+1}``, repeats the
point ``C(t_s)``). The samples of span ``s`` form block ``s - d`` of arrays shaped
``(spans, P, ...)``, so

* moving control points reuses the cached basis values: one batched product
  ``values[s] @ [c_{s-d} .. c_s]`` per block (:meth:`SpanSampler.update`);
* moving one knot ``t_j`` changes only the polynomial pieces of the spans
  ``j-d .. j+d-1`` (the pieces on span ``s`` use knots ``t_{s-d+1} .. t_{s+d}``),
  so only those blocks (and empty spans that borrow a neighbour's piece) are
  evaluated again: the cost does not grow with the number of points.
"""

from __future__ import annotations

import numpy as np

from .basis import basis_on_spans
from .curve import Curve
from .knots import find_spans

__all__ = ["SpanSampler"]

#: Above this many changed knots or points an update recomputes everything.
_LOCAL_LIMIT = 8


class SpanSampler:
    """Samples of a :class:`Curve` (and of its derivatives) at ``P`` parameters per span.

    Attributes, all shaped by blocks (one block per span of the domain):
    ``t`` ``(S, P)``, ``spans`` ``(S,)`` the span whose piece each block uses,
    ``values`` ``(R+1, S, P, d+1)`` the non-zero basis values and ``R``
    derivatives, ``xy`` ``(R+1, S, P, 2)`` the curve and its derivatives.
    """

    def __init__(self, curve: Curve, samples_per_span: int = 32, derivatives: int = 0):
        if int(samples_per_span) < 2:
            raise ValueError(f"samples_per_span must be at least 2, got {samples_per_span}")
        if int(derivatives) < 0:
            raise ValueError(f"derivatives must be >= 0, got {derivatives}")
        self.samples_per_span = int(samples_per_span)
        self.derivatives = int(derivatives)
        self._u = np.linspace(0.0, 1.0, self.samples_per_span)
        self._rebuild(curve)

    # -- public -------------------------------------------------------------
    @property
    def curve(self) -> Curve:
        return self._curve

    @property
    def span_count(self) -> int:
        return self.t.shape[0]

    def flat_t(self) -> np.ndarray:
        """All sample parameters as one ``(S*P,)`` array (a view)."""
        return self.t.reshape(-1)

    def flat_xy(self, derivative: int = 0) -> np.ndarray:
        """All samples of ``C^(r)`` as one ``(S*P, 2)`` array (a view)."""
        return self.xy[derivative].reshape(-1, 2)

    def update(self, curve: Curve) -> tuple[int, int]:
        """Follow ``curve`` with as little work as possible; return the changed block range ``(lo, hi)``.

        Same degree, kind and size: only the blocks that depend on changed
        knots or points are recomputed. Anything else rebuilds everything.
        """
        old = self._curve
        if (
            curve.degree != old.degree
            or curve.closed != old.closed
            or curve.knots.shape != old.knots.shape
            or curve.points.shape != old.points.shape
        ):
            self._rebuild(curve)
            return 0, self.span_count
        self._curve = curve
        d = curve.degree
        moved_knots = np.flatnonzero(curve.knots != old.knots)
        moved_coeffs = np.flatnonzero(np.any(curve.coefficients != old.coefficients, axis=1))
        if moved_knots.size == 0 and moved_coeffs.size == 0:
            return 0, 0
        if moved_knots.size > _LOCAL_LIMIT or moved_coeffs.size > _LOCAL_LIMIT:
            if moved_knots.size:
                self._evaluate_blocks(0, self.span_count)
            self._combine_blocks(0, self.span_count)
            return 0, self.span_count
        ranges = []
        # knot j reaches the pieces of spans j-d .. j+d-1, and empty spans up to d
        # away borrow a neighbour's piece: spans j-2d .. j+2d-1, blocks = spans - d
        for j in moved_knots:
            ranges.append((j - 3 * d, j + d))
        for c in moved_coeffs:  # c_c multiplies the pieces of spans c .. c+d
            ranges.append((c - 2 * d, c + d + 1))
        lo = max(0, min(r[0] for r in ranges))
        hi = min(self.span_count, max(r[1] for r in ranges))
        if moved_knots.size:
            for a, b in _merge(ranges, self.span_count):
                self._evaluate_blocks(a, b)
        for a, b in _merge(ranges, self.span_count):
            self._combine_blocks(a, b)
        return lo, hi

    # -- internals ----------------------------------------------------------
    def _rebuild(self, curve: Curve) -> None:
        self._curve = curve
        d = curve.degree
        S = len(curve.coefficients) - d
        P = self.samples_per_span
        R = self.derivatives
        self.t = np.empty((S, P))
        self.spans = np.empty(S, dtype=np.intp)
        self.values = np.empty((R + 1, S, P, d + 1))
        self.xy = np.empty((R + 1, S, P, 2))
        self._evaluate_blocks(0, S)
        self._combine_blocks(0, S)

    def _evaluate_blocks(self, lo: int, hi: int) -> None:
        """Parameters and basis values of blocks ``lo .. hi-1`` (spans ``lo+d .. hi-1+d``)."""
        if hi <= lo:
            return
        curve = self._curve
        knots, d = curve.knots, curve.degree
        s = np.arange(lo, hi) + d
        left, right = knots[s], knots[s + 1]
        t = self.t[lo:hi]
        np.multiply((right - left)[:, None], self._u, out=t)
        t += left[:, None]
        t[:, -1] = right  # exactly the knot, not left + (right - left) * 1
        empty = right <= left
        spans = np.where(empty, find_spans(knots, d, left), s)
        self.spans[lo:hi] = spans
        self.values[:, lo:hi] = basis_on_spans(knots, d, t, spans[:, None], self.derivatives)

    def _combine_blocks(self, lo: int, hi: int) -> None:
        """``xy[r, b] = values[r, b] @ [c_{i-d} .. c_i]`` for blocks ``lo .. hi-1``."""
        if hi <= lo:
            return
        curve = self._curve
        d = curve.degree
        windows = curve.coefficients[self.spans[lo:hi, None] - d + np.arange(d + 1)]  # (B, d+1, 2)
        np.matmul(self.values[:, lo:hi], windows, out=self.xy[:, lo:hi])


def _merge(ranges, limit):
    """Sorted, merged, clipped block ranges."""
    out = []
    for a, b in sorted((max(0, a), min(limit, b)) for a, b in ranges):
        if b <= a:
            continue
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out
