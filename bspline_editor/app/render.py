"""Draw the window as a user would see it into a PNG, without showing it on a screen."""

from __future__ import annotations

import os

from .. import io

__all__ = ["render_window", "render_script", "check_writable"]

DEFAULT_SIZE = (1400, 900)


def check_writable(path: str) -> None:
    """Raise ``OSError`` with a clear message unless a file can be written at ``path``."""
    path = os.fspath(path)
    if not path:
        raise OSError("no output path given")
    if os.path.isdir(path):
        raise OSError(f"cannot write {path!r}: it is a directory")
    try:
        io.output_target(path)  # a device, FIFO or socket (or a link to one) is never replaced
    except OSError as exc:
        kind = type(exc) if isinstance(exc, io.WriteError) else io.WriteError
        raise kind(exc.errno, f"cannot write {path!r}: {exc}") from None
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise OSError(f"cannot write {path!r}: the folder {folder!r} does not exist")
    if os.path.exists(path) and not os.access(path, os.W_OK):
        raise OSError(f"cannot write {path!r}: permission denied")
    if not os.path.exists(path) and not os.access(folder, os.W_OK):
        raise OSError(f"cannot write {path!r}: the folder {folder!r} is not writable")


def _quiet_offscreen_warnings() -> None:
    """Drop Qt's "This plugin does not support propagateSizeHints()" notice of the offscreen platform."""
    import sys

    from PySide6 import QtCore

    def handler(mode, context, message):
        if "propagateSizeHints" not in message:
            print(message, file=sys.stderr)

    QtCore.qInstallMessageHandler(handler)


def render_window(path: str, size=DEFAULT_SIZE, window=None) -> None:
    """Save a PNG of the whole main window (both plots, the side menu) at ``size`` pixels.

    Uses ``window`` if given, else a new :class:`MainWindow` on the page's
    example. Needs a ``QApplication``; the CLI runs it on Qt's offscreen
    platform. Raises ``OSError`` when the file cannot be written; the PNG is
    made in memory and written with :func:`bspline_editor.io.write_atomic`.
    """
    from PySide6 import QtCore, QtWidgets

    from .widgets.settings import throwaway_settings
    from .window.main_window import MainWindow

    check_writable(path)
    _quiet_offscreen_warnings()
    app = QtWidgets.QApplication.instance()
    if app is None:
        raise RuntimeError("render_window needs a QApplication")
    if window is None:
        window = MainWindow(settings=throwaway_settings())
    window.setAttribute(QtCore.Qt.WidgetAttribute.WA_DontShowOnScreen, True)
    window.resize(*size)
    window.show()
    for _ in range(3):  # let layouts and the plots' view ranges settle
        app.processEvents()
    from .files.image_export import png_bytes

    path = os.fspath(path)
    try:
        io.write_atomic(path, png_bytes(window.grab()))  # a full disk leaves the old file as it was
    except OSError as exc:
        raise io.WriteError(exc.errno, f"cannot write {path!r}: {exc}") from None


def render_script(out: str, size, prepare) -> int:
    """What the picture scripts of ``resources/`` share: a new :class:`MainWindow`, offscreen, ``size`` pixels;
    ``prepare(window, app)`` sets it up (the window is laid out already); the matrix panel catches up; the PNG."""
    import sys

    from PySide6 import QtCore, QtWidgets

    from .widgets.settings import throwaway_settings
    from .window.main_window import MainWindow

    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    window = MainWindow(settings=throwaway_settings())
    window.resize(*size)
    window.setAttribute(QtCore.Qt.WidgetAttribute.WA_DontShowOnScreen, True)
    window.show()  # offscreen: lay the window out before sizing the plots
    prepare(window, app)
    window.math_panel.flush()
    app.processEvents()
    render_window(out, size, window)
    print(f"wrote {out}")
    return 0
