"""Reading a tracing image file for display: scaled down if large, refused with a message saying why
when it cannot be shown as it is.

:func:`read_image` (any thread) checks the file before Qt opens it and reads
it with :class:`QtGui.QImageReader`:

- only a regular file is opened: a pipe, a socket or a device named ``.png``
  would block the read or never end, a folder is no image;
- the reader says the image's size before decoding it; the image is read at
  most :data:`MAX_DISPLAY_SIDE` pixels on its long side (aspect kept, at least
  one pixel on the short side), with ``QImageReader.setScaledSize``. The JPEG
  decoder decodes at that reduced size (libjpeg's DCT scaling by 1/2, 1/4 or
  1/8, then Qt scales the rest); the PNG decoder cannot, so Qt decodes the
  whole image once and scales it. Qt refuses to decode more than
  ``QImageReader.allocationLimit()`` (256 MB by default, less than an A3 scan
  at 600 dpi in colour needs): for the duration of the read the limit is
  raised to what this image needs, up to :data:`MAX_DECODE_MB`; an image
  needing more is refused naming its size;
- a JPEG that ends early or has corrupt data decodes "successfully" with the
  missing part grey, the decoder only warning through Qt's message handler:
  the warnings of the reading thread are caught during the read and such a
  file is refused as damaged (a PNG in that state is refused by Qt itself,
  and said damaged too).

The placement of a reduced image still counts the file's own pixels
(:class:`LoadedImage` keeps ``width`` and ``height``), so it lies where the
full image would.
"""

from __future__ import annotations

import math
import os
import stat
import sys
import threading
from dataclasses import dataclass

from PySide6 import QtCore, QtGui

__all__ = ["ImageError", "LoadedImage", "MAX_DECODE_MB", "MAX_DISPLAY_SIDE", "decode_megabytes", "display_size", "read_image"]

#: Images are shown at most this many pixels on a side (larger ones are read scaled down).
MAX_DISPLAY_SIDE = 4096
#: The most memory (in MB) the decoder may take for one image: 1 GB, an A2 scan at 600 dpi in colour.
MAX_DECODE_MB = 1024

_READ_LOCK = threading.Lock()  # the allocation limit and the message handler are Qt-wide: one read at a time


class ImageError(ValueError):
    """An image that cannot be shown; the message says why, ``reason`` in a word or two
    ("missing", "not a file", "not an image", "too large", "damaged", "unreadable")."""

    def __init__(self, message: str, reason: str = "unreadable"):
        super().__init__(message)
        self.reason = reason


@dataclass(frozen=True)
class LoadedImage:
    """An image read for display: ``image`` (at most :data:`MAX_DISPLAY_SIDE` on a side) and the file's own
    ``width`` and ``height`` in pixels."""

    path: str
    image: QtGui.QImage
    width: int
    height: int

    @property
    def reduced(self) -> bool:
        return self.image.width() < self.width or self.image.height() < self.height


def display_size(width: int, height: int, max_side: int) -> tuple[int, int]:
    """``(width, height)`` scaled to at most ``max_side`` on the long side, aspect kept, each side at least 1."""
    longest = max(width, height)
    if longest <= max_side:
        return width, height
    factor = max_side / longest
    return max(1, min(max_side, round(width * factor))), max(1, min(max_side, round(height * factor)))


def decode_megabytes(width: int, height: int, image_format=QtGui.QImage.Format.Format_Invalid) -> int:
    """The memory (MB, rounded up) a ``width`` x ``height`` image of ``image_format`` takes, rows padded to
    32 bits as Qt's are; 8 bytes a pixel (the widest format a PNG decodes to) when the format is not known."""
    bits = 64
    if image_format != QtGui.QImage.Format.Format_Invalid:
        bits = QtGui.QImage.toPixelFormat(image_format).bitsPerPixel() or 64
    row_bytes = (width * bits + 31) // 32 * 4
    return math.ceil(row_bytes * height / (1 << 20))


def read_image(path: str, max_side: int | None = None) -> LoadedImage:
    """Read ``path`` for display (any thread), at most ``max_side`` (default :data:`MAX_DISPLAY_SIDE`) pixels on a
    side. Raises :class:`ImageError` if it is missing, not a regular file, not an image, too large or damaged."""
    max_side = MAX_DISPLAY_SIDE if max_side is None else max_side
    _check_file(path)
    reader = QtGui.QImageReader(path)
    reader.setDecideFormatFromContent(True)
    if not reader.canRead():
        raise ImageError(f"{path} is not an image this editor can read (PNG or JPEG): {reader.errorString()}", "not an image")
    image_format = bytes(reader.format()).lower()  # asked now: after reading the reader answers b""
    size = reader.size()
    needed = 0
    if size.isValid() and not size.isEmpty():
        target = QtCore.QSize(*display_size(size.width(), size.height(), max_side))
        if target != size:
            reader.setScaledSize(target)
        decoded = _decoded_size(reader, size, target)
        needed = decode_megabytes(decoded.width(), decoded.height(), reader.imageFormat())
        if needed > MAX_DECODE_MB:
            raise ImageError(
                f"{path} is {size.width()} x {size.height()} pixels: reading it takes about {needed} MB, more than "
                f"the {MAX_DECODE_MB} MB allowed for a tracing image; save it smaller (a lower resolution) and "
                "choose that",
                "too large",
            )
    with _READ_LOCK:
        image, warnings = _read(reader, needed)
    if image.isNull():
        detail = "; ".join(warnings) or reader.errorString()
        if "allocation limit" in detail:  # a size the reader could not tell before decoding
            raise ImageError(f"{path} is too large to read: {detail}", "too large")
        raise ImageError(f"{path} is damaged or incomplete: it cannot be read as an image ({detail})", "damaged")
    if warnings and image_format in (b"jpeg", b"jpg"):
        raise ImageError(
            f"{path} is damaged: {'; '.join(warnings)} (part of the picture would be missing); "
            "save it again from where it came, or choose another",
            "damaged",
        )
    if not size.isValid() or size.isEmpty():
        size = image.size()
    if max(image.width(), image.height()) > max_side:  # a format that could not say its size before reading
        w, h = display_size(image.width(), image.height(), max_side)
        image = image.scaled(w, h, QtCore.Qt.AspectRatioMode.IgnoreAspectRatio, QtCore.Qt.TransformationMode.SmoothTransformation)
    image = image.convertToFormat(QtGui.QImage.Format.Format_ARGB32_Premultiplied)
    return LoadedImage(path, image, size.width(), size.height())


def _check_file(path: str) -> None:
    """Refuse what is not a readable regular file, before anything opens it (opening a pipe blocks)."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise ImageError(f"{path} is missing", "missing") from None
    except OSError as exc:
        raise ImageError(f"{path} cannot be opened: {exc.strerror or exc}", "unreadable") from None
    if stat.S_ISDIR(mode):
        raise ImageError(f"{path} is a folder, not an image", "not a file")
    if not stat.S_ISREG(mode):
        raise ImageError(f"{path} is not a regular file (a pipe, a socket or a device): only image files can be read", "not a file")
    if not os.access(path, os.R_OK):
        raise ImageError(f"{path} cannot be read: permission denied", "unreadable")


def _decoded_size(reader: QtGui.QImageReader, size: QtCore.QSize, target: QtCore.QSize) -> QtCore.QSize:
    """The size the decoder allocates: the whole image unless it decodes scaled (JPEG: libjpeg's DCT scaling
    by 1/2, 1/4 or 1/8 gives at most twice the target on a side, or an eighth of the image)."""
    if target == size or not reader.supportsOption(QtGui.QImageIOHandler.ImageOption.ScaledSize):
        return size
    w = min(size.width(), max(2 * target.width(), math.ceil(size.width() / 8)))
    h = min(size.height(), max(2 * target.height(), math.ceil(size.height() / 8)))
    return QtCore.QSize(w, h)


def _read(reader: QtGui.QImageReader, needed_mb: int) -> tuple[QtGui.QImage, list[str]]:
    """``reader.read()`` with Qt's allocation limit at least ``needed_mb`` and the Qt warnings this thread gets
    meanwhile (the decoder's) caught; other threads' messages go on to the handler installed before."""
    limit = QtGui.QImageReader.allocationLimit()
    raise_limit = 0 < limit < needed_mb
    thread = threading.get_ident()
    warnings: list[str] = []
    previous = None
    reading = True

    def handler(kind, context, message):
        if reading and threading.get_ident() == thread:
            if kind != QtCore.QtMsgType.QtDebugMsg:
                warnings.append(message)
        elif previous is not None:
            previous(kind, context, message)
        else:
            print(message, file=sys.stderr)

    if raise_limit:
        QtGui.QImageReader.setAllocationLimit(needed_mb)
    previous = QtCore.qInstallMessageHandler(handler)
    try:
        image = reader.read()
    finally:
        reading = False  # from now on the handler only passes messages on
        current = QtCore.qInstallMessageHandler(previous)
        if current is not handler:  # another handler went on top meanwhile: it stays, chained through ours
            QtCore.qInstallMessageHandler(current)
        if raise_limit:
            QtGui.QImageReader.setAllocationLimit(limit)
    return image, warnings
