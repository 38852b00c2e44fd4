"""Weight labels on the curve plot: ``w=2.5`` beside each control point whose weight is not 1.

A curve may have a thousand points, all weighted: only the points in view are
labelled, at most :data:`WEIGHT_LABEL_LIMIT` of them (those nearest the middle of
the view, :func:`.labels.points_in_view`; zoom in to see the others), all in one
:class:`.text_labels.TextLabels` item (no item per label: forty ``pg.TextItem`` items
cost a drag about 3 ms a step). Per change: during a point drag only the moved
points' labels move; a change of weights, a finished edit or a change of the view
picks the labelled points again; a knot move changes nothing here.
"""

from __future__ import annotations

import numpy as np

from ...core import Curve
from ...document import Change, Document
from .labels import points_in_view
from .text_labels import TextLabels

__all__ = ["WeightLabels", "WEIGHT_LABEL_LIMIT", "weight_label"]

#: At most this many points are labelled at once.
WEIGHT_LABEL_LIMIT = 40
COLOUR = (110, 40, 0)
LABEL_Z = 45


def weight_label(weight: float) -> str:
    """What a label shows: ``w=2.5`` (4 significant digits)."""
    return f"w={float(weight):.4g}"


class WeightLabels:
    """The weight labels of ``document``'s curve in ``view_box`` (the curve plot's).

    After an update :attr:`labels` maps each labelled point ``i`` to its text;
    :attr:`item` (a :class:`TextLabels`, in the view box) draws them, right of the points (left of, or
    above, those at the right or bottom edge of the plot).
    """

    def __init__(self, document: Document, view_box, limit: int = WEIGHT_LABEL_LIMIT):
        self.view_box = view_box
        self.limit = int(limit)
        self.shown = True
        self._curve: Curve = document.curve
        self.item = TextLabels(COLOUR)
        self.item.setZValue(LABEL_Z)
        view_box.addItem(self.item, ignoreBounds=True)
        self.labels: dict[int, str] = {}
        self._labelled = np.zeros(0, dtype=np.intp)  # the points labelled, in the order of texts
        view_box.sigRangeChanged.connect(self._view_changed)
        document.subscribe(self._on_change)
        self._relabel()

    def set_shown(self, shown: bool) -> None:
        """Show the labels (of the current curve) or hide them all."""
        self.shown = bool(shown)
        self._relabel()

    # -- following ----------------------------------------------------------------
    def _on_change(self, change: Change) -> None:
        diff = change.diff
        if change.kind == "saved" or diff.empty:
            return
        self._curve = change.curve
        if not self.shown:
            return
        if diff.layout or diff.weights.size or (diff.points.size and change.kind != "preview"):
            self._relabel()  # other weights, or a finished edit: points may have come into view or left it
        elif diff.points.size and self._labelled.size:  # a drag: only the moved points' labels move
            slots = np.flatnonzero(np.isin(self._labelled, diff.points))
            if slots.size:
                p = change.curve.points[self._labelled[slots]]
                self.item.move(slots, p[:, 0], p[:, 1])

    def _view_changed(self, *args) -> None:
        if self.shown:
            self._relabel()

    def _relabel(self) -> None:
        curve = self._curve
        chosen = np.zeros(0, dtype=np.intp)
        if self.shown:
            weighted = np.flatnonzero(curve.weights != 1.0)
            if weighted.size:
                chosen = points_in_view(curve.points, self.view_box.viewRange(), self.limit, among=weighted)
        p = curve.points[chosen]
        texts = [weight_label(w) for w in curve.weights[chosen].tolist()]
        self.item.set_labels(p[:, 0], p[:, 1], texts)
        self._labelled = chosen
        self.labels = dict(zip(chosen.tolist(), texts))
