"""Reading a file in a worker thread while the window keeps answering, with a progress dialog that cancels.

:class:`BackgroundRead` runs one *work* function at a time in a worker thread
(``work(progress)``: pure reading and converting, no Qt object of the window is
touched there) and hands its result back to the GUI thread through a queued
signal; only there does the caller change the document. The work reports its
stages with :meth:`Progress.stage` (a text, and ``done`` of ``total`` when it
can count, a busy indicator when it cannot) and may call :meth:`Progress.check`
between items to stop early after a cancel.

A :class:`QtWidgets.QProgressDialog` shows the stage, but only when the work
takes longer than a moment (its ``minimumDuration``). Its Cancel button (or
:meth:`BackgroundRead.cancel`) ends the job at once for the window: the result,
when it comes, is dropped, and the caller's ``on_cancel`` runs instead of
``on_done``. A library call that cannot check the flag itself (``ezdxf``
parsing a file) is interrupted too: :class:`Cancelled` is raised in the worker
thread at its next Python instruction (CPython's ``PyThreadState_SetAsyncExc``),
only while the thread is inside the work function.

While a worker runs, Python's interpreter is asked to switch threads more often
(``sys.setswitchinterval``) and the cyclic garbage collector waits (it would
walk the whole, growing, parsed file many times while holding the interpreter),
so the GUI thread gets its turns; both are restored when the last worker ends.
"""

from __future__ import annotations

import ctypes
import gc
import sys
import threading
from typing import Callable

from PySide6 import QtCore, QtWidgets

__all__ = ["BackgroundRead", "Cancelled", "Progress"]

#: How long a read runs before its progress dialog shows (Qt's default is 4 s, too long for a frozen-looking wait).
MINIMUM_DURATION_MS = 400
#: The interpreter's thread switch interval while a worker runs (Python's default is 5 ms).
SWITCH_INTERVAL_S = 0.0005


class Cancelled(BaseException):
    """The user cancelled the read (a ``BaseException``: a reader's ``except Exception`` lets it through)."""


class _Quiet:
    """The interpreter settings for running workers, counted: set by the first, restored by the last."""

    def __init__(self):
        self._lock = threading.Lock()
        self._count = 0
        self._saved: tuple[float, bool] | None = None

    def enter(self) -> None:
        with self._lock:
            if self._count == 0:
                self._saved = (sys.getswitchinterval(), gc.isenabled())
                sys.setswitchinterval(SWITCH_INTERVAL_S)
                gc.disable()
            self._count += 1

    def leave(self) -> None:
        with self._lock:
            self._count -= 1
            if self._count == 0 and self._saved is not None:
                interval, enabled = self._saved
                sys.setswitchinterval(interval)
                if enabled:
                    gc.enable()


_QUIET = _Quiet()


def _raise_in(thread_id: int, exc_type) -> None:
    """Raise ``exc_type`` in the thread ``thread_id`` at its next instruction (``None``: clear a pending one)."""
    ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(thread_id), ctypes.py_object(exc_type) if exc_type else None)


class Progress:
    """What the work function is given: :meth:`stage` to report, :meth:`check` to stop after a cancel."""

    def __init__(self, report: Callable[[str, int, int], None]):
        self._report = report
        self._cancel = threading.Event()
        self._lock = threading.Lock()
        self._thread_id: int | None = None  # set while the worker is inside the work function

    @property
    def cancelled(self) -> bool:
        return self._cancel.is_set()

    def check(self) -> None:
        """Raise :class:`Cancelled` if the user cancelled."""
        if self._cancel.is_set():
            raise Cancelled()

    def stage(self, text: str, done: int = 0, total: int = 0) -> None:
        """Say what the work does now: ``done`` of ``total`` items (``total`` 0: it cannot count). Checks for a cancel."""
        self.check()
        self._report(text, int(done), int(total))

    # -- used by BackgroundRead ------------------------------------------------------
    def _cancel_now(self) -> None:
        with self._lock:
            self._cancel.set()
            if self._thread_id is not None:
                _raise_in(self._thread_id, Cancelled)

    def _run(self, work):
        with self._lock:
            if self._cancel.is_set():
                raise Cancelled()
            self._thread_id = threading.get_ident()
        try:
            return work(self)
        finally:
            with self._lock:
                self._thread_id = None
                _raise_in(threading.get_ident(), None)  # a cancel that came too late to land stays out


class BackgroundRead(QtCore.QObject):
    """One read at a time for ``window``: :meth:`start`, then ``on_done`` or ``on_cancel`` on the GUI thread.

    ``busy`` is True from :meth:`start` until the job ended (done, failed or
    cancelled); ``ended`` is emitted then. ``dialog`` is the current progress
    dialog (``None`` between jobs); ``minimum_duration_ms`` how long a job runs
    before it shows.
    """

    ended = QtCore.Signal()
    _reported = QtCore.Signal(int, str, int, int)  # emitted in the worker, received on the GUI thread
    _finished = QtCore.Signal(int, object, object)

    def __init__(self, window: QtWidgets.QWidget, minimum_duration_ms: int = MINIMUM_DURATION_MS):
        super().__init__(window)
        self.window = window
        self.minimum_duration_ms = minimum_duration_ms
        self.dialog: QtWidgets.QProgressDialog | None = None
        self._token = 0
        self._job: tuple | None = None  # (token, progress, on_done, on_cancel) of the running job
        queued = QtCore.Qt.ConnectionType.QueuedConnection
        self._reported.connect(self._on_report, queued)
        self._finished.connect(self._on_finished, queued)

    @property
    def busy(self) -> bool:
        return self._job is not None

    def start(self, title: str, text: str, work, on_done, on_cancel=None) -> None:
        """Run ``work(progress)`` in a worker thread; then ``on_done(value, error)`` (``error`` the exception it
        raised, else ``None``) on the GUI thread, or ``on_cancel()`` if the user cancelled. ``text`` is the
        dialog's first line."""
        if self._job is not None:
            raise RuntimeError("a read is already running")
        self._token += 1
        token = self._token
        progress = Progress(lambda t, d, n: self._emit(self._reported, token, t, d, n))
        self._job = (token, progress, on_done, on_cancel)
        self.dialog = self._make_dialog(title, text)
        _QUIET.enter()
        threading.Thread(target=self._run, args=(token, progress, work), daemon=True, name="background-read").start()

    def cancel(self) -> None:
        """Cancel the running job (what the dialog's Cancel button does): nothing of its result is used."""
        job = self._job
        if job is None:
            return
        progress, on_cancel = job[1], job[3]
        progress._cancel_now()
        self._end(on_cancel)

    def wait(self) -> None:
        """Process events until the running job ended (the window keeps answering; for scripts and tests)."""
        if self._job is None:
            return
        loop = QtCore.QEventLoop()
        self.ended.connect(loop.quit)
        try:
            if self._job is not None:
                loop.exec()
        finally:
            self.ended.disconnect(loop.quit)

    # -- the worker thread -----------------------------------------------------------
    def _run(self, token: int, progress: Progress, work) -> None:
        value = error = None
        try:
            try:
                value = progress._run(work)
            except Cancelled:
                return
            except Exception as exc:  # noqa: BLE001 - handed to the GUI thread, which says what it was
                error = exc
            self._emit(self._finished, token, value, error)
        except Cancelled:  # the cancel landed while handing over: the job is over for the window anyway
            pass
        finally:
            _QUIET.leave()

    @staticmethod
    def _emit(signal, *args) -> None:
        try:
            signal.emit(*args)
        except RuntimeError:  # the window went away while the file was read
            pass

    # -- the GUI thread --------------------------------------------------------------
    def _make_dialog(self, title: str, text: str) -> QtWidgets.QProgressDialog:
        dialog = QtWidgets.QProgressDialog(text, "Cancel", 0, 0, self.window)
        dialog.setObjectName("readProgressDialog")
        dialog.setWindowTitle(title)
        dialog.setWindowModality(QtCore.Qt.WindowModality.WindowModal)
        dialog.setAutoClose(False)
        dialog.setAutoReset(False)
        dialog.setMinimumDuration(self.minimum_duration_ms)
        dialog.canceled.connect(self.cancel)
        dialog.setValue(0)  # starts the clock of minimumDuration
        return dialog

    @QtCore.Slot(int, str, int, int)
    def _on_report(self, token: int, text: str, done: int, total: int) -> None:
        if self._job is None or self._job[0] != token or self.dialog is None:
            return
        dialog = self.dialog
        dialog.setLabelText(text)
        if dialog.maximum() != max(total, 0):
            dialog.setMaximum(max(total, 0))  # 0: a busy indicator
        if 0 < done <= total:  # never the minimum again: that would restart the clock of minimumDuration
            dialog.setValue(done)

    @QtCore.Slot(int, object, object)
    def _on_finished(self, token: int, value, error) -> None:
        job = self._job
        if job is None or job[0] != token:
            return  # a cancelled job's late result
        self._end(lambda: job[2](value, error))

    def _end(self, then=None) -> None:
        """Close the job's dialog, run ``then`` (the caller's result or cancel handler), emit ``ended``."""
        self._job = None
        dialog, self.dialog = self.dialog, None
        if dialog is not None:
            dialog.canceled.disconnect(self.cancel)
            dialog.hide()
            dialog.deleteLater()
        try:
            if then is not None:
                then()
        finally:
            self.ended.emit()
