"""The window's size and layout: fit the screen at first, restore the last geometry and docks after.

The first time, the window opens at 1400 x 900 or less: never larger than the
screen's available geometry (a 1366 x 768 laptop included), centred on it.
On close it stores its geometry and dock layout (``saveGeometry``,
``saveState``) in the user's settings, and the next start restores them, still
clamped to the screen it opens on.
"""

from __future__ import annotations

from PySide6 import QtCore, QtGui, QtWidgets

from ..widgets.settings import default_settings

__all__ = ["WindowState", "fitted_size", "PREFERRED_SIZE"]

PREFERRED_SIZE = (1400, 900)
GEOMETRY_KEY = "window/geometry"
STATE_KEY = "window/state"


def fitted_size(available: QtCore.QRect, preferred=PREFERRED_SIZE) -> QtCore.QSize:
    """``preferred`` shrunk to fit ``available`` (less a margin for the window frame)."""
    width = min(preferred[0], max(640, available.width() - 16))
    height = min(preferred[1], max(480, available.height() - 48))
    return QtCore.QSize(width, height)


class WindowState:
    """Restores and saves ``window``'s geometry and dock layout in ``settings``."""

    def __init__(self, window: QtWidgets.QMainWindow, settings: QtCore.QSettings | None = None):
        self.window = window
        self.settings = settings if settings is not None else default_settings()

    def _available(self) -> QtCore.QRect:
        screen = self.window.screen() or QtGui.QGuiApplication.primaryScreen()
        return screen.availableGeometry() if screen is not None else QtCore.QRect(0, 0, *PREFERRED_SIZE)

    def restore(self) -> bool:
        """Restore the saved geometry and docks (True), or size the window to fit the screen (False)."""
        geometry = self.settings.value(GEOMETRY_KEY)
        state = self.settings.value(STATE_KEY)
        restored = isinstance(geometry, (QtCore.QByteArray, bytes)) and self.window.restoreGeometry(geometry)
        if isinstance(state, (QtCore.QByteArray, bytes)):
            self.window.restoreState(state)
        available = self._available()
        if not restored:
            size = fitted_size(available)
            self.window.resize(size)
            frame = QtCore.QRect(QtCore.QPoint(0, 0), size)
            frame.moveCenter(available.center())
            self.window.move(frame.topLeft())
        else:
            size = self.window.size().boundedTo(fitted_size(available, (available.width(), available.height())))
            if size != self.window.size():
                self.window.resize(size)
        return bool(restored)

    def save(self) -> None:
        """Store the geometry and docks for the next start."""
        self.settings.setValue(GEOMETRY_KEY, self.window.saveGeometry())
        self.settings.setValue(STATE_KEY, self.window.saveState())
        self.settings.sync()
