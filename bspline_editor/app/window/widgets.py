"""Small widget factories shared by the side menu, the docks and the dialogs.

Spin boxes apply a typed number once, on Enter or when the box loses focus,
not at every keystroke (typing ``10`` must not apply ``1`` on the way); the
arrows and the wheel still apply at once. That is Qt's ``keyboardTracking``
switched off, in one place for every spin box of the editor.
"""

from __future__ import annotations

from PySide6 import QtWidgets

__all__ = ["double_spin_box", "spin_box"]


def spin_box(name: str, minimum: int, maximum: int, tip: str = "") -> QtWidgets.QSpinBox:
    """An integer spin box named ``name`` (its object name, for scripts and tests)."""
    box = QtWidgets.QSpinBox()
    box.setObjectName(name)
    box.setRange(minimum, maximum)
    box.setKeyboardTracking(False)
    if tip:
        box.setToolTip(tip)
    return box


def double_spin_box(
    name: str, minimum: float, maximum: float, decimals: int = 4, step: float = 0.1, tip: str = "", kind=QtWidgets.QDoubleSpinBox
) -> QtWidgets.QDoubleSpinBox:
    """A floating-point spin box named ``name``, ``decimals`` digits after the point (``kind``: a subclass to make)."""
    box = kind()
    box.setObjectName(name)
    box.setDecimals(decimals)
    box.setRange(minimum, maximum)
    box.setSingleStep(step)
    box.setKeyboardTracking(False)
    if tip:
        box.setToolTip(tip)
    return box
