"""Nothing lost: while there are unsaved changes the document is written every
30 seconds to a recovery file; after a crash the next start offers to restore it;
a clean exit (or saving) removes it.

Each running editor has its own recovery file ``recovery-<id>.bspline.json``
(written with :func:`bspline_editor.io.save`, so atomically), a small
``recovery-<id>.json`` naming the document it belongs to, and a ``QLockFile``
``recovery-<id>.lock`` held while the editor runs. A recovery file whose lock is
free (its editor is gone) is an orphan of a crash, and offered at the next start.
The folder is ``QStandardPaths.AppDataLocation`` unless given; the interval and
the question (:meth:`Autosave.ask_restore`) are injectable for tests.
"""

from __future__ import annotations

import json
import os
import tempfile
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

from PySide6 import QtCore, QtWidgets

from ... import io
from ...editing.limits import load_editable

__all__ = ["Autosave", "Recovery", "default_folder", "INTERVAL_MS"]

INTERVAL_MS = 30_000
PREFIX = "recovery-"


def default_folder() -> Path:
    """``<AppDataLocation>/recovery`` (e.g. ``~/.local/share/bspline-editor/bspline-editor/recovery``)."""
    base = QtCore.QStandardPaths.writableLocation(QtCore.QStandardPaths.StandardLocation.AppDataLocation)
    return Path(base or tempfile.gettempdir()) / "recovery"


def _write_json_atomic(path: Path, data: dict) -> None:
    io.write_atomic(path, json.dumps(data))


def _unlink(path: Path) -> None:
    try:
        path.unlink()
    except FileNotFoundError:
        pass


@dataclass
class Recovery:
    """An orphaned recovery file: ``path`` (the curve), ``document`` (the file it belongs to, or None), ``saved_at``."""

    path: Path
    meta_path: Path
    lock: QtCore.QLockFile
    document: str | None
    saved_at: float

    def discard(self) -> None:
        """Delete the recovery file, its description and its lock."""
        _unlink(self.path)
        _unlink(self.meta_path)
        self.lock.unlock()
        _unlink(Path(self.lock.fileName()))


class Autosave(QtCore.QObject):
    """Autosave of ``document``.

    ``files`` (the window's :class:`~.file_actions.FileActions`) supplies what
    autosave needs of the rest of the editor: its ``closing(clean)`` signal, the
    question about unsaved changes before a restore (``may_discard_changes``),
    ``show_error`` and ``show_status``. ``parent`` is the widget its own
    question is shown over. ``written(path)`` is emitted after each recovery write.
    """

    written = QtCore.Signal(str)

    def __init__(self, document, files, parent: QtWidgets.QWidget | None = None, folder=None, interval_ms: int = INTERVAL_MS):
        super().__init__(parent)
        self.parent_widget = parent
        self.document = document
        self.files = files
        self.folder = Path(folder) if folder is not None else default_folder()
        self.folder.mkdir(parents=True, exist_ok=True)
        token = f"{os.getpid()}-{uuid.uuid4().hex[:8]}"
        self.recovery_path = self.folder / f"{PREFIX}{token}{io.EXTENSION}"
        self.meta_path = self.folder / f"{PREFIX}{token}.json"
        self.lock = QtCore.QLockFile(str(self.folder / f"{PREFIX}{token}.lock"))
        self.lock.setStaleLockTime(0)  # stale only when its process is gone, however old
        self.lock.tryLock(0)
        self._written = None
        self.timer = QtCore.QTimer(self)
        self.timer.setInterval(int(interval_ms))
        self.timer.timeout.connect(self.write_now)
        self.document.subscribe(self._on_change)
        files.closing.connect(self._window_closing)
        if self.document.modified:
            self.timer.start()

    # -- hooks --------------------------------------------------------------
    def ask_restore(self, recovery: Recovery) -> bool:
        """Ask whether to restore ``recovery`` (True) or throw it away (False)."""
        when = time.strftime("%Y-%m-%d %H:%M", time.localtime(recovery.saved_at))
        name = os.path.basename(recovery.document) if recovery.document else "an untitled curve"
        box = QtWidgets.QMessageBox(self.parent_widget)
        box.setIcon(QtWidgets.QMessageBox.Icon.Question)
        box.setWindowTitle("Recover unsaved work")
        box.setText(f"The editor did not close properly. Unsaved changes to {name} were autosaved at {when}.")
        box.setInformativeText("Restore them? (Discard deletes the autosaved copy.)")
        B = QtWidgets.QMessageBox.StandardButton
        restore = box.addButton("Restore", QtWidgets.QMessageBox.ButtonRole.AcceptRole)
        box.addButton(B.Discard)
        box.setDefaultButton(restore)
        box.exec()
        return box.clickedButton() is restore

    def show_status(self, message: str) -> None:
        self.files.show_status(message)

    # -- writing ------------------------------------------------------------
    def _on_change(self, change) -> None:
        if change.kind == "preview":
            if not self.timer.isActive():
                self.timer.start()
            return
        if self.document.modified:
            if not self.timer.isActive():
                self.timer.start()
        else:  # saved, or replaced by a new or opened document: nothing left to recover
            self.timer.stop()
            self.remove()

    def write_now(self) -> bool:
        """Write the recovery file now if the document has unsaved changes not yet written; True if written."""
        doc = self.document
        if not doc.modified:
            self.timer.stop()
            self.remove()
            return False
        drawing = doc.drawing
        if self._written is not None and drawing == self._written:
            return False
        try:
            io.save_drawing(drawing, self.recovery_path)
            _write_json_atomic(self.meta_path, {"document": doc.path, "saved_at": time.time(), "pid": os.getpid()})
        except (OSError, ValueError) as exc:
            self.show_status(f"Autosave failed: {exc}")
            return False
        self._written = drawing
        self.written.emit(str(self.recovery_path))
        return True

    def remove(self) -> None:
        """Delete this editor's recovery file (nothing unsaved is left)."""
        _unlink(self.recovery_path)
        _unlink(self.meta_path)
        self._written = None

    def _window_closing(self, clean: bool) -> None:
        self.timer.stop()
        if clean:
            self.remove()
        else:
            self.write_now()  # closed by code with unsaved changes: keep them for the next start
        self.lock.unlock()

    # -- recovering ---------------------------------------------------------
    def orphans(self) -> list[Recovery]:
        """Recovery files of editors that are no longer running, newest first (their locks are taken)."""
        self._sweep_stale_locks()
        found = []
        for path in self.folder.glob(f"{PREFIX}*{io.EXTENSION}"):
            if path == self.recovery_path:
                continue
            stem = path.name[: -len(io.EXTENSION)]
            lock = QtCore.QLockFile(str(self.folder / f"{stem}.lock"))
            lock.setStaleLockTime(0)
            if not lock.tryLock(0):
                continue  # its editor is still running
            meta_path = self.folder / f"{stem}.json"
            document, saved_at = None, path.stat().st_mtime
            try:
                meta = json.loads(meta_path.read_text(encoding="utf-8"))
                document = meta.get("document") if isinstance(meta.get("document"), str) else None
                saved_at = float(meta.get("saved_at", saved_at))
            except (OSError, ValueError, TypeError, AttributeError):
                pass
            found.append(Recovery(path, meta_path, lock, document, saved_at))
        found.sort(key=lambda r: r.saved_at, reverse=True)
        return found

    def _sweep_stale_locks(self) -> None:
        """Remove the locks (and descriptions) that dead editors left without a recovery file."""
        for lock_path in self.folder.glob(f"{PREFIX}*.lock"):
            stem = lock_path.name[: -len(".lock")]
            if (self.folder / f"{stem}{io.EXTENSION}").exists() or lock_path == Path(self.lock.fileName()):
                continue
            lock = QtCore.QLockFile(str(lock_path))
            lock.setStaleLockTime(0)
            if lock.tryLock(0):  # its editor is gone
                lock.unlock()
                _unlink(self.folder / f"{stem}.json")

    def offer_recovery(self) -> bool:
        """Offer each orphaned recovery file; restore the one the user accepts. True if one was restored."""
        restored = False
        for recovery in self.orphans():
            if not restored and self.ask_restore(recovery):
                restored = self.restore(recovery)
            else:
                recovery.lock.unlock()
                if not restored:
                    recovery.discard()
                # after a restore, further orphans stay for the next start
        return restored

    def restore(self, recovery: Recovery) -> bool:
        """Make the recovered curve the document's, as an undoable step on top of its file.

        When the file it belongs to still opens, that file is opened first (so
        Undo shows what is on disk); otherwise the work comes back untitled (on
        top of the open curve), so that Save never writes it over another file.
        Unsaved changes of the open document are asked about first.
        """
        try:
            drawing = load_editable(recovery.path)
        except io.DocumentError as exc:
            self.files.show_error("Cannot restore autosaved work", str(exc))
            recovery.discard()
            return False
        if not self.files.may_discard_changes("restoring the autosaved work"):
            recovery.lock.unlock()  # kept for the next start
            return False
        base, path = self.document.drawing, None
        if recovery.document:
            try:
                base, path = load_editable(recovery.document), os.path.abspath(recovery.document)
            except io.DocumentError:
                pass  # the file is gone or broken: the work comes back untitled
        self.document.replace(base, path)
        self.document.apply_drawing(drawing, "Restore autosaved changes")
        if not self.document.modified:  # the file on disk already has these changes
            recovery.discard()
            return True
        self.write_now()  # our own recovery file first, then the orphan goes
        recovery.discard()
        self.show_status("Restored the autosaved changes; save them to keep them")
        return True
