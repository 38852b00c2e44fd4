"""Knot insertion drawn as corner cutting: the old polygon, the new one, and where each new point sits.

Boehm (1980, *Inserting new knots into B-spline curves*, CAD 12; Piegl & Tiller
A5.1): inserting ``t`` into span ``k`` puts ``d`` new points
``q_j = (1 - a_j) c_{j-1} + a_j c_j`` on the legs of the old polygon,
``a_j = (t - t_j) / (t_{j+d} - t_j)``, ``j = k-d+1 .. k``; the other points stay.
:func:`corner_cutting` returns both polygons and the leg and ratio of every new
point, numbered as :meth:`Curve.insert_knot` numbers them.

A rational curve's points are blended in homogeneous coordinates ``(w x, w y, w)``.
Pure numpy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .checks import check_real
from .curve import Curve, check_curve
from .de_boor import span_of
from .rational import homogeneous, project

__all__ = ["CornerCutting", "corner_cutting"]


@dataclass(frozen=True)
class CornerCutting:
    """Boehm's knot insertion drawn as corner cutting (see :func:`corner_cutting`).

    ``old_points`` ``(n, 2)`` and ``new_points`` ``(n+1, 2)`` are the polygons before
    and after (closed polygons when ``closed``), ``new_points`` in the order of
    ``curve.insert_knot(t).points``; ``new_knots`` the knot vector after. New point
    ``m`` lies on the old leg ``legs[m] = (a, b)`` (indices into ``old_points``):
    ``new_points[m] = (1 - ratios[m]) old_points[a] + ratios[m] old_points[b]``.
    ``cut[m]`` marks the ``d`` points the insertion computes; the others are old
    points kept (``a == b``, ratio 0). ``alphas`` are Boehm's
    ``a_j = (t - t_j) / (t_{j+d} - t_j)``; on a rational curve they blend the
    homogeneous points, so the ratio in the plane is
    ``a w_b / ((1 - a) w_a + a w_b)`` and ``new_weights`` the blended weights
    (``old_weights`` and ``new_weights`` are ``None`` for a non-rational curve).
    ``span`` is the span ``k`` of ``t`` before insertion (``t`` becomes knot ``k + 1``).
    """

    t: float
    span: int
    degree: int
    closed: bool
    old_points: np.ndarray
    new_points: np.ndarray
    new_knots: np.ndarray
    legs: np.ndarray
    ratios: np.ndarray
    alphas: np.ndarray
    cut: np.ndarray
    old_weights: np.ndarray | None
    new_weights: np.ndarray | None

    def curve(self) -> Curve:
        """The curve after the insertion (with ``new_weights`` when rational)."""
        return Curve(self.new_points, self.degree, self.new_knots, closed=self.closed, weights=self.new_weights)


def _insertion_parameter(curve: Curve, t) -> tuple[float, int]:
    """``t`` checked for insertion as :meth:`Curve.insert_knot` checks it, and its span ``k``."""
    value = check_real("knot value t", t)
    lo, hi = curve.domain
    if curve.closed:
        value = float(curve.reduce_parameters([value])[0]) if not lo <= value <= hi else value
        if value == hi:
            value = lo
    elif not lo <= value <= hi:
        raise ValueError(f"cannot insert a knot at t = {value}: it is outside the domain [{lo}, {hi}]")
    knots, d = curve.knots, curve.degree
    m = int(np.searchsorted(knots, value, "right") - np.searchsorted(knots, value, "left"))
    if m + 1 > d:
        if not curve.closed and m == d + 1 and value in (lo, hi):
            end = "start" if value == lo else "end"
            raise ValueError(
                f"cannot insert a knot at t = {value}: it is the clamped {end} of the domain, "
                f"where the knot already has multiplicity {d + 1}"
            )
        raise ValueError(
            f"cannot insert knot t = {value}: its multiplicity {m} would become {m + 1}, above the degree {d}"
        )
    return value, span_of(curve, value)[1]


def _extended_knots(curve: Curve, j: np.ndarray) -> np.ndarray:
    """Knots ``t_j`` of a closed curve for any index, ``t_{j+n} = t_j + T``; stored values where stored."""
    knots, n, T = curve.knots, curve.n, curve.period
    size = len(knots)
    r = np.where(j < 0, -((-j + n - 1) // n), np.where(j >= size, (j - size) // n + 1, 0))
    return knots[j - r * n] + r * T


def corner_cutting(curve: Curve, t) -> CornerCutting:
    """Knot insertion at ``t`` as corner cutting: the old polygon, the new one, and where each new point sits.

    Boehm's algorithm (Boehm 1980; Piegl & Tiller A5.1): for ``t`` in span
    ``t_k <= t < t_{k+1}`` the new coefficients are ``c_j`` (``j <= k-d``),
    ``(1 - a_j) c_{j-1} + a_j c_j`` with ``a_j = (t - t_j) / (t_{j+d} - t_j)``
    (``k-d+1 <= j <= k``: ``d`` points cut into the legs ``c_{j-1} c_j``), and
    ``c_{j-1}`` beyond. On a closed curve the periodic copies ``t + rT`` are
    inserted too (the new coefficients repeat with period ``n + 1``) and the new
    polygon is numbered as :meth:`Curve.insert_knot` numbers it. ``t`` is checked
    as ``insert_knot`` checks it: in the domain (reduced modulo the period when
    closed) and the knot's multiplicity at most ``d`` afterwards. Rational:
    see :class:`CornerCutting`.
    """
    curve = check_curve(curve)
    w = curve.weights if curve.rational else None
    t, k = _insertion_parameter(curve, t)
    d, knots, n = curve.degree, curve.knots, curve.n
    j = np.arange(k - d + 1, k + 1)  # the cut points; t_j .. t_{j+d} are stored knots
    width = knots[j + d] - knots[j]
    a = np.where(width > 0, (t - knots[j]) / np.where(width > 0, width, 1.0), 0.0)
    if curve.closed:
        # one period of new coefficients, j = k-d+1 .. k+n+1-d; new point m is the one with j = m mod (n+1)
        jj = np.arange(k - d + 1, k + n + 2 - d)
        first, second = (jj - 1) % n, jj % n
        m = jj % (n + 1)
        order = np.argsort(m)
        jj, first, second = jj[order], first[order], second[order]
        cut = jj <= k
    else:
        jj = np.arange(n + 1)
        cut = (jj >= k - d + 1) & (jj <= k)
        first = np.where(jj <= k - d, jj, jj - 1)
        second = np.where(cut, jj, first)
    alphas = np.zeros(n + 1)
    alphas[cut] = a[jj[cut] - (k - d + 1)]
    second = np.where(cut, second, first)
    P = curve.points
    if w is None:
        ratios = alphas
        new_points = (1.0 - ratios)[:, None] * P[first] + ratios[:, None] * P[second]
        new_weights = None
    else:
        H = homogeneous(P, w)
        Hn = (1.0 - alphas)[:, None] * H[first] + alphas[:, None] * H[second]
        new_points, new_weights = project(Hn)
        ratios = alphas * w[second] / new_weights
        new_points[~cut] = P[first[~cut]]
    if curve.closed:
        new_knots = _closed_knots_after(curve, t, k)
    else:
        new_knots = np.insert(knots, k + 1, t)
    legs = np.column_stack([first, second])
    return CornerCutting(
        t=t,
        span=k,
        degree=d,
        closed=curve.closed,
        old_points=P,
        new_points=new_points,
        new_knots=new_knots,
        legs=legs,
        ratios=ratios,
        alphas=alphas,
        cut=cut,
        old_weights=None if w is None else w.copy(),
        new_weights=new_weights,
    )


def _closed_knots_after(curve: Curve, t: float, k: int) -> np.ndarray:
    """The ``n + 2d + 2`` knots ``s_0 ..`` of a closed curve after inserting ``t`` (span ``k``) and its copies.

    Numbered as :meth:`Curve.insert_knot` numbers them, so that ``s_d = t_d``:
    ``s_j = t_j`` for ``k-n < j <= k``, ``s_{k+1} = t``, ``s_j = t_{j-1}`` for
    ``k+2 <= j <= k+n+1``, and the copies ``t -/+ T`` at ``k-n`` and ``k+n+2``
    (``t_j`` extended by the period where the stored vector ends). A copy is
    placed relative to its neighbouring knot, as ``insert_knot`` does, so rounding
    never makes the vector decrease.
    """
    n, d = curve.n, curve.degree
    s = np.arange(n + 2 * d + 2)
    old = np.where(s < k - n, s + 1, np.where(s <= k, s, np.where(s <= k + n + 1, s - 1, s - 2)))
    out = _extended_knots(curve, old)
    out[s == k + 1] = t
    offset = t - curve.knots[k]
    for copy, base in ((k - n, k - n), (k + n + 2, k + n)):
        if 0 <= copy < out.size:
            lo_knot, hi_knot = _extended_knots(curve, np.array([base, base + 1]))
            out[copy] = min(max(lo_knot + offset, lo_knot), hi_knot)
    return out
