"""Answering a modal dialog that a call opens and waits for (``box.exec()``): ``when_shown(kind, answer)`` before
the call, then the call.

The dialog is looked for among the visible top-level widgets, not as the application's
``activeModalWidget()``: another modal widget shown on top (the bug this once hid: a stray progress dialog)
would otherwise be waited behind for ever, and CI would hang instead of failing. After ``timeout_s`` the look
gives up, closes every visible dialog (so the call returns) and the test fails with what it saw.
"""

from __future__ import annotations

import time

from PySide6 import QtCore, QtWidgets


def visible_dialogs(kind=QtWidgets.QDialog) -> list:
    return [w for w in QtWidgets.QApplication.topLevelWidgets() if isinstance(w, kind) and w.isVisible()]


class when_shown:
    """Once a visible top-level ``kind`` dialog is there and ``ready(dialog)`` holds, ``answer(dialog)`` (which
    closes it); checked every 10 ms. ``answered`` tells whether it happened; :meth:`check` fails the test if the
    dialog never came (and names the dialogs seen instead)."""

    def __init__(self, kind, answer, ready=lambda dialog: True, timeout_s: float = 60.0):
        self.kind, self.answer, self.ready = kind, answer, ready
        self.deadline = time.monotonic() + timeout_s
        self.answered = False
        self.gave_up: list[str] | None = None
        self.error: BaseException | None = None
        QtCore.QTimer.singleShot(0, self._look)

    def _look(self) -> None:
        found = visible_dialogs(self.kind)
        if found and self.ready(found[-1]):
            self.answered = True
            dialog = found[-1]
            try:
                self.answer(dialog)
            except BaseException as exc:  # the call still waits on the dialog: close it, so the test fails, not hangs
                self.error = exc
                if dialog.isVisible():
                    dialog.reject() if hasattr(dialog, "reject") else dialog.close()
                raise
            return
        if time.monotonic() > self.deadline:
            others = visible_dialogs()
            self.gave_up = [f"{type(w).__name__} {w.objectName()!r} {w.windowTitle()!r}" for w in others]
            for w in others:
                w.reject() if hasattr(w, "reject") else w.close()
            return
        QtCore.QTimer.singleShot(10, self._look)

    def check(self) -> None:
        if self.error is not None:
            raise AssertionError(f"answering the {self.kind.__name__} failed: {self.error!r}") from self.error
        assert self.gave_up is None, f"no {self.kind.__name__} was shown; visible dialogs: {self.gave_up}"
        assert self.answered
