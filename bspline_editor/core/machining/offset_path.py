"""The exact offset of a curve as a fine polyline, round joins at its corners and cusps.

:func:`raw_path` samples ``O(t) = C(t) + d N(t)`` (``N`` the unit tangent turned by +90°) on
every Bézier piece, halving each parameter interval whose chord is farther than ``sag`` from
the offset at its middle or whose tangent turns by more than :data:`MAX_TURN` (adaptive
subdivision, all intervals at once). Where the curve has a corner (a knot of multiplicity
``>= d`` with two tangents) the path goes round the corner point on a circular arc of radius
``|d|`` from one normal to the other: on the convex side that is the round join a beam traces,
on the concave side a loop the trimming removes; the same round a cusp, where the curve stops
and turns back inside a span. The ends of each such arc are *joints* of the path (a result's
piece ends there, a knot of multiplicity ``d`` in the fit), and so are the knots where the
curvature jumps. No chord is longer than :data:`LONGEST` of the curve's size, so the fit's
data (and with them its knots) do not thin out where the offset is straight.

Trimming the path into the outline a beam traces is :mod:`.offset_trim`. Pure numpy.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..construction.bezier import bezier_pieces
from ..curve import Curve
from ..curve.segments import segment_distance
from .lines_and_arcs import _end_tangents, _tangent

__all__ = ["Path", "corner_arc", "raw_path"]

#: Parameter intervals per Bézier piece to start from.
START = 16
#: An interval whose tangent turns by more than this (radians) is halved whatever its chord.
MAX_TURN = 0.25
#: No chord is longer than this share of the curve's size (the fit's knots follow its data).
LONGEST = 1.0 / 64.0
#: No path has more vertices than this.
MAX_VERTICES = 2_000_000
_CORNER = 1e-7  # radians: tangents that differ by more make a corner


class Path(NamedTuple):
    """The sampled offset: ``points`` ``(V, 2)`` in order, ``base`` the curve's points they stand on
    (the corner point for an arc), ``joints`` the vertex indices where a piece must end,
    ``closed`` whether the last vertex joins the first."""

    points: np.ndarray
    base: np.ndarray
    joints: np.ndarray
    closed: bool


def _rot(v: np.ndarray) -> np.ndarray:
    return np.column_stack([-v[:, 1], v[:, 0]])


def _offset(curve: Curve, bp, g0, g1, piece, s, d: float):
    t = np.where(s >= 1.0, bp.right[piece], bp.left[piece] + s * (bp.right[piece] - bp.left[piece]))
    c = curve.evaluate(t)
    g = _tangent(curve, t)
    g[s <= 0.0], g[s >= 1.0] = g0[piece[s <= 0.0]], g1[piece[s >= 1.0]]
    return c + d * _rot(g), c, g


def _sampled_pieces(curve: Curve, bp, g0, g1, d: float, sag: float):
    """The parameters ``(piece, s)`` of the vertices, sorted, each piece from ``s = 0`` to ``s = 1``, and
    ``kink``: the offset jumps between this vertex and the next (a cusp of the curve, where it turns)."""
    count = len(bp.left)
    longest = LONGEST * float(np.hypot(*np.ptp(curve.points, axis=0)))  # chords no longer: data for the fit's knots
    edges = np.linspace(0.0, 1.0, START + 1)
    piece = np.repeat(np.arange(count), START)
    s0, s1 = np.tile(edges[:-1], count), np.tile(edges[1:], count)
    done_p, done_s, kinks = [np.arange(count)], [np.ones(count)], [np.zeros(count, dtype=bool)]
    total = len(piece)
    while piece.size:
        ends = np.concatenate([s0, s1, 0.5 * (s0 + s1)])
        o, _, g = _offset(curve, bp, g0, g1, np.tile(piece, 3), ends, d)
        k = len(piece)
        a, b, m = o[:k], o[k : 2 * k], o[2 * k :]
        turn = np.abs(np.arctan2(g[:k, 0] * g[k : 2 * k, 1] - g[:k, 1] * g[k : 2 * k, 0], np.sum(g[:k] * g[k : 2 * k], 1)))
        bad = (segment_distance(m, a, b) > sag) | (turn > MAX_TURN) | (np.hypot(*(b - a).T) > longest)
        kink = bad & ((s1 - s0) <= 2.0**-30)  # the offset jumps inside the piece (the curve stops and turns)
        bad &= ~kink
        done_p.append(piece[~bad])
        done_s.append(s0[~bad])
        kinks.append(kink[~bad])
        piece, s0, s1 = piece[bad], s0[bad], s1[bad]
        total += piece.size
        if total > MAX_VERTICES:
            raise ValueError(f"the offset within {sag:.3g} would need more than {MAX_VERTICES} points; choose a larger tolerance")
        mid = 0.5 * (s0 + s1)
        piece, s0, s1 = np.concatenate([piece, piece]), np.concatenate([s0, mid]), np.concatenate([mid, s1])
    p, s, kink = np.concatenate(done_p), np.concatenate(done_s), np.concatenate(kinks)
    order = np.lexsort((s, p))
    return p[order], s[order], kink[order]


def raw_path(curve: Curve, d: float, sag: float) -> Path:
    """The offset at distance ``d`` sampled so that its chords stay within ``sag`` of it (see the module)."""
    bp = bezier_pieces(curve)
    live = np.ptp(bp.points, axis=1).max(axis=1) > 0  # a piece that stays at one point has no normal
    bp = bp._replace(spans=bp.spans[live], left=bp.left[live], right=bp.right[live], points=bp.points[live],
                     weights=bp.weights[live])  # fmt: skip
    ends, starts = bp.points[:, -1], np.roll(bp.points[:, 0], -1, axis=0)
    gap = np.hypot(*(ends - starts).T)[: None if curve.closed else -1]
    size = float(np.hypot(*np.ptp(curve.points, axis=0)))
    if np.any(gap > 1e-12 * size):  # a knot of multiplicity d + 1 inside: the curve jumps there
        t = bp.right[int(np.argmax(gap))]
        raise ValueError(f"the curve is broken at t = {t:g} (it jumps there): split it there and offset each part")
    g0, g1 = _end_tangents(bp.points)
    piece, s, kink = _sampled_pieces(curve, bp, g0, g1, d, sag)
    o, c, tangent = _offset(curve, bp, g0, g1, piece, s, d)
    starts = np.flatnonzero(np.diff(piece, prepend=-1))  # first vertex of each piece
    count = len(bp.left)
    kinked = _curvature_jumps(curve, bp)
    chunks_o, chunks_c, joints, size = [], [], [], 0
    for k in range(count):
        lo, hi = starts[k], starts[k + 1] if k + 1 < count else len(piece)
        po, pc, inner = _round_kinks(o[lo:hi], c[lo:hi], tangent[lo:hi], kink[lo:hi], d, sag)
        shift = 0  # where the piece's vertex j lands: size + j + shift
        if k > 0 or curve.closed:
            e, g = g1[k - 1], g0[k]  # the tangents before and after the joint (k - 1 wraps on a closed curve)
            turn = math.atan2(e[0] * g[1] - e[1] * g[0], float(e @ g))
            if abs(turn) > _CORNER:
                arc = corner_arc(pc[0], e, turn, d, sag)
                first = size - 1 if k > 0 else 0  # the arc's first point: the last piece's end (k > 0)
                joints += [first, first + len(arc) - 1]
                arc = arc[1:] if k > 0 else arc
                po, pc = np.concatenate([arc, po[1:]]), np.concatenate([np.repeat(pc[:1], len(arc), 0), pc[1:]])
                shift = len(arc) - 1
            else:
                if kinked[k]:  # the curvature jumps: a piece ends here (a cubic fit across it needs many knots)
                    joints.append(size - 1 if k > 0 else 0)
                if k > 0:
                    po, pc = po[1:], pc[1:]  # the same point as the last piece's end
                    shift = -1
        joints += [size + j + shift for j in inner]
        chunks_o.append(po)
        chunks_c.append(pc)
        size += len(po)
    points, base = np.concatenate(chunks_o), np.concatenate(chunks_c)
    if curve.closed:  # the last vertex is the seam again
        points, base = points[:-1], base[:-1]
        joints = [j % len(points) for j in joints]
    return Path(points, base, np.unique(np.asarray(joints, dtype=int)), curve.closed)


def _round_kinks(po, pc, g, kink, d: float, sag: float):
    """A piece's vertices with an arc round each point where the curve stops and turns inside the piece
    (a cusp: the tangent turns by up to 180°; the arc goes round the tip, the outline a beam traces),
    and the indices of the arcs' ends (joints)."""
    if not np.any(kink[:-1]):
        return po, pc, []
    parts_o, parts_c, joints, prev, size = [], [], [], 0, 0
    for i in np.flatnonzero(kink[:-1]).tolist():
        parts_o.append(po[prev : i + 1])
        parts_c.append(pc[prev : i + 1])
        size += i + 1 - prev
        e, f = g[i], g[i + 1]
        turn = math.atan2(e[0] * f[1] - e[1] * f[0], float(e @ f))
        if abs(turn) > math.pi - 1e-3:  # a cusp: round its tip, forward of the tangent
            turn = -math.copysign(abs(turn), d)
        arc = corner_arc(pc[i], e, turn, d, sag)[1:-1]
        joints += [size - 1, size + len(arc)]
        parts_o.append(arc)
        parts_c.append(np.repeat(pc[i : i + 1], len(arc), 0))
        size += len(arc)
        prev = i + 1
    parts_o.append(po[prev:])
    parts_c.append(pc[prev:])
    return np.concatenate(parts_o), np.concatenate(parts_c), joints


def _curvature_jumps(curve: Curve, bp) -> np.ndarray:
    """``jump[k]``: the curvature changes where piece ``k`` starts (``k = 0``: at a closed curve's seam),
    measured just before and just after the joint (``kappa = C' x C'' / |C'|^3``)."""
    width = bp.right - bp.left
    after = bp.left + 1e-9 * width
    before = np.roll(bp.right - 1e-9 * width, 1)
    t = np.concatenate([after, before])
    if not curve.closed:
        t[len(after)] = after[0]
    c1, c2 = curve.evaluate(t, 1), curve.evaluate(t, 2)
    speed = np.hypot(c1[:, 0], c1[:, 1])
    kappa = (c1[:, 0] * c2[:, 1] - c1[:, 1] * c2[:, 0]) / np.where(speed > 0, speed, 1.0) ** 3
    k_after, k_before = kappa[: len(after)], kappa[len(after) :]
    size = float(np.hypot(*np.ptp(curve.points, axis=0))) or 1.0
    return np.abs(k_after - k_before) > 1e-6 * (np.abs(k_after) + np.abs(k_before)) + 1e-9 / size


def corner_arc(corner: np.ndarray, before: np.ndarray, turn: float, d: float, sag: float) -> np.ndarray:
    """Points at ``|d|`` round ``corner`` from the normal before it, turning by ``turn`` (both ends included)."""
    r = abs(d)
    if r == 0:
        return corner[None].copy()
    step = 2.0 * math.acos(max(-1.0, 1.0 - sag / r)) if r > 0 else math.pi
    count = max(1, math.ceil(abs(turn) / max(step, 1e-6)))
    normal = math.copysign(1.0, d) * np.array([-before[1], before[0]]) if r > 0 else np.zeros(2)
    a = np.linspace(0.0, turn, count + 1)
    cos, sin = np.cos(a), np.sin(a)
    rotated = np.column_stack([cos * normal[0] - sin * normal[1], sin * normal[0] + cos * normal[1]])
    return corner + r * rotated
