"""A blending spline's local curves and knots by real input: the handle at a knot point moves, turns or scales its
whole local curve (press, moves, release), the blend changing on the two spans around the knot only; a knot dot of
the basis plot is dragged between its neighbours; each drag is one undo step and Esc puts it back."""

import math

import numpy as np
import pytest
from PySide6 import QtCore
from PySide6.QtTest import QTest

from bspline_editor.colours import BASIS_COLOURS
from bspline_editor.app.drive import drag, move, press, release, settle, viewport_point
from bspline_editor.editing.erbs_moves import knot_point


def handle_point(w, j, kind):
    """Where a press grabs part ``kind`` of local curve ``j``'s handle (the square on its outline)."""
    return viewport_point(w.curve_plot, w.erbs_view.handles.grab_position(j, kind))


def handle_centre(w, j):
    return viewport_point(w.curve_plot, w.erbs_view.handles.scene_position(j, "move"))


def clear_handle(w, kinds, among=range(1, 7)):
    """The local curve (of ``among``) whose parts ``kinds`` lie farthest (in pixels) from every local control point,
    so that a press there takes the handle (a control point over it would take the press)."""
    erbs = w.document.drawing.entry.erbs
    points = np.array([[q.x(), q.y()] for q in (w.erbs_view.local_point_scene_position(j, i)
                       for j, c in enumerate(erbs.local_curves) for i in range(c.n))])  # fmt: skip

    def room(j):
        parts = [w.erbs_view.handles.scene_position(j, kind) for kind in kinds]
        return min(np.hypot(*(points - (p.x(), p.y())).T).min() for p in parts)

    return max(among, key=room)


def data_point(w, pixel):
    scene = w.curve_plot.mapToScene(pixel)
    p = w.curve_view.view_box.mapSceneToView(scene)
    return np.array([p.x(), p.y()])


def test_every_local_curve_has_a_handle_at_its_knot_point(blend_window):
    w = blend_window
    erbs = w.document.drawing.entry.erbs
    handles = w.erbs_view.handles
    assert len(handles) == len(erbs.local_curves) and handles.isVisible()
    for j in range(len(handles)):
        assert np.allclose(data_point(w, handle_centre(w, j)), knot_point(erbs, j), atol=0.05)


def test_dragging_a_handle_moves_the_local_curve_and_changes_two_spans_only(blend_window):
    w = blend_window
    before = w.document.drawing
    erbs = before.entry.erbs
    j = 4
    drawn_before = w.erbs_view.blend_samples().copy()
    start = handle_point(w, j, "move")
    end = QtCore.QPoint(start.x() + 50, start.y() - 40)
    moves = []
    drag(w.curve_plot, start, end, during=lambda step: moves.append(w.document.in_gesture))
    assert all(moves)
    after = w.document.drawing.entry.erbs
    offset = data_point(w, end) - data_point(w, start)
    assert np.allclose(after.local_curves[j].points, erbs.local_curves[j].points + offset, atol=1e-9)
    assert all(a is b for k, (a, b) in enumerate(zip(after.local_curves, erbs.local_curves)) if k != j)
    drawn = w.erbs_view.blend_samples()
    assert [s for s in range(len(drawn)) if not np.array_equal(drawn[s], drawn_before[s])] == [j - 1, j]
    # the handle went along with its knot point
    assert np.allclose(data_point(w, handle_centre(w, j)), knot_point(after, j), atol=0.05)
    assert w.document.undo_label() == f"Move local curve {j}"
    assert "Move local curve 4 by" in w.statusBar().currentMessage()
    w.document.undo()
    assert w.document.drawing == before
    assert np.array_equal(w.erbs_view.blend_samples(), drawn_before)


def test_the_satellites_turn_and_scale_the_local_curve_about_its_knot_point(blend_window):
    w = blend_window
    erbs = w.document.drawing.entry.erbs
    j = clear_handle(w, ("turn", "scale"))
    centre = knot_point(erbs, j)
    hub = handle_centre(w, j)
    start = handle_point(w, j, "turn")
    # a quarter turn on the screen round the hub (y down: (x, y) -> (y, -x) is anticlockwise)
    arm = start - hub
    end = QtCore.QPoint(hub.x() + arm.y(), hub.y() - arm.x())
    drag(w.curve_plot, start, end, steps=12)
    turned = w.document.drawing.entry.erbs
    expected = math.atan2(*(data_point(w, end) - centre)[::-1]) - math.atan2(*(data_point(w, start) - centre)[::-1])
    c, s = math.cos(expected), math.sin(expected)
    want = (erbs.local_curves[j].points - centre) @ np.array([[c, -s], [s, c]]).T + centre
    assert np.allclose(turned.local_curves[j].points, want, atol=1e-9)
    assert abs(math.degrees(expected) - 90) < 3
    assert np.allclose(knot_point(turned, j), centre, atol=1e-9)  # a turn keeps the knot point
    assert w.document.undo_label() == f"Turn local curve {j}"
    settle(w)
    # scaling: the diamond dragged to twice its distance from the knot point
    hub = handle_centre(w, j)
    start = handle_point(w, j, "scale")
    end = hub + 2 * (start - hub)
    drag(w.curve_plot, start, end)
    scaled = w.document.drawing.entry.erbs
    factor = np.hypot(*(data_point(w, end) - centre)) / np.hypot(*(data_point(w, start) - centre))
    assert 1.8 < factor < 2.2
    assert np.allclose(scaled.local_curves[j].points, (turned.local_curves[j].points - centre) * factor + centre, atol=1e-9)
    assert w.document.undo_label() == f"Scale local curve {j}"
    w.document.undo()
    w.document.undo()
    assert w.document.drawing.entry.erbs == erbs


def test_a_control_point_on_a_knot_point_is_taken_at_its_centre_the_square_by_its_outline(blend_window):
    w = blend_window
    erbs = w.document.drawing.entry.erbs
    j = 4
    # the page's curve has degree 2: local curve j - 1 (its Taylor polynomial) ends on the knot point of local curve j
    assert np.allclose(erbs.local_curves[j - 1].points[-1], knot_point(erbs, j), atol=1e-12)
    centre = handle_centre(w, j)
    drag(w.curve_plot, centre, QtCore.QPoint(centre.x() + 30, centre.y() + 20))
    assert w.document.undo_label() == f"Move point 3 of local curve {j - 1}"
    w.document.undo()
    settle(w)
    start = handle_point(w, j, "move")
    assert 6 <= np.hypot(*(np.array(start.toTuple()) - centre.toTuple())) <= 11
    drag(w.curve_plot, start, QtCore.QPoint(start.x() + 30, start.y() + 20))
    assert w.document.undo_label() == f"Move local curve {j}"


def test_esc_during_a_handle_drag_puts_the_local_curve_back(blend_window):
    w = blend_window
    before = w.document.drawing
    start = handle_point(w, 2, "move")
    press(w.curve_plot, start)
    for step in range(1, 6):
        move(w.curve_plot, QtCore.QPoint(start.x() + 6 * step, start.y() + 4 * step))
    assert w.document.in_gesture and w.document.drawing is not before
    QTest.keyClick(w, QtCore.Qt.Key.Key_Escape)
    release(w.curve_plot, QtCore.QPoint(start.x() + 30, start.y() + 20))
    assert w.document.drawing is before and not w.document.in_gesture
    assert w.document.undo_label() == "Make blending spline"


def test_dragging_a_knot_dot_moves_the_knot_between_its_neighbours_in_one_undo_step(blend_window):
    w = blend_window
    before = w.document.drawing
    erbs = before.entry.erbs
    k = 4
    knots = erbs.domain_knots
    functions_before = [y.copy() for _, y in w.erbs_basis_view.functions()]
    start = viewport_point(w.basis_plot, w.erbs_basis_view.knot_scene_position(k))
    # far to the right: the knot stops short of its right neighbour
    right = viewport_point(w.basis_plot, w.erbs_basis_view.knot_scene_position(k + 1))
    seen = []
    end = QtCore.QPoint(right.x() + 40, start.y())
    drag(w.basis_plot, start, end, during=lambda step: seen.append(w.document.drawing.entry.erbs.domain_knots[k]))
    after = w.document.drawing.entry.erbs
    assert knots[k] < after.domain_knots[k] < knots[k + 1]
    assert after.domain_knots[k] == max(seen)
    assert knots[k + 1] - after.domain_knots[k] == pytest.approx(1e-3 * (knots[k + 1] - knots[k - 1]))
    assert np.array_equal(np.delete(after.domain_knots, k), np.delete(knots, k))
    assert all(c.domain == after.interval(j) for j, c in enumerate(after.local_curves))
    # the basis plot and the blend follow
    tt, _ = w.erbs_basis_view.functions()[k]
    assert tt.max() == after.domain_knots[k + 1] and after.domain_knots[k] in tt
    samples = w.erbs_view.blend_samples()
    assert np.allclose(samples[k, 0], after.evaluate([after.domain_knots[k]])[0], atol=1e-12)
    assert w.document.undo_label() == f"Move knot {k} of the blending spline"
    w.document.undo()
    assert w.document.drawing == before
    assert all(np.array_equal(a, b) for (_, a), b in zip(w.erbs_basis_view.functions(), functions_before))


def test_esc_during_a_knot_drag_puts_it_back_and_the_ends_stay(blend_window):
    w = blend_window
    before = w.document.drawing
    start = viewport_point(w.basis_plot, w.erbs_basis_view.knot_scene_position(2))
    press(w.basis_plot, start)
    for step in range(1, 5):
        move(w.basis_plot, QtCore.QPoint(start.x() + 5 * step, start.y()))
    assert w.document.in_gesture and w.document.drawing.entry.erbs.domain_knots[2] != before.entry.erbs.domain_knots[2]
    QTest.keyClick(w, QtCore.Qt.Key.Key_Escape)
    release(w.basis_plot, QtCore.QPoint(start.x() + 20, start.y()))
    assert w.document.drawing is before and not w.document.in_gesture
    end = viewport_point(w.basis_plot, w.erbs_basis_view.knot_scene_position(0))
    drag(w.basis_plot, end, QtCore.QPoint(end.x() + 30, end.y()))
    assert w.document.drawing.entry.erbs.domain_knots[0] == before.entry.erbs.domain_knots[0]
    assert w.document.undo_label() == "Make blending spline"


def drawn_as(overlay, functions):
    """The overlay's dashed lines are ``functions``, function ``i`` with pen ``i % pens``."""
    pens = len(BASIS_COLOURS)
    for g in range(pens):
        x, y = overlay.lines.line(g)
        mine = functions[g::pens] or [(np.zeros(0), np.zeros(0))]
        if not np.array_equal(x, np.concatenate([t for t, _ in mine])):
            return False
        if not np.array_equal(y, np.concatenate([v for _, v in mine])):
            return False
    return True


def test_the_overlay_draws_the_b_spline_basis_of_the_same_knots(blend_window, qtbot):
    from bspline_editor.core import basis_matrix

    w = blend_window
    overlay = w.erbs_overlay
    erbs = w.document.drawing.entry.erbs
    assert overlay.controls.isVisible() and not overlay.shown
    assert overlay.degree_box.value() == 3  # the local curves' degree
    box = overlay.checkbox
    qtbot.mouseClick(box, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(8, box.height() // 2))
    assert box.isChecked() and overlay.shown
    k = erbs.domain_knots
    functions = overlay.functions()
    assert len(functions) == len(k) + 3 - 1  # N + d - 1 functions of the clamped knots
    knots = np.concatenate([[k[0]] * 3, k, [k[-1]] * 3])
    for i, (t, y) in enumerate(functions):
        assert np.allclose(y, basis_matrix(knots, 3, t)[:, i], atol=1e-14)
        assert t.min() == knots[i] and t.max() == knots[i + 4]
    assert drawn_as(overlay, functions)
    # another degree redraws; a knot drag redraws at once (N_{2,2} ends at t_3: knots[2 + 2 + 1] = domain knot 3)
    overlay.degree_box.setValue(2)
    assert len(overlay.functions()) == len(k) + 1 and drawn_as(overlay, overlay.functions())
    start = viewport_point(w.basis_plot, w.erbs_basis_view.knot_scene_position(3))
    press(w.basis_plot, start)
    for step in range(1, 4):
        move(w.basis_plot, QtCore.QPoint(start.x() + 5 * step, start.y()))
    moved = w.document.drawing.entry.erbs
    assert moved.domain_knots[3] > k[3]
    assert overlay.functions()[2][0].max() == moved.domain_knots[3] and drawn_as(overlay, overlay.functions())
    release(w.basis_plot, QtCore.QPoint(start.x() + 15, start.y()))
    # a B-spline hides it all
    w.document.undo()
    w.document.undo()  # the page's B-spline
    assert not overlay.shown and not overlay.controls.isVisible()


@pytest.mark.parametrize("closed", [False, True])
def test_the_overlay_basis_sums_to_one_on_the_domain(closed):
    from bspline_editor.app.plots.erbs_bspline_overlay import bspline_knots
    from bspline_editor.core import Curve, ErbsCurve, basis_matrix

    points = np.array([[0, 0], [2, -1], [4, 0], [4, 3], [1, 4], [-1, 2]], float)
    erbs = ErbsCurve.from_curve(Curve(points, 3, closed=closed), 2)
    for degree in (1, 2, 3, 7):
        knots = bspline_knots(erbs, degree)
        assert knots[degree] == erbs.domain[0] and knots[-degree - 1] == erbs.domain[1]
        t = np.linspace(*erbs.domain, 301)
        assert np.allclose(basis_matrix(knots, degree, t).sum(axis=1), 1.0, atol=1e-13)
