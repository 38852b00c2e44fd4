"""Colours and pens of the editor: the book's look (white paper, black axes) and
one clearly distinct colour per basis function / control point.

All pens are cosmetic and 1 px wide: wider pens are about 100x slower in Qt's
raster painter, and the drag has to stay under a frame.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg

__all__ = [
    "ANTIALIAS_LIMIT",
    "BASIS_COLOURS",
    "KNOT_RED",
    "background",
    "cosmetic_pen",
    "function_colours",
]

#: Strong, mutually distinct colours that read well on white; no red (the knots
#: are red) and no black or grey (the control polygon is black). Neighbours in
#: the list (overlapping functions) differ in hue.
BASIS_COLOURS = [
    (31, 119, 180),   # blue
    (255, 127, 14),   # orange
    (44, 160, 44),    # green
    (148, 103, 189),  # purple
    (188, 189, 34),   # olive
    (23, 190, 207),   # cyan
    (140, 86, 75),    # brown
    (227, 119, 194),  # pink
    (0, 120, 110),    # teal
    (120, 0, 140),    # violet
    (200, 150, 0),    # gold
    (0, 0, 150),      # navy
]

KNOT_RED = (220, 0, 0)

#: Lines are antialiased up to this many drawn points per item (level of detail:
#: more would cost a good part of a frame in a drag, and is dense anyway).
ANTIALIAS_LIMIT = 4000
background = "w"


def cosmetic_pen(colour, width: float = 1.0, style=None):
    """A cosmetic pen (constant on-screen width whatever the zoom)."""
    pen = pg.mkPen(colour, width=width)
    pen.setCosmetic(True)
    if style is not None:
        pen.setStyle(style)
    return pen


def function_colours(n: int, degree: int, closed: bool, palette_size: int = len(BASIS_COLOURS)) -> np.ndarray:
    """A palette index for each of the ``n`` control points (basis function ``b_i`` uses that of ``p_{i mod n}``).

    Every point gets its own colour while ``n <= palette_size``. Beyond that
    the colours repeat, chosen greedily so that any two functions that overlap
    (indices less than ``degree + 1`` apart, cyclically for a closed curve)
    still differ; ``palette_size >= 2 * degree + 1`` guarantees a choice.
    """
    if n <= palette_size:
        return np.arange(n)
    colours = np.empty(n, dtype=int)
    reach = degree
    for i in range(n):
        used = set()
        for j in range(max(0, i - reach), i):
            used.add(colours[j])
        if closed:  # the first points are cyclic neighbours of the last ones
            for j in range(0, max(0, i + reach - n + 1)):
                used.add(colours[j])
        c = i % palette_size
        while c in used and len(used) < palette_size:
            c = (c + 1) % palette_size
        colours[i] = c
    return colours
