"""The derivatives at a clamped end that the continuity at a join is judged by, from the control points next
to the end (the derivative control points), agree with the curve's own evaluation there."""

from __future__ import annotations

import numpy as np
import pytest

from bspline_editor.core import Curve
from bspline_editor.core.joins.continuity import _clamped_end_derivatives


@pytest.mark.parametrize("seed", range(40))
@pytest.mark.parametrize("end", ["start", "end"])
def test_the_end_derivatives_from_the_control_points_are_the_evaluated_ones(seed, end):
    rng = np.random.default_rng(seed)
    d = int(rng.integers(1, 6))
    n = int(rng.integers(d + 1, d + 9))
    inner = np.sort(rng.uniform(0.0, 5.0, n - d - 1))
    if seed % 3 == 0 and len(inner) > 1:
        inner[-1] = inner[-2]  # a double knot next to the end
    knots = np.r_[[0.0] * (d + 1), inner, [5.0] * (d + 1)]
    weights = rng.uniform(0.3, 3.0, n) if seed % 2 else None
    curve = Curve(rng.normal(size=(n, 2)) * 10, d, knots, weights=weights)
    up_to = min(d, 3)
    fast = _clamped_end_derivatives(curve, end, up_to)
    t = curve.domain[0] if end == "start" else curve.domain[1]
    expected = [v[0] for v in curve.derivatives(np.array([t]), up_to)]
    assert fast is not None and len(fast) == up_to + 1
    for got, want in zip(fast, expected):
        assert got.shape == (2,)
        assert np.abs(got - want).max() <= 1e-12 * max(1.0, np.abs(want).max())


def test_an_end_that_is_not_clamped_is_left_to_the_evaluation():
    curve = Curve(np.random.default_rng(0).normal(size=(6, 2)), 3, np.arange(10.0))
    assert _clamped_end_derivatives(curve, "end", 3) is None
    assert _clamped_end_derivatives(curve, "start", 3) is None
