"""Weight labels on the curve plot: ``w=2.5`` beside each control point whose weight is not 1.

A curve may have a thousand points, all weighted: only the points in view are
labelled, at most :data:`WEIGHT_LABEL_LIMIT` of them (those nearest the middle of
the view; zoom in to see the others), with ``pg.TextItem``s from a pool that is
reused (:mod:`.labels`). Per change: during a point drag only the moved points'
labels move; a change of weights, a finished edit or a change of the view picks
the labelled points again; a knot move changes nothing here.
"""

from __future__ import annotations

import numpy as np

from ...core import Curve
from ...document import Change, Document
from .labels import points_in_view, use_labels

__all__ = ["WeightLabels", "WEIGHT_LABEL_LIMIT", "weight_label"]

#: At most this many points are labelled at once.
WEIGHT_LABEL_LIMIT = 40
#: Right of the pentagon and a little below it (fractions of the text's size).
ANCHOR = (-0.18, -0.05)
COLOUR = (110, 40, 0)


def weight_label(weight: float) -> str:
    """What a label shows: ``w=2.5`` (4 significant digits)."""
    return f"w={float(weight):.4g}"


class WeightLabels:
    """The weight labels of ``document``'s curve in ``view_box`` (the curve plot's).

    After an update :attr:`labels` maps each labelled point ``i`` to its text;
    :attr:`texts` is the pool of items (the first ``len(labels)`` shown).
    """

    def __init__(self, document: Document, view_box, limit: int = WEIGHT_LABEL_LIMIT):
        self.view_box = view_box
        self.limit = int(limit)
        self.shown = True
        self._curve: Curve = document.curve
        self.texts: list = []
        self._slot_texts: list = []  # the text each item of the pool shows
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
        elif diff.points.size:  # a drag: only the moved points' labels move
            p = change.curve.points
            for slot in np.flatnonzero(np.isin(self._labelled, diff.points)):
                i = int(self._labelled[slot])
                self.texts[slot].setPos(float(p[i, 0]), float(p[i, 1]))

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
        items = use_labels(self.view_box, self.texts, len(chosen), ANCHOR, COLOUR)
        del self._slot_texts[len(self.texts) :]
        self._slot_texts += [None] * (len(self.texts) - len(self._slot_texts))
        p, w = curve.points, curve.weights
        labels = {}
        for slot, (item, i) in enumerate(zip(items, chosen.tolist())):
            item.setPos(float(p[i, 0]), float(p[i, 1]))
            text = weight_label(w[i])
            if self._slot_texts[slot] != text:  # a reused item keeps its text when it can
                item.setText(text, COLOUR)
                self._slot_texts[slot] = text
            labels[i] = text
        self._labelled = chosen
        self.labels = labels
