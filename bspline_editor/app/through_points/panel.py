"""The side menu's "Curve from points" group: the mode, the parametrization, the
comparison of parametrizations and the way back to control points. Widgets only;
:class:`.mode.ThroughPointsMode` connects them to the document."""

from __future__ import annotations

from PySide6 import QtWidgets

from ...drawing import PARAMETRIZATIONS
from .items import PARAMETRIZATION_COLOURS

__all__ = ["ThroughPointsPanel", "MODES"]

#: The entries of the mode combo, in order: index 1 is the through-points mode.
MODES = ("Control points", "Through points")

HELP = (
    "<b>Through points</b>: drag a circle (a data point) and the curve is interpolated anew; "
    "click one and Delete removes it; Ctrl+click adds one. The small circles under the t axis are "
    "the data's parameters."
)


def _legend() -> str:
    swatches = ", ".join(
        f"<span style='color: rgb{PARAMETRIZATION_COLOURS[k]}'>&#9472;&#9472; {k}</span>" for k in PARAMETRIZATIONS
    )
    return f"{swatches}; the blue curve is the chosen one"


class ThroughPointsPanel(QtWidgets.QGroupBox):
    """``mode_combo`` (modeCombo), ``parametrization_combo`` (parametrizationCombo),
    ``compare_toggle`` (compareToggle), ``edit_button`` (editControlPointsButton)."""

    def __init__(self, parent=None):
        super().__init__("Curve from points", parent)
        self.setObjectName("throughPointsGroup")
        form = QtWidgets.QFormLayout(self)
        self.mode_combo = QtWidgets.QComboBox()
        self.mode_combo.setObjectName("modeCombo")
        self.mode_combo.addItems(list(MODES))
        self.mode_combo.setToolTip(
            "Control points: shape the curve by its control points. Through points: the curve "
            "interpolates data points that you drag, add and delete"
        )
        form.addRow("Edit", self.mode_combo)
        self.parametrization_combo = QtWidgets.QComboBox()
        self.parametrization_combo.setObjectName("parametrizationCombo")
        self.parametrization_combo.addItems(list(PARAMETRIZATIONS))
        self.parametrization_combo.setCurrentText("centripetal")
        self.parametrization_combo.setToolTip(
            "The parameters u_k of the data points: equal steps (uniform), steps as long as the legs "
            "between the points (chordal), or as their square roots (centripetal: no overshoot on uneven data)"
        )
        form.addRow("Parameters", self.parametrization_combo)
        self.compare_toggle = QtWidgets.QCheckBox("Compare parametrizations")
        self.compare_toggle.setObjectName("compareToggle")
        self.compare_toggle.setToolTip("Also draw, faintly, the curves the other two parametrizations give")
        form.addRow(self.compare_toggle)
        self.legend = QtWidgets.QLabel(_legend())
        self.legend.setObjectName("compareLegend")
        self.legend.setWordWrap(True)
        self.legend.hide()
        form.addRow(self.legend)
        self.edit_button = QtWidgets.QPushButton("Edit control points")
        self.edit_button.setObjectName("editControlPointsButton")
        self.edit_button.setToolTip("Keep this curve and edit its control points (the data points are dropped)")
        form.addRow(self.edit_button)
        self.info = QtWidgets.QLabel()
        self.info.setObjectName("throughPointsInfo")
        self.info.setWordWrap(True)
        self.info.setStyleSheet("color: #444;")
        form.addRow(self.info)
        self.show_mode(False, "centripetal", 0)

    def show_mode(self, through: bool, parametrization: str, m: int) -> None:
        """Show the document's state without emitting the widgets' signals."""
        for widget in (self.mode_combo, self.parametrization_combo):
            widget.blockSignals(True)
        self.mode_combo.setCurrentIndex(int(through))
        self.parametrization_combo.setCurrentText(parametrization)
        for widget in (self.mode_combo, self.parametrization_combo):
            widget.blockSignals(False)
        self.parametrization_combo.setEnabled(through)
        self.compare_toggle.setEnabled(through)
        self.legend.setVisible(through and self.compare_toggle.isChecked())
        self.edit_button.setEnabled(through)
        self.info.setText(f"{m} data points. {HELP}" if through else "")
        self.info.setVisible(through)
