"""A blending spline in the two plots, by real input: the blend, its local curves and their points in the curve
plot, the ERBS basis B_k(t) in the basis plot; a drag of a local point (press, moves, release) changes the blend
on the two spans around its knot only, bit for bit elsewhere, one undo step; Esc cancels it; a B-spline again
shows as before."""

import numpy as np
from PySide6 import QtCore
from PySide6.QtTest import QTest

from bspline_editor.app.drive import move, press, release, settle, viewport_point, drag
from bspline_editor.app.plots.erbs_view import SPAN_SAMPLES
from bspline_editor.core import erbs_basis
from bspline_editor.core.erbs.approximation import RELATIVE_TOLERANCE, erbs_size


def lonely_point(erbs, j):
    """The point of local curve ``j`` farthest from every other local control point (so a press takes it)."""
    others = np.concatenate([c.points for k, c in enumerate(erbs.local_curves) if k != j])
    mine = erbs.local_curves[j].points
    gaps = np.hypot(*(mine[:, None, :] - others[None, :, :]).transpose(2, 0, 1)).min(axis=1)
    own = np.hypot(*(mine[:, None, :] - mine[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(own, np.inf)
    return int(np.argmax(np.minimum(gaps, own.min(axis=1))))


def test_the_plots_show_the_blend_its_local_curves_and_the_erbs_basis(blend_window):
    w = blend_window
    erbs = w.document.drawing.entry.erbs
    assert w.erbs_view.shown and w.erbs_basis_view.shown
    assert not w.curve_view.curve_item.isVisible() and not w.curve_view.point_markers.isVisible()
    assert not w.basis_view.curves.isVisible() and not w.basis_view.knot_dots.isVisible()
    samples = w.erbs_view.blend_samples()
    assert samples.shape == (erbs.span_count, SPAN_SAMPLES, 2)
    k = erbs.domain_knots
    t = k[:-1, None] + np.linspace(0, 1, SPAN_SAMPLES)[None, :] * np.diff(k)[:, None]
    assert np.allclose(samples, erbs.evaluate(t.reshape(-1)).reshape(samples.shape), atol=1e-12)
    # every local point is drawn where it is
    for j, c in enumerate(erbs.local_curves):
        for i, p in enumerate(c.points):
            q = w.curve_view.view_box.mapSceneToView(w.erbs_view.local_point_scene_position(j, i))
            assert np.allclose((q.x(), q.y()), p, atol=1e-9)
    # the basis: B_k on two spans each, rising B(w) then falling 1 - B(w); on every span they sum to 1
    functions = w.erbs_basis_view.functions()
    assert len(functions) == len(k)
    for index, (tt, y) in enumerate(functions):
        lo, hi = k[max(index - 1, 0)], k[min(index + 1, len(k) - 1)]
        assert tt.min() == lo and tt.max() == hi and y.max() == 1.0 and y.min() == 0.0
    inner_t, inner_y = functions[3]
    w_left = (inner_t[: len(inner_t) // 2] - k[2]) / (k[3] - k[2])
    assert np.allclose(inner_y[: len(inner_t) // 2], erbs_basis(w_left)[0], atol=1e-15)


def test_a_local_point_drag_changes_the_blend_on_two_spans_only_in_one_undo_step(blend_window):
    w = blend_window
    before = w.document.drawing
    erbs = before.entry.erbs
    j = 4
    i = lonely_point(erbs, j)
    drawn_before = w.erbs_view.blend_samples().copy()
    start = viewport_point(w.curve_plot, w.erbs_view.local_point_scene_position(j, i))
    moves = []
    drag(w.curve_plot, start, QtCore.QPoint(start.x() + 40, start.y() - 30), during=lambda step: moves.append(w.document.in_gesture))
    assert all(moves)
    after = w.document.drawing.entry.erbs
    assert after is not erbs
    assert not np.array_equal(after.local_curves[j].points[i], erbs.local_curves[j].points[i])
    assert all(a == b for k, (a, b) in enumerate(zip(after.local_curves, erbs.local_curves)) if k != j)
    # the blend: spans j - 1 and j (around knot t_j) change, every other sample is the same, bit for bit
    drawn = w.erbs_view.blend_samples()
    changed = [s for s in range(len(drawn)) if not np.array_equal(drawn[s], drawn_before[s])]
    assert changed == [j - 1, j]
    k = erbs.domain_knots
    t = np.linspace(k[0], k[-1], 4001)
    outside = (t <= k[j - 1]) | (t >= k[j + 1])
    assert np.array_equal(after.evaluate(t[outside]), erbs.evaluate(t[outside]))
    assert not np.array_equal(after.evaluate(t[~outside]), erbs.evaluate(t[~outside]))
    # one undo step; the entry's B-spline is the new blend's approximation
    assert w.document.undo_label() == f"Move point {i} of local curve {j}"
    entry = w.document.drawing.entry
    assert np.hypot(*(entry.curve.evaluate(t) - after.evaluate(t)).T).max() <= 1.01 * RELATIVE_TOLERANCE * erbs_size(erbs)
    w.document.undo()
    assert w.document.drawing == before
    assert np.array_equal(w.erbs_view.blend_samples(), drawn_before)


def test_esc_cancels_a_local_point_drag(blend_window):
    w = blend_window
    before = w.document.drawing
    erbs = before.entry.erbs
    i = lonely_point(erbs, 2)
    start = viewport_point(w.curve_plot, w.erbs_view.local_point_scene_position(2, i))
    press(w.curve_plot, start)
    for step in range(1, 6):
        move(w.curve_plot, QtCore.QPoint(start.x() + 6 * step, start.y() + 4 * step))
    assert w.document.in_gesture and w.document.drawing.entry.erbs is not erbs
    QTest.keyClick(w, QtCore.Qt.Key.Key_Escape)
    release(w.curve_plot, QtCore.QPoint(start.x() + 30, start.y() + 20))
    assert w.document.drawing is before and not w.document.in_gesture
    assert w.document.undo_label() == "Make blending spline"


def test_a_b_spline_again_is_drawn_and_edited_as_before(blend_window):
    w = blend_window
    w.document.undo()  # back to the page's B-spline
    settle(w)
    assert not w.erbs_view.shown and not w.erbs_basis_view.shown
    assert w.curve_view.curve_item.isVisible() and w.curve_view.point_markers.isVisible()
    assert w.basis_view.curves.isVisible() and w.basis_view.knot_dots.isVisible()
    start = viewport_point(w.curve_plot, w.curve_view.point_scene_position(3))
    drag(w.curve_plot, start, QtCore.QPoint(start.x() + 30, start.y() + 10))
    assert w.document.undo_label() == "Move point p3"


def test_the_parameters_in_the_side_menu_redraw_b_at_once_one_undo_step_each(blend_window, qtbot):
    w = blend_window
    group = w.erbs_parameters
    assert all(box.isEnabled() for box in group.boxes.values())
    assert group.boxes["lam"].value() == 0.5
    erbs = w.document.drawing.entry.erbs
    before = [y.copy() for _, y in w.erbs_basis_view.functions()]
    box = group.boxes["alpha"]
    box.setFocus()
    box.lineEdit().selectAll()
    QTest.keyClicks(box.lineEdit(), "2.5")
    QTest.keyClick(box.lineEdit(), QtCore.Qt.Key.Key_Return)
    new = w.document.drawing.entry.erbs
    assert new.parameters["alpha"] == 2.5 and new.local_curves == erbs.local_curves
    after = w.erbs_basis_view.functions()
    w_mid = np.linspace(0, 1, 64)
    assert np.allclose(after[3][1][64:], 1 - erbs_basis(w_mid, 0, alpha=2.5)[0], atol=1e-13)
    assert not np.allclose(after[3][1], before[3])
    assert w.document.undo_label() == "Set α = 2.5"
    t = np.linspace(*new.domain, 1001)
    tolerance = RELATIVE_TOLERANCE * erbs_size(new)
    assert np.hypot(*(w.document.curve.evaluate(t) - new.evaluate(t)).T).max() <= 1.01 * tolerance  # it follows
    w.document.undo()
    assert group.boxes["alpha"].value() == 1.0 and w.document.drawing.entry.erbs == erbs
    w.document.undo()  # a B-spline: the boxes are off
    assert not any(box.isEnabled() for box in group.boxes.values())


def test_a_double_click_on_the_blend_does_not_edit_its_b_spline(blend_window):
    from bspline_editor.app.drive import double_click

    w = blend_window
    before = w.document.drawing
    samples = w.erbs_view.blend_samples()
    xy = samples[3, SPAN_SAMPLES // 3]
    scene = w.curve_view.view_box.mapViewToScene(QtCore.QPointF(float(xy[0]), float(xy[1])))
    double_click(w.curve_plot, viewport_point(w.curve_plot, scene))
    assert w.document.drawing is before  # no knot inserted into the approximation, still a blending spline
