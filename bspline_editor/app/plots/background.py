"""The tracing image under the curve plot: reading it (in a worker thread) and drawing it at its
placement.

A :class:`~bspline_editor.drawing.Background` says where the image goes: its
lower-left corner at ``(x, y)``, ``scale`` curve units per pixel of the image
file, ``opacity``. :class:`BackgroundImage` draws the image there with y up, as
the plot's axes are, behind everything else. An image larger than
:data:`MAX_DISPLAY_SIDE` pixels on a side is read at a reduced size for the
screen (its placement still counts the file's own pixels; see
:mod:`.image_reading`). The item caches its drawing in device coordinates, so
a drag of a point or a knot blits it instead of scaling the image again at
every move.

:func:`~.image_reading.read_image` reads a file or raises :class:`ImageError`
saying why not (missing, not a regular file, not an image, too large,
damaged); :class:`ImageLoader` runs it in a worker thread and reports the
result on the GUI thread, so that a large file never blocks the window.
"""

from __future__ import annotations

import threading

import pyqtgraph as pg
from PySide6 import QtCore, QtGui, QtWidgets

from .image_reading import MAX_DISPLAY_SIDE, ImageError, LoadedImage, read_image

__all__ = ["BackgroundImage", "ImageError", "ImageLoader", "LoadedImage", "MAX_DISPLAY_SIDE", "read_image"]


class ImageLoader(QtCore.QObject):
    """Reads images in worker threads; ``finished(token, result)`` arrives on the GUI thread with a
    :class:`LoadedImage` or an :class:`ImageError`. :meth:`load` returns the token of its request;
    ``pending`` counts the requests not finished yet."""

    finished = QtCore.Signal(int, object)
    _relay = QtCore.Signal(int, object)  # emitted in the worker thread, received on the loader's (GUI) thread

    def __init__(self, parent=None):
        super().__init__(parent)
        self._token = 0
        self.pending = 0
        self._relay.connect(self._arrived, QtCore.Qt.ConnectionType.QueuedConnection)

    def load(self, path: str) -> int:
        self._token += 1
        token = self._token
        self.pending += 1
        threading.Thread(target=self._run, args=(token, path), daemon=True, name="background-image").start()
        return token

    def _run(self, token: int, path: str) -> None:
        try:
            result = read_image(path)
        except ImageError as exc:
            result = exc
        except Exception as exc:  # noqa: BLE001 - whatever the decoder raises is a message, never a crash
            result = ImageError(f"{path} cannot be read as an image: {exc}")
        try:
            self._relay.emit(token, result)
        except RuntimeError:  # the window went away while the image was read
            pass

    @QtCore.Slot(int, object)
    def _arrived(self, token: int, result) -> None:
        self.pending -= 1
        self.finished.emit(token, result)


class BackgroundImage(pg.GraphicsObject):
    """The image item: ``set_image(loaded)`` (or ``None``), ``set_placement(x, y, scale, opacity)``."""

    def __init__(self):
        super().__init__()
        self.loaded: LoadedImage | None = None
        self._pixmap: QtGui.QPixmap | None = None
        self.placement = (0.0, 0.0, 1.0)
        self._rect = QtCore.QRectF()
        self.setCacheMode(QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache)

    def set_image(self, loaded: LoadedImage | None) -> None:
        self.loaded = loaded
        self._pixmap = QtGui.QPixmap.fromImage(loaded.image) if loaded is not None else None
        self._update_rect()

    def set_placement(self, x: float, y: float, scale: float, opacity: float) -> None:
        if (x, y, scale) != self.placement:
            self.placement = (float(x), float(y), float(scale))
            self._update_rect()
        self.setOpacity(float(opacity))

    def _update_rect(self) -> None:
        self.prepareGeometryChange()
        if self.loaded is None:
            self._rect = QtCore.QRectF()
        else:
            x, y, s = self.placement
            self._rect = QtCore.QRectF(x, y, self.loaded.width * s, self.loaded.height * s)
        self.update()

    def data_rect(self) -> QtCore.QRectF:
        """Where the image lies in curve units (empty without an image)."""
        return QtCore.QRectF(self._rect)

    def boundingRect(self) -> QtCore.QRectF:
        return self._rect

    def shape(self) -> QtGui.QPainterPath:
        return QtGui.QPainterPath()  # never under the mouse: clicks go to the plot

    def dataBounds(self, ax, frac=1.0, orthoRange=None):
        return None, None

    def paint(self, painter, option, widget=None):
        pixmap = self._pixmap
        if pixmap is None or self._rect.isEmpty():
            return
        r = self._rect
        painter.save()
        painter.setRenderHint(QtGui.QPainter.RenderHint.SmoothPixmapTransform, True)
        # the image's first row is its top: at y + height, with y pointing up as in the plot
        painter.translate(r.left(), r.top() + r.height())
        painter.scale(r.width() / pixmap.width(), -r.height() / pixmap.height())
        painter.drawPixmap(0, 0, pixmap)
        painter.restore()
