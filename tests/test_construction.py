"""The constructions of :mod:`bspline_editor.core.construction` against oracles written here.

* de Boor: a textbook recursion (Piegl & Tiller A5.2-style, in place, on homogeneous
  points), the page's matrices from ``basis_factors``, ``Curve.evaluate`` and scipy;
* blossoms: symmetry, multi-affinity, the diagonal, the control points and de Boor's
  points (hypothesis over random curves);
* Bézier pieces: scipy's ``BSpline`` on every span, and an independent rational
  Bernstein evaluation;
* corner cutting: ``Curve.insert_knot``.

Degrees 1 to 7, open (clamped or not) and closed, random knots with repeated ones,
rational through explicit weights from 0.01 to 100.
"""

from __future__ import annotations

import inspect
import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

import bspline_editor.core as core
from bspline_editor.core import (
    Curve,
    basis_factors,
    bezier_pieces,
    bezier_segments,
    blossom,
    blossom_arguments,
    corner_cutting,
    de_boor,
    de_boor_construction,
    format_blossom,
)
from bspline_editor.examples import figure_6_7, wave
from test_core_helpers import local_scipy_piece, random_curve, sample_parameters

DEGREES = range(1, 8)
TOL = 1e-12
CURVE_TAKES_WEIGHTS = "weights" in inspect.signature(Curve).parameters


# --------------------------------------------------------------------------
# oracles and helpers
# --------------------------------------------------------------------------
def random_weights(rng: np.random.Generator, n: int) -> np.ndarray:
    """Weights from 0.01 to 100, log-uniform."""
    return 10.0 ** rng.uniform(-2.0, 2.0, n)


def make_case(seed: int, degree: int, closed: bool, rational: bool, extra: int | None = None):
    """A random curve (repeated knots likely) and its weights (``None`` when not rational)."""
    rng = np.random.default_rng(seed)
    n = degree + 1 + (int(rng.integers(0, 8)) if extra is None else extra)
    curve = random_curve(rng, degree, n, closed, repeat_probability=0.35)
    return rng, curve, (random_weights(rng, n) if rational else None)


def scale(curve: Curve) -> float:
    return float(np.max(np.abs(curve.points)))


def coefficient_weights(curve: Curve, weights) -> np.ndarray:
    """``w_i`` per coefficient (wrapped on a closed curve), ones when ``weights`` is ``None``."""
    w = np.ones(curve.n) if weights is None else np.asarray(weights, float)
    N = len(curve.coefficients)
    return np.array([w[j % curve.n] for j in range(N)])


def textbook_span(knots: np.ndarray, d: int, N: int, t: float) -> int:
    """The largest non-empty span ``d <= i < N`` with ``t_i <= t``: ``t_i <= t < t_{i+1}``, the right end in the last one."""
    return max(j for j in range(d, N) if knots[j] <= t and knots[j] < knots[j + 1])


def textbook_de_boor(knots, coefficients, cw, d: int, t: float, i: int) -> list[np.ndarray]:
    """De Boor's triangle on homogeneous points, in place from the right (as Piegl & Tiller's A5.2 loops), projected.

    ``R[m]`` starts as ``c_{i-d+m}``; after round ``r`` the entries ``m >= r`` hold
    ``P_{i-d+m}^[r]`` with ``alpha = (t - t_j) / (t_{j+d+1-r} - t_j)``, ``j = i-d+m``.
    """
    R = [np.array([*(cw[i - d + m] * coefficients[i - d + m]), cw[i - d + m]]) for m in range(d + 1)]
    levels = [np.array([r[:2] / r[2] for r in R])]
    for r in range(1, d + 1):
        for m in range(d, r - 1, -1):
            j = i - d + m
            alpha = (t - knots[j]) / (knots[j + d + 1 - r] - knots[j])
            R[m] = alpha * R[m] + (1.0 - alpha) * R[m - 1]
        levels.append(np.array([q[:2] / q[2] for q in R[r:]]))
    return levels


def blossom_tolerance(curve: Curve, weights, u, span: int) -> float:
    """A forward error bound for the blossom at ``u``: the recursion run on absolute values.

    With arguments outside the span the ratios leave ``[0, 1]`` and the recursion
    extrapolates; its rounding error is at most about ``2 d eps`` times the result
    of the same recursion on ``|1 - alpha|``, ``|alpha|`` and the absolute homogeneous
    coordinates (``M_xy``, ``M_w``). Projected: ``(M_xy + |p| M_w) / |W|``. Inside the
    span this is ``2 d eps`` times the size of the points, as with a flat tolerance.
    """
    d, knots = curve.degree, curve.knots
    cw = coefficient_weights(curve, weights)
    R = [np.array([np.max(np.abs(cw[j] * curve.coefficients[j])), cw[j]]) for j in range(span - d, span + 1)]
    H = [np.array([*(cw[j] * curve.coefficients[j]), cw[j]]) for j in range(span - d, span + 1)]
    for k in range(1, d + 1):
        for m in range(d, k - 1, -1):
            j = span - d + m
            alpha = (u[k - 1] - knots[j]) / (knots[j + d + 1 - k] - knots[j])
            R[m] = abs(alpha) * R[m] + abs(1.0 - alpha) * R[m - 1]
            H[m] = alpha * H[m] + (1.0 - alpha) * H[m - 1]
    W = abs(H[d][2])
    return 4 * d * np.finfo(float).eps * (R[d][0] + scale(curve) * R[d][1]) / W + 1e-15 * scale(curve)


def homogeneous_piece(curve: Curve, weights, span: int) -> BSpline:
    """scipy's spline of the homogeneous piece ``(w x, w y, w)`` of span ``span``."""
    cw = coefficient_weights(curve, weights)
    H = np.column_stack([curve.coefficients * cw[:, None], cw])
    return local_scipy_piece(curve.knots, curve.degree, span, H)


def rational_point(curve: Curve, weights, span: int, t) -> np.ndarray:
    """The rational curve at ``t`` in span ``span`` by scipy on homogeneous coordinates."""
    h = homogeneous_piece(curve, weights, span)(np.atleast_1d(t))
    return h[:, :2] / h[:, 2:]


def nonempty_spans(curve: Curve) -> list[int]:
    d, k = curve.degree, curve.knots
    return [s for s in range(d, len(curve.coefficients)) if k[s] < k[s + 1]]


def close(a, b, size: float, tol: float = TOL) -> bool:
    return bool(np.max(np.abs(np.asarray(a) - np.asarray(b)), initial=0.0) <= tol * size)


class WeightedCurve(Curve):
    """A stand-in for the coming rational ``Curve``: ``weights`` and ``rational`` attributes, nothing else."""

    def __init__(self, points, degree, knots=None, closed=False, weights=None):
        super().__init__(points, degree, knots, closed)
        self._w = np.ones(self.n) if weights is None else np.asarray(weights, float)

    @property
    def weights(self):
        return self._w

    @property
    def rational(self):
        return bool(np.any(self._w != 1.0))


# --------------------------------------------------------------------------
# de Boor
# --------------------------------------------------------------------------
@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_de_boor_matches_the_textbook_recursion(degree, closed, rational):
    for seed in range(6):
        rng, curve, w = make_case(100 * degree + seed, degree, closed, rational)
        d, knots, N = curve.degree, curve.knots, len(curve.coefficients)
        cw = coefficient_weights(curve, w)
        for t in sample_parameters(rng, knots, d, 15):
            i, levels = de_boor(curve, t, weights=w)
            assert i == textbook_span(knots, d, N, t)
            expected = textbook_de_boor(knots, curve.coefficients, cw, d, t, i)
            assert len(levels) == d + 1
            for k, (got, want) in enumerate(zip(levels, expected)):
                assert got.shape == (d + 1 - k, 2)
                assert close(got, want, scale(curve)), (k, t)
            np.testing.assert_array_equal(levels[0], curve.coefficients[i - d : i + 1])


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_de_boor_levels_are_the_page_matrices_multiplied_from_the_right(degree, closed, rational):
    """Level ``k`` is ``T_{d-k+1} ... T_d`` times the (homogeneous) points, projected."""
    for seed in range(4):
        rng, curve, w = make_case(700 + 100 * degree + seed, degree, closed, rational)
        d = curve.degree
        cw = coefficient_weights(curve, w)
        for t in sample_parameters(rng, curve.knots, d, 10):
            i, levels = de_boor(curve, t, weights=w)
            j, factors = basis_factors(curve.knots, d, t)
            assert i == j
            H = np.column_stack([curve.coefficients * cw[:, None], cw])[i - d : i + 1]
            product = np.eye(d + 1)
            for k in range(1, d + 1):
                product = factors[d - k] @ product  # T_{d-k+1} @ ... @ T_d
                h = product @ H
                assert close(levels[k], h[:, :2] / h[:, 2:], scale(curve)), (k, t)
            row = np.ones((1, 1))
            for T in factors:
                row = row @ T
            h = row @ H  # the page's order, Algorithm 3 first: the same point
            assert close(levels[d][0], h[0, :2] / h[0, 2], scale(curve))


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_de_boor_point_is_the_curve_point(degree, closed):
    for seed in range(6):
        rng, curve, _ = make_case(1500 + 100 * degree + seed, degree, closed, False)
        t = sample_parameters(rng, curve.knots, degree, 20)
        points = np.array([de_boor(curve, x)[1][degree][0] for x in t])
        assert close(points, curve.evaluate(t), scale(curve))


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_rational_de_boor_point_is_the_nurbs_point(degree, closed):
    for seed in range(6):
        rng, curve, w = make_case(2300 + 100 * degree + seed, degree, closed, True)
        for t in sample_parameters(rng, curve.knots, degree, 10):
            i, levels = de_boor(curve, t, weights=w)
            assert close(levels[degree], rational_point(curve, w, i, t), scale(curve))


def test_de_boor_on_the_pages_curve():
    curve = figure_6_7()
    i, levels = de_boor(curve, 3.25)
    assert i == 5  # t_5 = 3 <= 3.25 < t_6 = 4
    assert [lv.shape for lv in levels] == [(3, 2), (2, 2), (1, 2)]
    np.testing.assert_array_equal(levels[0], curve.points[3:6])
    # level 1: w_{2,4}(3.25) = (3.25 - 2) / (4 - 2), w_{2,5}(3.25) = (3.25 - 3) / (5 - 3)
    p = curve.points
    np.testing.assert_allclose(levels[1], [p[3] + 0.625 * (p[4] - p[3]), p[4] + 0.125 * (p[5] - p[4])], atol=1e-15)
    np.testing.assert_allclose(levels[2][0], curve.evaluate([3.25])[0], atol=1e-14)


@pytest.mark.parametrize("degree", DEGREES)
def test_closed_de_boor_reduces_t_modulo_the_period(degree):
    rng, curve, w = make_case(3100 + degree, degree, True, True)
    lo, hi = curve.domain
    for t in rng.uniform(lo, hi, 5):
        i, levels = de_boor(curve, t, weights=w)
        for shift in (-2, 1, 3):
            j, other = de_boor(curve, t + shift * curve.period, weights=w)
            if j == i:  # an ulp from a knot the reduced t may fall in the neighbouring span
                for a, b in zip(levels, other):
                    assert close(a, b, scale(curve), 1e-9)
            assert close(other[degree], levels[degree], scale(curve), 1e-9)
    if np.count_nonzero(curve.knots == lo) <= degree:  # no jump at the seam: the curve closes
        i, levels = de_boor(curve, hi)
        np.testing.assert_allclose(levels[degree][0], de_boor(curve, lo)[1][degree][0], atol=1e-12 * scale(curve))


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_de_boor_construction_extras(degree, closed):
    for rational in (False, True):
        rng, curve, w = make_case(3900 + 10 * degree + rational, degree, closed, rational)
        for t in sample_parameters(rng, curve.knots, degree, 5):
            c = de_boor_construction(curve, t, weights=w)
            i, levels = de_boor(curve, t, weights=w)
            assert c.span == i and c.degree == degree and c.rational == rational
            for a, b in zip(c.levels, levels):
                np.testing.assert_array_equal(a, b)
            np.testing.assert_array_equal(c.point, levels[degree][0])
            np.testing.assert_array_equal(c.coefficient_indices, np.arange(i - degree, i + 1))
            expected_points = c.coefficient_indices % curve.n if closed else c.coefficient_indices
            np.testing.assert_array_equal(c.point_indices, expected_points)
            np.testing.assert_array_equal(curve.points[c.point_indices], levels[0])
            _, factors = basis_factors(curve.knots, degree, c.t)
            ratios = c.leg_ratios()
            for k in range(1, degree + 1):
                T = factors[degree - k]
                r = np.arange(degree + 1 - k)
                np.testing.assert_allclose(c.alphas[k - 1], T[r, r + 1], rtol=0, atol=1e-15)
                j = i - degree + k + r
                np.testing.assert_array_equal(c.alpha_knots[k - 1], np.column_stack([curve.knots[j], curve.knots[j + degree + 1 - k]]))
                # every point sits on the segment between its two parents, at its ratio in the plane
                assert np.all((ratios[k - 1] >= -1e-15) & (ratios[k - 1] <= 1 + 1e-15))
                prev = c.levels[k - 1]
                on_leg = (1 - ratios[k - 1])[:, None] * prev[:-1] + ratios[k - 1][:, None] * prev[1:]
                assert close(c.levels[k], on_leg, scale(curve))
            if rational:
                cw = coefficient_weights(curve, w)[i - degree : i + 1]
                np.testing.assert_array_equal(c.level_weights[0], cw)
                np.testing.assert_allclose(c.level_weights[degree][0], homogeneous_piece(curve, w, i)(c.t)[2], rtol=1e-12)
            else:
                assert all(np.all(lw == 1.0) for lw in c.level_weights)
                assert all(np.array_equal(a, b) for a, b in zip(ratios, c.alphas))


def test_de_boor_results_are_read_only():
    c = de_boor_construction(wave(6, 3), 1.5, weights=np.linspace(1, 2, 6))
    for arrays in (c.levels, c.alphas, c.level_weights):
        for a in arrays:
            with pytest.raises(ValueError):
                a[...] = 0


def test_weights_all_ones_or_all_equal_are_the_plain_curve():
    rng, curve, _ = make_case(4700, 4, False, False)
    t = 0.5 * sum(curve.domain)
    i, plain = de_boor(curve, t)
    _, ones = de_boor(curve, t, weights=np.ones(curve.n))
    _, twos = de_boor(curve, t, weights=np.full(curve.n, 2.0))
    for a, b, c in zip(plain, ones, twos):
        np.testing.assert_array_equal(a, b)
        assert close(a, c, scale(curve))
    assert not de_boor_construction(curve, t, weights=np.ones(curve.n)).rational


@pytest.mark.parametrize("closed", [False, True])
def test_curve_weights_are_used_when_the_curve_has_them(closed):
    """The coming ``Curve.weights`` is picked up without the keyword; ``weights=`` overrides it."""
    rng, base, w = make_case(4800 + closed, 3, closed, True)
    curve = WeightedCurve(base.points, 3, base.knots, closed, weights=w)
    plain = WeightedCurve(base.points, 3, base.knots, closed)
    t = rng.uniform(*base.domain)
    for a, b in zip(de_boor(curve, t)[1], de_boor(base, t, weights=w)[1]):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(de_boor(plain, t)[1], de_boor(base, t)[1]):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(de_boor(curve, t, weights=np.ones(base.n))[1], de_boor(base, t)[1]):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(bezier_pieces(curve).points, bezier_pieces(base, weights=w).points)
    np.testing.assert_array_equal(blossom(curve, [t] * 3, de_boor(base, t)[0]), blossom(base, [t] * 3, de_boor(base, t)[0], weights=w))
    np.testing.assert_array_equal(corner_cutting(curve, t).new_points, corner_cutting(base, t, weights=w).new_points)


def test_de_boor_refuses_bad_input():
    curve = wave(6, 3)
    lo, hi = curve.domain
    with pytest.raises(ValueError, match=r"t = 3.5 is outside the domain \[0.0, 3.0\]"):
        de_boor(curve, 3.5)
    with pytest.raises(ValueError, match="t must be finite, got nan"):
        de_boor(curve, float("nan"))
    for bad in ("1.0", None, [1.0], np.array([1.0, 2.0]), True):
        with pytest.raises(ValueError, match="t must be one real number"):
            de_boor(curve, bad)
    assert de_boor(curve, np.float32(1.5))[0] == de_boor(curve, np.array(1.5))[0] == de_boor(curve, 1.5)[0]
    with pytest.raises(ValueError, match="expected a Curve, got list"):
        de_boor([[0, 0]], 0.5)
    with pytest.raises(ValueError, match=r"weights must have shape \(6,\), one per control point, got \(5,\)"):
        de_boor(curve, 1.0, weights=np.ones(5))
    with pytest.raises(ValueError, match="weight 2 is -1.0"):
        de_boor(curve, 1.0, weights=[1, 1, -1, 1, 1, 1])
    with pytest.raises(ValueError, match="weight 0 is 0.0"):
        de_boor(curve, 1.0, weights=[0, 1, 1, 1, 1, 1])
    with pytest.raises(ValueError, match="weight 5 is nan"):
        de_boor(curve, 1.0, weights=[1, 1, 1, 1, 1, float("nan")])
    with pytest.raises(ValueError, match="weights must be 6 positive numbers"):
        de_boor(curve, 1.0, weights=["a"] * 6)


# --------------------------------------------------------------------------
# blossoms
# --------------------------------------------------------------------------
cases = st.builds(
    lambda seed, degree, closed, rational: (seed, *make_case(seed, degree, closed, rational)),
    st.integers(0, 2**32 - 1),
    st.integers(1, 7),
    st.booleans(),
    st.booleans(),
)


def pick_span(rng, curve) -> int:
    spans = nonempty_spans(curve)
    return int(spans[rng.integers(0, len(spans))])


@settings(max_examples=80, deadline=None)
@given(cases)
def test_blossom_gives_the_control_points_and_the_curve(case):
    seed, rng, curve, w = case
    d, knots = curve.degree, curve.knots
    i = pick_span(rng, curve)
    for j in range(i - d, i + 1):
        u = knots[j + 1 : j + d + 1]  # outside the span: the recursion extrapolates, so the bound decides
        assert close(blossom(curve, u, i, weights=w), curve.coefficients[j], 1.0, blossom_tolerance(curve, w, u, i))
    for t in np.concatenate([rng.uniform(knots[i], knots[i + 1], 5), knots[i : i + 2]]):
        assert close(blossom(curve, [t] * d, i, weights=w), rational_point(curve, w, i, t)[0], scale(curve))
        if w is None and knots[i] <= t < knots[i + 1]:
            assert close(blossom(curve, [t] * d, i), curve.evaluate([t])[0], scale(curve))


@settings(max_examples=80, deadline=None)
@given(cases)
def test_blossom_is_symmetric(case):
    seed, rng, curve, w = case
    d, knots = curve.degree, curve.knots
    i = pick_span(rng, curve)
    u = rng.uniform(knots[i], knots[i + 1], d)
    value = blossom(curve, u, i, weights=w)
    perms = list(itertools.permutations(range(d)))
    for p in [perms[m] for m in rng.choice(len(perms), min(len(perms), 12), replace=False)]:
        assert close(blossom(curve, u[list(p)], i, weights=w), value, scale(curve))


@settings(max_examples=80, deadline=None)
@given(cases)
def test_blossom_is_affine_in_each_argument(case):
    """The (homogeneous) blossom is an affine function of each argument, the others fixed."""
    seed, rng, curve, w = case
    d, knots = curve.degree, curve.knots
    i = pick_span(rng, curve)
    a, b = knots[i], knots[i + 1]
    h = b - a
    u = rng.uniform(a, b, d)
    x, y = rng.uniform(a - h, b + h, 2)
    lam = rng.uniform(-1.0, 2.0)
    for m in range(d):
        ux, uy, um = u.copy(), u.copy(), u.copy()
        ux[m], uy[m], um[m] = x, y, lam * x + (1 - lam) * y
        fx, fy, fm = (blossom(curve, v, i, weights=w, homogeneous=True) for v in (ux, uy, um))
        size = max(np.max(np.abs(fx)), np.max(np.abs(fy)), 1e-300)
        assert close(fm, lam * fx + (1 - lam) * fy, size, 1e-11)
    if w is None:
        fx, fy, fm = (blossom(curve, v, i) for v in (ux, uy, um))
        assert close(fm, lam * fx + (1 - lam) * fy, scale(curve) * (2 + abs(lam)) ** d, 1e-11)


@settings(max_examples=60, deadline=None)
@given(cases)
def test_blossom_labels_give_de_boors_points(case):
    seed, rng, curve, w = case
    d = curve.degree
    t = float(rng.uniform(*curve.domain))
    labels = blossom_arguments(curve, t)
    c = de_boor_construction(curve, t, weights=w)
    assert labels.span == c.span and labels.t == c.t
    for k in range(d + 1):
        args, mask = labels.levels[k], labels.parameter_masks[k]
        assert args.shape == mask.shape == (d + 1 - k, d)
        assert np.all(np.count_nonzero(mask, axis=1) == k)
        assert np.all(args[mask] == c.t)
        assert np.all(np.diff(args, axis=1) >= 0)
        got = blossom(curve, args, c.span, weights=w)  # all rows of the level at once
        for r in range(d + 1 - k):
            assert close(got[r], c.levels[k][r], 1.0, blossom_tolerance(curve, w, args[r], c.span)), (k, r)
    np.testing.assert_array_equal(labels.levels[0], labels.coefficient_arguments[c.coefficient_indices])


def test_blossom_takes_many_argument_lists_at_once():
    rng, curve, w = make_case(5100, 4, True, True)
    i = nonempty_spans(curve)[1]
    u = rng.uniform(curve.knots[i], curve.knots[i + 1], (3, 5, 4))
    got = blossom(curve, u, i, weights=w)
    assert got.shape == (3, 5, 2)
    for idx in np.ndindex(3, 5):
        np.testing.assert_array_equal(got[idx], blossom(curve, u[idx], i, weights=w))
    assert blossom(curve, u, i, weights=w, homogeneous=True).shape == (3, 5, 3)
    np.testing.assert_array_equal(blossom(curve, u[0, 0], i, homogeneous=True)[2], 1.0)


def test_blossom_refuses_bad_input():
    curve = Curve(np.arange(14.0).reshape(7, 2), 2, [0, 0, 0, 1, 2, 2, 3, 4, 4, 4])
    with pytest.raises(ValueError, match=r"span 4 is empty: t_4 = t_5 = 2.0"):
        blossom(curve, [1.5, 1.5], 4)
    with pytest.raises(ValueError, match=r"span 1 is not a span of the domain: the domain's spans are 2 \.\. 6"):
        blossom(curve, [1.5, 1.5], 1)
    with pytest.raises(ValueError, match="span 7 is not a span"):
        blossom(curve, [1.5, 1.5], 7)
    with pytest.raises(ValueError, match="span must be an integer knot index, got True"):
        blossom(curve, [1.5, 1.5], True)
    with pytest.raises(ValueError, match="span must be an integer knot index, got 3.0"):
        blossom(curve, [1.5, 1.5], 3.0)
    with pytest.raises(ValueError, match=r"a degree-2 blossom takes 2 arguments, u has shape \(3,\)"):
        blossom(curve, [1, 2, 3], 3)
    with pytest.raises(ValueError, match=r"u has shape \(\)"):
        blossom(curve, 1.5, 3)
    with pytest.raises(ValueError, match=r"u must be finite, u\[1\] is inf"):
        blossom(curve, [1, np.inf], 3)
    with pytest.raises(ValueError, match="u must be 2 numbers"):
        blossom(curve, ["a", "b"], 3)


# --------------------------------------------------------------------------
# blossom labels
# --------------------------------------------------------------------------
def test_format_blossom():
    assert format_blossom([2.0, 3.0]) == "f(2, 3)"
    assert format_blossom([0.5, 2.25, -1.0]) == "f(0.5, 2.25, -1)"
    assert format_blossom([1 / 3, 1234.5678, -0.0]) == "f(0.3333, 1235, 0)"
    assert format_blossom([1e-5, 2.5e7]) == "f(1e-05, 25000000)"
    assert format_blossom([2, 2.5, 3], [False, True, False]) == "f(2, t, 3)"
    assert format_blossom([1 / 3], digits=6, name="P", symbol="u") == "P(0.333333)"
    assert format_blossom([]) == "f()"
    with pytest.raises(ValueError, match="is_parameter has 1 entries for 2 arguments"):
        format_blossom([1, 2], [True])


def test_blossom_labels_on_the_pages_curve():
    """Degree 2, knots {0,0,0,1,...,7,8,8,8}: p_j = f(t_{j+1}, t_{j+2})."""
    labels = blossom_arguments(figure_6_7())
    assert labels.point_label(3) == "f(2, 3)"
    assert labels.point_label(0) == "f(0, 0)"
    assert labels.point_label(1) == "f(0, 1)"
    assert labels.point_label(9) == "f(8, 8)"
    assert labels.t is None and labels.span is None and labels.levels == ()
    with pytest.raises(ValueError, match="without a parameter t"):
        labels.level_label(0, 0)
    at = blossom_arguments(figure_6_7(), 3.25)
    assert at.span == 5
    assert [at.level_label(0, r) for r in range(3)] == ["f(2, 3)", "f(3, 4)", "f(4, 5)"]
    assert [at.level_label(1, r, symbolic=True) for r in range(2)] == ["f(3, t)", "f(t, 4)"]
    assert [at.level_label(1, r) for r in range(2)] == ["f(3, 3.25)", "f(3.25, 4)"]
    assert at.level_label(2, 0, symbolic=True) == "f(t, t)"


@pytest.mark.parametrize("degree", DEGREES)
def test_closed_labels_repeat_with_the_period(degree):
    rng, curve, _ = make_case(5300 + degree, degree, True, False)
    labels = blossom_arguments(curve)
    n = curve.n
    assert labels.coefficient_arguments.shape == (n + degree, degree)
    assert labels.point_arguments.shape == (n, degree)
    np.testing.assert_allclose(
        labels.coefficient_arguments[n:], labels.coefficient_arguments[:degree] + curve.period, rtol=0, atol=1e-9 * curve.period
    )
    for j in range(n + degree):
        i = [s for s in nonempty_spans(curve) if s - degree <= j <= s]
        if i:
            got = blossom(curve, labels.coefficient_arguments[j], i[0])
            assert close(got, curve.points[j % n], scale(curve))


# --------------------------------------------------------------------------
# Bézier pieces
# --------------------------------------------------------------------------
@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_bezier_segments_match_scipy_on_every_span(degree, closed):
    for seed in range(5):
        rng, curve, _ = make_case(6000 + 100 * degree + seed, degree, closed, False)
        segments = bezier_segments(curve)
        spans = nonempty_spans(curve)
        assert len(segments) == len(spans)
        for s, seg in zip(spans, segments):
            a, b = curve.knots[s], curve.knots[s + 1]
            assert seg.degree == degree and not seg.closed and seg.n == degree + 1
            np.testing.assert_array_equal(seg.knots, [a] * (degree + 1) + [b] * (degree + 1))
            t = np.linspace(a, b, 60)
            want = local_scipy_piece(curve.knots, degree, s, curve.coefficients)(t)
            assert close(seg.evaluate(t), want, scale(curve)), s


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_rational_bezier_pieces_are_the_rational_pieces(degree, closed):
    """Each piece, evaluated as a rational Bézier curve by Bernstein polynomials, is the NURBS piece."""
    for seed in range(4):
        rng, curve, w = make_case(6800 + 100 * degree + seed, degree, closed, True)
        pieces = bezier_pieces(curve, weights=w)
        assert pieces.rational
        np.testing.assert_array_equal(pieces.spans, nonempty_spans(curve))
        for s, a, b, P, W in zip(*pieces):
            assert P.shape == (degree + 1, 2) and W.shape == (degree + 1,)
            assert np.all(W > 0)
            t = np.linspace(a, b, 40)
            x = (t - a) / (b - a)
            B = np.array([[math.comb(degree, r) * (1 - v) ** (degree - r) * v**r for r in range(degree + 1)] for v in x])
            got = (B * W) @ P / (B @ W)[:, None]
            assert close(got, rational_point(curve, w, s, t), scale(curve), 1e-11), s


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_bezier_pieces_end_at_the_curve_points(degree, closed):
    rng, curve, _ = make_case(7600 + degree, degree, closed, False)
    pieces = bezier_pieces(curve)
    assert pieces.points.shape == (len(pieces.spans), degree + 1, 2)
    assert not pieces.rational and np.all(pieces.weights == 1.0)
    assert close(pieces.points[:, 0], curve.evaluate(pieces.left), scale(curve))
    inner = pieces.right < curve.domain[1]  # a knot of multiplicity d + 1 would jump; compare from the left
    ends = np.array([de_boor(curve, b)[1][degree][0] for b in pieces.right])
    left_limits = np.array([local_scipy_piece(curve.knots, degree, s, curve.coefficients)(b) for s, b in zip(pieces.spans, pieces.right)])
    assert close(pieces.points[:, -1], left_limits, scale(curve))
    assert close(pieces.points[~inner, -1], ends[~inner], scale(curve))


def test_bezier_pieces_of_a_bezier_curve_are_its_points():
    curve = Curve(np.random.default_rng(1).normal(size=(5, 2)), 4)  # clamped, one span: it is its own Bézier form
    pieces = bezier_pieces(curve)
    assert len(pieces.spans) == 1
    assert close(pieces.points[0], curve.points, scale(curve))
    seg = bezier_segments(curve)[0]
    np.testing.assert_array_equal(seg.knots, curve.knots)


def test_bezier_pieces_scale_to_a_thousand_points():
    curve = wave(1000, 3)
    pieces = bezier_pieces(curve)
    assert pieces.points.shape == (997, 4, 2)
    t = np.linspace(*curve.domain, 5001)
    s = np.minimum(np.searchsorted(pieces.left, t, "right") - 1, len(pieces.spans) - 1)
    x = (t - pieces.left[s]) / (pieces.right[s] - pieces.left[s])
    B = np.stack([(1 - x) ** 3, 3 * (1 - x) ** 2 * x, 3 * (1 - x) * x**2, x**3], axis=1)
    got = np.einsum("mk,mkc->mc", B, pieces.points[s])
    assert close(got, curve.evaluate(t), scale(curve))


def test_rational_bezier_segments_carry_their_weights():
    rng, curve, w = make_case(7900, 3, False, True)
    if not CURVE_TAKES_WEIGHTS:
        with pytest.raises(ValueError, match="Curve does not take weights yet: use bezier_pieces"):
            bezier_segments(curve, weights=w)
        return
    pieces = bezier_pieces(curve, weights=w)  # pragma: no cover - once Curve takes weights
    for seg, W in zip(bezier_segments(curve, weights=w), pieces.weights):
        np.testing.assert_array_equal(seg.weights, W)


# --------------------------------------------------------------------------
# knot insertion as corner cutting
# --------------------------------------------------------------------------
def insertion_parameters(rng, curve) -> list[float]:
    """Random parameters, every knot of the domain, both ends and (closed) values outside the domain."""
    lo, hi = curve.domain
    t = list(rng.uniform(lo, hi, 6)) + list(curve.knot_values_in_domain()) + [lo, hi]
    if curve.closed:
        t += [lo - 0.3 * curve.period, hi + 1.7 * curve.period]
    return [float(x) for x in t]


def check_cutting(curve: Curve, cc, w=None):
    d = curve.degree
    n = curve.n
    assert cc.old_points.shape == (n, 2) and cc.new_points.shape == (n + 1, 2)
    assert np.count_nonzero(cc.cut) == d
    a, b = cc.legs.T
    assert np.all(a[~cc.cut] == b[~cc.cut]) and np.all(cc.ratios[~cc.cut] == 0)
    step = (b[cc.cut] - a[cc.cut]) % n if curve.closed else b[cc.cut] - a[cc.cut]
    assert np.all(step == 1)  # each cut point on a leg p_a p_{a+1} of the old polygon
    assert np.all((cc.ratios >= 0) & (cc.ratios <= 1)) and np.all((cc.alphas >= 0) & (cc.alphas <= 1))
    on_leg = (1 - cc.ratios)[:, None] * cc.old_points[a] + cc.ratios[:, None] * cc.old_points[b]
    assert close(cc.new_points, on_leg, scale(curve))
    np.testing.assert_array_equal(cc.new_points[~cc.cut], cc.old_points[a[~cc.cut]])


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_corner_cutting_agrees_with_insert_knot(degree, closed):
    tried = 0
    for seed in range(5):
        rng, curve, _ = make_case(8000 + 100 * degree + seed, degree, closed, False)
        for t in insertion_parameters(rng, curve):
            try:
                want = curve.insert_knot(t)
            except ValueError as exc:
                with pytest.raises(ValueError, match="cannot insert"):
                    corner_cutting(curve, t)
                assert "cannot insert" in str(exc)
                continue
            cc = corner_cutting(curve, t)
            tried += 1
            assert close(cc.new_points, want.points, scale(curve)), t
            np.testing.assert_allclose(cc.new_knots, want.knots, rtol=0, atol=1e-12 * max(1.0, np.max(np.abs(curve.knots))))
            check_cutting(curve, cc)
            assert cc.curve().closed == closed and close(cc.curve().points, want.points, scale(curve))
            np.testing.assert_array_equal(cc.alphas, cc.ratios)
    assert tried > 20


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("degree", DEGREES)
def test_rational_corner_cutting_keeps_the_rational_curve(degree, closed):
    for seed in range(3):
        rng, curve, w = make_case(8800 + 100 * degree + seed, degree, closed, True)
        lo, hi = curve.domain
        for t in rng.uniform(lo, hi, 4):
            cc = corner_cutting(curve, t, weights=w)
            check_cutting(curve, cc, w)
            plain = corner_cutting(curve, t)
            np.testing.assert_array_equal(cc.alphas, plain.alphas)  # Boehm's ratios do not depend on weights
            np.testing.assert_array_equal(cc.legs, plain.legs)
            np.testing.assert_array_equal(cc.old_weights, w)
            # the new rational curve, by scipy on homogeneous coordinates, is the old one
            new = Curve(cc.new_points, degree, cc.new_knots, closed=closed)
            for x in np.linspace(lo, hi, 25):
                i = de_boor(curve, x)[0]
                j = de_boor(new, x)[0]
                assert close(rational_point(new, cc.new_weights, j, x), rational_point(curve, w, i, x), scale(curve), 1e-11)


@pytest.mark.parametrize("closed", [False, True])
def test_corner_cutting_on_a_weighted_curve_stand_in(closed):
    rng, base, w = make_case(9600 + closed, 3, closed, True)
    t = float(rng.uniform(*base.domain))
    cc = corner_cutting(WeightedCurve(base.points, 3, base.knots, closed, weights=w), t)
    assert cc.new_weights is not None
    if not CURVE_TAKES_WEIGHTS:
        with pytest.raises(ValueError, match="Curve does not take weights yet"):
            cc.curve()


@settings(max_examples=60, deadline=None)
@given(cases, st.floats(0.0, 1.0))
def test_corner_cutting_hypothesis(case, where):
    seed, rng, curve, w = case
    lo, hi = curve.domain
    t = lo + where * (hi - lo)
    try:
        want = curve.insert_knot(t)
    except ValueError:
        with pytest.raises(ValueError):
            corner_cutting(curve, t, weights=w)
        return
    cc = corner_cutting(curve, t, weights=w)
    check_cutting(curve, cc, w)
    if w is None:
        assert close(cc.new_points, want.points, scale(curve))
    np.testing.assert_allclose(cc.new_knots, want.knots, rtol=0, atol=1e-12 * max(1.0, np.max(np.abs(curve.knots))))


def test_corner_cutting_on_the_pages_curve():
    curve = figure_6_7()
    cc = corner_cutting(curve, 3.5)
    assert cc.span == 5 and cc.t == 3.5
    assert np.flatnonzero(cc.cut).tolist() == [4, 5]
    # q_4 on p_3 p_4 at (3.5 - t_4) / (t_6 - t_4) = 0.75, q_5 on p_4 p_5 at (3.5 - 3) / (5 - 3) = 0.25
    np.testing.assert_array_equal(cc.legs[4:6], [[3, 4], [4, 5]])
    np.testing.assert_allclose(cc.ratios[4:6], [0.75, 0.25])
    np.testing.assert_array_equal(cc.new_knots, np.insert(curve.knots, 6, 3.5))


def test_corner_cutting_refuses_what_insert_knot_refuses():
    curve = figure_6_7()
    with pytest.raises(ValueError, match="clamped start of the domain"):
        corner_cutting(curve, 0.0)
    with pytest.raises(ValueError, match="outside the domain"):
        corner_cutting(curve, 9.0)
    twice = curve.insert_knot(4.0)  # degree 2: multiplicity 2 allowed, not 3
    with pytest.raises(ValueError, match="multiplicity 2 would become 3, above the degree 2"):
        corner_cutting(twice, 4.0)
    with pytest.raises(ValueError, match="knot value t must be one real number"):
        corner_cutting(curve, "4")


def test_core_exports_the_constructions():
    for name in ("de_boor", "de_boor_construction", "blossom", "blossom_arguments", "format_blossom",
                 "bezier_pieces", "bezier_segments", "corner_cutting"):
        assert name in core.__all__ and callable(getattr(core, name))
