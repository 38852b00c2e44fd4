"""The command line: ``bspline-editor`` / ``python -m bspline_editor``.

``bspline-editor`` opens the editor on the page's example curve;
``bspline-editor --render OUT.png`` saves a screenshot of the window without
showing it; ``bspline-editor [--render OUT.png] FILE`` opens (renders) the
document FILE, and a bad FILE prints its error and exits with status 2;
``bspline-editor [--render OUT.png] --example NAME`` opens (renders) one of
:data:`bspline_editor.examples.EXAMPLES` (``circle``, ``figure-6.7``), untitled.
``bspline-editor --export OUT [--tolerance T] [FILE | --example NAME]`` writes the curve as DXF,
SVG, CSV or PNG by OUT's extension and exits (:mod:`.cli_export`).
Unknown arguments print the usage and exit with status 2.

To add an option, extend :func:`build_parser` and read it in
:func:`make_window` (how the window is built) or :func:`main`.
"""

from __future__ import annotations

import argparse
import os
import sys

from .cli_export import add_export_arguments, run_export

__all__ = ["build_parser", "make_window", "main"]


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 1400x900, got {text!r}") from None
    if not (100 <= w <= 10000 and 100 <= h <= 10000):
        raise argparse.ArgumentTypeError(f"size must be between 100 and 10000 pixels each way, got {text!r}")
    return w, h


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (other parts add their arguments here)."""
    parser = argparse.ArgumentParser(
        prog="bspline-editor",
        description="An interactive B-spline editor: drag knots in the basis plot and control points in the curve plot.",
    )
    parser.add_argument(
        "--render", metavar="OUT.png", help="save a PNG of the window (both plots and the side menu) and exit"
    )
    parser.add_argument("file", nargs="?", metavar="FILE", help="a .bspline.json document to open (or render)")
    parser.add_argument(
        "--size", metavar="WxH", type=_size, default=None,
        help="window size in pixels (a picture: default 1400x900; the window: fitted to the screen, as last closed)",
    )
    parser.add_argument(
        "--example", metavar="NAME", help="open an example instead of a file: " + ", ".join(_example_names())
    )
    add_export_arguments(parser)
    return parser


def _example_names() -> list[str]:
    from .examples import EXAMPLES

    return list(EXAMPLES)


def make_window(args: argparse.Namespace, settings=None):
    """The main window for the parsed arguments (a QApplication must exist); ``settings``: a
    ``QSettings`` to use instead of the user's (a window that only renders a picture gets a throwaway one)."""
    from .app import MainWindow

    example = getattr(args, "example", None)
    if example:
        from .examples import EXAMPLES

        window = MainWindow(EXAMPLES[example](), settings=settings)
    else:
        window = MainWindow(settings=settings)
    if args.size:  # else the window fits the screen and comes back as it was last closed
        window.resize(*args.size)
    if getattr(args, "file", None):
        window.file_actions.load(args.file)
    return window


def main(argv=None) -> int:
    """Run the editor (or render it); returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)  # exits 2 with the usage on bad arguments
    if args.example is not None:
        names = _example_names()
        if args.example not in names:
            print(f"bspline-editor: unknown example {args.example!r}; the examples are: {', '.join(names)}", file=sys.stderr)
            return 2
        if args.file:
            print("bspline-editor: give a FILE or --example, not both", file=sys.stderr)
            return 2
    if args.export is not None:
        return run_export(args, make_window)
    if args.tolerance is not None:
        parser.error("--tolerance needs --export")
    if args.file:
        from . import io
        from .editing.limits import load_editable

        try:
            load_editable(args.file)  # a bad document: its error on stderr, exit 2, before any window
        except io.DocumentError as exc:
            print(f"bspline-editor: {exc}", file=sys.stderr)
            return 2

    if args.render:
        from .app.render import check_writable

        try:
            check_writable(args.render)
        except OSError as exc:
            print(f"bspline-editor: {exc}", file=sys.stderr)
            return 2
        os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

    from PySide6 import QtWidgets

    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    app.setApplicationName("bspline-editor")
    if args.render:
        from .app.widgets.settings import throwaway_settings

        window = make_window(args, throwaway_settings())  # the picture: not the user's layout, no recent file
    else:
        window = make_window(args)
    if args.render:
        from .app.render import DEFAULT_SIZE, render_window

        try:
            render_window(args.render, args.size or DEFAULT_SIZE, window)
        except OSError as exc:
            print(f"bspline-editor: {exc}", file=sys.stderr)
            return 2
        print(f"wrote {args.render}")
        return 0
    from PySide6 import QtCore

    from .app.files.autosave import Autosave

    window.autosave = Autosave(window.document, window.file_actions, window)  # unsaved work every 30 s to a recovery file; offered after a crash
    window.show()
    QtCore.QTimer.singleShot(0, window.autosave.offer_recovery)
    return app.exec()


if __name__ == "__main__":
    sys.exit(main())
