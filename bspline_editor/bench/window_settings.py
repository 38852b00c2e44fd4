"""The benchmarks' windows keep their settings in a folder of their own.

A window reads the user's settings when it is made (which docks are shown, the window's
layout) and writes them when it closes: a benchmark on the user's settings would time
whatever layout the user left (a hidden dock costs nothing to update) and would leave
its own layout behind for the user.
"""

from __future__ import annotations

import atexit
import shutil
import tempfile

__all__ = ["own_settings"]

_folder: str | None = None


def own_settings() -> None:
    """From now on, in this process, ``QSettings`` of the user scope live in a fresh folder (removed at exit)."""
    global _folder
    if _folder is not None:
        return
    from PySide6 import QtCore

    _folder = tempfile.mkdtemp(prefix="bspline-editor-bench-settings-")
    atexit.register(shutil.rmtree, _folder, True)
    for fmt in (QtCore.QSettings.Format.NativeFormat, QtCore.QSettings.Format.IniFormat):
        QtCore.QSettings.setPath(fmt, QtCore.QSettings.Scope.UserScope, _folder)
