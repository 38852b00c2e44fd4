"""The Import points dialog: how to fit the points read, with the fit's measured errors shown live.

The dialog offers interpolation, or a least-squares approximation by a number
of control points or to a tolerance, with the degree, the parametrization and
open or closed, and shows the fit's measured ``max_error`` and ``rms_error`` as
the options change (:func:`bspline_editor.editing.imported.import_fit` fits).

Few points (under :data:`BACKGROUND_POINTS`) are fitted at once, on the GUI
thread: it takes milliseconds. More are fitted in the background
(:class:`.fit_worker.FitWorker`): the dialog opens at once and says
"fitting…" with OK disabled until the fit of the current options is there; a
change of options supersedes a fit still running (only the latest is shown).

Many points (from :data:`LARGE_POINTS` on) are proposed a least-squares
approximation by :data:`LARGE_CONTROL` control points rather than an
interpolation, and the dialog says why: a curve through 10^6 points has 10^6
control points, nobody edits that by hand, and every view of it is slow.
Interpolation stays one choice away.
"""

from __future__ import annotations

import os

import numpy as np
from PySide6 import QtWidgets

from ...drawing import PARAMETRIZATIONS
from ...editing.imported import IMPORT_METHODS, ImportChoice, fit_problem, import_fit
from ...editing.through_points import data_size
from ..widgets.boxes import double_spin_box, ok_cancel_buttons, spin_box
from .fit_worker import FitWorker

__all__ = ["BACKGROUND_POINTS", "LARGE_CONTROL", "LARGE_POINTS", "ImportPointsDialog", "format_error"]

METHOD_TEXTS = ("Interpolate (through every point)", "Approximate: number of control points", "Approximate: tolerance")
#: From this many points on the dialog fits in a worker thread (fewer fit in milliseconds).
BACKGROUND_POINTS = 20_000
#: From this many points on the dialog proposes an approximation by :data:`LARGE_CONTROL` control points.
LARGE_POINTS = 20_000
#: The number of control points proposed for many points: enough for a detailed shape, few enough to edit.
LARGE_CONTROL = 500
FITTING_TEXT = "fitting…"


class ImportPointsDialog(QtWidgets.QDialog):
    """How to fit ``points`` (``(m, 2)``), with the errors of the fit shown live.

    ``fit`` is the current fit (``None`` while it is being computed, ``fitting``
    True, or while the options cannot be fitted: ``problem`` says why, naming the
    file's ``lines`` of equal points); OK is enabled only with a fit. :meth:`choice`
    gives the options. ``background`` says whether fits run in the worker thread
    (``worker``); by default from :data:`BACKGROUND_POINTS` points on.
    """

    def __init__(self, points, name: str = "points", parent=None, lines=None, background: bool | None = None):
        super().__init__(parent)
        self.setWindowTitle("Import points")
        self.points = np.asarray(points, dtype=float)
        self.lines = lines  # the file's line of each point, or None
        self.fit = None
        self.problem: str | None = None
        m = len(self.points)
        self.background = m >= BACKGROUND_POINTS if background is None else bool(background)
        self.worker = FitWorker(self)
        self.worker.ready.connect(self._show_fit)
        large = m >= LARGE_POINTS
        form = QtWidgets.QFormLayout(self)
        form.addRow(QtWidgets.QLabel(f"{m} points from {os.path.basename(name)}"))
        self.method_combo = QtWidgets.QComboBox()
        self.method_combo.setObjectName("importMethodCombo")
        self.method_combo.addItems(list(METHOD_TEXTS))
        form.addRow("Curve", self.method_combo)
        self.n_control_spin = spin_box("importControlSpin", 2, max(2, m), "Number of control points of the approximation")
        self.n_control_spin.setValue(min(m, LARGE_CONTROL) if large else max(2, min(m, max(4, m // 4))))
        form.addRow("Control points", self.n_control_spin)
        size = data_size(self.points)
        self.tolerance_spin = double_spin_box(
            "importToleranceSpin", 1e-6, 1e12, step=size * 1e-3, what="Tolerance",
            tip="The largest distance allowed between a data point and the curve (in the data's units)",
        )  # fmt: skip
        self.tolerance_spin.setValue(float(f"{size * 1e-3:.2g}"))
        form.addRow("Tolerance", self.tolerance_spin)
        self.degree_spin = spin_box("importDegreeSpin", 1, max(1, min(m - 1, 9)), "Polynomial degree d")
        self.degree_spin.setValue(min(3, max(1, m - 1)))
        form.addRow("Degree d", self.degree_spin)
        self.parametrization_combo = QtWidgets.QComboBox()
        self.parametrization_combo.setObjectName("importParametrizationCombo")
        self.parametrization_combo.addItems(list(PARAMETRIZATIONS))
        self.parametrization_combo.setCurrentText("centripetal")
        form.addRow("Parameters", self.parametrization_combo)
        self.closed_toggle = QtWidgets.QCheckBox("Closed")
        self.closed_toggle.setObjectName("importClosedToggle")
        self.closed_toggle.setChecked(m > 2 and bool(np.array_equal(self.points[0], self.points[-1])))
        form.addRow("", self.closed_toggle)
        self.large_note = QtWidgets.QLabel()
        self.large_note.setObjectName("largeDataNote")
        self.large_note.setWordWrap(True)
        if large:
            self.method_combo.setCurrentIndex(IMPORT_METHODS.index("count"))
            self.large_note.setText(
                f"Many points: proposed is a least-squares approximation by {self.n_control_spin.value()} control "
                f"points. An interpolation would give a curve of {m} control points, too many to edit by hand."
            )
            form.addRow(self.large_note)
        self.max_error_label = QtWidgets.QLabel()
        self.max_error_label.setObjectName("maxErrorLabel")
        self.rms_error_label = QtWidgets.QLabel()
        self.rms_error_label.setObjectName("rmsErrorLabel")
        self.message_label = QtWidgets.QLabel()
        self.message_label.setObjectName("fitMessageLabel")
        self.message_label.setWordWrap(True)
        form.addRow("max error", self.max_error_label)
        form.addRow("rms error", self.rms_error_label)
        form.addRow(self.message_label)
        buttons = ok_cancel_buttons(self)
        self.ok_button = buttons.button(QtWidgets.QDialogButtonBox.StandardButton.Ok)
        form.addRow(buttons)
        for signal in (
            self.method_combo.currentIndexChanged,
            self.n_control_spin.valueChanged,
            self.tolerance_spin.valueChanged,
            self.degree_spin.valueChanged,
            self.parametrization_combo.currentIndexChanged,
            self.closed_toggle.toggled,
        ):
            signal.connect(self.update_fit)
        self.finished.connect(lambda result: self.worker.cancel())  # OK, Cancel or closed: a late fit is dropped
        self.update_fit()

    @property
    def fitting(self) -> bool:
        """True while the fit of the current options is being computed in the background."""
        return self.worker.busy

    def choice(self) -> ImportChoice:
        method = IMPORT_METHODS[self.method_combo.currentIndex()]
        return ImportChoice(
            method,
            self.degree_spin.value(),
            self.parametrization_combo.currentText(),
            self.closed_toggle.isChecked(),
            n_control=self.n_control_spin.value() if method == "count" else None,
            tolerance=self.tolerance_spin.value() if method == "tolerance" else None,
        )

    def update_fit(self, *args) -> None:
        """Fit with the current options and show the measured errors (or what is wrong); in the background
        the dialog says "fitting…" until the fit is there."""
        choice = self.choice()
        self.n_control_spin.setEnabled(choice.method == "count")
        self.tolerance_spin.setEnabled(choice.method == "tolerance")
        if self.background:
            self.fit, self.problem = None, None
            for label in (self.max_error_label, self.rms_error_label):
                label.setText("…")
            self.message_label.setText(FITTING_TEXT)
            self.ok_button.setEnabled(False)
            self.worker.request(self.points, choice)
            return
        try:
            fit, error = import_fit(self.points, choice), None
        except ValueError as exc:
            fit, error = None, exc
        self._show_fit(fit, error)

    def _show_fit(self, fit, error) -> None:
        """Show ``fit`` (the current options' fit) or, without one, why ``error`` says it cannot be."""
        self.fit = fit
        self.problem = None if fit is not None else fit_problem(error, self.lines) if isinstance(error, ValueError) else str(error)
        self.max_error_label.setText(format_error(fit.max_error) if fit else "–")
        self.rms_error_label.setText(format_error(fit.rms_error) if fit else "–")
        self.message_label.setText(fit.message if fit else f"Cannot fit: {self.problem}")
        self.ok_button.setEnabled(fit is not None)


def format_error(value: float) -> str:
    """An error as the dialog shows it: four significant digits."""
    return f"{value:.4g}"
