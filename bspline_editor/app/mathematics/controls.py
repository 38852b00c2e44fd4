"""The side menu's "Mathematics" group: a toggle for every part of the :class:`.layer.MathLayer`."""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtWidgets

from .layer import MathLayer

__all__ = ["MathControls"]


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
        layer.togglesChanged.connect(self.follow_layer)

    def follow_layer(self) -> None:
        """Show the layer's state (after a change made from code, e.g. a script calling ``layer.set_comb_shown``)."""
        layer = self.layer
        states = (
            (self.cursor_box, layer.cursor_shown),
            (self.follow_box, layer.follow_mouse),
            (self.tangent_box, layer.tangent_shown),
            (self.second_box, layer.second_shown),
            (self.comb_box, layer.comb_shown),
            (self.hover_box, layer.hover.enabled),
        )
        for widget, value in states:
            if widget.isChecked() != value:
                widget.blockSignals(True)
                widget.setChecked(value)
                widget.blockSignals(False)
        self.comb_slider.setEnabled(layer.comb_shown)
        if self.derivative_combo.currentIndex() != layer.basis_derivative:
            self.derivative_combo.blockSignals(True)
            self.derivative_combo.setCurrentIndex(layer.basis_derivative)
            self.derivative_combo.blockSignals(False)

    @staticmethod
    def factor_of(value: int) -> float:
        return float(2.0 ** (value / 10.0))

    def _comb_toggled(self, checked: bool) -> None:
        self.layer.set_comb_shown(checked)
        self.comb_slider.setEnabled(checked)

    def _comb_scale_changed(self, value: int) -> None:
        self.layer.set_comb_factor(self.factor_of(value))
