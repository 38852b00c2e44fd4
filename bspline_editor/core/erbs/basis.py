"""The expo-rational basis ``B(t) = int_0^t phi / int_0^1 phi`` on ``[0, 1]`` and its derivatives up to 3.

``B`` itself comes from a table built once per parameter set (and cached): ``[0, 1]``
cut into panels, ``lam`` always a panel end, each panel bisected until the
Chebyshev interpolant of degree :data:`DEGREE` of ``phi`` on it (at the Chebyshev
points of the first kind) is within :data:`TOLERANCE` ``* min(1, int phi)`` of ``phi``
at the midpoints between its nodes, or within the rounding ``phi`` itself carries
(``phi = exp(g)`` has the relative error ``eps |g|``; 64 ulps of ``phi (1 + |g|)``), which no
interpolant can beat. The interpolant is integrated exactly
(``numpy.polynomial.chebyshev.chebint``), so on a panel ``[a, b]`` the integral from
``a`` to ``t`` is a polynomial of degree ``DEGREE + 1`` in ``x = 2 (t - a)/(b - a) - 1``,
evaluated by Clenshaw's recurrence; the panels' integrals, summed, give the
offsets and ``int_0^1 phi``. The error of ``int_0^t phi`` is at most the accepted
interpolation error times the length covered, plus rounding; :attr:`ErbsTable.error`
adds it up (below ``4e-15`` for the parameter sets of the tests), and measured against
``scipy.integrate.quad`` ``B`` is within ``4e-16`` for all of them. This is
Clenshaw–Curtis-type quadrature on a fixed, parameter-dependent panel layout (Trefethen,
*Approximation Theory and Approximation Practice*, ch. 19); near 0 and 1, where ``phi``
has an essential zero, the bisection stops as soon as ``phi`` is small enough. A kernel
that needs more than 4096 panels is refused with a ``ValueError`` rather than tabulated
slowly. Two kinds are seen: ``alpha (1 + gamma) < 1`` with a small ``alpha`` (e.g.
``alpha = 0.3`` or ``0.4`` at ``gamma = 1``: a cusp at ``lam``), and a small positive
``gamma`` (about ``0 < gamma < 0.3`` at ``alpha = beta = 1``), whose zero at ``t = 1`` is so
flat that ``phi`` is still ``4e-7`` at ``1 - 1e-15``: in floating point it jumps to 0 at
the end. The message says which of the two it is.

The derivatives are closed-form: ``B' = phi / S``, ``B'' = phi' / S``,
``B''' = phi'' / S`` with ``S = int_0^1 phi`` (:mod:`.phi`). Outside ``[0, 1]`` the
values clamp: ``B = 0`` left, ``1`` right, every derivative ``0`` (all of them vanish at
the ends, which is what makes the blend ``C^inf``).
"""

from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple

import numpy as np
from numpy.polynomial import chebyshev

from ..checks import check_integer, check_real, finite_parameters
from .phi import phi_derivatives

__all__ = ["DEGREE", "TOLERANCE", "check_erbs_parameters", "erbs_basis", "erbs_integral", "erbs_table"]

#: The degree of the Chebyshev interpolant of ``phi`` on each panel.
DEGREE = 20
#: The interpolation error accepted on a panel, relative to ``min(1, int_0^1 phi)``.
TOLERANCE = 1e-14
#: Bisection stops after this many halvings of a panel (a cusp of ``phi`` at ``lam`` needs the most).
MAX_DEPTH = 52
#: Rounding of ``phi`` and of the series, relative to ``max |phi|`` on a panel: below this the checks are noise.
_NOISE = 64 * np.finfo(float).eps
_MAX_PANELS = 1 << 12

_NODES = np.cos(np.pi * (np.arange(DEGREE + 1) + 0.5) / (DEGREE + 1))  # Chebyshev points of the first kind
_CHECK = np.cos(np.pi * np.arange(1, DEGREE + 1) / (DEGREE + 1))  # the midpoints between them (in angle)


def _matrices():
    k = np.arange(DEGREE + 1)
    angles = np.pi * (np.arange(DEGREE + 1) + 0.5) / (DEGREE + 1)
    values_to_coefficients = 2.0 / (DEGREE + 1) * np.cos(np.outer(k, angles))
    values_to_coefficients[0] *= 0.5
    integrate = np.stack([chebyshev.chebint(np.eye(DEGREE + 1)[j], lbnd=-1) for j in range(DEGREE + 1)], axis=1)
    check = chebyshev.chebvander(_CHECK, DEGREE)  # (checks, DEGREE + 1): coefficients to values at the checks
    return values_to_coefficients, integrate, check


_TO_COEFFICIENTS, _INTEGRATE, _AT_CHECKS = _matrices()


def check_erbs_parameters(alpha=1.0, beta=1.0, gamma=1.0, lam=0.5) -> tuple[float, float, float, float]:
    """The intrinsic parameters as floats: ``alpha, beta > 0``, ``gamma >= 0``, ``0 < lam < 1``, all finite."""
    alpha, beta = check_real("alpha", alpha), check_real("beta", beta)
    gamma, lam = check_real("gamma", gamma), check_real("lam", lam)
    if not alpha > 0:
        raise ValueError(f"alpha must be positive, got {alpha}")
    if not beta > 0:
        raise ValueError(f"beta must be positive, got {beta}")
    if not gamma >= 0:
        raise ValueError(f"gamma must be zero or positive, got {gamma}")
    if not 0 < lam < 1:
        raise ValueError(f"lam must lie strictly between 0 and 1, got {lam}")
    return alpha, beta, gamma, lam


class ErbsTable(NamedTuple):
    """Panels ``edges[i] .. edges[i+1]``; ``coefficients[:, i]`` the Chebyshev coefficients (in ``x in [-1, 1]``)
    of ``int_a^t phi / half[i]``; ``offsets[i] = int_0^{edges[i]} phi``; ``total = int_0^1 phi``;
    ``error`` the largest interpolation error found at the checks, times the panel's length, summed."""

    edges: np.ndarray
    coefficients: np.ndarray
    half: np.ndarray
    offsets: np.ndarray
    total: float
    error: float


def _untabulable(phi, panels: int, gamma: float) -> str:
    """The message for a kernel the table refuses: which end of the kernel is to blame (module docstring)."""
    ends = phi(np.array([1e-12, 1.0 - 1e-12]))
    if np.max(ends) > 1e-30:
        side = "1" if ends[1] >= ends[0] else "0"
        why = f"phi is still {np.max(ends):.2g} at 1e-12 from t = {side}: it falls to 0 only within rounding"
        if gamma > 0 and side == "1":
            why += " (a gamma of about 0.3 or more steepens it; gamma = 0 leaves phi(1) above 0)"
    else:
        why = "phi has a cusp at lam too sharp for the table (alpha (1 + gamma) below 1; a larger alpha smooths it)"
    return f"the ERBS kernel with these parameters is too steep to tabulate ({panels} panels): {why}"


@lru_cache(maxsize=64)
def _table(alpha: float, beta: float, gamma: float, lam: float) -> ErbsTable:
    def phi(t):
        return phi_derivatives(t, 0, alpha, beta, gamma, lam)[0]

    # a rough integral for the tolerance: the mean of phi at 4097 even points (phi vanishes at both ends)
    rough = float(phi(np.linspace(0.0, 1.0, 4097)).mean())
    tol = TOLERANCE * min(1.0, rough)
    left, right = np.array([0.0, lam]), np.array([lam, 1.0])
    done_a, done_b, done_c, errors = [], [], [], []
    for depth in range(MAX_DEPTH + 1):
        half = 0.5 * (right - left)
        mid = 0.5 * (right + left)
        c = phi(mid[:, None] + half[:, None] * _NODES) @ _TO_COEFFICIENTS.T  # (P, DEGREE + 1)
        values = phi(mid[:, None] + half[:, None] * _CHECK)
        err = np.abs(c @ _AT_CHECKS.T - values).max(axis=1)
        # the interpolant cannot be closer to phi than phi's own rounding: phi = exp(g) carries the rounding
        # of g, relative eps |g|, and the series adds a few ulps of phi's size
        with np.errstate(divide="ignore"):
            size = np.where(values > 0, values * (1.0 - np.log(np.where(values > 0, values, 1.0))), 0.0)
        floor = _NOISE * size.max(axis=1)
        ok = (err <= np.maximum(tol, floor)) | (depth == MAX_DEPTH)
        if len(left) > _MAX_PANELS:  # e.g. alpha = 0.3: an essential zero too flat for a table
            raise ValueError(_untabulable(phi, len(left), gamma))
        done_a.append(left[ok])
        done_b.append(right[ok])
        done_c.append(c[ok])
        errors.append(err[ok] * (right[ok] - left[ok]))
        if ok.all():
            break
        left, right = left[~ok], right[~ok]
        middle = 0.5 * (left + right)
        left, right = np.concatenate([left, middle]), np.concatenate([middle, right])
    a, b = np.concatenate(done_a), np.concatenate(done_b)
    order = np.argsort(a)
    a, b = a[order], b[order]
    c = np.concatenate(done_c)[order]
    half = 0.5 * (b - a)
    integral = c @ _INTEGRATE.T  # (P, DEGREE + 2): int_{-1}^x of the interpolant
    whole = half * chebyshev.chebval(1.0, integral.T)  # the series at x = 1
    offsets = np.concatenate([[0.0], np.cumsum(whole)[:-1]])
    edges = np.concatenate([a, [1.0]])
    integral = np.ascontiguousarray(integral.T)  # (DEGREE + 2, P): a row per coefficient
    for array in (edges, integral, half, offsets):
        array.setflags(write=False)
    return ErbsTable(edges, integral, half, offsets, float(offsets[-1] + whole[-1]), float(np.concatenate(errors).sum()))


def erbs_table(alpha=1.0, beta=1.0, gamma=1.0, lam=0.5) -> ErbsTable:
    """The (cached) panel table behind :func:`erbs_basis` for these parameters."""
    return _table(*check_erbs_parameters(alpha, beta, gamma, lam))


def erbs_integral(alpha=1.0, beta=1.0, gamma=1.0, lam=0.5) -> float:
    """``S = int_0^1 phi``, the scale of the basis: ``B = (int_0^t phi) / S``."""
    return erbs_table(alpha, beta, gamma, lam).total


def _values(table: ErbsTable, t: np.ndarray) -> np.ndarray:
    """``B(t)`` for ``t`` in ``[0, 1]``: the panel's offset plus Clenshaw's sum of its integral's series."""
    edges = table.edges
    panel = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, len(edges) - 2)
    h = table.half[panel]
    x = (t - edges[panel]) / h - 1.0
    c = np.take(table.coefficients, panel, axis=1)  # (DEGREE + 2, M): one gather, rows contiguous
    b1 = np.zeros_like(t)
    b2 = np.zeros_like(t)
    x2 = 2.0 * x
    for k in range(len(c) - 1, 0, -1):
        b1, b2 = c[k] + x2 * b1 - b2, b1
    series = c[0] + x * b1 - b2
    return np.clip((table.offsets[panel] + h * series) / table.total, 0.0, 1.0)


def erbs_basis(t, derivatives: int = 0, alpha=1.0, beta=1.0, gamma=1.0, lam=0.5) -> np.ndarray:
    """``[B(t), B'(t), .., B^(r)(t)]`` as an ``(r + 1, len(t))`` array, ``r = derivatives <= 3``.

    ``B(t) = int_0^t phi / int_0^1 phi`` with
    ``phi(t) = exp(-beta |t - lam|^(alpha (1 + gamma)) / (t (1 - t)^gamma)^alpha)``
    (Dechevsky, Lakså & Bang 2006; GMlib's ``ERBSEvaluator``). ``t`` is clamped to
    ``[0, 1]`` (``B = 0`` left, ``1`` right, derivatives ``0``). ``B`` is accurate to
    about ``1e-15`` (see the module), the derivatives to rounding of their closed forms.
    Raises ``ValueError`` for non-finite ``t``, ``alpha, beta <= 0``, ``gamma < 0``,
    ``lam`` outside ``(0, 1)`` or ``derivatives`` outside ``0 .. 3``.

    >>> import numpy as np
    >>> np.round(erbs_basis([0.0, 0.5, 1.0], 1), 6)
    array([[0.      , 0.5     , 1.      ],
           [0.      , 1.657138, 0.      ]])
    """
    r = check_integer("derivatives", derivatives, 0)
    if r > 3:
        raise ValueError(f"derivatives must be 0, 1, 2 or 3, got {r}")
    params = check_erbs_parameters(alpha, beta, gamma, lam)
    t = finite_parameters(t)
    table = _table(*params)
    out = np.empty((r + 1, len(t)))
    out[0] = _values(table, np.clip(t, 0.0, 1.0))
    out[0][t <= 0.0] = 0.0  # exactly: the blend is then exactly its local curve at a knot
    out[0][t >= 1.0] = 1.0
    if r:
        phis = phi_derivatives(t, r - 1, *params)
        for j in range(r):
            out[j + 1] = phis[j] / table.total
    return out
