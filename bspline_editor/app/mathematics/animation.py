"""Animate ``t``: the parameter cursor moves steadily through the domain, so the construction plays.

A ``QTimer`` moves the cursor by the time that really passed since the last
step (``QElapsedTimer``), so the speed stays the same when a frame is slow; one
sweep of the domain takes :data:`SWEEP_SECONDS`. On a closed curve the cursor
goes round and round (from ``t_N`` back to ``t_d``, the same point). On an open
curve it **bounces** at the ends of the domain (no jump back to the start).

Any mouse click or key press in the application stops the animation (an
application event filter, installed only while it runs), except on the widgets
passed as ``keep`` (the button that toggles it: pressing it again stops it by
unchecking it).
"""

from __future__ import annotations

import math

from PySide6 import QtCore, QtWidgets

__all__ = ["ParameterAnimation", "SWEEP_SECONDS"]

#: Seconds for one sweep of the domain, ``t_d`` to ``t_N``.
SWEEP_SECONDS = 8.0
#: A step never moves more than this long (after a stall the cursor does not jump).
MAX_STEP_SECONDS = 0.1

_STOPPING_EVENTS = {
    QtCore.QEvent.Type.MouseButtonPress,
    QtCore.QEvent.Type.MouseButtonDblClick,
    QtCore.QEvent.Type.KeyPress,
}


class ParameterAnimation(QtCore.QObject):
    """Moves a math layer's cursor through the domain. ``runningChanged(bool)`` when it starts or stops."""

    runningChanged = QtCore.Signal(bool)

    def __init__(self, layer, interval_ms: int = 16, sweep_seconds: float = SWEEP_SECONDS, parent=None):
        super().__init__(parent)
        self.layer = layer
        self.sweep_seconds = float(sweep_seconds)
        self.direction = 1.0
        self.steps = 0  #: steps made since the last start (for tests)
        self.keep: list[QtWidgets.QWidget] = []
        self._timer = QtCore.QTimer(self)
        self._timer.setInterval(int(interval_ms))
        self._timer.timeout.connect(self._step)
        self._clock = QtCore.QElapsedTimer()
        self._filtering = False

    @property
    def running(self) -> bool:
        return self._timer.isActive()

    def set_running(self, running: bool) -> None:
        if bool(running) == self.running:
            return
        app = QtWidgets.QApplication.instance()
        if running:
            self.steps = 0
            self._clock.start()
            self._timer.start()
            if app is not None and not self._filtering:
                app.installEventFilter(self)
                self._filtering = True
        else:
            self._timer.stop()
            if app is not None and self._filtering:
                app.removeEventFilter(self)
                self._filtering = False
        self.runningChanged.emit(self.running)

    def start(self) -> None:
        self.set_running(True)

    def stop(self) -> None:
        self.set_running(False)

    # -- stepping ------------------------------------------------------------
    def _step(self) -> None:
        seconds = min(self._clock.restart() / 1000.0, MAX_STEP_SECONDS)
        self.advance(seconds)

    def advance(self, seconds: float) -> float:
        """Move the cursor as ``seconds`` of animation would; returns the new ``t``."""
        curve = self.layer.curve
        lo, hi = curve.domain
        width = hi - lo
        if not (math.isfinite(width) and width > 0):
            return self.layer.t
        step = width * max(0.0, float(seconds)) / self.sweep_seconds
        offset = min(max(self.layer.t - lo, 0.0), width)
        if curve.closed:
            t = lo + math.fmod(offset + step, width)
        else:
            # bounce: a phase in [0, 2 width) runs forward; its second half is the way back
            phase = offset if self.direction > 0 else 2 * width - offset
            phase = math.fmod(phase + step, 2 * width)
            self.direction = 1.0 if phase < width else -1.0
            t = lo + (phase if phase <= width else 2 * width - phase)
        self.steps += 1
        self.layer.set_t(t)
        return self.layer.t

    # -- stopping ------------------------------------------------------------
    def eventFilter(self, watched, event) -> bool:
        if event.type() in _STOPPING_EVENTS and self.running and not self._is_kept(watched):
            self.stop()
        return False

    def _is_kept(self, watched) -> bool:
        if not isinstance(watched, QtWidgets.QWidget):
            return False
        return any(watched is w or w.isAncestorOf(watched) for w in self.keep)
