"""Arc length of a curve, its inverse and points at equal length along it.

The length ``L(t0, t1) = integral_{t0}^{t1} |C'(t)| dt`` is computed by Gauss–Legendre
quadrature (the ``n``-point rule is exact for polynomials of degree ``2n - 1``; nodes
and weights from ``numpy.polynomial.legendre.leggauss``, i.e. the eigenvalues of the
Jacobi matrix, Golub & Welsch, *Calculation of Gauss quadrature rules*, Math. Comp. 23,
1969). The speed ``|C'(t)|`` is not a polynomial (a square root of one, or of a rational
function for a rational curve), so the rule is applied adaptively:

* the domain is first cut at every knot, so each interval lies in one span, where the
  speed is analytic (a knot is where it may have a kink);
* each interval gets the rule on the whole and on its two halves; where the two disagree
  by more than :data:`RELATIVE` of the halves' value (plus a tiny share of the whole
  length, for intervals of almost no length) the interval is cut into :data:`_SPLIT`
  equal ones, each compared with its halves in turn, all failing intervals at once (a
  cut into eight rather than two needs a third of the rounds near a cusp, where the
  speed varies fast, and each round costs numpy's calls more than its arithmetic);
* the halves' values of the intervals that pass are kept. The difference of the two
  estimates bounds the error of the coarser one; the halves' own error is smaller by
  about ``2^-2n``, so the total is well inside ``1e-12`` of the length.

The speed is that of the curve's Bézier pieces (:class:`Speed`, from
:func:`~bspline_editor.core.bezier_pieces`: ``|dC/du|`` on ``u in [0, 1]``, whose length is
the span's length in ``t``): on whole pieces the ``3 NODES`` nodes of the first rules are the
same on every piece, so their Bernstein values are one small matrix, made once a degree, and the speeds
a sum of ``d`` products with the pieces' rows for all spans (what ``curve.evaluate(t, derivative=1)`` would give at ``t`` of the
nodes, without its span search); refined intervals use de
Casteljau's algorithm on their pieces. :func:`parameter_at_length` inverts
``s = L(t_lo, t)`` on the same partition: the interval holding ``s`` by a search of the
cumulative lengths, then Newton's method on ``L(a, t) - s`` (derivative: the speed) with a
bisection safeguard, all ``s`` at once.
Pure numpy.
"""

from __future__ import annotations

import functools
import math

import numpy as np
from numpy.polynomial.legendre import leggauss

from ..construction.bezier import bezier_pieces
from ..curve import Curve
from ..checks import check_integer

__all__ = ["Inverse", "Speed", "arc_length", "length_partition", "parameter_at_length", "points_at_equal_length"]

#: Points of the Gauss–Legendre rule on every interval.
NODES = 12
#: An interval passes when its rule on the whole and on the halves agree to this relative difference.
RELATIVE = 1e-13
#: An interval that fails is cut into this many (each compared with its halves in turn): fewer rounds of
#: refinement where the speed varies fast (near a cusp) than halving, with the same test on every interval.
_SPLIT = 8
#: Intervals of less than this fraction of the parameter range are accepted as they are.
_SMALLEST = 2.0**-45
_X, _W = leggauss(NODES)
_X = 0.5 * (_X + 1.0)  # the nodes on [0, 1]
_W = 0.5 * _W


def check_curve(curve) -> Curve:
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    return curve


def _parameter(name: str, value, lo: float, hi: float) -> float:
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        t = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(t):
        raise ValueError(f"{name} must be finite, got {t}")
    if not lo <= t <= hi:
        raise ValueError(f"{name} = {t} is outside the curve's domain [{lo}, {hi}]")
    return t


def _de_casteljau(q: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The Bézier curves of control points ``q`` ``(k, c, I, 1)`` at ``u`` ``(I, N)``, ``(c, I, N)``: de
    Casteljau's algorithm (Piegl & Tiller A1.5), convex combinations only; long rows for numpy."""
    if len(q) == 1:  # a constant (a line's derivative)
        return q[0] + np.zeros_like(u)
    v = 1.0 - u
    while len(q) > 1:
        q = v * q[:-1] + u * q[1:]
    return q[0]


def _bernstein(degree: int, u: np.ndarray) -> np.ndarray:
    """``B[p, k] = C(d, k) u_p^k (1 - u_p)^(d - k)`` for a few ``u``."""
    k = np.arange(degree + 1)
    c = np.array([math.comb(degree, i) for i in k], dtype=float)
    return c * u[:, None] ** k * (1.0 - u[:, None]) ** (degree - k)


#: The nodes of the rule on a whole piece and on its two halves, the same on every piece.
_PIECE_NODES = np.concatenate([_X, 0.5 * _X, 0.5 + 0.5 * _X])


@functools.lru_cache(maxsize=None)
def _piece_bernstein(degree: int) -> np.ndarray:
    """:func:`_bernstein` at :data:`_PIECE_NODES`, made once a degree."""
    values = _bernstein(degree, _PIECE_NODES)
    values.setflags(write=False)
    return values


def _combine(basis: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """``sum_k basis[p, k] rows[k]`` ``(P, c, S)`` for rows ``(k, c, S)``: a sum over the few ``k``, without a
    matrix library call (whose threads cost more than the sum for the few pieces an edit reaches)."""
    out = basis[:, 0, None, None] * rows[0]
    for k in range(1, len(rows)):
        out += basis[:, k, None, None] * rows[k]
    return out


class Speed:
    """The speed ``|dC/du|`` on the Bézier pieces of the curve (:func:`~bspline_editor.core.bezier_pieces`),
    ``u in [0, 1]`` on each: the derivative's Bernstein form ``d sum_k B_{d-1,k}(u) (Q_{k+1} - Q_k)``
    of the (homogeneous) control points, and for a rational piece the quotient rule
    ``C' = (h' - C w') / w`` (Piegl & Tiller eq. 4.8). The length in ``u`` of a piece is its length in ``t``.
    ``spans`` (knot indices) keeps only the pieces of those spans (:func:`~bspline_editor.core.bezier_pieces`),
    e.g. the ones a moved control point reaches."""

    def __init__(self, curve: Curve, spans=None):
        bp = bezier_pieces(curve, spans=spans)
        self.spans, self.left, self.right = bp.spans, bp.left, bp.right
        self.degree = curve.degree
        self.rational = curve.rational
        rows = bp.points
        if self.rational:
            rows = np.concatenate([bp.points * bp.weights[..., None], bp.weights[..., None]], axis=2)
        self.rows = np.ascontiguousarray(rows.transpose(1, 2, 0))  # (d+1, c, S): rows of pieces for numpy
        self.slopes = self.degree * np.diff(self.rows, axis=0)

    def __call__(self, piece: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The speed at ``u`` ``(I, N)`` (or ``(I,)``) on the pieces ``piece`` ``(I,)``: one gather per row."""
        slope = _de_casteljau(np.take(self.slopes, piece, axis=2)[..., None], u.reshape(len(piece), -1))
        if self.rational:
            h = _de_casteljau(np.take(self.rows, piece, axis=2)[..., None], u.reshape(len(piece), -1))
            slope = (slope[:2] - h[:2] / h[2] * slope[2]) / h[2]
        return np.sqrt(slope[0] * slope[0] + slope[1] * slope[1]).reshape(u.shape)  # hypot is 10x slower

    def at_nodes(self, piece: np.ndarray) -> np.ndarray:
        """The speed ``(len(_PIECE_NODES), len(piece))`` at the same nodes on every piece: the Bernstein values
        there combined with the pieces' control points (what the rule on whole pieces needs)."""
        slope = _combine(_piece_bernstein(self.degree - 1), self.slopes[:, :, piece])
        if self.rational:
            h = _combine(_piece_bernstein(self.degree), self.rows[:, :, piece])
            slope = (slope[:, :2] - h[:, :2] / h[:, 2:] * slope[:, 2:]) / h[:, 2:]
        return np.sqrt(slope[:, 0] * slope[:, 0] + slope[:, 1] * slope[:, 1])

    def parameter(self, piece: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The curve's ``t`` of ``u`` on each piece (the ends exact)."""
        a, b = self.left[piece], self.right[piece]
        return np.where(u >= 1.0, b, a + u * (b - a))


def _rule(speed: Speed, piece: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The Gauss–Legendre rule on each interval ``[a, b]`` of ``u`` on its piece: one evaluation for all nodes."""
    h = b - a
    u = a[:, None] + h[:, None] * _X[None, :]
    return h * (speed(piece, u) @ _W)


def _three_rules(speed: Speed, piece, a, b):
    """The rule on each interval and on its two halves; for whole pieces at the same ``3 NODES`` nodes on
    each (:meth:`Speed.at_nodes`), for the others through :meth:`Speed.__call__`."""
    full = (a == 0.0) & (b == 1.0)
    if full.all():  # whole pieces only (the pieces an edit reaches, a whole curve): no masks
        rules = _W @ speed.at_nodes(piece).reshape(3, NODES, -1)
        return rules[0], 0.5 * rules[1], 0.5 * rules[2]
    whole, first, second = np.empty(len(piece)), np.empty(len(piece)), np.empty(len(piece))
    if np.any(full):
        rules = _W @ speed.at_nodes(piece[full]).reshape(3, NODES, -1)
        whole[full], first[full], second[full] = rules[0], 0.5 * rules[1], 0.5 * rules[2]
    rest = ~full
    if np.any(rest):
        p, a, b = piece[rest], a[rest], b[rest]
        m = 0.5 * (a + b)
        k = len(p)
        values = _rule(speed, np.concatenate([p, p, p]), np.concatenate([a, a, m]), np.concatenate([b, m, b]))
        whole[rest], first[rest], second[rest] = values[:k], values[k : 2 * k], values[2 * k :]
    return whole, first, second


#: Where the :data:`_SPLIT` children of ``[0, 1]`` begin, and the nodes of the rule on each child and on its
#: two halves ``(3, _SPLIT, NODES)``: an interval's children are measured in one evaluation of the speed.
_STARTS = np.arange(_SPLIT) / _SPLIT
_CHILD_NODES = (_STARTS[None, :, None] + np.array([_X, 0.5 * _X, 0.5 + 0.5 * _X])[:, None, :] / _SPLIT).reshape(-1)


def _split(speed: Speed, piece, a, b):
    """The :data:`_SPLIT` equal children of each interval ``[a, b]`` of ``u`` on its piece (in order, the last
    ending at ``b`` exactly) and the rule on each child and on its halves."""
    h = b - a
    speeds = speed(piece, a[:, None] + h[:, None] * _CHILD_NODES).reshape(len(piece), 3, _SPLIT, NODES)
    rules = (speeds @ _W) * (h / _SPLIT)[:, None, None]  # (k, 3, SPLIT)
    starts = a[:, None] + h[:, None] * _STARTS
    ends = np.concatenate([starts[:, 1:], b[:, None]], axis=1)
    rules[:, 1:] *= 0.5
    return (np.repeat(piece, _SPLIT), starts.reshape(-1), ends.reshape(-1),
            rules[:, 0].reshape(-1), rules[:, 1].reshape(-1), rules[:, 2].reshape(-1))


def length_partition(speed: Speed, t0: float, t1: float):
    """Sorted intervals ``(piece, u0, u1)`` covering ``[t0, t1]`` and their lengths (see the module)."""
    left, right = speed.left, speed.right
    piece = np.flatnonzero((right > t0) & (left < t1))
    h = right[piece] - left[piece]
    a = np.clip((t0 - left[piece]) / h, 0.0, 1.0)
    b = np.where(right[piece] <= t1, 1.0, np.clip((t1 - left[piece]) / h, 0.0, 1.0))
    whole, first, second = _three_rules(speed, piece, a, b)
    floor = 1e-15 * float((first + second).sum()) / max(piece.size, 1)  # for intervals of almost no length
    out_p, out_a, out_b, out_len = [], [], [], []
    while piece.size:
        m = 0.5 * (a + b)
        halves = first + second
        ok = (np.abs(whole - halves) <= RELATIVE * halves + floor) | ((b - a) <= _SMALLEST)
        if ok.all():
            out_p += [piece, piece]
            out_a += [a, m]
            out_b += [m, b]
            out_len += [first, second]
            break
        kept, m_kept, bad = piece[ok], m[ok], ~ok
        out_p += [kept, kept]
        out_a += [a[ok], m_kept]
        out_b += [m_kept, b[ok]]
        out_len += [first[ok], second[ok]]
        piece, a, b, whole, first, second = _split(speed, piece[bad], a[bad], b[bad])
    if not out_p:
        return np.zeros(0, dtype=np.intp), np.zeros(0), np.zeros(0), np.zeros(0)
    piece, a, b, length = (np.concatenate(x) for x in (out_p, out_a, out_b, out_len))
    order = np.lexsort((a, piece))
    return piece[order], a[order], b[order], length[order]


def arc_length(curve: Curve, t0=None, t1=None) -> float:
    """The length of the curve from ``t0`` to ``t1`` (default: the whole domain), to about ``1e-12`` relative.

    Adaptive Gauss–Legendre quadrature of the speed ``|C'(t)|`` per span (see the
    module). ``ValueError`` for a non-curve, a parameter that is not a finite number
    in the domain, or ``t0 > t1``.
    """
    curve = check_curve(curve)
    lo, hi = curve.domain
    t0 = lo if t0 is None else _parameter("t0", t0, lo, hi)
    t1 = hi if t1 is None else _parameter("t1", t1, lo, hi)
    if t0 > t1:
        raise ValueError(f"t0 = {t0} is after t1 = {t1}: the length runs from t0 to t1 >= t0")
    if t0 == t1:
        return 0.0
    length = length_partition(Speed(curve), t0, t1)[3]
    return float(np.cumsum(length)[-1]) if length.size else 0.0


def _lengths(s, total: float) -> np.ndarray:
    if np.asarray(s).dtype == bool:
        raise ValueError("s must be lengths (numbers), got booleans")
    try:
        values = np.asarray(s, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"s must be a number or an array of numbers, got {s!r}") from None
    if not np.all(np.isfinite(values)):
        raise ValueError("s must be finite: got NaN or infinity")
    outside = (values < 0) | (values > total)
    if np.any(outside):
        bad = float(values[outside].reshape(-1)[0])
        raise ValueError(f"s = {bad!r} is outside [0, {total!r}], the curve's length")
    return values


class Inverse:
    """The whole curve's partition (:func:`length_partition`) and cumulative lengths, to find ``t`` of ``s``."""

    def __init__(self, curve: Curve):
        self.speed = Speed(curve)
        self.domain = curve.domain
        self.piece, self.a, self.b, self.length = length_partition(self.speed, *self.domain)
        self.cumulative = np.concatenate([[0.0], np.cumsum(self.length)])
        self.total = float(self.cumulative[-1])

    def parameters(self, s: np.ndarray) -> np.ndarray:
        """``t`` with ``L(t_lo, t) = s`` for each ``s`` in ``[0, L]``: Newton's method with a bisection
        safeguard on the interval of the partition holding ``s``, all at once."""
        lo_t, hi_t = self.domain
        if not self.piece.size:
            return np.full(s.shape, lo_t)
        cumulative, length = self.cumulative, self.length
        i = np.clip(np.searchsorted(cumulative, s, side="right") - 1, 0, len(length) - 1)
        piece, start, lo, hi = self.piece[i], self.a[i], self.a[i].copy(), self.b[i].copy()
        target = s - cumulative[i]
        share = np.clip(target / np.where(length[i] > 0, length[i], 1.0), 0.0, 1.0)
        u = lo + share * (hi - lo)
        goal = 4e-16 * self.total
        active = np.flatnonzero((target > 0) & (target < length[i]))
        u[target >= length[i]] = hi[target >= length[i]]
        u[target <= 0] = lo[target <= 0]
        for _ in range(200):
            if not active.size:
                break
            ua = u[active]
            f = _rule(self.speed, piece[active], start[active], ua) - target[active]
            v = self.speed(piece[active], ua)
            below = f < 0
            lo[active] = np.where(below, ua, lo[active])
            hi[active] = np.where(below, hi[active], ua)
            with np.errstate(divide="ignore", invalid="ignore"):
                step = ua - f / v
            inside = np.isfinite(step) & (step > lo[active]) & (step < hi[active])
            close = np.abs(f) <= goal
            u[active] = np.where(close, ua, np.where(inside, step, 0.5 * (lo[active] + hi[active])))
            narrow = hi[active] - lo[active] <= 4 * np.spacing(1.0)
            active = active[~(close | narrow)]
        t = self.speed.parameter(piece, u)
        return np.where(s <= 0, lo_t, np.where(s >= self.total, hi_t, t))


def parameter_at_length(curve: Curve, s):
    """The parameter ``t`` at which the length from the domain's start reaches ``s`` (the inverse of
    :func:`arc_length`), to about ``1e-12`` of the length; a float for a number, an array of the same
    shape for an array.

    ``ValueError`` for a non-curve or an ``s`` that is not finite or outside ``[0, L]``.
    """
    inverse = Inverse(check_curve(curve))
    values = _lengths(s, inverse.total)
    t = inverse.parameters(values.reshape(-1)).reshape(values.shape)
    return float(t) if t.ndim == 0 else t


def points_at_equal_length(curve: Curve, count) -> np.ndarray:
    """``count`` points ``(count, 2)`` at equal arc length along the curve.

    Open curve: the first at the start and the last at the end; closed curve: ``count``
    points around it from the start, the start not repeated. ``ValueError`` for a
    non-curve or a count that is not an integer ``>= 2``.
    """
    curve = check_curve(curve)
    count = check_integer("count", count, 2)
    inverse = Inverse(curve)
    s = np.linspace(0.0, inverse.total, count, endpoint=not curve.closed)
    t = inverse.parameters(s)
    t[0] = curve.domain[0]
    if not curve.closed:
        t[-1] = curve.domain[1]
    return curve.evaluate(t)
