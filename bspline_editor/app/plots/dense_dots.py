"""Dots at up to millions of data positions, drawn at most one a pixel: the imported points' grey dots.

A points file may hold 10^6 points; drawn one by one, their dots take more
than half a second per repaint, though most fall on pixels other dots already
cover. :class:`DenseDots` is a :class:`~.markers.Markers` that draws, of the
dots in view, one per pixel of the screen they fall on (a level of detail
chosen anew when the view changes: zoomed in, every dot shows again). Each
drawn dot is at one of the data positions, exactly; every pixel that holds a
data point gets a dot. The choice is one pass over the points (an array of
pixels, each taking the index of a point in it), so panning over 10^6 points
stays fluid. A vector device (SVG export) still gets every dot.
"""

from __future__ import annotations

import numpy as np

from .markers import Markers

__all__ = ["DenseDots", "one_per_pixel"]

#: Pixel grids up to this many cells are filled as an array; a larger span sorts instead.
_GRID_CELLS = 1 << 24


def one_per_pixel(dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """Indices of points at device positions ``(dx, dy)``: one point for each pixel that holds any, in order."""
    if dx.size == 0:
        return np.zeros(0, dtype=np.int64)
    ix = np.floor(dx).astype(np.int64)
    iy = np.floor(dy).astype(np.int64)
    ix -= ix.min()
    iy -= iy.min()
    width = int(ix.max()) + 1
    cells = iy * width + ix
    n_cells = width * (int(iy.max()) + 1)
    if n_cells <= _GRID_CELLS:
        owner = np.full(n_cells, -1, dtype=np.int64)
        owner[cells] = np.arange(dx.size)  # of several points in a pixel one is kept (which one does not matter)
        return np.sort(owner[owner >= 0])
    return np.sort(np.unique(cells, return_index=True)[1])


class DenseDots(Markers):
    """:class:`~.markers.Markers` that draw on screen one dot per (physical) pixel that holds any.

    ``drawn`` holds the indices (into the positions) of the dots of the last
    paint on screen: what the view's level of detail chose.
    """

    def __init__(self, *args, **kwargs):
        self.drawn = np.zeros(0, dtype=np.int64)
        super().__init__(*args, **kwargs)

    def set_positions(self, x, y) -> None:
        self.drawn = np.zeros(0, dtype=np.int64)
        super().set_positions(x, y)

    def _on_screen(self, dx, dy, width: int, height: int, dpr: float) -> np.ndarray:
        seen = super()._on_screen(dx, dy, width, height, dpr)
        seen = np.arange(dx.size) if seen is None else seen
        self.drawn = seen[one_per_pixel(dx[seen] * dpr, dy[seen] * dpr)]
        return self.drawn
