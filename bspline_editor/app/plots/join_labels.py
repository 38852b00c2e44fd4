"""The continuity at every join of the drawing, as Rhino's GCon shows it: a small label ``G0`` .. ``G3``
beside each join in the curve plot, its tooltip the gap, the angle and the differences of curvature.

The joins and their continuity come from :class:`~bspline_editor.editing.join_finding.JoinFinder` (no Qt),
which keeps what it worked out for the curves that did not change: a drag of the active curve
judges again only the joins that curve takes part in, so the labels follow every move (a student
sees G2 fall to G1 as the third control point from the end moves). Each label is a
:class:`.plain_label.PlainLabel` (fixed size on screen, a few pixels right of and above its join),
coloured by its level; :attr:`JoinLabels.toggle` (object name ``joinLabelsToggle``) shows or hides them.
During a drag (the document's previews) a label's text, colour and place follow every move, its tooltip
(four formatted numbers, not seen while a button is down) follows at the release.
A drawing with more than :data:`MAX_LABELS` joins has only the active curve's labelled (``limited``).
"""

from __future__ import annotations

from PySide6 import QtCore, QtGui, QtWidgets

from ...document import Change
from ...editing.join_finding import Join, JoinFinder
from .plain_label import PlainLabel

__all__ = ["JoinLabels", "LEVEL_COLOURS"]

#: The text colour of a label by its level (G0 .. G3): from a warning red to a calm green.
LEVEL_COLOURS = {0: (200, 40, 30), 1: (190, 110, 0), 2: (20, 120, 40), 3: (0, 90, 130)}
#: The label's box around its join: right of it and above (fractions of the box, as PlainLabel's anchor).
ANCHOR = (-0.4, 1.4)
LABEL_Z = 30
#: At most this many joins are labelled; a drawing with more (a CAD frame of thousands of lines end to end)
#: labels only the joins of the active curve: thousands of labels would hide the drawing (and take seconds).
MAX_LABELS = 200


class JoinLabels(QtCore.QObject):
    """Labels of the continuity at the joins of ``document``'s drawing, in ``curve_view``'s plot."""

    def __init__(self, document, curve_view, parent=None):
        super().__init__(parent)
        self.document = document
        self.view = curve_view
        self.finder = JoinFinder()
        self.joins: list[Join] = []  #: the joins labelled, in the order of :attr:`labels`
        self.labels: list[PlainLabel] = []  #: one a join (more are kept hidden for later)
        self.shown = True
        self.limited = False
        self.toggle = QtWidgets.QCheckBox("Continuity at the joins (G0\u2013G3)")
        self.toggle.setObjectName("joinLabelsToggle")
        self.toggle.setToolTip(
            "A label at every join of two curves' ends: the continuity reached there; "
            "hover it for the gap, the angle and the difference of curvature "
            f"(in a drawing of more than {MAX_LABELS} joins, those of the active curve)"
        )
        self.toggle.setChecked(True)
        self.toggle.toggled.connect(self.set_shown)
        self._update(document.drawing)
        document.subscribe(self._on_change)

    def set_shown(self, shown: bool) -> None:
        """Show the labels (and follow the drawing) or hide them (and compute nothing)."""
        self.shown = bool(shown)
        if self.toggle.isChecked() != self.shown:
            self.toggle.setChecked(self.shown)
        self._update(self.document.drawing)

    def texts(self) -> list[str]:
        """The labels' texts, in the order of :attr:`joins` (for tests and scripts)."""
        return [label.text() for label in self.labels[: len(self.joins)]]

    def _on_change(self, change: Change) -> None:
        if change.kind == "saved" or change.curves.empty:
            return
        self._update(change.drawing, tips=change.kind != "preview")

    def _update(self, drawing, tips: bool = True) -> None:
        """The labels for ``drawing``'s joins; their tooltips too if ``tips`` (else they are marked stale)."""
        self.joins = self.finder.joins(drawing, MAX_LABELS) if self.shown else []
        #: True when the drawing has more joins than :data:`MAX_LABELS` and only the active curve's are labelled.
        self.limited = self.shown and self.finder.candidates > MAX_LABELS
        while len(self.labels) < len(self.joins):
            label = PlainLabel(self.view.view_box, anchor=ANCHOR)
            label.setZValue(LABEL_Z)
            # painted once into a pixmap, then blitted: a label moves but seldom changes (its text, its colour)
            label.setCacheMode(QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache)
            label.tip_stale = None
            self.labels.append(label)
        curves = drawing.curves  # (only the joined curves' names are read: a drawing may hold thousands)
        for join, label in zip(self.joins, self.labels):
            shows = (join.continuity, join.point, curves[join.a].name, join.a_end, curves[join.b].name, join.b_end)
            if getattr(label, "shows", None) == shows and label.isVisible():
                if tips and label.tip_stale:
                    self._set_tip(label, join, curves)
                continue  # (the finder kept this join's continuity: a drag of another curve)
            label.shows = shows
            label.setText(join.label)
            colour = QtGui.QColor(*LEVEL_COLOURS.get(join.continuity.level, (0, 0, 0)))
            if label.colour != colour:
                label.colour = colour
                label.update()
            if label.tip_stale is None or label.data_pos() != join.point:  # (None: a new label, never placed)
                label.set_data_pos(*join.point)
            if tips:
                self._set_tip(label, join, curves)
            else:
                label.tip_stale = True
            if not label.isVisible():
                label.show()
        for label in self.labels[len(self.joins) :]:
            if label.isVisible():
                label.hide()

    @staticmethod
    def _set_tip(label: PlainLabel, join: Join, curves) -> None:
        tip = f"{curves[join.a].name} ({join.a_end}) \u2192 {curves[join.b].name} ({join.b_end})\n{join.describe()}"
        if label.toolTip() != tip:
            label.setToolTip(tip)
        label.tip_stale = False
