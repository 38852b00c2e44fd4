"""The views' level of detail and linking: drawn points bounded by the screen, resampled on zoom."""

import numpy as np

from bspline_editor import examples
from bspline_editor.app import MainWindow
from bspline_editor.app.drive import settle


def make(qtbot, curve=None):
    w = MainWindow(curve)
    qtbot.addWidget(w)
    w.resize(1400, 900)
    w.show()
    qtbot.waitExposed(w)
    settle(w)
    return w


def drawn_points(window):
    curves = window.basis_view.curves
    basis = sum(len(curves.line(c)[0]) for c in range(len(curves.pens)))
    return basis, len(window.curve_view.curve_item.getData()[0])


def test_drawn_points_are_bounded_by_the_screen_not_by_n(qtbot):
    small = drawn_points(make(qtbot, examples.wave(10, 3)))
    big = drawn_points(make(qtbot, examples.wave(1000, 3)))
    # 1000 functions of 4 pieces each, but about one span per pixel: a few points per piece
    assert big[0] < 40 * 1400 and big[1] < 20 * 1400
    assert small[0] > 1000  # a few spans: many samples each, smooth


def test_zooming_resamples_the_visible_spans(qtbot):
    w = make(qtbot)
    view = w.curve_view
    before = view.sampler.counts.copy()
    view.view_box.setRange(xRange=(2.8, 3.2), yRange=(1.5, 1.9), padding=0)
    settle(w)
    after = view.sampler.counts
    assert after.max() > before.max()
    x, y = view.curve_item.getData()
    assert np.allclose(np.column_stack([x, y]), w.curve.evaluate(view.sampler.t), atol=1e-12)
    # spans far outside the view get the minimum
    assert after[-1] == 2


def test_zooming_the_t_axis_resamples_the_basis(qtbot):
    w = make(qtbot, examples.wave(200, 3))
    view = w.basis_view
    total_before = view.sampler.sample_count
    view.view_box.setRange(xRange=(100, 104), padding=0)
    settle(w)
    counts = view.sampler.counts
    assert counts[100] > 20 and counts[0] == 2
    assert view.sampler.sample_count < total_before + 2000


def test_one_document_feeds_both_plots(qtbot):
    w = make(qtbot)
    k = np.array(w.curve.knots)
    k[6] = 4.5
    curves = w.basis_view.curves
    basis_before = [np.array(curves.line(c)[1]) for c in range(10)]
    curve_before = np.array(w.curve_view.curve_item.getData()[1])
    w.document.apply(w.curve.with_knots(k), "test")  # no event loop turn in between
    assert w.basis_view.knot_dots.positions()[6, 0] == 4.5
    assert any(not np.array_equal(b, np.array(curves.line(c)[1])) for c, b in enumerate(basis_before))
    assert not np.array_equal(curve_before, np.array(w.curve_view.curve_item.getData()[1]))
    w.document.undo()
    assert w.basis_view.knot_dots.positions()[6, 0] == 4.0
    # the drawn curve is the restored one (its level of detail may have kept the finer sampling)
    x, y = (np.array(a) for a in w.curve_view.curve_item.getData())
    expected = w.curve.evaluate(w.curve_view.sampler.t)
    assert np.allclose(np.column_stack([x, y]), expected, atol=1e-12)


def test_replace_rebuilds_and_fits(qtbot):
    w = make(qtbot)
    w.document.replace(examples.wave(30, 3, closed=True))
    assert len(w.basis_view.knot_dots) == 30 + 2 * 3 + 1
    assert len(w.curve_view.point_markers) == 30
    (x0, x1), _ = w.curve_view.view_box.viewRange()
    assert x0 < -4 and x1 > 4
    assert w.side_menu.degree_spin.value() == 3 and w.side_menu.closed_toggle.isChecked()


def test_a_narrow_plot_keeps_its_view_when_its_title_grows(make_window, qtbot):
    """On a plot narrower than its title the view fits the widget, and a longer title (the curve becoming
    rational) changes neither the view's size nor its range: the points stay under the mouse."""
    w = make_window(examples.wave(80, 3), size=(651, 779))
    view = w.curve_view
    widget = w.curve_plot
    title = view.plot_widget.getPlotItem().titleLabel
    qtbot.waitUntil(lambda: view.view_box.width() > 0)
    assert title.item.boundingRect().width() > widget.width()  # the title is wider than the plot
    assert view.plot_widget.getPlotItem().width() <= widget.viewport().width()  # the plot fits its widget
    before = (view.view_box.width(), view.view_box.viewRange())
    w.document.apply(w.curve.with_weight(40, 1.5), "Weight w40")
    settle(w)
    assert "rational" in view._title
    assert view.plot_widget.getPlotItem().width() <= widget.viewport().width()
    assert view.view_box.width() == before[0]
    assert view.view_box.viewRange() == before[1]


def _curve_layout(window):
    box = window.curve_view.view_box
    return box.sceneBoundingRect().getRect(), box.viewRange()


def test_a_new_curve_does_not_move_under_the_mouse_after_its_first_paint(window, qtbot):
    """The view a new, fitted curve shows is the one a click is mapped through: its axis's labels
    (narrower than the page's curve's) do not resize the plot after the first paint."""
    window.file_actions.new(examples.wave(9, 3))
    window.curve_view.fit()
    qtbot.wait(1)
    before = _curve_layout(window)
    settle(window)
    assert _curve_layout(window) == before


def test_the_curve_plot_settles_with_the_basis_plot_collapsed(window):
    """With the basis plot dragged to no height, the curve plot's layout once flipped between two widths
    of its y axis at every paint (the locked aspect changed the y labels back); it settles now."""
    window.splitter.setSizes([0, window.splitter.height()])
    settle(window)  # raises when the layout still changes after 50 paints
    layout = _curve_layout(window)
    window.curve_plot.viewport().repaint()
    settle(window)
    assert _curve_layout(window) == layout


def test_a_small_drawing_is_labelled_with_its_own_numbers(make_window):
    """pyqtgraph scales the ticks of a range below 1 ("y (x0.001)", ticks of 500); the plots show the curve's
    own numbers (as a DXF sample of size 1.5 was first shown)."""
    from bspline_editor.core import Curve

    curve = examples.circle()
    w = make_window(Curve(0.75 * curve.points, curve.degree, curve.knots, closed=True, weights=curve.weights))
    for plot in (w.curve_plot, w.basis_plot):
        for name in ("left", "bottom"):
            assert "x0.001" not in plot.getPlotItem().getAxis(name).labelString()
            assert "(x" not in plot.getPlotItem().getAxis(name).labelString()


def test_the_axes_draw_major_and_minor_ticks_only(qtbot):
    """pyqtgraph's third tick level (a tenth of the major step) is barely seen at 1 px and costs 40% of the
    axes' repaint at every pan or zoom step: both plots' axes draw two levels, with their labels."""
    w = make(qtbot)
    for plot in (w.curve_plot, w.basis_plot):
        for name in ("left", "bottom"):
            axis = plot.getPlotItem().getAxis(name)
            lo, hi = axis.range
            levels = axis.tickValues(lo, hi, axis.width() if name == "bottom" else axis.height())
            assert 1 <= len(levels) <= 2 and all(len(values) for _, values in levels[:1])
            assert axis.tickStrings(list(levels[0][1]), 1.0, levels[0][0])  # the major ticks are labelled
