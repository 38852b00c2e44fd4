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

import numpy as np

from .checks import check_degree, check_derivative, domain_parameters, finite_parameters, one_parameter
from .knots import check_knots, find_spans

__all__ = ["basis", "basis_matrix", "basis_factors", "check_parameters", "finite_parameters", "basis_on_spans"]


def check_parameters(knots: np.ndarray, degree: int, t) -> np.ndarray:
    """Return ``t`` as a 1-D float array, or raise ``ValueError`` if any value is not finite or outside ``[t_d, t_N]``."""
    return domain_parameters(t, knots[degree], knots[len(knots) - degree - 1])


def _weights(knots: np.ndarray, spans: np.ndarray, t: np.ndarray, k: int):
    """``w_{k,j}(t)`` and ``1/(t_{j+k} - t_j)`` for ``j = i-k+1 .. i``; shapes ``(..., k)``.

    ``spans`` broadcasts against ``t``: per-sample spans, or one span per row of
    a block of samples (the sampler's case, which gathers far fewer knots).
    A zero width becomes infinite, so ``0/0 = 0`` as the book has it.
    """
    idx = spans[..., None] + np.arange(k)
    left = knots[idx - (k - 1)]
    width = knots[idx + 1] - left
    width[width <= 0] = np.inf
    return (t[..., None] - left) / width, 1.0 / width


def _apply(b: np.ndarray, a: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Row vector ``b`` (..., k) times a ``k x (k+1)`` two-diagonal matrix with ``a`` on the diagonal, ``c`` above."""
    ba = b * a
    out = np.empty(ba.shape[:-1] + (ba.shape[-1] + 1,))
    out[..., :-1] = ba
    out[..., -1] = 0.0
    out[..., 1:] += b * c
    return out


def basis_on_spans(knots: np.ndarray, degree: int, t: np.ndarray, spans: np.ndarray, derivatives: int = 0) -> np.ndarray:
    """The kernel of :func:`basis`, with spans already known and nothing checked.

    ``t`` and ``spans`` broadcast together to a shape ``S``; the result has shape
    ``(derivatives + 1,) + S + (degree + 1,)``.
    """
    d = degree
    shape = np.broadcast_shapes(np.shape(t), np.shape(spans))
    values = np.zeros((derivatives + 1,) + shape + (d + 1,))
    b = np.ones(shape + (1,))
    weights = [None]
    prefix = [b]  # prefix[k] = T_1 ... T_k
    for k in range(1, d + 1):
        w, inv = _weights(knots, spans, t, k)
        weights.append(inv)
        b = _apply(b, 1.0 - w, w)
        prefix.append(b)
    values[0] = b
    scale = 1.0
    for r in range(1, min(derivatives, d) + 1):
        scale *= d - r + 1  # d! / (d-r)!
        db = prefix[d - r]
        for k in range(d - r + 1, d + 1):
            inv = weights[k]
            db = _apply(db, -inv, inv)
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
    for k in range(1, d + 1):
        w, _ = _weights(knots, np.array(i), np.array(tt[0]), k)
        T = np.zeros((k, k + 1))
        rows = np.arange(k)
        T[rows, rows] = 1.0 - w
        T[rows, rows + 1] = w
        factors.append(T)
    return i, factors
