"""The deviation between two curves (Rhino's CrvDeviation): the largest and smallest distance from the
points of ``a`` to the curve ``b``, and where they are.

For each of ``samples`` parameters ``t_a`` of ``a`` the nearest point of ``b`` is found by a
dense search over samples of ``b`` (exact: a grid of cells for points near ``b``, a tree of bounding
boxes for the others, :mod:`.nearest_samples`) and refined by Newton's method on the closest-point
equation ``(b(u) − p) · b'(u) = 0`` (Piegl & Tiller §6.1, eq. 6.3) on each of the two steps of the
samples beside it, and where the sample's knot span ends at a corner of ``b`` (a knot where ``b`` is
only C0) on the whole knot span past the corner, each on the polynomial piece of its own knot span and
clamped to its step or span (a corner is reached from either side; on a polyline's segment one step is
the exact foot of the perpendicular), the nearest kept, each point stopped once its step, or the next
one its quadratic convergence foretells, is down to rounding, and never accepted where it is farther
than the sample it started from. The samples of ``a`` include its corners (the distance can have its
largest or smallest value at a kink of ``a``). The largest and the smallest
of these distances are then refined over ``t_a``: the few largest and smallest local extremes of the
samples, each by rounds of sampling its bracket between the neighbouring samples and shrinking the
bracket round the best (a grid search; each round narrows it 8 times; a bracket's points are searched
together, :func:`.nearest_samples.nearest_in_groups`). A bracket stops early once it cannot reach the
best found so far: its later points lie within 8/7 of a step of its samples, and the distance to ``b``
changes by at most ``|a'|`` times the change in ``t_a`` (``|a'|`` bounded by the Bezier points of the
derivative's pieces, the convex hull property). Everything is done for all points at once (numpy); the
two 1000-point curves of ``python -m bspline_editor.bench.joins`` take 30–35 ms of CPU.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..basis_functions.knots import find_spans
from ..basis_functions.rational import project_derivatives
from ..curve.curve import Curve, check_curve
from ..curve.evaluation import spline_derivatives
from .nearest_samples import Samples, nearest_in_groups, nearest_samples, parameter_grid

__all__ = ["Deviation", "deviation"]

#: Samples of ``b`` a span, for the dense search.
SEARCH_SAMPLES = 16
#: Samples of ``a`` a span, where the search starts (the extremes are refined between them).
A_SAMPLES = 8
#: Parameters of ``a`` a bracket, and rounds, of the refinement of the extremes.
REFINE_SAMPLES = 17
REFINE_ROUNDS = 7
#: The largest and the smallest local extremes of the samples that are refined.
EXTREMES = 64
#: Newton steps at most; a point stops once the next step its last two foretell is below ``FORETOLD``
#: times rounding.
NEWTON_STEPS = 6
FORETOLD = 1 / 16


@dataclass(frozen=True)
class Deviation:
    """``largest`` and ``smallest`` distance from points of ``a`` to ``b``; ``largest_at`` and
    ``smallest_at`` the parameter pairs ``(t_a, t_b)`` where they are."""

    largest: float
    smallest: float
    largest_at: tuple[float, float]
    smallest_at: tuple[float, float]


def _speed_bound(a: Curve) -> float:
    """A bound of ``|a'(t)|`` over the whole domain: the largest of the Bezier control points of the
    derivative's pieces (the convex hull property of each piece, Piegl & Tiller eq. 3.4 and §5.1);
    infinite for a rational curve (whose derivative is a quotient)."""
    if a.rational:
        return np.inf
    Q = a.pieces.bezier(1)
    return float(np.hypot(Q[..., 0], Q[..., 1]).max()) if Q.size else 0.0


def _on_spans(b: Curve, u: np.ndarray, spans: np.ndarray, up_to: int) -> list[np.ndarray]:
    """``[b(u), .., b^(up_to)(u)]`` from the polynomial piece of the knot span ``spans`` at each ``u``
    (a piece's one-sided derivatives at its own ends, a corner's included): the Bezier/Taylor form of the
    pieces, a rational curve's by the quotient rule (Piegl & Tiller eq. 4.8)."""
    d = b.degree
    H = spline_derivatives(b.pieces, u, list(range(min(up_to, d) + 1)), spans)
    if b.rational:
        return list(project_derivatives(H + [np.zeros((len(u), 3))] * (up_to - d))[: up_to + 1])
    return H + [np.zeros((len(u), 2))] * (up_to - d)


def _points(a: Curve, t: np.ndarray) -> np.ndarray:
    """``a(t)`` for ``t`` in the domain, from the pieces' Taylor tables however many there are (so that a
    point does not depend on which others are evaluated with it)."""
    return _on_spans(a, t, find_spans(a.knots, a.degree, t), 0)[0]


def _nearest(samples: Samples, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each point, the parameter of ``b``'s nearest point and the distance to it: the nearest sample,
    then Newton's method on the closest-point equation (Piegl & Tiller eq. 6.3) on each of the two steps of
    the grid beside the sample and on the knot span past a corner that ends the sample's span, each on its
    own knot span's polynomial and clamped to its step or span (so a corner of ``b``, a knot where the
    curve is only C0, is reached from both sides, and a segment of a polyline is solved exactly in one
    step), the nearest kept; each iterated until its step is down to
    rounding, or the next step is foretold to be (at most :data:`NEWTON_STEPS` steps)."""
    b, grid, values = samples.b, samples.grid, samples.values
    best = nearest_samples(points, samples) if points.ndim == 2 else nearest_in_groups(points, samples)
    points = points.reshape(-1, 2)
    m, steps = len(points), len(grid) - 1
    gap = values[best] - points
    start = np.hypot(gap[:, 0], gap[:, 1])
    # the step before the sample, then the one after (a closed curve's steps run round its seam), each
    # started from its end at the sample; and where the sample's knot span ends at a corner, the whole
    # knot span past the corner, started from the corner
    before, after = best - 1, best.copy()
    if b.closed:
        before, after = before % steps, after % steps
    else:
        before, after = np.maximum(before, 0), np.minimum(after, steps - 1)
    per, spans_b = samples.per_span, steps // samples.per_span
    nxt, prv = after // per + 1, before // per  # the knots at the far ends of the sample's span(s)
    if b.closed:
        go_on, go_back = samples.corner[nxt], samples.corner[prv]
        nxt_span, prv_span = nxt % spans_b, (prv - 1) % spans_b
    else:
        go_on = (nxt < spans_b) & samples.corner[nxt]
        go_back = (prv > 0) & samples.corner[prv]
        nxt_span, prv_span = np.minimum(nxt, spans_b - 1), np.maximum(prv - 1, 0)
    ahead, behind = np.flatnonzero(go_on), np.flatnonzero(go_back)
    owner = np.concatenate([np.arange(m), np.arange(m), ahead, behind])
    first = np.concatenate([before, after, nxt_span[ahead] * per, prv_span[behind] * per])
    ends = np.concatenate([before + 1, after + 1, nxt_span[ahead] * per + per, prv_span[behind] * per + per])
    low, high = grid[first], grid[ends]
    spans = samples.spans[first]
    u = np.concatenate([high[:m], low[m : 2 * m + len(ahead)], high[2 * m + len(ahead) :]])
    target = points[owner]
    count = len(owner)
    lo_b, hi_b = b.domain
    active = np.arange(count)
    previous = np.zeros(count)
    tiny = 4 * np.finfo(float).eps * max(abs(lo_b), abs(hi_b), hi_b - lo_b)
    stall = np.sqrt(tiny * samples.span)
    for _ in range(NEWTON_STEPS):
        now = u[active]
        c, c1, c2 = _on_spans(b, now, spans[active], 2)
        rx, ry = c[:, 0] - target[active, 0], c[:, 1] - target[active, 1]
        f = rx * c1[:, 0] + ry * c1[:, 1]
        df = c1[:, 0] * c1[:, 0] + c1[:, 1] * c1[:, 1] + rx * c2[:, 0] + ry * c2[:, 1]
        ok = df > 0
        new = np.clip(now - np.where(ok, f / np.where(ok, df, 1.0), 0.0), low[active], high[active])
        u[active] = new
        step, last = np.abs(new - now), previous[active]
        # a point stops once its step is down to rounding, or the next one Newton's quadratic convergence
        # foretells is (|s_{k+1}| ~ C s_k^2, C ~ |s_k| / s_{k-1}^2), or its steps, already small, no longer
        # shrink (rounding in a flat distance function: a nearest point far from unique)
        foretold = step**3 <= FORETOLD * tiny * last**2
        stalled = (2 * step >= last) & (step < stall) & (last > 0)
        on = (step > tiny) & ~foretold & ~stalled
        previous[active] = step
        active = active[on]
        if not len(active):
            break
    gap = _on_spans(b, u, spans, 0)[0] - target
    distance = np.hypot(gap[:, 0], gap[:, 1])
    # each point's nearest candidate, the first of equals (each point is at most once among those ahead,
    # and once among those behind)
    found, u_found = distance[:m].copy(), u[:m].copy()
    for at, whose in ((m, np.arange(m)), (2 * m, ahead), (2 * m + len(ahead), behind)):
        d_at, u_at = distance[at : at + len(whose)], u[at : at + len(whose)]
        nearer = d_at < found[whose]
        found[whose[nearer]], u_found[whose[nearer]] = d_at[nearer], u_at[nearer]
    distance, u = found, u_found
    worse = distance > start
    u[worse], distance[worse] = grid[best][worse], start[worse]
    return b.reduce_parameters(u), distance


def _corners(a: Curve) -> np.ndarray:
    """The knots inside ``a``'s domain where ``a`` is only C0 (multiplicity at least the degree): where the
    distance to ``b`` can have its largest or smallest value at a kink of ``a``."""
    lo, hi = a.domain
    values, counts = np.unique(a.knots, return_counts=True)
    return values[(counts >= a.degree) & (values > lo) & (values < hi)]


def deviation(a: Curve, b: Curve, samples: int | None = None) -> Deviation:
    """The largest and smallest distance from ``a`` to ``b`` (see the module's docstring).

    ``samples``: parameters of ``a`` to start from (default :data:`A_SAMPLES` a span of ``a``, at least 257),
    ``a``'s corners added.
    ``ValueError`` for a ``samples`` below 2.
    """
    a, b = check_curve(a), check_curve(b)
    if samples is None:
        t_a = parameter_grid(a, A_SAMPLES)
        if len(t_a) < 257:
            t_a = np.linspace(*a.domain, 257)
    else:
        if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 2:
            raise ValueError(f"samples must be an integer >= 2, got {samples!r}")
        t_a = np.linspace(*a.domain, int(samples))
    t_a = np.union1d(t_a, _corners(a))
    samples = Samples(b, SEARCH_SAMPLES)
    u, dist = _nearest(samples, _points(a, t_a))

    # the largest and smallest few local extremes, refined all at once by a shrinking grid search
    interior = np.arange(len(dist))
    peaks = interior[(dist >= np.roll(dist, 1)) & (dist >= np.roll(dist, -1))]
    dips = interior[(dist <= np.roll(dist, 1)) & (dist <= np.roll(dist, -1))]
    peaks = peaks[np.argsort(-dist[peaks])[:EXTREMES]] if len(peaks) else np.array([int(np.argmax(dist))])
    dips = dips[np.argsort(dist[dips])[:EXTREMES]] if len(dips) else np.array([int(np.argmin(dist))])
    index = np.concatenate([peaks, dips])
    sign = np.concatenate([np.ones(len(peaks)), -np.ones(len(dips))])
    lo = t_a[np.maximum(index - 1, 0)]
    hi = t_a[np.minimum(index + 1, len(t_a) - 1)]
    best_t, best_d, best_u = t_a[index], dist[index], u[index]
    steps = np.linspace(0.0, 1.0, REFINE_SAMPLES)
    speed = _speed_bound(a)
    live = np.arange(len(index))  # the brackets that may still hold the largest or the smallest
    for _ in range(REFINE_ROUNDS):  # sample each bracket, keep the best, shrink the bracket round it
        t = lo[live, None] + (hi[live] - lo[live])[:, None] * steps
        uu, dd = _nearest(samples, _points(a, t.ravel()).reshape(*t.shape, 2))
        dd, uu = dd.reshape(t.shape), uu.reshape(t.shape)
        s = sign[live]
        pick = np.argmax(s[:, None] * dd, axis=1)
        rows = np.arange(len(live))
        better = s * dd[rows, pick] > s * best_d[live]
        best_t[live] = np.where(better, t[rows, pick], best_t[live])
        best_d[live] = np.where(better, dd[rows, pick], best_d[live])
        best_u[live] = np.where(better, uu[rows, pick], best_u[live])
        width = (hi[live] - lo[live]) / (REFINE_SAMPLES - 1)
        lo[live] = np.maximum(best_t[live] - width, a.domain[0])
        hi[live] = np.minimum(best_t[live] + width, a.domain[1])
        # every later point of a bracket is within 8/7 of a step of one of its samples (the brackets
        # shrink 8 times a round), so its distance within speed * 8/7 * step of that sample's: a
        # bracket that cannot reach the best found so far is done
        reach = speed * width * (8 / 7) if np.isfinite(speed) else np.full(len(live), np.inf)
        top, bottom = best_d[sign > 0].max(initial=-np.inf), best_d[sign < 0].min(initial=np.inf)
        live = live[np.where(s > 0, dd.max(axis=1) + reach >= top, dd.min(axis=1) - reach <= bottom)]
    top = int(np.argmax(np.where(sign > 0, best_d, -np.inf)))
    bottom = int(np.argmin(np.where(sign < 0, best_d, np.inf)))
    largest = (float(best_d[top]), float(best_t[top]), float(best_u[top]))
    smallest = (float(best_d[bottom]), float(best_t[bottom]), float(best_u[bottom]))
    return Deviation(largest[0], smallest[0], (largest[1], largest[2]), (smallest[1], smallest[2]))
