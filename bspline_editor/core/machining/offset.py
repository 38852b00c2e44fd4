"""Offsets of a curve: non-rational cubic B-splines within a tolerance of ``C(t) + d N(t)``, trimmed.

``N`` is the unit tangent turned by +90°, so a positive distance lies to the left of the direction
of travel. The construction is the sample-trim-fit one of Tiller & Hanson ("Offsets of
two-dimensional profiles", *IEEE CG&A* 4(9), 1984) and Piegl & Tiller ("Computing offsets of
NURBS curves and surfaces", *CAD* 31(2), 1999): the exact offset is sampled as a fine polyline,
its self-intersections cut it and the pieces closer to the curve than ``|d|`` are dropped
(:mod:`.offset_path`, :mod:`.offset_trim`), and each piece that is left is fitted by least squares to the tolerance
(:func:`~bspline_editor.core.fitting.approximate`, Piegl & Tiller, *The NURBS Book*, §9.4.1).
The pieces of one outline are joined end to end with knots of multiplicity 3 where the
trimming left a corner (:func:`~bspline_editor.core.joins.merge`).

Measured, not assumed: each fitted piece is sampled between its data points and compared with
the fine polyline of the exact offset both ways (each fitted sample's distance to the offset,
each offset sample's distance to the fitted curve, over the neighbouring intervals); the
polyline is within :data:`SAG` of the tolerance of the offset, and that margin is kept. Where
the distance is above the tolerance the intervals around it get all the offset's samples as
data (so more knots there: the fit's knots follow the data) and a tighter fit, until it holds.
Pure numpy.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from ..curve import Curve
from ..curve.periodic import period_knots
from ..curve.segments import segment_distance
from ..fitting.approximation import _check_tolerance
from ..fitting.fitting import approximate
from .length import check_curve
from .offset_path import raw_path
from .offset_trim import Piece, other_boundary, trimmed_pieces

__all__ = ["SAG", "offset"]

#: The fine polyline of the exact offset stays within this share of the tolerance of it.
SAG = 1.0 / 32.0
#: Fitted samples per data interval in the check.
CHECK = 6
#: Rounds of refinement before giving up.
ROUNDS = 8
DEGREE = 3


def _check_distance(distance) -> float:
    if isinstance(distance, (bool, np.bool_)) or not isinstance(distance, numbers.Real):
        raise ValueError(f"distance must be a number, got {distance!r}")
    d = float(distance)
    if not math.isfinite(d):
        raise ValueError(f"distance must be a finite number, got {d}")
    return d


def _window(points, lo, hi, path, closed):
    """Distance of each point to the segments ``lo .. hi - 1`` of ``path`` (indices modulo its length when closed)."""
    V = len(path)
    width = int(max(1, (hi - lo).max()))
    k = lo[:, None] + np.arange(width)[None, :]
    k = np.minimum(k, hi[:, None] - 1)
    if closed:
        a, b = path[k % V], path[(k + 1) % V]
    else:
        k = np.clip(k, 0, V - 2)
        a, b = path[k], path[k + 1]
    return segment_distance(points[:, None], a, b).min(axis=1)


def _measure(fit, data_index, path, closed):
    """The two-way distances of a fit to the fine ``path``: per data interval (the fitted samples) and
    per path vertex (to the fitted polyline)."""
    u = fit.parameters
    m = len(u)
    lo_u, hi_u = fit.curve.domain
    u_next = np.append(u[1:], hi_u) if closed else u[1:]
    intervals = len(u_next)
    s = np.linspace(0.0, 1.0, CHECK + 2)[:-1]
    t = (u[:intervals, None] + s[None, :] * (u_next - u[:intervals])[:, None]).reshape(-1)
    if not closed:
        t = np.append(t, u[-1])
    f = fit.curve.evaluate(np.clip(t, lo_u, hi_u))
    step = CHECK + 1
    V = len(path)
    idx = data_index
    k = np.repeat(np.arange(intervals), step)
    if not closed:
        k = np.append(k, intervals - 1)
    if closed:
        lo = idx[(k - 1) % m]
        span = (idx[(k + 2) % m] - lo) % V
        hi = lo + np.where(span > 0, span, V)
    else:
        lo, hi = idx[np.maximum(k - 1, 0)], idx[np.minimum(k + 2, m - 1)]
    forward = _window(f, lo, np.maximum(hi, lo + 1), path, closed)
    per_interval = np.zeros(intervals)
    np.maximum.at(per_interval, k, forward)
    # from the path's vertices to the fitted polyline
    vertex = np.arange(V)
    kv = np.clip(np.searchsorted(idx, vertex, "right") - 1, 0, intervals - 1)
    F = len(f)
    lo_f = (kv - 1) * step
    hi_f = (kv + 2) * step
    if closed:
        backward = _window(path, lo_f % F, lo_f % F + (hi_f - lo_f), f, True)
    else:
        backward = _window(path, np.clip(lo_f, 0, F - 2), np.clip(hi_f, 1, F - 1), f, False)
    np.maximum.at(per_interval, kv, backward)
    return per_interval


def _fit_piece(points: np.ndarray, closed: bool, tol: float):
    """A cubic fit of the fine polyline ``points`` within ``tol`` of it both ways (see the module)."""
    V = len(points)
    if not closed and V < 2 * DEGREE + 2:  # few points: the chords' points are as good (within the margin)
        s = np.linspace(0.0, 1.0, 2 * DEGREE + 3)
        lengths = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
        x = s * lengths[-1]
        points = np.column_stack([np.interp(x, lengths, points[:, 0]), np.interp(x, lengths, points[:, 1])])
        V = len(points)
    use = np.zeros(V, dtype=bool)
    use[::2] = True
    use[-1] = True
    budget = tol * (1.0 - SAG)
    fit_tol = 0.5 * budget
    for _ in range(ROUNDS):
        idx = np.flatnonzero(use)
        fit = approximate(points[idx], degree=DEGREE, parametrization="chordal", closed=closed, tolerance=fit_tol)
        err = _measure(fit, idx, points, closed)
        bad = np.flatnonzero(err > budget)
        if not bad.size:
            return fit.curve, float(err.max())
        m = len(idx)
        for k in bad:  # every sample of the intervals round the error becomes a data point
            a, b = idx[(k - 1) % m if closed else max(k - 1, 0)], idx[(k + 2) % m if closed else min(k + 2, m - 1)]
            if b > a:
                use[a : b + 1] = True
            else:
                use[a:], use[: b + 1] = True, True
        fit_tol *= 0.6
    raise ValueError(f"cannot fit the offset within the tolerance {tol:.3g}: the error stays at {err.max():.3g}")


def _joined(curves: list[Curve]) -> Curve:
    """Clamped curves of one degree, each starting where the last ends, as one curve: the knots of each
    shifted to follow the last, the join a knot of multiplicity ``d`` (the shared end point is the
    control point there, so the curve is exactly the pieces)."""
    if len(curves) == 1:
        return curves[0]
    d = curves[0].degree
    points, knots, shift = [curves[0].points], [curves[0].knots[:-1]], curves[0].knots[-1]
    for c in curves[1:]:
        k = c.knots - c.knots[0] + shift
        points.append(c.points[1:])
        knots.append(k[d + 1 : -1] if c is not curves[-1] else k[d + 1 :])
        shift = k[-1]
    return Curve(np.concatenate(points), d, np.concatenate(knots))


def _closed_from_open(curve: Curve) -> Curve:
    """The clamped curve whose ends meet as a closed curve, ``C^0`` at the seam (the same points). A
    single Bézier piece gets a knot in its middle first (Boehm's insertion: the same curve), as a closed
    curve of degree ``d`` needs ``d + 1`` points besides the seam's copy."""
    if curve.n < curve.degree + 2:
        curve = curve.insert_knot(0.5 * (curve.knots[0] + curve.knots[-1]))
    d, k = curve.degree, curve.knots
    one_period = np.concatenate([[k[0]] * d, k[d + 1 : -d - 1], [k[-1]]])  # t_d .. t_{n+d}: the seam d-fold
    points = np.roll(curve.points[:-1], d - 1, axis=0)
    return Curve(points, d, period_knots(one_period, d), closed=True)


def _chains(pieces: list[Piece]):
    """The kept pieces in the order a beam follows them: lists of piece indices and whether each closes."""
    starts: dict[tuple[int, float], int] = {(p.start, p.a): k for k, p in enumerate(pieces)}
    by_id: dict[int, list[int]] = {}
    for k, p in enumerate(pieces):
        by_id.setdefault(p.start, []).append(k)
    following = {}
    for k, p in enumerate(pieces):
        if p.loop or p.end < 0:
            continue
        here = by_id.get(p.end, [])  # (the piece itself when it goes round from a cut back to it)
        # at a crossing: over to the other branch when it is kept, else straight on
        other = [q for q in here if pieces[q].a != p.b]
        straight = starts.get((p.end, p.b))
        nxt = other[0] if other else straight
        if nxt is not None:
            following[k] = nxt
    has_before = set(following.values())
    chains, seen = [], set()
    for k in list(range(len(pieces))):
        if k in has_before or k in seen:
            continue
        chain = [k]
        seen.add(k)
        while chain[-1] in following and following[chain[-1]] not in seen:
            chain.append(following[chain[-1]])
            seen.add(chain[-1])
        chains.append((chain, pieces[k].loop))
    for k in range(len(pieces)):  # what is left goes round: closed outlines
        if k in seen:
            continue
        chain = [k]
        seen.add(k)
        while following.get(chain[-1]) is not None and following[chain[-1]] not in seen:
            chain.append(following[chain[-1]])
            seen.add(chain[-1])
        chains.append((chain, following.get(chain[-1]) == k))
    return chains


def offset(curve: Curve, distance, tolerance) -> list[Curve]:
    """The offset of ``curve`` at ``distance`` (to the left of travel when positive) as non-rational cubic
    B-splines within ``tolerance`` of the exact offset both ways, loops trimmed (see the module).

    What is kept is every part of the offset at ``|d|`` or more from the whole curve. An open curve gives
    its outline at that distance (usually one curve; more where the curve's other parts cut it), a
    closed curve closed outlines (possibly several); a closed curve that crosses itself can give open
    pieces too (a figure eight: one lobe's outside, from notch to notch at the crossing, where the
    outline goes on along the offset to the other side). A rational curve works too.
    ``ValueError`` for a non-curve, a tolerance that is not a positive finite number (or is below
    ``1e-12`` of the curve's size), a distance that is not a finite number, a curve that is a point,
    or an offset that leaves nothing (a distance beyond a closed curve's inner radius on its inside).
    """
    curve = check_curve(curve)
    d = _check_distance(distance)
    tol = _check_tolerance(curve, tolerance)
    if np.all(curve.points == curve.points[0]):
        raise ValueError("the curve is a single point (all its control points coincide): it has no offset")
    path = raw_path(curve, d, SAG * tol)
    others = other_boundary(path, curve, d, SAG * tol)
    pieces = trimmed_pieces(path, d, tol, others)
    pieces = [p for p in pieces if p.loop or float(np.hypot(*np.ptp(p.points, axis=0))) > tol]
    if not pieces:
        side = "left" if d > 0 else "right"
        why = "the distance is beyond the curve's inner radius on that side" if curve.closed else (
            f"every point of it is nearer than {abs(d):g} to another part of the curve"
        )
        raise ValueError(f"an offset of {d:g} to the {side} leaves nothing: {why}")
    out = []
    for chain, closes in _chains(pieces):
        if len(chain) == 1 and pieces[chain[0]].loop:
            out.append(_fit_piece(pieces[chain[0]].points, True, tol)[0])
            continue
        joined = _joined([_fit_piece(pieces[k].points, False, tol)[0] for k in chain])
        if closes and np.hypot(*(joined.points[0] - joined.points[-1])) <= 1e-9 * tol:  # one cut: to rounding
            joined = _closed_from_open(joined)
        out.append(joined)
    return out
