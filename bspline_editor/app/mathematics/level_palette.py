"""The colours of de Boor's levels: one colour a level, shared by the curve plot and the matrix panel.

A ramp from teal through violet, magenta and crimson to orange, spread over the
levels ``0 .. d`` of the curve's degree: level 0 (the control points
``c_{i-d} .. c_i``, teal so that its legs show over the black polygon) and level
``d`` (the point ``C(t)``, orange) keep their colours at every degree, and the
pyramid reads from cool to warm. It is not the basis palette (:data:`..plots.palette.BASIS_COLOURS`):
the basis colours name functions and points, these name steps of the algorithm.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtGui

__all__ = ["LEVEL_RAMP", "level_colour", "level_colours", "level_hex"]

#: Anchors of the ramp (RGB), level 0 at the first, level ``d`` at the last.
LEVEL_RAMP = np.array(
    [
        (0, 150, 136),  # teal
        (100, 80, 200),  # violet
        (190, 40, 150),  # magenta
        (225, 60, 70),  # crimson
        (240, 130, 20),  # orange
    ],
    dtype=float,
)


def level_colours(degree: int) -> list[tuple[int, int, int]]:
    """The RGB colours of the levels ``0 .. degree`` (``degree >= 1``; anything smaller counts as 1)."""
    d = max(1, int(degree))
    x = np.linspace(0.0, 1.0, d + 1) * (len(LEVEL_RAMP) - 1)
    grid = np.arange(len(LEVEL_RAMP))
    rgb = np.column_stack([np.interp(x, grid, LEVEL_RAMP[:, c]) for c in range(3)])
    return [tuple(int(round(v)) for v in row) for row in rgb]


def level_colour(k: int, degree: int) -> QtGui.QColor:
    """The colour of level ``k`` of a degree-``degree`` construction (``k`` clamped to ``0 .. degree``)."""
    colours = level_colours(degree)
    return QtGui.QColor(*colours[min(max(int(k), 0), len(colours) - 1)])


def level_hex(k: int, degree: int) -> str:
    """:func:`level_colour` as ``#rrggbb`` (for the panel's rich text)."""
    return level_colour(k, degree).name()
