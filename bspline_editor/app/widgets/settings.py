"""The user's settings store, and a throwaway one for windows that only draw a picture."""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile

from PySide6 import QtCore

__all__ = ["default_settings", "throwaway_settings"]


def default_settings() -> QtCore.QSettings:
    """The user's ``bspline-editor`` settings (recent files, window layout)."""
    return QtCore.QSettings("bspline-editor", "bspline-editor")


def throwaway_settings() -> QtCore.QSettings:
    """Settings of a fresh folder, removed when the program exits: for a window that renders a picture
    (``--render``, ``--export OUT.png``, the guide's pictures), which must neither read the user's window
    layout (the picture would depend on it) nor add to their recent files."""
    folder = tempfile.mkdtemp(prefix="bspline-editor-settings-")
    atexit.register(shutil.rmtree, folder, True)
    return QtCore.QSettings(os.path.join(folder, "settings.ini"), QtCore.QSettings.Format.IniFormat)
