"""The nearest of many samples of a curve to each of many points, exactly (the dense search of
:func:`~.deviation.deviation`), without comparing every point with every sample.

The samples are sorted into the cells of uniform grids (cells of side ``h``: a point whose nearest
sample is within ``h`` has it in its own cell or the eight around it), grids of cells growing four times
a level, each built once for all the searches on one curve. :func:`nearest_samples` tries each point on
the levels in turn until it is found; :func:`nearest_in_groups` serves points that come in small groups
close together (the brackets a refinement samples): one search for a centre of each group bounds the
distance of all its points, and they are compared with the samples within that bound of the centre only.
"""

from __future__ import annotations

import numpy as np

from ..curve.curve import Curve

__all__ = ["Samples", "nearest_in_groups", "nearest_samples", "parameter_grid"]

#: Pairs of points compared at once (memory: 16 bytes a pair).
CHUNK = 2_000_000
#: Up to this many pairs every point is compared with every sample (no grid).
BRUTE = 50_000
#: Grids of cells up to ``4**MAX_LEVEL`` times the first (beyond, the plain search).
MAX_LEVEL = 40


def parameter_grid(curve: Curve, per_span: int) -> np.ndarray:
    """``per_span`` equally spaced parameters in each knot span of the domain, and its end."""
    knots = np.unique(curve.knot_values_in_domain())
    u = np.linspace(0.0, 1.0, per_span, endpoint=False)
    t = (knots[:-1, None] + np.diff(knots)[:, None] * u).ravel()
    return np.append(t, knots[-1])


def _brute(points: np.ndarray, values: np.ndarray) -> np.ndarray:
    """The index of the nearest of ``values`` to each point (the first of equals), in chunks."""
    m = len(points)
    best = np.empty(m, dtype=int)
    step = max(1, CHUNK // max(1, len(values)))
    vx, vy = values[:, 0], values[:, 1]
    for lo in range(0, m, step):
        dx = points[lo : lo + step, 0, None] - vx
        dy = points[lo : lo + step, 1, None] - vy
        dx *= dx
        dy *= dy
        dx += dy
        best[lo : lo + step] = dx.argmin(axis=1)
    return best


def _first_least(owner: np.ndarray, d2: np.ndarray, count: int) -> tuple[np.ndarray, np.ndarray]:
    """For pairs sorted by ``owner`` (in ``0 .. count - 1``), the position of each owner's first least
    ``d2`` and which owners have any pair: one ``minimum.reduceat`` and one comparison."""
    per = np.bincount(owner, minlength=count)
    has = per > 0
    low = np.minimum.reduceat(d2, (np.cumsum(per) - per)[has])
    hit = np.flatnonzero(d2 == np.repeat(low, per[has]))
    return hit[np.r_[True, owner[hit][1:] != owner[hit][:-1]]], has


class _Cells:
    """``values`` sorted by the cell of a uniform grid of side ``h`` they fall in (row-major keys, a cell's
    samples in their own order), with their coordinates in that order."""

    def __init__(self, values: np.ndarray, h: float):
        self.h = h
        self.origin = values.min(axis=0) - 2 * h
        cell = np.floor((values - self.origin) / h).astype(np.int64)
        self.width = int(cell[:, 1].max()) + 4
        keys = cell[:, 0] * self.width + cell[:, 1]
        self.order = np.argsort(keys, kind="stable")
        self.keys = keys[self.order]
        self.x, self.y = values[self.order, 0], values[self.order, 1]

    def pairs(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """Each point with each sample in its cell and the eight around it: the point's index (ascending),
        the sample's place in the sorted samples and their squared distance; ``None`` past ``20 * CHUNK``
        pairs. The three cells of a row round the point's have consecutive keys: one range a row."""
        width = self.width
        q = np.floor((points - self.origin) / self.h).astype(np.int64)
        q[:, 1] = np.clip(q[:, 1], -1, width - 2)  # a row outside the grid: its neighbours hold no samples anyway
        row_keys = ((q[:, 0, None] + np.arange(-1, 2)) * width + q[:, 1, None]).ravel()
        starts = np.searchsorted(self.keys, row_keys - 1, side="left")
        counts = np.searchsorted(self.keys, row_keys + 1, side="right") - starts
        total = int(counts.sum())
        if total > 20 * CHUNK:
            return None
        query = np.repeat(np.arange(len(points)), counts.reshape(-1, 3).sum(axis=1))
        at = np.arange(total) - np.repeat(np.cumsum(counts) - counts - starts, counts)
        dx, dy = points[:, 0][query] - self.x[at], points[:, 1][query] - self.y[at]
        return query, at, dx * dx + dy * dy

    def nearest(self, points: np.ndarray) -> np.ndarray | None:
        """The index of the nearest sample to each point where the grid finds it for sure (within ``h``),
        else -1; the first of equals in the cells' order. ``None`` for too many pairs."""
        best = np.full(len(points), -1, dtype=int)
        found = self.pairs(points)
        if found is None:
            return None
        if not len(found[0]):
            return best
        query, at, d2 = found
        hit, _ = _first_least(query, d2, len(points))
        inside = d2[hit] <= self.h * self.h
        best[query[hit][inside]] = self.order[at[hit][inside]]
        return best


class Samples:
    """Samples of ``b`` at the parameters ``grid`` (``per_span`` a knot span), their points ``values`` and
    their grids, each grid built when first needed and kept."""

    def __init__(self, b: Curve, per_span: int):
        self.b = b
        self.grid = parameter_grid(b, per_span)
        self.values = b.evaluate(self.grid)
        self.span = float(np.diff(self.grid).max()) if len(self.grid) > 1 else 0.0
        values = self.values
        spacing = float(np.median(np.hypot(*np.diff(values, axis=0).T))) if len(values) > 1 else 0.0
        self.extent = float(np.hypot(*np.ptp(values, axis=0)))
        self.h0 = max(2.0 * spacing, 1e-12 * self.extent, 1e-300)
        self._cells: dict[int, _Cells] = {}

    def cells(self, level: int) -> _Cells:
        """The grid of cells of side ``h0 * 4**level``."""
        if level not in self._cells:
            self._cells[level] = _Cells(self.values, self.h0 * 4.0**level)
        return self._cells[level]


def nearest_samples(points: np.ndarray, samples: Samples) -> np.ndarray:
    """The index of the nearest of the samples to each point: grid passes with cells growing four times a
    pass, from twice the samples' spacing, each for the points not found yet; the last few (or those whose
    cells would hold too many samples) by brute force."""
    values = samples.values
    m = len(points)
    if m * len(values) <= BRUTE:
        return _brute(points, values)
    extent = float(np.hypot(*np.ptp(np.concatenate([points, values]), axis=0)))
    best = np.full(m, -1, dtype=int)
    rest = np.arange(m)
    level = 0
    while len(rest) and len(rest) * len(values) > BRUTE and samples.h0 * 4.0**level < 2 * extent:
        found = samples.cells(level).nearest(points[rest])
        if found is None:
            break
        best[rest] = found
        rest = rest[found < 0]
        level += 1
    if len(rest):
        best[rest] = _brute(points[rest], values)
    return best


def nearest_in_groups(points: np.ndarray, samples: Samples) -> np.ndarray:
    """:func:`nearest_samples` of ``points`` of shape ``(groups, k, 2)``, flattened: for each group the
    nearest sample to its middle point ``c`` at distance ``r`` and the group's radius ``δ`` about ``c``
    bound every point's nearest sample within ``r + δ`` of it, so within ``R = r + 2δ`` of ``c``; the
    points are compared with those samples only (found on the grid whose cells are at least ``R``)."""
    groups, k = points.shape[:2]
    values = samples.values
    flat = points.reshape(-1, 2)
    if groups * k * len(values) <= BRUTE:
        return _brute(flat, values)
    centre = points[:, k // 2]
    gap = values[nearest_samples(centre, samples)] - centre
    spread = np.hypot(*(points - centre[:, None]).transpose(2, 0, 1)).max(axis=1)
    reach = (np.hypot(gap[:, 0], gap[:, 1]) + 2 * spread) * (1 + 1e-12) + 1e-300  # rounding: never too small
    octaves = (np.log(np.maximum(reach, samples.h0)) - np.log(samples.h0)) / np.log(4.0)  # (no overflow)
    level = np.minimum(np.ceil(octaves), MAX_LEVEL + 1).astype(int)
    best = np.full(groups * k, -1, dtype=int)
    for lev in np.unique(level):
        own = np.flatnonzero(level == lev)
        rows = (own[:, None] * k + np.arange(k)).ravel()
        found = samples.cells(int(lev)).pairs(centre[own]) if lev <= MAX_LEVEL else None
        if found is None:
            continue  # left to the plain search below
        query, at, d2 = found
        keep = d2 <= reach[own][query] ** 2
        query, sample = query[keep], samples.cells(int(lev)).order[at[keep]]
        order = np.lexsort((sample, query))  # a group's samples in their own order: the first of equals
        query, sample = query[order], sample[order]
        point = (query[:, None] * k + np.arange(k)).ravel()  # each point of a group with each of its samples
        cand = np.repeat(sample, k)
        order = np.argsort(point, kind="stable")
        point, cand = point[order], cand[order]
        local = flat[rows]
        dx, dy = local[point, 0] - values[cand, 0], local[point, 1] - values[cand, 1]
        hit, _ = _first_least(point, dx * dx + dy * dy, len(rows))
        best[rows[point[hit]]] = cand[hit]
    rest = np.flatnonzero(best < 0)
    if len(rest):
        best[rest] = nearest_samples(flat[rest], samples)
    return best
