"""The list model of the Curves dock: one row per curve of the drawing.

A row shows the curve's name (edited in place: a rename of the document), a
checkbox for whether it is shown, its colour (the swatch, ``DecorationRole``)
and, in its text and tooltip, its kind, its degree, its number of control points
and whether it is open or closed (a blending spline: its number of local curves
and their degree). Edits go to the document as one undo step each;
a name the document refuses (empty, taken) is kept as it was and the reason is
sent with :attr:`CurvesModel.refused`.

The model follows the document's :class:`~bspline_editor.drawing.CurvesChange`:
curves added, removed or reordered reset it (one step of the user), and a
change of some curves updates only their rows, and only when what a row shows
changed: a drag of a point changes the active curve at every move but none of
its name, degree or n, so the list is not touched at all.
"""

from __future__ import annotations

from PySide6 import QtCore, QtGui

from ...colours import curve_colour
from ...document import Change

__all__ = ["CurvesModel", "row_summary"]

Qt = QtCore.Qt


def row_summary(entry) -> tuple:
    """What a row shows of a curve entry: name, visible, and its shape in words."""
    closed = "closed" if (entry.curve if entry.erbs is None else entry.erbs).closed else "open"
    if entry.erbs is None:
        curve = entry.curve
        return entry.name, entry.visible, f"degree {curve.degree}, n = {curve.n}, {closed}"
    stack = entry.erbs.bezier_stack()  # one degree for all, known without a look at each local curve
    degrees = [stack[0]] if stack is not None else sorted({c.degree for c in entry.erbs.local_curves})
    degree = "/".join(str(d) for d in degrees)
    count = len(entry.erbs.local_curves)
    return entry.name, entry.visible, f"blending spline, {count} local curves of degree {degree}, {closed}"


class CurvesModel(QtCore.QAbstractListModel):
    """The curves of ``document``'s drawing, one row each; :attr:`refused` carries a refusal's message."""

    refused = QtCore.Signal(str)

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self._rows = self._summaries()
        self._active = document.drawing.active
        document.subscribe(self._on_change)

    def _summaries(self) -> list[tuple]:
        return [row_summary(entry) for entry in self.document.drawing.curves]

    # -- the document -> the rows -----------------------------------------------
    def _on_change(self, change: Change) -> None:
        curves = change.curves
        if change.kind == "saved" or curves.empty:
            return
        if curves.added or curves.removed or curves.order or len(self._rows) != len(change.drawing.curves):
            self.beginResetModel()
            self._rows = self._summaries()
            self.endResetModel()
        else:
            active_changed = change.drawing.active != self._active
            for i in set(curves.changed) | ({self._active, change.drawing.active} if active_changed else set()):
                row = row_summary(change.drawing.curves[i])
                if row != self._rows[i] or active_changed:
                    self._rows[i] = row
                    index = self.index(i)
                    self.dataChanged.emit(index, index)
        self._active = change.drawing.active

    # -- QAbstractListModel -----------------------------------------------------------
    def rowCount(self, parent=QtCore.QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self._rows)

    def flags(self, index):
        if not index.isValid():
            return Qt.ItemFlag.NoItemFlags
        return Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable | Qt.ItemFlag.ItemIsEditable | Qt.ItemFlag.ItemIsUserCheckable

    def data(self, index, role=Qt.ItemDataRole.DisplayRole):
        if not index.isValid() or not 0 <= index.row() < len(self._rows):
            return None
        i = index.row()
        name, visible, shape = self._rows[i]
        if role == Qt.ItemDataRole.DisplayRole:
            return f"{name}  ({shape})"
        if role == Qt.ItemDataRole.EditRole:
            return name
        if role == Qt.ItemDataRole.ToolTipRole:
            active = " (active: the curve being edited)" if i == self._active else ""
            return f"{name}{active}: {shape}{'' if visible else ', hidden'}"
        if role == Qt.ItemDataRole.CheckStateRole:
            return Qt.CheckState.Checked if visible else Qt.CheckState.Unchecked
        if role == Qt.ItemDataRole.DecorationRole:
            return QtGui.QColor(*curve_colour(i, active=i == self._active))
        return None

    def setData(self, index, value, role=Qt.ItemDataRole.EditRole) -> bool:
        if not index.isValid():
            return False
        i = index.row()
        try:
            if role == Qt.ItemDataRole.EditRole:
                if value == self._rows[i][0]:
                    return False
                self.document.rename_curve(i, value)
                return True
            if role == Qt.ItemDataRole.CheckStateRole:
                checked = value in (Qt.CheckState.Checked, Qt.CheckState.Checked.value, 2, True)
                self.document.show_curve(i, bool(checked))
                return True
        except ValueError as exc:
            self.refused.emit(f"{self._rows[i][0]}: {exc}")
        return False
