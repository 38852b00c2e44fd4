"""A read-only text box that repaints from a pixmap while nothing it shows changed.

The side menu's knot vector is long text (rows of six knots past 16): Qt walks
its layout at every paint (about 0.4 ms for 1000 knots, measured when it was
one paragraph), and a drag repaints it at every move although a vector of more
than 120 knots only follows on release.
:class:`CachedPlainText` keeps the last paint of its viewport in a pixmap and
blits it while the text, the scroll position, the size, the selection and the
look are the same; with the focus (a cursor or a selection being made) it
paints as Qt does. A new state is painted as Qt does; once a second paint finds
the same state, the pixmap is made from it in the event loop (Qt cannot render
a widget from inside its own paint), so a text that changes at every move costs
no more than before.
"""

from __future__ import annotations

from PySide6 import QtCore, QtGui, QtWidgets

__all__ = ["CachedPlainText"]


class CachedPlainText(QtWidgets.QPlainTextEdit):
    """A ``QPlainTextEdit`` whose viewport paints reuse the last one while its state is the same."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self._cache: tuple | None = None  # (state, pixmap)
        self._rendering = False
        self._painted = None  # the state of the last paint that Qt did
        self._timer = QtCore.QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(0)
        self._timer.timeout.connect(self._make_cache)
        self.document().setUndoRedoEnabled(False)  # shown text, never typed: no history to keep

    def replace_text(self, text: str) -> None:
        """Show ``text`` instead, as one edit of the whole document: the same blocks and scroll range as
        ``setPlainText`` gives, about half its cost (it lays the text out from an empty document), and the
        scroll position kept, so the rows that a user scrolled to stay in view while the text changes."""
        if text == self.toPlainText():
            return
        cursor = QtGui.QTextCursor(self.document())
        cursor.beginEditBlock()
        cursor.select(QtGui.QTextCursor.SelectionType.Document)
        cursor.insertText(text)
        cursor.endEditBlock()

    def _state(self) -> tuple:
        viewport = self.viewport()
        cursor = self.textCursor()
        return (
            self.document().revision(),
            self.document().characterCount(),
            self.horizontalScrollBar().value(),
            self.verticalScrollBar().value(),
            viewport.width(),
            viewport.height(),
            viewport.devicePixelRatioF(),
            self.isEnabled(),
            self.isActiveWindow(),
            self.palette().cacheKey(),
            self.font().key(),
            cursor.selectionStart(),
            cursor.selectionEnd(),
        )

    def paintEvent(self, event) -> None:
        if self._rendering or self.hasFocus():
            super().paintEvent(event)
            return
        state = self._state()
        if self._cache is not None and self._cache[0] == state:
            painter = QtGui.QPainter(self.viewport())
            painter.drawPixmap(0, 0, self._cache[1])
            painter.end()
            return
        super().paintEvent(event)
        if state == self._painted:  # the same state painted twice: worth a pixmap
            self._timer.start()
        self._painted = state

    def _make_cache(self) -> None:
        state = self._state()
        if state != self._painted or self.hasFocus() or not self.isVisible():
            return
        viewport = self.viewport()
        dpr = viewport.devicePixelRatioF()
        pixmap = QtGui.QPixmap(max(1, round(viewport.width() * dpr)), max(1, round(viewport.height() * dpr)))
        pixmap.setDevicePixelRatio(dpr)
        self._rendering = True
        try:
            viewport.render(pixmap)
        finally:
            self._rendering = False
        self._cache = (state, pixmap)
