"""Random valid inputs, scipy oracles and the error-message check shared by the core's test files.

A helper module, not a test file: pytest collects nothing here (the tests of the
generators themselves are in ``test_core_knot_generators.py``).

* knot vectors from gaps between consecutive knots: a zero gap is a repeated knot,
  a run of ``z`` zero gaps a knot of multiplicity ``z + 1`` (kept at most
  ``degree + 1``); periodic vectors repeat one period of gaps cyclically, so
  ``t_{j+n} - t_j`` is the period for every ``j`` (``random_open_knots``,
  ``random_periodic_knots``, ``random_curve``);
* parameters: ``sample_parameters`` (random, every knot and both ends),
  ``many_parameters`` (random plus the knots of a curve's domain);
* scipy as the oracle: ``local_scipy_piece`` (one span's polynomial piece),
  ``scipy_curve`` (a curve's derivatives, the book's span at a right end whose
  span is empty), ``scipy_agrees_on_span``, and ``derivative_scale``, the natural
  size of a basis derivative to compare it at;
* exact arithmetic: ``exact_piece_bezier`` (a basis function's piece on one span
  by the Cox-de Boor recursion on polynomials in fractions, in Bernstein form);
* errors: ``raises`` (a ``ValueError`` whose message has every fragment), the
  page's ``POINTS`` and ``KNOTS`` and ``knots_with``.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from scipy.interpolate import BSpline

from bspline_editor.core import Curve, clamped_uniform_knots, find_spans

__all__ = [
    "KNOTS",
    "POINTS",
    "derivative_scale",
    "exact_piece_bezier",
    "knots_with",
    "local_scipy_piece",
    "many_parameters",
    "raises",
    "random_curve",
    "random_open_knots",
    "random_periodic_knots",
    "sample_parameters",
    "scipy_agrees_on_span",
    "scipy_curve",
]


def _limit_zero_runs(gaps: np.ndarray, longest: int, rng: np.random.Generator, cyclic: bool = False) -> None:
    """Break every run of more than ``longest`` zero gaps (in place) by making one of them positive."""
    size = gaps.size
    changed = True
    while changed:
        changed = False
        run = 0
        # a cyclic sequence is scanned twice so that runs across the end are seen
        for m in range(2 * size if cyclic else size):
            j = m % size
            if gaps[j] == 0.0:
                run += 1
                if run > longest:
                    gaps[j] = rng.uniform(0.2, 2.0)
                    run = 0
                    changed = True
            else:
                run = 0


def random_open_knots(
    rng: np.random.Generator,
    degree: int,
    n: int,
    clamped: bool | None = None,
    repeat_probability: float = 0.25,
    scale: float | None = None,
) -> np.ndarray:
    """A valid open knot vector of ``n + degree + 1`` knots: clamped or not, with repeated knots.

    Interior knots reach multiplicity ``degree + 1`` at most; the domain ``[t_d, t_n]``
    is never empty. ``scale`` (random when ``None``) stretches the vector, and a
    random offset moves it, so tolerances are exercised away from ``[0, 1]``.
    """
    d = degree
    if clamped is None:
        clamped = bool(rng.integers(0, 2))
    gaps = np.where(rng.random(n + d) < repeat_probability, 0.0, rng.uniform(0.2, 2.0, n + d))
    if clamped:
        gaps[:d] = 0.0
        gaps[n:] = 0.0
        gaps[d] = gaps[d] or rng.uniform(0.2, 2.0)
        gaps[n - 1] = gaps[n - 1] or rng.uniform(0.2, 2.0)
    _limit_zero_runs(gaps, d, rng)
    if not np.any(gaps[d:n] > 0):  # the domain [t_d, t_n] must not be empty
        gaps[int(rng.integers(d, n))] = rng.uniform(0.2, 2.0)
    if scale is None:
        scale = 10.0 ** rng.uniform(-2, 2)
    knots = np.concatenate([[0.0], np.cumsum(gaps)]) * scale + rng.uniform(-5, 5) * scale
    return knots


def random_periodic_knots(
    rng: np.random.Generator,
    degree: int,
    n: int,
    repeat_probability: float = 0.25,
    scale: float | None = None,
) -> np.ndarray:
    """A valid periodic knot vector of ``n + 2*degree + 1`` knots for a closed curve of ``n`` points.

    One period is ``n`` gaps (some zero: repeated knots, cyclic runs kept short
    enough that no knot is repeated more than ``degree + 1`` times); the vector
    repeats them, so ``t_{j+n} - t_j`` is the period for every ``j``.
    """
    d = degree
    gaps = np.where(rng.random(n) < repeat_probability, 0.0, rng.uniform(0.2, 2.0, n))
    _limit_zero_runs(gaps, d, rng, cyclic=True)
    if scale is None:
        scale = 10.0 ** rng.uniform(-2, 2)
    # knot j = d + m is the sum of the first m gaps (cyclically), for m = -d .. n + d
    m = np.arange(-d, n + d + 1)
    offsets = np.concatenate([[0.0], np.cumsum(gaps)])  # partial sums for 0..n
    period = offsets[n]  # the same rounding as the partial sums, so repeated knots stay equal
    knots = (m // n) * period + offsets[m % n]
    return knots * scale + rng.uniform(-5, 5) * scale


def random_curve(rng: np.random.Generator, degree: int, n: int, closed: bool, **kwargs) -> Curve:
    """A curve with random points (magnitude about 1..10) on a random valid knot vector of its kind."""
    if closed:
        knots = random_periodic_knots(rng, degree, n, **kwargs)
    else:
        knots = random_open_knots(rng, degree, n, **kwargs)
    points = rng.normal(size=(n, 2)) * 10.0 ** rng.uniform(0, 1)
    return Curve(points, degree, knots, closed=closed)


def derivative_scale(knots: np.ndarray, degree: int, spans: np.ndarray, r: int) -> np.ndarray:
    """The natural size of the ``r``-th derivative of the basis on each span.

    Algorithm 4 multiplies ``d!/(d-r)!`` by the last ``r`` factors ``T'_k``, whose
    entries are ``±1/(t_{j+k} - t_j)``; the product of the largest of these per
    level, ``d!/(d-r)! prod_{k=d-r+1..d} max_j 1/(t_{j+k} - t_j)``, is the size of
    the terms the derivative is made of (for uniform knots of spacing ``h`` it is
    about ``1/h^r``, below the largest derivative value). Comparing at ``1e-12``
    of it is a relative comparison that derivatives on short spans do not defeat.
    Values (``r = 0``) have size 1.
    """
    d = degree
    scale = np.full(np.shape(spans), math.factorial(d) / math.factorial(d - r), dtype=float)
    for k in range(d - r + 1, d + 1):
        j = spans[:, None] - k + 1 + np.arange(k)  # j = i-k+1 .. i
        widths = knots[j + k] - knots[j]  # all > 0 on a non-empty span i
        scale /= widths.min(axis=1)
    return scale


def local_scipy_piece(knots: np.ndarray, degree: int, span: int, coefficients: np.ndarray) -> BSpline:
    """scipy's B-spline made of the single polynomial piece of span ``span`` (extrapolated everywhere).

    The piece on ``[t_i, t_{i+1})`` depends on the knots ``t_{i-d} .. t_{i+d+1}`` and the
    coefficients ``c_{i-d} .. c_i`` only; the local spline on those has the domain
    ``[t_i, t_{i+1}]``, so scipy evaluates exactly that piece, also at its right end.
    """
    d = degree
    return BSpline(knots[span - d : span + d + 2], coefficients[span - d : span + 1], d, extrapolate=True)


def scipy_agrees_on_span(knots: np.ndarray, degree: int, t: np.ndarray) -> np.ndarray:
    """Where scipy's span choice is the book's: everywhere but the right end of a domain whose last span is empty.

    Both take ``t_i <= t < t_{i+1}``; at ``t = t_N`` scipy takes span ``N-1`` even
    when it is empty (and returns zeros), the book the last non-empty span.
    """
    N = len(knots) - degree - 1
    if knots[N - 1] < knots[N]:
        return np.ones(np.shape(t), dtype=bool)
    return np.asarray(t) != knots[N]


def sample_parameters(rng: np.random.Generator, knots: np.ndarray, degree: int, count: int = 40) -> np.ndarray:
    """Random parameters in the domain plus every knot in it (where derivatives jump) and both ends."""
    N = len(knots) - degree - 1
    lo, hi = knots[degree], knots[N]
    return np.concatenate([rng.uniform(lo, hi, count), knots[degree : N + 1], [lo, hi]])


def scipy_curve(curve: Curve, t: np.ndarray, r: int) -> np.ndarray:
    """scipy's ``C^(r)(t)`` on the curve's knots and coefficients; at a right end whose span is empty, the book's piece."""
    knots, d, c = curve.knots, curve.degree, curve.coefficients
    out = BSpline(knots, c, d, extrapolate=False)(t, nu=r)
    differ = ~scipy_agrees_on_span(knots, d, t)
    for m in np.flatnonzero(differ):
        i = find_spans(knots, d, t[m : m + 1])[0]
        out[m] = local_scipy_piece(knots, d, i, c)(t[m], nu=r)
    return out


def many_parameters(rng, curve: Curve, count: int) -> np.ndarray:
    lo, hi = curve.domain
    inner = curve.knot_values_in_domain()
    return np.concatenate([rng.uniform(lo, hi, count - len(inner)), inner])


# -- errors ------------------------------------------------------------------------------


POINTS = np.column_stack([np.arange(10.0), np.sin(np.arange(10.0))])  # 10 points
KNOTS = clamped_uniform_knots(10, 2)  # the page's {0,0,0,1,...,7,8,8,8}


def knots_with(index, value, base=KNOTS):
    k = np.array(base, dtype=float)
    k[index] = value
    return k


def raises(call, *fragments):
    """``call()`` raises ``ValueError`` whose message contains every fragment (case-insensitive)."""
    with pytest.raises(ValueError) as info:
        call()
    message = str(info.value).lower()
    for fragment in fragments:
        assert str(fragment).lower() in message, f"{fragment!r} not in {message!r}"
    return message


def _poly_mul(p: list, q: list) -> list:
    out = [Fraction(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return out


def _poly_add(p: list, q: list) -> list:
    n = max(len(p), len(q))
    return [(p[i] if i < len(p) else 0) + (q[i] if i < len(q) else 0) for i in range(n)]


def exact_piece_bezier(knots: np.ndarray, degree: int, span: int, r: int = 0) -> np.ndarray:
    """``(d-r+1, d+1)``: the Bernstein coefficients of ``d^r/dt^r b_{d,s-d+k}`` on span ``s`` (non-empty), exactly, then rounded.

    The Cox-de Boor recursion ``b_{p,i} = (t - t_i)/(t_{i+p} - t_i) b_{p-1,i} +
    (t_{i+p+1} - t)/(t_{i+p+1} - t_{i+1}) b_{p-1,i+1}`` (``0/0 = 0``) on polynomials in
    ``u = (t - t_s)/(t_{s+1} - t_s)`` with fraction coefficients, differentiated
    ``r`` times, then turned from powers of ``u`` into the Bernstein basis of
    degree ``m = d - r``: an oracle that shares nothing with the blossoms it checks.
    """
    d, s = degree, span
    k = {i: Fraction(float(knots[i])) for i in range(s - d, s + d + 2)}
    a, h = k[s], k[s + 1] - k[s]  # t = a + h u
    level = {i: [Fraction(int(i == s))] for i in range(s - d, s + d + 1)}
    for p in range(1, d + 1):
        new = {}
        for i in range(s - d, s + d + 1 - p):
            term = [Fraction(0)]
            if k[i + p] != k[i]:
                w = k[i + p] - k[i]
                term = _poly_add(term, _poly_mul([(a - k[i]) / w, h / w], level[i]))
            if k[i + p + 1] != k[i + 1]:
                w = k[i + p + 1] - k[i + 1]
                term = _poly_add(term, _poly_mul([(k[i + p + 1] - a) / w, -h / w], level[i + 1]))
            new[i] = term
        level = new
    m = d - r
    out = np.empty((m + 1, d + 1))
    for column, i in enumerate(range(s - d, s + 1)):
        poly = level[i] + [Fraction(0)] * (d + 1 - len(level[i]))
        for _ in range(r):  # d/dt = (1/h) d/du
            poly = [j * poly[j] / h for j in range(1, len(poly))]
        out[:, column] = [float(sum(Fraction(math.comb(j, q), math.comb(m, q)) * poly[q] for q in range(j + 1))) for j in range(m + 1)]
    return out


def figure_eight() -> Curve:
    """A closed cubic through 32 points of ``(3 sin a, sin 2a)``: it crosses itself at the origin, the
    lobe at ``x > 0`` clockwise, the one at ``x < 0`` counter-clockwise (so its left is the one lobe's
    outside and the other's inside)."""
    a = np.linspace(0.0, 2.0 * np.pi, 32, endpoint=False)
    return Curve(np.column_stack([3.0 * np.sin(a), np.sin(2.0 * a)]), 3, closed=True)
