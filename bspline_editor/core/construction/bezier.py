"""The Bézier form of every span of a B-spline curve, all spans at once, read from the curve's pieces.

From blossoms (:mod:`.blossom`): on the span ``[a, b] = [t_i, t_{i+1}]`` the piece is
the degree-``d`` Bézier curve with control points ``b_r = f_i(a^{d-r}, b^r)``, the
result of Piegl & Tiller's A5.6 (DecomposeCurve, §5.3). The core computes them once
per curve, for every span, in :class:`.pieces.CurvePieces` (``curve.pieces.bezier(0)``,
kept by the immutable curve and updated locally when a point or knot moves);
:func:`bezier_pieces` gives those of the non-empty spans as arrays in the plane (what
the editor draws), :func:`bezier_segments` as one :class:`Curve` per span.

A rational curve's pieces are those of its homogeneous coefficients
``(w x, w y, w)``; the points are their projections and the weights the homogeneous
ones. Pure numpy.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..basis_functions.rational import project, weight_scale
from ..curve.curve import Curve, check_curve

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
    multiplicity ``d``. They are the rows of the curve's own pieces,
    ``curve.pieces.bezier(0)`` (:mod:`.pieces`: computed once per curve and kept,
    a curve made by moving a point or a knot recomputing only the spans it reaches),
    so this costs a selection and, for a rational curve, a projection.

    Rational curves: the pieces of the homogeneous coefficients, projected;
    ``weights[s, r]`` is the homogeneous weight of ``b_r`` on span ``s`` (of the
    curve's own weights: the pieces' scaling by a power of two is undone), so the
    rational Bézier curve with these points and weights is the original piece.

    ``spans`` (knot indices ``i``) restricts the result to those spans, e.g. the
    ``d + 1`` spans a moved control point reaches; indices that are not
    non-empty spans of the domain are left out, and the rows come in increasing
    order of ``i``, one per span. Empty spans (whose blocks of the pieces borrow
    a neighbour's piece) are never returned.
    """
    curve = check_curve(curve)
    d, knots = curve.degree, curve.knots
    pieces = curve.pieces
    empty = pieces.basis.empty  # block b is span b + d
    if spans is None:
        blocks = np.flatnonzero(~empty)
    else:
        try:
            s = np.sort(np.asarray(spans, dtype=np.int64).reshape(-1))
            s = s[np.r_[True, s[1:] != s[:-1]]] if s.size else s  # unique (np.unique imports numpy.ma on first use)
        except (TypeError, ValueError, OverflowError) as exc:
            raise ValueError(f"spans must be integer knot indices: {exc}") from None
        blocks = s[(s >= d) & (s < len(curve.coefficients))] - d
        blocks = blocks[~empty[blocks]]
    s = blocks + d
    rows = pieces.bezier(0)[blocks]  # (S, d+1, 2), or (S, d+1, 3) homogeneous
    if curve.rational:
        points, weights = project(rows)
        weights /= weight_scale(curve.weights)  # a power of two: exactly the unscaled weights' pieces
    else:
        points, weights = rows, np.ones(rows.shape[:2])
    return BezierPieces(s, knots[s], knots[s + 1], points, weights)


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
