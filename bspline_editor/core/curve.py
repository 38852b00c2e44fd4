"""The B-spline curve ``C(t) = sum_i p_i b_{d,i}(t)`` as an immutable value."""

from __future__ import annotations

import numbers

import numpy as np

from .basis import _check_derivatives, basis_on_spans, check_parameters, finite_parameters
from .knots import (
    check_degree,
    check_knots,
    check_periodic,
    clamped_uniform_knots,
    find_spans,
    periodic_uniform_knots,
)

__all__ = ["Curve", "check_points"]


def check_points(points, degree: int) -> np.ndarray:
    """Return ``points`` as a read-only ``(n, 2)`` float array, or raise ``ValueError``."""
    try:
        p = np.array(points, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"points must be an (n, 2) array of numbers: {exc}") from None
    if p.ndim != 2 or p.shape[1] != 2:
        raise ValueError(f"points must have shape (n, 2), got {p.shape}")
    bad = np.argwhere(~np.isfinite(p))
    if bad.size:
        i, c = bad[0]
        raise ValueError(f"points must be finite, point {i} has {'xy'[c]} = {p[i, c]}")
    if len(p) < degree + 1:
        raise ValueError(f"a degree-{degree} curve needs at least {degree + 1} control points, got {len(p)}")
    p.setflags(write=False)
    return p


class Curve:
    """A planar B-spline curve of degree ``d`` with ``n`` control points, open or closed.

    *Open*: ``n + d + 1`` knots, domain ``[t_d, t_n]``,
    ``C(t) = sum_{i<n} p_i b_{d,i}(t)``.

    *Closed*: ``n`` distinct points and a periodic vector of ``n + 2d + 1`` knots
    (``t_{j+n} - t_j`` is the period for every ``j``); the points wrap,
    ``C(t) = sum_{i<n+d} p_{i mod n} b_{d,i}(t)`` on ``[t_d, t_{n+d}]``, so the
    curve closes with continuity ``C^(d-1)`` at the seam.

    ``knots=None`` picks the uniform vector of the curve's kind
    (:func:`clamped_uniform_knots` or :func:`periodic_uniform_knots`).
    Arrays are read-only; the ``with_*`` methods return changed copies.
    """

    __slots__ = ("_points", "_degree", "_knots", "_closed", "_coefficients", "_period")

    def __init__(self, points, degree: int, knots=None, closed: bool = False):
        d = check_degree(degree)
        if not isinstance(closed, (bool, np.bool_)):
            raise ValueError(f"closed must be True or False, got {closed!r}")
        closed = bool(closed)
        p = check_points(points, d)
        n = len(p)
        if knots is None:
            k = periodic_uniform_knots(n, d) if closed else clamped_uniform_knots(n, d)
            k.setflags(write=False)
        else:
            if closed and np.size(knots) != n + 2 * d + 1:
                raise ValueError(
                    f"a closed curve of {n} points and degree {d} needs n + 2d + 1 = {n + 2 * d + 1} "
                    f"periodic knots, got {np.size(knots)}"
                )
            k = check_knots(knots, d, n + d if closed else n)
        if closed:
            self._period = check_periodic(k, d, n)
            coeffs = p[np.arange(n + d) % n]
            coeffs.setflags(write=False)
        else:
            self._period = None
            coeffs = p
        self._points, self._degree, self._knots, self._closed = p, d, k, closed
        self._coefficients = coeffs

    # -- attributes ---------------------------------------------------------
    @property
    def points(self) -> np.ndarray:
        """The ``(n, 2)`` control points ``p_i``."""
        return self._points

    @property
    def degree(self) -> int:
        return self._degree

    @property
    def knots(self) -> np.ndarray:
        return self._knots

    @property
    def closed(self) -> bool:
        return self._closed

    @property
    def n(self) -> int:
        """The number of (distinct) control points."""
        return len(self._points)

    @property
    def coefficients(self) -> np.ndarray:
        """The points each basis function multiplies: ``p_i`` (open) or ``p_{i mod n}``, ``i < n+d`` (closed)."""
        return self._coefficients

    @property
    def domain(self) -> tuple[float, float]:
        """``(t_d, t_n)`` for an open curve, ``(t_d, t_{n+d})`` for a closed one."""
        d = self._degree
        return float(self._knots[d]), float(self._knots[len(self._coefficients)])

    @property
    def period(self) -> float | None:
        """``t_{n+d} - t_d`` for a closed curve, ``None`` for an open one."""
        return self._period

    # -- evaluation ---------------------------------------------------------
    def reduce_parameters(self, t) -> np.ndarray:
        """``t`` as a checked 1-D array in the domain; a closed curve first reduces it modulo its period."""
        if not self._closed:
            return check_parameters(self._knots, self._degree, t)
        lo, hi = self.domain
        t = finite_parameters(t)
        inside = (t >= lo) & (t <= hi)
        reduced = np.where(inside, t, lo + np.mod(t - lo, self._period))
        return np.clip(reduced, lo, hi)

    def evaluate(self, t, derivative: int = 0) -> np.ndarray:
        """``C^(r)(t)`` for each parameter, shape ``(len(t), 2)``; ``r = derivative``."""
        r = _check_derivatives(derivative)
        t = self.reduce_parameters(t)
        spans = find_spans(self._knots, self._degree, t)
        values = basis_on_spans(self._knots, self._degree, t, spans, r)[r]
        return self.combine(spans, values)

    def combine(self, spans: np.ndarray, values: np.ndarray) -> np.ndarray:
        """``sum_k values[..., k] * c_{i-d+k}`` with ``i = spans``: basis values times the control points."""
        d = self._degree
        windows = self._coefficients[spans[..., None] - d + np.arange(d + 1)]  # (..., d+1, 2)
        return np.einsum("...k,...kc->...c", values, windows)

    def knot_points(self) -> np.ndarray:
        """``C(t_j)`` for ``j = d .. n`` (open) or ``d .. n+d`` (closed): the page's red markers."""
        d = self._degree
        return self.evaluate(self._knots[d : len(self._coefficients) + 1])

    def knot_values_in_domain(self) -> np.ndarray:
        """The knots ``t_d .. t_N`` that bound the spans of the domain."""
        return self._knots[self._degree : len(self._coefficients) + 1]

    # -- changed copies -----------------------------------------------------
    def with_points(self, points) -> "Curve":
        """The same knots and degree with other control points (same count)."""
        p = check_points(points, self._degree)
        if len(p) != self.n:
            raise ValueError(f"expected {self.n} points, got {len(p)}; use Curve(...) to change their number")
        return Curve(p, self._degree, self._knots, self._closed)

    def with_point(self, index: int, xy) -> "Curve":
        """A copy with control point ``index`` moved to ``xy``."""
        if isinstance(index, (bool, np.bool_)) or not isinstance(index, numbers.Integral):
            raise ValueError(f"point index must be an integer, got {index!r}")
        if not -self.n <= index < self.n:
            raise ValueError(f"point index {index} is out of range for {self.n} points")
        p = np.array(self._points)
        p[index] = xy
        return self.with_points(p)

    def with_knots(self, knots) -> "Curve":
        """The same points and degree with another knot vector of the same length."""
        return Curve(self._points, self._degree, knots, self._closed)

    # -- value semantics ----------------------------------------------------
    def __eq__(self, other):
        if not isinstance(other, Curve):
            return NotImplemented
        return (
            self._degree == other._degree
            and self._closed == other._closed
            and self._points.shape == other._points.shape
            and self._knots.shape == other._knots.shape
            and np.array_equal(self._points, other._points)
            and np.array_equal(self._knots, other._knots)
        )

    def __hash__(self):
        return hash((self._degree, self._closed, self._points.tobytes(), self._knots.tobytes()))

    def __repr__(self):
        kind = "closed" if self._closed else "open"
        return f"Curve(n={self.n}, degree={self._degree}, {kind}, domain={self.domain})"

    # -- editing operations (see :mod:`.operations`) ------------------------
    def insert_knot(self, t, times: int = 1) -> "Curve":
        """The same curve with knot ``t`` inserted ``times`` times (Boehm); see :func:`.operations.insert_knot`."""
        from .operations import insert_knot

        return insert_knot(self, t, times)

    def elevate_degree(self) -> "Curve":
        """The same curve one degree higher; see :func:`.operations.elevate_degree`."""
        from .operations import elevate_degree

        return elevate_degree(self)

    def can_elevate_degree(self) -> tuple[bool, str]:
        """``(True, "")`` if :meth:`elevate_degree` applies, else ``(False, reason)``."""
        from .operations import can_elevate_degree

        return can_elevate_degree(self)

    def remove_knot(self, index: int) -> "Curve":
        """The curve with knot ``index`` removed (Tiller); see :func:`.operations.remove_knot`."""
        from .operations import remove_knot

        return remove_knot(self, index)

    def delete_point(self, index: int) -> "Curve":
        """The curve without control point ``index``; see :func:`.operations.delete_point`."""
        from .operations import delete_point

        return delete_point(self, index)

    def add_point(self, xy) -> "Curve":
        """The curve with a new control point at ``xy``; see :func:`.operations.add_point`."""
        from .operations import add_point

        return add_point(self, xy)
