"""Edit ▸ Offset… in the window: the active curve's offsets added from the menu as one undo step, named
after the source; a refusal is a message and adds nothing; the dialog asks for what the action uses."""

from __future__ import annotations

import numpy as np
from PySide6 import QtWidgets

from bspline_editor import examples
from bspline_editor.app.edit.offset_action import OffsetDialog, OffsetOptions
from bspline_editor.core import offset


def _offset_menu_action(window):
    for action in window.edit_menu.actions():
        if action.text().replace("&", "") == "Offset…":
            return action
    raise AssertionError("no Edit > Offset…")


def test_both_sides_from_the_menu_are_one_undo_step_named_after_the_source(window):
    before = window.document.drawing
    window.offset_action.ask_offset_options = lambda: OffsetOptions(0.2, "both", 1e-3)
    _offset_menu_action(window).trigger()
    drawing = window.document.drawing
    assert drawing.names == ("Curve 1", "Curve 1 offset +0.2", "Curve 1 offset -0.2")
    source = before.curves[0].curve
    for entry, d in zip(drawing.curves[1:], (0.2, -0.2)):
        (expected,) = offset(source, d, 1e-3)
        t = np.linspace(*entry.curve.domain, 200)
        assert np.array_equal(entry.curve.evaluate(t), expected.evaluate(t))  # what the core computes
    assert "2 curves added" in window.statusBar().currentMessage()
    assert window.document.undo_label().startswith("Offset Curve 1")
    window.document.undo()
    assert window.document.drawing.names == ("Curve 1",)  # both went in one step


def test_a_refused_offset_is_a_message_and_adds_nothing(window):
    window.document.add_curve(examples.circle(1.0, (4.0, 6.0)), "hole")
    drawing = window.document.drawing
    steps = window.document.can_undo()
    window.offset_action.ask_offset_options = lambda: OffsetOptions(1.5, "left", 1e-3)  # inside, beyond r = 1
    _offset_menu_action(window).trigger()
    assert window.document.drawing is drawing and window.document.can_undo() == steps
    message = window.statusBar().currentMessage()
    assert message.startswith("Cannot offset") and "leaves nothing" in message


def test_cancelling_the_dialog_adds_nothing(window):
    drawing = window.document.drawing
    window.offset_action.ask_offset_options = lambda: None
    _offset_menu_action(window).trigger()
    assert window.document.drawing is drawing


def test_the_dialog_gives_its_options(qtbot):
    parent = QtWidgets.QWidget()
    qtbot.addWidget(parent)
    dialog = OffsetDialog(parent, 0.25, 1e-3)
    dialog.side.setCurrentText("right")
    assert dialog.options() == OffsetOptions(0.25, "right", 1e-3)


def test_a_figure_eight_offsets_to_the_pieces_at_the_distance(window):
    """A curve that crosses itself: the offset to its left is one lobe's inside (closed) and the other
    lobe's outside (open), what the core computes, every point at the distance or more from the curve."""
    from oracles_core import figure_eight

    eight = figure_eight()
    window.document.add_curve(eight, "eight")
    window.offset_action.ask_offset_options = lambda: OffsetOptions(0.3, "left", 1e-3)
    _offset_menu_action(window).trigger()
    drawing = window.document.drawing
    assert len(drawing.names) == 4 and all(name.startswith("eight offset +0.3") for name in drawing.names[2:])
    added = [entry.curve for entry in drawing.curves[2:]]
    assert sorted(c.closed for c in added) == [False, True]
    source = eight.evaluate(np.linspace(*eight.domain, 5000))
    for c in added:
        p = c.evaluate(np.linspace(*c.domain, 2000))
        nearest = np.hypot(*(p[:, None] - source[None]).transpose(2, 0, 1)).min(axis=1)
        assert nearest.min() >= 0.3 - 2e-3  # the fit within 1e-3 (the samples only make it farther)
    assert "2 curves added" in window.statusBar().currentMessage()
