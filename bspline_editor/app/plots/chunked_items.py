"""Many pieces of line (the spans of a blend, the local curves of a blending spline) drawn by a few items
of :attr:`ChunkedLines.size` pieces each, so that a change of a few pieces rebuilds and repaints one or two
items; the items a change leaves as they are are blitted from their device cache (:func:`.plot_view.cache_still`).

A piece ``j`` is drawn with pen ``pens_of[j]`` of the item's pens; in an item the pieces of one pen are
one line, broken between pieces (``continuous=False``) or joined (a blend whose spans meet end to start).
"""

from __future__ import annotations

import numpy as np

from .plot_view import cache_still
from .polylines import Polylines

__all__ = ["ChunkedLines", "joined"]


def joined(parts: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Polylines ``parts`` as one array and a connect array broken between them."""
    if not parts:
        return np.zeros((0, 2)), np.zeros(0, dtype=bool)
    xy = np.concatenate(parts)
    connect = np.ones(len(xy), dtype=bool)
    connect[np.cumsum([len(p) for p in parts]) - 1] = False
    return xy, connect


class ChunkedLines:
    """Pieces of line in ``view`` (a :class:`.PlotView`), ``size`` to an item, the items at ``z``."""

    def __init__(self, view, pens, z: float, size: int, continuous: bool = False):
        self.view = view
        self.pens = list(pens)
        self.z = z
        self.size = int(size)
        self.continuous = continuous
        self.items: list[Polylines] = []
        self._cached: list[bool] = []  # which items are drawn from their device cache (asking Qt costs more)
        self.visible = False
        self.antialias = True

    def set_visible(self, visible: bool) -> None:
        self.visible = visible
        for item in self.items:
            item.setVisible(visible)

    def uncache(self) -> None:
        """Every item drawn directly (a zoom would render the caches anew at every step)."""
        self._cache(range(len(self.items)), False)

    def _cache(self, chunks, cached: bool) -> None:
        turn = [c for c in chunks if self._cached[c] != cached]
        for c in turn:
            self._cached[c] = cached
        cache_still([self.items[c] for c in turn], cached)

    def draw(self, lines, pens_of, changed=None) -> None:
        """Draw the pieces ``lines`` (``lines[j]`` a ``(P_j, 2)`` array) in pens ``pens_of``; only the items
        holding a piece of ``changed`` (indices; ``None``: all) again, the others blitted from their cache."""
        count = -(-len(lines) // self.size)
        while len(self.items) < count:
            item = Polylines(self.pens)
            item.setZValue(self.z)
            item.setVisible(self.visible)
            self.view.add_item(item)
            self.items.append(item)
            self._cached.append(False)
        while len(self.items) > count:
            self.view.plot_widget.removeItem(self.items.pop())
            self._cached.pop()
        pens_of = np.asarray(pens_of)
        every = range(len(self.pens))
        if changed is None:
            redo = {c: every for c in range(count)}
        else:
            redo = {}  # the items that change and, in each, the pens (lines) of the pieces that changed
            for j in changed:
                redo.setdefault(int(j) // self.size, set()).add(int(pens_of[j]))
            self._cache([c for c in range(count) if c not in redo], True)
        for c, pens in redo.items():  # a loop over the items that change, each a few lines
            item = self.items[c]
            item.antialias = self.antialias
            lo, hi = c * self.size, min(len(lines), (c + 1) * self.size)
            for g in sorted(pens):
                mine = [lines[j] for j in range(lo, hi) if pens_of[j] == g]
                if not mine:
                    item.set_line(g, [], [])
                elif self.continuous:
                    xy = np.concatenate(mine)
                    item.set_line(g, xy[:, 0], xy[:, 1])
                else:
                    xy, connect = joined(mine)
                    item.set_line(g, xy[:, 0], xy[:, 1], connect)
            item.finish()
        self._cache(redo, False)
