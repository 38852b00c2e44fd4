"""Test setup: Qt runs offscreen so that a plain ``pytest`` works without a screen,
every test gets settings and standard paths of its own (never the user's), and the
tests run in a shuffled order.

The order is shuffled so that a test which passes only after another one (a
window left in some state, a layout that happens to have settled) is found: the
modules in a random order, and the tests of each module in a random order. The
seed is printed in the report's header; ``BSPLINE_TEST_ORDER=SEED`` repeats an
order, ``BSPLINE_TEST_ORDER=file`` keeps the files' own order. Tests that use
Qt (those that take ``qtbot``) are marked ``gui``, so ``pytest -m gui`` runs only
them (CI runs them a second time, in another order, beside a busy core).
"""

import gc
import os
import random
import time

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest  # noqa: E402
from PySide6 import QtCore  # noqa: E402

QtCore.QStandardPaths.setTestModeEnabled(True)


def _order_seed(config) -> int | None:
    chosen = os.environ.get("BSPLINE_TEST_ORDER", "").strip()
    if chosen == "file":
        return None
    if chosen:
        return int(chosen)
    if not hasattr(config, "_bspline_order_seed"):
        config._bspline_order_seed = int(time.time() * 1000) % 1_000_000
    return config._bspline_order_seed


def pytest_report_header(config):
    seed = _order_seed(config)
    return "test order: files' own" if seed is None else f"test order: shuffled, BSPLINE_TEST_ORDER={seed} repeats it"


def pytest_collection_modifyitems(config, items):
    for item in items:
        if "qtbot" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.gui)
    seed = _order_seed(config)
    if seed is None:
        return
    rng = random.Random(seed)
    modules: dict = {}
    for item in items:
        modules.setdefault(item.nodeid.split("::")[0], []).append(item)
    groups = list(modules.values())
    rng.shuffle(groups)
    for group in groups:
        rng.shuffle(group)
    items[:] = [item for group in groups for item in group]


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
