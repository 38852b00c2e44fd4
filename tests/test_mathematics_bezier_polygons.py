"""Each span's Bézier control polygon in the real window: the drawn points equal ``bezier_pieces``, also while a
control point or a knot is dragged (only the spans reached are computed again) and after a span closes."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6 import QtCore, QtWidgets

from bspline_editor import examples
from bspline_editor.app import drive
from bspline_editor.core import bezier_pieces
from construction_window import click_box, knot_point, open_window, point_point, t_to_viewport_x, xy_to_viewport


def assert_drawn_pieces(window):
    polygons = window.math.constructions.bezier
    pieces = bezier_pieces(window.curve)
    np.testing.assert_allclose(polygons.polygons(), pieces.points, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(polygons.pieces.spans, pieces.spans)
    d = window.curve.degree
    for parity in (0, 1):
        part = pieces.points[parity::2].reshape(-1, 2)
        np.testing.assert_allclose(polygons.squares[parity].positions(), part, rtol=0, atol=1e-12)
        x, y = polygons.lines.line(parity)
        np.testing.assert_allclose(np.column_stack([x, y]), part, rtol=0, atol=1e-12)
        connect = polygons.lines.connections(parity)
        assert not connect[d :: d + 1].any() and connect.sum() == len(part) - len(part) // (d + 1)


@pytest.fixture
def window(qtbot):
    w = open_window(qtbot)
    click_box(qtbot, w.findChild(QtWidgets.QCheckBox, "bezierToggle"))
    return w


def test_the_toggle_draws_every_spans_bezier_polygon(window, qtbot):
    polygons = window.math.constructions.bezier
    assert window.math.bezier_shown and all(item.isVisible() for item in polygons.items)
    assert polygons.polygons().shape == (8, 3, 2)  # the page's 8 spans, degree 2
    assert_drawn_pieces(window)
    assert polygons.squares[0].symbol == "s"
    click_box(qtbot, window.findChild(QtWidgets.QCheckBox, "bezierToggle"))
    assert not any(item.isVisible() for item in polygons.items)


def test_they_follow_a_point_drag_and_a_knot_drag(window, qtbot):
    drive.drag(window.curve_plot, point_point(window, 4), xy_to_viewport(window, (4.4, 1.5)), steps=5,
               during=lambda i: assert_drawn_pieces(window))  # fmt: skip
    start = knot_point(window, 6)
    drive.drag(window.basis_plot, start, QtCore.QPoint(t_to_viewport_x(window, 4.4), start.y()), steps=5,
               during=lambda i: assert_drawn_pieces(window))  # fmt: skip
    assert window.curve.knots[6] == pytest.approx(4.4, abs=0.03)
    window.document.undo()
    assert_drawn_pieces(window)


def test_a_span_that_closes_and_a_closed_curve(window, qtbot):
    start = knot_point(window, 5)  # t_5 = 3 onto t_6 = 4: span 5 becomes empty
    drive.drag(window.basis_plot, start, QtCore.QPoint(t_to_viewport_x(window, 4.5), start.y()), steps=5,
               during=lambda i: assert_drawn_pieces(window))  # fmt: skip
    assert window.math.constructions.bezier.polygons().shape == (7, 3, 2)
    window.document.replace(examples.wave(9, 4, closed=True))
    qtbot.wait(10)
    assert_drawn_pieces(window)
    drive.drag(window.curve_plot, point_point(window, 0), xy_to_viewport(window, tuple(window.curve.points[0] + 0.3)),
               steps=4, during=lambda i: assert_drawn_pieces(window))  # fmt: skip


def test_hidden_they_compute_nothing_and_catch_up(window, qtbot):
    polygons = window.math.constructions.bezier
    window.math.set_bezier_shown(False)
    before = polygons.pieces
    window.document.apply(window.curve.with_point(2, (2.0, 0.0)), "move")
    assert polygons.pieces is before  # not computed while hidden
    window.math.set_bezier_shown(True)
    assert_drawn_pieces(window)
