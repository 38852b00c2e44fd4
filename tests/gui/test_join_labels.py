"""The continuity labels at the joins, by real input: two curves joined G2 with the core's ``match`` show
``G2``; a real drag of the third control point from the end makes it ``G1``; the tooltip names the numbers."""

import numpy as np
import pytest
from PySide6 import QtCore

from bspline_editor.app.drive import drag, settle, viewport_point
from bspline_editor.core import Curve, continuity, match
from bspline_editor.drawing import CurveEntry, Drawing


@pytest.fixture
def joined_window(make_window):
    """The window on two cubics, A matched to B's start with G2; A active."""
    b = Curve([[4, 0], [5, 1.2], [6, 0.4], [7, 2], [8, 1]], 3)
    a = match(Curve([[0, 0], [1, 1.5], [2, -0.5], [2.8, 1.4], [3.6, 0.2]], 3), "end", b, "start", 2)
    w = make_window(size=(1300, 900))
    w.document.replace(Drawing(curves=[CurveEntry(a, "A"), CurveEntry(b, "B")], active=0))
    w.curve_view.fit()
    settle(w)
    return w


def test_a_g2_join_is_labelled_g2_and_a_drag_of_the_third_point_from_the_end_makes_it_g1(joined_window):
    w = joined_window
    labels = w.join_labels
    assert labels.texts() == ["G2"]
    label = labels.labels[0]
    assert label.isVisible()
    a, b = (entry.curve for entry in w.document.drawing.curves)
    assert np.allclose(label._data_pos.toTuple(), b.points[0])
    tip = label.toolTip()
    assert "gap" in tip and "angle" in tip and "curvature difference" in tip and "A (end)" in tip and "B (start)" in tip
    index = a.n - 3
    start = viewport_point(w.curve_plot, w.curve_view.point_scene_position(index))
    seen = []
    drag(w.curve_plot, start, start + QtCore.QPoint(0, -40), steps=5, during=lambda i: seen.append(labels.texts()))
    moved = w.document.curve
    assert not np.array_equal(moved.points[index], a.points[index]) and np.array_equal(moved.points[-2:], a.points[-2:])
    assert seen[-1] == ["G1"]  # live, during the drag
    assert labels.texts() == ["G1"] == [str(continuity(moved, "end", b, "start"))]
    assert "curvature difference" in label.toolTip() and label.toolTip() != tip
    w.document.undo()
    assert labels.texts() == ["G2"]


def test_ends_pulled_apart_lose_their_label_and_the_toggle_hides_the_labels(joined_window, qtbot):
    w = joined_window
    labels = w.join_labels
    a = w.document.curve
    start = viewport_point(w.curve_plot, w.curve_view.point_scene_position(a.n - 1))
    drag(w.curve_plot, start, start + QtCore.QPoint(-30, 30), steps=4)
    assert labels.texts() == [] and not labels.labels[0].isVisible()
    w.document.undo()
    assert labels.texts() == ["G2"]
    labels.toggle.click()
    assert labels.texts() == [] and not labels.labels[0].isVisible()
    labels.toggle.click()
    assert labels.texts() == ["G2"] and labels.labels[0].isVisible()


def test_hovering_a_label_shows_its_numbers(joined_window, qtbot):
    from PySide6 import QtGui, QtWidgets

    w = joined_window
    label = w.join_labels.labels[0]
    scene = label.mapToScene(label.boundingRect().center())
    point = w.curve_plot.mapFromScene(scene)
    viewport = w.curve_plot.viewport()
    event = QtGui.QHelpEvent(QtCore.QEvent.Type.ToolTip, point, viewport.mapToGlobal(point))
    QtWidgets.QApplication.sendEvent(viewport, event)
    qtbot.waitUntil(lambda: "gap" in QtWidgets.QToolTip.text())
    assert QtWidgets.QToolTip.text() == label.toolTip() and "angle" in QtWidgets.QToolTip.text()
    QtWidgets.QToolTip.hideText()


def test_a_drawing_of_thousands_of_joins_labels_only_the_active_curve_s(make_window):
    """A CAD frame of lines end to end: a label at each of its joins would hide the drawing (and take seconds
    to make); only the joins of the active curve are labelled, and Tab moves the labels with it."""
    from bspline_editor.app.plots.join_labels import MAX_LABELS

    count = MAX_LABELS + 100
    entries = [CurveEntry(Curve([[i, (i % 2) * 0.5], [i + 1, ((i + 1) % 2) * 0.5]], 1), f"Line {i + 1}") for i in range(count)]
    w = make_window()
    w.document.replace(Drawing(curves=entries, active=40))
    settle(w)
    labels = w.join_labels
    assert labels.limited and labels.texts() == ["G0", "G0"]
    assert sum(label.isVisible() for label in labels.labels) == 2
    assert sorted((j.a, j.b) for j in labels.joins) == [(39, 40), (40, 41)]
    w.document.activate_curve(0)
    assert [(j.a, j.b) for j in labels.joins] == [(0, 1)] and sum(label.isVisible() for label in labels.labels) == 1
    w.document.replace(Drawing(curves=entries[:20], active=0))
    assert not labels.limited and len(labels.joins) == 19


def test_during_a_drag_the_label_follows_and_its_tooltip_follows_at_the_release(joined_window):
    """The text, colour and place follow every move; the tooltip's four numbers (unseen while a button is
    down) are written once, at the release, and then name the curve as it is."""
    w = joined_window
    labels = w.join_labels
    label = labels.labels[0]
    tip = label.toolTip()
    a, b = (entry.curve for entry in w.document.drawing.curves)
    start = viewport_point(w.curve_plot, w.curve_view.point_scene_position(a.n - 3))
    seen = []
    drag(w.curve_plot, start, start + QtCore.QPoint(0, -40), steps=5,
         during=lambda i: seen.append((labels.texts(), label.toolTip(), label.data_pos())))
    assert seen[-1][0] == ["G1"] and all(t == tip for _, t, _ in seen)  # live text, the tooltip waits
    assert all(np.allclose(p, b.points[0]) for _, _, p in seen)
    moved = w.document.curve
    expected = continuity(moved, "end", b, "start")
    assert label.toolTip() != tip and f"{np.degrees(expected.angle):.3g}" in label.toolTip()
