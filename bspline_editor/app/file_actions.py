"""The File menu: New, Open..., Open Recent, Save, Save As..., Export image...,
Export curve points..., Quit; the window title with ``*`` while there are unsaved
changes; the Save / Discard / Cancel question before work would be lost.

Every question to the user goes through a small hook method (``ask_save_changes``,
``ask_open_path``, ``ask_save_path``, ``ask_export_image``, ``show_error``), so
tests and scripts answer them by replacing the method instead of a modal loop.
Files are read and written by :mod:`bspline_editor.io`; a file that fails to load
shows its :class:`~bspline_editor.io.DocumentError` and leaves the document as it was.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from PySide6 import QtCore, QtGui, QtWidgets

from .. import examples, io
from ..core import Curve
from .menu_actions import add_action

__all__ = [
    "FileActions",
    "ExportImageRequest",
    "RECENT_KEY",
    "RECENT_LIMIT",
    "add_recent",
    "title_for",
    "with_document_extension",
    "export_image",
]

APP_TITLE = "B-spline editor"
RECENT_KEY = "recentFiles"
RECENT_LIMIT = 8
DOCUMENT_FILTER = f"B-spline documents (*{io.EXTENSION});;JSON files (*.json);;All files (*)"
IMAGE_FILTER = "PNG image (*.png);;SVG image (*.svg)"
CSV_FILTER = "CSV files (*.csv);;All files (*)"
#: What ``export_image`` can draw: the basis plot above the curve plot, or one of them.
IMAGE_PARTS = ("both", "basis", "curve")


# --------------------------------------------------------------------------
# pure helpers
# --------------------------------------------------------------------------
def title_for(path: str | None) -> str:
    """The window title with Qt's ``[*]`` placeholder: ``"name.bspline.json[*] — B-spline editor"``.

    Qt shows ``*`` in place of ``[*]`` while the window is modified, nothing otherwise.
    """
    name = os.path.basename(path) if path else "Untitled"
    return f"{name}[*] — {APP_TITLE}"


def with_document_extension(path: str) -> str:
    """``path`` with ``.bspline.json`` appended unless it already ends in ``.json``."""
    return path if path.lower().endswith(".json") else path + io.EXTENSION


def add_recent(recent: list[str], path: str, limit: int = RECENT_LIMIT) -> list[str]:
    """The recent-files list with ``path`` (absolute) first, without duplicates, at most ``limit`` long."""
    path = os.path.abspath(path)
    return ([path] + [p for p in recent if os.path.abspath(p) != path])[:limit]


@dataclass(frozen=True)
class ExportImageRequest:
    """What to export: ``part`` in ``IMAGE_PARTS``, ``size`` ``(width, height)`` in pixels (PNG)."""

    part: str = "both"
    size: tuple[int, int] = (1600, 1200)


# --------------------------------------------------------------------------
# image export (scene rendering: vector for SVG, any size for PNG)
# --------------------------------------------------------------------------
def _plot_widgets(window, part: str):
    if part not in IMAGE_PARTS:
        raise ValueError(f"part must be one of {', '.join(IMAGE_PARTS)}, got {part!r}")
    return {"both": [window.basis_plot, window.curve_plot], "basis": [window.basis_plot], "curve": [window.curve_plot]}[
        part
    ]


def _natural_size(widgets) -> tuple[int, int]:
    """Width and height of the widgets stacked as on screen."""
    return max(w.viewport().width() for w in widgets), sum(w.viewport().height() for w in widgets)


def _paint_plots(painter: QtGui.QPainter, widgets, width: int, height: int) -> None:
    """Draw the plots' scenes stacked top to bottom into ``width`` x ``height``, each keeping its aspect."""
    natural_w, natural_h = _natural_size(widgets)
    scale = min(width / natural_w, height / natural_h)
    x0 = (width - natural_w * scale) / 2
    y = (height - natural_h * scale) / 2
    for widget in widgets:
        vp = widget.viewport()
        source = widget.mapToScene(vp.rect()).boundingRect()
        target = QtCore.QRectF(x0, y, vp.width() * scale, vp.height() * scale)
        widget.scene().render(painter, target, source, QtCore.Qt.AspectRatioMode.IgnoreAspectRatio)
        y += vp.height() * scale


def export_image(window, path: str, part: str = "both", size: tuple[int, int] | None = None) -> None:
    """Write the plots ``part`` of ``window`` to ``path``: SVG (vector) if it ends in ``.svg``, else PNG.

    ``size`` is the image size in pixels (default: as on screen); the plots keep
    their aspect inside it on white. Raises ``OSError`` when the file cannot be
    written and ``ValueError`` for a bad ``part`` or ``size``.
    """
    widgets = _plot_widgets(window, part)
    width, height = size if size is not None else _natural_size(widgets)
    if not (isinstance(width, int) and isinstance(height, int) and 16 <= width <= 20000 and 16 <= height <= 20000):
        raise ValueError(f"image size must be two integers between 16 and 20000 pixels, got {size!r}")
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise OSError(f"cannot write {path!r}: the folder {folder!r} does not exist")
    if path.lower().endswith(".svg"):
        from PySide6 import QtSvg

        generator = QtSvg.QSvgGenerator()
        generator.setFileName(path)
        generator.setSize(QtCore.QSize(width, height))
        generator.setViewBox(QtCore.QRect(0, 0, width, height))
        generator.setTitle("B-spline editor export")
        generator.setResolution(round(widgets[0].logicalDpiX()))  # as on screen: fonts and markers keep their size
        painter = QtGui.QPainter(generator)
        painter.fillRect(QtCore.QRectF(0, 0, width, height), QtGui.QColor("white"))
        _paint_plots(painter, widgets, width, height)
        painter.end()
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            raise OSError(f"cannot write {path!r}: Qt could not write the SVG")
        return
    image = QtGui.QImage(width, height, QtGui.QImage.Format.Format_ARGB32)
    image.fill(QtGui.QColor("white"))
    painter = QtGui.QPainter(image)
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, True)
    painter.setRenderHint(QtGui.QPainter.RenderHint.TextAntialiasing, True)
    _paint_plots(painter, widgets, width, height)
    painter.end()
    if not image.save(path, "PNG"):
        raise OSError(f"cannot write {path!r}: Qt could not save the PNG")


class ExportImageDialog(QtWidgets.QDialog):
    """Which plots to export and the PNG size (the height follows the plots' aspect unless edited)."""

    def __init__(self, window, parent=None):
        super().__init__(parent)
        self.setWindowTitle("Export image")
        self._window = window
        form = QtWidgets.QFormLayout(self)
        self.part_combo = QtWidgets.QComboBox()
        for part, text in (("both", "Both plots"), ("basis", "Basis functions"), ("curve", "Curve")):
            self.part_combo.addItem(text, part)
        form.addRow("Plots", self.part_combo)
        self.width_spin = QtWidgets.QSpinBox()
        self.height_spin = QtWidgets.QSpinBox()
        for spin in (self.width_spin, self.height_spin):
            spin.setRange(16, 20000)
            spin.setSuffix(" px")
        form.addRow("PNG width", self.width_spin)
        form.addRow("PNG height", self.height_spin)
        form.addRow(QtWidgets.QLabel("SVG files are vector images; their size only sets the proportions."))
        buttons = QtWidgets.QDialogButtonBox(
            QtWidgets.QDialogButtonBox.StandardButton.Ok | QtWidgets.QDialogButtonBox.StandardButton.Cancel
        )
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)
        self.part_combo.currentIndexChanged.connect(self._part_changed)
        self.width_spin.valueChanged.connect(self._width_changed)
        self._part_changed()

    def _aspect(self) -> float:
        w, h = _natural_size(_plot_widgets(self._window, self.part_combo.currentData()))
        return h / max(w, 1)

    def _part_changed(self, *args) -> None:
        self.width_spin.setValue(2 * _natural_size(_plot_widgets(self._window, self.part_combo.currentData()))[0])
        self._width_changed(self.width_spin.value())

    def _width_changed(self, value: int) -> None:
        self.height_spin.setValue(max(16, round(value * self._aspect())))

    def request(self) -> ExportImageRequest:
        return ExportImageRequest(self.part_combo.currentData(), (self.width_spin.value(), self.height_spin.value()))


# --------------------------------------------------------------------------
# the File menu
# --------------------------------------------------------------------------
def default_settings() -> QtCore.QSettings:
    """Where the recent-files list lives: the user's ``bspline-editor`` settings (tests replace this)."""
    return QtCore.QSettings("bspline-editor", "bspline-editor")


def _standard_shortcuts(key: QtGui.QKeySequence.StandardKey, fallback: str | None = None) -> list:
    keys = QtGui.QKeySequence.keyBindings(key)
    return keys if keys or fallback is None else [QtGui.QKeySequence(fallback)]


class FileActions(QtCore.QObject):
    """The File menu of ``window`` (a :class:`MainWindow`) and the title that follows its document.

    ``closing(clean)`` is emitted when the window closes; ``clean`` is True when
    nothing unsaved is lost without the user's say (saved, unmodified, or the
    user chose Discard), False for a close by code with unsaved changes (the
    autosave keeps its recovery file then).
    """

    closing = QtCore.Signal(bool)
    #: Emitted with the path after a document was opened or saved.
    fileChanged = QtCore.Signal(str)

    def __init__(self, window, settings: QtCore.QSettings | None = None):
        super().__init__(window)
        self.window = window
        self.document = window.document
        self.settings = settings if settings is not None else default_settings()
        self._close_confirmed = False
        self._last_folder = ""
        menu = window.file_menu
        menu.setToolTipsVisible(True)
        S = QtGui.QKeySequence.StandardKey

        def action(text, slot, shortcuts=(), tip=""):
            return add_action(menu, window, text, slot, shortcuts, tip)

        self.new_action = action("&New", self.new, _standard_shortcuts(S.New, "Ctrl+N"), "Start a new curve (the page's example)")
        self.open_action = action("&Open…", self.open, _standard_shortcuts(S.Open, "Ctrl+O"), "Open a .bspline.json document")
        self.recent_menu = menu.addMenu("Open &Recent")
        self.recent_menu.setObjectName("recentMenu")
        self.recent_menu.aboutToShow.connect(self._fill_recent_menu)
        menu.addSeparator()
        self.save_action = action("&Save", self.save, _standard_shortcuts(S.Save, "Ctrl+S"), "Save the document")
        self.save_as_action = action(
            "Save &As…", self.save_as, _standard_shortcuts(S.SaveAs, "Ctrl+Shift+S"), "Save the document under a new name"
        )
        menu.addSeparator()
        self.export_image_action = action(
            "Export &image…", self.export_image, ["Ctrl+E"], "Save the plots as a PNG (any size) or SVG image"
        )
        self.export_points_action = action(
            "Export curve &points…", self.export_points, ["Ctrl+Shift+E"], "Save sampled points t, x, y of the curve as CSV"
        )
        menu.addSeparator()
        self.quit_action = action("&Quit", self.quit, _standard_shortcuts(S.Quit, "Ctrl+Q"), "Close the editor")
        self.quit_action.setMenuRole(QtGui.QAction.MenuRole.QuitRole)
        self._fill_recent_menu()
        self.document.subscribe(self._on_change)
        self._update_title()

    # -- hooks (replace in tests and scripts) -------------------------------
    def ask_save_changes(self, doing: str) -> str:
        """Ask before unsaved changes would be lost by ``doing``: ``"save"``, ``"discard"`` or ``"cancel"``."""
        box = QtWidgets.QMessageBox(self.window)
        box.setIcon(QtWidgets.QMessageBox.Icon.Warning)
        box.setWindowTitle(APP_TITLE)
        box.setText(f"{self._name()} has unsaved changes.")
        box.setInformativeText(f"Save them before {doing}?")
        B = QtWidgets.QMessageBox.StandardButton
        box.setStandardButtons(B.Save | B.Discard | B.Cancel)
        box.setDefaultButton(B.Save)
        answer = box.exec()
        return {B.Save: "save", B.Discard: "discard"}.get(B(answer), "cancel")

    def ask_open_path(self) -> str | None:
        path, _ = QtWidgets.QFileDialog.getOpenFileName(self.window, "Open document", self._folder(), DOCUMENT_FILTER)
        return path or None

    def ask_save_path(self, caption: str, suggested: str, filters: str) -> str | None:
        path, _ = QtWidgets.QFileDialog.getSaveFileName(self.window, caption, suggested, filters)
        return path or None

    def ask_export_image(self) -> ExportImageRequest | None:
        dialog = ExportImageDialog(self.window, self.window)
        return dialog.request() if dialog.exec() == QtWidgets.QDialog.DialogCode.Accepted else None

    def show_error(self, title: str, message: str) -> None:
        QtWidgets.QMessageBox.warning(self.window, title, message)

    def show_status(self, message: str) -> None:
        self.window.statusBar().showMessage(message, 8000)

    # -- state --------------------------------------------------------------
    def _name(self) -> str:
        path = self.document.path
        return os.path.basename(path) if path else "Untitled"

    def _folder(self) -> str:
        if self.document.path:
            return os.path.dirname(self.document.path)
        return self._last_folder or QtCore.QStandardPaths.writableLocation(
            QtCore.QStandardPaths.StandardLocation.DocumentsLocation
        )

    def _suggested(self, extension: str) -> str:
        stem = self._name()
        if stem.endswith(io.EXTENSION):
            stem = stem[: -len(io.EXTENSION)]
        elif stem == "Untitled":
            stem = "untitled"
        return os.path.join(self._folder(), stem + extension)

    def _on_change(self, change) -> None:
        if change.kind in ("replace", "saved", "edit", "undo", "redo"):
            self._update_title()
        elif not self.window.isWindowModified():  # the first preview of a drag: the `*` appears at once
            self._update_title()

    def _update_title(self) -> None:
        self.window.setWindowTitle(title_for(self.document.path))
        self.window.setWindowModified(self.document.modified)

    def recent_files(self) -> list[str]:
        value = self.settings.value(RECENT_KEY, [], type=list)
        return [str(p) for p in value if p]

    def _remember(self, path: str) -> None:
        self.settings.setValue(RECENT_KEY, add_recent(self.recent_files(), path))
        self.settings.sync()
        self._last_folder = os.path.dirname(os.path.abspath(path))
        self._fill_recent_menu()

    def _forget(self, path: str) -> None:
        path = os.path.abspath(path)
        self.settings.setValue(RECENT_KEY, [p for p in self.recent_files() if os.path.abspath(p) != path])
        self.settings.sync()
        self._fill_recent_menu()

    def clear_recent(self) -> None:
        self.settings.setValue(RECENT_KEY, [])
        self.settings.sync()
        self._fill_recent_menu()

    def _fill_recent_menu(self) -> None:
        menu = self.recent_menu
        menu.clear()
        recent = self.recent_files()
        for i, path in enumerate(recent):
            label = f"&{i + 1} {os.path.basename(path)}" if i < 9 else os.path.basename(path)
            act = menu.addAction(label)
            act.setData(path)
            act.setToolTip(path)
            act.triggered.connect(lambda checked=False, p=path: self.open(p))
        if recent:
            menu.addSeparator()
        clear = menu.addAction("Clear list", self.clear_recent)
        clear.setEnabled(bool(recent))
        menu.setEnabled(True)

    # -- unsaved changes ----------------------------------------------------
    def may_discard_changes(self, doing: str) -> bool:
        """True when the current work may be replaced: nothing unsaved, saved now, or the user chose Discard."""
        if not self.document.modified:
            return True
        answer = self.ask_save_changes(doing)
        if answer == "save":
            return self.save()
        return answer == "discard"

    # -- actions ------------------------------------------------------------
    def new(self, curve: Curve | None = None) -> bool:
        """Start a new untitled document (the page's example curve unless ``curve`` is given)."""
        if not self.may_discard_changes("starting a new curve"):
            return False
        self.document.replace(curve if curve is not None else examples.figure_6_7(), None)
        self.show_status("New curve")
        return True

    def open(self, path: str | None = None) -> bool:
        """Open the document at ``path`` (asked for when ``None``); False if cancelled or it could not be read."""
        if not self.may_discard_changes("opening another document"):
            return False
        if path is None:
            path = self.ask_open_path()
            if not path:
                return False
        return self.load(path)

    def load(self, path: str) -> bool:
        """Read ``path`` into the window without asking about unsaved changes; on failure show the error."""
        try:
            curve = io.load(path)
        except io.DocumentError as exc:
            self.show_error("Cannot open document", str(exc))
            if not os.path.exists(path):
                self._forget(path)
            return False
        path = os.path.abspath(path)
        self.document.replace(curve, path)
        self._remember(path)
        self.show_status(f"Opened {path}")
        self.fileChanged.emit(path)
        return True

    def save(self) -> bool:
        """Save to the document's file (Save As... if it has none); False if cancelled or it failed."""
        if not self.document.path:
            return self.save_as()
        return self._write(self.document.path)

    def save_as(self, path: str | None = None) -> bool:
        """Save under a new name (asked for when ``None``)."""
        if path is None:
            path = self.ask_save_path("Save document as", self._suggested(io.EXTENSION), DOCUMENT_FILTER)
            if not path:
                return False
            path = with_document_extension(path)
        return self._write(path)

    def _write(self, path: str) -> bool:
        if self.document.in_gesture:
            self.document.end_gesture()
        curve = self.document.curve
        try:
            io.save(curve, path)
        except (OSError, ValueError) as exc:
            self.show_error("Cannot save document", f"{path}: {exc}")
            return False
        path = os.path.abspath(path)
        if self.document.curve == curve:
            self.document.mark_saved(path)
        self._remember(path)
        self.show_status(f"Saved {path}")
        self.fileChanged.emit(path)
        return True

    def export_image(self, path: str | None = None, part: str = "both", size: tuple[int, int] | None = None) -> bool:
        """Export the plots as PNG or SVG; with no ``path`` ask what, how big and where."""
        if path is None:
            request = self.ask_export_image()
            if request is None:
                return False
            path = self.ask_save_path("Export image", self._suggested(".png"), IMAGE_FILTER)
            if not path:
                return False
            if not path.lower().endswith((".png", ".svg")):
                path += ".png"
            part, size = request.part, request.size
        try:
            export_image(self.window, path, part, size)
        except (OSError, ValueError) as exc:
            self.show_error("Cannot export image", str(exc))
            return False
        self.show_status(f"Exported {path}")
        return True

    def export_points(self, path: str | None = None, samples_per_span: int = 32) -> bool:
        """Export sampled curve points ``t, x, y`` as CSV."""
        if path is None:
            path = self.ask_save_path("Export curve points", self._suggested(".csv"), CSV_FILTER)
            if not path:
                return False
            if not Path(path).suffix:
                path += ".csv"
        try:
            io.export_points_csv(self.document.curve, path, samples_per_span=samples_per_span)
        except (OSError, ValueError) as exc:
            self.show_error("Cannot export points", f"{path}: {exc}")
            return False
        self.show_status(f"Exported curve points to {path}")
        return True

    def quit(self) -> bool:
        """Close the window after asking about unsaved changes (the application ends with its last window)."""
        if not self.may_discard_changes("quitting"):
            return False
        self._close_confirmed = True
        closed = self.window.close()
        self._close_confirmed = False
        return closed

    # -- the window's closeEvent --------------------------------------------
    def handle_close(self, event: QtGui.QCloseEvent) -> None:
        """Decide a close of the window: ask first when the user closed it (title bar, system) with unsaved work.

        A close by code (``window.close()`` from a script or a test) is the
        caller's decision and is not asked about; unsaved work then stays in the
        autosave's recovery file (``closing(False)``).
        """
        if self._close_confirmed:
            clean = True
        elif event.spontaneous():
            if not self.may_discard_changes("closing"):
                event.ignore()
                return
            clean = True
        else:
            clean = not self.document.modified
        event.accept()
        self.closing.emit(clean)
