"""Point drags and the side menu's structure changes as pure functions."""

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.core import clamped_uniform_knots, periodic_uniform_knots
from bspline_editor.editing import drag_point, dragged_position, with_degree, with_kind, with_uniform_knots


def test_drag_point():
    c = examples.figure_6_7()
    moved = drag_point(c, 3, (1.0, 2.0))
    assert list(moved.points[3]) == [1.0, 2.0]
    assert np.array_equal(np.delete(moved.points, 3, 0), np.delete(c.points, 3, 0))
    assert drag_point(c, 3, c.points[3]) is c
    assert list(dragged_position((1, 1), (5, 5), (6, 4))) == [2.0, 0.0]


def test_drag_point_bad_input():
    c = examples.figure_6_7()
    with pytest.raises(ValueError, match="out of range"):
        drag_point(c, 10, (0, 0))
    with pytest.raises(ValueError, match="finite"):
        drag_point(c, 1, (np.nan, 0))
    with pytest.raises(ValueError, match="two coordinates"):
        drag_point(c, 1, (0, 0, 0))


def test_with_degree_keeps_points_and_kind():
    c = examples.figure_6_7()
    for d in range(1, 10):
        e = with_degree(c, d)
        assert e.degree == d and np.array_equal(e.points, c.points)
        assert np.array_equal(e.knots, clamped_uniform_knots(10, d))
    closed = with_kind(c, True)
    assert np.array_equal(with_degree(closed, 4).knots, periodic_uniform_knots(10, 4))
    for bad in [0, 10, 2.5, True]:
        with pytest.raises(ValueError):
            with_degree(c, bad)


def test_with_kind_and_uniform():
    c = examples.figure_6_7()
    closed = with_kind(c, True)
    assert closed.closed and np.array_equal(closed.knots, periodic_uniform_knots(10, 2))
    assert np.array_equal(with_kind(closed, False).knots, c.knots)
    k = np.array(c.knots)
    k[4] = 2.5
    assert np.array_equal(with_uniform_knots(c.with_knots(k)).knots, c.knots)
