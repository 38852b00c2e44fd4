"""The joins of a drawing: where an end of one visible curve lies on an end of another (or of itself),
and the continuity reached there (Rhino's GCon). No Qt.

An open curve has two ends, ``C(t_d)`` ("start") and ``C(t_N)`` ("end"); a closed one has none.
Two ends make a join where their gap is within the gap tolerance of the core's
:func:`~bspline_editor.core.continuity` (``1e-9`` of the two curves' size), i.e. where the
continuity reached is at least G0. The candidates are found over all the ends at once
(:func:`near_pairs`: the ends sorted by x, each compared with the ones within the drawing's
largest tolerance in x, found by binary search), then each candidate is judged by
:func:`~bspline_editor.core.continuity`.

:class:`JoinFinder` keeps what it worked out for each curve (its ends, its control box) and for
each join (its :class:`~bspline_editor.core.Continuity`) while the curves stay the same objects,
and the candidate pairs while the ends stay where they were, so a drag of one curve computes only
that curve's ends and the joins it takes part in.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core import Continuity, Curve, continuity

__all__ = ["GAP_RELATIVE", "Join", "JoinFinder", "find_joins", "near_pairs"]

#: The core's default gap tolerance, relative to the curves' size (the bounding box of their control points).
GAP_RELATIVE = 1e-9
ENDS = ("start", "end")


@dataclass(frozen=True)
class Join:
    """A join of the drawing: curve ``a``'s ``a_end`` on curve ``b``'s ``b_end`` (indices in the drawing's
    curves; ``a == b`` for a curve whose two ends meet), at ``point``, with the ``continuity`` reached."""

    a: int
    a_end: str
    b: int
    b_end: str
    point: tuple[float, float]
    continuity: Continuity

    @property
    def label(self) -> str:
        """``"G0"`` .. ``"G3"``."""
        return str(self.continuity)

    def describe(self) -> str:
        """The gap, the angle and the differences of curvature and of its rate, on four lines."""
        c = self.continuity
        return (
            f"{c}: gap {c.gap:.3g}\n"
            f"angle {np.degrees(c.angle):.3g}\u00b0 ({c.angle:.3g} rad)\n"
            f"curvature difference {100 * c.curvature:.3g} %\n"
            f"curvature rate difference {100 * c.curvature_rate:.3g} %"
        )


def near_pairs(points: np.ndarray, tolerance: float) -> np.ndarray:
    """``(k, 2)`` index pairs ``i < j`` of ``points`` ``(m, 2)`` at most ``tolerance`` apart, vectorised.

    The points are sorted by x; point ``i``'s candidates are those after it whose x is within
    ``tolerance`` (a binary search), then the full distance decides.
    """
    points = np.asarray(points, dtype=float)
    m = len(points)
    if m < 2:
        return np.zeros((0, 2), dtype=np.int64)
    order = np.argsort(points[:, 0], kind="stable")
    x = points[order, 0]
    stop = np.searchsorted(x, x + tolerance, side="right")
    lengths = np.maximum(stop - np.arange(m) - 1, 0)
    total = int(lengths.sum())
    if total == 0:
        return np.zeros((0, 2), dtype=np.int64)
    first = np.repeat(np.arange(m), lengths)
    begin = np.cumsum(lengths) - lengths
    second = np.arange(total) - np.repeat(begin, lengths) + first + 1
    i, j = order[first], order[second]
    gap = np.hypot(*(points[i] - points[j]).T)
    keep = gap <= tolerance
    pairs = np.column_stack([np.minimum(i, j), np.maximum(i, j)])[keep]
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


@dataclass
class _Ends:
    curve: Curve
    points: np.ndarray  # (2, 2): start, end
    box: np.ndarray  # (4,): x0, y0, x1, y1 of the control points


def _ends_of(curve: Curve) -> _Ends:
    p, k, d = curve.points, curve.knots, curve.degree
    if k[0] == k[d] and k[-1] == k[-d - 1]:  # clamped: the ends are the first and last control points
        ends = p[[0, -1]]
    else:
        ends = curve.evaluate(np.array(curve.domain))
    x, y = p[:, 0], p[:, 1]  # (a column at a time: a reduction along the short axis is several times slower)
    return _Ends(curve, ends, np.array([x.min(), y.min(), x.max(), y.max()]))


class JoinFinder:
    """The joins of a drawing's visible open curves (:meth:`joins`), with what it can keep from the last call."""

    def __init__(self):
        self._ends: dict[int, _Ends] = {}
        self._judged: dict[tuple, tuple[Curve, Curve, Continuity]] = {}
        self._pairs: tuple[np.ndarray, float, np.ndarray] | None = None  # the ends, a tolerance, their near pairs
        #: How many candidate joins (ends that meet) the last call found, before ``limit`` kept the active curve's.
        self.candidates = 0
        self._drawing = None  # the drawing of the last call, and what was gathered of it:
        self._gather: tuple | None = None  # (entries, points, boxes)
        self._rows: dict[int, int] = {}  # a drawing index -> its row in entries

    def _gathered(self, drawing) -> tuple[list, np.ndarray, np.ndarray]:
        """The visible open curves ``(index, entry)``, their ends ``(2m, 2)`` (curve k's at 2k, 2k+1) and their
        control boxes ``(m, 4)``. After a drawing made from the last one by replacing one entry (a drag) only that
        entry is looked at again; otherwise every curve is (their ends kept where the curve is the same)."""
        last, self._drawing = self._drawing, drawing
        one = drawing.edited_from(last) if last is not None and self._gather is not None else None
        if one is not None:
            old, new = last.curves[one], drawing.curves[one]
            row = self._rows.get(one)
            if old.key == new.key and old.visible == new.visible and old.curve.closed == new.curve.closed:
                if row is not None:
                    entries, points, boxes = self._gather
                    entries = list(entries)
                    entries[row] = (one, new)
                    if old.curve is not new.curve:
                        end = self._ends[new.key] = _ends_of(new.curve)
                        points, boxes = points.copy(), boxes.copy()  # (new arrays: the pairs kept compare with the old)
                        points[2 * row : 2 * row + 2] = end.points
                        boxes[row] = end.box
                    self._gather = entries, points, boxes
                return self._gather
        entries = [(i, entry) for i, entry in enumerate(drawing.curves) if entry.visible and not entry.curve.closed]
        ends = {}
        for _, entry in entries:
            kept = self._ends.get(entry.key)
            ends[entry.key] = kept if kept is not None and kept.curve is entry.curve else _ends_of(entry.curve)
        self._ends = ends
        self._rows = {i: k for k, (i, _) in enumerate(entries)}
        if entries:
            points = np.concatenate([ends[entry.key].points for _, entry in entries])
            boxes = np.array([ends[entry.key].box for _, entry in entries])
        else:
            points, boxes = np.zeros((0, 2)), np.zeros((0, 4))
        self._gather = entries, points, boxes
        return self._gather

    def joins(self, drawing, limit: int | None = None) -> list[Join]:
        """Every join of ``drawing`` (a :class:`~bspline_editor.drawing.Drawing`), ordered by the ends' places in it.

        With ``limit``: where the ends of more than ``limit`` pairs meet (a CAD drawing of thousands of lines,
        end to end), only the joins the active curve takes part in are judged and returned (:attr:`candidates`
        says how many there were)."""
        entries, points, boxes = self._gathered(drawing)
        ends = self._ends
        if not entries:
            self._judged = {}
            self.candidates = 0
            return []
        size = float(np.hypot(*(boxes[:, 2:].max(axis=0) - boxes[:, :2].min(axis=0)))) or 1.0
        judged, found = {}, []
        tolerance = GAP_RELATIVE * size  # (the largest tolerance of any two curves)
        last = self._pairs
        if last is None or tolerance > last[1] or not np.array_equal(last[0], points):
            # candidates within twice the tolerance: a drag of a point inside a curve keeps the ends, and the
            # tolerance moves with the drawing's size; while it stays under that, the candidates stay
            wide = 2.0 * tolerance
            self._pairs = last = (points, wide, near_pairs(points, wide))
        pairs = last[2]
        if len(pairs):
            pairs = pairs[np.hypot(*(points[pairs[:, 0]] - points[pairs[:, 1]]).T) <= tolerance]
        self.candidates = len(pairs)
        if limit is not None and len(pairs) > limit:
            at = self._rows.get(drawing.active)
            pairs = pairs[np.any(pairs // 2 == at, axis=1)] if at is not None else pairs[:0]
        for p, q in pairs:
            (i, a), (j, b) = entries[p // 2], entries[q // 2]
            a_end, b_end = ENDS[p % 2], ENDS[q % 2]
            if i == j and not (ends[a.key].box[2:] > ends[a.key].box[:2]).any():
                continue  # a curve that is one point: its ends meet, but it joins nothing
            if a_end == "start" and b_end == "end":  # read as the path through the join: an end, then a start
                (i, a, a_end), (j, b, b_end) = (j, b, b_end), (i, a, a_end)
            key = (a.key, a_end, b.key, b_end)
            kept = self._judged.get(key)
            if kept is not None and kept[0] is a.curve and kept[1] is b.curve:
                result = kept[2]
            else:
                result = continuity(a.curve, a_end, b.curve, b_end)
            judged[key] = (a.curve, b.curve, result)
            if result.level >= 0:
                x, y = ends[a.key].points[0 if a_end == "start" else 1]
                found.append(Join(i, a_end, j, b_end, (float(x), float(y)), result))
        self._judged = judged
        return found


def find_joins(drawing) -> list[Join]:
    """Every join of ``drawing`` (see :class:`JoinFinder`)."""
    return JoinFinder().joins(drawing)
