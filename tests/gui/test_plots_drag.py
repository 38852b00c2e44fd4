"""Knot and control-point drags made with real mouse events on the plots' viewports."""

import numpy as np
import pytest
from PySide6 import QtCore, QtGui, QtWidgets

from bspline_editor import examples
from bspline_editor.app import MainWindow
from bspline_editor.app.drive import settle, drag, move, pause, press, release, viewport_point


@pytest.fixture
def window(make_window):
    return make_window(size=(1400, 900))


def knot_point(window, index):
    return viewport_point(window.basis_plot, window.basis_view.knot_scene_position(index))


def t_to_viewport_x(window, t):
    vb = window.basis_view.view_box
    return window.basis_plot.mapFromScene(vb.mapViewToScene(QtCore.QPointF(t, 0.0))).x()


def point_point(window, index):
    return viewport_point(window.curve_plot, window.curve_view.point_scene_position(index))


def xy_to_viewport(window, xy):
    vb = window.curve_view.view_box
    return window.curve_plot.mapFromScene(vb.mapViewToScene(QtCore.QPointF(*xy)))


def colour_data(window):
    curves = window.basis_view.curves
    return [np.array(curves.line(c)[1]) for c in range(len(curves.pens))]


def test_knot_drag_moves_the_knot_and_the_plots(window):
    before = window.curve
    basis_before = colour_data(window)
    curve_before = np.array(window.curve_view.curve_item.getData()[1])
    start = knot_point(window, 5)  # t_5 = 3
    end = QtCore.QPoint(t_to_viewport_x(window, 3.5), start.y())
    drag(window.basis_plot, start, end)
    k = window.curve.knots
    assert k[5] == pytest.approx(3.5, abs=0.02)
    assert np.array_equal(np.delete(k, 5), np.delete(before.knots, 5))  # neighbours and all others unchanged
    assert np.array_equal(window.curve.points, before.points)
    after = colour_data(window)
    assert any(len(a) != len(b) or not np.array_equal(a, b) for a, b in zip(after, basis_before))
    assert not np.array_equal(np.array(window.curve_view.curve_item.getData()[1]), curve_before)


def test_knot_moves_only_horizontally(window):
    start = knot_point(window, 4)  # t_4 = 2
    end = QtCore.QPoint(t_to_viewport_x(window, 2.3), start.y() - 80)
    drag(window.basis_plot, start, end)
    assert window.curve.knots[4] == pytest.approx(2.3, abs=0.02)
    assert window.basis_view.knot_dots.positions()[4, 1] == 0.0  # still on the t axis


def test_knot_stops_at_its_neighbour(window):
    start = knot_point(window, 5)  # t_5 = 3 between t_4 = 2 and t_6 = 4
    end = QtCore.QPoint(t_to_viewport_x(window, 6.5), start.y())
    drag(window.basis_plot, start, end)
    k = window.curve.knots
    assert k[5] == 4.0  # pulled onto t_6: a double knot, allowed for degree 2
    assert k[6] == 4.0 and k[4] == 2.0 and k[7] == 5.0


def test_multiplicity_cap_is_the_degree(window):
    # make t_5 = t_6 = 4 (double knot: full for degree 2), then pull t_4 onto it
    drag(window.basis_plot, knot_point(window, 5), QtCore.QPoint(t_to_viewport_x(window, 4.6), knot_point(window, 5).y()))
    assert window.curve.knots[5] == 4.0
    start = knot_point(window, 4)
    drag(window.basis_plot, start, QtCore.QPoint(t_to_viewport_x(window, 5.0), start.y()))
    k = window.curve.knots
    assert 3.5 < k[4] < 4.0  # stopped short of the full stack
    assert k[5] == k[6] == 4.0
    assert np.max(np.unique(k[3:-3], return_counts=True)[1]) <= 2


def test_pull_a_knot_off_a_stack(window):
    start = knot_point(window, 5)
    drag(window.basis_plot, start, QtCore.QPoint(t_to_viewport_x(window, 4.7), start.y()))
    assert window.curve.knots[5] == window.curve.knots[6] == 4.0
    # the stack's top dot is t_6 (level 1); pick it and pull it right, then another drag pulls one left
    top = knot_point(window, 6)
    assert window.basis_view.knot_dots.positions()[6, 1] > window.basis_view.knot_dots.positions()[5, 1]
    drag(window.basis_plot, top, QtCore.QPoint(t_to_viewport_x(window, 4.5), top.y()))
    k = window.curve.knots
    assert k[5] == 4.0 and k[6] == pytest.approx(4.5, abs=0.02)
    # back onto the stack and off to the left: the lower knot of the stack leaves
    drag(window.basis_plot, knot_point(window, 6), QtCore.QPoint(t_to_viewport_x(window, 4.0), knot_point(window, 6).y()))
    assert window.curve.knots[6] == 4.0
    top = knot_point(window, 6)
    drag(window.basis_plot, top, QtCore.QPoint(t_to_viewport_x(window, 3.4), top.y()))
    k = window.curve.knots
    assert k[5] == pytest.approx(3.4, abs=0.02) and k[6] == 4.0


def test_end_knots_of_an_open_curve_stay(window):
    before = window.curve.knots.copy()
    start = knot_point(window, 2)  # the top of the stack at t = 0
    drag(window.basis_plot, start, QtCore.QPoint(t_to_viewport_x(window, 0.6), start.y()))
    assert np.array_equal(window.curve.knots, before)


def test_knot_drag_updates_live_and_is_one_undo_step(window):
    before = window.curve
    seen = []

    def during(i):
        seen.append((window.curve.knots[5], np.array(window.curve_view.curve_item.getData()[1]), window.basis_view.drag_label.isVisible()))
        text = window.side_menu.knot_text.toPlainText()
        assert f"{window.curve.knots[5]:.6g}" in text  # the side menu follows too
        if i > 1:
            assert f"{window.curve.knots[5]:.4g}" in window.basis_view.drag_label.text()

    start = knot_point(window, 5)
    drag(window.basis_plot, start, QtCore.QPoint(t_to_viewport_x(window, 3.6), start.y()), steps=6, during=during)
    values = [s[0] for s in seen]
    assert len(set(values)) >= 4  # the knot moved on several moves before the release
    assert not np.array_equal(seen[1][1], seen[-1][1])  # and the curve plot followed
    assert all(s[2] for s in seen[1:])  # the knot's value is shown while dragging
    assert not window.basis_view.drag_label.isVisible()
    assert window.document.can_undo()
    window.document.undo()
    assert window.curve is before
    assert not window.document.can_undo()


def test_closed_curve_knot_drag_moves_the_periodic_copies(qtbot):
    w = MainWindow(examples.wave(8, 2, closed=True))
    qtbot.addWidget(w)
    w.resize(1400, 900)
    w.show()
    qtbot.waitExposed(w)
    settle(w)
    n = 8
    k0 = w.curve.knots.copy()
    start = knot_point(w, 4)
    drag(w.basis_plot, start, QtCore.QPoint(t_to_viewport_x(w, float(k0[4]) + 0.4), start.y()))
    k = w.curve.knots
    assert k[4] == pytest.approx(k0[4] + 0.4, abs=0.03)
    assert k[4 + n] - k[4] == pytest.approx(w.curve.period)
    assert np.allclose(k[n:] - k[:-n], w.curve.period)
    c = w.curve
    lo, hi = c.domain
    assert np.allclose(c.evaluate([lo]), c.evaluate([hi]))  # still closed


def test_control_point_drag(window):
    before = window.curve
    curve_before = np.array(window.curve_view.curve_item.getData()[1])
    polygon_before = np.array(window.curve_view.polygon_item.getData()[1])
    seen = []
    start = point_point(window, 3)  # p_3 = (3, 2.6)
    end = xy_to_viewport(window, (3.5, 1.0))
    drag(window.curve_plot, start, end, steps=6, during=lambda i: seen.append(np.array(window.curve.points[3])))
    p = window.curve.points
    assert p[3] == pytest.approx([3.5, 1.0], abs=0.03)
    assert np.array_equal(np.delete(p, 3, axis=0), np.delete(before.points, 3, axis=0))
    assert np.array_equal(window.curve.knots, before.knots)
    assert len({tuple(s) for s in seen}) >= 4  # live: the point moved before the release
    assert not np.array_equal(np.array(window.curve_view.curve_item.getData()[1]), curve_before)
    assert not np.array_equal(np.array(window.curve_view.polygon_item.getData()[1]), polygon_before)
    markers = window.curve_view.knot_markers
    assert np.allclose(markers.positions(), window.curve.knot_points())
    window.document.undo()
    assert window.curve is before


def test_plotted_curve_is_the_evaluated_curve(window):
    x, y = window.curve_view.curve_item.getData()
    t = window.curve_view.sampler.t
    assert np.allclose(np.column_stack([x, y]), window.curve.evaluate(t), atol=1e-12)


def test_basis_plot_draws_every_function_in_its_colour(window):
    # colour c draws the functions i with colour i; their values are the basis values
    from bspline_editor.core import basis_matrix

    view = window.basis_view
    curve = window.curve
    for c in range(len(view.curves.pens)):
        x, y = view.curves.line(c)
        if c >= curve.n:
            assert len(x) == 0
            continue
        B = basis_matrix(curve.knots, curve.degree, x)
        assert np.allclose(y, B[:, c], atol=1e-12)


def test_dragged_knot_value_is_drawn(window):
    """The label is not only visible but painted: dark text pixels where it is."""
    dark = []

    def during(i):
        if i != 4:
            return
        label = window.basis_view.drag_label
        rect = window.basis_plot.mapFromScene(label.sceneBoundingRect()).boundingRect()
        assert 10 < rect.width() < 300 and 5 < rect.height() < 60  # a label, not a giant or empty item
        image = window.basis_plot.grab(rect).toImage()
        dark.append(sum(QtGui.qGray(image.pixel(x, y)) < 100 for x in range(image.width()) for y in range(image.height())))

    start = knot_point(window, 6)
    drag(window.basis_plot, start, QtCore.QPoint(t_to_viewport_x(window, 4.6), start.y()), steps=6, during=during)
    assert dark and dark[0] > 15


@pytest.mark.parametrize("which", ["knot", "point"])
def test_escape_cancels_a_drag(window, qtbot, which):
    from bspline_editor.app import drive

    before = window.curve
    if which == "knot":
        widget, start = window.basis_plot, knot_point(window, 5)
    else:
        widget, start = window.curve_plot, point_point(window, 3)
    view_range = widget.getPlotItem().getViewBox().viewRange()
    drive.press(widget, start)
    qtbot.wait(15)
    for i in range(1, 5):
        drive.move(widget, QtCore.QPoint(start.x() + 8 * i, start.y() + 3 * i))
        qtbot.wait(15)
    assert window.curve is not before  # the drag is live
    qtbot.keyClick(window, QtCore.Qt.Key.Key_Escape)
    assert window.curve is before
    drive.move(widget, QtCore.QPoint(start.x() + 60, start.y()))
    qtbot.wait(15)
    drive.release(widget, QtCore.QPoint(start.x() + 60, start.y()))
    qtbot.wait(15)
    assert window.curve is before  # the rest of the drag is ignored
    assert not window.document.can_undo()
    assert not window.basis_view.drag_label.isVisible()
    assert widget.getPlotItem().getViewBox().viewRange() == view_range  # and the view did not pan


def _picture(plot) -> np.ndarray:
    """The plot's viewport as painted now, ``(h, w, 4)`` bytes."""
    plot.viewport().repaint()
    image = plot.viewport().grab().toImage().convertToFormat(QtGui.QImage.Format.Format_ARGB32)
    h, w = image.height(), image.width()
    rows = np.frombuffer(image.constBits(), dtype=np.uint8, count=h * image.bytesPerLine()).reshape(h, -1)
    return rows[:, : 4 * w].reshape(h, w, 4).astype(int)


def _drawn_the_same_without_cache(plot, items) -> bool:
    """The cached items paint what they paint directly, to the rounding of blending their antialiased
    edges twice (at most 2 of 255 in a channel)."""
    from_cache = _picture(plot)
    modes = [item.cacheMode() for item in items]
    for item in items:
        item.setCacheMode(QtWidgets.QGraphicsItem.CacheMode.NoCache)
    direct = _picture(plot)
    for item, mode in zip(items, modes):
        item.setCacheMode(mode)
    return np.abs(direct - from_cache).max() <= 2


def test_what_a_drag_leaves_still_is_drawn_from_its_cache_as_it_is(window):
    """A knot drag leaves the points where they are: the pentagons and the polygon are blitted from their
    device cache, and the picture is the one they draw themselves. A point drag leaves the knots and the
    basis functions: those are cached, the points drawn directly. A new view draws everything directly."""
    cached = QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache
    view = window.curve_view
    items = (view.point_markers, view.polygon_item)
    basis_items = (window.basis_view.curves, window.basis_view.knot_dots)
    start = knot_point(window, 5)
    press(window.basis_plot, start)
    for dx in (4, 10, 20, 30):
        pause(15)
        move(window.basis_plot, QtCore.QPoint(start.x() + dx, start.y()))
    assert window.curve.knots[5] != 3.0  # the knot moved, the points did not
    assert all(item.cacheMode() == cached for item in items)
    assert not any(item.cacheMode() == cached for item in basis_items)  # the knot and its functions move
    assert _drawn_the_same_without_cache(window.curve_plot, items)
    release(window.basis_plot, QtCore.QPoint(start.x() + 30, start.y()))
    p = point_point(window, 3)
    press(window.curve_plot, p)
    moved = 0
    for dy in (4, 10, 20, 30):
        pause(15)
        before = window.curve
        move(window.curve_plot, QtCore.QPoint(p.x(), p.y() + dy))
        if window.curve is not before:  # they change at every move: drawn directly
            moved += 1
            assert all(item.cacheMode() != cached for item in items)
            assert all(item.cacheMode() == cached for item in basis_items)
    assert _drawn_the_same_without_cache(window.basis_plot, basis_items)
    release(window.curve_plot, QtCore.QPoint(p.x(), p.y() + 30))
    assert moved >= 2
    window.basis_view.view_box.scaleBy((0.5, 1.0))
    assert not any(item.cacheMode() == cached for item in basis_items)
    assert not np.array_equal(window.curve.points[3], examples.figure_6_7().points[3])


def test_the_knot_vector_text_stays_where_it_was_scrolled_while_a_knot_moves(make_window):
    """A user who scrolled the side menu's knot vector to the knots they drag keeps them in view: the text
    follows the drag in place (setPlainText laid it out anew from the top at every move)."""
    window = make_window(examples.wave(60, 3))
    text = window.side_menu.knot_text
    bar = text.verticalScrollBar()
    assert bar.maximum() > 2  # rows of six knots: more than the box shows
    bar.setValue(bar.maximum())
    rows_before = text.document().blockCount()
    j = len(window.curve.knots) // 2
    window.basis_view.view_box.setRange(xRange=(float(window.curve.knots[j - 4]), float(window.curve.knots[j + 4])), padding=0.0)
    settle(window)
    start = knot_point(window, j)
    seen = []
    drag(window.basis_plot, start, QtCore.QPoint(start.x() + 40, start.y()), steps=5, during=lambda i: seen.append((bar.value(), text.toPlainText())))
    assert window.curve.knots[j] != examples.wave(60, 3).knots[j]
    assert [value for value, _ in seen] == [bar.maximum()] * len(seen)
    assert len({shown for _, shown in seen}) > 2  # the text did follow the knot
    assert bar.value() == bar.maximum() and text.document().blockCount() == rows_before
