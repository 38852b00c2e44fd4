"""``Curve.evaluate``'s engine: the spline and its derivatives at any parameters, vectorised.

Two exact paths, picked by the number of parameters alone (so that two curves
that agree on a span give bit-identical values there, and a result never depends
on what was evaluated before):

* fewer than :data:`TABLE_FROM` parameters: the page's
  Algorithm 3 and the book's Algorithm 4 at each parameter (:mod:`.basis`),
  times the ``d + 1`` coefficients of its span;
* many: the curve's cached pieces (:class:`.pieces.CurvePieces`, built once per
  curve in ``O(spans)``) in Taylor form about each span's middle, evaluated by
  Horner's scheme in ``x = 2 (t - t_s) / (t_{s+1} - t_s) - 1 in [-1, 1]``. The
  Bezier-to-Taylor matrix has entries summing to at most ``2^m`` in absolute value,
  and Horner's rounding on ``[-1, 1]`` stays within a few ulps of the largest
  control point (measured below ``1.1e-15`` relative for degree 7); ``x`` is formed
  from ``t - t_s``, never from a rounded midpoint.

The span search is ``numpy.searchsorted`` (the book's ``t_i <= t < t_{i+1}``, the
domain's right end in the last non-empty span); nothing loops over parameters.
Rows of any width come out: points, or homogeneous coordinates that
:mod:`.rational` projects.
"""

from __future__ import annotations

import numpy as np

from ..basis_functions.basis import basis_on_spans
from ..basis_functions.knots import find_spans
from .pieces import CurvePieces

__all__ = ["TABLE_FROM", "spline_derivatives"]

#: From this many parameters on, evaluation goes through the cached Taylor tables.
TABLE_FROM = 1024


def spline_derivatives(pieces: CurvePieces, t: np.ndarray, orders, spans=None) -> list[np.ndarray]:
    """``[sum_i c_i b^(r)_{d,i}(t) for r in orders]``, each ``(len(t), D)``; ``t`` checked, every order ``<= d``.

    ``spans``: the span index of each parameter's piece (default the span holding it); another span's
    polynomial continues that piece past its knots (one side of a corner, evaluated at the corner); given,
    the Taylor tables serve any number of parameters (a value never depends on how many go together)."""
    basis = pieces.basis
    knots, d = basis.knots, basis.degree
    table = spans is not None or len(t) >= TABLE_FROM
    spans = find_spans(knots, d, t) if spans is None else spans
    if table:
        tables = [pieces.taylor(r) for r in orders]
        if all(T is not None for T in tables):
            blocks = spans - d
            D = pieces.rows.shape[1]
            return [_horner(T, t, blocks, D) for T in tables]
    values = basis_on_spans(knots, d, t, spans, max(orders))
    windows = pieces.rows[spans[:, None] - d + np.arange(d + 1)]  # (M, d+1, D)
    return [np.einsum("mk,mkc->mc", values[r], windows) for r in orders]


def _horner(T: np.ndarray, t: np.ndarray, blocks: np.ndarray, D: int) -> np.ndarray:
    """Horner's scheme on the columns ``blocks`` of a Taylor table (see :meth:`CurvePieces.taylor`)."""
    g = np.take(T, blocks, axis=1)  # (rows, M): one gather for everything a parameter needs
    x = t - g[0]
    x *= g[1]
    x -= 1.0
    acc = g[2 : 2 + D].copy()
    for j in range(1, (len(T) - 2) // D):
        acc *= x
        acc += g[2 + j * D : 2 + (j + 1) * D]
    return acc.T
