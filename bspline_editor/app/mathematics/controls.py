"""The side menu's "Mathematics" group: a toggle for every part of the :class:`.layer.MathLayer`.

Object names (for scripts and tests) of the constructions' controls:
``deBoorToggle``, ``deBoorLevel`` (levels shown, ``0 .. d``), ``animateButton``,
``bezierToggle``, ``blossomToggle``.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtWidgets

from ..widgets.boxes import spin_box
from .layer import MathLayer

__all__ = ["MathControls"]


class MathControls(QtWidgets.QGroupBox):
    """The side menu's "Mathematics" group: toggles for every part of a :class:`MathLayer` and the comb's scale."""

    def __init__(self, layer: MathLayer, parent=None):
        super().__init__("Mathematics", parent)
        self.layer = layer
        form = QtWidgets.QVBoxLayout(self)

        def box(text, checked, slot, tip, name=None):
            widget = QtWidgets.QCheckBox(text)
            if name:
                widget.setObjectName(name)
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
        self._add_construction_controls(form, box)
        layer.togglesChanged.connect(self.follow_layer)
        layer.animation.runningChanged.connect(self._animation_changed)

    def _add_construction_controls(self, form, box) -> None:
        """de Boor's construction, its levels, the animation of t, Bézier polygons, blossom labels."""
        layer = self.layer
        self.de_boor_box = box(
            "de Boor construction", layer.de_boor_shown, layer.set_de_boor_shown,
            "The matrix form read from the right at the cursor: T_d [c] on the legs of the control polygon, "
            "then T_(d-1) T_d [c] between those, down to C(t); one colour a level",
            name="deBoorToggle",
        )  # fmt: skip
        row = QtWidgets.QHBoxLayout()
        row.addWidget(QtWidgets.QLabel("levels shown"))
        d = layer.curve.degree
        self.level_spin = spin_box("deBoorLevel", 0, d, "Draw the construction's levels 0 .. this one (d: all, down to C(t))")
        self.level_spin.setValue(d if layer.de_boor_level is None else min(layer.de_boor_level, d))
        self.level_spin.valueChanged.connect(layer.set_de_boor_level)
        self.level_spin.setEnabled(layer.de_boor_shown)
        row.addWidget(self.level_spin)
        row.addStretch(1)
        form.addLayout(row)
        self.animate_button = QtWidgets.QPushButton("Animate t")
        self.animate_button.setObjectName("animateButton")
        self.animate_button.setCheckable(True)
        self.animate_button.setToolTip(
            "Move the cursor steadily through the domain (round and round on a closed curve, back and forth on an "
            "open one); any click or key stops it"
        )
        self.animate_button.toggled.connect(layer.set_animating)
        layer.animation.keep.append(self.animate_button)
        form.addWidget(self.animate_button)
        self.bezier_box = box(
            "B\u00e9zier polygons of the spans", layer.bezier_shown, layer.set_bezier_shown,
            "Each span's piece as a B\u00e9zier curve: its d + 1 control points (squares) and polygon",
            name="bezierToggle",
        )  # fmt: skip
        self.blossom_box = box(
            "Blossom labels", layer.blossom_shown, layer.set_blossom_shown,
            "p_j = f(t_(j+1), .., t_(j+d)): each control point is the blossom at its knots; with the construction, "
            "its points too (t repeated k times on level k)",
            name="blossomToggle",
        )  # fmt: skip

    def _animation_changed(self, running: bool) -> None:
        if self.animate_button.isChecked() != running:
            self.animate_button.blockSignals(True)
            self.animate_button.setChecked(running)
            self.animate_button.blockSignals(False)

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
            (self.de_boor_box, layer.de_boor_shown),
            (self.bezier_box, layer.bezier_shown),
            (self.blossom_box, layer.blossom_shown),
        )
        for widget, value in states:
            if widget.isChecked() != value:
                widget.blockSignals(True)
                widget.setChecked(value)
                widget.blockSignals(False)
        self.comb_slider.setEnabled(layer.comb_shown)
        d = layer.curve.degree
        level = d if layer.de_boor_level is None else min(layer.de_boor_level, d)
        if self.level_spin.maximum() != d or self.level_spin.value() != level:
            self.level_spin.blockSignals(True)
            self.level_spin.setRange(0, d)
            self.level_spin.setValue(level)
            self.level_spin.blockSignals(False)
        self.level_spin.setEnabled(layer.de_boor_shown)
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
