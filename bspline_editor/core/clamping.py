"""The clamped equivalent of a curve: the same curve on the same domain, with end knots of multiplicity ``d + 1``.

A B-spline of degree ``d`` with knots ``t_0 .. t_{N+d}`` is drawn on its domain
``[a, b] = [t_d, t_N]``. Its *clamped* form has the knots
``[a]*(d+1) + (the knots strictly inside (a, b)) + [b]*(d+1)``: it starts at its
first control point and ends at its last, and nothing outside the domain is left
in its data. That is the form every CAD reader evaluates alike (a reader that
walks the whole knot vector of an unclamped spline draws the curve beyond its
domain), so it is what the DXF export writes.

The conversion is Boehm's knot insertion (Piegl & Tiller, *The NURBS Book*, 2nd ed.,
A5.1; :func:`.insertion.boehm`): ``a`` is inserted until its multiplicity is ``d``,
after which ``C(a)`` is a control point and the rows before it (whose basis
functions vanish on the domain) are dropped; the same at ``b``. This is the
"clamping" step of P&T §12.3 done by insertion. Only convex combinations are
formed, so the result equals the curve to rounding, and the rows no insertion
touched are the curve's own coefficients, bit for bit: an open curve that is
clamped already comes back unchanged.

A closed curve goes through its unrolled periodic form (the ``n + d``
coefficients ``p_{i mod n}`` on the ``n + 2d + 1`` knots) and comes out as an
open clamped curve whose first and last control points are one point (set equal
exactly; they agree to rounding). Rational curves are clamped in homogeneous
coordinates ``(w x, w y, w)`` (P&T §5.2). Pure numpy.

:func:`closed_from_clamped` goes back: the closed curve whose clamped form a
given open clamped curve is, when its seam is smooth (the "unclamping" of P&T
§12.3, done here as the inverse of the same insertions).
"""

from __future__ import annotations

import numpy as np

from .curve import Curve, check_curve
from .insertion import boehm
from .knots import multiplicity
from .periodic import period_knots

__all__ = ["clamped", "clamp_rows", "closed_from_clamped", "is_clamped"]


def is_clamped(curve: Curve) -> bool:
    """True for an open curve whose first and last ``d + 1`` knots are equal (its clamped form is itself)."""
    curve = check_curve(curve)
    k, d = curve.knots, curve.degree
    return (not curve.closed) and bool(np.all(k[: d + 1] == k[d]) and np.all(k[-d - 1 :] == k[-d - 1]))


def clamp_rows(U: np.ndarray, C: np.ndarray, d: int):
    """Clamp the spline with knots ``U`` and coefficient rows ``C`` (any width) on its domain ``[U[d], U[N]]``.

    Returns ``(V, R, kept)``: the clamped knots, the new rows, and for each new
    row the index of the row of ``C`` it is (``-1`` for a row made by insertion).
    """
    U = np.asarray(U, dtype=float)
    C = np.asarray(C, dtype=float)
    N = len(C)
    kept = np.arange(N)
    a, b = float(U[d]), float(U[N])
    # the start: a to multiplicity d, then C(a) is the row e - d (e: the last index of a's run)
    for _ in range(max(0, d - multiplicity(U, a))):
        k = int(np.searchsorted(U, a, "right")) - 1
        U, C = boehm(U, C, d, a, k)
        kept = np.concatenate([kept[: k - d + 1], np.full(d, -1), kept[k:]])
    e = int(np.searchsorted(U, a, "right")) - 1
    s = e - d
    U = np.concatenate([[a], U[s + 1 :]])
    C, kept = C[s:], kept[s:]
    # the end: b to multiplicity d, then C(b) is the row f - 1 (f: the first index of b's run)
    for _ in range(max(0, d - multiplicity(U, b))):
        k = int(np.searchsorted(U, b, "left")) - 1
        U, C = boehm(U, C, d, b, k)
        kept = np.concatenate([kept[: k - d + 1], np.full(d, -1), kept[k:]])
    f = int(np.searchsorted(U, b, "left"))
    return np.concatenate([U[: f + d], [b]]), C[:f], kept[:f]


def clamped(curve: Curve) -> Curve:
    """The open curve with clamped knots that equals ``curve`` on its domain (see the module's docstring).

    Same degree and domain, so a parameter means the same point on both. The
    control points and weights of an open curve that is clamped already are
    returned unchanged; otherwise the rows no insertion reached are the curve's
    own, bit for bit, and the others are exact to rounding. A polynomial curve
    (``curve.rational`` False) gives a curve without weights.
    """
    curve = check_curve(curve)
    if is_clamped(curve):
        return curve
    d = curve.degree
    coefficients = curve.coefficients
    rational = curve.rational
    if rational:
        w = curve.coefficient_weights
        rows = np.column_stack([coefficients * w[:, None], w])
    else:
        rows = coefficients
    knots, R, kept = clamp_rows(curve.knots, rows, d)
    old = kept >= 0
    if rational:
        weights = R[:, 2].copy()
        points = R[:, :2] / weights[:, None]
        points[old], weights[old] = coefficients[kept[old]], w[kept[old]]
    else:
        points, weights = R.copy(), None
        points[old] = coefficients[kept[old]]
    if curve.closed:  # one point: the seam, reached from both sides
        points[-1] = points[0]
        if weights is not None:
            weights[-1] = weights[0]
    return Curve(points, d, knots, weights=weights)


def closed_from_clamped(curve: Curve, rtol: float = 1e-9) -> Curve | None:
    """The smoothest closed curve whose :func:`clamped` form is ``curve``, or ``None`` if there is none.

    ``curve`` is an open clamped curve of degree ``d`` with ``N`` control points
    whose first and last meet (the seam). A closed curve whose seam knot has
    multiplicity ``m`` (so that it is ``C^(d-m)`` there) has ``n = N - d - 1 + m``
    points; the knots of its period are ``curve``'s end knot ``a`` ``m`` times,
    every knot inside, and the end knot ``b``, extended periodically. Clamping is
    linear in the points (homogeneous rows for a rational curve): the same Boehm
    insertions (:func:`clamp_rows`) applied to the unit rows give the ``N x n``
    matrix, and the points are its least-squares solution. The rows no insertion
    makes are the points themselves and are taken as they are, bit for bit.
    ``m = 1, 2, ..`` are tried in turn, and the first answer whose clamped form is
    ``curve`` within ``rtol`` of the curve's size (weights within ``rtol``) is
    returned. ``m = d`` always fits a curve whose ends meet: a seam with a corner
    comes back as a ``d``-fold knot.
    """
    curve = check_curve(curve)
    if not is_clamped(curve):
        return None
    d, N = curve.degree, curve.n
    points, w = curve.points, curve.weights
    size = float(np.ptp(points, axis=0).max()) or 1.0
    if np.abs(points[0] - points[-1]).max() > rtol * size or abs(w[0] - w[-1]) > rtol * w[0]:
        return None
    k = curve.knots
    rows = np.column_stack([points * w[:, None], w]) if curve.rational else points
    for m in range(1, d + 1):
        closed = _closed_with_seam(curve, rows, np.concatenate([[k[d]] * m, k[d + 1 : N], [k[N]]]))
        if closed is not None:
            again = clamped(closed)
            if np.abs(again.points - points).max() <= rtol * size and np.abs(again.weights / w - 1.0).max() <= rtol:
                return closed
    return None


def _closed_with_seam(curve: Curve, rows: np.ndarray, period: np.ndarray) -> Curve | None:
    """The closed curve on the knots of one ``period`` that clamps closest to ``curve`` (least squares), if valid."""
    d, N = curve.degree, curve.n
    n = len(period) - 1
    if n < 2:
        return None
    U = period_knots(period, d)
    unit = np.eye(n)[np.arange(n + d) % n]  # the unrolled rows p_{i mod n}, as unit vectors
    try:
        V, M, kept = clamp_rows(U, unit, d)
    except (ValueError, IndexError):
        return None
    k = curve.knots
    if M.shape != (N, n) or V.shape != k.shape or np.abs(V - k).max() > 4 * np.finfo(float).eps * np.abs(k).max():
        return None
    solved = np.linalg.lstsq(M, rows, rcond=None)[0]
    own = kept >= 0  # rows that are a point of the closed curve itself
    if curve.rational:
        if not np.all(solved[:, 2] > 0):
            return None
        weights = solved[:, 2].copy()
        points = solved[:, :2] / weights[:, None]
        weights[kept[own] % n] = curve.weights[own]
    else:
        points, weights = solved, None
    points[kept[own] % n] = curve.points[own]
    try:
        return Curve(points, d, U, closed=True, weights=weights)
    except ValueError:
        return None
