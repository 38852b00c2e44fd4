"""One way to put an action in a menu, shared by the File and Edit menus."""

from __future__ import annotations

from PySide6 import QtGui

__all__ = ["add_action"]


def add_action(menu, parent, text: str, slot, shortcuts=(), tip: str = "") -> QtGui.QAction:
    """A ``QAction`` named ``text`` in ``menu`` that calls ``slot()``, with its shortcuts and tooltip."""
    act = QtGui.QAction(text, parent)
    if shortcuts:
        act.setShortcuts(list(shortcuts))
    if tip:
        act.setToolTip(tip)
        act.setStatusTip(tip)
    act.triggered.connect(lambda checked=False: slot())
    menu.addAction(act)
    return act
