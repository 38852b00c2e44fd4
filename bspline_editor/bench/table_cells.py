"""The drag benchmark's ``--table``: the cells of the shown table that a step changed, repainted with the plots."""

from __future__ import annotations

__all__ = ["TableCells"]


class TableCells:
    """The part of the shown table a step changed: the cells its model reported (what Qt repaints)."""

    def __init__(self, window):
        from PySide6 import QtGui

        self.window = window
        self.region = QtGui.QRegion()
        for model in (window.table_dock.points_model, window.table_dock.knots_model):
            model.dataChanged.connect(lambda a, b, roles=(), m=model: self._changed(m, a, b))

    def _changed(self, model, top_left, bottom_right) -> None:
        view = self.window.table_dock.tabs.currentWidget()
        if view.model() is model:
            rect = view.visualRect(top_left).united(view.visualRect(bottom_right))
            self.region = self.region.united(rect.intersected(view.viewport().rect()))

    def repaint(self) -> None:
        from PySide6 import QtGui

        if not self.region.isEmpty():
            self.window.table_dock.tabs.currentWidget().viewport().repaint(self.region)
        self.region = QtGui.QRegion()
