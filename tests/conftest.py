"""Test setup of every test, Qt-free: the tests run in a shuffled order, and those that
use Qt are marked ``gui``.

The tests live in three folders: ``tests/core/`` the core (numpy, no Qt), ``tests/gui/``
everything that uses Qt (its setup, offscreen, is ``tests/gui/conftest.py``), and
``tests/`` itself the other layers (files, the document, editing) and the checks of
the docs and the package. Only ``tests/gui/`` needs Qt installed.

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
import tempfile
import time

import pytest

# The program run as a command by some tests (a child process) keeps its settings, as Qt does on
# Linux, under XDG_CONFIG_HOME: a folder of this run, never the developer's own ~/.config.
os.environ["XDG_CONFIG_HOME"] = tempfile.mkdtemp(prefix="bspline-editor-test-config-")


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
    So the collector runs here, with nothing of Qt on the stack. It is here rather than
    in ``tests/gui/`` because a window's garbage outlives its test: any later test,
    of any folder, may be the one that collects it. (It needs no Qt itself.)
    """
    gc.collect()
    gc.disable()
    yield
    gc.enable()
    gc.collect()
