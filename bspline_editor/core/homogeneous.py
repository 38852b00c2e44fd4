"""What de Boor, blossoms, Bézier pieces and corner cutting share: input checks, the span of ``t``, homogeneous coordinates.

**Rational curves.** Every construction runs its recursion on homogeneous points
``(w x, w y, w)`` and projects each returned point. Weights come from
``curve.weights`` when the curve has them (``None`` or all ones: the plain
B-spline path), or from the ``weights=`` keyword, ``(n,)`` positive numbers,
wrapped like the points on a closed curve (:func:`curve_weights`).

Conventions are the core's: the span of ``t`` is the ``i`` with
``t_i <= t < t_{i+1}`` (the right end of the domain in the last non-empty span);
a closed curve reduces ``t`` modulo its period (:func:`span_of`). Bad input
raises ``ValueError`` naming the problem and the value. Internal to the core:
the names here are not exported by :mod:`bspline_editor.core`.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers

import numpy as np

from .curve import Curve

__all__ = [
    "check_curve",
    "check_number",
    "check_span",
    "coefficient_weights",
    "curve_takes_weights",
    "curve_weights",
    "project",
    "span_of",
    "to_homogeneous",
]


def check_curve(curve) -> Curve:
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    return curve


def check_number(name: str, value) -> float:
    """``value`` as a finite float, or ``ValueError`` (bools, strings and arrays of size > 1 are refused)."""
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be one real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def span_of(curve: Curve, t) -> tuple[float, int]:
    """``(t, i)``: ``t`` checked (reduced modulo the period on a closed curve) and its span ``t_i <= t < t_{i+1}``."""
    value = check_number("t", t)
    lo, hi = curve.domain
    if not lo <= value <= hi:
        if not curve.closed:
            raise ValueError(f"t = {value} is outside the domain [{lo}, {hi}]")
        value = float(curve.reduce_parameters([value])[0])
    knots = curve.knots
    N = len(curve.coefficients)
    i = int(np.searchsorted(knots, value, "right")) - 1
    if i >= N:  # the right end belongs to the last non-empty span
        i = int(np.searchsorted(knots, knots[N], "left")) - 1
    return value, i


def check_span(curve: Curve, span) -> int:
    """``span`` as the index of a non-empty span ``[t_span, t_{span+1})`` of the domain, or ``ValueError``."""
    if isinstance(span, (bool, np.bool_)) or not isinstance(span, numbers.Integral):
        raise ValueError(f"span must be an integer knot index, got {span!r}")
    span = int(span)
    d, knots, N = curve.degree, curve.knots, len(curve.coefficients)
    if not d <= span < N:
        raise ValueError(f"span {span} is not a span of the domain: the domain's spans are {d} .. {N - 1}")
    if not knots[span] < knots[span + 1]:
        raise ValueError(f"span {span} is empty: t_{span} = t_{span + 1} = {knots[span]}")
    return span


def curve_weights(curve: Curve, weights) -> np.ndarray | None:
    """The curve's ``(n,)`` weights, checked, or ``None`` when the curve is not rational (no weights, or all ones).

    ``weights=None`` takes ``curve.weights`` if the curve has them; explicit weights
    override them (the tests' way of exercising the rational path).
    """
    if weights is None:
        if getattr(curve, "rational", None) is False:
            return None
        weights = getattr(curve, "weights", None)
        if weights is None:
            return None
    try:
        w = np.asarray(weights, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"weights must be {curve.n} positive numbers: {exc}") from None
    if w.shape != (curve.n,):
        raise ValueError(f"weights must have shape ({curve.n},), one per control point, got {w.shape}")
    bad = np.flatnonzero(~(np.isfinite(w) & (w > 0)))
    if bad.size:
        raise ValueError(f"weights must be finite and positive, weight {bad[0]} is {w[bad[0]]}")
    if np.all(w == 1.0):
        return None
    return w


def coefficient_weights(curve: Curve, w: np.ndarray, index) -> np.ndarray:
    """The weights of the coefficients ``c_index`` (``w_{index mod n}`` on a closed curve)."""
    return w[np.asarray(index) % curve.n] if curve.closed else w[index]


def to_homogeneous(points: np.ndarray, w: np.ndarray | None) -> np.ndarray:
    """``(w x, w y, w)`` for each point, or the points themselves when ``w`` is ``None``."""
    if w is None:
        return points
    return np.concatenate([points * w[..., None], w[..., None]], axis=-1)


def project(h: np.ndarray) -> np.ndarray:
    """``(X, Y, W) -> (X / W, Y / W)``; 2-column (non-rational) arrays pass through."""
    if h.shape[-1] == 2:
        return h
    return h[..., :2] / h[..., 2:]




@functools.lru_cache(maxsize=1)
def curve_takes_weights() -> bool:
    """Whether :class:`Curve` has a ``weights`` argument yet (rational curves are being added to the core)."""
    try:
        return "weights" in inspect.signature(Curve).parameters
    except (TypeError, ValueError):  # pragma: no cover - Curve always has a signature
        return False

