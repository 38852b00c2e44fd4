"""B-spline basis functions by the page's Algorithm 3 and the book's Algorithm 4.

On a span ``t_i <= t < t_{i+1}`` the ``d + 1`` non-zero basis values are the row
vector ``T_1(t) T_2(t) ... T_d(t)``, where ``T_k`` is the ``k x (k+1)`` matrix whose
row ``r`` holds ``1 - w_{k,j}(t)`` and ``w_{k,j}(t)`` at columns ``r`` and ``r+1``,
``j = i - k + 1 + r`` and ``w_{k,j}(t) = (t - t_j) / (t_{j+k} - t_j)`` (``0/0 = 0``).

The ``r``-th derivative replaces the last ``r`` matrices by their derivatives
``T_k'`` (rows ``-1/(t_{j+k} - t_j)``, ``+1/(t_{j+k} - t_j)``) and scales by
``d! / (d-r)!``:  ``D^r b = d!/(d-r)! T_1 ... T_{d-r} T'_{d-r+1} ... T'_d``.

Every function here is vectorised over the parameters: one numpy operation per
matrix, never a Python loop over sample points.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .checks import check_degree, check_derivative, domain_parameters, finite_parameters, one_parameter
from .knots import check_knots, find_spans

__all__ = ["basis", "basis_matrix", "basis_factors", "check_parameters", "finite_parameters", "basis_on_spans"]


def check_parameters(knots: np.ndarray, degree: int, t) -> np.ndarray:
    """Return ``t`` as a 1-D float array, or raise ``ValueError`` if any value is not finite or outside ``[t_d, t_N]``."""
    return domain_parameters(t, knots[degree], knots[len(knots) - degree - 1])


def _knot_windows(knots: np.ndarray, spans: np.ndarray, d: int) -> np.ndarray:
    """``(..., 2d)``: ``t_{i-d+1} .. t_{i+d}`` for each span ``i``: every knot span ``i``'s weights divide by."""
    return knots[spans[..., None] + _window(d)]


@lru_cache(maxsize=None)
def _window(d: int) -> np.ndarray:
    return np.arange(1 - d, d + 1)


@lru_cache(maxsize=None)
def _level_indices(d: int):
    """Where level ``k``'s ``t_j`` and ``t_{j+k}``, ``j = i-k+1 .. i``, sit in :func:`_knot_windows`,
    all levels one after another (level ``k`` at ``k(k-1)/2 .. k(k+1)/2``)."""
    left = np.concatenate([np.arange(d - k, d) for k in range(1, d + 1)])
    right = np.concatenate([np.arange(d, d + k) for k in range(1, d + 1)])
    return left, right


def basis_on_spans(knots: np.ndarray, degree: int, t: np.ndarray, spans: np.ndarray, derivatives: int = 0) -> np.ndarray:
    """The kernel of :func:`basis`, with spans already known and nothing checked.

    ``t`` and ``spans`` broadcast together to a shape ``S``; the result has shape
    ``(derivatives + 1,) + S + (degree + 1,)``. ``spans`` may hold one span per
    row of a block of samples (the samplers' case, which gathers far fewer
    knots). The weights ``w_{k,j}(t) = (t - t_j) / (t_{j+k} - t_j)`` of every level
    ``k`` come from one gathered window of ``2d`` knots in a few array
    operations; a zero width counts as infinite, so ``0/0 = 0`` as the book has it.
    """
    d = degree
    t = np.asarray(t, dtype=float)
    spans = np.asarray(spans)
    K = _knot_windows(knots, spans, d)
    li, ri = _level_indices(d)
    left = K[..., li]
    width = K[..., ri] - left
    width[width <= 0] = np.inf
    w = (t[..., None] - left) / width  # every level's weights, shape S + (d(d+1)/2,)
    shape = w.shape[:-1]
    b = np.empty(shape + (2,))  # level 1: [1 - w_{1,i}, w_{1,i}]
    np.subtract(1.0, w[..., 0], out=b[..., 0])
    b[..., 1] = w[..., 0]
    prefix = [None, b]  # prefix[k] = T_1 ... T_k
    for k in range(2, d + 1):
        bw = b * w[..., k * (k - 1) // 2 : k * (k + 1) // 2]
        out = np.empty(shape + (k + 1,))
        np.subtract(b, bw, out=out[..., :k])  # (1 - w) b
        out[..., k] = 0.0
        out[..., 1:] += bw
        b = out
        prefix.append(b)
    if derivatives == 0:
        return b[None]
    prefix[0] = np.ones(shape + (1,))
    values = np.zeros((derivatives + 1,) + shape + (d + 1,))
    values[0] = b
    inverse = 1.0 / width
    scale = 1.0
    for r in range(1, min(derivatives, d) + 1):
        scale *= d - r + 1  # d! / (d-r)!
        db = prefix[d - r]
        for k in range(d - r + 1, d + 1):
            di = db * inverse[..., k * (k - 1) // 2 : k * (k + 1) // 2]  # T_k': -1/(t_{j+k} - t_j), +1/(..)
            out = np.empty(di.shape[:-1] + (k + 1,))
            np.negative(di, out=out[..., :k])
            out[..., k] = 0.0
            out[..., 1:] += di
            db = out
        values[r] = scale * db
    return values


def basis(knots, degree: int, t, derivatives: int = 0):
    """The ``d + 1`` non-zero basis values (and derivatives) at each parameter.

    Returns ``(spans, values)``: ``spans[m]`` is ``i`` with
    ``knots[i] <= t[m] < knots[i+1]`` (the domain's right end in the last
    non-empty span) and ``values[r, m, k]`` is the ``r``-th derivative of
    ``b_{d, i-d+k}`` at ``t[m]``, ``values.shape == (derivatives+1, len(t), d+1)``.
    Derivatives above the degree are zero.
    """
    d = check_degree(degree)
    derivatives = check_derivative(derivatives)
    knots = check_knots(knots, d)
    t = check_parameters(knots, d, t)
    spans = find_spans(knots, d, t)
    return spans, basis_on_spans(knots, d, t, spans, derivatives)


def basis_matrix(knots, degree: int, t, derivative: int = 0) -> np.ndarray:
    """Dense ``(len(t), N)`` matrix of all ``N = len(knots) - degree - 1`` basis functions (or one derivative)."""
    derivative = check_derivative(derivative)
    spans, values = basis(knots, degree, t, derivative)
    d = check_degree(degree)
    N = np.size(knots) - d - 1
    m = len(spans)
    out = np.zeros((m, N))
    cols = spans[:, None] - d + np.arange(d + 1)
    out[np.arange(m)[:, None], cols] = values[derivative]
    return out


def basis_factors(knots, degree: int, t: float):
    """The page's matrix form at one parameter: ``(i, [T_1, ..., T_d])``.

    ``i`` is the span of ``t`` and ``T_k`` (shape ``(k, k+1)``) has row ``r``
    ``[.., 1 - w_{k,j}(t), w_{k,j}(t), ..]`` at columns ``r, r+1`` with
    ``j = i - k + 1 + r``. The product ``T_1 @ ... @ T_d`` is the row of the
    ``d + 1`` non-zero basis values at ``t``, ``b_{d,i-d} .. b_{d,i}``.
    """
    d = check_degree(degree)
    knots = check_knots(knots, d)
    one_parameter(t, "basis_factors takes one parameter t")
    tt = check_parameters(knots, d, [t])
    i = int(find_spans(knots, d, tt)[0])
    factors = []
    K = _knot_windows(knots, np.array(i), d)
    for k in range(1, d + 1):
        left = K[d - k : d]
        width = K[d : d + k] - left
        w = (tt[0] - left) / np.where(width > 0, width, np.inf)
        T = np.zeros((k, k + 1))
        rows = np.arange(k)
        T[rows, rows] = 1.0 - w
        T[rows, rows + 1] = w
        factors.append(T)
    return i, factors
