"""The exact offset of a curve as a fine polyline, and its trimming into the outline a beam traces.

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

:func:`trimmed_pieces` finds the path's self-intersections (segment pairs whose bounding boxes
overlap, blocks of :data:`BLOCK` segments at a time, then the exact crossing of the segments),
cuts the path at them, and keeps the pieces whose points are at least ``|d|`` from the curve
(less the tolerance): the classic validity test of offset trimming (W. Tiller and E. G. Hanson,
"Offsets of two-dimensional profiles", *IEEE CG&A* 4(9), 1984; L. Piegl and W. Tiller,
"Computing offsets of NURBS curves and surfaces", *CAD* 31(2), 1999, §3). The loops a distance
above the radius of curvature makes are within ``|d|`` of the curve, and so are the parts of
an inner offset that a closed curve's narrow places cut off. An open curve's offset can also enter
the points within ``|d|`` of the curve without crossing itself: across the offset on the other side
or round one of the curve's ends (an open curve that winds back near itself, a hairpin or a
spiral). The boundary of those points lies on the two offsets (with their round joins) and the
round caps of radius ``|d|`` about the ends (:func:`other_boundary`), so the path is cut where it
crosses them too, and each piece between two cuts is then all within ``|d|`` or all at ``|d|`` or
more. Pure numpy.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..construction.bezier import bezier_pieces
from ..curve import Curve
from ..curve.segments import segment_distance
from .lines_and_arcs import _end_tangents, _tangent

__all__ = ["Path", "Piece", "other_boundary", "raw_path", "trimmed_pieces"]

#: Parameter intervals per Bézier piece to start from.
START = 16
#: An interval whose tangent turns by more than this (radians) is halved whatever its chord.
MAX_TURN = 0.25
#: No chord is longer than this share of the curve's size (the fit's knots follow its data).
LONGEST = 1.0 / 64.0
#: Segments per block in the search for self-intersections.
BLOCK = 16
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


class Piece(NamedTuple):
    """A kept piece of the path: ``points`` from one cut to the next (both ends included), the ids of
    the cuts at its ``start`` and ``end`` (``-1``: an end of an open path), and the positions
    ``(a, b)`` of the ends along the path (vertex index + fraction, ``0 <= a, b < V`` on a closed path).
    ``loop``: the whole closed path, uncut."""

    points: np.ndarray
    start: int
    end: int
    a: float
    b: float
    loop: bool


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
                arc = _corner_arc(pc[0], e, turn, d, sag)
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
        arc = _corner_arc(pc[i], e, turn, d, sag)[1:-1]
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


def _corner_arc(corner: np.ndarray, before: np.ndarray, turn: float, d: float, sag: float) -> np.ndarray:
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


# -- self-intersections -------------------------------------------------------------------


def _boxes(a: np.ndarray, b: np.ndarray):
    """The bounding boxes of the segments ``a[k] b[k]`` and of blocks of :data:`BLOCK` of them."""
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    blocks = -(-len(a) // BLOCK)
    pad = blocks * BLOCK - len(a)
    lo_p = np.concatenate([lo, np.repeat(lo[-1:], pad, 0)]).reshape(blocks, BLOCK, 2).min(axis=1)
    hi_p = np.concatenate([hi, np.repeat(hi[-1:], pad, 0)]).reshape(blocks, BLOCK, 2).max(axis=1)
    return lo, hi, lo_p, hi_p


def _candidates(box_a, box_b, bi, bj, n_a: int, n_b: int):
    """The segment pairs ``(i, j)`` of the block pairs ``(bi, bj)`` whose boxes overlap."""
    lo_a, hi_a, lo_pa, hi_pa = box_a
    lo_b, hi_b, lo_pb, hi_pb = box_b
    meet = np.all((lo_pa[bi] <= hi_pb[bj]) & (lo_pb[bj] <= hi_pa[bi]), axis=1)
    bi, bj = bi[meet], bj[meet]
    r = np.arange(BLOCK)
    i = ((bi[:, None, None] * BLOCK + r[None, :, None]) + 0 * r[None, None, :]).reshape(-1)
    j = ((bj[:, None, None] * BLOCK + r[None, None, :]) + 0 * r[None, :, None]).reshape(-1)
    keep = (i < n_a) & (j < n_b)
    i, j = i[keep], j[keep]
    box = np.all((lo_a[i] <= hi_b[j]) & (lo_b[j] <= hi_a[i]), axis=1)
    return i[box], j[box]


def _hits(a, b, c, e, i, j):
    """The pairs of segments ``a[i] b[i]`` and ``c[j] e[j]`` that cross, with the fractions ``(f, g)`` along them."""
    r_ = b[i] - a[i]
    s_ = e[j] - c[j]
    q = c[j] - a[i]
    den = r_[:, 0] * s_[:, 1] - r_[:, 1] * s_[:, 0]
    ok = den != 0
    den = np.where(ok, den, 1.0)
    f = (q[:, 0] * s_[:, 1] - q[:, 1] * s_[:, 0]) / den
    g = (q[:, 0] * r_[:, 1] - q[:, 1] * r_[:, 0]) / den
    hit = ok & (f >= 0) & (f < 1) & (g >= 0) & (g < 1)
    return i[hit], j[hit], f[hit], g[hit]


def _segments(points: np.ndarray, closed: bool):
    b = np.roll(points, -1, axis=0) if closed else points[1:]
    return points[: len(b)], b


def _crossings(points: np.ndarray, closed: bool):
    """Segment pairs ``(i, j)``, ``i < j`` not neighbours, that cross, with the fractions ``(f, g)`` along them."""
    a, b = _segments(points, closed)
    n = len(a)
    if n < 3:
        return np.zeros(0, int), np.zeros(0, int), np.zeros(0), np.zeros(0)
    box = _boxes(a, b)
    bi, bj = np.triu_indices(len(box[2]))
    i, j = _candidates(box, box, bi, bj, n, n)
    keep = j > i + 1
    if closed:
        keep &= ~((i == 0) & (j == n - 1))
    return _hits(a, b, a, b, i[keep], j[keep])


def _crossings_with(points: np.ndarray, closed: bool, others) -> tuple[np.ndarray, np.ndarray]:
    """The positions along ``points`` (segment index + fraction) where it crosses the open polylines
    ``others``, and the crossing points."""
    a, b = _segments(points, closed)
    if not len(a):
        return np.zeros(0), np.zeros((0, 2))
    box = _boxes(a, b)
    pos, where = [np.zeros(0)], [np.zeros((0, 2))]
    for other in others:
        c, e = _segments(other, False)
        if not len(c):
            continue
        box_o = _boxes(c, e)
        bi, bj = (x.reshape(-1) for x in np.meshgrid(np.arange(len(box[2])), np.arange(len(box_o[2])), indexing="ij"))
        i, j = _candidates(box, box_o, bi, bj, len(a), len(c))
        i, _, f, _ = _hits(a, b, c, e, i, j)
        pos.append(i + f)
        where.append(a[i] + f[:, None] * (b[i] - a[i]))
    return np.concatenate(pos), np.concatenate(where)


def other_boundary(path: Path, curve: Curve, d: float, sag: float) -> list[np.ndarray]:
    """What bounds the points within ``|d|`` of an open curve besides ``path`` (its offset at ``d``): the
    offset at ``-d`` and the round caps of radius ``|d|`` about the curve's ends, from the one side
    to the other (the boundary of the curve's buffer lies on them and on ``path``)."""
    caps = []
    for k, turn in ((0, math.pi), (-1, -math.pi)):
        v = (path.points[k] - path.base[k]) / d  # the normal N = rot(g): the tangent g is rot^-1(N)
        caps.append(_corner_arc(path.base[k], np.array([v[1], -v[0]]), turn * math.copysign(1.0, d), d, sag))
    return [raw_path(curve, -d, sag).points, *caps]


def _distance_to(points: np.ndarray, polyline: np.ndarray, closed: bool) -> np.ndarray:
    """Each point's distance to the polyline (all segments; the points are few)."""
    a = polyline
    b = np.roll(polyline, -1, axis=0) if closed else polyline[1:]
    a = a[: len(b)]
    if not len(b):
        return np.hypot(*(points - polyline[0]).T)
    out = np.empty(len(points))
    step = max(1, 2_000_000 // len(a))
    for lo in range(0, len(points), step):
        p = points[lo : lo + step, None]
        out[lo : lo + step] = segment_distance(p, a[None], b[None]).min(axis=1)
    return out


def trimmed_pieces(path: Path, d: float, tol: float, others=()) -> list[Piece]:
    """The path cut at its self-intersections, at its crossings with the polylines ``others``
    (:func:`other_boundary`: where it enters or leaves the points within ``|d|`` of an open curve
    without crossing itself) and at its joints, the pieces closer than ``|d| - tol / 2`` to the
    curve left out (see the module)."""
    pts, V, closed = path.points, len(path.points), path.closed
    i, j, f, g = _crossings(pts, closed)
    nxt = np.roll(pts, -1, axis=0)
    cross = pts[i] + f[:, None] * (nxt[i] - pts[i])
    at, through = _crossings_with(pts, closed, others)
    # cut positions: (position, cut id, the point); an intersection gives two positions, a joint and a
    # crossing with another polyline one
    pos = np.concatenate([i + f, j + g, path.joints.astype(float), at])
    ids = np.concatenate([np.arange(len(i)), np.arange(len(i)), len(i) + np.arange(len(path.joints) + len(at))])
    where = np.concatenate([cross, cross, pts[path.joints], through])
    if not closed:
        inner = (pos > 0) & (pos < V - 1)
        pos, ids, where = pos[inner], ids[inner], where[inner]
    order = np.argsort(pos, kind="stable")
    pos, ids, where = pos[order], ids[order], where[order]
    bounds = []
    if closed and not len(pos):
        bounds.append((0.0, float(V), -1, -1, pts[0], pts[0], True, 0.0))
    elif closed:
        for k in range(len(pos)):
            k1 = (k + 1) % len(pos)
            b = pos[k1] if k1 > k else pos[k1] + V
            bounds.append((pos[k], b, ids[k], ids[k1], where[k], where[k1], False, pos[k1]))
    else:
        edges = np.concatenate([[0.0], pos, [V - 1.0]])
        cid = np.concatenate([[-1], ids, [-1]])
        ends = np.concatenate([pts[:1], where, pts[-1:]])
        for k in range(len(edges) - 1):
            bounds.append((edges[k], edges[k + 1], cid[k], cid[k + 1], ends[k], ends[k + 1], False, edges[k + 1]))
    pieces, probes, owner = [], [], []
    for a, b, s, e, pa, pb, loop, b_at in bounds:
        inside = np.arange(math.floor(a) + 1, math.ceil(b))
        if loop:
            inside = np.arange(V)
        body = pts[inside % V]
        points = body if loop else np.concatenate([pa[None], body, pb[None]])
        if not loop and len(points) > 2:
            points = points[np.concatenate([[True], np.any(np.diff(points, axis=0) != 0, axis=1)])]
        if np.all(np.ptp(points, axis=0) <= 0.25 * tol) and not loop:
            continue  # a sliver between two cuts: its ends are one point to the tolerance
        pieces.append(Piece(points, int(s), int(e), float(a), float(b_at), loop))
        k = np.unique(np.linspace(0, len(points) - 1, 7).round().astype(int)[1:-1]) if len(points) > 2 else np.array([0])
        probes.append(points[k] if len(points) > 2 else 0.5 * (points[:1] + points[-1:]))
        owner.append(np.full(len(probes[-1]), len(pieces) - 1))
    if not pieces:
        return []
    dist = _distance_to(np.concatenate(probes), path.base, closed)
    owner = np.concatenate(owner)
    median = np.array([np.median(dist[owner == k]) for k in range(len(pieces))])
    return [p for p, m in zip(pieces, median) if m >= abs(d) - 0.5 * tol]
