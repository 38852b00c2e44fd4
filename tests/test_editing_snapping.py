"""Snapping and the Shift constraint without a screen: the grid, the knot step within the knot rules,
and the gestures taking a snap rule."""

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.document import Document
from bspline_editor.editing.gestures import KnotDrag, PointDrag
from bspline_editor.editing.limits import MAX_COORDINATE
from bspline_editor.editing.snapping import Snapping, constrained_offset, nearest_multiple, snap_knot, snap_to_grid


def test_nearest_multiple_is_the_decimal_a_user_would_type():
    assert nearest_multiple(0.31, 0.1) == 0.3  # not 0.30000000000000004
    assert nearest_multiple(-0.74, 0.25) == -0.75
    assert nearest_multiple(7.0, 3.0) == 6.0
    assert nearest_multiple(1e-7, 1e-9) == pytest.approx(1e-7)


def test_snap_to_grid():
    assert tuple(snap_to_grid((1.13, -2.38), 0.25)) == (1.25, -2.5)
    assert tuple(snap_to_grid((1e13, -5e12), 0.5)) == (MAX_COORDINATE, -MAX_COORDINATE)
    for bad in (0, -1, float("nan"), float("inf"), "a"):
        with pytest.raises(ValueError, match="grid spacing"):
            snap_to_grid((0, 0), bad)


def test_constrained_offset_keeps_the_larger_component():
    offset, axis = constrained_offset((1, 1), (4, 2))
    assert tuple(offset) == (3, 0) and axis == 0
    offset, axis = constrained_offset((1, 1), (0.5, -3))
    assert tuple(offset) == (0, -4) and axis == 1
    assert constrained_offset((1, 1), (1, 1))[1] is None


def test_snap_knot_within_the_rules():
    c = examples.figure_6_7()  # t_5 = 3 between 2 and 4, degree 2
    assert snap_knot(c, 5, 3.37, 0.25) == 3.25
    assert snap_knot(c, 5, 5.1, 0.25) == 4.0  # beyond the neighbour: the nearest allowed value, joining it
    full = c.with_knots(np.where(np.arange(len(c.knots)) == 5, 4.0, c.knots))  # t_5 = t_6 = 4: full for d = 2
    v = snap_knot(full, 4, 3.95, 0.5, min_gap=0.01)  # the multiple 4 would make a triple knot
    assert v == pytest.approx(3.99)
    odd = c.with_knots(np.where(np.arange(len(c.knots)) == 6, 3.3, c.knots))  # t_6 = 3.3
    assert snap_knot(odd, 5, 3.28, 0.5) == 3.3  # 3.5 is beyond t_6: the nearest allowed value
    with pytest.raises(ValueError, match="end knot"):
        snap_knot(c, 0, 0.3, 0.25)


def test_point_drag_snaps_the_dragged_position_not_the_mouse():
    doc = Document(examples.figure_6_7())
    p3 = doc.curve.points[3].copy()  # (3, 2.6)
    drag = PointDrag(doc, 3, p3 + [0.11, 0.0])  # grabbed off its centre
    drag.move(p3 + [0.11 + 0.52, 0.3], snap=Snapping(grid=0.5))
    assert tuple(doc.curve.points[3]) == (3.5, 3.0)  # (3.52, 2.9) on the grid, not the mouse's (3.63, 2.9)
    drag.finish()
    assert doc.undo_label() == "Move point p3"


def test_shift_keeps_the_point_on_its_line():
    doc = Document(examples.figure_6_7())
    p3 = doc.curve.points[3].copy()
    drag = PointDrag(doc, 3, p3)
    drag.move(p3 + [0.7, 0.2], constrain=True)
    assert tuple(doc.curve.points[3]) == (p3[0] + 0.7, p3[1])
    drag.move(p3 + [0.1, -0.9], constrain=True)  # now the mouse went further vertically
    assert tuple(doc.curve.points[3]) == (p3[0], p3[1] - 0.9)
    drag.move(p3 + [0.1, -0.9], snap=Snapping(grid=0.5), constrain=True)  # snapped along the line only
    assert tuple(doc.curve.points[3]) == (p3[0], 1.5)
    drag.finish()


def test_knot_drag_snaps_to_the_knot_step():
    doc = Document(examples.figure_6_7())
    drag = KnotDrag(doc, 5, 3.0)
    snap = Snapping(knot_step=0.25)
    drag.move(3.4, snap=snap)
    assert doc.curve.knots[5] == 3.5
    drag.move(3.1, snap=snap)
    assert doc.curve.knots[5] == 3.0
    drag.move(9.0, snap=snap)  # far beyond t_6 = 4: joins it (multiplicity 2 allowed)
    assert doc.curve.knots[5] == 4.0
    drag.finish()
    assert Snapping().knot(doc.curve, 5, 3.33) == 3.33  # no knot step: no snapping
    with pytest.raises(ValueError, match="knot step"):
        Snapping(knot_step=0)
