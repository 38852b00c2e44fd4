"""A spin box for a real number that reads typed text by the tables' rule.

Qt's ``QDoubleSpinBox`` reads typed text by the locale: under an English
locale ``1,5`` is 15 (the comma a thousands separator), under a German one
``2.5`` is 25, without a word; and it rounds to a fixed number of decimals, so
``1.23456`` cannot be typed into a box of 4. :class:`NumberBox` reads typed text
with :func:`bspline_editor.typed_numbers.parse_number`, the rule of the
points and knots tables: a comma or a dot for the decimal point, whatever the
locale, a number with both refused, every digit kept. It shows its value as the
tables do (:func:`~bspline_editor.editing.typed_values.number_text`, 12
significant digits, a dot) and keeps the exact value while that text is not
typed over.

Text that is no number, or a number outside the box's range, may be typed; on
Enter (or when the focus leaves the box) it is refused: the box shows its value
again, ``refused(reason)`` is emitted and the window's status bar says
``"<what> refused: <reason>"`` (a box outside a main window shows it in a tool tip).
"""

from __future__ import annotations

from PySide6 import QtCore, QtGui, QtWidgets

from ...typed_numbers import number_text, parse_number

__all__ = ["FULL_DECIMALS", "NumberBox"]

#: Qt rounds a double spin box's value to this many decimals: its largest, which keeps every double.
FULL_DECIMALS = 323
REFUSAL_MS = 8000
_V = QtGui.QValidator.State


class NumberBox(QtWidgets.QDoubleSpinBox):
    """A ``QDoubleSpinBox`` that reads typed numbers by the tables' rule, in full precision.

    ``what`` names the value in a refusal (``"Grid spacing"``); ``refused(reason)`` is
    emitted when a typed text is refused. The arrows and Page Up/Down step by
    ``singleStep`` (the result kept to 12 significant digits: 0.25 + 0.05 is 0.3,
    not 0.30000000000000004).
    """

    refused = QtCore.Signal(str)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.what = "Value"
        self.setDecimals(FULL_DECIMALS)

    # -- the rule -------------------------------------------------------------
    def problem(self, text: str) -> str | None:
        """Why ``text`` cannot be this box's value, or ``None`` (a subclass words it for its value)."""
        if self._special(text):
            return None
        if not text.strip():
            return "nothing typed: type a number"
        try:
            value = parse_number(text)
        except ValueError as exc:
            return str(exc)
        lo, hi = self.minimum(), self.maximum()
        if not lo <= value <= hi:
            return f"{number_text(value)} is outside {number_text(lo)} .. {number_text(hi)}"
        return None

    # -- Qt's text <-> value ----------------------------------------------------
    def textFromValue(self, value: float) -> str:
        return number_text(value)

    def valueFromText(self, text: str) -> float:
        if self._special(text):
            return self.minimum()
        if text == self.textFromValue(self.value()):
            return self.value()  # the text shown, not typed over: the exact value stays
        try:
            return parse_number(text)
        except ValueError:  # (Qt asks only after validate() said Acceptable)
            return self.value()

    def validate(self, text: str, pos: int):
        # never Invalid: any text may be typed, and Enter refuses it with the reason
        return (_V.Acceptable if self.problem(text) is None else _V.Intermediate), text, pos

    def fixup(self, text: str) -> str:
        problem = self.problem(text)
        if problem is not None:  # Enter or the focus leaving on text that is refused: the value is shown again
            self.refused.emit(problem)
            self.show_refusal(problem)
        return text

    def stepBy(self, steps: int) -> None:
        text = self.lineEdit().displayText()
        base = self.value()
        if text != self.textFromValue(base) and not self._special(text):  # typed, not yet applied: step from it
            problem = self.problem(text)
            if problem is not None:
                self.fixup(text)
                self.setValue(base)  # (the text goes back)
                return
            base = parse_number(text)
        value = float(number_text(base + steps * self.singleStep()))
        self.setValue(min(max(value, self.minimum()), self.maximum()))
        self.selectAll()

    # -- internals --------------------------------------------------------------
    def show_refusal(self, problem: str) -> None:
        """The reason in the window's status bar (in a tool tip by the box outside a main window)."""
        message = f"{self.what} refused: {problem}"
        window = self.window()
        if isinstance(window, QtWidgets.QMainWindow):
            window.statusBar().showMessage(message, REFUSAL_MS)
        else:
            QtWidgets.QToolTip.showText(self.mapToGlobal(QtCore.QPoint(0, self.height())), message, self)

    def _special(self, text: str) -> bool:
        special = self.specialValueText()
        return bool(special) and text == special
