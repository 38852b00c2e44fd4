"""The drawing of many curves in the window, by real input: the Curves dock, the other curves in the
curve plot, a click on another curve's line, Tab / Shift+Tab."""

import numpy as np
import pytest
from PySide6 import QtCore, QtGui, QtWidgets
from PySide6.QtTest import QTest

from bspline_editor import examples
from bspline_editor.app.drive import click, drag, settle, viewport_point
from bspline_editor.app.plots.other_curves import distance_px

Qt = QtCore.Qt


def _smaller(curve, shift, factor=0.45):
    """``curve`` shrunk about its middle by ``factor`` and moved by ``shift`` of its size (inside the page's view)."""
    p = curve.points
    lo, hi = p.min(axis=0), p.max(axis=0)
    middle = (lo + hi) / 2
    return curve.with_points(middle + factor * (p - middle) + np.asarray(shift) * (hi - lo))


@pytest.fixture
def drawing_window(make_window):
    """The window on a drawing of three curves: the page's (active), and two smaller ones, the first with one
    knot more; all in view."""
    w = make_window(size=(1400, 900), active=True)
    page = w.document.curve
    lo, hi = page.domain
    w.document.add_curve(_smaller(page.insert_knot(lo + 0.37 * (hi - lo)), (-0.2, 0.2)), "Small")
    w.document.add_curve(_smaller(page, (0.22, -0.22), 0.3), "Tiny")
    w.document.activate_curve(0)
    settle(w)
    return w


def rows(window):
    model = window.curves_dock.model
    return [model.data(model.index(i), Qt.ItemDataRole.EditRole) for i in range(model.rowCount())]


def row_point(window, row):
    view = window.curves_dock.list_view
    return view.visualRect(window.curves_dock.model.index(row)).center()


def xy_point(window, xy):
    vb = window.curve_view.view_box
    return window.curve_plot.mapFromScene(vb.mapViewToScene(QtCore.QPointF(*xy)))


def rename(view, qtbot, text):
    """F2 on the list's current row, the name typed over, Enter: as a user renames in place."""
    QTest.keyClick(view, Qt.Key.Key_F2)
    editors = []
    qtbot.waitUntil(lambda: editors.extend(e for e in view.findChildren(QtWidgets.QLineEdit) if e.isVisible()) or bool(editors))
    editor = editors[0]
    editor.selectAll()
    QTest.keyClicks(editor, text)
    QTest.keyClick(editor, Qt.Key.Key_Return)


def test_the_dock_lists_the_curves_and_follows_add_duplicate_delete_rename_undo(drawing_window, qtbot):
    w = drawing_window
    dock = w.curves_dock
    assert w.findChild(QtWidgets.QListView, "curvesList") is dock.list_view
    assert rows(w) == ["Curve 1", "Small", "Tiny"]
    text = dock.model.data(dock.model.index(1))
    assert "Small" in text and f"n = {w.document.drawing.curves[1].curve.n}" in text and "degree 2" in text and "open" in text
    assert dock.model.data(dock.model.index(0), Qt.ItemDataRole.DecorationRole) is not None
    QTest.mouseClick(dock.buttons["new"], Qt.MouseButton.LeftButton)
    assert rows(w) == ["Curve 1", "Small", "Tiny", "Curve 2"] and w.document.drawing.active == 3
    assert dock.selected_row() == 3
    QTest.mouseClick(dock.buttons["duplicate"], Qt.MouseButton.LeftButton)
    assert rows(w) == ["Curve 1", "Small", "Tiny", "Curve 2", "Curve 2 copy"] and dock.selected_row() == 4
    QTest.mouseClick(dock.buttons["delete"], Qt.MouseButton.LeftButton)
    assert rows(w) == ["Curve 1", "Small", "Tiny", "Curve 2"]
    # rename in place: F2 on the selected row, type, Enter
    QTest.mouseClick(dock.list_view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, row_point(w, 1))
    assert w.document.drawing.active == 1
    dock.list_view.setFocus()
    rename(dock.list_view, qtbot, "Outline")
    qtbot.waitUntil(lambda: rows(w)[1] == "Outline")
    assert w.document.undo_label() == "Rename Small"
    # a name taken is refused, with a message, and the name kept
    rename(dock.list_view, qtbot, "Tiny")
    qtbot.waitUntil(lambda: "already named" in w.statusBar().currentMessage())
    assert rows(w)[1] == "Outline"
    # undo walks the rows back
    w.document.undo()
    assert rows(w) == ["Curve 1", "Small", "Tiny", "Curve 2"]
    while w.document.undo():
        pass
    assert rows(w) == ["Curve 1"] and not dock.buttons["delete"].isEnabled()


def test_the_checkbox_hides_a_curve_and_its_line(drawing_window, qtbot):
    w = drawing_window
    key = w.document.drawing.curves[2].key
    assert key in w.other_curves.keys() and len(w.other_curves.line(key)[0]) > 0
    dock = w.curves_dock
    QTest.mouseClick(dock.list_view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, row_point(w, 2))
    assert w.document.drawing.active == 2
    dock.list_view.setFocus()
    QTest.keyClick(dock.list_view, Qt.Key.Key_Space)  # the row's checkbox
    assert not w.document.drawing.curves[2].visible
    assert not w.curve_view.curve_item.isVisible()  # the active curve hidden
    w.document.activate_curve(0)
    assert w.curve_view.curve_item.isVisible()
    assert w.other_curves.keys() == [w.document.drawing.curves[1].key]  # a hidden curve has no line
    assert len(w.other_curves.lines.pens) == 1


def test_clicking_a_row_makes_its_curve_active_and_the_basis_plot_shows_its_knots(drawing_window):
    w = drawing_window
    small = w.document.drawing.curves[1].curve
    assert not w.basis_view.shows(small)
    view = w.curves_dock.list_view
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, row_point(w, 1))
    assert w.document.drawing.active == 1 and w.curve is small
    assert w.basis_view.shows(small)
    assert np.array_equal(np.unique(w.basis_view.knot_dots.positions()[:, 0]), np.unique(small.knots))
    assert w.curve_view.shows(small) and w.table_dock.points_model.rowCount() == small.n
    assert w.document.drawing.curves[0].key in w.other_curves.keys()  # the page's curve became an other curve


def test_tab_on_the_plot_cycles_the_active_curve_and_tab_elsewhere_moves_the_focus(drawing_window, qtbot):
    w = drawing_window
    x0, x1, y0, y1 = w.curve_view.view_rect()
    click(w.curve_plot, xy_point(w, (x0 + 0.01 * (x1 - x0), y1 - 0.01 * (y1 - y0))))  # the plot takes the focus
    qtbot.waitUntil(lambda: QtWidgets.QApplication.focusWidget() is w.curve_plot)
    assert w.document.drawing.active == 0
    QTest.keyClick(QtWidgets.QApplication.focusWidget(), Qt.Key.Key_Tab)
    assert w.document.drawing.active == 1
    QTest.keyClick(QtWidgets.QApplication.focusWidget(), Qt.Key.Key_Tab)
    QTest.keyClick(QtWidgets.QApplication.focusWidget(), Qt.Key.Key_Tab)
    assert w.document.drawing.active == 0
    QTest.keyClick(QtWidgets.QApplication.focusWidget(), Qt.Key.Key_Backtab, Qt.KeyboardModifier.ShiftModifier)
    assert w.document.drawing.active == 2
    assert w.basis_view.shows(w.curve)
    # in the list, Tab is the focus's: the active curve stays
    w.curves_dock.list_view.setFocus()
    qtbot.waitUntil(lambda: QtWidgets.QApplication.focusWidget() is w.curves_dock.list_view)
    QTest.keyClick(w.curves_dock.list_view, Qt.Key.Key_Tab)
    assert w.document.drawing.active == 2
    # Tab through the window's widgets never lands in a plot (where Tab would be caught)
    seen = []
    for _ in range(60):
        QTest.keyClick(QtWidgets.QApplication.focusWidget(), Qt.Key.Key_Tab)
        seen.append(QtWidgets.QApplication.focusWidget())
    assert w.curve_plot not in seen and w.basis_plot not in seen and w.document.drawing.active == 2


def _far_sample(window, index, from_px=20.0):
    """A point of curve ``index``'s drawn line at least ``from_px`` pixels from the active curve's line, in the view."""
    drawn = window.other_curves.sampler_of(window.document.drawing.curves[index].key)
    scale = window.curve_view.view_box.viewPixelSize()
    active = window.curve_view.sampler
    x0, x1, y0, y1 = window.curve_view.view_rect()
    for xy in drawn.xy[:: max(1, len(drawn.xy) // 200)]:
        inside = x0 < xy[0] < x1 and y0 < xy[1] < y1
        if inside and distance_px(active.xy, active.connect, xy, scale) > from_px:
            return xy
    raise AssertionError("no point of the curve far from the active one")


def test_a_click_on_another_curve_s_line_makes_it_active(drawing_window):
    w = drawing_window
    xy = _far_sample(w, 2)
    click(w.curve_plot, xy_point(w, xy))
    assert w.document.drawing.active == 2
    assert w.basis_view.shows(w.curve) and w.curve_view.shows(w.document.drawing.curves[2].curve)
    # a click in empty space changes nothing
    x0, x1, y0, y1 = w.curve_view.view_rect()
    click(w.curve_plot, xy_point(w, (x0 + 0.01 * (x1 - x0), y1 - 0.01 * (y1 - y0))))
    assert w.document.drawing.active == 2


def test_a_point_drag_of_the_active_curve_leaves_the_other_curves_lines_alone(drawing_window, monkeypatch):
    w = drawing_window
    keys = w.other_curves.keys()
    assert len(keys) == 2
    calls = []
    for item in (w.other_curves.lines, w.other_curves.polygons):
        for name in ("set_data", "set_line", "set_pens", "finish"):
            original = getattr(item, name)
            monkeypatch.setattr(item, name, lambda *a, _o=original, _n=name, **k: (calls.append(_n), _o(*a, **k))[1])
    rows_changed = []
    w.curves_dock.model.dataChanged.connect(lambda *a: rows_changed.append(a))
    before = w.curve.points.copy()
    start = viewport_point(w.curve_plot, w.curve_view.point_scene_position(3))
    moved = []
    drag(w.curve_plot, start, start + QtCore.QPoint(40, -30), during=lambda i: moved.append(w.curve.points[3].copy()))
    assert not np.array_equal(w.curve.points[3], before[3]) and len(moved) == 8
    assert calls == [] and w.other_curves.keys() == keys
    assert rows_changed == []  # the list shows nothing a point drag changes
    assert w.document.undo_label().startswith("Move")


def _line_point(window, from_px=25.0):
    """A viewport point on the active curve's drawn line, at least ``from_px`` pixels from its control points and
    from the other curves' lines."""
    sampler = window.curve_view.sampler
    scale = np.asarray(window.curve_view.view_box.viewPixelSize())
    points = window.curve.points
    others = [window.other_curves.sampler_of(key) for key in window.other_curves.keys()]
    for xy in sampler.xy[:: max(1, len(sampler.xy) // 300)]:
        if np.hypot(*((points - xy) / scale).T).min() < from_px:
            continue
        if all(distance_px(s.xy, s.connect, xy, scale) > from_px for s in others):
            return xy_point(window, xy), xy
    raise AssertionError("no point of the line away from the control points")


def test_dragging_the_active_curve_s_line_moves_the_whole_curve_in_one_undo_step(drawing_window, qtbot):
    w = drawing_window
    before = w.curve
    start, _ = _line_point(w)
    others = [entry.curve for entry in w.document.drawing.curves[1:]]
    drag(w.curve_plot, start, start + QtCore.QPoint(60, 40))
    after = w.curve
    offset = after.points - before.points
    assert np.allclose(offset, offset[0]) and offset[0, 0] > 0 and offset[0, 1] < 0  # right and down on the screen
    px, py = w.curve_view.view_box.viewPixelSize()
    assert offset[0] == pytest.approx((60 * px, -40 * py), rel=0.1)
    assert np.array_equal(after.knots, before.knots)
    assert [entry.curve for entry in w.document.drawing.curves[1:]] == others
    assert w.document.undo_label() == "Move Curve 1"
    w.document.undo()
    assert w.curve == before


def test_esc_puts_a_moved_curve_back_and_a_drag_off_the_line_pans(drawing_window, qtbot):
    from bspline_editor.app.drive import move, pause, press, release

    w = drawing_window
    before = w.curve
    label = w.document.undo_label()
    start, _ = _line_point(w)
    press(w.curve_plot, start)
    pause()
    for step in range(1, 5):
        move(w.curve_plot, start + QtCore.QPoint(15 * step, 10 * step))
        pause()
    assert not np.array_equal(w.curve.points, before.points)
    QTest.keyClick(w, Qt.Key.Key_Escape)
    assert w.curve is before
    release(w.curve_plot, start + QtCore.QPoint(60, 40))
    assert w.curve is before and w.document.undo_label() == label  # no step for the cancelled move
    # a drag in empty space pans the view; the curve stays
    view = w.curve_view.view_rect()
    x0, x1, y0, y1 = view
    empty = xy_point(w, (x0 + 0.03 * (x1 - x0), y0 + 0.05 * (y1 - y0)))
    drag(w.curve_plot, empty, empty + QtCore.QPoint(40, 0))
    assert w.curve is before and w.curve_view.view_rect() != view


def test_the_other_curves_lines_stay_within_half_a_pixel_at_every_zoom(drawing_window):
    from lod_oracle import chord_errors

    from bspline_editor.app.drive import wheel
    from bspline_editor.core import Curve

    w = drawing_window
    x0, x1, y0, y1 = w.curve_view.view_rect()
    cx, cy, r = (x0 + x1) / 2, (y0 + y1) / 2, 0.12 * min(x1 - x0, y1 - y0)
    # a tight S of one cubic span: few samples at first, and it stays wholly in view while zooming in
    s_curve = Curve([(cx - r, cy - r), (cx + 3 * r, cy - r), (cx - 3 * r, cy + r), (cx + r, cy + r)], 3)
    w.document.add_curve(s_curve, "S")
    w.document.activate_curve(0)
    settle(w)
    centre = xy_point(w, (cx, cy))
    worst = 0.0
    for step in range(10):
        wheel(w.curve_plot, centre, 1 if step < 7 else -2)
        settle(w)
        view, pixel = w.curve_view.view_rect(), w.curve_view.pixel_size()
        for key in w.other_curves.keys():
            sampler = w.other_curves.sampler_of(key)
            x, y = w.other_curves.line(key)
            assert np.array_equal(x, sampler.xy[:, 0]) and np.array_equal(y, sampler.xy[:, 1])
            errors = chord_errors(sampler.curve, sampler, view, pixel)
            worst = max(worst, float(errors.max()) if errors.size else 0.0)
    assert worst <= 0.5


def test_distance_to_a_polyline_in_pixels_skips_cut_segments():
    xy = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    assert distance_px(xy, np.array([True, True, False]), (5.0, 2.0), (1.0, 0.5)) == pytest.approx(4.0)
    assert distance_px(xy, np.array([False, True, False]), (5.0, 2.0), (1.0, 1.0)) == pytest.approx(5.0)
    assert distance_px(np.zeros((0, 2)), np.zeros(0, dtype=bool), (0.0, 0.0), (1.0, 1.0)) == np.inf


def test_the_curves_palette_is_apart_from_the_active_blue_the_knots_red_and_black():
    from bspline_editor.colours import ACTIVE_CURVE, CURVE_PALETTE, KNOT_RED, curve_colour

    assert curve_colour(3, active=True) == ACTIVE_CURVE and curve_colour(len(CURVE_PALETTE)) == CURVE_PALETTE[0]
    for colour in CURVE_PALETTE:
        for other in (ACTIVE_CURVE, KNOT_RED, (0, 0, 0), (255, 255, 255)):
            assert np.abs(np.subtract(colour, other)).sum() > 120, (colour, other)
    assert len(set(CURVE_PALETTE)) == len(CURVE_PALETTE)


def test_the_dock_waits_for_a_second_curve_and_edit_new_curve_puts_it_in_view(window):
    assert window.curves_dock.isHidden()  # a drawing of one curve: today's window
    new = window.findChild(QtGui.QAction, "newCurveAction")
    assert new in window.edit_menu.actions()
    new.trigger()
    assert len(window.document.drawing.curves) == 2 and window.curves_dock.isVisible()
    x0, x1, y0, y1 = window.curve_view.view_rect()
    p = window.curve.points
    middle = (p.min(axis=0) + p.max(axis=0)) / 2
    assert x0 < middle[0] < x1 and y0 < middle[1] < y1
    window.findChild(QtGui.QAction, "duplicateCurveAction").trigger()
    copy = window.curve.points
    assert window.document.drawing.names == ("Curve 1", "Curve 2", "Curve 2 copy")
    assert np.allclose(copy - p, (copy - p)[0]) and (copy - p)[0, 0] > 0


def test_show_all_control_polygons_draws_the_other_curves_polygons(drawing_window):
    w = drawing_window
    action = w.findChild(QtGui.QAction, "showAllPolygonsAction")
    assert action in w.view_menu.actions() and not w.other_curves.polygons.isVisible()
    action.trigger()
    assert w.other_curves.polygons.isVisible()
    for slot, entry in enumerate(w.document.drawing.curves[1:]):
        x, y = w.other_curves.polygons.line(slot)
        assert np.array_equal(np.column_stack([x, y]), entry.curve.points)
    action.trigger()
    assert not w.other_curves.polygons.isVisible()


def test_up_and_down_reorder_the_selected_curve_which_stays_active(drawing_window):
    w = drawing_window
    dock = w.curves_dock
    QTest.mouseClick(dock.list_view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, row_point(w, 2))
    QTest.mouseClick(dock.buttons["up"], Qt.MouseButton.LeftButton)
    assert rows(w) == ["Curve 1", "Tiny", "Small"] and w.document.drawing.entry.name == "Tiny" and dock.selected_row() == 1
    QTest.mouseClick(dock.buttons["up"], Qt.MouseButton.LeftButton)
    QTest.mouseClick(dock.buttons["up"], Qt.MouseButton.LeftButton)  # at the top already: nothing
    assert rows(w) == ["Tiny", "Curve 1", "Small"] and dock.selected_row() == 0
    QTest.mouseClick(dock.buttons["down"], Qt.MouseButton.LeftButton)
    assert rows(w) == ["Curve 1", "Tiny", "Small"] and w.document.drawing.active == 1
    # the colours follow the places in the list: the other curves' pens are those of their rows
    colours = [dock.model.data(dock.model.index(i), Qt.ItemDataRole.DecorationRole).getRgb()[:3] for i in (0, 2)]
    pens = [pen.color().getRgb()[:3] for pen in w.other_curves.lines.pens]
    assert pens == colours


def test_a_mouse_click_on_a_row_s_checkbox_shows_and_hides_its_curve(drawing_window):
    w = drawing_window
    view = w.curves_dock.list_view
    rect = view.visualRect(w.curves_dock.model.index(1))
    option = QtWidgets.QStyleOptionViewItem()
    option.initFrom(view)
    option.rect = rect
    option.features |= QtWidgets.QStyleOptionViewItem.ViewItemFeature.HasCheckIndicator
    box = view.style().subElementRect(QtWidgets.QStyle.SubElement.SE_ItemViewItemCheckIndicator, option, view)
    key = w.document.drawing.curves[1].key
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, box.center())
    assert not w.document.drawing.curves[1].visible and key not in w.other_curves.keys()
    assert w.document.undo_label() == "Hide Small" and w.document.drawing.active == 0  # the checkbox only hides
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, box.center())
    assert w.document.drawing.curves[1].visible and key in w.other_curves.keys() and w.document.drawing.active == 0


def test_tab_and_a_row_click_make_curves_active_without_undo_steps(make_window, qtbot):
    """A fresh drawing of two curves (opened: no history): Tab three times and a click on a row change the
    active curve, and leave nothing to undo and the document unmodified."""
    from bspline_editor.drawing import CurveEntry, Drawing

    w = make_window(size=(1400, 900), active=True)
    page = w.document.curve
    w.document.replace(Drawing(curves=[CurveEntry(page, "Curve 1"), CurveEntry(_smaller(page, (0.2, -0.2)), "Small")]))
    settle(w)
    x0, x1, y0, y1 = w.curve_view.view_rect()
    click(w.curve_plot, xy_point(w, (x0 + 0.01 * (x1 - x0), y1 - 0.01 * (y1 - y0))))  # the plot takes the focus
    qtbot.waitUntil(lambda: QtWidgets.QApplication.focusWidget() is w.curve_plot)
    for active in (1, 0, 1):
        QTest.keyClick(w.curve_plot, Qt.Key.Key_Tab)
        assert w.document.drawing.active == active
    assert not w.document.can_undo() and not w.edit_actions.undo_action.isEnabled()
    assert w.basis_view.shows(w.curve) and w.curves_dock.selected_row() == 1
    view = w.curves_dock.list_view
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, row_point(w, 0))
    assert w.document.drawing.active == 0 and w.curve is page
    assert not w.document.can_undo() and not w.document.modified and not w.isWindowModified()


def _empty_point(window, from_px=30.0):
    """A viewport point of the curve plot at least ``from_px`` pixels from every curve's drawn line."""
    box = window.curve_view.view_box
    scale = box.viewPixelSize()
    samplers = [window.curve_view.sampler] + [window.other_curves.sampler_of(k) for k in window.other_curves.keys()]
    x0, x1, y0, y1 = window.curve_view.view_rect()
    for fx in np.linspace(0.1, 0.9, 9):
        for fy in np.linspace(0.1, 0.9, 9):
            xy = (x0 + fx * (x1 - x0), y0 + fy * (y1 - y0))
            if all(distance_px(s.xy, s.connect, xy, scale) > from_px for s in samplers):
                return xy_point(window, xy)
    raise AssertionError("no empty place in the view")


def test_a_pan_near_the_view_lays_no_other_curve_out_again_and_the_lines_stay_within_half_a_pixel(
    make_window, monkeypatch, qtbot
):
    from lod_oracle import chord_errors

    from bspline_editor.app.drive import wheel
    from bspline_editor.core import LodSampler
    from bspline_editor.drawing import CurveEntry, Drawing

    w = make_window(size=(1400, 900))
    wave = examples.wave(12)
    waves = [CurveEntry(wave.with_points(wave.points + (0.4 * i, 0.35 * i)), f"Wave {i}") for i in range(8)]
    w.document.replace(Drawing(curves=waves, active=0))
    w.curve_view.fit()
    settle(w)
    centre = w.curve_plot.viewport().rect().center()
    wheel(w.curve_plot, centre, 3)  # zoomed in: curves cross the view's edges
    settle(w)
    qtbot.waitUntil(lambda: not w.other_curves.refining())  # the lines the zoom left coarse, laid out anew meanwhile
    others = {id(w.other_curves.sampler_of(k)) for k in w.other_curves.keys()}
    laid = []
    original = LodSampler.set_counts
    monkeypatch.setattr(LodSampler, "set_counts", lambda self, *a, **k: (laid.append(id(self)), original(self, *a, **k))[1])
    for dx in (150, -300, 150):  # a sixth of the view right, back and left, and back
        start = _empty_point(w)
        before = w.curve_view.view_rect()
        drag(w.curve_plot, start, start + QtCore.QPoint(dx, 0))
        settle(w)
        assert w.curve_view.view_rect() != before  # the view panned
        view, pixel = w.curve_view.view_rect(), w.curve_view.pixel_size()
        for key in w.other_curves.keys():
            sampler = w.other_curves.sampler_of(key)
            errors = chord_errors(sampler.curve, sampler, view, pixel)
            assert errors.size == 0 or errors.max() <= 0.5
    assert not others & set(laid)  # the samples laid out before the pans still draw the view


def test_a_click_picks_the_nearest_of_many_other_curves(make_window):
    from bspline_editor.drawing import CurveEntry, Drawing

    w = make_window(size=(1400, 900))
    wave = examples.wave(12)
    waves = [CurveEntry(wave.with_points(wave.points + (0.1 * i, 0.6 * i)), f"Wave {i}") for i in range(9)]
    w.document.replace(Drawing(curves=waves, active=0))
    w.curve_view.fit(w.document.drawing.curves)
    settle(w)
    scale = w.curve_view.view_box.viewPixelSize()
    for index in (6, 3, 8):
        xy = _far_sample(w, index)
        key = w.document.drawing.curves[index].key
        others = [w.other_curves.sampler_of(k) for k in w.other_curves.keys() if k != key] + [w.curve_view.sampler]
        assert all(distance_px(s.xy, s.connect, xy, scale) > 4 for s in others)  # nearer to this curve than to any other
        click(w.curve_plot, xy_point(w, xy))
        assert w.document.drawing.active == index
        settle(w)
