"""Each span's Bézier control polygon on the curve plot, from :func:`bspline_editor.core.bezier_pieces`.

Spans alternate between two light colours, so that neighbouring pieces, which
share an end point, can be told apart. The polygons of all spans are two
polylines (one per colour) and their points two sets of small squares.

During a drag only the spans the change reaches are computed again
(``bezier_pieces(curve, spans=...)``: ``d + 1`` spans for a moved point, ``2d``
for a moved knot) and written into the kept arrays; a change of layout or of
which spans are empty computes all. Hidden, the item computes nothing and
catches up when shown.
"""

from __future__ import annotations

import numpy as np

from ...core import Curve
from ...core.bezier import BezierPieces, bezier_pieces
from ..plots.markers import Markers
from ..plots.palette import cosmetic_pen
from ..plots.polylines import Polylines

__all__ = ["BEZIER_COLOURS", "BezierPolygons"]

#: The two colours of alternate spans (light, so the curve and its polygon stay in front).
BEZIER_COLOURS = ((90, 170, 230), (240, 150, 70))


class BezierPolygons:
    """The Bézier control polygons of all spans: ``lines`` (two pens) and ``squares[0]``, ``squares[1]``.

    Add :attr:`items` to the curve plot. :attr:`pieces` is the
    :class:`~bspline_editor.core.bezier.BezierPieces` drawn (kept up to date while shown).
    """

    def __init__(self):
        self.lines = Polylines([cosmetic_pen(rgb) for rgb in BEZIER_COLOURS])
        self.lines.setZValue(0.5)  # over the control polygon, under the curve
        self.squares = [Markers("s", 5, brush=rgb, pen=None) for rgb in BEZIER_COLOURS]
        for item in self.squares:
            item.setZValue(1.5)
        self.items = [self.lines, *self.squares]
        self.shown = False
        self.pieces: BezierPieces | None = None
        self._curve: Curve | None = None
        self._stale = True
        self._empty: np.ndarray | None = None  # which spans of the domain are empty, as last drawn
        for item in self.items:
            item.setVisible(False)

    def set_shown(self, shown: bool) -> None:
        self.shown = bool(shown)
        if self.shown and self._stale and self._curve is not None:
            self._compute_all()
        for item in self.items:
            item.setVisible(self.shown)

    def set_curve(self, curve: Curve, diff=None) -> None:
        """Follow ``curve`` (``diff``: what changed since the last curve, ``None``: everything)."""
        old, self._curve = self._curve, curve
        if not self.shown:
            self._stale = True
            return
        if self._stale or diff is None or diff.layout or old is None or self.pieces is None:
            self._compute_all()
            return
        d, knots = curve.degree, curve.knots
        spans = []
        if diff.points.size:
            moved = diff.coefficients(curve)  # the points and, closed, their wrapped copies
            spans.append((moved[:, None] + np.arange(d + 1)).reshape(-1))  # c_j is in spans j .. j+d
        if diff.knots.size:
            empty = knots[d : len(curve.coefficients)] == knots[d + 1 : len(curve.coefficients) + 1]
            if not np.array_equal(empty, self._empty):
                self._compute_all()  # a span opened or closed: the rows change
                return
            spans.append((diff.knots[:, None] + np.arange(-d, d)).reshape(-1))  # span s uses t_{s-d+1} .. t_{s+d}
        if not spans:
            return
        new = bezier_pieces(curve, spans=np.concatenate(spans))
        rows = np.searchsorted(self.pieces.spans, new.spans)
        self.pieces.points[rows] = new.points
        self.pieces.left[rows] = new.left
        self.pieces.right[rows] = new.right
        self._draw()

    def _compute_all(self) -> None:
        curve = self._curve
        pieces = bezier_pieces(curve)
        self.pieces = BezierPieces(*(np.array(a) for a in pieces))  # our own, writable copies
        N = len(curve.coefficients)
        self._empty = curve.knots[curve.degree : N] == curve.knots[curve.degree + 1 : N + 1]
        self._stale = False
        self._draw()

    def _draw(self) -> None:
        P = self.pieces.points
        m = P.shape[1]  # d + 1 points a span
        for parity in (0, 1):
            part = P[parity::2].reshape(-1, 2)
            connect = np.ones(len(part), dtype=bool)
            connect[m - 1 :: m] = False  # no leg from one span's last point to the next one's first
            self.lines.set_line(parity, part[:, 0], part[:, 1], connect)
            self.squares[parity].set_positions(part[:, 0], part[:, 1])
        self.lines.finish()

    def polygons(self) -> np.ndarray:
        """The drawn Bézier points, shape ``(S, d+1, 2)`` (for tests and scripts)."""
        return np.zeros((0, 0, 2)) if self.pieces is None else self.pieces.points
