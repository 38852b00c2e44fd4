"""The rules of a blending spline's whole-local-curve and knot drags (no Qt).

**A local curve moved, turned or scaled at its knot point.** Local curve ``j`` belongs to
the domain knot ``t_k = domain_knots[j]``; the blend passes through its *knot point*
``c(t_k) = c_j(t_k)`` (:func:`knot_point`). A drag maps the curve's control points by
a similarity about that point (:func:`local_curve_transform`), from the press at
``p`` to the mouse at ``m``, with ``c`` the knot point at the press:

* ``"move"``: ``P + (m - p)``, a translation (the knot point moves with the curve);
* ``"turn"``: a rotation about ``c`` by the angle from ``p - c`` to ``m - c``;
* ``"scale"``: a uniform scaling about ``c`` by ``|m - c| / |p - c|``.

An affine map of the control points maps the curve the same way (affine invariance,
Piegl & Tiller §3.2 / §4.2, rational curves too, their weights kept), so the local curve
keeps its shape, and a turn or a scaling keeps the knot point where it is. Only local
curve ``j`` changes, so the blend changes only on the two spans ``[t_{k-1}, t_{k+1}]``
around its knot (:meth:`~bspline_editor.core.ErbsCurve.with_local_curve`), bit for bit
elsewhere.

**A domain knot moved.** ``t_k`` moves between its neighbours (:func:`erbs_knot_range`:
stopped a thousandth of the two spans short of each; the first and last domain knots
are the ends of the domain and stay, and so do a closed curve's, whose period they
set). The local curves whose intervals ``[t_{j-1}, t_{j+1}]`` end at ``t_k`` (the two
neighbours of local curve ``k``) keep their control points, and their own knots are
mapped affinely onto their new intervals, ``u' = lo' + (u - a)(hi' - lo') / (b - a)``
for the old own domain ``[a, b]``, so each local curve stays the same drawing,
traversed over its new interval, and its own domain remains its interval (what
:meth:`~bspline_editor.core.ErbsCurve.from_curve` makes). The curve at ``t_k``
keeps its interval and its parametrisation; the blend's point there slides along it.
Because the neighbours' knots ``t_{k±1}`` now lie at another fraction of their
intervals, their knot points slide along them too: the blend changes on the four
spans ``[t_{k-2}, t_{k+2}]`` (GMlib's ``PERBSCurve`` maps its local curves' domains the
same way). A closed curve keeps its outer knots periodic.
"""

from __future__ import annotations

import math

import numpy as np

from ..core import Curve, ErbsCurve
from .limits import MAX_COORDINATE

__all__ = [
    "KINDS", "KNOT_GAP", "erbs_knot_range", "knot_point", "knot_points", "local_curve_transform",
    "moved_erbs_knot", "transformed_local_curve",
]  # fmt: skip

#: The three drags of a local curve's handle.
KINDS = ("move", "turn", "scale")
#: A dragged knot stops this fraction of its two spans short of each neighbour.
KNOT_GAP = 1e-3
#: The smallest and largest factor of one scaling drag.
SCALE_LIMITS = (1e-3, 1e3)


def knot_points(erbs: ErbsCurve, which=None) -> tuple[np.ndarray, np.ndarray]:
    """``(points, tangents)``, each ``(K, 2)``: the blend and its first derivative at the knot of every local
    curve (or of the local curves ``which``, an index array)."""
    t = erbs.domain_knots[: len(erbs.local_curves)]
    value, first = erbs.derivatives(t if which is None else t[which], 1)
    return value, first


def knot_point(erbs: ErbsCurve, j: int) -> np.ndarray:
    """``c(t_k)``, the point of the blend (and of local curve ``j``) at local curve ``j``'s knot."""
    return erbs.evaluate([erbs.domain_knots[j % len(erbs.local_curves)]])[0]


def local_curve_transform(kind: str, centre, press, mouse) -> tuple[np.ndarray, np.ndarray]:
    """``(M, b)`` of the map ``P -> M P + b`` that a drag of ``kind`` from ``press`` to ``mouse`` makes
    (module docstring); a turn or a scaling with the press on ``centre`` is the identity."""
    if kind not in KINDS:
        raise ValueError(f"a local curve drag is one of {', '.join(KINDS)}, got {kind!r}")
    c, p, m = (np.asarray(v, dtype=float) for v in (centre, press, mouse))
    if kind == "move":
        return np.eye(2), m - p
    a, b = p - c, m - c
    if not (np.any(a) and np.any(b)):
        return np.eye(2), np.zeros(2)
    if kind == "turn":
        angle = math.atan2(b[1], b[0]) - math.atan2(a[1], a[0])
        cos, sin = math.cos(angle), math.sin(angle)
        M = np.array([[cos, -sin], [sin, cos]])
    else:
        factor = min(max(math.hypot(*b) / math.hypot(*a), SCALE_LIMITS[0]), SCALE_LIMITS[1])
        M = np.eye(2) * factor
    return M, c - M @ c


def transformed_local_curve(erbs: ErbsCurve, j: int, matrix, offset) -> ErbsCurve:
    """``erbs`` with local curve ``j``'s control points ``P`` mapped to ``matrix P + offset``.

    ``ValueError`` when a mapped point is not finite or lies beyond the editor's coordinate limit
    (the caller keeps the curve as it was)."""
    curve = erbs.local_curves[j]
    points = curve.points @ np.asarray(matrix, dtype=float).T + np.asarray(offset, dtype=float)
    if not np.isfinite(points).all() or np.abs(points).max() > MAX_COORDINATE:
        raise ValueError(f"local curve {j} would go beyond ±{MAX_COORDINATE:.0e}, the largest coordinate the editor works with")
    return erbs.with_local_curve(j, curve.with_points(points))


def erbs_knot_range(erbs: ErbsCurve, k: int) -> tuple[float, float]:
    """Where domain knot ``k`` may go: between its neighbours, :data:`KNOT_GAP` of the two spans short of each.
    ``ValueError`` for the first or last domain knot (the ends of the domain) or an index out of range."""
    knots = erbs.domain_knots
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)):
        raise ValueError(f"a knot index must be an integer, got {k!r}")
    k = int(k)
    if not 0 <= k < len(knots):
        raise ValueError(f"knot index {k} is out of range for {len(knots)} domain knots")
    if k in (0, len(knots) - 1):
        raise ValueError(f"knot {k} is an end of the domain [{knots[0]:g}, {knots[-1]:g}] and stays where it is")
    gap = KNOT_GAP * (knots[k + 1] - knots[k - 1])
    return float(knots[k - 1] + gap), float(knots[k + 1] - gap)


def _remapped(curve: Curve, lo: float, hi: float) -> Curve:
    """``curve`` with its own knots mapped affinely onto ``[lo, hi]`` (its points unchanged)."""
    a, b = curve.domain
    if (a, b) == (lo, hi):
        return curve
    own = curve.knots
    knots = lo + (own - a) * ((hi - lo) / (b - a))
    knots[own == a], knots[own == b] = lo, hi  # the domain's ends exactly
    return Curve(curve.points, curve.degree, knots, curve.closed, curve.weights if curve.rational else None)


def moved_erbs_knot(erbs: ErbsCurve, k: int, value: float) -> ErbsCurve:
    """``erbs`` with domain knot ``k`` at ``value`` clamped to :func:`erbs_knot_range`, the neighbouring local
    curves' own knots re-mapped onto their new intervals (module docstring); ``erbs`` itself if nothing moves."""
    lo, hi = erbs_knot_range(erbs, k)
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"a knot must be a finite number, got {value}")
    value = min(max(value, lo), hi)
    knots = np.array(erbs.knots)
    if knots[k + 1] == value:
        return erbs
    knots[k + 1] = value
    count = len(erbs.local_curves)
    if erbs.closed:
        n = len(knots) - 2
        period = knots[n] - knots[1]
        knots[0], knots[n + 1] = knots[n - 1] - period, knots[2] + period
    curves = list(erbs.local_curves)
    for j in {(k - 1) % count, (k + 1) % count} if erbs.closed else {k - 1, k + 1} & set(range(count)):
        curves[j] = _remapped(curves[j], float(knots[j]), float(knots[j + 2]))
    return ErbsCurve(knots, curves, erbs.closed, **erbs.parameters)
