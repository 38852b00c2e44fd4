"""The document layer: one undo step per gesture, exact restores, the modified flag."""

import numpy as np
import pytest

from bspline_editor.document import Document
from bspline_editor.examples import figure_6_7


def moved(curve, i, dx):
    return curve.with_point(i, curve.points[i] + [dx, 0.0])


def test_gesture_is_one_undo_step_and_undo_restores_the_exact_curve():
    start = figure_6_7()
    doc = Document(start)
    seen = []
    doc.subscribe(lambda ch: seen.append(ch.kind))
    doc.begin_gesture("Move point")
    c = start
    for k in range(5):
        c = moved(c, 3, 0.1)
        doc.preview(c)
    doc.end_gesture()
    assert seen == ["preview"] * 5 + ["edit"]
    assert doc.modified and doc.can_undo() and doc.undo_label() == "Move point"
    assert doc.undo()
    assert doc.curve is start
    assert not doc.modified
    assert doc.redo()
    assert doc.curve == c
    assert np.array_equal(doc.curve.points, c.points)


def test_gesture_without_change_adds_no_step():
    doc = Document(figure_6_7())
    doc.begin_gesture("Move point")
    doc.end_gesture()
    assert not doc.can_undo()


def test_cancel_gesture_goes_back():
    start = figure_6_7()
    doc = Document(start)
    doc.begin_gesture("Move point")
    doc.preview(moved(start, 0, 1.0))
    doc.cancel_gesture()
    assert doc.curve is start and not doc.can_undo()


def test_new_edit_clears_redo_and_undo_everything():
    start = figure_6_7()
    doc = Document(start)
    states = [start]
    for i in range(4):
        doc.apply(moved(doc.curve, i, 0.5), f"step {i}")
        states.append(doc.curve)
    doc.undo()
    doc.undo()
    assert doc.curve is states[2]
    doc.apply(moved(doc.curve, 9, 1.0), "other")
    assert not doc.can_redo()
    while doc.undo():
        pass
    assert doc.curve is start
    assert doc.undo() is False


def test_preview_outside_gesture_is_an_error():
    doc = Document(figure_6_7())
    with pytest.raises(RuntimeError):
        doc.preview(figure_6_7())


def test_replace_and_mark_saved():
    doc = Document(figure_6_7())
    doc.apply(moved(doc.curve, 1, 1.0), "x")
    doc.mark_saved("/tmp/a.bspline.json")
    assert not doc.modified and doc.path == "/tmp/a.bspline.json"
    doc.undo()
    assert doc.modified
    other = figure_6_7().with_point(0, [5, 5])
    doc.replace(other, path=None)
    assert doc.curve is other and not doc.modified and not doc.can_undo() and not doc.can_redo()
