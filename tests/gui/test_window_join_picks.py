"""Picking on the curve plot with real mouse events: while the Join… dialog is open the end nearest the mouse
is ringed and a click picks it (OK joins the picked ends, Undo restores); Edit ▸ Split at… splits the active
curve at the t nearest a click (checked against a brute-force search over 10^4 samples), Esc cancels it."""

import numpy as np
import pytest
from PySide6 import QtCore, QtWidgets

from bspline_editor.app.drive import click, move, pause, press, release, settle
from bspline_editor.app.edit.join_dialogs import JoinDialog
from bspline_editor.core import continuity
from modal import when_shown
from test_editing_joins import same_bits
from test_window_joins import action, message, second_curve


@pytest.fixture
def two(make_window):
    """The window on the page's curve (active) and a cubic 0.3 right of its end, both in view."""
    w = make_window(size=(1300, 850))
    w.document.add_curve(second_curve(0.3))
    w.document.activate_curve(0)
    points = np.concatenate([entry.curve.points for entry in w.document.drawing.curves])
    (x0, y0), (x1, y1) = points.min(axis=0), points.max(axis=0)
    w.curve_view.view_box.setRange(xRange=(x0, x1), yRange=(y0, y1), padding=0.05)
    settle(w)
    return w


def pixel_of(window, xy, offset=(0, 0)) -> QtCore.QPoint:
    box = window.curve_view.view_box
    p = window.curve_plot.mapFromScene(box.mapViewToScene(QtCore.QPointF(float(xy[0]), float(xy[1]))))
    return p + QtCore.QPoint(*offset)


def closing(answer):
    """``answer`` that closes the dialog even when it fails (the test then fails instead of waiting for ever)."""

    def run(dialog):
        try:
            answer(dialog)
        finally:
            if dialog.isVisible():
                dialog.reject()

    return run


def end_point(window, index, end) -> np.ndarray:
    curve = window.document.drawing.curves[index].curve
    return curve.evaluate(np.array([curve.domain[0 if end == "start" else 1]]))[0]


def test_hover_rings_an_end_a_click_picks_it_and_ok_joins_the_picked_ends(two, qtbot):
    doc = two.document
    before = doc.drawing
    picker = two.join_actions.picker
    seen = {}

    def answer(dialog):
        far = end_point(two, 1, "end")  # the other curve's far end, not the default pick
        seen["default"] = dialog.choice()
        move(two.curve_plot, pixel_of(two, far, (30, 30)))
        qtbot.waitUntil(lambda: picker.active)
        seen["away"] = picker.ring.isVisible()
        move(two.curve_plot, pixel_of(two, far, (3, -2)))  # a few pixels from it
        qtbot.waitUntil(lambda: picker.ring.isVisible())
        seen["hovered"] = picker.hovered
        x, y = picker.ring.getData()
        seen["ring"] = (float(x[0]), float(y[0]))
        preview = np.array(two.join_actions.preview.xData)
        click(two.curve_plot, pixel_of(two, far, (3, -2)))
        qtbot.waitUntil(lambda: dialog.choice().other_end == "end")
        seen["choice"] = dialog.choice()
        seen["preview_changed"] = not np.array_equal(preview, two.join_actions.preview.xData)
        seen["message"] = message(two)
        dialog.accept()

    shown = when_shown(JoinDialog, closing(answer))
    action(two, "joinAction").trigger()
    shown.check()
    assert seen["default"].other_end == "start" and seen["away"] is False
    assert seen["hovered"] == (1, "end") and np.allclose(seen["ring"], end_point(two, 1, "end"))
    assert seen["choice"].other == 1 and seen["choice"].active_end == "end" and seen["choice"].other_end == "end"
    assert seen["preview_changed"] and seen["message"] == "Picked the end of Curve 2"
    assert not picker.active and not picker.ring.isVisible()  # gone with the dialog
    d = doc.drawing
    assert d.curves[1] is before.curves[1]  # the other curve stayed
    assert continuity(d.curves[0].curve, "end", d.curves[1].curve, "end").level >= 2
    assert doc.undo_label() == "Join Curve 1 to Curve 2 (G2)"
    two.edit_actions.undo_action.trigger()
    assert same_bits(doc.drawing, before)


def test_a_click_on_the_active_curves_end_picks_it_without_dragging_its_point(two, qtbot):
    doc = two.document
    before = doc.drawing
    seen = {}

    def answer(dialog):
        start = end_point(two, 0, "start")  # a control point lies there too
        qtbot.waitUntil(lambda: two.join_actions.picker.active)
        press(two.curve_plot, pixel_of(two, start, (-5, -1)))  # a hand's click moves a little: 12 px here,
        pause()  # more than the plot's drag threshold, yet press and release both within the pick radius
        for dx in (-2, 2, 6):
            move(two.curve_plot, pixel_of(two, start, (dx, 1)))
            pause()
        release(two.curve_plot, pixel_of(two, start, (6, 1)))
        qtbot.waitUntil(lambda: dialog.choice().active_end == "start")
        seen["drawing"] = doc.drawing
        click(two.curve_plot, pixel_of(two, middle(two)))  # far from every end: nothing picked
        seen["miss"] = message(two)
        seen["choice"] = dialog.choice()
        dialog.reject()

    shown = when_shown(JoinDialog, closing(answer))
    action(two, "joinAction").trigger()
    shown.check()
    assert seen["drawing"] is before  # the click did not drag the control point under it
    assert "nearer a curve's end" in seen["miss"] and seen["choice"].active_end == "start"
    assert doc.drawing is before


def test_a_pick_that_the_preview_refuses_keeps_the_reason_in_the_status_bar(two, qtbot):
    seen = {}

    def answer(dialog):
        level = dialog.findChild(QtWidgets.QComboBox, "continuityCombo")
        level.setCurrentIndex(level.findData(3))  # the page's curve is quadratic: no G3 for it
        click(two.curve_plot, pixel_of(two, end_point(two, 1, "end"), (2, 2)))
        qtbot.waitUntil(lambda: dialog.choice().other_end == "end")
        seen["message"] = message(two)
        dialog.reject()

    shown = when_shown(JoinDialog, closing(answer))
    action(two, "joinAction").trigger()
    shown.check()
    assert "degree 2" in seen["message"]


def test_a_change_of_the_drawing_while_the_dialog_is_open_cancels_it(two):
    doc = two.document

    seen = {}

    def answer(dialog):
        doc.activate_curve(1)  # e.g. a click in the Curves dock
        seen["open"] = dialog.isVisible()

    shown = when_shown(JoinDialog, closing(answer))
    assert two.join_actions.join() is False
    shown.check()
    assert seen["open"] is False
    assert doc.drawing.active == 1 and doc.undo_label() == "New curve"
    assert "cancelled" in message(two) and two.join_actions.dialog is None
    assert action(two, "joinAction").isEnabled()


def test_blend_picks_both_ends_on_the_plot(two, qtbot):
    seen = {}

    def answer(dialog):
        qtbot.waitUntil(lambda: two.join_actions.picker.active)
        click(two.curve_plot, pixel_of(two, end_point(two, 0, "start"), (-2, 2)))
        click(two.curve_plot, pixel_of(two, end_point(two, 1, "end"), (2, 2)))
        qtbot.waitUntil(lambda: dialog.choice().other_end == "end")
        seen["choice"] = dialog.choice()
        dialog.accept()

    shown = when_shown(JoinDialog, closing(answer))
    action(two, "blendAction").trigger()
    shown.check()
    assert (seen["choice"].active_end, seen["choice"].other, seen["choice"].other_end) == ("start", 1, "end")
    d = two.document.drawing
    assert d.names == ("Curve 1", "Curve 2", "Blend 1")
    assert continuity(d.curves[0].curve, "start", d.curve, "start").level >= 0
    assert continuity(d.curve, "end", d.curves[1].curve, "end").level >= 1


def test_closing_the_window_closes_the_open_dialog(two):

    seen = {}

    def answer(dialog):
        two.close()
        seen["open"] = dialog.isVisible()

    shown = when_shown(JoinDialog, closing(answer))
    assert two.join_actions.join() is False
    shown.check()
    assert seen["open"] is False and not two.isVisible() and two.join_actions.dialog is None


def middle(window) -> np.ndarray:
    curve = window.document.curve
    lo, hi = curve.domain
    return curve.evaluate(np.array([0.5 * (lo + hi)]))[0]


def brute_nearest_t(curve, q, pixel, samples: int = 10_001) -> tuple[float, float]:
    lo, hi = curve.domain
    t = np.linspace(lo, hi, samples)
    d = np.hypot(*((curve.evaluate(t) - q) / pixel).T)
    k = int(np.argmin(d))
    return float(t[k]), float(d[k])


@pytest.mark.parametrize("f, offset", [(0.37, (2, -3)), (0.81, (-3, 2))])
def test_split_at_a_click_splits_at_the_nearest_t_then_undo(two, qtbot, f, offset):
    doc = two.document
    before = doc.drawing
    curve = doc.curve
    lo, hi = curve.domain
    near = curve.evaluate(np.array([lo + f * (hi - lo)]))[0]
    picker = two.join_actions.picker
    action(two, "splitAtClickAction").trigger()
    assert picker.active and "click on the active curve" in message(two)
    at = pixel_of(two, near, offset)
    move(two.curve_plot, at)
    qtbot.waitUntil(lambda: picker.ring.isVisible())
    q, pixel = np.array(picker.plot_point(at)), np.array(two.curve_view.pixel_size())
    click(two.curve_plot, at)
    qtbot.waitUntil(lambda: len(doc.drawing.curves) == 3)
    first, second = doc.drawing.curves[0].curve, doc.drawing.curves[1].curve
    t = first.domain[1]
    want_t, want_d = brute_nearest_t(curve, q, pixel)
    assert abs(t - want_t) <= (hi - lo) / 1e4
    assert np.hypot(*((curve.evaluate(np.array([t]))[0] - q) / pixel)) <= want_d + 1e-9
    assert second.domain[0] == t
    assert doc.drawing.names == ("Curve 1 a", "Curve 1 b", "Curve 2")
    assert message(two).startswith(f"Split Curve 1 at t = {t:.6g}, at (")
    assert doc.undo_label() == f"Split Curve 1 at t = {t:.6g}"
    assert not picker.active  # one split a pick
    two.edit_actions.undo_action.trigger()
    assert same_bits(doc.drawing, before)


def test_split_at_a_click_away_from_the_curve_waits_and_esc_cancels(two, qtbot):
    doc = two.document
    before = doc.drawing
    picker = two.join_actions.picker
    action(two, "splitAtClickAction").trigger()
    assert not action(two, "joinAction").isEnabled()  # one pick at a time
    click(two.curve_plot, pixel_of(two, middle(two), (0, -40)))  # 40 pixels above the curve
    assert doc.drawing is before and picker.active and "ringed" in message(two)
    qtbot.keyClick(two.curve_plot.viewport(), QtCore.Qt.Key.Key_Escape)
    assert not picker.active and message(two) == "Split at… cancelled"
    click(two.curve_plot, pixel_of(two, middle(two)))
    assert len(doc.drawing.curves) == 2  # no pick any more: the click is the plot's again
    assert action(two, "joinAction").isEnabled()


def _marked(window):
    item = window.join_actions.chosen_ends
    x, y = item.getData()
    return item.isVisible(), np.column_stack([x, y]) if x is not None else np.empty((0, 2))


def _orange_near(window, xy, radius=2) -> bool:
    """Whether the curve plot shows a filled orange mark at ``xy`` (what is drawn): most pixels within
    ``radius`` of it orange, which the preview's 1-px dashed line through the same end is not."""
    image = window.curve_plot.grab().toImage()
    p = pixel_of(window, xy)
    ratio = window.curve_plot.devicePixelRatioF()
    orange = 0
    for dx in range(-radius, radius + 1):
        for dy in range(-radius, radius + 1):
            c = image.pixelColor(int((p.x() + dx) * ratio), int((p.y() + dy) * ratio))
            orange += abs(c.red() - 200) < 40 and abs(c.green() - 90) < 40 and c.blue() < 60
    return orange >= 0.8 * (2 * radius + 1) ** 2


def test_the_chosen_ends_stay_marked_while_the_dialog_is_open_and_follow_a_pick(two, qtbot):
    seen = {}

    def answer(dialog):
        seen["default"] = _marked(two)
        seen["drawn"] = _orange_near(two, end_point(two, 1, "start"))
        far = end_point(two, 1, "end")
        qtbot.waitUntil(lambda: two.join_actions.picker.active)
        move(two.curve_plot, pixel_of(two, far, (3, -2)))
        click(two.curve_plot, pixel_of(two, far, (3, -2)))
        qtbot.waitUntil(lambda: dialog.choice().other_end == "end")
        pause(20)  # (pyqtgraph drops a move that comes less than 10 ms after the last event)
        move(two.curve_plot, pixel_of(two, far, (-40, 30)))  # the mouse moves on: the marks stay
        pause(20)
        seen["picked"] = _marked(two)
        seen["drawn_far"] = _orange_near(two, far)
        dialog.reject()

    shown = when_shown(JoinDialog, closing(answer))
    action(two, "joinAction").trigger()
    shown.check()
    visible, points = seen["default"]
    assert visible and np.allclose(points, [end_point(two, 0, "end"), end_point(two, 1, "start")])
    visible, points = seen["picked"]
    assert visible and np.allclose(points, [end_point(two, 0, "end"), end_point(two, 1, "end")])
    assert seen["drawn"] and seen["drawn_far"]
    assert not two.join_actions.chosen_ends.isVisible()  # gone with the dialog


def test_merge_marks_the_two_ends_that_meet(two, qtbot):
    seen = {}

    def answer(dialog):
        seen["marked"] = _marked(two)
        dialog.reject()

    shown = when_shown(JoinDialog, closing(answer))
    action(two, "mergeAction").trigger()
    shown.check()
    visible, points = seen["marked"]
    assert visible and np.allclose(points, [end_point(two, 0, "end"), end_point(two, 1, "start")])
