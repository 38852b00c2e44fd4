"""Blending splines in the window: Edit ▸ Make blending spline (the local degree asked in a dialog) and Make
B-spline, one undo step each; the Curves dock shows the kind."""

import numpy as np
from PySide6 import QtCore, QtWidgets

from bspline_editor.app.drive import settle
from bspline_editor.app.files.curve_export import suggested_tolerance
from bspline_editor.core import ErbsCurve
from modal import when_shown

Qt = QtCore.Qt


def _row_text(window, row=0):
    model = window.curves_dock.model
    return model.data(model.index(row), Qt.ItemDataRole.DisplayRole)


def test_make_blending_spline_asks_the_local_degree_and_is_one_undo_step(window, qtbot):
    page = window.document.curve
    actions = window.erbs_actions
    assert actions.make_erbs_action.isEnabled() and not actions.make_bspline_action.isEnabled()
    assert "degree 2, n = 10" in _row_text(window)

    def answer(dialog):
        assert dialog.intValue() == 2  # the page's curve has degree 2
        dialog.setIntValue(3)
        dialog.accept()

    look = when_shown(QtWidgets.QInputDialog, answer)
    actions.make_erbs_action.trigger()
    look.check()
    entry = window.document.drawing.entry
    assert entry.erbs == ErbsCurve.from_curve(page, 3)
    assert entry.kind == "blending spline"
    assert "blending spline, 9 local curves of degree 3, open" in _row_text(window)
    assert not actions.make_erbs_action.isEnabled() and actions.make_bspline_action.isEnabled()
    # the B-spline the other views use is the blend's approximation, within its measured tolerance
    t = np.linspace(*page.domain, 2001)
    assert np.hypot(*(entry.curve.evaluate(t) - entry.erbs.evaluate(t)).T).max() < 1e-4
    assert "blending spline" in window.statusBar().currentMessage()
    assert window.document.undo_label() == "Make blending spline"
    window.document.undo()
    assert window.document.drawing.entry.erbs is None and window.document.curve is page
    assert "degree 2, n = 10" in _row_text(window)


def test_a_cancelled_dialog_changes_nothing(window):
    before = window.document.drawing
    look = when_shown(QtWidgets.QInputDialog, lambda dialog: dialog.reject())
    window.erbs_actions.make_erbs_action.trigger()
    look.check()
    assert window.document.drawing is before and not window.document.can_undo()


def test_make_b_spline_approximates_within_the_tolerance_and_is_one_undo_step(window):
    window.erbs_actions.make_erbs(3)
    erbs = window.document.drawing.entry.erbs

    def answer(dialog):
        dialog.setDoubleValue(1e-3)
        dialog.accept()

    look = when_shown(QtWidgets.QInputDialog, answer)
    window.erbs_actions.make_bspline_action.trigger()
    look.check()
    entry = window.document.drawing.entry
    assert entry.erbs is None and entry.curve.degree == 3
    t = np.linspace(*erbs.domain, 4001)
    assert np.hypot(*(entry.curve.evaluate(t) - erbs.evaluate(t)).T).max() <= 1.01e-3
    assert "measured deviation" in window.statusBar().currentMessage()
    assert window.document.undo_label() == "Make B-spline"
    window.document.undo()
    assert window.document.drawing.entry.erbs is erbs
    settle(window)


def test_a_b_spline_edit_of_a_blending_spline_makes_it_a_b_spline(window):
    window.erbs_actions.make_erbs(2)
    curve = window.document.curve
    window.document.apply(curve.with_point(0, curve.points[0] + 0.1), "Move point")
    assert window.document.drawing.entry.erbs is None
    assert "degree 3" in _row_text(window)


def test_export_of_a_blending_spline_states_its_measured_deviation(window, tmp_path):
    window.erbs_actions.make_erbs(3)
    assert window.file_actions.export_dxf(str(tmp_path / "blend.dxf"))
    result = window.file_actions.last_export
    assert result.kind == "DXF drawing" and result.items == "curve, one layer each (1 blending spline as cubic B-spline)" and not result.exact
    assert 0 < result.max_deviation <= result.tolerance
    assert "measured deviation" in window.statusBar().currentMessage()


def test_the_dxf_polyline_of_a_blending_spline_asks_a_tolerance_by_its_size(window, qtbot, tmp_path):
    window.erbs_actions.make_erbs(3)
    fa = window.file_actions
    asked = []
    fa.ask_polyline_tolerance = lambda suggested: asked.append(suggested) or suggested
    fa.ask_save_path = lambda caption, suggested, filters: str(tmp_path / "blend-polyline.dxf")
    with qtbot.capture_exceptions() as raised:
        fa.export_dxf_polyline_action.trigger()
    assert not raised, raised  # the suggestion took the blend for a B-spline and raised in the action's slot
    assert asked == [suggested_tolerance(window.document.curve)]  # of its B-spline approximation's size
    result = fa.last_export
    assert (tmp_path / "blend-polyline.dxf").exists() and result.max_deviation <= result.tolerance


def test_the_tikz_of_a_blending_spline_is_not_called_exact(window, tmp_path):
    window.erbs_actions.make_erbs(3)
    assert window.figure_exports.export_tikz(str(tmp_path / "blend.tex"))
    message = window.statusBar().currentMessage()
    assert "TikZ of a blending spline" in message and "measured deviation" in message


def test_a_refused_parameter_typed_puts_the_curves_value_back_in_its_box(window):
    from PySide6.QtTest import QTest

    window.erbs_actions.make_erbs(3)
    before = window.document.drawing
    box = window.erbs_parameters.boxes["gamma"]
    box.setFocus()
    box.selectAll()
    QTest.keyClicks(box, "0.103")  # a kernel too steep to tabulate: refused
    QTest.keyClick(box, Qt.Key.Key_Return)
    assert window.document.drawing is before
    assert "too steep" in window.statusBar().currentMessage()
    assert box.value() == before.entry.erbs.parameters["gamma"] == 1.0  # the box does not keep the refused value
