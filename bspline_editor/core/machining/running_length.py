"""A curve's length kept up to date while it is edited: the length of each Bézier piece, and after a local
change only the pieces the change reaches measured again.

A control point ``p_j`` (and its weight) reaches the spans of the supports of the coefficients it
stands for, ``[t_i, t_{i+d+1}]`` for ``i = j`` (and ``i = j + n`` on a closed curve, where the first
``d`` points repeat at the end of the coefficients): at most ``d + 1`` pieces (de Boor's local
support, Piegl & Tiller P2.1). Only those pieces' Bézier forms are taken (the curve keeps its pieces,
updated locally) and measured, in one partition; the speed on every piece is made only when
:meth:`CurveLength.up_to` needs it. A change of a knot or of the layout measures the whole curve again.
The lengths are :func:`.length.length_partition`'s, so the total is :func:`.length.arc_length`'s to
rounding.
"""

from __future__ import annotations

import numpy as np

from ..curve import Curve
from ..curve.changes import CurveChange
from .length import Speed, length_partition

__all__ = ["CurveLength"]


def _piece_lengths(speed: Speed) -> np.ndarray:
    """The lengths of all of ``speed``'s pieces: one partition (:func:`.length.length_partition`) of the range
    they cover, which takes in only its pieces (a :class:`Speed` of some spans leaves the others out)."""
    if not len(speed.left):
        return np.zeros(0)
    piece, _, _, length = length_partition(speed, float(speed.left[0]), float(speed.right[-1]))
    return np.bincount(piece, weights=length, minlength=len(speed.left))


class CurveLength:
    """The length of ``curve`` (:attr:`total`) and of each of its Bézier pieces (:attr:`pieces`, in the order
    of the non-empty spans :attr:`spans`)."""

    def __init__(self, curve: Curve, _pieces: np.ndarray | None = None):
        self.curve = curve
        self._full: Speed | None = Speed(curve)
        self.spans = self._full.spans
        self.pieces = _piece_lengths(self._full) if _pieces is None else _pieces
        self.total = float(self.pieces.sum())

    @property
    def _speed(self) -> Speed:
        """The speed on every piece, made when first needed (an update measures only the pieces it reaches)."""
        if self._full is None:
            self._full = Speed(self.curve)
        return self._full

    def up_to(self, t: float) -> float:
        """The length from the start of the domain to ``t`` (clamped into the domain)."""
        lo, hi = self.curve.domain
        t = min(max(float(t), lo), hi)
        speed = self._speed
        inside = np.flatnonzero(speed.right <= t)
        before = float(self.pieces[inside].sum())
        partial = np.flatnonzero((speed.left < t) & (speed.right > t))
        if len(partial):
            piece = int(partial[0])
            _, _, _, length = length_partition(speed, float(speed.left[piece]), t)
            before += float(length.sum())
        return before

    def updated(self, curve: Curve, change: CurveChange | None = None) -> "CurveLength":
        """The length of ``curve``, made from this one's by ``change`` (``None``: work it out).

        When only points or weights moved (the knots, hence the pieces' spans, are the same), the spans the
        moved coefficients reach (``i .. i + d`` for coefficient ``i``, its wrapped copy on a closed curve
        included: :meth:`~bspline_editor.core.curve.changes.CurveChange.coefficients`) get their Bézier pieces
        and are measured again; every other piece's length is kept bit for bit.
        """
        if curve is self.curve:
            return self
        if change is None:
            change = CurveChange.between(self.curve, curve)
        if change.layout or len(change.knots) or curve.degree != self.curve.degree or curve.n != self.curve.n:
            return CurveLength(curve)
        coefficients = change.coefficients(curve)
        if not len(coefficients):
            return CurveLength(curve, self.pieces)
        d = curve.degree
        reached = (coefficients[:, None] + np.arange(d + 1)).reshape(-1)
        local = Speed(curve, spans=reached)  # the pieces of the reached non-empty spans, in order
        where = np.searchsorted(self.spans, local.spans)
        pieces = self.pieces.copy()
        pieces[where] = _piece_lengths(local)
        new = CurveLength.__new__(CurveLength)
        new.curve, new._full, new.spans, new.pieces = curve, None, self.spans, pieces
        new.total = float(pieces.sum())
        return new
