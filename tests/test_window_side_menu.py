"""The side menu: degree, open/closed and uniform knots changed through the widgets."""

import numpy as np
import pytest
from PySide6 import QtCore, QtWidgets

from bspline_editor.app import MainWindow
from bspline_editor.core import clamped_uniform_knots, periodic_uniform_knots


@pytest.fixture
def window(qtbot):
    w = MainWindow()
    qtbot.addWidget(w)
    w.show()
    qtbot.waitExposed(w)
    return w


def spin(window):
    return window.findChild(QtWidgets.QSpinBox, "degreeSpin")


def toggle(window):
    return window.findChild(QtWidgets.QAbstractButton, "closedToggle")


def click_toggle(window, qtbot):
    button = toggle(window)
    qtbot.mouseClick(button, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(8, button.height() // 2))


def test_widgets_exist_with_the_page_state(window):
    assert spin(window).value() == 2
    assert (spin(window).minimum(), spin(window).maximum()) == (1, 9)
    assert not toggle(window).isChecked()
    assert window.side_menu.n_label.text() == "10"
    assert window.side_menu.d_label.text() == "2"
    assert window.side_menu.knot_text.toPlainText() == "{0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 8, 8}"
    assert isinstance(window.side_menu, QtWidgets.QDockWidget)


def test_degree_spin_changes_the_degree_and_both_plots(window, qtbot):
    points = window.curve.points.copy()
    curve_before = np.array(window.curve_view.curve_item.getData()[1])
    dots_before = len(window.basis_view.knot_dots)
    box = spin(window)
    box.setFocus()
    qtbot.keyClick(box, QtCore.Qt.Key.Key_Up)
    assert window.curve.degree == 3
    assert np.array_equal(window.curve.points, points)
    assert np.array_equal(window.curve.knots, clamped_uniform_knots(10, 3))
    assert len(window.basis_view.knot_dots) == dots_before + 1
    assert not np.array_equal(np.array(window.curve_view.curve_item.getData()[1]), curve_before)
    assert window.side_menu.d_label.text() == "3"
    window.document.undo()
    assert window.curve.degree == 2 and box.value() == 2


def test_closed_toggle_switches_kind(window, qtbot):
    points = window.curve.points.copy()
    click_toggle(window, qtbot)
    c = window.curve
    assert c.closed and c.degree == 2
    assert np.array_equal(c.points, points)
    assert np.array_equal(c.knots, periodic_uniform_knots(10, 2))
    polygon_y = window.curve_view.polygon_item.getData()[1]
    assert len(polygon_y) == 11 and polygon_y[0] == polygon_y[-1]  # the control polygon closes
    assert len(window.curve_view.knot_markers) == 10  # C(t_2) .. C(t_11), C(t_12) = C(t_2)
    click_toggle(window, qtbot)
    assert not window.curve.closed
    assert np.array_equal(window.curve.knots, clamped_uniform_knots(10, 2))


def test_closed_basis_functions_share_colours_of_their_point(window, qtbot):
    click_toggle(window, qtbot)
    view = window.basis_view
    n = window.curve.n
    colour = view.function_colour
    assert len(colour) == n + 2
    assert colour[0] == colour[n] and colour[1] == colour[n + 1]
    assert len(set(colour[:n])) == n


def test_uniform_knots_button_resets_the_knots(window, qtbot):
    k = np.array(window.curve.knots)
    k[5] = 3.7
    window.document.apply(window.curve.with_knots(k), "test")
    button = window.findChild(QtWidgets.QPushButton, "uniformKnotsButton")
    qtbot.mouseClick(button, QtCore.Qt.MouseButton.LeftButton)
    assert np.array_equal(window.curve.knots, clamped_uniform_knots(10, 2))
    assert "3.7" not in window.side_menu.knot_text.toPlainText()


def test_extension_points(window):
    group = QtWidgets.QGroupBox("extra")
    window.side_menu.add_group(group)
    assert group.parent() is not None
    assert window.file_menu is not None and window.edit_menu is not None
    assert window.basis_plot is window.basis_view.plot_widget
    assert window.curve_plot is window.curve_view.plot_widget


def test_a_long_knot_vector_is_written_in_rows_of_six(window):
    from bspline_editor import examples

    window.document.replace(examples.wave(40, 3))
    text = window.side_menu.knot_text.toPlainText()
    rows = text.split("\n")
    knots = window.curve.knots
    assert len(rows) == -(-len(knots) // 6) and text.startswith("{") and text.endswith("}")
    values = [float(v) for v in text.strip("{}").replace("\n", " ").split(",")]
    assert np.allclose(values, knots, rtol=1e-5, atol=1e-12)  # every knot, in order, to 6 digits
    assert window.side_menu.knot_text.document().blockCount() == len(rows)  # a block a row: laid out only in view
