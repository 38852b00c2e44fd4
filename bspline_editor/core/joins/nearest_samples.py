"""The nearest of many samples of a curve to each of many points, exactly (the dense search of
:func:`~.deviation.deviation`), without comparing every point with every sample.

A point whose nearest sample is within ``h`` (twice the samples' median spacing) finds it among the
samples in its own cell of a grid of side ``h`` and the eight around it (the samples sorted by cell once).
For the others (far from the curve, where such cells would hold too many samples) the samples, in the
curve's order, are cut into leaves of :data:`LEAF` consecutive samples, and
:data:`BRANCH` consecutive leaves (or nodes) make a node a level up: a tree of bounding boxes, built once
for all the searches on one curve (a bounding-volume hierarchy; consecutive samples of a curve lie close
together, so the boxes are small). The points come in groups that lie close together (consecutive samples
of the other curve, or the brackets a refinement samples), and each group descends the tree at once
(branch and bound, as the nearest-neighbour search of Roussopoulos, Kelley & Vincent, "Nearest neighbor
queries", SIGMOD 1995, with boxes for points): the squared distance from the group's box to a node's box is a lower bound for every
pair of a point and a sample in them, the distance from the group's farthest corner to a sample of a node
(its middle one) an upper bound for every point's nearest; a node whose lower bound exceeds the group's
least upper bound holds no point's nearest sample and is dropped. The leaves left are compared with the
group's points directly, all pairs at once. Both bounds are formed by the same rounded operations as the
distances (differences, squares, sums: each monotone), so they bound the computed distances too and the
answer is the same sample as comparing every point with every sample (the first, in the curve's order,
of equals).
"""

from __future__ import annotations

import numpy as np

from ..basis_functions.knots import find_spans
from ..curve.curve import Curve

__all__ = ["Samples", "nearest_in_groups", "nearest_samples", "parameter_grid"]

#: Point-sample pairs compared at once in the tree's leaves (small enough to stay in the caches).
CHUNK = 65536
#: Point-sample pairs the grid compares at most (more: the tree serves the points).
GRID_PAIRS = 4_000_000
#: Up to this many pairs every point is compared with every sample (no tree).
BRUTE = 50_000
#: Consecutive samples a leaf of the tree, leaves (or nodes) a node a level up.
LEAF = 8
BRANCH = 8
#: Consecutive points searched together by :func:`nearest_samples`.
GROUP = 8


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
        the sample's place in the sorted samples and their squared distance; ``None`` past :data:`GRID_PAIRS`
        pairs. The three cells of a row round the point's have consecutive keys: one range a row."""
        width = self.width
        q = np.floor((points - self.origin) / self.h).astype(np.int64)
        q[:, 1] = np.clip(q[:, 1], -1, width - 2)  # a row outside the grid: its neighbours hold no samples anyway
        row_keys = ((q[:, 0, None] + np.arange(-1, 2)) * width + q[:, 1, None]).ravel()
        starts = np.searchsorted(self.keys, row_keys - 1, side="left")
        counts = np.searchsorted(self.keys, row_keys + 1, side="right") - starts
        total = int(counts.sum())
        if total > GRID_PAIRS:
            return None
        query = np.repeat(np.arange(len(points)), counts.reshape(-1, 3).sum(axis=1))
        at = np.arange(total) - np.repeat(np.cumsum(counts) - counts - starts, counts)
        dx, dy = points[:, 0][query] - self.x[at], points[:, 1][query] - self.y[at]
        return query, at, dx * dx + dy * dy

    def nearest(self, points: np.ndarray) -> np.ndarray | None:
        """The index of the nearest sample to each point where the grid finds it for sure (within ``h``),
        else -1; the first of equals in the curve's order. ``None`` for too many pairs."""
        best = np.full(len(points), -1, dtype=int)
        found = self.pairs(points)
        if found is None:
            return None
        query, at, d2 = found
        per = np.bincount(query, minlength=len(points))
        has = np.flatnonzero(per)
        if not len(has):
            return best
        starts = (np.cumsum(per) - per)[has]
        low = np.minimum.reduceat(d2, starts)
        first = np.minimum.reduceat(np.where(d2 == np.repeat(low, per[has]), self.order[at], len(self.order)), starts)
        inside = low <= self.h * self.h
        best[has[inside]] = first[inside]
        return best


class _Tree:
    """The boxes of the samples' leaves and nodes, level 0 the leaves: ``boxes[level]`` the rows
    ``x_min, y_min, x_max, y_max`` of shape ``(4, nodes)``, ``middles[level]`` the ``x, y`` of each node's
    middle sample ``(2, nodes)``; ``xt, yt`` the samples' coordinates ``(LEAF, leaves)``, the last leaf
    padded with copies of the last sample."""

    def __init__(self, values: np.ndarray):
        n = len(values)
        self.n, self.values = n, values
        leaves = -(-n // LEAF)
        padded = np.concatenate([values, np.repeat(values[-1:], leaves * LEAF - n, axis=0)])
        self.xt = np.ascontiguousarray(padded[:, 0].reshape(leaves, LEAF).T)  # (LEAF, leaves)
        self.yt = np.ascontiguousarray(padded[:, 1].reshape(leaves, LEAF).T)
        box = np.stack([self.xt.min(axis=0), self.yt.min(axis=0), self.xt.max(axis=0), self.yt.max(axis=0)])
        self.boxes, self.middles, width = [box], [], LEAF
        while True:
            count = self.boxes[-1].shape[1]
            middle = np.minimum(np.arange(count) * width + width // 2, n - 1)
            self.middles.append(np.ascontiguousarray(values[middle].T))
            if count <= BRANCH:
                break
            parents = -(-count // BRANCH)
            fill = parents * BRANCH - count  # empty boxes: min +inf, max -inf
            pad = np.concatenate([np.full((2, fill), np.inf), np.full((2, fill), -np.inf)])
            box = np.concatenate([self.boxes[-1], pad], axis=1).reshape(4, parents, BRANCH)
            self.boxes.append(np.concatenate([box[:2].min(axis=2), box[2:].max(axis=2)]))
            width *= BRANCH

    def nearest(self, points: np.ndarray) -> np.ndarray:
        """The index of the nearest sample to each point of ``points`` ``(groups, k, 2)``, flattened."""
        groups, k = points.shape[:2]
        px, py = points[..., 0].T, points[..., 1].T  # (k, groups)
        x0, x1, y0, y1 = px.min(axis=0), px.max(axis=0), py.min(axis=0), py.max(axis=0)
        top = len(self.boxes) - 1
        count = self.boxes[top].shape[1]
        group = np.repeat(np.arange(groups), count)
        node = np.tile(np.arange(count), groups)
        ub = np.full(groups, np.inf)
        for level in range(top, -1, -1):
            bx0, by0, bx1, by1 = self.boxes[level][:, node]
            gx0, gx1, gy0, gy1 = x0[group], x1[group], y0[group], y1[group]
            dx = np.maximum(np.maximum(bx0 - gx1, gx0 - bx1), 0.0)
            dy = np.maximum(np.maximum(by0 - gy1, gy0 - by1), 0.0)
            dx *= dx
            dy *= dy
            dx += dy  # the lower bound
            mx, my = self.middles[level][:, node]
            ex = np.maximum(mx - gx0, gx1 - mx)  # to the farthest corner: the upper bound
            ey = np.maximum(my - gy0, gy1 - my)
            ex *= ex
            ey *= ey
            ex += ey
            starts = np.flatnonzero(np.r_[True, group[1:] != group[:-1]])
            own = group[starts]
            ub[own] = np.minimum(ub[own], np.minimum.reduceat(ex, starts))
            keep = dx <= ub[group]
            group, node = group[keep], node[keep]
            if level:
                children = self.boxes[level - 1].shape[1]
                node = (node[:, None] * BRANCH + np.arange(BRANCH)).ravel()
                group = np.repeat(group, BRANCH)
                inside = node < children
                group, node = group[inside], node[inside]
        return self._leaves(px, py, group, node)

    def _leaves(self, px, py, group, leaf) -> np.ndarray:
        """Each group's points (``px, py`` of shape ``(k, groups)``) against the samples of its leaves (pairs
        sorted by group, then leaf): each point's least squared distance, then the first pair reaching it
        and the first sample in that pair."""
        k, groups = px.shape
        pairs = len(group)
        least = np.empty((k, pairs))
        step = max(1, CHUNK // (k * LEAF))
        for lo in range(0, pairs, step):
            g, f = group[lo : lo + step], leaf[lo : lo + step]
            gx, gy = px[:, g], py[:, g]  # (k, pairs)
            fx, fy = self.xt[:, f], self.yt[:, f]  # (LEAF, pairs)
            low = least[:, lo : lo + step]
            low.fill(np.inf)
            dx, dy = np.empty_like(gx), np.empty_like(gx)
            for j in range(LEAF):  # the leaf's samples in turn
                np.subtract(gx, fx[j], out=dx)
                np.subtract(gy, fy[j], out=dy)
                dx *= dx
                dy *= dy
                dx += dy
                np.minimum(low, dx, out=low)
        starts = np.flatnonzero(np.r_[True, group[1:] != group[:-1]])
        counts = np.diff(np.r_[starts, pairs])
        low = np.minimum.reduceat(least, starts, axis=1)
        first = np.where(least == np.repeat(low, counts, axis=1), np.arange(pairs), pairs)
        first = np.minimum.reduceat(first, starts, axis=1)  # (k, present groups): each point's first best pair
        own = group[starts]
        f = leaf[first]
        dx = px[:, own, None] - self.xt.T[f]  # the best leaf's samples again: the first reaching the least
        dy = py[:, own, None] - self.yt.T[f]
        dx *= dx
        dy *= dy
        dx += dy
        at = np.argmax(dx == low[:, :, None], axis=2)
        best = np.empty((k, groups), dtype=np.int64)
        best[:, own] = np.minimum(f * LEAF + at, self.n - 1)
        if len(own) < groups:  # never with finite numbers (each point's nearest leaf is kept): plain search
            rest = np.setdiff1d(np.arange(groups), own)
            lost = np.column_stack([px[:, rest].ravel(), py[:, rest].ravel()])
            best[:, rest] = _brute(lost, self.values).reshape(k, -1)
        return best.T.ravel()


class Samples:
    """Samples of ``b`` at the parameters ``grid`` (``per_span`` a knot span), their points ``values``,
    the largest step of the grid ``span``, the knot span ``spans[i]`` that each step ``grid[i] .. grid[i+1]``
    lies in, ``corner[k]`` whether ``b`` is only C0 at the ``k``-th distinct knot, and their tree of boxes, built when first needed and kept."""

    def __init__(self, b: Curve, per_span: int):
        self.b = b
        self.grid = parameter_grid(b, per_span)
        self.spans = find_spans(b.knots, b.degree, (self.grid[:-1] + self.grid[1:]) / 2)
        self.per_span = per_span
        edges = self.grid[::per_span]  # the distinct knots of the domain
        count = np.searchsorted(b.knots, edges, "right") - np.searchsorted(b.knots, edges, "left")
        self.corner = count >= b.degree  # where b is only C0
        self.values = b.evaluate(self.grid)
        self.span = float(np.diff(self.grid).max()) if len(self.grid) > 1 else 0.0
        values = self.values
        spacing = float(np.median(np.hypot(*np.diff(values, axis=0).T))) if len(values) > 1 else 0.0
        extent = float(np.hypot(*np.ptp(values, axis=0)))
        self.h = max(2.0 * spacing, 1e-12 * extent, 1e-300)
        self._tree: _Tree | None = None
        self._cells: _Cells | None = None

    def cells(self) -> _Cells:
        """The samples in the cells of a grid of side twice their median spacing."""
        if self._cells is None:
            self._cells = _Cells(self.values, self.h)
        return self._cells

    def tree(self) -> _Tree:
        """The samples' tree of bounding boxes."""
        if self._tree is None:
            self._tree = _Tree(self.values)
        return self._tree


def nearest_samples(points: np.ndarray, samples: Samples) -> np.ndarray:
    """The index of the nearest of the samples to each of ``points`` ``(m, 2)``: on the grid where it is
    within ``h``, else on the tree, groups of :data:`GROUP` consecutive points together (fastest for points
    in a curve's order, exact for any)."""
    m = len(points)
    if m * len(samples.values) <= BRUTE:
        return _brute(points, samples.values)
    best = samples.cells().nearest(points)
    rest = np.flatnonzero(best < 0) if best is not None else np.arange(m)
    if len(rest):
        groups = -(-len(rest) // GROUP)
        far = points[rest]
        padded = np.concatenate([far, np.repeat(far[-1:], groups * GROUP - len(rest), axis=0)])
        best = np.empty(m, dtype=np.int64) if best is None else best
        best[rest] = samples.tree().nearest(padded.reshape(groups, GROUP, 2))[: len(rest)]
    return best


def nearest_in_groups(points: np.ndarray, samples: Samples) -> np.ndarray:
    """:func:`nearest_samples` of ``points`` of shape ``(groups, k, 2)``, flattened, each group searched
    together (points close together: the brackets a refinement samples)."""
    groups, k = points.shape[:2]
    if groups * k * len(samples.values) <= BRUTE:
        return _brute(points.reshape(-1, 2), samples.values)
    return samples.tree().nearest(points)
