"""Edit ▸ Deviation from…: the largest and the smallest distance from the active curve to a picked one
(Rhino's CrvDeviation, the core's :func:`~bspline_editor.core.deviation`), kept live until turned off.

The action is checkable. Checking it asks for the other curve (:attr:`DeviationView.pick_curve`, a
hook that tests replace; by default a list of the drawing's other curves); then a red line joins the
two points where the curves are farthest apart and a blue one where they are nearest, and the
status bar says both numbers. The pair is kept by the curves' keys, so it stays the same two
curves while either is edited (make the other active and drag it), renamed or moved in the list;
a curve deleted (or a new document) turns the deviation off, with a message.

The search costs tens of milliseconds, so it runs in a worker thread
(:class:`~bspline_editor.app.files.fit_worker.FitWorker`, one search at a time, the latest request
waiting): a drag never waits for it, each answer is drawn as it comes (on the curves it was computed
for) and the lines catch up with the curves as fast as one thread allows.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtGui, QtWidgets

from ...core import deviation
from ...document import Change
from ..files.fit_worker import FitWorker
from ..plots.palette import cosmetic_pen
from ..plots.polylines import Polylines

__all__ = ["DeviationView"]

LARGEST_COLOUR = (220, 30, 30)
SMALLEST_COLOUR = (30, 80, 220)
LINES_Z = 25


def _deviation(a, b):
    return deviation(a, b), a, b


class DeviationView(QtCore.QObject):
    """Edit ▸ Deviation from… on ``document``: the lines in ``curve_view``'s plot, the numbers in ``status_bar``.

    ``pick_curve(names, active)`` is asked for the index of the other curve (``None``: cancelled);
    ``result`` is the last :class:`~bspline_editor.core.Deviation` shown and ``text`` its message;
    ``pair`` the keys of the two curves' entries (``None`` while off); ``busy`` whether a search runs.
    """

    def __init__(self, document, curve_view, edit_menu: QtWidgets.QMenu, status_bar, parent: QtWidgets.QWidget):
        super().__init__(parent)
        self.document = document
        self.view = curve_view
        self.status_bar = status_bar
        self.parent_widget = parent
        self.pick_curve = self.ask_curve
        self.pair: tuple[int, int] | None = None
        self.result = None
        self.text = ""
        self._asked = (None, None)  # the two curves of the latest request
        self.lines = Polylines([cosmetic_pen(LARGEST_COLOUR), cosmetic_pen(SMALLEST_COLOUR)])
        self.lines.setZValue(LINES_Z)
        self.lines.setVisible(False)
        curve_view.add_item(self.lines, ignore_bounds=True)
        self.worker = FitWorker(self, fit=_deviation, running=1, stale=True)
        self.worker.ready.connect(self._show)
        self.action = QtGui.QAction("Deviation from\u2026", self)
        self.action.setObjectName("deviationAction")
        self.action.setCheckable(True)
        self.action.setToolTip(
            "The largest and smallest distance from the active curve to another one, drawn (red: largest, "
            "blue: smallest) and kept up to date while either is edited; again to turn it off"
        )
        self.action.toggled.connect(self._toggled)
        edit_menu.addAction(self.action)
        document.subscribe(self._on_change)

    @property
    def busy(self) -> bool:
        return self.worker.busy

    # -- on and off -----------------------------------------------------------
    def ask_curve(self, names: list[str], active: int) -> int | None:
        """A list of the other curves to pick from; the index picked, or ``None``."""
        others = [i for i in range(len(names)) if i != active]
        name, ok = QtWidgets.QInputDialog.getItem(
            self.parent_widget, "Deviation from", f"Distances from {names[active]} to:", [names[i] for i in others], 0, False
        )
        return others[[names[i] for i in others].index(name)] if ok and name in names else None

    def _toggled(self, checked: bool) -> None:
        if not checked:
            self.turn_off()
            return
        drawing = self.document.drawing
        if len(drawing.curves) < 2:
            self._refuse("Deviation from\u2026 needs a second curve: add one with Edit \u25b8 New curve first")
            return
        index = self.pick_curve(list(drawing.names), drawing.active)
        if index is None or not 0 <= index < len(drawing.curves) or index == drawing.active:
            self._refuse("" if index is None else "Deviation from\u2026: pick a curve other than the active one")
            return
        self.pair = (drawing.entry.key, drawing.curves[index].key)
        self._request(drawing)

    def _refuse(self, message: str) -> None:
        self.action.blockSignals(True)
        self.action.setChecked(False)
        self.action.blockSignals(False)
        if message:
            self.status_bar.showMessage(message, 8000)

    def turn_off(self, message: str = "") -> None:
        """Stop following the pair: the lines go, the action is unchecked."""
        self.pair = None
        self.result = None
        self._asked = (None, None)
        self.worker.cancel()
        self.lines.setVisible(False)
        if self.action.isChecked():
            self._refuse("")
        if self.text and self.status_bar.currentMessage() == self.text:
            self.status_bar.clearMessage()
        self.text = ""
        if message:
            self.status_bar.showMessage(message, 8000)

    # -- following the curves -------------------------------------------------------
    def _entries(self, drawing):
        """The indices of the pair's two curves in ``drawing`` (``None`` for one that is gone)."""
        at = {entry.key: i for i, entry in enumerate(drawing.curves)}
        return at.get(self.pair[0]), at.get(self.pair[1])

    def _on_change(self, change: Change) -> None:
        if self.pair is None or change.kind == "saved" or change.curves.empty:
            return
        self._request(change.drawing)

    def _request(self, drawing) -> None:
        i, j = self._entries(drawing)
        if i is None or j is None:
            self.turn_off("Deviation from\u2026 is off: one of its two curves is gone")
            return
        a, b = drawing.curves[i].curve, drawing.curves[j].curve
        if self._asked[0] is a and self._asked[1] is b:
            return  # (another curve changed, or only a name)
        self._asked = (a, b)
        self.worker.request(a, b)

    def _show(self, payload, error) -> None:
        if self.pair is None:
            return
        if error is not None:
            self.turn_off(f"Deviation from\u2026 is off: {error}")
            return
        result, a, b = payload
        self.result = result
        ends = []
        for t_a, t_b in (result.largest_at, result.smallest_at):
            ends.append((a.evaluate(np.array([t_a]))[0], b.evaluate(np.array([t_b]))[0]))
        for k, (p, q) in enumerate(ends):
            self.lines.set_line(k, [p[0], q[0]], [p[1], q[1]])
        self.lines.finish()
        self.lines.setVisible(True)
        drawing = self.document.drawing
        i, j = self._entries(drawing)
        names = drawing.names
        first, second = (names[i], names[j]) if i is not None and j is not None else ("the curve", "the other")
        self.text = (
            f"Deviation of {first} from {second}: largest {result.largest:.6g} (red), smallest {result.smallest:.6g} (blue)"
        )
        self.status_bar.showMessage(self.text)
