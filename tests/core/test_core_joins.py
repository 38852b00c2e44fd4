"""Joins (:mod:`bspline_editor.core.joins`): split and merge exactly (scipy's BSpline as the oracle for the
pieces), the continuity at a join on analytic cases, and bad input refused."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from bspline_editor import examples
from bspline_editor.core import Curve
from bspline_editor.core.joins import continuity, curvature, merge, reversed_curve, split


def _size(curve: Curve) -> float:
    return float(np.hypot(*np.ptp(curve.points, axis=0)))


def _scipy(curve: Curve):
    """scipy's value of an open polynomial curve."""
    return BSpline(curve.knots, curve.points, curve.degree, extrapolate=False)


def _random_curve(draw_seed: int, degree: int, n: int, closed=False, rational=False) -> Curve:
    rng = np.random.default_rng(draw_seed)
    points = rng.uniform(-5, 5, (n, 2))
    weights = rng.uniform(0.3, 3.0, n) if rational else None
    if closed:
        return Curve(points, degree, closed=True, weights=weights)
    inner = np.sort(rng.uniform(0, 10, n - degree - 1))
    knots = np.concatenate([[0.0] * (degree + 1), inner, [10.0] * (degree + 1)])
    return Curve(points, degree, knots, weights=weights)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10**6), degree=st.integers(1, 5), extra=st.integers(0, 6), where=st.floats(0.01, 0.99))
def test_split_pieces_are_the_curve_on_each_side_and_scipy_agrees(seed, degree, extra, where):
    curve = _random_curve(seed, degree, degree + 1 + extra)
    lo, hi = curve.domain
    t = lo + where * (hi - lo)
    left, right = split(curve, t)
    assert left.domain == (lo, t) and right.domain == (t, hi)
    u, v = np.linspace(lo, t, 97), np.linspace(t, hi, 97)
    tol = 1e-12 * _size(curve)
    assert np.abs(left.evaluate(u) - curve.evaluate(u)).max() <= tol
    assert np.abs(right.evaluate(v) - curve.evaluate(v)).max() <= tol
    for piece, s in ((left, u[:-1]), (right, v[:-1])):  # scipy on each piece (its right end is open)
        assert np.abs(_scipy(piece)(s) - curve.evaluate(s)).max() <= tol


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10**6), degree=st.integers(1, 4), extra=st.integers(0, 5), where=st.floats(0.05, 0.95),
       rational=st.booleans())
def test_merge_then_split_at_the_joint_gives_back_both_curves(seed, degree, extra, where, rational):
    curve = _random_curve(seed, degree, degree + 1 + extra, rational=rational)
    lo, hi = curve.domain
    t = lo + where * (hi - lo)
    left, right = split(curve, t)
    merged = merge(left, right)
    assert merged.degree == degree
    # the same points in space: the joint where it was, the parameter of both parts unchanged
    tol = 1e-11 * _size(curve)
    s = np.linspace(*merged.domain, 301)
    assert np.abs(merged.evaluate(s) - curve.evaluate(np.clip(s, lo, hi))).max() <= tol
    again_left, again_right = split(merged, t)
    u, v = np.linspace(lo, t, 51), np.linspace(t, merged.domain[1], 51)
    assert np.abs(again_left.evaluate(u) - left.evaluate(u)).max() <= tol
    assert np.abs(again_right.evaluate(v) - right.evaluate(np.clip(v, t, hi))).max() <= tol
    # a smooth joint keeps a knot of multiplicity 1 (d - k with k = d - 1); degree 1 keeps its corner knot
    if not rational:
        assert np.count_nonzero(np.isclose(merged.knots, t, rtol=0, atol=1e-9)) == 1


def test_merge_runs_the_curves_as_one_path_whichever_ends_meet():
    curve = examples.figure_6_7()
    left, right = split(curve, 3.5)
    for a, b in ((left, right), (right, left), (reversed_curve(left), right), (left, reversed_curve(right))):
        merged = merge(a, b)
        ends = merged.evaluate(np.array(merged.domain))
        expected = curve.evaluate(np.array(curve.domain))
        assert min(np.abs(ends - expected).max(), np.abs(ends[::-1] - expected).max()) <= 1e-12
        assert merged.n == curve.n + 1


def test_merge_raises_a_lower_degree_and_refuses_curves_that_do_not_meet():
    line = Curve([[8.0, 0.5], [10.0, 0.5]], 1)
    curve = examples.figure_6_7()
    end = curve.evaluate(np.array([curve.domain[1]]))[0]
    line = Curve([end, end + [2.0, 0.0]], 1)
    merged = merge(curve, line)
    assert merged.degree == 2 and np.allclose(merged.evaluate(np.array([merged.domain[1]]))[0], end + [2.0, 0.0])
    with pytest.raises(ValueError, match="do not meet: their nearest ends are"):
        merge(curve, Curve([end + [1.0, 1.0], end + [3.0, 1.0]], 1))
    with pytest.raises(ValueError, match="closed"):
        merge(examples.circle(), curve)


@pytest.mark.parametrize("degree", [2, 3])
@pytest.mark.parametrize("where", [0.0, 0.3, 0.5, 1.0])
def test_a_closed_curve_opens_at_t_into_one_open_curve(degree, where):
    curve = Curve(examples.figure_6_7().points, degree, closed=True)
    lo, hi = curve.domain
    t = lo + where * (hi - lo)
    opened = split(curve, t)
    assert not opened.closed and opened.domain == (t, t + curve.period)
    u = np.linspace(t, t + curve.period, 401)
    assert np.abs(opened.evaluate(u) - curve.evaluate(np.where(u > hi, u - curve.period, u))).max() <= 1e-12 * _size(curve)


def test_the_circle_split_in_two_is_smooth_at_the_cut():
    circle = examples.circle(2.0)
    opened = split(circle, circle.domain[0] + 0.3 * circle.period)
    lo, hi = opened.domain
    a, b = split(opened, lo + 0.5 * (hi - lo))
    c = continuity(a, "end", b, "start")
    assert c.level == 3 and c.gap <= 1e-12 and c.angle <= 1e-12 and c.curvature <= 1e-9
    assert np.allclose(curvature(a, np.linspace(*a.domain, 9)), 0.5, atol=1e-12)  # 1 / radius, turning left
    assert str(c) == "G3"


def test_a_corner_is_g0_with_its_angle_and_apart_curves_are_apart():
    a = Curve([[0.0, 0.0], [1.0, 0.0]], 1)
    b = Curve([[1.0, 0.0], [1.0 + math.cos(0.4), math.sin(0.4)]], 1)
    c = continuity(a, "end", b, "start")
    assert c.level == 0 and c.angle == pytest.approx(0.4, abs=1e-15)
    # the same join read from the other curve's side, or with a curve named by its other end, reversed
    assert continuity(b, "start", a, "end").angle == pytest.approx(0.4, abs=1e-15)
    assert continuity(reversed_curve(a), "start", b, "start").level == 0
    far = continuity(a, "start", b, "start")
    assert far.level == -1 and far.gap == pytest.approx(1.0) and str(far) == "apart"


def test_g1_but_not_g2_where_the_curvature_jumps():
    line = Curve([[-1.0, 0.0], [0.0, 0.0]], 1)
    arc = Curve([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], 2)  # leaves tangentially, with curvature
    c = continuity(line, "end", arc, "start")
    assert c.level == 1 and c.angle <= 1e-15 and c.curvature == pytest.approx(1.0)
    # the curvature's sign follows the direction of travel: the arc run backwards into the line turns right
    assert curvature(reversed_curve(arc), np.array([1.0]))[0] == pytest.approx(-curvature(arc, np.array([0.0]))[0])


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda c: continuity(c, "middle", c, "start"), "a_end must be 'start' or 'end'"),
        (lambda c: continuity(examples.circle(), "end", c, "start"), "closed: it has no ends"),
        (lambda c: continuity(c, "end", c, "start", angle_tolerance=-1.0), "angle tolerance"),
        (lambda c: split(c, c.domain[0]), "strictly inside the domain"),
        (lambda c: split(c, float("nan")), "finite number"),
        (lambda c: split(c, "2"), "finite number"),
        (lambda c: reversed_curve(examples.circle()), "closed curve"),
    ],
)
def test_bad_input_is_refused_with_a_message(call, message):
    with pytest.raises(ValueError, match=message):
        call(examples.figure_6_7())


# -- match, blend, deviation ---------------------------------------------------------------------------------

from bspline_editor.core.joins import blend, deviation, match  # noqa: E402


def _pair():
    a = Curve(examples.figure_6_7().points, 3)
    b = Curve(examples.figure_6_7().points[::-1] * [1, -1] + [12, 3], 3)
    return a, b


def _path_derivatives_fd(curve: Curve, end: str, into: bool, h: float = 1e-3):
    """Unit tangent and curvature along the path at an end, by finite differences of positions (an oracle)."""
    lo, hi = curve.domain
    t0, s = (hi, -1.0) if end == "end" else (lo, 1.0)
    p = curve.evaluate(np.array([t0, t0 + s * h, t0 + 2 * s * h]))
    d1 = (-3 * p[0] + 4 * p[1] - p[2]) / (2 * h) * s
    d2 = (p[0] - 2 * p[1] + p[2]) / h**2
    direction = 1.0 if (end == "start") == into else -1.0
    d1 = d1 * direction
    kappa = (d1[0] * d2[1] - d1[1] * d2[0]) / np.hypot(*d1) ** 3
    return d1 / np.hypot(*d1), kappa


@pytest.mark.parametrize("k", [0, 1, 2, 3])
@pytest.mark.parametrize("a_end, b_end", [("end", "start"), ("start", "end"), ("end", "end"), ("start", "start")])
def test_match_reaches_the_continuity_and_moves_only_k_plus_one_points(k, a_end, b_end):
    a, b = _pair()
    matched = match(a, a_end, b, b_end, k)
    assert continuity(matched, a_end, b, b_end).level >= k
    moved = np.flatnonzero(np.any(matched.points != a.points, axis=1))
    expected = np.arange(a.n - k - 1, a.n) if a_end == "end" else np.arange(k + 1)
    assert set(moved) <= set(expected)  # the others bit for bit
    if k >= 2:  # finite differences agree: the tangent and the curvature, along the path a -> b
        ta, ka = _path_derivatives_fd(matched, a_end, into=False)
        tb, kb = _path_derivatives_fd(b, b_end, into=True)
        assert np.abs(ta - tb).max() < 1e-5 and abs(ka - kb) < 1e-3 * max(abs(kb), 1.0)


def test_match_of_a_rational_curve_keeps_its_weights_and_both_can_move():
    a, b = _pair()
    a = a.with_weight(8, 3.0).with_weight(9, 0.5)
    for k in range(4):
        matched = match(a, "end", b, "start", k)
        assert continuity(matched, "end", b, "start").level >= k
        assert np.array_equal(matched.weights, a.weights)
        new_a, new_b = match(a, "end", b, "start", k, keep="both")
        assert continuity(new_a, "end", new_b, "start").level >= k


def test_match_inserts_knots_where_a_has_too_few_points():
    a = Curve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], 2)
    b = Curve([[3.0, 0.0], [4.0, 1.0], [5.0, 0.0]], 2)
    matched = match(a, "end", b, "start", 2)
    assert matched.n > a.n and continuity(matched, "end", b, "start").level >= 2
    assert np.allclose(matched.evaluate(np.array([a.domain[0]])), [[0.0, 0.0]])  # its start stays
    with pytest.raises(ValueError, match="raise its degree"):
        match(a, "end", b, "start", 3)


@pytest.mark.parametrize("k", [1, 2, 3])
def test_blend_meets_both_ends_with_the_continuity(k):
    a, b = _pair()
    new = blend(a, "end", b, "start", k, bulge=(0.8, 1.3))
    assert new.degree == 2 * k + 1
    assert continuity(a, "end", new, "start").level >= k
    assert continuity(new, "end", b, "start").level >= k
    with pytest.raises(ValueError, match="bulge"):
        blend(a, "end", b, "start", k, bulge=(0.0, 1.0))
    with pytest.raises(ValueError, match="G1 .. G3"):
        blend(a, "end", b, "start", 0)


def test_deviation_against_a_brute_force_search():
    a = examples.circle(1.0)
    b = examples.circle(1.5, (0.2, 0.0))
    dev = deviation(a, b)
    assert dev.largest == pytest.approx(0.7, abs=1e-12) and dev.smallest == pytest.approx(0.3, abs=1e-12)
    wave = examples.wave(40, 3)
    rng = np.random.default_rng(3)
    other = Curve(wave.points + rng.normal(0, 0.05, wave.points.shape), 3, wave.knots)
    dev = deviation(wave, other)
    ta = np.linspace(*wave.domain, 20_001)
    tb = np.linspace(*other.domain, 100_001)
    A, B = wave.evaluate(ta), other.evaluate(tb)
    nearest = np.array([np.sqrt(((B - p) ** 2).sum(axis=1).min()) for p in A[::4]])
    # the brute force is an upper bound, off by up to about spacing^2 / (8 d) (about 3e-6 here)
    assert nearest.max() - 1e-5 <= dev.largest <= nearest.max() + 1e-9
    assert dev.smallest <= nearest.min() + 1e-6
    ta_, tb_ = dev.largest_at
    gap = np.hypot(*(wave.evaluate(np.array([ta_]))[0] - other.evaluate(np.array([tb_]))[0]))
    assert gap == pytest.approx(dev.largest, rel=1e-12)
    with pytest.raises(ValueError, match="samples"):
        deviation(wave, other, samples=1)


@pytest.mark.parametrize("apart", [0.0, 1e-13, 1e-11])
def test_an_end_without_a_tangent_is_refused_not_matched_to_a_huge_curve(apart):
    """b's first control points coincide (to rounding): its end has no direction, and the scale of the
    match (a's speed over b's) would be 0/0 or without bound (10^31 for points 10^-13 apart)."""
    a = examples.figure_6_7()
    points = np.array([[10, 0], [10, 0], [10, 0], [12, 1], [14, 0]], float)
    points[1, 0] += apart
    b = Curve(points, 3)
    assert match(a, "end", b, "start", 0).points[-1].tolist() == [10.0, 0.0]  # G0 needs no tangent
    for k in (1, 2, 3):
        with pytest.raises(ValueError, match="curve b has no tangent at its end"):
            match(a, "end", b, "start", k)
        with pytest.raises(ValueError, match="curve a has no tangent at its end"):
            match(b, "start", a, "end", k)
        with pytest.raises(ValueError, match="curve b has no tangent at its end"):
            blend(a, "end", b, "start", k)
