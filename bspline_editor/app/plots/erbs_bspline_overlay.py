"""Beside a blending spline's basis, for comparison: the degree-d B-spline basis of the same knots, dashed.

The side menu's *Blending spline* group holds, while the active curve is a blending spline,
the check box **Overlay B-spline basis of degree** (``erbsBsplineOverlay``) and its degree
(``erbsOverlayDegree``, 1 to 7; it starts at the local curves' degree, the degree
*Make blending spline* matched at every knot). Checked, the basis plot shows under the
ERBS functions ``B_k(t)`` the B-spline basis ``N_{i,d}(t)`` (de Boor's recurrence, Piegl &
Tiller eq. 2.5) of the blending spline's domain knots ``t_1 .. t_N``, in the same
colours with thin dashed pens: an open curve's knots clamped at the ends
(``t_1`` and ``t_N`` each ``d + 1`` times, :func:`bspline_knots`), a closed curve's
continued periodically. A student sees that each ``B_k`` is non-zero on two spans
only, each ``N_{i,d}`` on ``d + 1``, and that both sum to 1. The overlay is a view:
it is no part of the document and no undo step, and follows a knot drag live.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtWidgets

from ...colours import BASIS_COLOURS
from ...core import basis_matrix
from ...document import Change
from ..widgets.boxes import spin_box
from .erbs_basis_view import basis_lines, draw_in_colours
from .palette import cosmetic_pen
from .polylines import Polylines

__all__ = ["ErbsBsplineOverlay", "MAX_DEGREE", "bspline_knots"]

#: The largest degree the box offers.
MAX_DEGREE = 7


def bspline_knots(erbs, degree: int) -> np.ndarray:
    """The knot vector of the degree-``degree`` B-spline basis on ``erbs``'s domain knots ``t_1 .. t_N``:
    open, clamped (``t_1`` and ``t_N`` repeated ``degree + 1`` times); closed, continued by the period's
    spans on both sides, so the domain ``[t_d, t_{-d-1}]`` of the vector is ``[t_1, t_N]``."""
    inner = erbs.domain_knots
    d = int(degree)
    if not erbs.closed:
        return np.concatenate([np.full(d, inner[0]), inner, np.full(d, inner[-1])])
    steps = np.diff(inner)
    before = inner[0] - np.cumsum(np.resize(steps[::-1], d))[::-1]
    after = inner[-1] + np.cumsum(np.resize(steps, d))
    return np.concatenate([before, inner, after])


def bspline_lines(erbs, degree: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """``(t, N_i(t))`` of every basis function over the part of its support in the domain."""
    knots = bspline_knots(erbs, degree)
    t = basis_lines(erbs)[0].reshape(-1)
    values = basis_matrix(knots, degree, t)  # (len(t), functions)
    lines = []
    for i in range(values.shape[1]):  # a loop over functions, each one array of samples
        lo, hi = np.searchsorted(t, knots[i], side="left"), np.searchsorted(t, knots[i + degree + 1], side="right")
        if hi - lo >= 2:
            lines.append((t[lo:hi], values[lo:hi, i]))
    return lines


class ErbsBsplineOverlay(QtCore.QObject):
    """The dashed B-spline basis in ``basis_view`` and its ``controls`` (a widget for the side menu), on ``document``."""

    def __init__(self, document, basis_view, parent=None):
        super().__init__(parent)
        self.document = document
        self.view = basis_view
        self.lines = Polylines([cosmetic_pen(c, style=QtCore.Qt.PenStyle.DashLine) for c in BASIS_COLOURS])
        self.lines.setZValue(4.5)  # under the ERBS functions
        self.lines.hide()
        basis_view.add_item(self.lines)
        self.controls = QtWidgets.QWidget()
        row = QtWidgets.QHBoxLayout(self.controls)
        row.setContentsMargins(0, 0, 0, 0)
        self.checkbox = QtWidgets.QCheckBox("Overlay B-spline basis of degree")
        self.checkbox.setObjectName("erbsBsplineOverlay")
        self.checkbox.setToolTip(
            "Dashed in the basis plot: the B-spline basis of the same knots (clamped at the ends), for comparison. "
            "Each B_k is non-zero on two spans, each B-spline function on degree + 1"
        )
        self.degree_box = spin_box("erbsOverlayDegree", 1, MAX_DEGREE, "The degree d of the B-spline basis drawn dashed")
        self.degree_box.setValue(3)
        row.addWidget(self.checkbox)
        row.addWidget(self.degree_box)
        row.addStretch(1)
        self.controls.hide()
        self._drawn = None  # (knots bytes, closed, degree) of the lines drawn
        self._erbs = None
        self.checkbox.toggled.connect(lambda _: self._follow(self.document.drawing))
        self.degree_box.valueChanged.connect(lambda _: self._follow(self.document.drawing))
        document.subscribe(self._on_change)
        self._follow(document.drawing)

    @property
    def shown(self) -> bool:
        return self.lines.isVisible()

    def functions(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """``(t, N_i(t))`` of the B-spline functions drawn (for tests)."""
        return bspline_lines(self._erbs, self.degree_box.value())

    def _on_change(self, change: Change) -> None:
        if change.kind != "saved":
            self._follow(change.drawing)

    def _follow(self, drawing) -> None:
        erbs = drawing.entry.erbs  # (as the basis plot's ERBS functions)
        if erbs is not None and self._erbs is None:
            stack = erbs.bezier_stack()
            self.degree_box.blockSignals(True)
            self.degree_box.setValue(min(max(stack[0] if stack is not None else 3, 1), MAX_DEGREE))
            self.degree_box.blockSignals(False)
        self._erbs = erbs
        self.controls.setVisible(erbs is not None)
        on = erbs is not None and self.checkbox.isChecked()
        if on:
            degree = self.degree_box.value()
            key = (erbs.knots.tobytes(), erbs.closed, degree)
            if key != self._drawn:
                self._drawn = key
                draw_in_colours(self.lines, bspline_lines(erbs, degree))
        self.lines.setVisible(on)
