"""The mathematics layer: every overlay of :mod:`.overlays` and the :class:`MathPanel`,
kept in step with the document, plus a group of display toggles for the side menu.

Attaching it to a window is a few lines::

    layer = MathLayer(window.document, window.basis_plot, window.curve_plot, panel)
    window.side_menu.add_group(MathControls(layer))

The layer subscribes to the document and redraws what is shown after every
change (hidden items are brought up to date when they are shown again); the
cursor's ``sigMoved`` drives the point ``C(t)``, the derivative arrows and the panel.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore, QtGui, QtWidgets

from ..core import Curve
from ..document import Change, Document
from .math_panel import MathPanel
from .overlays import (
    BasisDerivativeCurves,
    CurvatureComb,
    DerivativeArrows,
    HoverLink,
    LinkedHighlight,
    ParameterCursor,
    PointMarker,
)
from .palette import BASIS_COLOURS, function_colours

__all__ = ["MathControls", "MathLayer"]


class MathLayer(QtCore.QObject):
    """The parameter cursor, ``C(t)``, derivatives, curvature comb, linked highlight and basis derivatives of one document.

    Items: ``cursor``, ``highlight.basis_item`` and ``basis_derivatives`` in the
    basis plot; ``marker``, ``arrows``, ``comb``, ``highlight.curve_item`` and
    ``highlight.point_item`` in the curve plot; ``hover`` links the two by the
    mouse. ``colour_of(j)`` is the colour of basis function ``b_{d,j}`` (and of
    point ``p_{j mod n}``); by default the basis plot's colours
    (:func:`function_colours` over :data:`BASIS_COLOURS`).

    Shown at first: the cursor with ``C(t)`` and the panel, hover highlighting.
    Off at first: the derivative arrows, the comb, the basis derivatives.
    """

    def __init__(self, document: Document, basis_plot, curve_plot, panel: MathPanel | None = None, colour_of=None):
        super().__init__()
        self.document = document
        self.basis_plot = basis_plot
        self.curve_plot = curve_plot
        self.panel = panel
        self._custom_colour = colour_of
        self._curve: Curve = document.curve
        self._colour_indices = None

        self.cursor = ParameterCursor()
        self.marker = PointMarker()
        self.arrows = DerivativeArrows()
        self.comb = CurvatureComb()
        self.highlight = LinkedHighlight(self.colour_of)
        self.basis_derivatives = BasisDerivativeCurves(self.colour_of)
        basis_box = basis_plot.getPlotItem().getViewBox()
        curve_box = curve_plot.getPlotItem().getViewBox()
        self.hover = HoverLink(self.highlight, basis_box, curve_box)
        for item in (self.cursor, self.highlight.basis_item, self.basis_derivatives):
            basis_plot.addItem(item, ignoreBounds=True)
        for item in (self.comb, self.highlight.curve_item, self.highlight.point_item, self.arrows, self.marker):
            curve_plot.addItem(item, ignoreBounds=True)
        if panel is not None:
            panel.set_colour_function(self.colour_of)

        self.cursor_shown = True
        self.tangent_shown = False
        self.second_shown = False
        self.comb_shown = False
        self.comb_factor = 1.0
        self._comb_base_scale: float | None = None
        self.basis_derivative = 0
        self._basis_y_range = None
        self._stale = {"comb": True, "derivatives": True}
        self.arrows.setVisible(False)
        self.comb.setVisible(False)
        self.basis_derivatives.setVisible(False)

        self._settle_ms = 0
        self.cursor.sigMoved.connect(self._t_changed)
        self.set_curve(document.curve)
        document.subscribe(self._on_change)

    # -- colours --------------------------------------------------------------
    def colour_of(self, j: int) -> QtGui.QColor:
        """The colour of basis function ``b_{d,j}`` and of control point ``p_{j mod n}``."""
        if self._custom_colour is not None:
            return QtGui.QColor(self._custom_colour(j))
        curve = self._curve
        if self._colour_indices is None:
            self._colour_indices = function_colours(curve.n, curve.degree, curve.closed)
        rgb = BASIS_COLOURS[int(self._colour_indices[j % curve.n]) % len(BASIS_COLOURS)]
        return QtGui.QColor(*rgb)

    # -- following the document -------------------------------------------------
    @property
    def curve(self) -> Curve:
        return self._curve

    @property
    def t(self) -> float:
        """The cursor's parameter."""
        return self.cursor.t

    #: During a drag the panel's layout (5-40 ms) waits until the mouse rests this long.
    DRAG_SETTLE_MS = 120

    def _on_change(self, change: Change) -> None:
        if change.kind == "saved":
            return
        self._settle_ms = self.DRAG_SETTLE_MS if change.kind == "preview" else 0
        try:
            self.set_curve(change.curve)
        finally:
            self._settle_ms = 0

    def set_curve(self, curve: Curve) -> None:
        """Bring every shown item to ``curve`` (the document does this by itself)."""
        old = self._curve
        self._curve = curve
        if (curve.n, curve.degree, curve.closed) != (old.n, old.degree, old.closed):
            self._colour_indices = None
        self.marker.set_curve(curve)
        self.arrows.set_curve(curve)
        self.highlight.set_curve(curve)
        self._stale = {"comb": True, "derivatives": True}
        self._refresh_hidden()
        before = self.cursor.t
        self.cursor.set_curve(curve)  # emits sigMoved only if t had to move into a new domain
        if self.cursor.t == before:  # the items above are already at t: only the panel is left
            self._update_panel(before)
        else:
            self._t_changed(self.cursor.t)

    def _refresh_hidden(self) -> None:
        if self.comb_shown and self._stale["comb"]:
            self.comb.set_curve(self._curve)
            self._stale["comb"] = False
        if self.basis_derivative and self._stale["derivatives"]:
            self.basis_derivatives.set_curve(self._curve)
            self._stale["derivatives"] = False

    def _t_changed(self, t: float) -> None:
        if not self.cursor_shown:
            return
        self.marker.set_t(t)
        if self.tangent_shown or self.second_shown:
            self.arrows.set_t(t)
        self._update_panel(t)

    def _update_panel(self, t: float) -> None:
        if self.panel is not None and self.cursor_shown:
            self.panel.set_state(self._curve, t, settle_ms=self._settle_ms)

    # -- toggles -------------------------------------------------------------------
    def set_t(self, t: float) -> None:
        """Move the cursor to ``t`` (and with it ``C(t)``, the arrows, the panel)."""
        self.cursor.set_t(t)

    def set_cursor_shown(self, shown: bool) -> None:
        """The cursor line, ``C(t)``, the arrows and the panel's numbers (hidden: the panel shows its hint)."""
        self.cursor_shown = bool(shown)
        self.cursor.setVisible(self.cursor_shown)
        self.marker.setVisible(self.cursor_shown)
        self._show_arrows()
        if self.cursor_shown:
            self._t_changed(self.cursor.t)
        elif self.panel is not None:
            self.panel.clear()

    def set_follow_mouse(self, follow: bool) -> None:
        """Let the cursor follow the mouse over the basis plot."""
        self.cursor.follow_mouse(self.basis_plot.getPlotItem().getViewBox() if follow else None)

    def set_tangent_shown(self, shown: bool) -> None:
        self.tangent_shown = bool(shown)
        self._show_arrows()

    def set_second_shown(self, shown: bool) -> None:
        self.second_shown = bool(shown)
        self._show_arrows()

    def _show_arrows(self) -> None:
        on = self.cursor_shown and (self.tangent_shown or self.second_shown)
        self.arrows.setVisible(on)
        self.arrows.show_first = self.tangent_shown
        self.arrows.show_second = self.second_shown
        if on:
            self.arrows.set_t(self.cursor.t)

    def set_comb_shown(self, shown: bool) -> None:
        self.comb_shown = bool(shown)
        self._refresh_hidden()
        if self.comb_shown and self._comb_base_scale is None:
            self._comb_base_scale = self.comb.scale
            self.comb.set_scale(self._comb_base_scale * self.comb_factor)
        self.comb.setVisible(self.comb_shown)

    def set_comb_factor(self, factor: float) -> None:
        """Teeth ``factor`` times as long as the scale picked when the comb was first shown."""
        factor = float(factor)
        if not (np.isfinite(factor) and factor > 0):
            raise ValueError(f"the comb scale factor must be a positive number, got {factor}")
        self.comb_factor = factor
        if self._comb_base_scale is not None:
            self.comb.set_scale(self._comb_base_scale * factor)

    def set_basis_derivative(self, r: int) -> None:
        """Show ``h^r b^(r)_{d,j}`` in the basis plot (``r = 1, 2``), or nothing (``r = 0``)."""
        r = int(r)
        if r < 0:
            raise ValueError(f"derivative must be 0 (off) or positive, got {r}")
        box = self.basis_plot.getPlotItem().getViewBox()
        if r and not self.basis_derivative:
            self._basis_y_range = tuple(box.viewRange()[1])
        self.basis_derivative = r
        if r:
            self.basis_derivatives.set_derivative(r)
            self._stale["derivatives"] = False
            self.basis_derivatives.set_curve(self._curve)
            reach = 1.1 * 2.0 ** (r - 1)  # uniform knots: h^r b^(r) lies in [-2^(r-1), 2^(r-1)]
            low, high = self._basis_y_range or (-0.05, 1.05)
            box.setYRange(min(low, -reach), max(high, reach), padding=0)
        elif self._basis_y_range is not None:
            box.setYRange(*self._basis_y_range, padding=0)
            self._basis_y_range = None
        self.basis_derivatives.setVisible(bool(r))

    def set_hover_enabled(self, enabled: bool) -> None:
        self.hover.set_enabled(enabled)


class MathControls(QtWidgets.QGroupBox):
    """The side menu's "Mathematics" group: toggles for every part of a :class:`MathLayer` and the comb's scale."""

    def __init__(self, layer: MathLayer, parent=None):
        super().__init__("Mathematics", parent)
        self.layer = layer
        form = QtWidgets.QVBoxLayout(self)

        def box(text, checked, slot, tip):
            widget = QtWidgets.QCheckBox(text)
            widget.setChecked(checked)
            widget.setToolTip(tip)
            widget.toggled.connect(slot)
            form.addWidget(widget)
            return widget

        self.cursor_box = box(
            "Parameter cursor and matrix form", layer.cursor_shown, layer.set_cursor_shown,
            "A line at t in the basis plot (drag it), C(t) on the curve and the page's matrices at t",
        )  # fmt: skip
        self.follow_box = box(
            "Cursor follows the mouse", False, layer.set_follow_mouse,
            "Move the cursor by hovering over the basis plot",
        )  # fmt: skip
        self.tangent_box = box("Tangent C\u2032(t)", layer.tangent_shown, layer.set_tangent_shown, "h C'(t): the first Taylor term over one span")
        self.second_box = box(
            "Second derivative C\u2033(t)", layer.second_shown, layer.set_second_shown,
            "h\u00b2/2 C''(t): the second Taylor term over one span",
        )  # fmt: skip
        self.comb_box = box(
            "Curvature comb", layer.comb_shown, self._comb_toggled,
            "Teeth of length proportional to the curvature, on the convex side, span by span",
        )  # fmt: skip
        row = QtWidgets.QHBoxLayout()
        row.addWidget(QtWidgets.QLabel("Comb scale"))
        self.comb_slider = QtWidgets.QSlider(QtCore.Qt.Orientation.Horizontal)
        self.comb_slider.setRange(-30, 30)  # factor 2^(value/10): 1/8 .. 8
        self.comb_slider.setValue(int(round(10 * np.log2(layer.comb_factor))))
        self.comb_slider.setEnabled(layer.comb_shown)
        self.comb_slider.setToolTip("Length of the teeth (\u00d71/8 .. \u00d78)")
        self.comb_slider.valueChanged.connect(self._comb_scale_changed)
        row.addWidget(self.comb_slider)
        form.addLayout(row)
        row = QtWidgets.QHBoxLayout()
        row.addWidget(QtWidgets.QLabel("Basis derivatives"))
        self.derivative_combo = QtWidgets.QComboBox()
        self.derivative_combo.addItems(["none", "first  h b\u2032", "second  h\u00b2 b\u2033"])
        self.derivative_combo.setCurrentIndex(layer.basis_derivative)
        self.derivative_combo.currentIndexChanged.connect(layer.set_basis_derivative)
        row.addWidget(self.derivative_combo)
        form.addLayout(row)
        self.hover_box = box(
            "Highlight on hover", layer.hover.enabled, layer.set_hover_enabled,
            "Hover a control point or a basis function: both, and the part of the curve they reach, light up",
        )  # fmt: skip

    @staticmethod
    def factor_of(value: int) -> float:
        return float(2.0 ** (value / 10.0))

    def _comb_toggled(self, checked: bool) -> None:
        self.layer.set_comb_shown(checked)
        self.comb_slider.setEnabled(checked)

    def _comb_scale_changed(self, value: int) -> None:
        self.layer.set_comb_factor(self.factor_of(value))
