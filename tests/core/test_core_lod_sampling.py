"""The level-of-detail sampler the views draw from: exact values, local updates, empty spans."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from bspline_editor import examples
from bspline_editor.core.sampling import LodSampler
from bspline_editor.core.sampling.level_of_detail import counts_for_lengths
from bspline_editor.editing import drag_knot, drag_point, movable_knot_mask


def scipy_basis(curve, t):
    """Dense values of all basis functions by scipy (the independent oracle)."""
    N = len(curve.coefficients)
    return np.column_stack(
        [BSpline(curve.knots, np.eye(N)[i], curve.degree, extrapolate=False)(t) for i in range(N)]
    )


def scipy_basis_derivative(curve, t):
    N = len(curve.coefficients)
    return np.column_stack(
        [BSpline(curve.knots, np.eye(N)[i], curve.degree, extrapolate=False)(t, nu=1) for i in range(N)]
    )


def check_against_scipy(sampler):
    """The sampler against scipy at its ``t`` (``numpy.allclose(.., atol=1e-12)``). A sample is the curve at
    the exact local parameter, which ``t`` holds rounded: the absolute tolerance also allows that rounding
    (``4 eps |t|``) times the slope, as the SpanSampler's tests do; it matters only on spans much shorter
    than their distance from 0."""
    curve = sampler.curve
    d = curve.degree
    t = sampler.t
    rounding = 4 * np.finfo(float).eps * np.abs(t)
    # scipy evaluates the right end in the last span too, but gives nan exactly there for extrapolate=False
    inside = t < curve.domain[1]
    B = np.nan_to_num(scipy_basis(curve, t[inside]))
    slope = np.abs(np.nan_to_num(scipy_basis_derivative(curve, t[inside])))
    blocks = sampler.block[inside]
    cols = blocks[:, None] + np.arange(d + 1)
    rows = np.arange(len(cols))[:, None]
    expected = B[rows, cols]
    assert np.allclose(sampler.values[inside], expected, atol=1e-12 + rounding[inside, None] * slope[rows, cols])
    speed = np.hypot(*curve.evaluate(t, 1).T)
    assert np.allclose(sampler.xy, curve.evaluate(t), atol=1e-12 + (rounding * speed)[:, None])
    assert np.allclose(sampler.knot_points()[: len(curve.knot_values_in_domain())], curve.knot_points(), atol=1e-12)


def test_layout_follows_counts():
    c = examples.figure_6_7()
    s = LodSampler(c, np.arange(8) + 2)
    assert s.sample_count == sum(range(2, 10))
    assert list(s.offsets[:3]) == [0, 2, 5]
    assert s.t[0] == 0.0 and s.t[-1] == 8.0
    assert np.all(s.t[s.offsets[1:] - 1] == c.knots[3:11])  # every block ends exactly on its knot
    check_against_scipy(s)


def test_counts_for_lengths():
    assert list(counts_for_lengths(np.array([0.0, 1.0, 30.0, 1e9, np.nan]), 3.0, 50)) == [2, 2, 11, 50, 2]


def test_bad_counts():
    with pytest.raises(ValueError, match="sample counts"):
        LodSampler(examples.figure_6_7(), [3, 3])


def test_empty_spans_keep_the_column_convention():
    c = examples.figure_6_7()
    c = drag_knot(drag_knot(c, 5, 4.0), 3, 2.0)  # double knots at 2 and 4
    s = LodSampler(c, np.full(8, 6))
    check_against_scipy(s)


@settings(max_examples=60, deadline=None)
@given(
    st.integers(4, 14),
    st.integers(1, 4),
    st.booleans(),
    st.lists(st.tuples(st.booleans(), st.integers(0, 60), st.floats(-20, 20)), min_size=1, max_size=12),
    st.integers(2, 7),
)
def test_local_updates_equal_a_fresh_sampler(n, d, closed, moves, count):
    if d >= n:
        d = n - 1
    c = examples.wave(n, d, closed=closed)
    s = LodSampler(c, np.full(len(c.coefficients) - d, count))
    for is_knot, j, value in moves:
        if is_knot:
            j = j % len(c.knots)
            if not movable_knot_mask(c)[j]:
                continue
            c = drag_knot(c, j, value, min_gap=1e-3)
        else:
            c = drag_point(c, j % n, (value, -value / 2))
        s.update(c)
        fresh = LodSampler(c, s.counts)
        assert np.array_equal(s.t, fresh.t)
        assert np.allclose(s.values, fresh.values, atol=1e-14, rtol=0)
        assert np.allclose(s.xy, fresh.xy, atol=1e-12, rtol=0)
    check_against_scipy(s)


def test_point_move_is_local():
    c = examples.wave(200, 3)
    s = LodSampler(c, np.full(197, 4))
    lo, hi = s.update(drag_point(c, 100, (0.0, 0.0)))
    assert 0 < lo and hi < 100 + 10 and hi - lo <= 4 * 3 + 1


def test_knots_piled_at_the_end_of_a_closed_domain():
    # empty spans at t_{n+d} borrow the last non-empty piece on their left
    c = examples.wave(8, 3, closed=True)
    s = LodSampler(c, np.full(8, 5))
    for j, target in [(10, 100.0), (9, 100.0), (2, -100.0)]:
        c = drag_knot(c, j, target)
        s.update(c)
        fresh = LodSampler(c, s.counts)
        assert np.allclose(s.values, fresh.values, atol=1e-14) and np.allclose(s.xy, fresh.xy, atol=1e-12)
    check_against_scipy(s)


def test_refresh_recomputes_only_the_blocks_it_is_given():
    # a new interpolant moves every knot and point: refresh redoes the blocks named, keeps the others as they were
    from bspline_editor.core import interpolation

    q = examples.wave(40, 3).points
    old = interpolation(q, 3).curve
    moved = q.copy()
    moved[20] += (0.3, -0.2)
    new = interpolation(moved, 3).curve
    s = LodSampler(old, np.full(old.span_count, 5))
    before_t, before_xy, before_values = s.t.copy(), s.xy.copy(), s.values.copy()
    s.refresh(new, [(15, 22), (30, 31)])
    assert s.curve is new
    fresh = LodSampler(new, s.counts)
    inside = np.isin(s.block, np.r_[15:22, 30])
    assert np.array_equal(s.t[inside], fresh.t[inside]) and np.allclose(s.xy[inside], fresh.xy[inside], atol=1e-12)
    assert np.allclose(s.values[inside], fresh.values[inside], atol=1e-14)
    assert np.array_equal(s.t[~inside], before_t[~inside]) and np.array_equal(s.xy[~inside], before_xy[~inside])
    assert np.array_equal(s.values[~inside], before_values[~inside])
    s.refresh(new, [(0, s.span_count)])
    check_against_scipy(s)


def test_refresh_refuses_another_layout_or_weights():
    c = examples.wave(12, 3)
    s = LodSampler(c, np.full(c.span_count, 4))
    for other in (examples.wave(13, 3), c.with_weights(np.linspace(1.0, 2.0, 12))):
        with pytest.raises(ValueError, match="same layout"):
            s.refresh(other, [(0, 2)])
    assert s.curve is c
