"""Edit ▸ Deviation from… through the menu action, the curve picker hook replaced: the lines at the largest
and smallest distance and the numbers, against the core's deviation, kept live while either curve is
edited (a real drag), until turned off."""

import numpy as np
import pytest
from PySide6 import QtCore, QtWidgets

from bspline_editor.app.drive import drag, settle, viewport_point
from bspline_editor.core import Curve, deviation
from bspline_editor.drawing import CurveEntry, Drawing


@pytest.fixture
def two_curves(make_window):
    a = Curve([[0, 0], [1, 2], [2, -1], [3, 1.5], [4, 0]], 3)
    b = Curve([[0, -1], [1.5, -0.5], [2.5, -1.5], [4, -1]], 3)
    w = make_window(size=(1300, 900))
    w.document.replace(Drawing(curves=[CurveEntry(a, "A"), CurveEntry(b, "B")], active=0))
    w.curve_view.fit()
    settle(w)
    return w


def menu_action(window):
    (action,) = [a for a in window.edit_menu.actions() if a.objectName() == "deviationAction"]
    return action


def shown_matches(view, a, b):
    """The result shown is the core's for ``a`` and ``b``, and the lines join the points it names."""
    result = view.result
    if result is None:
        return False
    expected = deviation(a, b)
    if not (np.isclose(result.largest, expected.largest, rtol=1e-12) and np.isclose(result.smallest, expected.smallest, rtol=1e-12, atol=1e-12)):
        return False
    for k, (t_a, t_b) in enumerate((result.largest_at, result.smallest_at)):
        x, y = view.lines.line(k)
        p, q = a.evaluate(np.array([t_a]))[0], b.evaluate(np.array([t_b]))[0]
        if not np.allclose([x, y], [[p[0], q[0]], [p[1], q[1]]]):
            return False
    return True


def test_the_menu_action_shows_the_deviation_and_keeps_it_live_until_turned_off(two_curves, qtbot):
    w = two_curves
    view = w.deviation_view
    asked = []
    view.pick_curve = lambda names, active: asked.append((list(names), active)) or 1
    action = menu_action(w)
    action.trigger()
    assert asked == [(["A", "B"], 0)] and action.isChecked()
    a, b = (entry.curve for entry in w.document.drawing.curves)
    qtbot.waitUntil(lambda: shown_matches(view, a, b))
    assert view.lines.isVisible()
    assert f"{view.result.largest:.6g}" in w.statusBar().currentMessage() and "largest" in view.text
    # a real drag of the active curve: the deviation follows
    start = viewport_point(w.curve_plot, w.curve_view.point_scene_position(2))
    drag(w.curve_plot, start, start + QtCore.QPoint(0, 60), steps=4)
    moved = w.document.curve
    assert moved is not a
    qtbot.waitUntil(lambda: shown_matches(view, moved, b))
    # the other curve edited (made active first): still the same pair, A from B
    w.document.activate_curve(1)
    w.document.move_curve(1, 0.0, -0.5)
    b2 = w.document.drawing.curves[1].curve
    qtbot.waitUntil(lambda: shown_matches(view, moved, b2))
    assert "of A from B" in view.text
    action.trigger()  # off
    assert not action.isChecked() and view.pair is None and not view.lines.isVisible()
    w.document.move_curve(1, 0.0, -0.5)
    assert view.result is None


def test_a_cancelled_pick_or_a_lone_curve_leaves_it_off_and_a_deleted_curve_turns_it_off(two_curves, qtbot):
    w = two_curves
    view = w.deviation_view
    action = menu_action(w)
    view.pick_curve = lambda names, active: None
    action.trigger()
    assert not action.isChecked() and view.pair is None
    view.pick_curve = lambda names, active: 1
    action.trigger()
    qtbot.waitUntil(lambda: view.result is not None)
    w.document.delete_curve(1)
    assert not action.isChecked() and view.pair is None and not view.lines.isVisible()
    assert "gone" in w.statusBar().currentMessage()
    action.trigger()  # one curve left
    assert not action.isChecked() and "second curve" in w.statusBar().currentMessage()


def test_the_default_picker_lists_the_other_curves(two_curves, qtbot):
    from modal import when_shown

    w = two_curves
    seen = []

    def answer(dialog):
        seen.append(dialog.comboBoxItems())
        dialog.setTextValue("B")
        dialog.accept()

    shown = when_shown(QtWidgets.QInputDialog, answer)
    assert w.deviation_view.ask_curve(["A", "B"], 0) == 1
    shown.check()
    assert seen == [["B"]]


def test_during_a_drag_one_search_runs_at_a_time_and_each_answer_is_drawn(two_curves, qtbot, monkeypatch):
    import threading

    import bspline_editor.app.edit.deviation_view as deviation_view

    w = two_curves
    view = w.deviation_view
    view.pick_curve = lambda names, active: 1
    gate, started, running, most = threading.Event(), [], [0], [0]
    lock = threading.Lock()

    def slow(a, b):  # a search slower than the drag's moves: it waits for the gate
        with lock:
            started.append(a)
            running[0] += 1
            most[0] = max(most[0], running[0])
        gate.wait(30)
        with lock:
            running[0] -= 1
        return deviation(a, b)

    monkeypatch.setattr(deviation_view, "deviation", slow)
    answers = []
    view.worker.ready.connect(lambda payload, error: answers.append(payload[1]))
    menu_action(w).trigger()
    qtbot.waitUntil(lambda: len(started) == 1)
    start = viewport_point(w.curve_plot, w.curve_view.point_scene_position(2))
    drag(w.curve_plot, start, start + QtCore.QPoint(0, 60), steps=5)
    assert len(started) == 1 and view.result is None  # the first search still runs; the drag's edits wait as one
    gate.set()
    first = started[0]
    # the first answer is drawn although the curve has moved on, then the latest one's
    a, b = (entry.curve for entry in w.document.drawing.curves)
    qtbot.waitUntil(lambda: shown_matches(view, a, b))
    assert answers == [first, a] and started == [first, a] and most[0] == 1
