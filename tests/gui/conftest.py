"""Setup of the tests that use Qt: Qt runs offscreen, so that a plain ``pytest`` works
without a screen, and every test gets settings and standard paths of its own (never the
user's). The fixtures ``window`` and ``make_window`` give the real editor window.

Everything of Qt the tests need is here, below ``tests/gui/``: the tests of the core
(``tests/core/``) and of the other layers (``tests/``) run without Qt installed.
"""

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest  # noqa: E402
from PySide6 import QtCore  # noqa: E402

QtCore.QStandardPaths.setTestModeEnabled(True)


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
        from bspline_editor.app.drive import settle

        w = MainWindow(curve)
        qtbot.addWidget(w)
        w.resize(*size)
        w.show()
        qtbot.waitExposed(w)
        settle(w)  # the first layout (docks, axes, plot ranges) is final, as a user's first look sees it
        if active:
            w.activateWindow()
            qtbot.waitActive(w)
        return w

    return make


@pytest.fixture
def window(make_window):
    """The editor window on the page's curve, 1200 x 800."""
    return make_window()


@pytest.fixture
def blend_window(make_window):
    """The editor window, 1300 x 900 and active, on the page's curve made a blending spline of local cubics."""
    from bspline_editor.app.drive import settle

    w = make_window(size=(1300, 900), active=True)
    w.erbs_actions.make_erbs(3)
    settle(w)
    return w
