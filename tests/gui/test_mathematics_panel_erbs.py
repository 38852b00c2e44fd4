"""The matrix panel of a blending spline, by real input: the cursor dragged in the basis plot and a local control
point dragged in the curve plot; the panel shows w, B(w) with both integrals, the two local curves' points and the
blend beside the page's T_1, and its numbers are the core's (erbs_blend_at, ErbsCurve.evaluate) at every step."""

import numpy as np
import pytest
from PySide6 import QtCore

from bspline_editor.app.drive import drag, settle, viewport_point
from bspline_editor.app.mathematics.rich_text import num
from bspline_editor.core.erbs.blend_at import erbs_blend_at
from construction_window import cursor_point, t_to_viewport_x
from test_window_erbs_views import lonely_point


def _shown(w, qtbot):
    """The panel's numbers once its deferred update is done."""
    qtbot.waitUntil(lambda: not w.math_panel.pending)
    return w.math_panel.blend


def _assert_core_numbers(w, qtbot):
    erbs = w.document.drawing.entry.erbs
    t = w.math.t
    at = _shown(w, qtbot)
    want = erbs_blend_at(erbs, t)
    assert at.t == t and at.knot_index == want.knot_index and at.local_indices == want.local_indices
    assert (at.omega, at.basis, at.integral, at.total) == (want.omega, want.basis, want.integral, want.total)
    for name in ("left_point", "right_point", "point", "linear_point"):
        assert np.array_equal(getattr(at, name), getattr(want, name)), name
    assert np.array_equal(at.point, erbs.evaluate([t])[0])
    assert np.array_equal(w.math.marker.point, at.point)  # C(t) is drawn on the blend
    text = w.math_panel.plain_text()
    for value in (at.omega, at.basis, *at.blend_weights, *at.point, *at.left_point, *at.right_point):
        assert num(value, 4) in text
    assert f"{num(at.integral, 6)} / {num(at.total, 6)}" in text
    assert f"in span k = {at.knot_index}" in text and "T1(ω)" in text
    return at


def test_the_panel_follows_the_cursor_over_a_blending_spline(blend_window, qtbot):
    w = blend_window
    w.math.set_t(1.5)
    settle(w)
    assert w.math_panel.form is None and w.math_panel.blend is not None
    start = cursor_point(w, 1.5)
    seen = []
    end = QtCore.QPoint(t_to_viewport_x(w, 3.6), start.y())
    drag(w.basis_plot, start, end, steps=6, during=lambda i: seen.append(_assert_core_numbers(w, qtbot).knot_index))
    assert w.math.t == pytest.approx(3.6, abs=0.05)
    assert seen[0] == 2 and seen[-1] == 4  # spans [1, 2] .. [3, 4]: k counts the knots t_1 = 0, t_2 = 1, ..
    at = _assert_core_numbers(w, qtbot)
    assert at.span == (3.0, 4.0) and at.local_indices == (3, 4)


def test_the_panel_follows_a_local_point_drag_live(blend_window, qtbot):
    w = blend_window
    erbs = w.document.drawing.entry.erbs
    j = 4  # local curve 4 belongs to the knot t_5 = 4 and reaches over [3, 5]
    w.math.set_t(4.4)
    before = _assert_core_numbers(w, qtbot)
    assert before.local_indices == (4, 5)
    i = lonely_point(erbs, j)
    start = viewport_point(w.curve_plot, w.erbs_view.local_point_scene_position(j, i))
    points = []

    def during(step):
        assert w.document.in_gesture
        points.append(_assert_core_numbers(w, qtbot).left_point)

    drag(w.curve_plot, start, QtCore.QPoint(start.x() + 40, start.y() - 30), steps=5, during=during)
    assert not np.array_equal(points[-1], before.left_point)
    assert len({tuple(p) for p in points}) == len(points)  # every move showed new numbers
    after = _assert_core_numbers(w, qtbot)
    assert not np.array_equal(after.point, before.point) and np.array_equal(after.right_point, before.right_point)
    w.document.undo()
    again = _assert_core_numbers(w, qtbot)
    assert np.array_equal(again.point, before.point)


def test_a_b_spline_again_shows_its_matrix_form(blend_window, qtbot):
    w = blend_window
    w.math.set_t(2.5)
    assert _shown(w, qtbot) is not None
    w.document.undo()  # Make blending spline undone: the page's curve
    assert _shown(w, qtbot) is None
    form = w.math_panel.form
    assert form is not None and form.t == w.math.t
    assert np.array_equal(w.math.marker.point, w.document.curve.evaluate([w.math.t])[0])
    assert "Weights" in w.math_panel.plain_text()
