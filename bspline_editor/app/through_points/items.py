"""What the through-points mode draws: the data points, the other parametrizations'
curves, and where the data sit on the t axis.

* curve plot: the data points ``Q_k`` as hollow circles (dragged with the left
  button), and with *compare* on the interpolants of the same data with the other
  two parametrizations, thin and faint, each in its parametrization's colour;
* basis plot: a small hollow circle, like the data points', just under the t axis
  at every data parameter ``u_k`` (``C(u_k) = Q_k``), so the knots (averages of
  the ``u_k``) can be read against them.

All are our own thin items (:class:`.Markers`, :class:`.Polylines`, 1-px cosmetic
pens); outside the mode they are empty and hidden.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore

from ...core import Curve
from ...drawing import PARAMETRIZATIONS
from ...editing.nearest import dense_parameters
from ..plots.markers import Markers
from ..plots.palette import cosmetic_pen
from ..plots.polylines import Polylines

__all__ = ["ThroughPointsItems", "DATA_COLOUR", "PARAMETRIZATION_COLOURS", "MARK_HEIGHT"]

DATA_COLOUR = (20, 20, 20)
#: One colour per parametrization, for the compared curves and their legend.
PARAMETRIZATION_COLOURS = {"uniform": (230, 110, 0), "chordal": (0, 150, 60), "centripetal": (150, 40, 190)}
COMPARE_ALPHA = 150
#: The marks of the data parameters sit at this height, just under the t axis (basis values are in [0, 1]).
MARK_HEIGHT = -0.045
#: The compared curves get about this many samples in all (at least 4 per span).
COMPARE_SAMPLES = 4000


def sampled(curve: Curve) -> np.ndarray:
    """Points of ``curve`` for a thin comparison line: even samples per span, about :data:`COMPARE_SAMPLES` in all."""
    spans = max(1, len(np.unique(curve.knot_values_in_domain())) - 1)
    t = dense_parameters(curve, int(np.clip(COMPARE_SAMPLES // spans, 4, 48)))
    return curve.evaluate(t)


class ThroughPointsItems:
    """The mode's items in ``curve_view`` (data points, compared curves) and ``basis_view`` (parameter ticks)."""

    def __init__(self, curve_view, basis_view):
        self.data_markers = Markers("o", 11, brush=None, pen=cosmetic_pen(DATA_COLOUR), draggable=True)
        self.data_markers.setZValue(5)  # above the control points and knot markers
        colours = [(*PARAMETRIZATION_COLOURS[k], COMPARE_ALPHA) for k in PARAMETRIZATIONS]
        self.compare_lines = Polylines([cosmetic_pen(c) for c in colours])
        self.compare_lines.setZValue(0.5)  # above the polygon, below the curve
        self.parameter_marks = Markers("o", 6, brush=None, pen=cosmetic_pen(DATA_COLOUR))
        self.parameter_marks.setZValue(9)  # below the knot dots
        curve_view.add_item(self.data_markers)
        curve_view.add_item(self.compare_lines, ignore_bounds=True)
        basis_view.add_item(self.parameter_marks, ignore_bounds=True)
        self.clear()

    def clear(self) -> None:
        """Nothing drawn (outside the mode)."""
        self.data_markers.set_positions([], [])
        self.data_markers.hide()
        self.show_compare({})
        self.parameter_marks.set_positions([], [])
        self.parameter_marks.hide()

    def show_data(self, points: np.ndarray) -> None:
        self.data_markers.set_positions(points[:, 0], points[:, 1])
        self.data_markers.show()

    def show_parameters(self, u: np.ndarray) -> None:
        """A mark under the t axis at every ``u_k``."""
        self.parameter_marks.set_positions(u, np.full(len(u), MARK_HEIGHT))
        self.parameter_marks.show()

    def parameter_positions(self) -> np.ndarray:
        """The ``u_k`` the marks stand at (for tests)."""
        return self.parameter_marks.positions()[:, 0]

    def show_compare(self, curves: dict[str, Curve]) -> None:
        """Draw ``curves`` (parametrization -> curve) faintly; the other lines empty."""
        if not curves and not self.compare_lines.isVisible():
            return  # nothing drawn, nothing to draw
        for k, kind in enumerate(PARAMETRIZATIONS):
            if kind in curves:
                xy = sampled(curves[kind])
                self.compare_lines.set_line(k, xy[:, 0], xy[:, 1])
            else:
                self.compare_lines.set_line(k, [], [])
        self.compare_lines.finish()
        self.compare_lines.setVisible(bool(curves))

    def compared(self) -> dict[str, np.ndarray]:
        """The drawn compared curves as ``(x, y)`` arrays per parametrization (for tests)."""
        out = {}
        for k, kind in enumerate(PARAMETRIZATIONS):
            x, y = self.compare_lines.line(k)
            if len(x):
                out[kind] = np.column_stack([x, y])
        return out

    def marker_near(self, scene_pos: QtCore.QPointF) -> int | None:
        """The data point drawn within the pick radius of ``scene_pos``, or ``None``."""
        if not self.data_markers.isVisible():
            return None
        return self.data_markers.marker_near(scene_pos)
