"""Snapping on a blending spline, by real input, as on a B-spline: with View ▸ Snap to grid on, a local control
point dragged goes to the grid's crossings and a knot dot of the ERBS basis to multiples of the knot step (or as
near one as its neighbours allow), live during the drag and at the release; with snapping off neither snaps."""

import numpy as np
from PySide6 import QtCore

from bspline_editor.app.drive import drag, viewport_point
from test_window_erbs_views import lonely_point


def on_step(value, step):
    return abs(value / step - round(value / step)) < 1e-9


def _local_point(w, j):
    i = lonely_point(w.document.drawing.entry.erbs, j)
    return i, viewport_point(w.curve_plot, w.erbs_view.local_point_scene_position(j, i))


def test_a_local_point_drag_snaps_to_the_grid(blend_window):
    w = blend_window
    w.snap_controls.grid_spin.setValue(0.5)
    w.snap_controls.action.setChecked(True)
    j = 4
    i, start = _local_point(w, j)
    before = w.document.drawing.entry.erbs.local_curves[j].points[i].copy()
    seen = []
    drag(w.curve_plot, start, QtCore.QPoint(start.x() + 61, start.y() + 37), steps=6,
         during=lambda step: seen.append(tuple(w.document.drawing.entry.erbs.local_curves[j].points[i])))
    x, y = w.document.drawing.entry.erbs.local_curves[j].points[i]
    assert (x, y) != tuple(before) and on_step(x, 0.5) and on_step(y, 0.5)
    assert seen and all(on_step(a, 0.5) and on_step(b, 0.5) for a, b in seen)  # live too
    assert w.document.undo_label() == f"Move point {i} of local curve {j}"


def test_without_snapping_a_local_point_goes_where_the_mouse_takes_it(blend_window):
    w = blend_window
    w.snap_controls.grid_spin.setValue(0.5)
    j = 4
    i, start = _local_point(w, j)
    drag(w.curve_plot, start, QtCore.QPoint(start.x() + 61, start.y() + 37), steps=6)
    x, y = w.document.drawing.entry.erbs.local_curves[j].points[i]
    assert not (on_step(x, 0.5) and on_step(y, 0.5))


def test_a_knot_drag_snaps_to_the_knot_step_and_stops_short_of_a_neighbour(blend_window):
    w = blend_window
    w.snap_controls.knot_step_spin.setValue(0.25)
    w.snap_controls.action.setChecked(True)
    k = 4
    knots = w.document.drawing.entry.erbs.domain_knots.copy()
    basis = w.erbs_basis_view
    start = viewport_point(w.basis_plot, basis.knot_scene_position(k))
    seen = []
    drag(w.basis_plot, start, QtCore.QPoint(start.x() + 29, start.y()), steps=6,
         during=lambda step: seen.append(w.document.drawing.entry.erbs.domain_knots[k]))
    t = w.document.drawing.entry.erbs.domain_knots[k]
    assert t != knots[k] and knots[k - 1] < t < knots[k + 1] and on_step(t, 0.25)
    assert all(on_step(v, 0.25) for v in seen)
    # far past the neighbour: the nearest multiple is beyond it, the knot stops the rule's gap short of it
    start = viewport_point(w.basis_plot, basis.knot_scene_position(k))
    drag(w.basis_plot, start, QtCore.QPoint(start.x() + 400, start.y()))
    after = w.document.drawing.entry.erbs.domain_knots
    assert knots[k + 1] - 0.01 < after[k] < knots[k + 1] and np.array_equal(np.delete(after, k), np.delete(knots, k))
