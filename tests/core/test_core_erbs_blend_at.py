"""The numbers the matrix panel shows for a blending spline at ``t`` (bspline_editor.core.erbs.blend_at): ``w``,
both integrals of ``phi`` (against scipy's quad), ``B(w)``, the two local curves' points, the blend and ``T_1``'s
straight blend, all against ``ErbsCurve.evaluate`` and the local curves themselves."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from bspline_editor.core import ErbsCurve, erbs_basis
from bspline_editor.core.erbs.blend_at import erbs_blend_at
from bspline_editor.core.erbs.phi import phi_derivatives
from bspline_editor.examples import wave
from test_core_erbs_curve import _random_erbs


def _local_point(erbs, j, t, lo, hi):
    """Local curve ``j`` at ``t`` mapped from its interval ``[lo, hi]`` onto its own domain."""
    c = erbs.local_curves[j]
    a, b = c.domain
    return c.evaluate(np.array([a + (t - lo) / (hi - lo) * (b - a)]))[0]


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("params", [{}, {"alpha": 2.0, "beta": 3.0, "gamma": 0.5, "lam": 0.3}])
def test_every_number_agrees_with_the_curve(closed, params):
    erbs = _random_erbs(3, closed=closed, **params)
    lo, hi = erbs.domain
    k = erbs.knots
    phi = lambda x: float(phi_derivatives(np.array([x]), 0, *erbs.parameters.values())[0][0])  # noqa: E731
    for t in np.linspace(lo, hi, 23):
        at = erbs_blend_at(erbs, t)
        i = at.knot_index
        assert k[i] <= t <= k[i + 1] and at.span == (k[i], k[i + 1])
        assert at.omega == pytest.approx((t - k[i]) / (k[i + 1] - k[i]), abs=1e-15)
        assert at.basis == float(erbs_basis([at.omega], 0, *erbs.parameters.values())[0, 0])
        assert at.total == pytest.approx(quad(phi, 0, 1, epsabs=1e-16, epsrel=1e-13)[0], rel=1e-12)
        assert at.integral == pytest.approx(quad(phi, 0, at.omega, epsabs=1e-16, epsrel=1e-13)[0], rel=1e-11, abs=1e-15)
        left, right = at.local_indices
        assert left == i - 1 and right == (i % len(erbs.local_curves) if closed else i)
        assert np.allclose(at.left_point, _local_point(erbs, left, t, k[i - 1], k[i + 1]), atol=1e-12)
        assert np.allclose(at.right_point, _local_point(erbs, right, t, k[i], k[i + 2]), atol=1e-12)
        assert np.array_equal(at.point, erbs.evaluate([t])[0])
        assert np.allclose(at.blend, at.point, atol=1e-12)
        assert at.blend_weights == (1 - at.basis, at.basis) and at.linear_weights == (1 - at.omega, at.omega)
        assert np.allclose(at.linear_point, (1 - at.omega) * at.left_point + at.omega * at.right_point)


def test_at_a_knot_the_blend_is_that_knots_local_curve():
    erbs = ErbsCurve.from_curve(wave(12, 3), 3)
    k = erbs.domain_knots
    at = erbs_blend_at(erbs, k[4])
    assert at.omega == 0.0 and at.basis == 0.0 and at.integral == 0.0
    assert at.local_indices == (4, 5) and np.array_equal(at.point, at.left_point)
    end = erbs_blend_at(erbs, k[-1])  # the right end lies in the last span
    assert end.omega == 1.0 and end.basis == 1.0 and np.allclose(end.point, end.right_point, atol=1e-12)


def test_a_closed_curve_reduces_t_and_an_open_one_refuses_it():
    erbs = _random_erbs(1, closed=True)
    lo, hi = erbs.domain
    t = lo + 0.3 * (hi - lo)
    assert np.allclose(erbs_blend_at(erbs, t + (hi - lo)).point, erbs_blend_at(erbs, t).point, atol=1e-12)
    with pytest.raises(ValueError):
        erbs_blend_at(_random_erbs(1), hi + 10 * (hi - lo))
    with pytest.raises(ValueError, match="ErbsCurve"):
        erbs_blend_at(wave(10, 3), 0.5)
    with pytest.raises(ValueError, match="one number"):
        erbs_blend_at(erbs, [t, t])
