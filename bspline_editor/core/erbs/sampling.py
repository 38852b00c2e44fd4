"""ERBS curves sampled for the screen: ``P`` parameters in every span, vectorised.

Every span has the same local parameters ``w_p = p / (P - 1)``, so ``B`` and its
derivatives are computed once for the ``P`` values and shared by all spans. When the
local curves are Bézier curves of one degree ``d`` (what :meth:`ErbsCurve.from_curve`
makes), each one's part over a span is again a Bézier curve in ``w``: its control points
are the outer points of de Casteljau's triangle at the span's end inside the local
curve's interval (subdivision, Piegl & Tiller A1.5 and §5.3; the blossoms ``P(a^(d-i), 1^i)``
and ``P(0^(d-i), b^i)``, Ramshaw), so on span ``s`` with the two local pieces ``L_s``, ``R_s``

``c^(r)(w) dt^r = sum_i E_i^(r)(w) L_si + sum_i (sum_j C(r, j) B^(j)(w) E_i^(r-j)(w)) (R_si - L_si)``

(``E`` the Bernstein polynomials of degree ``d``, Leibniz' rule in ``w``): one
``(P, 2(d+1))`` matrix of functions of ``w``, shared by all spans, times one
``(2(d+1), 2)`` block of points per span: a single matrix product for all spans. Other local
curves go through :meth:`ErbsCurve.blend` sample by sample.
"""

from __future__ import annotations

from functools import lru_cache
from math import comb
from typing import NamedTuple

import numpy as np

from ..basis_functions.bernstein import bernstein_matrix
from ..checks import check_integer
from .basis import erbs_basis
from .curve import ErbsCurve

__all__ = ["ErbsSamples", "sample_erbs"]


class ErbsSamples(NamedTuple):
    """``t`` ``(S, P)`` the parameters of each span; ``xy`` ``(R + 1, S, P, 2)`` the curve and its derivatives
    (a view of planes where x and y are each contiguous, as plotting wants them)."""

    t: np.ndarray
    xy: np.ndarray

    def flat_xy(self, derivative: int = 0) -> np.ndarray:
        """All samples of ``c^(r)`` as one ``(S * P, 2)`` array (adjacent spans share their knot's point)."""
        return self.xy[derivative].reshape(-1, 2)


def sample_erbs(curve: ErbsCurve, samples_per_span: int = 32, derivatives: int = 0, spans=None) -> ErbsSamples:
    """``c`` (and its first ``derivatives`` derivatives, up to 3) at ``samples_per_span`` even parameters of every span,
    or of the spans ``spans`` only (indices, in that order): what a change of local curve ``j`` changes is spans
    ``j - 1`` and ``j``, the same numbers as sampling every span gives there.

    >>> from bspline_editor.core import Curve, ErbsCurve
    >>> erbs = ErbsCurve.from_curve(Curve([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], 3), 3)
    >>> sample_erbs(erbs, 8).xy.shape
    (1, 2, 8, 2)
    >>> sample_erbs(erbs, 8, spans=[1]).xy.shape
    (1, 1, 8, 2)
    """
    if not isinstance(curve, ErbsCurve):
        raise ValueError(f"expected an ErbsCurve, got {type(curve).__name__}")
    P = check_integer("samples_per_span", samples_per_span, 2)
    r = check_integer("derivatives", derivatives, 0)
    if r > 3:
        raise ValueError(f"an ERBS curve's derivatives go up to 3, asked for {r}")
    spans = _checked_spans(spans, curve.span_count)
    S = len(spans)
    w, B = _shared(P, r, tuple(curve.parameters.values()))  # B: (r + 1, P), the same in every span
    k = curve.domain_knots
    t = k[spans, None] + w * (k[spans + 1] - k[spans])[:, None]  # (S, P)
    t[:, -1] = k[spans + 1]  # each span ends exactly on its knot
    stack = curve._local.bezier_stack()
    if stack is not None:
        return ErbsSamples(t, _bezier_samples(curve, stack, w, B, r, spans))
    s = np.repeat(spans, P)
    planes = np.stack(curve.blend(s, t.reshape(-1), np.tile(B, (1, S)), r))  # (r + 1, 2, S * P)
    return ErbsSamples(t, planes.reshape(r + 1, 2, S, P).transpose(0, 2, 3, 1))


def _checked_spans(spans, count: int) -> np.ndarray:
    """``spans`` as an index array of spans of a curve of ``count`` spans (``None``: all of them)."""
    if spans is None:
        return np.arange(count)
    out = np.asarray(spans).reshape(-1)
    if out.size and (out.dtype.kind not in "iu" or out.min() < 0 or out.max() >= count):
        raise ValueError(f"spans must be indices from 0 to {count - 1}, got {np.asarray(spans).tolist()!r}")
    return out.astype(int)


def _bezier_samples(curve: ErbsCurve, stack, w: np.ndarray, B: np.ndarray, r: int, s: np.ndarray) -> np.ndarray:
    """``(r + 1, S, P, 2)`` (a view of x and y planes) of the spans ``s``: the matrix form of the module docstring,
    for local Bézier curves of one degree."""
    d, points = stack
    k = curve.knots
    S = len(s)
    right = (s + 1) % len(points) if curve.closed else s + 1
    # the two local curves' parts over each span, as Bézier curves in w
    L = _subdivided(points[s], (k[s + 1] - k[s]) / (k[s + 2] - k[s]), right_part=True)  # (S, d + 1, 2)
    R = _subdivided(points[right], (k[s + 2] - k[s + 1]) / (k[s + 3] - k[s + 1]), right_part=False)
    G = np.concatenate([L, R - L], axis=1)  # (S, 2(d + 1), 2)
    rows = np.ascontiguousarray(G.transpose(2, 0, 1)).reshape(2 * S, 2 * (d + 1))  # x of every span, then y
    E = [bernstein_matrix(d, w, j) for j in range(r + 1)]  # (P, d + 1) each
    inverse = 1.0 / (k[s + 2] - k[s + 1])
    planes = np.empty((r + 1, 2, S, len(w)))
    for order in range(r + 1):
        blend = sum(comb(order, j) * B[j][:, None] * E[order - j] for j in range(order + 1))
        F = np.concatenate([E[order], blend], axis=1)  # (P, 2(d + 1))
        plane = planes[order]
        plane[...] = (rows @ F.T).reshape(2, S, len(w))  # one matrix product for every span and coordinate
        if order:
            plane *= (inverse**order)[None, :, None]
    return planes.transpose(0, 2, 3, 1)


@lru_cache(maxsize=32)
def _shared(P: int, r: int, params: tuple) -> tuple[np.ndarray, np.ndarray]:
    """The span parameters ``w`` and ``B^(j)(w)`` for ``P`` samples a span (read-only, kept for the next drawing)."""
    w = np.linspace(0.0, 1.0, P)
    B = erbs_basis(w, r, *params)
    w.setflags(write=False)
    B.setflags(write=False)
    return w, B


def _subdivided(P: np.ndarray, u: np.ndarray, right_part: bool) -> np.ndarray:
    """The Bézier points ``(S, d + 1, 2)`` of the parts of curves ``P`` on ``[u, 1]`` (``right_part``) or ``[0, u]``:
    de Casteljau at ``u``, the last or first point of every level."""
    d = P.shape[1] - 1
    out = np.empty_like(P)
    x = u[:, None, None]
    level = P
    if right_part:
        out[:, d] = P[:, d]
    else:
        out[:, 0] = P[:, 0]
    for i in range(1, d + 1):
        level = (1.0 - x) * level[:, :-1] + x * level[:, 1:]
        if right_part:
            out[:, d - i] = level[:, -1]
        else:
            out[:, i] = level[:, 0]
    return out
