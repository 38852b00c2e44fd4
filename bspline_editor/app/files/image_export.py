"""Export the plots as an image: PNG at any size, or SVG (vector), both plots or one.

The plots' scenes are rendered stacked top to bottom, each keeping its aspect,
centred on white. A plot that has no room on screen (its splitter collapsed)
has nothing to render: it is left out of "both", and asking for it alone is
refused with a message that says how to get it back. The picture is made in
memory and written by :func:`bspline_editor.io.write_atomic` (a temporary file
in the same folder, renamed when complete), so a failure such as a full disk
leaves the old file as it was, and a device or FIFO is never replaced.
"""

from __future__ import annotations

import contextlib
import os
from dataclasses import dataclass
from typing import NamedTuple

from PySide6 import QtCore, QtGui, QtWidgets

from ... import io
from ..widgets.boxes import ok_cancel_buttons

__all__ = ["ExportImageDialog", "ExportImageRequest", "IMAGE_PARTS", "Plots", "export_image", "natural_size", "png_bytes"]

#: What ``export_image`` can draw: the basis plot above the curve plot, or one of them.
IMAGE_PARTS = ("both", "basis", "curve")
_NAMES = {"basis": "the basis plot", "curve": "the curve plot", "both": "the plots"}


class Plots(NamedTuple):
    """The two plot widgets an export draws (the main window has the same two attributes)."""

    basis_plot: QtWidgets.QGraphicsView
    curve_plot: QtWidgets.QGraphicsView


@dataclass(frozen=True)
class ExportImageRequest:
    """What to export: ``part`` in ``IMAGE_PARTS``, ``size`` ``(width, height)`` in pixels (PNG)."""

    part: str = "both"
    size: tuple[int, int] = (1600, 1200)


def _plot_widgets(plots, part: str):
    if part not in IMAGE_PARTS:
        raise ValueError(f"part must be one of {', '.join(IMAGE_PARTS)}, got {part!r}")
    return {"both": [plots.basis_plot, plots.curve_plot], "basis": [plots.basis_plot], "curve": [plots.curve_plot]}[
        part
    ]


def _shown(widgets):
    """The widgets that have pixels on screen."""
    return [w for w in widgets if w.viewport().width() > 0 and w.viewport().height() > 0]


def natural_size(plots, part: str) -> tuple[int, int]:
    """Width and height of the plots of ``part`` stacked as on screen (0, 0 if none has pixels)."""
    widgets = _shown(_plot_widgets(plots, part))
    if not widgets:
        return 0, 0
    return max(w.viewport().width() for w in widgets), sum(w.viewport().height() for w in widgets)


@contextlib.contextmanager
def _uncached(scene: QtWidgets.QGraphicsScene):
    """The scene's items without their device caches for the while: a cache is a picture of the screen's
    pixels, which an SVG would get as an image and a PNG of another size from a huge or stale pixmap."""
    none = QtWidgets.QGraphicsItem.CacheMode.NoCache
    cached = [(item, item.cacheMode()) for item in scene.items() if item.cacheMode() != none]
    for item, _ in cached:
        item.setCacheMode(none)
    try:
        yield
    finally:
        for item, mode in cached:
            item.setCacheMode(mode)


def _paint_plots(painter: QtGui.QPainter, widgets, width: int, height: int) -> None:
    """Draw the plots' scenes stacked top to bottom into ``width`` x ``height``, each keeping its aspect
    (every item painted as itself, not from its device cache)."""
    natural_w = max(w.viewport().width() for w in widgets)
    natural_h = sum(w.viewport().height() for w in widgets)
    scale = min(width / natural_w, height / natural_h)
    x0 = (width - natural_w * scale) / 2
    y = (height - natural_h * scale) / 2
    for widget in widgets:
        vp = widget.viewport()
        source = widget.mapToScene(vp.rect()).boundingRect()
        target = QtCore.QRectF(x0, y, vp.width() * scale, vp.height() * scale)
        with _uncached(widget.scene()):
            widget.scene().render(painter, target, source, QtCore.Qt.AspectRatioMode.IgnoreAspectRatio)
        y += vp.height() * scale


def export_image(plots, path: str, part: str = "both", size: tuple[int, int] | None = None) -> None:
    """Write the plots ``part`` of ``plots`` (``basis_plot`` and ``curve_plot``: a :class:`Plots` or the
    main window) to ``path``: SVG (vector) if it ends in ``.svg``, else PNG.

    ``size`` is the image size in pixels (default: as on screen); the plots keep
    their aspect inside it on white. Raises ``OSError`` when the file cannot be
    written and ``ValueError`` for a bad ``part`` or ``size`` or when the plots
    asked for have no room on screen.
    """
    widgets = _shown(_plot_widgets(plots, part))
    if not widgets:
        raise ValueError(
            f"{_NAMES[part]} has no room on screen (its splitter is collapsed); "
            "drag the splitter between the plots to show it, then export again"
        )
    width, height = size if size is not None else natural_size(plots, part)
    if not (isinstance(width, int) and isinstance(height, int) and 16 <= width <= 20000 and 16 <= height <= 20000):
        raise ValueError(f"image size must be two integers between 16 and 20000 pixels, got {size!r}")
    path = os.fspath(path)
    try:
        io.output_target(path)  # a device or FIFO is refused before anything is drawn
        data = _svg_bytes(widgets, width, height) if path.lower().endswith(".svg") else _png_bytes(widgets, width, height)
        io.write_atomic(path, data)
    except OSError as exc:
        kind = type(exc) if isinstance(exc, io.WriteError) else io.WriteError
        raise kind(exc.errno, f"cannot write {path!r}: {exc}") from None


def _svg_bytes(widgets, width: int, height: int) -> bytes:
    from PySide6 import QtSvg

    buffer = QtCore.QBuffer()
    buffer.open(QtCore.QIODevice.OpenModeFlag.WriteOnly)
    generator = QtSvg.QSvgGenerator()
    generator.setOutputDevice(buffer)
    generator.setSize(QtCore.QSize(width, height))
    generator.setViewBox(QtCore.QRect(0, 0, width, height))
    generator.setTitle("B-spline editor export")
    generator.setResolution(round(widgets[0].logicalDpiX()))  # as on screen: fonts and markers keep their size
    painter = QtGui.QPainter(generator)
    painter.fillRect(QtCore.QRectF(0, 0, width, height), QtGui.QColor("white"))
    _paint_plots(painter, widgets, width, height)
    painter.end()
    data = bytes(buffer.data())
    if not data:
        raise io.WriteError(None, "Qt could not make the SVG")
    return data


def png_bytes(image: QtGui.QImage) -> bytes:
    """``image`` encoded as PNG, in memory (``OSError`` if Qt cannot encode it)."""
    buffer = QtCore.QBuffer()
    buffer.open(QtCore.QIODevice.OpenModeFlag.WriteOnly)
    if not image.save(buffer, "PNG"):
        raise io.WriteError(None, "Qt could not make the PNG")
    return bytes(buffer.data())


def _png_bytes(widgets, width: int, height: int) -> bytes:
    image = QtGui.QImage(width, height, QtGui.QImage.Format.Format_ARGB32)
    image.fill(QtGui.QColor("white"))
    painter = QtGui.QPainter(image)
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, True)
    painter.setRenderHint(QtGui.QPainter.RenderHint.TextAntialiasing, True)
    _paint_plots(painter, widgets, width, height)
    painter.end()
    return png_bytes(image)


class ExportImageDialog(QtWidgets.QDialog):
    """Which plots to export and the PNG size (the height follows the plots' aspect unless edited)."""

    def __init__(self, plots, parent=None):
        super().__init__(parent)
        self.setWindowTitle("Export image")
        self.plots = plots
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
            spin.setKeyboardTracking(False)
        form.addRow("PNG width", self.width_spin)
        form.addRow("PNG height", self.height_spin)
        form.addRow(QtWidgets.QLabel("SVG files are vector images; their size only sets the proportions."))
        buttons = ok_cancel_buttons(self)
        form.addRow(buttons)
        self.part_combo.currentIndexChanged.connect(self._part_changed)
        self.width_spin.valueChanged.connect(self._width_changed)
        self._part_changed()

    def _natural(self) -> tuple[int, int]:
        w, h = natural_size(self.plots, self.part_combo.currentData())
        return (w, h) if w and h else (800, 600)

    def _part_changed(self, *args) -> None:
        self.width_spin.setValue(2 * self._natural()[0])
        self._width_changed(self.width_spin.value())

    def _width_changed(self, value: int) -> None:
        w, h = self._natural()
        self.height_spin.setValue(max(16, round(value * h / max(w, 1))))

    def request(self) -> ExportImageRequest:
        return ExportImageRequest(self.part_combo.currentData(), (self.width_spin.value(), self.height_spin.value()))
