"""Trimming the sampled offset (:mod:`.offset_path`) into the outline a beam at the distance traces.

:func:`trimmed_pieces` finds the path's self-intersections (segment pairs whose bounding boxes
overlap, blocks of :data:`BLOCK` segments at a time, then the exact crossing of the segments),
cuts the path at them, and keeps the pieces whose points are at least ``|d|`` from the whole curve
(less a quarter of the tolerance, the median of points inside each piece): the classic validity test of offset trimming (W. Tiller and E. G. Hanson,
"Offsets of two-dimensional profiles", *IEEE CG&A* 4(9), 1984; L. Piegl and W. Tiller,
"Computing offsets of NURBS curves and surfaces", *CAD* 31(2), 1999, §3). The loops a distance
above the radius of curvature makes are within ``|d|`` of the curve, and so are the parts of
an inner offset that a closed curve's narrow places cut off.

The offset can also enter the points within ``|d|`` of the curve without crossing itself: across
the offset on the other side (a closed curve that crosses itself, a figure eight: one lobe's
offset runs into the other lobe's reach; an open curve that winds back near itself, a hairpin or a
spiral) or round one of an open curve's ends. The boundary of those points (the boundary of the
curve's buffer of radius ``|d|``) lies on the two offsets (with their round joins) and, for an open
curve, the round caps of radius ``|d|`` about its ends (:func:`other_boundary`), so the path is cut
where it crosses them too, and each piece between two cuts is then all within ``|d|`` or all at
``|d|`` or more. Pure numpy.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..curve import Curve
from ..curve.segments import segment_distance
from .offset_path import Path, corner_arc, raw_path

__all__ = ["Piece", "other_boundary", "trimmed_pieces"]

#: Segments per block in the search for self-intersections.
BLOCK = 16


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
    """What bounds the points within ``|d|`` of the curve besides ``path`` (its offset at ``d``), as open
    polylines: the offset at ``-d`` (closed up for a closed curve) and, for an open curve, the round caps
    of radius ``|d|`` about its ends, from the one side to the other (the boundary of the curve's buffer
    lies on them and on ``path``). Nothing at ``d = 0``."""
    if not d:
        return []
    other = raw_path(curve, -d, sag).points
    if curve.closed:
        return [np.concatenate([other, other[:1]])]
    caps = []
    for k, turn in ((0, math.pi), (-1, -math.pi)):
        v = (path.points[k] - path.base[k]) / d  # the normal N = rot(g): the tangent g is rot^-1(N)
        caps.append(corner_arc(path.base[k], np.array([v[1], -v[0]]), turn * math.copysign(1.0, d), d, sag))
    return [other, *caps]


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


def _probes(points: np.ndarray, loop: bool) -> np.ndarray:
    """Points at 1/6 .. 5/6 of the length along a piece (of a loop: round it): inside it, away from the
    cuts at its ends, which lie on the boundary of the points within ``|d|`` (a short piece between two
    cuts close together can lie within ``|d|`` all along while its vertices are only its ends)."""
    if loop:
        points = np.concatenate([points, points[:1]])
    length = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    at = np.linspace(0.0, 1.0, 7)[1:-1] * length[-1]
    return np.column_stack([np.interp(at, length, points[:, 0]), np.interp(at, length, points[:, 1])])


def trimmed_pieces(path: Path, d: float, tol: float, others=()) -> list[Piece]:
    """The path cut at its self-intersections, at its crossings with the polylines ``others``
    (:func:`other_boundary`: where it enters or leaves the points within ``|d|`` of the curve
    without crossing itself) and at its joints, the pieces closer than ``|d| - tol / 4`` to the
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
        probes.append(_probes(points, loop))
        owner.append(np.full(len(probes[-1]), len(pieces) - 1))
    if not pieces:
        return []
    dist = _distance_to(np.concatenate(probes), path.base, closed)
    owner = np.concatenate(owner)
    median = np.array([np.median(dist[owner == k]) for k in range(len(pieces))])
    return [p for p, m in zip(pieces, median) if m >= abs(d) - 0.25 * tol]
