"""File ▸ Export ▸ TikZ… and Construction frames…: figures for a lecture.

:class:`FigureExports` fills its part of the Export submenu (``export_tikz_action``,
``export_frames_action``) and writes with :mod:`bspline_editor.io.tikz` and
:mod:`bspline_editor.io.construction_frames`; the frames go out as numbered SVG files
or as one PDF with a page a frame (``QPdfWriter``, each frame's SVG drawn by
``QSvgRenderer``, written atomically). It receives what it uses: the File menu's
host (:class:`.host.FileHost`: the document, the save dialog, the messages) and
the parameter cursor's ``t``. The questions go through hooks that tests replace:
``ask_save_path`` (the host's) and :meth:`FigureExports.ask_frames`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

from PySide6 import QtCore, QtGui, QtSvg, QtWidgets

from ...io import files
from ...io.construction_frames import CONSTRUCTIONS, construction_frames, export_frames
from ...io.erbs_export import entry_bspline, with_blend
from ...io.tikz import export_tikz
from ..widgets.boxes import ok_cancel_buttons
from ..widgets.menus import add_action
from ..widgets.number_box import NumberBox
from .host import FileHost

__all__ = ["FRAMES_FILTER", "FigureExports", "FramesDialog", "TIKZ_FILTER", "frames_pdf"]

TIKZ_FILTER = "LaTeX with TikZ (*.tex);;All files (*)"
FRAMES_FILTER = "SVG files, one a frame (*.svg);;PDF, one page a frame (*.pdf)"


def frames_pdf(svgs: list[str]) -> bytes:
    """A PDF with one page a frame, each page the size of its SVG (in millimetres)."""
    buffer = QtCore.QBuffer()
    buffer.open(QtCore.QIODevice.OpenModeFlag.WriteOnly)
    writer = QtGui.QPdfWriter(buffer)
    writer.setResolution(300)
    writer.setCreator("bspline-editor")
    painter = None
    for i, svg in enumerate(svgs):
        renderer = QtSvg.QSvgRenderer(QtCore.QByteArray(svg.encode("utf-8")))
        size = renderer.defaultSize()  # the SVG's width and height in mm, read by Qt as pixels at 90 dpi
        mm = QtCore.QSizeF(size.width() * 25.4 / 90, size.height() * 25.4 / 90)
        writer.setPageSize(QtGui.QPageSize(mm, QtGui.QPageSize.Unit.Millimeter))
        writer.setPageMargins(QtCore.QMarginsF(0, 0, 0, 0))
        if painter is None:
            painter = QtGui.QPainter(writer)
        elif not writer.newPage():
            raise OSError(f"cannot start page {i + 1} of the PDF")
        renderer.render(painter, QtCore.QRectF(0, 0, writer.width(), writer.height()))
    if painter is not None:
        painter.end()
    return bytes(buffer.data())


class FramesDialog(QtWidgets.QDialog):
    """Which construction, and at which ``t`` (de Boor's and the knot insertion's)."""

    def __init__(self, parent, t: float, domain: tuple[float, float]):
        super().__init__(parent)
        self.setWindowTitle("Export construction frames")
        self.construction = QtWidgets.QComboBox(objectName="framesConstruction")
        self.construction.addItems(list(CONSTRUCTIONS))
        self.t_box = NumberBox()
        self.t_box.setObjectName("framesT")
        self.t_box.what = "t"
        self.t_box.setRange(*domain)
        self.t_box.setValue(t)
        self.construction.currentTextChanged.connect(lambda c: self.t_box.setEnabled(c != "degree elevation"))
        form = QtWidgets.QFormLayout(self)
        form.addRow("Construction:", self.construction)
        form.addRow("At t:", self.t_box)
        buttons = ok_cancel_buttons(self)
        form.addRow(buttons)


class FigureExports:
    """The figure exports of the Export submenu, on ``host``'s document, at the cursor's ``t``."""

    def __init__(self, host: FileHost, cursor_t: Callable[[], float]):
        self.host = host
        self.cursor_t = cursor_t
        self.last_paths: list[str] = []

    def add_to(self, menu: QtWidgets.QMenu, parent: QtWidgets.QWidget) -> None:
        """Add the two actions to the Export submenu ``menu``."""
        self.export_tikz_action = add_action(
            menu, parent, "&TikZ (LaTeX)…", self.export_tikz, (),
            "Save the curve plot and the basis plot as a LaTeX file with TikZ pictures, for slides",
        )
        self.export_frames_action = add_action(
            menu, parent, "Construction &frames…", self.export_frames, (),
            "Save one picture a step of de Boor's construction, a knot insertion or a degree elevation",
        )

    # -- hooks (replace in tests and scripts) -------------------------------
    def ask_frames(self) -> tuple[str, float] | None:
        """The construction and its ``t``, asked for (``None``: cancelled)."""
        curve = self.host.document.curve
        dialog = FramesDialog(self.host.window, self.cursor_t(), curve.domain)
        if dialog.exec() != QtWidgets.QDialog.DialogCode.Accepted:
            return None
        return dialog.construction.currentText(), dialog.t_box.value()

    # -- actions ------------------------------------------------------------
    def _finish_gesture(self) -> None:
        document = self.host.document
        if document.in_gesture:
            document.end_gesture()

    def export_tikz(self, path: str | None = None) -> bool:
        """Save the curve plot and the basis plot as LaTeX with TikZ; False if cancelled or it failed."""
        path = self.host.export_path("Export TikZ", ".tex", TIKZ_FILTER, path)
        if not path:
            return False
        self._finish_gesture()
        try:
            drawing = self.host.document.drawing
            curve, blend = entry_bspline(drawing.entry)  # a blending spline: its cubic B-spline
            others = [(entry_bspline(e)[0], i) for i, e in enumerate(drawing.curves) if e.visible and i != drawing.active]
            result = with_blend(export_tikz(curve, path, others=others), blend)
        except (OSError, ValueError) as exc:
            self.host.show_error("Cannot export TikZ", f"{path}: {exc}")
            return False
        self.last_paths = [path]
        self.host.show_status(f"Exported {result.summary()} to {path}")
        return True

    def export_frames(self, path: str | None = None, construction: str | None = None, t: float | None = None) -> bool:
        """Save the frames of ``construction`` at ``t`` (asked for when ``None``) as numbered SVGs or one PDF.

        ``path`` ``frames.svg`` writes ``frames-01.svg``, ``frames-02.svg``, …; ``frames.pdf`` one PDF."""
        if construction is None:
            asked = self.ask_frames()
            if asked is None:
                return False
            construction, t = asked
        path = self.host.export_path("Export construction frames", ".svg", FRAMES_FILTER, path)
        if not path:
            return False
        self._finish_gesture()
        curve = self.host.document.curve
        target = Path(path)
        try:
            if target.suffix.lower() == ".pdf":
                frames = construction_frames(curve, construction, t)
                files.write_atomic(path, frames_pdf([f.svg for f in frames]))
                written = [path]
                what = f"{len(frames)} frames of the {construction} as one PDF"
            else:
                written = export_frames(curve, target.parent, construction, t, stem=target.stem)
                what = f"{len(written)} frames of the {construction}"
        except (OSError, ValueError) as exc:
            self.host.show_error("Cannot export construction frames", f"{path}: {exc}")
            return False
        self.last_paths = written
        self.host.show_status(f"Exported {what} to {written[0]}" + (f" .. {Path(written[-1]).name}" if len(written) > 1 else ""))
        return True
