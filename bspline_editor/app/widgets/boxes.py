"""Small widget factories shared by the side menu, the docks and the dialogs.

Spin boxes apply a typed number once, on Enter or when the box loses focus,
not at every keystroke (typing ``10`` must not apply ``1`` on the way); the
arrows and the wheel (over a box with the focus) still apply at once. That is Qt's ``keyboardTracking``
switched off, in one place for every spin box of the editor.

A floating-point box is a :class:`~.number_box.NumberBox`: it reads typed
numbers by the tables' rule (a comma or a dot for the decimal point, under any
locale, full precision) and says why it refuses a text.

The wheel changes a spin box, a combo box or a slider only while it has the
keyboard focus (:func:`guard_wheel`): turning the wheel to scroll the side menu
must not change the degree, a weight or the grid spacing that passes under the
pointer on the way. Without the focus the box ignores the wheel event, so Qt
hands it on to the box's parents and the side menu's scroll area scrolls.
"""

from __future__ import annotations

from PySide6 import QtCore, QtWidgets

from .number_box import NumberBox

__all__ = ["NumberBox", "double_spin_box", "guard_wheel", "guard_wheel_within", "ok_cancel_buttons", "spin_box"]

#: The widgets whose value the wheel changes (a scroll bar is a slider too, but scrolling is its job).
WHEEL_VALUE_WIDGETS = (QtWidgets.QAbstractSpinBox, QtWidgets.QComboBox, QtWidgets.QAbstractSlider)


class _WheelGuard(QtCore.QObject):
    """Event filter: a wheel event on a box without the focus is ignored, so it goes on to the box's parents."""

    def eventFilter(self, watched, event) -> bool:
        if event.type() != QtCore.QEvent.Type.Wheel or not isinstance(watched, QtWidgets.QWidget) or watched.hasFocus():
            return False
        event.ignore()  # (Qt passes an ignored wheel event on to the parent: the scroll area scrolls)
        return True


_GUARD: _WheelGuard | None = None


def guard_wheel(widget: QtWidgets.QWidget) -> QtWidgets.QWidget:
    """Let the wheel change ``widget``'s value only while it has the keyboard focus; returns ``widget``.

    The focus comes from a click or the Tab key (``Qt.StrongFocus``), never from the wheel itself.
    """
    global _GUARD
    if _GUARD is None:
        _GUARD = _WheelGuard()
    widget.setFocusPolicy(QtCore.Qt.FocusPolicy.StrongFocus)
    widget.removeEventFilter(_GUARD)  # (installed once however often it is guarded)
    widget.installEventFilter(_GUARD)
    return widget


def guard_wheel_within(container: QtWidgets.QWidget) -> None:
    """:func:`guard_wheel` every spin box, combo box and slider inside ``container`` (not its scroll bars)."""
    for widget in container.findChildren(QtWidgets.QWidget):
        if isinstance(widget, WHEEL_VALUE_WIDGETS) and not isinstance(widget, QtWidgets.QScrollBar):
            guard_wheel(widget)


def spin_box(name: str, minimum: int, maximum: int, tip: str = "") -> QtWidgets.QSpinBox:
    """An integer spin box named ``name`` (its object name, for scripts and tests)."""
    box = QtWidgets.QSpinBox()
    box.setObjectName(name)
    box.setRange(minimum, maximum)
    box.setKeyboardTracking(False)
    if tip:
        box.setToolTip(tip)
    return guard_wheel(box)


def double_spin_box(
    name: str, minimum: float, maximum: float, step: float = 0.1, tip: str = "", what: str = "", kind=NumberBox
) -> NumberBox:
    """A box for a real number named ``name`` (``kind``: a :class:`NumberBox` subclass to make).

    ``what`` names the value in a refusal (``"Grid spacing refused: 'abc' is not a number"``).
    """
    box = kind()
    box.setObjectName(name)
    box.setRange(minimum, maximum)
    box.setSingleStep(step)
    box.setKeyboardTracking(False)
    box.what = what or box.what
    if tip:
        box.setToolTip(tip)
    return guard_wheel(box)


def ok_cancel_buttons(dialog: QtWidgets.QDialog) -> QtWidgets.QDialogButtonBox:
    """A dialog's OK and Cancel buttons (in the platform's order), wired to its ``accept`` and ``reject``."""
    standard = QtWidgets.QDialogButtonBox.StandardButton
    buttons = QtWidgets.QDialogButtonBox(standard.Ok | standard.Cancel)
    buttons.accepted.connect(dialog.accept)
    buttons.rejected.connect(dialog.reject)
    return buttons
