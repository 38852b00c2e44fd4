"""The Curves dock: the drawing's curves in a list (``curvesList``) with New, Duplicate, Delete, Up and Down.

Each row is a curve (:class:`.model.CurvesModel`): its name, edited in place
(double-click or F2), a checkbox to show or hide it, its colour, and its
degree, n and open or closed. The active curve's row is selected; selecting
another row makes that curve the active one, the one every panel shows and
every edit changes (no undo step: it changes no curve). Every button is one
undo step of the document; what the
document refuses (deleting the last curve, a name already taken) is said in
the status bar and changes nothing. :meth:`CurvesDock.new_curve` and
:meth:`CurvesDock.duplicate_curve` are also the Edit menu's New curve and
Duplicate curve. The window keeps it hidden while the drawing is one curve;
it shows itself the first time the drawing gets a second curve (View ▸ Curves
toggles it).
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtWidgets

from ... import examples
from ...document import Change
from .model import CurvesModel

__all__ = ["CurvesDock", "DUPLICATE_OFFSET", "NEW_STEP"]

#: A duplicate is offset by this fraction of its curve's size, right and down.
DUPLICATE_OFFSET = 0.05
#: Each new curve lands this fraction of the view's width further right than the last, 5 steps round.
NEW_STEP = 0.04


class CurvesDock(QtWidgets.QDockWidget):
    """The dock (``curvesDock``) on ``document``: ``list_view`` (``curvesList``) on ``model``; messages go to
    ``status_bar``; ``view_rect()`` (``(x0, x1, y0, y1)``, or ``None``) is where a new curve is put."""

    def __init__(self, document, status_bar: QtWidgets.QStatusBar, view_rect=None, parent=None):
        super().__init__("Curves", parent)
        self.setObjectName("curvesDock")
        self.document = document
        self.status_bar = status_bar
        self.view_rect = view_rect
        self.model = CurvesModel(document, self)
        self.model.refused.connect(self.show_status)
        self.list_view = QtWidgets.QListView()
        self.list_view.setObjectName("curvesList")
        self.list_view.setModel(self.model)
        self.list_view.setSelectionMode(QtWidgets.QAbstractItemView.SelectionMode.SingleSelection)
        self.list_view.setUniformItemSizes(True)
        triggers = QtWidgets.QAbstractItemView.EditTrigger
        self.list_view.setEditTriggers(triggers.DoubleClicked | triggers.EditKeyPressed)
        self.list_view.selectionModel().selectionChanged.connect(self._row_selected)
        self.model.modelReset.connect(self._select_active)

        buttons = QtWidgets.QHBoxLayout()
        self.buttons = {}
        for key, text, tip, slot in (
            ("new", "New", "Add the page's curve, in view (Edit ▸ New curve)", self.new_curve),
            ("duplicate", "Duplicate", "Copy the active curve, offset a little", self.duplicate_curve),
            ("delete", "Delete", "Delete the selected curve (not the last one)", self.delete_curve),
            ("up", "Up", "Move the selected curve up the list", lambda: self.move_selected(-1)),
            ("down", "Down", "Move the selected curve down the list", lambda: self.move_selected(1)),
        ):
            button = QtWidgets.QPushButton(text)
            button.setObjectName(f"curves{key.capitalize()}Button")
            button.setToolTip(tip)
            button.clicked.connect(slot)
            buttons.addWidget(button)
            self.buttons[key] = button
        box = QtWidgets.QWidget()
        layout = QtWidgets.QVBoxLayout(box)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(self.list_view)
        layout.addLayout(buttons)
        self.setWidget(box)
        self._selecting = False
        self._offered = False  # the dock showed itself for a drawing of several curves
        self._select_active()
        self._enable()
        document.subscribe(self._on_change)

    # -- actions --------------------------------------------------------------
    def show_status(self, message: str) -> None:
        self.status_bar.showMessage(message, 8000)

    def _try(self, action, done: str = "") -> bool:
        try:
            action()
        except ValueError as exc:
            self.show_status(str(exc))
            return False
        if done:
            self.show_status(done)
        return True

    def selected_row(self) -> int:
        """The row selected in the list (the active curve's unless the user just picked another)."""
        rows = self.list_view.selectionModel().selectedRows()
        return rows[0].row() if rows else self.document.drawing.active

    def new_curve(self) -> bool:
        """Add the page's curve, its middle at the view's middle (shifted a step per curve), as the active curve."""
        curve = examples.figure_6_7()
        rect = self.view_rect() if self.view_rect is not None else None
        if rect is not None:
            x0, x1, y0, y1 = rect
            p = curve.points
            middle = (p.min(axis=0) + p.max(axis=0)) / 2
            step = NEW_STEP * (x1 - x0) * ((len(self.document.drawing.curves) - 1) % 5)
            target = np.array([(x0 + x1) / 2 + step, (y0 + y1) / 2 - step])
            if np.isfinite(target).all():
                curve = curve.with_points(p + (target - middle))
        return self._try(lambda: self.document.add_curve(curve), "Added the page's curve as a new curve")

    def duplicate_curve(self) -> bool:
        """Copy the active curve, offset by :data:`DUPLICATE_OFFSET` of its size right and down; the copy is active."""
        p = self.document.curve.points
        size = float(np.max(p.max(axis=0) - p.min(axis=0))) or 1.0
        offset = (DUPLICATE_OFFSET * size, -DUPLICATE_OFFSET * size)
        return self._try(lambda: self.document.duplicate_curve(self.document.drawing.active, offset))

    def delete_curve(self) -> bool:
        return self._try(lambda: self.document.delete_curve(self.selected_row()))

    def move_selected(self, step: int) -> bool:
        i = self.selected_row()
        j = i + step
        if not 0 <= j < len(self.document.drawing.curves):
            return False
        return self._try(lambda: self.document.reorder_curve(i, j))

    # -- the list <-> the active curve --------------------------------------------------
    def _row_selected(self, *args) -> None:
        if self._selecting:
            return
        rows = self.list_view.selectionModel().selectedRows()
        if not rows:
            self._select_active()  # a click in the empty part of the list: the active row stays selected
            return
        row = rows[0].row()
        if row != self.document.drawing.active:
            self._try(lambda: self.document.activate_curve(row))

    def _select_active(self) -> None:
        index = self.model.index(self.document.drawing.active)
        selection = self.list_view.selectionModel()
        if selection.isSelected(index) and selection.currentIndex() == index:
            return
        self._selecting = True
        try:
            flags = QtCore.QItemSelectionModel.SelectionFlag
            selection.setCurrentIndex(index, flags.ClearAndSelect)
        finally:
            self._selecting = False

    def _enable(self) -> None:
        count = len(self.document.drawing.curves)
        self.buttons["delete"].setEnabled(count > 1)
        self.buttons["up"].setEnabled(count > 1)
        self.buttons["down"].setEnabled(count > 1)

    def _on_change(self, change: Change) -> None:
        curves = change.curves
        if change.kind == "saved" or curves.empty:
            return
        if not (curves.added or curves.removed or curves.order or curves.index or curves.active):
            return  # the same curves edited (a drag): the model repaints their rows, the selection stays
        self._select_active()
        self._enable()
        if change.curves.added and len(change.drawing.curves) > 1 and not self._offered and self.isHidden():
            self._offered = True  # once: a drawing of one curve keeps today's window, the user may close it again
            self.show()
