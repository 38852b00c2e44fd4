"""The knot-drag rules as pure functions (no screen)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bspline_editor import examples
from bspline_editor.core import multiplicities
from bspline_editor.editing import drag_knot, knot_stack, movable_knot_mask, resolve_stack_index, stack_levels


@pytest.fixture
def page():
    return examples.figure_6_7()


def test_move_between_neighbours(page):
    c = drag_knot(page, 5, 3.25)
    assert c.knots[5] == 3.25
    assert np.array_equal(np.delete(c.knots, 5), np.delete(page.knots, 5))


def test_clamped_at_neighbours(page):
    assert drag_knot(page, 5, 100.0).knots[5] == 4.0
    assert drag_knot(page, 5, -100.0).knots[5] == 2.0


def test_multiplicity_cap_is_degree(page):
    double = drag_knot(page, 5, 4.0)
    assert double.knots[5] == double.knots[6] == 4.0
    stopped = drag_knot(double, 4, 4.0, min_gap=0.1)
    assert stopped.knots[4] == pytest.approx(3.9)
    tiny = drag_knot(double, 4, 4.0)  # no gap given: a tiny but safe distance short
    assert 4.0 - 1e-6 < tiny.knots[4] < 4.0 and multiplicities(tiny.knots).max() == 3


def test_interior_knot_cannot_join_the_full_end_stack(page):
    c = drag_knot(page, 3, -5.0)
    assert 0.0 < c.knots[3] < 1.0
    assert multiplicities(c.knots)[0] == 3


def test_end_knots_of_open_curve_are_fixed(page):
    for j in [0, 1, 2, 10, 11, 12]:
        with pytest.raises(ValueError, match="end knot"):
            drag_knot(page, j, 0.5)
    assert list(np.flatnonzero(movable_knot_mask(page))) == list(range(3, 10))


def test_bad_arguments(page):
    with pytest.raises(ValueError, match="out of range"):
        drag_knot(page, 13, 1.0)
    with pytest.raises(ValueError, match="finite"):
        drag_knot(page, 5, float("nan"))
    with pytest.raises(ValueError, match="number"):
        drag_knot(page, 5, "x")
    with pytest.raises(ValueError, match="integer"):
        drag_knot(page, 5.0, 1.0)


def test_unchanged_returns_same_curve(page):
    assert drag_knot(page, 5, 3.0) is page


def test_stack_helpers(page):
    k = page.knots
    assert knot_stack(k, 1) == (0, 3)
    assert list(stack_levels(k)[:4]) == [0, 1, 2, 0]
    double = drag_knot(page, 5, 4.0)
    assert resolve_stack_index(double, 5, +1) == 6
    assert resolve_stack_index(double, 6, -1) == 5
    assert resolve_stack_index(double, 6, 0) == 6  # the top dot
    assert resolve_stack_index(page, 0, +1) is None  # the fixed end stack


def test_pull_off_a_stack(page):
    double = drag_knot(page, 5, 4.0)
    right = drag_knot(double, resolve_stack_index(double, 5, +1), 4.5)
    assert list(right.knots[5:8]) == [4.0, 4.5, 5.0]
    left = drag_knot(double, resolve_stack_index(double, 6, -1), 3.5)
    assert list(left.knots[4:7]) == [2.0, 3.5, 4.0]


def test_closed_copies_move_together():
    c = examples.wave(6, 2, closed=True)  # knots -2 .. 8, period 6
    moved = drag_knot(c, 3, 0.5)
    assert moved.knots[3] == 0.5 and moved.knots[9] == 6.5
    assert np.allclose(moved.knots[6:] - moved.knots[:-6], 6.0)
    # moving a copy outside the domain moves the one inside
    moved = drag_knot(c, 9, 6.25)
    assert moved.knots[3] == 0.25


def test_closed_first_and_last_knots_use_periodic_neighbours():
    c = examples.wave(6, 2, closed=True)
    moved = drag_knot(c, 0, -10.0)  # neighbour left of t_0 is t_5 - T = -3
    assert moved.knots[0] == -3.0 and moved.knots[6] == 3.0
    moved = drag_knot(c, 10, 100.0)  # neighbour right of t_10 is t_5 + T = 9
    assert moved.knots[10] == 9.0 and moved.knots[4] == 3.0


def test_closed_stack_copies_are_exact():
    c = examples.wave(7, 3, closed=True)
    moved = drag_knot(c, 5, 10.0)  # onto t_6
    k = moved.knots
    assert k[5] == k[6] and k[5 - 7 + 7] == k[6]
    assert k[5 + 7] == k[6 + 7]  # the copy landed exactly on its neighbour's copy


@settings(max_examples=150, deadline=None)
@given(
    st.integers(4, 12),
    st.integers(1, 3),
    st.booleans(),
    st.lists(st.tuples(st.integers(0, 40), st.floats(-30, 30)), min_size=1, max_size=25),
)
def test_random_drags_keep_a_valid_vector(n, d, closed, moves):
    c = examples.wave(n, d, closed=closed)
    for j, target in moves:
        j = j % len(c.knots)
        if not movable_knot_mask(c)[j]:
            continue
        c = drag_knot(c, j, target, min_gap=[0.0, 1e-3][j % 2])
        assert np.all(np.diff(c.knots) >= 0)
        lo, hi = c.knot_values_in_domain()[[0, -1]]
        inner = multiplicities(c.knots)[d + 1 : len(c.coefficients)]
        assert inner.max() <= d
        if closed:
            assert np.allclose(c.knots[n:] - c.knots[:-n], c.period)
            assert np.allclose(c.evaluate([lo]), c.evaluate([hi]), atol=1e-9)
        else:
            assert np.array_equal(c.knots[: d + 1], examples.wave(n, d).knots[: d + 1])
