"""Runs of weight steps merged into one undo step: the notches of Alt + wheel over a point, the arrows of the spin box.

A user turning the wheel by ten notches, or holding the spin box's arrow, makes
one change of a weight, not ten: the history should not fill with a step per
notch. :class:`WeightSteps` keeps one :class:`~bspline_editor.editing.weights.WeightChange`
(a document gesture, like a drag: its steps preview live) while the steps come
from the same source on the same point, and finishes it, one undo step, when

* :data:`MERGE_MS` pass without a step,
* the source says so (the mouse leaves the point, the spin box loses the focus),
* another action starts: a mouse press or a key press anywhere else (Ctrl+Z
  included, so Undo undoes the whole run at once), or a step on another point.

Esc cancels the run like a drag (``document.gesture.cancel()``): the weight goes back.
While a run is open an application-wide event filter watches for the other
actions; it is removed when the run ends, so it costs nothing otherwise.
"""

from __future__ import annotations

from typing import Callable

from PySide6 import QtCore, QtGui, QtWidgets

from ...editing.weights import WeightChange

__all__ = ["MERGE_MS", "WeightSteps"]

#: A run of steps ends this long after its last step.
MERGE_MS = 800

_Key = QtCore.Qt.Key
#: Keys that start no other action: modifiers held for Alt + wheel, and Esc, which cancels the run itself.
_PASSIVE_KEYS = {_Key.Key_Alt, _Key.Key_AltGr, _Key.Key_Shift, _Key.Key_Control, _Key.Key_Meta, _Key.Key_Escape}
_E = QtCore.QEvent.Type
_ACTIONS = {_E.KeyPress, _E.ShortcutOverride, _E.MouseButtonPress, _E.MouseButtonDblClick}

#: ``part_of_run(receiver, event)``: whether an event belongs to the run's own source (it does not end the run).
PartOfRun = Callable[[QtCore.QObject, QtCore.QEvent], bool]


class WeightSteps(QtCore.QObject):
    """Steps of control points' weights, a run on one point from one source merged into one undo step.

    ``stepped(index, weight)`` is emitted after every step (the status bar shows it).
    """

    stepped = QtCore.Signal(int, float)

    def __init__(self, document, parent=None, merge_ms: int = MERGE_MS):
        super().__init__(parent)
        self.document = document
        self.change: WeightChange | None = None
        self.source = None
        self._part_of_run: PartOfRun | None = None
        self._watching = False
        self.timer = QtCore.QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.setInterval(int(merge_ms))
        self.timer.timeout.connect(self.finish)

    @property
    def running(self) -> bool:
        """Whether a run is open (its steps are still one gesture of the document)."""
        return self.change is not None and self.change.active

    def scale(self, index: int, steps: float, source, part_of_run: PartOfRun | None = None) -> float:
        """Multiply the weight of point ``index`` by ``STEP_FACTOR ** steps`` (kept in range); returns the new weight.

        ``source`` names where the steps come from: a step from another source,
        or on another point, ends the run and begins a new one.
        """
        change = self._run(index, source, part_of_run)
        weight = change.scale(steps)
        self.timer.start()
        self.stepped.emit(change.index, weight)
        return weight

    def finish(self) -> None:
        """End the run: one undo step if a weight changed."""
        self.timer.stop()
        self._watch(False)
        change, self.change, self.source = self.change, None, None
        if change is not None:
            change.finish()

    # -- internals -------------------------------------------------------------
    def _run(self, index: int, source, part_of_run) -> WeightChange:
        if not (self.running and self.change.index == index and self.source is source):
            self.finish()
            self.change = WeightChange(self.document, index)
            self.source = source
            self._part_of_run = part_of_run
            self._watch(True)
        return self.change

    def _watch(self, on: bool) -> None:
        app = QtWidgets.QApplication.instance()
        if on == self._watching or app is None:
            return
        if on:
            app.installEventFilter(self)
        else:
            app.removeEventFilter(self)
        self._watching = on

    def eventFilter(self, watched, event) -> bool:
        if event.type() not in _ACTIONS or not self._watching or isinstance(watched, QtGui.QWindow):
            return False  # (a window passes its input on to the widget under the mouse or with the focus)
        if event.type() in (_E.KeyPress, _E.ShortcutOverride) and event.key() in _PASSIVE_KEYS:
            return False
        if self._part_of_run is not None and self._part_of_run(watched, event):
            return False
        self.finish()  # another action starts: the run is one undo step before it
        return False
