"""The curvature graph in the basis plot's place, by real input: the side menu's toggle, a real drag of a
control point, the graph's κ(t) against the core's, the knots marked; off again shows the basis functions."""

import numpy as np
import pytest
from PySide6 import QtCore, QtWidgets

from PySide6.QtTest import QTest

from bspline_editor.app.drive import drag, settle, viewport_point
from bspline_editor.core import curvature


def click_toggle(window, qtbot):
    """A click on the side menu's toggle (scrolled into view first, as a user would)."""
    box = window.findChild(QtWidgets.QCheckBox, "curvatureGraphToggle")
    for area in window.side_menu.findChildren(QtWidgets.QScrollArea):
        area.ensureWidgetVisible(box)
    qtbot.waitUntil(box.isVisible)
    QTest.mouseClick(box, QtCore.Qt.MouseButton.LeftButton, pos=box.rect().center())
    return box


def kappa_matches(window):
    """The graph's κ is the core's at every sample; a sample at the right end of its span takes the span's own
    piece (the left limit, 1 ulp before the knot: at a knot of a quadratic κ jumps)."""
    graph = window.curvature_graph
    t, kappa = graph.data()
    curve = window.document.curve
    right_end = curve.knots[graph.sampler.block + curve.degree + 1]
    expected = curvature(curve, np.where(t == right_end, np.nextafter(t, -np.inf), t))
    return len(t) > 0 and np.allclose(kappa, expected, rtol=1e-9, atol=1e-9 * max(1.0, float(np.abs(expected).max())))


def test_the_toggle_shows_the_curvature_graph_which_follows_a_real_drag_and_gives_back_the_basis_plot(window, qtbot):
    graph = window.curvature_graph
    assert graph.stack.currentWidget() is window.basis_plot
    box = click_toggle(window, qtbot)
    assert box.isChecked()
    qtbot.waitUntil(lambda: graph.plot_widget.isVisible() and not window.basis_plot.isVisible())
    settle(window)
    assert kappa_matches(window)
    # the knots in the domain are marked: a dot on κ = 0 and a vertical line each
    x, y = graph.knot_lines.line()
    knots = np.unique(window.document.curve.knot_values_in_domain())
    assert np.array_equal(np.unique(x), knots)
    assert np.array_equal(graph.knot_dots.positions(), np.column_stack([knots, np.zeros(len(knots))]))
    before = window.document.curve
    start = viewport_point(window.curve_plot, window.curve_view.point_scene_position(3))
    seen = []
    drag(window.curve_plot, start, start + QtCore.QPoint(40, -30), steps=6, during=lambda i: seen.append(kappa_matches(window)))
    assert window.document.curve is not before
    assert all(seen)  # live: at every move the graph is the dragged curve's
    assert kappa_matches(window)
    assert not np.allclose(curvature(before, graph.data()[0]), graph.data()[1])
    QTest.mouseClick(box, QtCore.Qt.MouseButton.LeftButton, pos=box.rect().center())
    qtbot.waitUntil(lambda: window.basis_plot.isVisible() and not graph.plot_widget.isVisible())
    assert not box.isChecked() and graph.stack.currentWidget() is window.basis_plot
    assert window.basis_view.shows(window.document.curve)


def test_the_graph_catches_up_with_edits_made_while_it_was_hidden(window, qtbot):
    graph = window.curvature_graph
    curve = window.document.curve
    window.document.apply(curve.with_points(curve.points * [1.0, 1.7]), "Stretch")
    graph.set_shown(True)
    settle(window)
    assert kappa_matches(window)
    graph.set_shown(False)
    window.document.undo()
    graph.set_shown(True)
    assert kappa_matches(window)


def test_a_knot_drag_lays_the_graph_out_again_and_it_still_matches(window, qtbot):
    graph = window.curvature_graph
    graph.set_shown(True)
    settle(window)
    curve = window.document.curve
    lo, hi = curve.domain
    window.document.apply(curve.insert_knot(lo + 0.41 * (hi - lo)), "Insert knot")
    assert kappa_matches(window)
    x, _ = graph.knot_lines.line()
    assert np.isclose(x, lo + 0.41 * (hi - lo)).any() and np.isclose(graph.knot_dots.positions()[:, 0], lo + 0.41 * (hi - lo)).any()


def test_a_thousand_knots_get_dots_only(window):
    from bspline_editor import examples

    graph = window.curvature_graph
    graph.set_shown(True)
    window.document.replace(examples.wave(1000, 3))
    settle(window)
    assert len(graph.knot_lines.line()[0]) == 0 and len(graph.knot_dots) == len(np.unique(window.document.curve.knot_values_in_domain()))
    assert kappa_matches(window)


@pytest.mark.parametrize("kind", ["closed", "rational", "degree 1", "coinciding points"])
def test_the_graph_matches_the_core_on_closed_rational_polygonal_and_singular_curves(window, kind):
    from bspline_editor import examples
    from bspline_editor.core import Curve

    curve = {
        "closed": examples.wave(12, 3, closed=True),
        "rational": examples.circle(2.0),
        "degree 1": Curve([[0, 0], [1, 1], [2, 0], [3, 1]], 1),
        "coinciding points": Curve([[0, 0], [0, 0], [1, 1], [2, 0], [3, 1]], 3),  # C'(0) = 0
    }[kind]
    window.curvature_graph.set_shown(True)
    window.document.replace(curve)
    settle(window)
    assert kappa_matches(window)
    t, kappa = window.curvature_graph.data()
    assert np.isfinite(kappa).all()
    if kind == "rational":
        assert np.allclose(kappa, 0.5)  # a circle of radius 2, run counter-clockwise


def test_a_new_y_range_keeps_the_samples_and_a_new_t_range_plans_them_again(window, monkeypatch):
    graph = window.curvature_graph
    graph.set_shown(True)
    settle(window)
    plans = []
    real = graph._plan
    monkeypatch.setattr(graph, "_plan", lambda *args: plans.append(args) or real(*args))
    graph.view_box.setYRange(-7.0, 9.0, padding=0.0)
    assert plans == []
    lo, hi = window.document.curve.domain
    graph.view_box.setXRange(lo, lo + 0.3 * (hi - lo), padding=0.0)
    assert plans and kappa_matches(window)


def test_the_fit_quantiles_are_numpys_to_the_bit():
    from bspline_editor.app.plots.curvature_graph import FIT_QUANTILE, _quantiles

    rng = np.random.default_rng(5)
    for n in [*range(1, 40), 1994, 4097]:
        values = rng.standard_cauchy(n)
        q = (FIT_QUANTILE, 1.0 - FIT_QUANTILE)
        assert np.array_equal(_quantiles(values, q), np.quantile(values, q))


def test_the_graph_line_is_drawn_without_antialiasing_only_while_a_drag_moves_the_curve(window, qtbot):
    graph = window.curvature_graph
    click_toggle(window, qtbot)
    qtbot.waitUntil(lambda: graph.plot_widget.isVisible())
    settle(window)
    assert graph.graph.antialias  # (the page's curve: a few hundred samples)
    start = viewport_point(window.curve_plot, window.curve_view.point_scene_position(3))
    smooth = []
    drag(window.curve_plot, start, start + QtCore.QPoint(40, -30), steps=6, during=lambda i: smooth.append(graph.graph.antialias))
    assert smooth and not any(smooth[1:])  # level of detail while the point moves (the first step starts the drag)
    assert graph.graph.antialias and kappa_matches(window)  # smooth again at the drag's end, the dragged curve's κ
