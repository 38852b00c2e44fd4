"""The side menu's knot vector text during a data-point drag in the through-points mode, by real mouse input:
every knot moves at every move, so the text waits until the mouse rests (or the release) instead of being set
at every move; a drag of one knot still shows it live. The text always ends as the curve's knot vector."""

import numpy as np
import pytest
from PySide6 import QtCore

from bspline_editor import examples

from bspline_editor.app.drive import drag, move, pause, press, release, settle, viewport_point
from bspline_editor.app.window.side_menu import MANY_KNOTS, format_knots
from test_through_drag_basis import through


@pytest.fixture
def wave_window(make_window):
    """The editor on a wave of 40 control points, 1400 x 900."""
    w = make_window(examples.wave(40, 3), size=(1400, 900))
    w.curve_view.fit()
    settle(w)
    return w


def _text(window):
    return window.side_menu.knot_text.toPlainText()


def _data_point(window):
    markers = window.through_points.items.data_markers
    return viewport_point(window.curve_plot, markers.scene_position(len(markers) // 2))


def test_the_knot_text_waits_while_every_knot_moves_and_follows_the_release(wave_window):
    window = wave_window
    through(window)
    window.side_menu._text_timer.setInterval(60_000)  # the mouse never rests long enough in this test
    before = _text(window)
    assert before == format_knots(window.curve.knots)
    start = _data_point(window)
    seen = []
    drag(window.curve_plot, start, QtCore.QPoint(start.x() + 30, start.y() - 40), steps=6,
         during=lambda i: seen.append((_text(window), window.curve.knots.copy())))
    moved = np.abs(seen[-1][1] - np.array(seen[0][1]))
    assert np.count_nonzero(moved) > MANY_KNOTS  # every knot moved: the case this is about
    assert all(text == before for text, _ in seen)  # not set at every move
    assert _text(window) == format_knots(window.curve.knots) != before  # the release: exact


def test_the_knot_text_follows_when_the_mouse_rests_during_the_drag(wave_window, qtbot):
    window = wave_window
    through(window)
    window.side_menu._text_timer.setInterval(40)
    start = _data_point(window)
    press(window.curve_plot, start)
    for k in range(1, 5):
        move(window.curve_plot, QtCore.QPoint(start.x() + 8 * k, start.y() - 10 * k))
        pause()
    assert window.document.in_gesture
    qtbot.waitUntil(lambda: _text(window) == format_knots(window.curve.knots))  # the button still down
    assert window.document.in_gesture
    release(window.curve_plot, QtCore.QPoint(start.x() + 32, start.y() - 40))
    settle(window)
    assert _text(window) == format_knots(window.curve.knots)


def test_a_knot_drag_shows_the_knot_text_live(window):
    view = window.basis_view
    start = viewport_point(window.basis_plot, view.knot_scene_position(5))
    seen = []
    drag(window.basis_plot, start, QtCore.QPoint(start.x() + 30, start.y()), steps=5,
         during=lambda i: seen.append((_text(window), window.curve.knots.copy())))
    assert all(text == format_knots(knots) for text, knots in seen)


def test_the_page_s_few_knots_follow_a_through_points_drag_live(window):
    through(window)
    start = _data_point(window)
    seen = []
    drag(window.curve_plot, start, QtCore.QPoint(start.x() + 30, start.y() - 40), steps=5,
         during=lambda i: seen.append((_text(window), window.curve.knots.copy())))
    assert len(window.curve.knots) - 2 * (window.curve.degree + 1) <= MANY_KNOTS
    assert all(text == format_knots(knots) for text, knots in seen)


def test_the_mode_s_widgets_follow_the_mode_and_undo_not_each_move(window, monkeypatch):
    """Uniform knots is off in the through-points mode and on again after it (also by Undo); a drag sets the
    tooltips of the degree and the kind once for the mode, not at every move."""
    from bspline_editor.app.window.side_menu import CLOSED_TIPS, DEGREE_TIPS

    menu = window.side_menu
    assert menu.uniform_button.isEnabled() and menu.degree_spin.toolTip() == DEGREE_TIPS[False]
    through(window)
    assert not menu.uniform_button.isEnabled()
    assert menu.degree_spin.toolTip() == DEGREE_TIPS[True] and menu.closed_toggle.toolTip() == CLOSED_TIPS[True]
    set_tips = []
    real = type(menu.degree_spin).setToolTip
    monkeypatch.setattr(type(menu.degree_spin), "setToolTip", lambda box, text: set_tips.append(text) or real(box, text))
    start = _data_point(window)
    drag(window.curve_plot, start, QtCore.QPoint(start.x() + 20, start.y() - 20), steps=4)
    assert set_tips == []
    monkeypatch.undo()
    while window.document.fit is not None and window.document.can_undo():
        window.document.undo()
    settle(window)
    assert menu.uniform_button.isEnabled() and menu.degree_spin.toolTip() == DEGREE_TIPS[False]
