"""The Bézier form of every span of a B-spline curve, all spans at once.

From blossoms (:mod:`.blossom`): on the span ``[a, b] = [t_i, t_{i+1}]`` the piece is
the degree-``d`` Bézier curve with control points ``b_r = f_i(a^{d-r}, b^r)``, the
result of Piegl & Tiller's A5.6 (DecomposeCurve, §5.3). :func:`bezier_pieces`
gives them as arrays (what the editor draws); :func:`bezier_segments` as one
:class:`Curve` per span.

A rational curve's pieces are those of its homogeneous coefficients
``(w x, w y, w)``; the points are their projections and the weights the homogeneous
ones. Pure numpy.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .curve import Curve, check_curve
from .rational import homogeneous, project

__all__ = ["BezierPieces", "bezier_pieces", "bezier_segments"]


class BezierPieces(NamedTuple):
    """The Bézier form of every non-empty span of the domain (see :func:`bezier_pieces`).

    ``spans`` ``(S,)`` knot indices ``i``; ``left``, ``right`` ``(S,)`` the span ends
    ``t_i``, ``t_{i+1}``; ``points`` ``(S, d+1, 2)`` the Bézier control points;
    ``weights`` ``(S, d+1)`` their weights (all ones for a non-rational curve).
    """

    spans: np.ndarray
    left: np.ndarray
    right: np.ndarray
    points: np.ndarray
    weights: np.ndarray

    @property
    def rational(self) -> bool:
        """Whether any weight differs from 1."""
        return bool(np.any(self.weights != 1.0))


def bezier_pieces(curve: Curve, *, spans=None) -> BezierPieces:
    """The Bézier control points of every non-empty span of the domain, all spans at once.

    On the span ``[a, b] = [t_i, t_{i+1}]`` the piece is the degree-``d`` Bézier
    curve with control points ``b_r = f_i(a, .., a, b, .., b)`` (``d - r`` times
    ``a``, ``r`` times ``b``), ``f_i`` the span's blossom: the points Piegl & Tiller's
    A5.6 (DecomposeCurve, §5.3) obtains by raising every interior knot to
    multiplicity ``d``. Here they come from the blossom directly, one vectorised
    de Boor recursion over all spans and all ``d + 1`` points together; the
    arguments lie in the span, so every step is a convex combination.

    Rational curves: the homogeneous blossom, projected; ``weights[s, r]`` is the
    homogeneous weight of ``b_r`` on span ``s``, so the rational Bézier curve with
    these points and weights is the original piece.

    ``spans`` (knot indices ``i``) restricts the result to those spans, e.g. the
    ``d + 1`` spans a moved control point reaches; indices that are not
    non-empty spans of the domain are left out, and the rows come in increasing
    order of ``i``, one per span.
    """
    curve = check_curve(curve)
    w = curve.weights if curve.rational else None
    d, knots = curve.degree, curve.knots
    N = len(curve.coefficients)
    if spans is None:
        s = np.arange(d, N)
    else:
        try:
            s = np.unique(np.asarray(spans, dtype=np.int64).reshape(-1))
        except (TypeError, ValueError, OverflowError) as exc:
            raise ValueError(f"spans must be integer knot indices: {exc}") from None
        s = s[(s >= d) & (s < N)]
    s = s[knots[s] < knots[s + 1]]
    a, b = knots[s], knots[s + 1]
    window = s[:, None] - d + np.arange(d + 1)  # (S, d+1)
    P = curve.coefficients[window]
    if w is not None:
        P = homogeneous(P, w[window % curve.n])
    # Point r takes b at levels 1..r and a at levels r+1..d. After level k the points
    # r >= k have all taken b so far and share one state: level k keeps k + 1 states,
    # the k that take a and the last one (all b) that also takes b.
    P = P[:, None]  # (S, states, window, c)
    for k in range(1, d + 1):
        r = np.arange(d + 1 - k)
        left = knots[s[:, None] - d + k + r]  # (S, d+1-k): t_j, j = s-d+k+r
        width = knots[s[:, None] + 1 + r] - left  # t_{j+d+1-k} - t_j > 0
        alpha_a = ((a[:, None] - left) / width)[:, None, :, None]
        alpha_b = ((b[:, None] - left) / width)[:, None, :, None]
        take_a = (1.0 - alpha_a) * P[:, :, :-1] + alpha_a * P[:, :, 1:]
        take_b = (1.0 - alpha_b) * P[:, -1:, :-1] + alpha_b * P[:, -1:, 1:]
        P = np.concatenate([take_a, take_b], axis=1)
    result = P[:, :, 0]  # (S, d+1, c)
    if w is None:
        points, pw = result, np.ones(result.shape[:2])
    else:
        points, pw = project(result)
    return BezierPieces(s, a, b, points, pw)



def bezier_segments(curve: Curve) -> list[Curve]:
    """One :class:`Curve` per non-empty span of the domain: the span's piece as a Bézier curve.

    Each has the curve's degree ``d``, the ``d + 1`` control points of
    :func:`bezier_pieces` and the single-span clamped knots ``[a]*(d+1) + [b]*(d+1)``
    on ``[a, b] = [t_i, t_{i+1}]``, so on its span it equals the original to
    rounding. A rational curve's segments carry their weights.
    """
    pieces = bezier_pieces(curve)
    d = curve.degree
    rational = pieces.rational
    out = []
    for a, b, p, w in zip(pieces.left, pieces.right, pieces.points, pieces.weights):
        knots = np.concatenate([np.full(d + 1, a), np.full(d + 1, b)])
        out.append(Curve(p, d, knots, weights=w) if rational else Curve(p, d, knots))
    return out
