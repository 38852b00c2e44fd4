"""Test setup: Qt runs offscreen so that a plain ``pytest`` works without a screen, and
every test gets settings and standard paths of its own (never the user's)."""

import gc
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest  # noqa: E402
from PySide6 import QtCore  # noqa: E402

QtCore.QStandardPaths.setTestModeEnabled(True)


@pytest.fixture(autouse=True)
def garbage_collected_between_tests():
    """Collect garbage between tests only, never in the middle of a Qt call.

    The windows of earlier tests are garbage in reference cycles; if the
    collector destroys their Qt objects while Qt holds a lock (inside
    ``QObject::disconnect``, say), the destructor waits for that lock forever.
    So the collector runs here, with nothing of Qt on the stack.
    """
    gc.collect()
    gc.disable()
    yield
    gc.enable()
    gc.collect()


@pytest.fixture(autouse=True)
def own_user_settings(tmp_path_factory):
    """QSettings of this test live in a fresh folder (recent files, window layout)."""
    folder = str(tmp_path_factory.mktemp("settings"))
    for fmt in (QtCore.QSettings.Format.NativeFormat, QtCore.QSettings.Format.IniFormat):
        QtCore.QSettings.setPath(fmt, QtCore.QSettings.Scope.UserScope, folder)
    yield


@pytest.fixture
def make_window(qtbot):
    """``make_window(curve=None, size=(1200, 800), active=False)``: the real editor window, shown (offscreen) and
    settled; ``active``: the active window too (key presses go where a user's would, shortcuts work)."""

    def make(curve=None, size=(1200, 800), active=False):
        from bspline_editor.app import MainWindow

        w = MainWindow(curve)
        qtbot.addWidget(w)
        w.resize(*size)
        w.show()
        qtbot.waitExposed(w)
        qtbot.wait(20)  # let the first layout (docks, plot ranges) settle, as a user's first look would
        if active:
            w.activateWindow()
            qtbot.waitActive(w)
        return w

    return make


@pytest.fixture
def window(make_window):
    """The editor window on the page's curve, 1200 x 800."""
    return make_window()
