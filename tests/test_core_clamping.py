"""core/clamping.py: the clamped form of open (any knots) and closed curves, rational or not, is the same curve."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bspline_editor import examples
from bspline_editor.core import Curve
from bspline_editor.core.clamping import clamp_rows, clamped, closed_from_clamped, is_clamped
from bspline_editor.core.knots import clamped_uniform_knots, multiplicity
from exchange_checks import random_curve, size_of


def same_curve(a: Curve, b: Curve, rel=1e-13):
    lo, hi = a.domain
    assert b.domain == (lo, hi)
    t = np.linspace(lo, hi, 3001)
    err = np.abs(a.evaluate(t) - b.evaluate(t)).max()
    assert err <= rel * size_of(a), err


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    degree=st.integers(1, 7),
    closed=st.booleans(),
    rational=st.booleans(),
)
def test_clamped_is_the_same_curve(seed, degree, closed, rational):
    curve = random_curve(np.random.default_rng(seed), degree, closed, rational)
    c = clamped(curve)
    assert is_clamped(c) and not c.closed and c.degree == degree
    assert c.rational == curve.rational
    same_curve(curve, c)
    # starts and ends at its first and last control points
    lo, hi = curve.domain
    ends = curve.evaluate([lo, hi])
    assert np.allclose(ends, c.points[[0, -1]], rtol=0, atol=1e-13 * size_of(curve))
    if closed:
        assert np.array_equal(c.points[0], c.points[-1])  # one seam point, exactly
        assert np.array_equal(c.weights[0], c.weights[-1])


def test_a_clamped_curve_comes_back_unchanged():
    rational = Curve([[0, 0], [1, 2], [3, 1], [4, 0]], 2, weights=[1, 0.5, 2, 1])
    for curve in (examples.figure_6_7(), rational):
        assert clamped(curve) is curve


def test_rows_no_insertion_touched_are_the_curves_own_bits():
    rng = np.random.default_rng(4)
    curve = random_curve(rng, 3, closed=True, rational=True, extra=8)
    c = clamped(curve)
    # the inner points of the clamped curve are points of the closed curve, bit for bit
    inner = c.points[curve.degree : -curve.degree]
    own = {tuple(p) for p in curve.points.tolist()}
    assert inner.size and all(tuple(p) in own for p in inner.tolist())


def test_clamp_rows_keeps_track_of_the_original_rows():
    U = np.arange(10.0)  # uniform, unclamped, degree 2, 7 coefficients, domain [2, 7]
    C = np.arange(14.0).reshape(7, 2)
    V, R, kept = clamp_rows(U, C, 2)
    assert V.tolist() == [2, 2, 2, 3, 4, 5, 6, 7, 7, 7]
    assert len(R) == len(V) - 3 and kept.tolist() == [-1, -1, 2, 3, 4, -1, -1]
    assert np.array_equal(R[kept >= 0], C[kept[kept >= 0]])
    # a new row whose blossom arguments (2, 3) are those of row 1 is row 1 (de Boor-Fix), to rounding
    assert np.allclose(R[1], C[1], rtol=0, atol=1e-14)


def test_a_closed_curve_with_a_multiple_seam_knot():
    # the seam knot t_d has multiplicity 2 in a closed cubic: the curve is C1 there
    d, n = 3, 6
    period = np.array([0.0, 0.0, 1.0, 2.5, 3.0, 4.0, 5.0])  # t_d .. t_{n+d}: the seam twice
    T = period[-1]
    knots = np.concatenate([period[n - d : n] - T, period, period[1 : d + 1] + T])
    curve = Curve(np.random.default_rng(1).normal(size=(n, 2)), d, knots, closed=True)
    c = clamped(curve)
    same_curve(curve, c)
    assert c.knots[: d + 1].tolist() == [0.0] * (d + 1)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), degree=st.integers(1, 7), rational=st.booleans())
def test_a_clamped_closed_curve_closes_again(seed, degree, rational):
    curve = random_curve(np.random.default_rng(seed), degree, True, rational)
    back = closed_from_clamped(clamped(curve))
    assert back is not None and back.closed and back.n == curve.n and back.degree == degree
    assert back.rational == curve.rational
    np.testing.assert_allclose(back.knots, curve.knots, rtol=0, atol=1e-14 * np.abs(curve.knots).max())
    np.testing.assert_allclose(back.points, curve.points, rtol=0, atol=1e-12 * size_of(curve))
    np.testing.assert_allclose(back.weights, curve.weights, rtol=1e-12)
    same_curve(curve, back)


def test_the_smoothest_closed_curve_is_found():
    # the seam knot twice in a closed cubic (C1 there): a simple seam knot does not fit, the double one does
    d, n = 3, 6
    period = np.array([0.0, 0.0, 1.0, 2.5, 3.0, 4.0, 5.0])
    T = period[-1]
    knots = np.concatenate([period[n - d : n] - T, period, period[1 : d + 1] + T])
    curve = Curve(np.random.default_rng(1).normal(size=(n, 2)), d, knots, closed=True)
    back = closed_from_clamped(clamped(curve))
    assert back.n == n and np.array_equal(back.knots, curve.knots)
    np.testing.assert_allclose(back.points, curve.points, rtol=0, atol=1e-14)


@pytest.mark.parametrize("degree", [1, 2, 3])
def test_a_corner_where_the_ends_meet_becomes_a_full_seam_knot(degree):
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], dtype=float)
    open_curve = Curve(square, degree, clamped_uniform_knots(5, degree))
    back = closed_from_clamped(open_curve)
    assert back.closed and back.n == 4 and multiplicity(back.knots, back.domain[0]) == degree
    same_curve(open_curve, back)


def test_no_closed_curve_when_the_ends_do_not_meet_or_the_knots_are_not_clamped():
    points = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
    assert closed_from_clamped(Curve(points, 2, clamped_uniform_knots(4, 2))) is None
    assert closed_from_clamped(Curve(np.vstack([points, points[:1]]), 2, np.arange(8.0))) is None  # not clamped
    assert closed_from_clamped(Curve(points, 2, closed=True)) is None


def test_not_a_curve_is_refused():
    with pytest.raises(ValueError, match="Curve"):
        clamped([[0, 0], [1, 1]])
