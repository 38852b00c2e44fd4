"""ERBS curves (bspline_editor.core.erbs): the blend takes each local curve's position and derivatives at its
knot, locality bit for bit, from_curve against the B-spline's derivatives, closed curves wrap, the sampler
agrees with evaluate, and bad input is refused with a message naming the problem."""

from __future__ import annotations

import numpy as np
import pytest

from bspline_editor.core import Curve, ErbsCurve, sample_erbs
from bspline_editor.examples import wave


def _bezier(points, a=0.0, b=1.0) -> Curve:
    d = len(points) - 1
    return Curve(points, d, [a] * (d + 1) + [b] * (d + 1))


def _random_erbs(seed=0, closed=False, mixed=False, **params) -> ErbsCurve:
    """Local curves of degrees 2..4 on non-uniform knots; ``mixed`` puts a two-span B-spline among them."""
    rng = np.random.default_rng(seed)
    count = 7
    inner = np.cumsum(rng.uniform(0.5, 2.0, count + (1 if closed else 0)))
    if closed:
        period = inner[-1] - inner[0]
        knots = np.concatenate([[inner[-2] - period], inner, [inner[1] + period]])
    else:
        knots = np.concatenate([[inner[0] - 1.0], inner, [inner[-1] + 0.7]])
    curves = []
    for j in range(count):
        degree = 2 + j % 3
        points = rng.normal(size=(degree + 1, 2)) + [2.0 * j, 0.0]
        curves.append(_bezier(points, -1.0, 3.0))  # its own domain [-1, 3], mapped onto [t_j, t_{j+2}]
    if mixed:
        curves[3] = Curve(rng.normal(size=(5, 2)) + [6.0, 0.0], 3)  # two spans: the general path
    return ErbsCurve(knots, curves, closed, **params)


@pytest.mark.parametrize("mixed", [False, True])
@pytest.mark.parametrize("params", [{}, {"alpha": 2.0, "beta": 3.0, "gamma": 0.5, "lam": 0.3}])
def test_the_blend_is_each_local_curve_at_its_knot(mixed, params):
    erbs = _random_erbs(1, mixed=mixed, **params)
    knots = erbs.domain_knots
    for j, t in enumerate(knots):
        local = erbs.local_curves[j]
        a, b = local.domain
        lo, hi = erbs.interval(j)
        u = a + (t - lo) / (hi - lo) * (b - a)
        for r in range(4):
            expected = local.evaluate([u], r)[0] * ((b - a) / (hi - lo)) ** r
            got = erbs.evaluate([t], r)[0]
            assert np.allclose(got, expected, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(expected).max())), (j, r)


@pytest.mark.parametrize("closed", [False, True])
def test_a_moved_local_point_changes_nothing_outside_two_spans_bit_for_bit(closed):
    erbs = _random_erbs(2, closed=closed)
    lo, hi = erbs.domain
    t = np.linspace(lo, hi, 5001)
    for j in (0, 3, len(erbs.local_curves) - 1):
        moved = erbs.with_local_point(j, 1, erbs.local_curves[j].points[1] + [0.3, -0.2])
        a, b = erbs.interval(j)
        if closed and j == 0:  # local curve 0 sits at both ends of the domain
            outside = (t > erbs.knots[2]) & (t < erbs.knots[-3])
        else:
            outside = (t < a) | (t > b)
        for r in range(4):
            before, after = erbs.evaluate(t, r), moved.evaluate(t, r)
            assert np.array_equal(before[outside], after[outside]), (j, r)
            assert not np.array_equal(before[~outside], after[~outside])
        samples_before, samples_after = sample_erbs(erbs, 16, 3), sample_erbs(moved, 16, 3)
        spans = [s for s in range(erbs.span_count) if s not in (j - 1, j) and not (closed and j == 0 and s == erbs.span_count - 1)]
        assert np.array_equal(samples_before.xy[:, spans], samples_after.xy[:, spans])


@pytest.mark.parametrize("local_degree", [1, 2, 3, 4])
@pytest.mark.parametrize("closed", [False, True])
def test_from_curve_matches_the_b_splines_derivatives_at_the_knots(local_degree, closed):
    curve = wave(12, 5, closed=closed)
    if not closed:
        rng = np.random.default_rng(3)
        inner = np.sort(rng.uniform(0.0, 10.0, 12 - 5 - 1))
        curve = Curve(curve.points, 5, np.concatenate([[0.0] * 6, inner, [10.0] * 6]))
    erbs = ErbsCurve.from_curve(curve, local_degree)
    knots = np.unique(curve.knot_values_in_domain())
    assert erbs.closed == closed
    assert np.array_equal(erbs.domain_knots, knots)
    for r in range(min(local_degree, 3) + 1):
        expected, got = curve.evaluate(knots, r), erbs.evaluate(knots, r)
        assert np.allclose(got, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max()), r


def test_from_curve_with_chosen_knots_and_parameters():
    curve = wave(6, 3)
    knots = np.linspace(0.0, curve.domain[1], 9)
    erbs = ErbsCurve.from_curve(curve, 3, knots=knots, beta=2.0)
    assert erbs.parameters["beta"] == 2.0
    assert np.allclose(erbs.evaluate(knots, 1), curve.evaluate(knots, 1), rtol=1e-9, atol=1e-9)
    with pytest.raises(ValueError, match="must lie in the curve's domain"):
        ErbsCurve.from_curve(curve, 3, knots=[-1.0, 1.0])
    with pytest.raises(ValueError, match="the knots must be strictly increasing"):
        ErbsCurve.from_curve(curve, 3, knots=[1.0, 1.0, 2.0])


def test_closed_curves_wrap():
    erbs = ErbsCurve.from_curve(wave(9, 3, closed=True), 3)
    lo, hi = erbs.domain
    t = np.linspace(lo, hi, 101)
    for r in range(4):
        assert np.allclose(erbs.evaluate(t + erbs.period, r), erbs.evaluate(t, r), atol=1e-9)
        assert np.allclose(erbs.evaluate([lo], r), erbs.evaluate([hi], r), atol=1e-9)  # the seam is smooth
    samples = sample_erbs(erbs, 8)
    assert np.allclose(samples.xy[0, 0, 0], samples.xy[0, -1, -1])
    assert len(erbs.local_curves) == len(erbs.knots) - 3


@pytest.mark.parametrize("mixed", [False, True])
@pytest.mark.parametrize("closed", [False, True])
def test_the_sampler_agrees_with_evaluate(mixed, closed):
    erbs = _random_erbs(4, closed=closed, mixed=mixed)
    samples = sample_erbs(erbs, 9, 3)
    t = samples.t.reshape(-1)
    assert samples.xy.shape == (4, erbs.span_count, 9, 2)
    for r in range(4):
        expected = erbs.evaluate(t, r)
        assert np.allclose(samples.flat_xy(r), expected, rtol=1e-10, atol=1e-10 * np.abs(expected).max()), r


@pytest.mark.parametrize("mixed", [False, True])
@pytest.mark.parametrize("closed", [False, True])
def test_sampling_some_spans_gives_their_numbers_of_every_span(mixed, closed):
    erbs = _random_erbs(7, closed=closed, mixed=mixed)
    every = sample_erbs(erbs, 9, 3)
    for spans in ([0], [2, 3], [erbs.span_count - 1, 0], [], np.arange(erbs.span_count)):
        some = sample_erbs(erbs, 9, 3, spans=spans)
        assert some.xy.shape == (4, len(spans), 9, 2)
        assert np.array_equal(some.t, every.t[np.asarray(spans, dtype=int)])
        assert np.array_equal(some.xy, every.xy[:, np.asarray(spans, dtype=int)])  # bit for bit


@pytest.mark.parametrize("spans", [[-1], [7], [1.5], [[0], [9]]])
def test_spans_out_of_range_are_refused(spans):
    erbs = ErbsCurve([0, 1, 2, 3, 4], _curves(3))
    with pytest.raises(ValueError, match=r"spans must be indices from 0 to 1"):
        sample_erbs(erbs, 4, spans=spans)


def test_derivatives_against_finite_differences():
    erbs = _random_erbs(5, mixed=True)
    lo, hi = erbs.domain
    t = np.linspace(lo + 0.01, hi - 0.01, 301)
    h = 1e-5
    for r in range(1, 4):
        difference = (erbs.evaluate(t + h, r - 1) - erbs.evaluate(t - h, r - 1)) / (2 * h)
        value = erbs.evaluate(t, r)
        assert np.abs(difference - value).max() < 1e-5 * np.abs(value).max(), r


def test_an_immutable_value():
    erbs = _random_erbs(6)
    assert not erbs.knots.flags.writeable
    assert erbs == _random_erbs(6) and hash(erbs) == hash(_random_erbs(6))
    other = erbs.with_parameters(beta=2.0)
    assert other != erbs and other.parameters == {"alpha": 1.0, "beta": 2.0, "gamma": 1.0, "lam": 0.5}
    assert erbs.parameters["beta"] == 1.0
    replaced = erbs.with_local_curve(2, erbs.local_curves[3])
    assert replaced.local_curves[2] is erbs.local_curves[3] and erbs.local_curves[2] is not erbs.local_curves[3]
    assert "7 local curves" in repr(erbs)


@pytest.mark.parametrize("kind", ["same degree", "other degree", "b-spline"])
def test_a_replaced_local_curve_gives_the_curve_built_anew(kind):
    erbs = _random_erbs(8)
    old = erbs.local_curves[2]
    new = {
        "same degree": old.with_point(0, old.points[0] + 1.0),
        "other degree": _bezier(np.arange(12.0).reshape(6, 2)),
        "b-spline": Curve(np.arange(10.0).reshape(5, 2) ** 1.5, 2),
    }[kind]
    replaced = erbs.with_local_curve(2, new)
    anew = ErbsCurve(erbs.knots, replaced.local_curves, **erbs.parameters)
    t = np.linspace(*erbs.domain, 777)
    assert replaced == anew
    for r in range(4):
        assert np.array_equal(replaced.evaluate(t, r), anew.evaluate(t, r))
    assert np.array_equal(sample_erbs(replaced, 7, 2).xy, sample_erbs(anew, 7, 2).xy)


def _curves(count, degree=2):
    return [_bezier(np.eye(degree + 1, 2) + j) for j in range(count)]


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(3)), r"4 knots take len\(knots\) - 2 = 2 local curves, got 3"),
        (lambda: ErbsCurve([0, 1, 2], _curves(1)), "an open ERBS curve needs at least 4 knots, got 3"),
        (lambda: ErbsCurve([0, 2, 1, 3], _curves(2)), "knots must be non-decreasing, knot 2 = 1.0 is below knot 1 = 2.0"),
        (lambda: ErbsCurve([0, 1, 1, 3], _curves(2)), r"the domain knots knots\[1:-1\] must be strictly increasing"),
        (lambda: ErbsCurve([0, 1, np.nan, 3], _curves(2)), "knots must be finite, knot 2 is nan"),
        (lambda: ErbsCurve([[0, 1], [2, 3]], _curves(2)), "knots must be one-dimensional"),
        (lambda: ErbsCurve("abcd", _curves(2)), "knots must be a sequence of numbers"),
        (lambda: ErbsCurve([0, 1, 2, 3], [None, None]), "local curve 0: expected a Curve, got NoneType"),
        (lambda: ErbsCurve([0, 1, 2, 3], 5), "local_curves must be a sequence of Curves"),
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(2), closed=1), "closed must be True or False"),
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(2), alpha=-1), "alpha must be positive"),
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(2), lam=2), "lam must lie strictly between 0 and 1"),
        (lambda: ErbsCurve([-1, 0, 1, 2, 4], _curves(2), closed=True), "a closed ERBS curve's knot 4 must be 3.0"),
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(2)).evaluate([5.0]), r"t\[0\] = 5.0 is outside the domain \[1.0, 2.0\]"),
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(2)).evaluate([1.5], 4), "derivatives go up to 3, asked for 4"),
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(2)).evaluate([np.inf]), "t must be finite"),
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(2)).with_local_curve(2, _curves(1)[0]), "local curve index 2 is out of range for 2"),
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(2)).with_local_curve(0, "curve"), "expected a Curve, got str"),
        (lambda: ErbsCurve([0, 1, 2, 3], _curves(2)).with_parameters(gamma=-1), "gamma must be zero or positive"),
        (lambda: ErbsCurve.from_curve(wave(5, 3), 0), "local_degree must be an integer >= 1"),
        (lambda: ErbsCurve.from_curve("curve", 3), "expected a Curve"),
        (lambda: sample_erbs(wave(5, 3)), "expected an ErbsCurve, got Curve"),
        (lambda: sample_erbs(ErbsCurve([0, 1, 2, 3], _curves(2)), 1), "samples_per_span must be an integer >= 2"),
    ],
)
def test_bad_input_is_refused_with_a_clear_message(make, message):
    with pytest.raises(ValueError, match=message):
        make()


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_NUMBER = st.one_of(st.floats(-10, 10), st.sampled_from([np.nan, np.inf, -np.inf]))


@settings(max_examples=80, deadline=None)
@given(
    st.one_of(st.lists(_NUMBER, max_size=9), st.lists(st.floats(-10, 10), max_size=9).map(sorted)),
    st.integers(0, 8),
    st.booleans(),
)
def test_random_knots_and_counts_build_a_curve_or_raise_value_error(knots, count, closed):
    """Whatever the knots and the number of local curves, the result is a curve that evaluates, or a ValueError."""
    try:
        erbs = ErbsCurve(knots, _curves(count), closed)
    except ValueError as exc:
        assert str(exc)
        return
    lo, hi = erbs.domain
    assert np.all(np.isfinite(erbs.evaluate(np.linspace(lo, hi, 7), 3)))


@pytest.mark.parametrize(
    "knots",
    [
        [-1.0, 0.0, 9.036771805713528e-167, 1.0, 1.5, 2.0, 3.0, 4.0, 4.0],  # found by the test above, in CI
        [0.0, 0.0, 1.9554088237410337e-126, 0.5, 1.0, 1.5, 2.0, 3.0, 3.0],  # the same
        [0.0, 0.0, 1e-200, 2e-200, 3e-200, 4e-200, 5e-200, 6e-200, 6e-200],  # a whole domain too short to resolve
        [0.0, 1e6, 1e6 + 1e-6, 1e6 + 1.0, 1e6 + 2.0, 1e6 + 3.0, 1e6 + 4.0, 1e6 + 5.0, 1e6 + 6.0],  # far from 0
    ],
)
def test_knots_repeated_to_rounding_are_refused_by_name(knots):
    """Their third derivative would be 1/dt^3 = inf: a knot closer than 1e-9 max(1, |t|) is a repeated one."""
    with pytest.raises(ValueError, match=r"knots \d+ and \d+ are .* apart, closer than"):
        ErbsCurve(knots, _curves(7))


def test_the_shortest_interval_allowed_evaluates_every_derivative_finitely():
    knots = [0.0, 0.0, 1e-9, 0.2, 0.4, 0.6, 0.8, 1.0, 1.0]
    erbs = ErbsCurve(knots, _curves(7))
    assert np.all(np.isfinite(erbs.evaluate(np.linspace(0.0, 1.0, 13), 3)))
    assert np.all(np.isfinite(erbs.evaluate(np.linspace(0.0, 1e-9, 5), 3)))


def test_a_rational_local_curve_goes_through_its_own_evaluation():
    erbs = _random_erbs(9)
    quarter = Curve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 2, [0, 0, 0, 1, 1, 1], weights=[1.0, 2**-0.5, 1.0])
    rational = erbs.with_local_curve(3, quarter)
    t = rational.domain_knots[3]
    for r in range(4):
        lo, hi = rational.interval(3)
        expected = quarter.evaluate([(t - lo) / (hi - lo)], r)[0] / (hi - lo) ** r
        assert np.allclose(rational.evaluate([t], r)[0], expected, rtol=1e-12, atol=1e-12)
    assert np.allclose(np.linalg.norm(quarter.evaluate(np.linspace(0, 1, 5)), axis=1), 1.0)  # a true arc
