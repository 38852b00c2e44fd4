"""The Import points dialog's fit, computed in a worker thread: the window keeps answering meanwhile.

A fit of 10^6 points takes seconds (a least-squares approximation by 500
control points about 1 s, an interpolation 25 s). :class:`FitWorker` runs
:func:`bspline_editor.editing.imported.import_fit` in a daemon thread (numpy
releases Python's interpreter lock in its large array operations, so the
event loop keeps turning) and hands the result back to the GUI thread through
a queued signal.

Only the latest request counts. A running fit cannot be interrupted (numpy
cannot be), so a new request starts at once beside it (the user who leaves a
25 s interpolation for an approximation does not wait for the interpolation),
but at most :data:`RUNNING` fits run at a time: a request made while they run
waits as the *pending* one, and a newer request replaces it (options changed
ten times in a row start a few fits, not ten). A result of a request that was
superseded or cancelled is dropped: ``ready`` is emitted for the latest
request only, and :meth:`FitWorker.cancel` drops them all. The thread is
a daemon (not a ``QThreadPool`` task) so that quitting the editor does not wait
for a fit nobody will see. A live view (``running=1, stale=True``: Edit ▸ Deviation from… during a
drag) runs one at a time and shows each answer as it comes, a superseded one too (the one newer
request waiting starts at once): it follows the edits as fast as one thread computes, rather than
dropping every answer that a newer edit overtook while it ran.
"""

from __future__ import annotations

import threading

from PySide6 import QtCore

from ...editing.imported import import_fit

__all__ = ["FitWorker", "RUNNING"]

#: At most this many fits run at once (one may be stale, still running unseen; the machine may have two cores).
RUNNING = 2


class FitWorker(QtCore.QObject):
    """Fits ``points`` with an :class:`~bspline_editor.editing.imported.ImportChoice` in the background.

    :meth:`request` asks for a fit; ``ready(fit, error)`` is emitted on the GUI
    thread with the latest request's :class:`~bspline_editor.core.Fit` (``error``
    ``None``) or the ``ValueError`` it raised (``fit`` ``None``). ``busy`` is True
    from a request until its answer was emitted or it was cancelled.
    """

    ready = QtCore.Signal(object, object)
    _finished = QtCore.Signal(int, object, object)  # emitted in the worker thread, received on the GUI thread

    def __init__(self, parent=None, fit=None, running: int = RUNNING, stale: bool = False):
        super().__init__(parent)
        self.fit_function = import_fit if fit is None else fit  # (looked up now: tests may replace the module's)
        self.running, self.stale = max(1, int(running)), bool(stale)
        self._latest = 0  # the token of the latest request
        self._cancelled = 0  # requests up to this token were cancelled
        self._running: set[int] = set()  # the tokens of the fits running in threads
        self._pending: tuple | None = None  # (token, points, choice) to run when the running fit ends
        self._finished.connect(self._on_finished, QtCore.Qt.ConnectionType.QueuedConnection)

    @property
    def busy(self) -> bool:
        """True while the latest request has not been answered (nor cancelled)."""
        return self._latest in self._running or self._pending is not None

    def request(self, points, choice) -> None:
        """Fit ``points`` with ``choice``; an earlier request not yet answered is superseded."""
        self._latest += 1
        job = (self._latest, points, choice)
        self._pending = None
        if len(self._running) < self.running:
            self._start(job)
        else:
            self._pending = job  # replaces an older pending request: it never runs

    def cancel(self) -> None:
        """Drop every request: no ``ready`` comes for them (a running fit ends unseen)."""
        self._pending = None
        self._latest += 1  # no running fit's token equals it any more
        self._cancelled = self._latest

    def _start(self, job) -> None:
        token, points, choice = job
        self._running.add(token)
        threading.Thread(target=self._run, args=job, daemon=True, name="bspline-fit").start()

    def _run(self, token: int, points, choice) -> None:
        try:
            fit, error = self.fit_function(points, choice), None
        except Exception as exc:  # noqa: BLE001 - a ValueError names what cannot be fitted; the dialog says it
            fit, error = None, exc
        try:
            self._finished.emit(token, fit, error)
        except RuntimeError:  # the dialog went away while the fit ran
            pass

    @QtCore.Slot(int, object, object)
    def _on_finished(self, token: int, fit, error) -> None:
        self._running.discard(token)
        job, self._pending = self._pending, None
        if job is not None:
            self._start(job)  # a newer request waited: the finished fit is stale
            if self.stale and token > self._cancelled:
                self.ready.emit(fit, error)  # shown all the same until the newer one's comes
        elif token == self._latest:
            self.ready.emit(fit, error)
