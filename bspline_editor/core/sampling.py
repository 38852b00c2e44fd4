"""Span-by-span sampling of a curve for drawing, with a cached basis and local updates.

Every knot span ``[t_s, t_{s+1}]`` of the domain gets the same number ``P`` of
parameters ``t = t_s + h u``, ``h = t_{s+1} - t_s``, ``u = 0, 1/(P-1), .., 1``,
evaluated with span ``s``'s own polynomial piece (an empty span, ``h = 0``,
repeats the point ``C(t_s)``). The samples of span ``s`` form block ``s - d`` of
arrays shaped ``(spans, P, ...)``.

On a span each basis function is a polynomial of degree ``d`` in ``u``. The
sampler evaluates the page's Algorithm 3 at ``d + 1`` Chebyshev-Lobatto nodes
of the span and turns those values into Bezier (Bernstein) coefficients
``Z_s`` (a well-conditioned ``(d+1) x (d+1)`` solve, condition number below 65
for ``d <= 7``). Then

* the curve piece is the Bezier curve with points ``Q_s = Z_s [c_{s-d} .. c_s]``,
  and all samples are one product with the fixed Bernstein matrix
  ``E[p, k] = B_{d,k}(u_p)``. The ``r``-th derivative is a polynomial of degree
  ``d - r``: its own Bezier form comes the same way from Algorithm 4's
  derivative values at ``d - r + 1`` nodes (differentiating the Bezier form
  instead would lose digits at high degree);
* moving control points reuses ``Z_s``: only ``Q_s`` and the product are redone;
* moving one knot ``t_j`` changes only the pieces of spans ``j-d .. j+d-1``
  (span ``s`` uses knots ``t_{s-d+1} .. t_{s+d}``), so only those blocks (and
  empty spans that borrow a neighbour's piece) are evaluated again: the cost
  does not grow with the number of points.

A sample stands for the exact parameter ``t_s + h u_p``; ``t`` holds it rounded
to a double, which on a very short span moves ``u`` by about ``eps |t| / h``.
"""

from __future__ import annotations

import numbers
from math import comb

import numpy as np

from .basis import basis_on_spans
from .curve import Curve
from .knots import domain_spans

__all__ = ["SpanSampler"]

#: Above this many changed knots or points an update recomputes everything.
_LOCAL_LIMIT = 8


def bernstein_matrix(degree: int, u: np.ndarray, derivative: int = 0) -> np.ndarray:
    """``E[p, k] = d^r/du^r B_{d,k}(u_p)``, the Bernstein polynomials of degree ``d`` (or a derivative)."""
    d, r = degree, derivative
    u = np.asarray(u, dtype=float)[:, None]
    if r > d:
        return np.zeros((u.shape[0], d + 1))
    # d^r/du^r B_{d,k} = d!/(d-r)! sum_j (-1)^(r-j) C(r,j) B_{d-r,k-j}
    m = d - r
    k = np.arange(m + 1)
    low = np.array([comb(m, i) for i in k], dtype=float) * u**k * (1.0 - u) ** (m - k)
    out = np.zeros((u.shape[0], d + 1))
    scale = 1.0
    for i in range(r):
        scale *= d - i
    for j in range(r + 1):
        out[:, j : j + m + 1] += (-1) ** (r - j) * comb(r, j) * low
    return scale * out


def _count(name: str, value, minimum: int) -> int:
    """``value`` as an int >= ``minimum``, or a ``ValueError`` naming ``name``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral,)):
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value}")
    return int(value)


def _check_curve(curve) -> Curve:
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    return curve


class SpanSampler:
    """Samples of a :class:`Curve` (and of its derivatives) at ``P`` parameters per span.

    Attributes, shaped by blocks (one block per span of the domain):
    ``t`` ``(S, P)`` the parameters, ``spans`` ``(S,)`` the span whose piece each
    block uses, ``xy`` ``(R+1, S, P, 2)`` the curve and its first ``R``
    derivatives (a view of ``planes``, ``(R+1, 2, S, P)``, where x and y are
    each contiguous, as plotting wants them). :meth:`basis_values` gives the
    non-zero basis values.
    """

    def __init__(self, curve: Curve, samples_per_span: int = 32, derivatives: int = 0):
        self.samples_per_span = _count("samples_per_span", samples_per_span, 2)
        self.derivatives = _count("derivatives", derivatives, 0)
        self._u = np.linspace(0.0, 1.0, self.samples_per_span)
        self._degree = None
        self._rebuild(_check_curve(curve))

    # -- public -------------------------------------------------------------
    @property
    def curve(self) -> Curve:
        return self._curve

    @property
    def span_count(self) -> int:
        return self.t.shape[0]

    @property
    def xy(self) -> np.ndarray:
        """``(R+1, S, P, 2)``: ``xy[r, b, p]`` is ``C^(r)(t[b, p])``."""
        return self.planes.transpose(0, 2, 3, 1)

    def flat_t(self) -> np.ndarray:
        """All sample parameters as one ``(S*P,)`` array (a view)."""
        return self.t.reshape(-1)

    def _check_derivative(self, derivative) -> int:
        r = _count("derivative", derivative, 0)
        if r > self.derivatives:
            raise ValueError(f"this sampler keeps derivatives up to {self.derivatives}, asked for {r}")
        return r

    def flat_xy(self, derivative: int = 0) -> np.ndarray:
        """All samples of ``C^(r)`` as one ``(S*P, 2)`` array (a copy)."""
        r = self._check_derivative(derivative)
        return self.planes[r].reshape(2, -1).T.copy()

    def flat_x(self, derivative: int = 0) -> np.ndarray:
        """All x coordinates of ``C^(r)`` samples, ``(S*P,)`` (a contiguous view)."""
        return self.planes[self._check_derivative(derivative), 0].reshape(-1)

    def flat_y(self, derivative: int = 0) -> np.ndarray:
        """All y coordinates of ``C^(r)`` samples, ``(S*P,)`` (a contiguous view)."""
        return self.planes[self._check_derivative(derivative), 1].reshape(-1)

    def basis_values(self, lo: int = 0, hi: int | None = None, derivative: int = 0) -> np.ndarray:
        """The non-zero basis values (or a derivative) at the samples of blocks ``lo .. hi-1``.

        Shape ``(B, P, d+1)``; entry ``[b, p, k]`` is ``b_{d, spans[b]-d+k}`` at ``t[b, p]``.
        """
        S = self.span_count
        hi = S if hi is None else hi
        if not (0 <= lo <= hi <= S):
            raise ValueError(f"block range {lo}..{hi} is outside 0..{S}")
        r = self._check_derivative(derivative)
        d = self._degree
        if r > d:
            return np.zeros((hi - lo, self.samples_per_span, d + 1))
        out = np.matmul(self._bernstein[r], self._bezier[r][lo:hi])
        empty = np.flatnonzero(self._width[lo:hi] <= 0)
        if empty.size:
            out[empty] = self._point_values[r, lo + empty][:, None, :]
        return out

    def update(self, curve: Curve) -> tuple[int, int]:
        """Follow ``curve`` with as little work as possible; return the changed block range ``(lo, hi)``.

        Same degree, kind and size: only the blocks whose polynomial piece
        depends on a changed knot or point are recomputed (``2d`` blocks for
        one knot, ``d + 1`` for one point, away from empty spans). Anything
        else rebuilds everything.
        """
        old = self._curve
        curve = _check_curve(curve)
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
        S = self.span_count
        if moved_knots.size > _LOCAL_LIMIT or moved_coeffs.size > _LOCAL_LIMIT:
            if moved_knots.size:
                self._evaluate_blocks(0, S)
            self._combine_blocks(0, S)
            return 0, S
        # the piece on span s uses knots t_{s-d+1} .. t_{s+d} and points c_{s-d} .. c_s
        knot_pieces = [(j - d, j + d - 1) for j in moved_knots]
        point_pieces = [(c, c + d) for c in moved_coeffs]
        changed = self._blocks_of(knot_pieces + point_pieces)
        if moved_knots.size:
            for a, b in self._blocks_of(knot_pieces):
                self._evaluate_blocks(a, b)
        for a, b in changed:
            self._combine_blocks(a, b)
        if not changed:
            return 0, 0
        return changed[0][0], changed[-1][1]

    # -- internals ----------------------------------------------------------
    def _blocks_of(self, pieces):
        """Merged block ranges of the spans in ``pieces`` (inclusive span ranges), plus every
        span within ``d`` of them that is empty now or was before: an empty span borrows a
        neighbour's piece (at most ``d`` spans away), so it follows that piece."""
        d, S = self._degree, self.span_count
        knots = self._curve.knots
        blocks = []
        for first, last in pieces:
            blocks.append((max(0, first - d), min(S, last - d + 1)))
            lo, hi = max(0, first - 2 * d), min(S, last + 1)
            if lo >= hi:
                continue
            window = np.arange(lo, hi)
            empty = (self._width[window] <= 0) | (knots[window + d + 1] <= knots[window + d])
            blocks.extend((int(b), int(b) + 1) for b in window[empty])
        return _merge(blocks, S)

    def _rebuild(self, curve: Curve) -> None:
        self._curve = curve
        d = curve.degree
        S = len(curve.coefficients) - d
        P = self.samples_per_span
        R = min(self.derivatives, d)
        if d != self._degree:
            self._degree = d
            self._nodes, self._from_nodes, self._bernstein = [], [], []
            for r in range(R + 1):
                m = d - r  # degree of the r-th derivative's pieces
                nodes = _chebyshev_lobatto(m)
                self._nodes.append(nodes)
                self._from_nodes.append(np.linalg.inv(bernstein_matrix(m, nodes)))
                self._bernstein.append(bernstein_matrix(m, self._u))
            self._bernstein_t = [np.ascontiguousarray(E.T) for E in self._bernstein]
        self.t = np.empty((S, P))
        self.spans = np.empty(S, dtype=np.intp)
        self._width = np.empty(S)
        # Bezier coefficients of each basis piece (and of its derivatives), per block
        self._bezier = [np.empty((S, d - r + 1, d + 1)) for r in range(R + 1)]
        self._point_values = np.empty((R + 1, S, d + 1))  # basis at t_s, for empty spans
        self.planes = np.zeros((self.derivatives + 1, 2, S, P))
        self._evaluate_blocks(0, S)
        self._combine_blocks(0, S)

    def _evaluate_blocks(self, lo: int, hi: int) -> None:
        """Parameters and Bezier form of the basis on blocks ``lo .. hi-1`` (spans ``lo+d .. hi-1+d``)."""
        if hi <= lo:
            return
        curve = self._curve
        knots, d = curve.knots, curve.degree
        s, left, right, empty, spans = domain_spans(knots, d, lo, hi)
        width = right - left
        t = self.t[lo:hi]
        np.multiply(width[:, None], self._u, out=t)
        t += left[:, None]
        t[:, -1] = right  # exactly the knot, not left + (right - left) * 1
        self.spans[lo:hi] = spans
        self._width[lo:hi] = np.where(empty, 0.0, width)
        for r, nodes in enumerate(self._nodes):
            node_t = left[:, None] + width[:, None] * nodes
            if nodes.size > 1:
                node_t[:, -1] = right
            at_nodes = basis_on_spans(knots, d, node_t, spans[:, None], r)[r]  # (B, nodes, d+1)
            np.matmul(self._from_nodes[r], at_nodes, out=self._bezier[r][lo:hi])
        if len(self._nodes) > 1 or empty.any():
            self._point_values[:, lo:hi] = basis_on_spans(knots, d, left, spans, len(self._nodes) - 1)

    def _combine_blocks(self, lo: int, hi: int) -> None:
        """``xy[r, b] = E_r Z_{r,b} [c_{i-d} .. c_i]`` for blocks ``lo .. hi-1``: one GEMM per coordinate."""
        if hi <= lo:
            return
        curve = self._curve
        d = curve.degree
        spans = self.spans[lo:hi]
        windows = curve.coefficients[spans[:, None] - d + np.arange(d + 1)]  # (B, d+1, 2)
        empty = np.flatnonzero(self._width[lo:hi] <= 0)
        for r in range(len(self._nodes)):
            bezier_points = np.matmul(self._bezier[r][lo:hi], windows)  # (B, m+1, 2)
            for c in range(2):
                out = self.planes[r, c, lo:hi]
                np.matmul(bezier_points[:, :, c], self._bernstein_t[r], out=out)
                if empty.size:
                    out[empty] = np.einsum("bk,bk->b", self._point_values[r, lo + empty], windows[empty, :, c])[:, None]


def _chebyshev_lobatto(m: int) -> np.ndarray:
    """``m + 1`` Chebyshev-Lobatto nodes in ``[0, 1]`` (the midpoint when ``m = 0``)."""
    if m == 0:
        return np.array([0.5])
    nodes = 0.5 - 0.5 * np.cos(np.pi * np.arange(m + 1) / m)
    nodes[0], nodes[-1] = 0.0, 1.0
    return nodes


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
