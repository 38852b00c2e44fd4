"""Expo-rational B-spline (ERBS) curves: local curves blended by ``B``, as an immutable value.

``c(t) = (1 - B(w)) c_{k-1}(t) + B(w) c_k(t)`` on ``[t_k, t_{k+1})``,
``w = (t - t_k) / (t_{k+1} - t_k)`` (Dechevsky, Lakså & Bang, "Expo-rational
B-splines", 2006; Lakså, *Blending techniques in Curve and Surface constructions*):
the page's degree-1 factor ``T1 = [1 - w, w]`` with ``w`` replaced by ``B(w)`` and its
two points by the two local curves. Every derivative of ``B`` vanishes at 0 and 1,
so at each knot the curve takes the position and all derivatives of that knot's local
curve. Derivatives by Leibniz' rule, ``B(w(t))`` giving a factor ``1/dt`` per order:
``c^(r) = c_{k-1}^(r) + sum_j C(r, j) B^(j)(w) / dt^j (c_k - c_{k-1})^(r-j)``.
"""

from __future__ import annotations

from math import comb

import numpy as np

from ..checks import check_closed, check_integer, domain_parameters, reduced_parameters
from ..curve.curve import Curve, check_curve
from .basis import check_erbs_parameters, erbs_basis
from .local import LocalCurves
from .taylor import taylor_bezier

__all__ = ["ErbsCurve"]

#: How far (relative to the period) a closed curve's outer knots may be from their periodic values.
PERIODIC_TOLERANCE = 1e-12

#: The shortest domain interval, as a fraction of ``max(1, largest |knot|)``. ``B(w)`` with
#: ``w = (t - t_k) / dt`` resolves ``dt`` only to the rounding of ``t`` (about 1e-16 |t|), and the
#: ``r``-th derivative scales as ``dt^-r``: a shorter interval is a knot repeated to rounding.
MIN_INTERVAL = 1e-9


def _check_knots(knots, closed: bool) -> np.ndarray:
    try:
        k = np.array(knots, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"knots must be a sequence of numbers: {exc}") from None
    if k.ndim != 1:
        raise ValueError(f"knots must be one-dimensional, got shape {k.shape}")
    least = 5 if closed else 4
    if k.size < least:
        kind = "a closed" if closed else "an open"
        raise ValueError(f"{kind} ERBS curve needs at least {least} knots, got {k.size}")
    finite = np.isfinite(k)
    if not finite.all():
        i = int(np.argmin(finite))
        raise ValueError(f"knots must be finite, knot {i} is {k[i]}")
    step = np.diff(k)
    if np.any(step < 0):
        i = int(np.flatnonzero(step < 0)[0])
        raise ValueError(f"knots must be non-decreasing, knot {i + 1} = {k[i + 1]} is below knot {i} = {k[i]}")
    inner = step[1:-1]
    if np.any(inner <= 0):
        i = int(np.flatnonzero(inner <= 0)[0]) + 1
        raise ValueError(
            f"the domain knots knots[1:-1] must be strictly increasing, knot {i + 1} = {k[i + 1]} repeats knot {i}"
        )
    shortest = MIN_INTERVAL * max(1.0, float(np.abs(k).max()))
    if np.any(inner < shortest):
        i = int(np.flatnonzero(inner < shortest)[0]) + 1
        raise ValueError(
            f"knots {i} and {i + 1} are {inner[i - 1]:.3g} apart, closer than the {shortest:.3g} "
            f"({MIN_INTERVAL:g} of max(1, largest |knot|)) that a domain interval needs"
        )
    if closed:
        n = k.size - 2
        period = k[n] - k[1]
        expected = (k[n - 1] - period, k[2] + period)
        for i, want in ((0, expected[0]), (n + 1, expected[1])):
            if abs(k[i] - want) > PERIODIC_TOLERANCE * period:
                raise ValueError(
                    f"a closed ERBS curve's knot {i} must be {want} (periodic, period {period}), got {k[i]}"
                )
        k[0], k[n + 1] = expected
    k.setflags(write=False)
    return k


def _chosen_knots(knots, lo: float, hi: float) -> np.ndarray:
    """The domain knots given to :meth:`ErbsCurve.from_curve`: at least two, finite, strictly increasing, in ``[lo, hi]``."""
    try:
        k = np.array(knots, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"knots must be a sequence of numbers: {exc}") from None
    if k.ndim != 1 or k.size < 2:
        raise ValueError(f"knots must be a one-dimensional sequence of at least 2 numbers, got shape {k.shape}")
    if not np.all(np.isfinite(k)):
        raise ValueError(f"knots must be finite, got {k[~np.isfinite(k)][0]}")
    if k.min() < lo or k.max() > hi:
        raise ValueError(f"the knots must lie in the curve's domain [{lo}, {hi}], got {k.min()} .. {k.max()}")
    if np.any(np.diff(k) <= 0):
        raise ValueError("the knots must be strictly increasing")
    return k


class ErbsCurve:
    """A planar ERBS curve: knots ``t_0 .. t_{N+1}`` and one local :class:`Curve` per domain knot.

    *Open*: ``len(local_curves) == len(knots) - 2``; local curve ``j`` belongs to
    ``knots[j + 1]`` and lives on ``[t_j, t_{j+2}]`` (reparametrised affinely from its
    own domain); the domain is ``[t_1, t_N]`` (the right end in the last span).

    *Closed*: ``len(local_curves) == len(knots) - 3``: the last domain knot
    ``t_N = t_1 + T`` carries local curve 0 again, one period ``T`` on; the outer
    knots must be periodic, ``t_0 = t_{N-1} - T`` and ``t_{N+1} = t_2 + T``.

    ``alpha, beta, gamma, lam`` are the intrinsic parameters of ``B``
    (:func:`~.basis.erbs_basis`). Arrays are read-only; ``with_*`` return new curves.
    """

    __slots__ = ("_knots", "_curves", "_closed", "_params", "_local")

    def __init__(self, knots, local_curves, closed: bool = False, alpha=1.0, beta=1.0, gamma=1.0, lam=0.5):
        closed = check_closed(closed)
        params = check_erbs_parameters(alpha, beta, gamma, lam)
        k = _check_knots(knots, closed)
        try:
            curves = tuple(local_curves)
        except TypeError:
            raise ValueError(f"local_curves must be a sequence of Curves, got {type(local_curves).__name__}") from None
        want = k.size - (3 if closed else 2)
        if len(curves) != want:
            rule = "len(knots) - 3" if closed else "len(knots) - 2"
            raise ValueError(f"{len(k)} knots take {rule} = {want} local curves, got {len(curves)}")
        for j, c in enumerate(curves):
            try:
                check_curve(c)
            except ValueError as exc:
                raise ValueError(f"local curve {j}: {exc}") from None
        self._init(k, curves, closed, params)

    def _init(self, k, curves, closed, params, local=None) -> None:
        self._knots, self._curves, self._closed, self._params = k, curves, closed, params
        self._local = LocalCurves(curves) if local is None else local

    # -- attributes ---------------------------------------------------------
    @property
    def knots(self) -> np.ndarray:
        return self._knots

    @property
    def local_curves(self) -> tuple[Curve, ...]:
        return self._curves

    @property
    def closed(self) -> bool:
        return self._closed

    @property
    def parameters(self) -> dict:
        """``{"alpha": .., "beta": .., "gamma": .., "lam": ..}``."""
        return dict(zip(("alpha", "beta", "gamma", "lam"), self._params))

    @property
    def domain_knots(self) -> np.ndarray:
        """``t_1 .. t_N``: the ends of the spans."""
        return self._knots[1:-1]

    @property
    def domain(self) -> tuple[float, float]:
        return float(self._knots[1]), float(self._knots[-2])

    @property
    def period(self) -> float | None:
        lo, hi = self.domain
        return hi - lo if self._closed else None

    @property
    def span_count(self) -> int:
        return self._knots.size - 3

    def interval(self, j: int) -> tuple[float, float]:
        """``[t_j, t_{j+2}]``, the interval local curve ``j`` is defined on."""
        j = self._check_local(j)
        return float(self._knots[j]), float(self._knots[j + 2])

    def bezier_stack(self) -> tuple[int, np.ndarray] | None:
        """``(d, points)``, ``points`` ``(K, d + 1, 2)`` read-only, when every local curve is a Bézier curve of one
        degree ``d`` (what :meth:`from_curve` makes), else ``None``."""
        return self._local.bezier_stack()

    def _check_local(self, j) -> int:
        n = len(self._curves)
        j = check_integer("local curve index", j)
        if not -n <= j < n:
            raise ValueError(f"local curve index {j} is out of range for {n} local curves")
        return j % n

    # -- evaluation ---------------------------------------------------------
    def spans(self, t: np.ndarray) -> np.ndarray:
        """The span ``s`` (``[t_{s+1}, t_{s+2}]``) of each checked parameter; the right end in the last span."""
        return np.clip(np.searchsorted(self.domain_knots, t, side="right") - 1, 0, self.span_count - 1)

    def _parameters(self, t) -> np.ndarray:
        lo, hi = self.domain
        if self._closed:
            return reduced_parameters(t, lo, hi, hi - lo)
        return domain_parameters(t, lo, hi)

    def evaluate(self, t, derivative: int = 0) -> np.ndarray:
        """``c^(r)(t)``, shape ``(len(t), 2)``, ``r = derivative <= 3``. An open curve refuses ``t``
        outside its domain; a closed one reduces it modulo the period."""
        return self.derivatives(t, derivative)[-1]

    def derivatives(self, t, up_to: int) -> list[np.ndarray]:
        """``[c(t), c'(t), .., c^(up_to)(t)]``, each ``(len(t), 2)``, ``up_to <= 3``."""
        r = check_integer("derivative", up_to, 0)
        if r > 3:
            raise ValueError(f"an ERBS curve's derivatives go up to 3, asked for {r}")
        t = self._parameters(t)
        s = self.spans(t)
        left = self._knots[s + 1]
        width = self._knots[s + 2] - left
        B = erbs_basis((t - left) / width, r, *self._params)
        return [plane.T.copy() for plane in self.blend(s, t, B, r)]

    def blend(self, s: np.ndarray, t: np.ndarray, B: np.ndarray, up_to: int) -> list[np.ndarray]:
        """Leibniz' rule on spans ``s`` at ``t`` given ``B^(j)(w)`` (``B`` is ``(up_to + 1, len(t))``, in ``w``):
        ``[c(t), .., c^(up_to)(t)]`` as ``(2, len(t))`` planes."""
        k = self._knots
        right = s + 1
        if self._closed:
            right = right % len(self._curves)
        L = self._local.derivatives(s, t, k[s], k[s + 2], up_to)
        R = self._local.derivatives(right, t, k[s + 1], k[s + 3], up_to)
        inverse = 1.0 / (k[s + 2] - k[s + 1])
        out = []
        for r in range(up_to + 1):
            value = L[r].copy()
            scale = None
            for j in range(r + 1):
                if j:
                    scale = inverse if scale is None else scale * inverse
                weight = B[j] if j == 0 else comb(r, j) * B[j] * scale
                value += weight * (R[r - j] - L[r - j])
            out.append(value)
        return out

    # -- changed copies -----------------------------------------------------
    def with_local_curve(self, j: int, curve: Curve) -> "ErbsCurve":
        """A copy with local curve ``j`` replaced by ``curve``: the curve changes on the two spans around its knot."""
        j = self._check_local(j)
        curve = check_curve(curve)
        local = self._local.replaced(j, curve)
        new = object.__new__(ErbsCurve)
        new._init(self._knots, local.curves, self._closed, self._params, local)
        return new

    def with_local_point(self, j: int, i: int, xy) -> "ErbsCurve":
        """A copy with control point ``i`` of local curve ``j`` moved to ``xy``."""
        j = self._check_local(j)
        return self.with_local_curve(j, self._curves[j].with_point(i, xy))

    def with_parameters(self, alpha=None, beta=None, gamma=None, lam=None) -> "ErbsCurve":
        """A copy with some of ``alpha, beta, gamma, lam`` changed (``None`` keeps one)."""
        given = (alpha, beta, gamma, lam)
        params = check_erbs_parameters(*(old if new is None else new for old, new in zip(self._params, given)))
        new = object.__new__(ErbsCurve)
        new._init(self._knots, self._curves, self._closed, params, self._local)  # the local curves are shared
        return new

    # -- from a curve with derivatives ---------------------------------------
    @classmethod
    def from_curve(cls, curve: Curve, local_degree: int, knots=None, **parameters) -> "ErbsCurve":
        """An ERBS curve whose local Bézier curves are the Taylor polynomials of ``curve`` at the knots.

        ``knots`` (default: the curve's distinct domain knots) are the domain knots
        ``t_1 .. t_N``, inside the curve's domain; the local curve at ``t_k`` is the
        Taylor polynomial of degree ``local_degree`` of ``curve`` at ``t_k`` in Bernstein
        form on ``[t_{k-1}, t_{k+1}]`` (:mod:`.taylor`), so the blended curve has the
        position and first ``local_degree`` derivatives of ``curve`` at every knot.
        Open: ``t_0 = t_1`` and ``t_{N+1} = t_N``; a closed curve gives a closed ERBS curve.
        """
        curve = check_curve(curve)
        m = check_integer("local_degree", local_degree, 1)
        lo, hi = curve.domain
        if knots is None:
            inner = np.unique(curve.knot_values_in_domain())
        else:
            inner = _chosen_knots(knots, lo, hi)
        if curve.closed:
            period = curve.period
            if inner.size < 2 or not np.isclose(inner[-1] - inner[0], period, rtol=1e-12, atol=0):
                inner = np.concatenate([inner, [inner[0] + period]])
            full = np.concatenate([[inner[-2] - period], inner, [inner[1] + period]])
            centres = inner[:-1]
        else:
            full = np.concatenate([[inner[0]], inner, [inner[-1]]])
            centres = inner
        count = len(centres)
        derivatives = np.array(curve.derivatives(centres, m))  # (m + 1, K, 2)
        a, b = full[:count], full[2 : count + 2]
        points = taylor_bezier(derivatives, centres, a, b)
        local = []
        for j in range(count):
            local_knots = np.concatenate([np.full(m + 1, a[j]), np.full(m + 1, b[j])])
            local.append(Curve(points[j], m, local_knots))
        return cls(full, local, curve.closed, **parameters)

    # -- value semantics ----------------------------------------------------
    def __eq__(self, other):
        if not isinstance(other, ErbsCurve):
            return NotImplemented
        return (
            self._closed == other._closed
            and self._params == other._params
            and self._knots.shape == other._knots.shape
            and np.array_equal(self._knots, other._knots)
            and self._curves == other._curves
        )

    def __hash__(self):
        return hash((self._closed, self._params, self._knots.tobytes(), self._curves))

    def __repr__(self):
        kind = "closed" if self._closed else "open"
        return f"ErbsCurve({len(self._curves)} local curves, {kind}, domain={self.domain})"
