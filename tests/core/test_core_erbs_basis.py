"""The expo-rational basis ``B`` (bspline_editor.core.erbs.basis): against scipy's quad, its symmetry, its
flat ends, its derivatives against finite differences and quad, and every bad input refused."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from bspline_editor.core import erbs_basis, erbs_integral
from bspline_editor.core.erbs.basis import erbs_table
from bspline_editor.core.erbs.phi import phi_derivatives

#: (alpha, beta, gamma, lam): the defaults and sets that move every parameter.
PARAMETERS = [
    (1.0, 1.0, 1.0, 0.5),
    (2.0, 3.0, 0.5, 0.3),
    (0.5, 1.0, 1.0, 0.5),
    (1.0, 10.0, 2.0, 0.7),
    (3.0, 0.5, 0.0, 0.4),
    (1.0, 50.0, 1.0, 0.5),
    (4.0, 1.0, 1.0, 0.5),
]


def _phi(params):
    return lambda x: float(phi_derivatives(np.array([x]), 0, *params)[0][0])


def _quad(f, a, b):
    value, _ = quad(f, a, b, epsabs=1e-17, epsrel=1e-14, limit=400)
    return value


def _quad_basis(params, ts):
    """``B`` by adaptive quadrature: from 0 left of ``lam``, from 1 right of it (each integral over a smooth piece)."""
    f, lam = _phi(params), params[3]
    S = _quad(f, 0.0, lam) + _quad(f, lam, 1.0)
    out = []
    for t in ts:
        out.append(_quad(f, 0.0, t) / S if t <= lam else 1.0 - _quad(f, t, 1.0) / S)
    return np.array(out), S


def test_the_defaults_are_the_book_kernel():
    t = np.linspace(0.01, 0.99, 99)
    assert np.allclose(phi_derivatives(t, 0, 1.0, 1.0, 1.0, 0.5)[0], np.exp(-((t - 0.5) ** 2) / (t * (1 - t))), rtol=1e-15)


@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
@pytest.mark.parametrize("params", PARAMETERS)
def test_B_against_quad_to_1e_13(params):
    ts = np.concatenate([np.linspace(0.0, 1.0, 23), [1e-3, 0.02, params[3], 0.98, 1 - 1e-3]])
    reference, S = _quad_basis(params, ts)
    B = erbs_basis(ts, 0, *params)[0]
    assert np.abs(B - reference).max() < 1e-13
    assert erbs_integral(*params) == pytest.approx(S, rel=1e-13)
    assert erbs_table(*params).error < 1e-13 * S  # the table's own estimate agrees


@pytest.mark.parametrize("alpha", [0.5, 1.0, 2.0])
@pytest.mark.parametrize("beta", [0.5, 1.0, 3.0])
def test_symmetric_at_lambda_one_half(alpha, beta):
    t = np.linspace(0.0, 1.0, 201)
    B = erbs_basis(t, 0, alpha, beta, 1.0, 0.5)[0]
    assert np.abs(B[::-1] - (1.0 - B)).max() < 1e-14


@pytest.mark.parametrize("params", PARAMETERS)
def test_flat_ends(params):
    values = erbs_basis([0.0, 1.0, -0.5, 1.5, 1e-3, 1 - 1e-3], 3, *params)
    assert values[0, :4].tolist() == [0.0, 1.0, 0.0, 1.0]
    if params[2] > 0:  # gamma = 0: phi does not vanish at 1, so neither does B' (the kernel's own property)
        assert np.abs(values[1:, :4]).max() < 1e-12
    assert np.abs(values[1:, 0]).max() < 1e-12 and np.abs(values[1:, 2:4]).max() == 0.0


@pytest.mark.parametrize("params", [p for p in PARAMETERS if p[0] * (1 + p[2]) >= 2])
def test_derivatives_against_finite_differences(params):
    t = np.linspace(0.05, 0.95, 37)
    h = 1e-4
    t = t[np.abs(t - params[3]) > 3 * h]  # |t - lam|^(alpha (1 + gamma)) may have a kink in a high derivative there
    values = erbs_basis(t, 3, *params)
    f = [erbs_basis(t + j * h, 3, *params) for j in (-2, -1, 1, 2)]
    for r in range(1, 4):
        # the five-point stencil: truncation O(h^4), rounding O(eps / h)
        difference = (f[0][r - 1] - 8 * f[1][r - 1] + 8 * f[2][r - 1] - f[3][r - 1]) / (12 * h)
        scale = np.abs(values[r]).max()
        assert np.abs(difference - values[r]).max() < 1e-7 * scale, r


@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
def test_derivative_integrates_back_to_B():
    """``int_0^t B' = B(t)`` by quad on the closed-form ``B'`` (the derivative is the normalised kernel)."""
    params = (2.0, 3.0, 0.5, 0.3)
    f = lambda x: float(erbs_basis([x], 1, *params)[1, 0])  # noqa: E731
    for t in (0.1, 0.3, 0.55, 0.9):
        if t <= params[3]:
            assert _quad(f, 0.0, t) == pytest.approx(erbs_basis([t], 0, *params)[0, 0], abs=1e-13)
        else:
            assert 1.0 - _quad(f, t, 1.0) == pytest.approx(erbs_basis([t], 0, *params)[0, 0], abs=1e-13)


def test_shape_and_vectorised():
    t = np.linspace(-0.2, 1.2, 1000)
    out = erbs_basis(t, 2)
    assert out.shape == (3, 1000)
    assert np.all(np.diff(out[0]) >= -1e-16)  # B increases (to rounding of values near 1e-18)
    assert erbs_basis(0.25).shape == (1, 1)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"alpha": 0}, "alpha must be positive, got 0.0"),
        ({"alpha": -1}, "alpha must be positive"),
        ({"beta": 0.0}, "beta must be positive"),
        ({"gamma": -0.1}, "gamma must be zero or positive, got -0.1"),
        ({"lam": 0.0}, "lam must lie strictly between 0 and 1, got 0.0"),
        ({"lam": 1.0}, "lam must lie strictly between 0 and 1"),
        ({"lam": math.nan}, "lam must be finite"),
        ({"alpha": math.inf}, "alpha must be finite"),
        ({"beta": "1"}, "beta must be one real number"),
        ({"derivatives": 4}, "derivatives must be 0, 1, 2 or 3, got 4"),
        ({"derivatives": -1}, "derivatives must be an integer >= 0"),
        ({"derivatives": 1.0}, "derivatives must be an integer"),
    ],
)
def test_bad_parameters_are_refused(kwargs, message):
    with pytest.raises(ValueError, match=message):
        erbs_basis([0.5], **kwargs)


@pytest.mark.parametrize("t, message", [([0.5, math.nan], r"t must be finite, t\[1\] is nan"), ([math.inf], "t must be finite"), ("x", "t must be a number")])
def test_bad_parameters_t_are_refused(t, message):
    with pytest.raises(ValueError, match=message):
        erbs_basis(t)


@pytest.mark.parametrize(
    "kwargs, why",
    [
        ({"alpha": 0.3}, "a cusp at lam"),  # alpha (1 + gamma) = 0.6
        ({"alpha": 0.4}, "a cusp at lam"),
        ({"gamma": 0.103}, "at 1e-12 from t = 1: it falls to 0 only within rounding"),  # phi(1 - 1e-15) = 4e-7
        ({"gamma": 0.05, "lam": 0.2}, "at 1e-12 from t = 1"),
    ],
)
def test_a_kernel_too_flat_to_tabulate_is_refused_not_hung_and_says_why(kwargs, why):
    with pytest.raises(ValueError, match="too steep to tabulate") as caught:
        erbs_basis([0.5], **kwargs)
    assert why in str(caught.value)


_NOT_FINITE = st.sampled_from([math.nan, math.inf, -math.inf])
#: Invalid values of each parameter: alpha, beta <= 0, gamma < 0, lam outside (0, 1), or not finite.
BAD = {
    "alpha": st.one_of(st.floats(max_value=0.0, allow_nan=False), _NOT_FINITE),
    "beta": st.one_of(st.floats(max_value=0.0, allow_nan=False), _NOT_FINITE),
    "gamma": st.one_of(st.floats(max_value=0.0, exclude_max=True, allow_nan=False), _NOT_FINITE),
    "lam": st.one_of(st.floats(max_value=0.0, allow_nan=False), st.floats(min_value=1.0, allow_nan=False), _NOT_FINITE),
}


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(sorted(BAD)).flatmap(lambda name: st.tuples(st.just(name), BAD[name])))
def test_random_bad_parameters_raise_value_error(case):
    name, value = case
    with pytest.raises(ValueError, match=f"^{name} must"):
        erbs_basis([0.5], **{name: value})
