"""Knot vectors: the uniform ones of the editor, validation, and span lookup.

Conventions are the book's: a knot vector ``t_0 <= t_1 <= ... <= t_{N+d}`` of a
degree-``d`` spline with ``N`` coefficients has the domain ``[t_d, t_N]``; the
span of a parameter ``t`` is the index ``i`` with ``t_i <= t < t_{i+1}``, and the
right end of the domain belongs to the last non-empty span.
"""

from __future__ import annotations

import numbers

import numpy as np

__all__ = [
    "clamped_uniform_knots",
    "periodic_uniform_knots",
    "check_degree",
    "check_knots",
    "check_periodic",
    "domain_spans",
    "find_spans",
    "last_span",
    "multiplicities",
]


def check_degree(degree) -> int:
    """Return ``degree`` as an int, or raise ``ValueError`` unless it is an integer >= 1."""
    if isinstance(degree, bool) or not isinstance(degree, numbers.Integral):
        if isinstance(degree, float) and degree.is_integer():
            degree = int(degree)
        else:
            raise ValueError(f"degree must be an integer >= 1, got {degree!r}")
    degree = int(degree)
    if degree < 1:
        raise ValueError(f"degree must be an integer >= 1, got {degree}")
    return degree


def _check_count(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    return int(value)


def clamped_uniform_knots(n: int, degree: int) -> np.ndarray:
    """Open (clamped) uniform knots for ``n`` control points: ``n + degree + 1`` values.

    ``degree + 1`` equal knots at each end and integer spacing on the domain
    ``[0, n - degree]``; ``clamped_uniform_knots(10, 2)`` is the page's
    ``{0,0,0,1,2,3,4,5,6,7,8,8,8}``.
    """
    d = check_degree(degree)
    n = _check_count("n", n)
    if n < d + 1:
        raise ValueError(f"a degree-{d} curve needs at least {d + 1} control points, got n={n}")
    inner = np.arange(1, n - d, dtype=float)
    return np.concatenate([np.zeros(d + 1), inner, np.full(d + 1, float(n - d))])


def periodic_uniform_knots(n: int, degree: int) -> np.ndarray:
    """Closed (periodic) uniform knots for ``n`` distinct points: ``n + 2*degree + 1`` values.

    Integer spacing ``-d, ..., n + d``, so the domain ``[t_d, t_{n+d}]`` is ``[0, n]``
    and the period is ``n``.
    """
    d = check_degree(degree)
    n = _check_count("n", n)
    if n < d + 1:
        raise ValueError(f"a closed degree-{d} curve needs at least {d + 1} control points, got n={n}")
    return np.arange(-d, n + d + 1, dtype=float)


def check_knots(knots, degree: int, n_coefficients: int | None = None) -> np.ndarray:
    """Validate a knot vector and return it as a read-only float64 array.

    Raises ``ValueError`` naming the problem: not one-dimensional, not finite,
    decreasing, the wrong length for ``n_coefficients`` (when given), too short
    for the degree, a knot repeated more than ``degree + 1`` times, or an empty
    domain ``[t_d, t_N]``.
    """
    d = check_degree(degree)
    try:
        k = np.array(knots, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"knots must be a sequence of numbers: {exc}") from None
    if k.ndim != 1:
        raise ValueError(f"knots must be one-dimensional, got shape {k.shape}")
    bad = np.flatnonzero(~np.isfinite(k))
    if bad.size:
        raise ValueError(f"knots must be finite numbers, knot {bad[0]} is {k[bad[0]]}")
    if n_coefficients is not None and k.size != n_coefficients + d + 1:
        raise ValueError(
            f"expected {n_coefficients + d + 1} knots for {n_coefficients} coefficients "
            f"of degree {d}, got {k.size}"
        )
    if k.size < 2 * d + 2:
        raise ValueError(f"a degree-{d} knot vector needs at least {2 * d + 2} knots, got {k.size}")
    with np.errstate(over="ignore"):
        gaps = np.diff(k)
        total = k[-1] - k[0]
    dec = np.flatnonzero(gaps < 0)
    if dec.size:
        j = dec[0]
        raise ValueError(f"knots must be non-decreasing, but knot {j + 1} ({k[j + 1]}) < knot {j} ({k[j]})")
    # sorted, so a value repeated more than d+1 times has k[j] == k[j+d+1] somewhere
    over = np.flatnonzero(k[d + 1 :] == k[: -(d + 1)])
    if over.size:
        j = int(over[0])
        count = int(np.searchsorted(k, k[j], side="right") - j)
        raise ValueError(
            f"knot {k[j]} is repeated {count} times (from index {j}); "
            f"at most degree + 1 = {d + 1} is allowed"
        )
    if not np.isfinite(total):
        raise ValueError(f"the knots span [{k[0]}, {k[-1]}], too wide to subtract in floating point")
    tiny = np.flatnonzero((gaps > 0) & (gaps < np.finfo(float).tiny))
    if tiny.size:
        j = int(tiny[0])
        raise ValueError(
            f"knots {j} and {j + 1} differ by {gaps[j]:.3g}, too little to divide by; make them equal or move them apart"
        )
    N = k.size - d - 1
    if not k[d] < k[N]:
        raise ValueError(f"the domain [t_{d}, t_{N}] = [{k[d]}, {k[N]}] is empty")
    k.setflags(write=False)
    return k


def check_periodic(knots: np.ndarray, degree: int, n: int) -> float:
    """Check that ``knots`` is periodic for ``n`` points and return the period.

    A closed curve's knot vector has ``n + 2*degree + 1`` knots with
    ``knots[j + n] - knots[j]`` the same for every valid ``j`` (to rounding).
    """
    d = degree
    if knots.size != n + 2 * d + 1:
        raise ValueError(
            f"a closed curve of {n} points and degree {d} needs {n + 2 * d + 1} knots, got {knots.size}"
        )
    gaps = knots[n:] - knots[:-n]
    period = gaps[d]
    tol = 1e-9 * max(1.0, float(np.max(np.abs(knots))))
    off = np.flatnonzero(np.abs(gaps - period) > tol)
    if off.size:
        j = off[0]
        raise ValueError(
            f"closed knot vector is not periodic: knots[{j + n}] - knots[{j}] = {gaps[j]}, "
            f"but the period t_{n + d} - t_{d} is {period}"
        )
    if not period > 0:
        raise ValueError(f"closed knot vector has a non-positive period {period}")
    return float(period)


def multiplicities(knots: np.ndarray) -> np.ndarray:
    """For each knot index ``j``, how many knots equal ``knots[j]`` (its multiplicity)."""
    k = np.asarray(knots)
    left = np.searchsorted(k, k, side="left")
    right = np.searchsorted(k, k, side="right")
    return right - left


def last_span(knots: np.ndarray, degree: int) -> int:
    """Index of the last non-empty span ``[t_i, t_{i+1})`` with ``i < N``; the right end lives there."""
    N = len(knots) - degree - 1
    # the largest i <= N-1 with t_i < t_N
    return int(np.searchsorted(knots, knots[N], side="left")) - 1


def domain_spans(knots: np.ndarray, degree: int, lo: int, hi: int):
    """Spans ``s = lo+d .. hi-1+d`` of the domain (blocks ``lo .. hi-1``) as the samplers use them.

    Returns ``(s, left, right, empty, piece)``: the span indices, ``t_s`` and
    ``t_{s+1}``, which spans are empty, and the span whose polynomial piece each
    one is drawn with (its own, or for an empty span the span that holds ``t_s``).
    """
    s = np.arange(lo, hi) + degree
    left, right = knots[s], knots[s + 1]
    empty = right <= left
    piece = np.where(empty, find_spans(knots, degree, left), s)
    return s, left, right, empty, piece


def find_spans(knots: np.ndarray, degree: int, t: np.ndarray) -> np.ndarray:
    """Span index ``i`` with ``t_i <= t < t_{i+1}`` for each ``t`` (domain assumed checked)."""
    spans = np.searchsorted(knots, t, side="right") - 1
    return np.minimum(spans, last_span(knots, degree))
