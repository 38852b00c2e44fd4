"""The basis plot during a data-point drag in the through-points mode, where every knot moves at every move:
driven with real mouse events, each live state's drawn basis lines are the basis functions of the document's
curve (checked against the core's basis at the drawn parameters) and their paths are the lines' points;
and :class:`Polylines` keeps a line's pieces only while its connect array is the same."""

import numpy as np
import pytest
from PySide6 import QtCore, QtWidgets

from bspline_editor.app.drive import drag, settle, viewport_point
from bspline_editor.app.plots.palette import cosmetic_pen
from bspline_editor.app.plots.polylines import Polylines, polyline_path
from bspline_editor.core.basis_functions.basis import basis


@pytest.fixture
def window(make_window):
    w = make_window(size=(1400, 900))
    w.file_actions.ask_save_changes = lambda doing: "discard"  # never a modal question
    return w


def through(window):
    """Switch to "Through points" with the combo, as a user would."""
    combo = window.findChild(QtWidgets.QComboBox, "modeCombo")
    combo.setCurrentIndex(1)
    settle(window)
    assert window.document.fit is not None


def path_points(path):
    return np.array([(path.elementAt(i).x, path.elementAt(i).y) for i in range(path.elementCount())])


def check_basis_lines(window):
    """Every drawn point of colour ``c`` is ``(t, b_{d,j}(t))`` for the function ``j`` of colour ``c`` nonzero there,
    and each colour's path is its points joined as its connect array says."""
    view, curve = window.basis_view, window.curve
    assert view.shows(curve)
    d = curve.degree
    for c in range(len(view.curves.pens)):
        x, y = view.curves.line(c)
        if len(x) == 0:
            continue
        spans, values = basis(curve.knots, d, x)
        functions = spans[:, None] - d + np.arange(d + 1)
        mine = view.function_colour[functions] == c
        assert np.all(mine.sum(axis=1) <= 1)  # at most one function of a colour is nonzero at a t
        true = np.where(mine, values[0], 0.0).sum(axis=1)
        assert np.max(np.abs(true - y)) < 1e-9
        drawn = path_points(view.curves._paths[c])
        expected = path_points(polyline_path(x, y, view.curves.connections(c)))
        assert drawn.shape == expected.shape and np.array_equal(drawn, expected)


def test_a_data_point_drag_draws_the_basis_of_every_live_curve(window, qtbot):
    through(window)
    markers = window.through_points.items.data_markers
    start = viewport_point(window.curve_plot, markers.scene_position(len(markers) // 2))
    end = QtCore.QPoint(start.x() + 30, start.y() - 40)
    knots = []

    def during(i):
        knots.append(window.curve.knots.copy())
        check_basis_lines(window)

    drag(window.curve_plot, start, end, steps=6, during=during)
    moved = np.abs(np.diff(np.array(knots), axis=0))
    assert np.all(moved.max(axis=0)[window.curve.degree + 1 : -window.curve.degree - 1] > 0)  # every inner knot moved
    settle(window)
    check_basis_lines(window)


def pieces_line():
    line = Polylines([cosmetic_pen("k")])
    x = np.linspace(0.0, 1.0, 120)
    connect = np.ones(120, dtype=bool)
    connect[[39, 79, 119]] = False  # three pieces of 40 points
    return line, x, connect


def test_a_line_with_the_same_pieces_keeps_them_and_follows_new_values(qtbot):
    line, x, connect = pieces_line()
    line.set_line(0, x, np.sin(x), connect)
    kept = line._pieces[0]
    y = np.cos(3 * x)
    line.set_line(0, x, y, connect)
    assert line._pieces[0] is kept  # the same pieces: their buffers are used again
    assert np.array_equal(path_points(line._paths[0]), path_points(polyline_path(x, y, connect)))


def test_a_connect_array_changed_in_place_gives_new_pieces(qtbot):
    line, x, connect = pieces_line()
    line.set_line(0, x, np.sin(x), connect)
    connect[39] = True  # the first two pieces join: the same array object, other pieces
    line.set_line(0, x, np.sin(x), connect)
    assert np.array_equal(path_points(line._paths[0]), path_points(polyline_path(x, np.sin(x), connect)))
    assert line._paths[0].elementCount() == 120


def test_lines_set_together_equal_lines_set_one_by_one(qtbot):
    rng = np.random.default_rng(3)
    sizes = [40, 0, 1, 75, 120]  # an empty line and a lone point among them
    starts = np.concatenate([[0], np.cumsum(sizes)]).tolist()
    x, y = rng.normal(size=starts[-1]), rng.normal(size=starts[-1])
    connects = []
    for m in sizes:
        c = np.ones(m, dtype=bool)
        c[np.arange(29, m, 30)] = False
        connects.append(c)
    for bad in (False, True):
        if bad:
            y[50] = np.nan  # not finite: drawn as set_line draws it
        one, together = (Polylines([cosmetic_pen("k")] * len(sizes)) for _ in range(2))
        for k in range(len(sizes)):
            one.set_line(k, x[starts[k] : starts[k + 1]], y[starts[k] : starts[k + 1]], connects[k])
        together.set_lines(range(len(sizes)), x, y, starts, connects)
        for k in range(len(sizes)):
            assert np.array_equal(path_points(one._paths[k]), path_points(together._paths[k]), equal_nan=True)
            assert one._bounds[k] == together._bounds[k] or bad
            assert np.array_equal(one.connections(k), together.connections(k))
    together.set_lines([3], 2 * x, y, starts, connects)  # only line 3 changes
    assert np.array_equal(together.line(3)[0], 2 * x[starts[3] : starts[4]])
    assert np.array_equal(together.line(0)[0], x[: starts[1]])
