"""The drag gestures without a screen: one object holds a drag's state, one undo step per drag,
Esc (``cancel``) straight through ``document.gesture``; the editor's coordinate limit."""

import numpy as np
import pytest

from bspline_editor.document import Document
from bspline_editor.editing.gestures import KnotDrag, PointDrag
from bspline_editor.editing.limits import MAX_COORDINATE, editable_problem
from bspline_editor.examples import figure_6_7


def test_point_drag_keeps_the_grab_offset_and_is_one_undo_step():
    doc = Document(figure_6_7())
    start = doc.curve
    p3 = start.points[3].copy()
    drag = PointDrag(doc, 3, p3 + [0.1, -0.1])  # grabbed a little off its centre
    assert doc.gesture is drag and drag.active
    for k in range(1, 6):
        drag.move(p3 + [0.1 + 0.2 * k, -0.1])
    np.testing.assert_allclose(doc.curve.points[3], p3 + [1.0, 0.0])
    assert not doc.can_undo()  # a step only when the drag ends
    drag.finish()
    assert not drag.active and doc.gesture is None
    assert doc.undo_label() == "Move point p3"
    doc.undo()
    assert doc.curve is start


def test_cancel_goes_back_and_ignores_the_rest_of_the_drag():
    doc = Document(figure_6_7())
    start = doc.curve
    drag = PointDrag(doc, 0, start.points[0])
    drag.move(start.points[0] + 1.0)
    doc.gesture.cancel()  # what Esc does
    assert doc.curve is start and drag.cancelled and not drag.active
    drag.move(start.points[0] + 2.0)  # the mouse is still down: nothing happens
    drag.finish()
    assert doc.curve is start and not doc.can_undo()


def test_a_point_drag_stops_at_the_coordinate_limit():
    doc = Document(figure_6_7())
    drag = PointDrag(doc, 5, doc.curve.points[5])
    drag.move((1e300, -1e300))
    assert tuple(doc.curve.points[5]) == (MAX_COORDINATE, -MAX_COORDINATE)
    assert editable_problem(doc.curve) is None
    drag.finish()


def test_knot_drag_resolves_the_stack_on_the_first_move_and_stops_at_neighbours():
    doc = Document(figure_6_7().insert_knot(4.0))  # a double knot at t = 4: indices 6 and 7
    knots = doc.curve.knots
    assert knots[6] == knots[7] == 4.0
    drag = KnotDrag(doc, 6, 4.0)
    assert drag.index is None
    drag.move(4.0)  # no horizontal move yet: nothing to decide
    assert drag.index is None and doc.curve.knots[6] == 4.0
    drag.move(4.4)  # to the right: the top knot of the stack leaves it
    assert drag.index == 7
    assert doc.curve.knots[7] == pytest.approx(4.4) and doc.curve.knots[6] == 4.0
    drag.move(99.0)  # stops at its right neighbour t_8 = 5
    assert doc.curve.knots[7] == 5.0
    drag.finish()
    assert doc.undo_label() == "Move knot"


def test_a_new_gesture_ends_the_old_one():
    doc = Document(figure_6_7())
    first = PointDrag(doc, 1, doc.curve.points[1])
    first.move(doc.curve.points[1] + 0.5)
    second = KnotDrag(doc, 4, 2.0)
    assert not first.active and second.active and doc.can_undo() is False  # in a gesture: undo waits
    second.finish()
    assert doc.undo_label() == "Move point p1"


def test_the_document_refuses_curves_beyond_the_limit_and_stays_as_it_was():
    doc = Document(figure_6_7())
    start = doc.curve
    far = start.with_point(2, (3e12, 0.0))
    assert "point 2 has x = 3e+12" in editable_problem(far)
    with pytest.raises(ValueError, match="beyond"):
        doc.apply(far, "far")
    assert doc.curve is start and not doc.can_undo()
    with pytest.raises(ValueError, match="knot"):
        doc.apply(start.with_knots(np.where(start.knots == 8.0, 2e12, start.knots)), "far knots")
    assert doc.curve is start


def test_changes_carry_their_difference():
    doc = Document(figure_6_7())
    seen = []
    doc.subscribe(seen.append)
    doc.apply(doc.curve.with_point(4, (1.0, 1.0)), "p4")
    assert list(seen[-1].diff.points) == [4] and seen[-1].diff.knots.size == 0 and not seen[-1].diff.layout
    doc.apply(doc.curve.insert_knot(2.5), "insert")
    assert seen[-1].diff.layout
    doc.undo()
    assert seen[-1].kind == "undo" and seen[-1].diff.layout
    doc.mark_saved()
    assert seen[-1].kind == "saved" and seen[-1].diff.empty
    doc.replace(figure_6_7())
    assert seen[-1].kind == "replace" and seen[-1].diff.layout
