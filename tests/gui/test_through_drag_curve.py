"""The curve plot during a data-point drag in the through-points mode, where every knot and control point
moves at every move: driven with real mouse events, the spans far from the dragged point stay as drawn
(their samples unchanged) within :data:`STILL_PX` pixels of the live curve, the spans near it follow, the
line's paths are its points; on release (and on Esc) every span is drawn exactly again."""

import numpy as np
import pytest
from PySide6 import QtCore, QtWidgets
from PySide6.QtTest import QTest
from scipy.spatial import cKDTree

from bspline_editor import examples
from bspline_editor.app.drive import move, pause, press, release, settle, viewport_point
from bspline_editor.app.plots.curve_view import STILL_PX
from bspline_editor.app.plots.polylines import polyline_path


@pytest.fixture
def window(make_window):
    w = make_window(examples.wave(60), size=(1400, 900))
    w.file_actions.ask_save_changes = lambda doing: "discard"  # never a modal question
    combo = w.findChild(QtWidgets.QComboBox, "modeCombo")
    combo.setCurrentIndex(1)  # "Through points", as a user switches it
    settle(w)
    assert w.document.fit is not None
    return w


def path_points(path):
    return np.array([(path.elementAt(i).x, path.elementAt(i).y) for i in range(path.elementCount())])


def drawn_line(window):
    """The curve line's points ``(M, 2)``, each chunk's path checked to be its points as drawn."""
    item = window.curve_view.curve_item
    x, y = item.line(0)
    for k in range(len(item.pens)):
        cx, cy = item._data[k]
        expected = path_points(polyline_path(cx, cy, item._connect[k]))
        assert np.array_equal(path_points(item._paths[k]), expected)
        lo = k * item.CHUNK
        assert np.array_equal(cx, x[lo : lo + len(cx)]) and np.array_equal(cy, y[lo : lo + len(cy)])
    return np.column_stack([x, y])


def distance_px(window, xy):
    """How far (pixels) each point of ``xy`` is from the document's curve (a dense sampling of it)."""
    curve, view = window.curve, window.curve_view
    px, py = view.pixel_size()
    lo, hi = curve.domain
    dense = curve.evaluate(np.linspace(lo, hi, 400_000))
    scale = np.array([px, py])
    return cKDTree(dense / scale).query(xy / scale)[0]


def exact(window):
    """Every drawn sample is the document's curve at its parameter, the knot markers at ``C(t_j)``."""
    view, curve = window.curve_view, window.curve
    assert view.shows(curve)
    xy = drawn_line(window)
    assert np.max(np.abs(xy - curve.evaluate(view.sampler.t))) < 1e-9
    d = curve.degree
    knots = curve.evaluate(curve.knots[d : len(curve.coefficients) + 1])
    assert np.max(np.abs(view.knot_markers.positions() - knots)) < 1e-9


def data_point(window, index):
    markers = window.through_points.items.data_markers
    return viewport_point(window.curve_plot, markers.scene_position(index))


def test_far_spans_stay_as_drawn_during_the_drag_and_all_are_exact_on_release(window, qtbot):
    exact(window)
    plot = window.curve_plot
    start = data_point(window, 30)
    press(plot, start)
    pause()
    before = drawn_line(window)
    sampler = window.curve_view.sampler
    kept_far = changed_near = 0
    for i in range(1, 9):
        move(plot, QtCore.QPoint(start.x() + 4 * i, start.y() - 3 * i))
        pause()
        assert window.document.in_gesture
        xy = drawn_line(window)
        assert np.max(distance_px(window, xy)) <= STILL_PX + 0.01
        if window.curve_view.shows(window.curve):  # the plan asked for a new layout: all drawn exactly
            exact(window)
        elif len(xy) == len(before):
            same = np.all(xy == before, axis=1)
            far = np.abs(np.repeat(np.arange(sampler.span_count), sampler.counts) - 30) > 12  # well away from q_30
            kept_far += int(same[far].all())
            changed_near += int(not same[~far].all())
        before = xy
    assert kept_far >= 4 and changed_near >= 4  # far spans left as drawn, near ones followed the mouse
    release(plot, QtCore.QPoint(start.x() + 32, start.y() - 24))
    pause()
    assert not window.document.in_gesture
    exact(window)
    assert not np.array_equal(drawn_line(window), before)  # the far spans were drawn anew
    settle(window)
    exact(window)


def test_esc_during_the_drag_draws_the_curve_it_started_from_exactly(window, qtbot):
    first = window.curve
    plot = window.curve_plot
    start = data_point(window, 20)
    press(plot, start)
    pause()
    for i in range(1, 5):
        move(plot, QtCore.QPoint(start.x() + 5 * i, start.y() + 4 * i))
        pause()
    assert window.curve is not first
    QTest.keyClick(window, QtCore.Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: not window.document.in_gesture)
    release(plot, QtCore.QPoint(start.x() + 20, start.y() + 16))
    pause()
    assert window.curve == first
    exact(window)


def test_a_zoom_during_the_drag_draws_every_span_exactly(window, qtbot):
    plot = window.curve_plot
    start = data_point(window, 30)
    press(plot, start)
    pause()
    for i in range(1, 6):
        move(plot, QtCore.QPoint(start.x() + 4 * i, start.y() - 3 * i))
        pause()
    assert not window.curve_view.shows(window.curve)
    window.curve_view.view_box.scaleBy((0.5, 0.5))  # a zoom while the button is down (a script, a key)
    settle(window.curve_plot)
    assert window.document.in_gesture
    exact(window)
    release(plot, QtCore.QPoint(start.x() + 20, start.y() - 15))
    pause()
    exact(window)
