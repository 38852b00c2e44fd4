"""The user's settings store."""

from __future__ import annotations

from PySide6 import QtCore

__all__ = ["default_settings"]


def default_settings() -> QtCore.QSettings:
    """The user's ``bspline-editor`` settings (recent files, window layout)."""
    return QtCore.QSettings("bspline-editor", "bspline-editor")
