"""Edit ▸ Offset…: the active curve's offset at a distance, to its left, its right or both, added to the
drawing as new curves in one undo step.

The options are asked in one dialog (:class:`OffsetDialog`: the distance, the side, the tolerance in
drawing units, suggested as 1e-4 of the curve's size); :func:`bspline_editor.core.offset` computes the
curves (within the tolerance of the exact offset, loops trimmed), and the drawing operation
:func:`~bspline_editor.editing.drawing_operations.added` adds each, named after the source ("Curve 1
offset +0.2"; left is a positive distance, right a negative one). A refusal (an offset that leaves
nothing, a bad tolerance) is a message in the status bar and adds nothing. The question goes through a
hook tests replace: :meth:`OffsetAction.ask_offset_options`.
"""

from __future__ import annotations

from typing import NamedTuple

from PySide6 import QtCore, QtWidgets

from ...core import offset
from ...drawing import MAX_NAME, unique_name
from ...editing.drawing_operations import added
from ..files.curve_export import suggested_tolerance
from ..widgets.boxes import ok_cancel_buttons
from ..widgets.menus import add_action
from ..widgets.number_box import NumberBox

__all__ = ["SIDES", "OffsetAction", "OffsetDialog", "OffsetOptions"]

#: The sides the dialog offers, and the signs of the distance they mean.
SIDES = {"left": (1.0,), "right": (-1.0,), "both": (1.0, -1.0)}


class OffsetOptions(NamedTuple):
    """``distance`` (>= 0), ``side`` (a key of :data:`SIDES`), ``tolerance`` (> 0), in drawing units."""

    distance: float
    side: str
    tolerance: float


class OffsetDialog(QtWidgets.QDialog):
    """The distance, the side (left, right or both, of the direction of travel) and the tolerance."""

    def __init__(self, parent, distance: float, tolerance: float):
        super().__init__(parent)
        self.setWindowTitle("Offset")

        def box(name, what, lo, hi, value):
            b = NumberBox()
            b.setObjectName(name)
            b.what = what
            b.setRange(lo, hi)
            b.setValue(value)
            b.setSingleStep(value)
            return b

        self.distance = box("offsetDistance", "Distance", 0.0, 1e9, distance)
        self.tolerance = box("offsetTolerance", "Tolerance", 1e-12, 1e6, tolerance)
        self.side = QtWidgets.QComboBox(objectName="offsetSide")
        self.side.addItems(list(SIDES))
        form = QtWidgets.QFormLayout(self)
        form.addRow("Distance:", self.distance)
        form.addRow("Side (of the direction of travel):", self.side)
        form.addRow("Largest distance from the exact offset:", self.tolerance)
        buttons = ok_cancel_buttons(self)
        form.addRow(buttons)

    def options(self) -> OffsetOptions:
        return OffsetOptions(self.distance.value(), self.side.currentText(), self.tolerance.value())


def offset_name(source: str, distance: float, taken) -> str:
    """``"<source> offset +0.2"`` (the first free one), shortened to fit a name's length."""
    tail = f" offset {distance:+g}"
    return unique_name(source[: MAX_NAME - len(tail) - 4] + tail, taken)


class OffsetAction(QtCore.QObject):
    """Edit ▸ Offset… on ``document``'s active curve; messages go to ``status_bar``."""

    def __init__(self, document, menu: QtWidgets.QMenu, status_bar: QtWidgets.QStatusBar, parent: QtWidgets.QWidget):
        super().__init__(parent)
        self.document = document
        self.status_bar = status_bar
        self.parent_widget = parent
        self.last_options: OffsetOptions | None = None
        self.action = add_action(
            menu, parent, "&Offset…", self.offset_curve, (),
            "Add the active curve's offset at a distance (left, right or both), within a tolerance, loops trimmed",
        )
        self.action.setObjectName("offsetAction")

    # -- hook -------------------------------------------------------------------
    def ask_offset_options(self) -> OffsetOptions | None:
        """The options, asked for (``None``: cancelled); the last ones are suggested again."""
        curve = self.document.curve
        tolerance = suggested_tolerance(curve)
        last = self.last_options
        dialog = OffsetDialog(self.parent_widget, last.distance if last else 100 * tolerance, tolerance)
        if last:
            dialog.side.setCurrentText(last.side)
        if dialog.exec() != QtWidgets.QDialog.DialogCode.Accepted:
            return None
        return dialog.options()

    # -- the action -------------------------------------------------------------
    def offset_curve(self, options: OffsetOptions | None = None) -> bool:
        """Add the active curve's offsets as one undo step; False if cancelled or refused (the status bar says why)."""
        if options is None:
            options = self.ask_offset_options()
            if options is None:
                return False
        self.last_options = options
        document = self.document
        if document.in_gesture:
            document.end_gesture()
        drawing = document.drawing
        source = drawing.curves[drawing.active].name
        if options.side not in SIDES:
            return self._refuse(f"unknown side {options.side!r}: choose left, right or both")
        QtWidgets.QApplication.setOverrideCursor(QtCore.Qt.CursorShape.WaitCursor)
        try:
            new, count = drawing, 0
            for sign in SIDES[options.side]:
                d = sign * options.distance
                for curve in offset(document.curve, d, options.tolerance):
                    new = added(new, curve, offset_name(source, d, new.names))
                    count += 1
        except ValueError as exc:
            return self._refuse(str(exc))
        finally:
            QtWidgets.QApplication.restoreOverrideCursor()
        label = f"Offset {source} by {options.distance:g}"
        document.apply_drawing(new, label)
        plural = "curve" if count == 1 else "curves"
        self.status_bar.showMessage(
            f"{label} ({options.side}): {count} {plural} added, within {options.tolerance:g} of the exact offset", 8000
        )
        return True

    def _refuse(self, message: str) -> bool:
        self.status_bar.showMessage(f"Cannot offset: {message}", 8000)
        return False
