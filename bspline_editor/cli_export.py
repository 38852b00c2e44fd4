"""``bspline-editor --export OUT [--tolerance T] [FILE]``: write a document's curve (or a DXF's curves) to a file, without a window.

The format follows OUT's extension:

* ``.dxf`` -- one exact SPLINE entity; with ``--tolerance T`` LINE and ARC entities within
  ``T`` of the curve instead, for laser and CNC software that reads no spline
  (:func:`bspline_editor.io.export_dxf` with ``arcs_tolerance``);
* ``.svg`` -- the curve alone as an SVG path, exact up to degree 3, else cubics within
  ``1e-4`` of the curve's size; with ``--tolerance T`` lines and ``A`` arcs within ``T``
  (:func:`bspline_editor.io.export_svg` with ``arcs_tolerance``);
* ``.csv`` -- sampled points ``t,x,y`` (:func:`bspline_editor.io.export_points_csv`);
* ``.png`` -- the window drawn offscreen, as ``--render`` does (``--size`` applies);
* ``.tex`` -- the curve plot and the basis plot as TikZ pictures (:func:`bspline_editor.io.tikz.export_tikz`);
* ``.nc``, ``.gcode``, ``.ngc`` -- G-code of every visible curve as lines and arcs within ``T``
  (default ``1e-4`` of the drawing's size) (:func:`bspline_editor.io.gcode.export_gcode`).

Only the PNG starts Qt (on its offscreen platform); the others need no screen.
FILE is a ``.bspline.json`` document (the page's example when left out), or a ``.dxf``
file: then every curve of it (:func:`bspline_editor.io.read_dxf_drawing`) goes to a .dxf
(one layer each) or a .svg (one path each, its ``id`` the curve's name), a .csv only
for a file of one curve, and what was left out of the DXF is said. A bad
FILE, an unknown extension, ``--tolerance`` where it has no meaning and an
unwritable OUT print a message on stderr and exit with status 2; success prints
what was written and exits 0.
"""

from __future__ import annotations

import argparse
import math
import os
import sys

__all__ = ["EXPORT_FORMATS", "add_export_arguments", "run_export"]

#: OUT's extension: what is written there.
EXPORT_FORMATS = {
    ".dxf": "a DXF SPLINE (LINE and ARC entities with --tolerance)",
    ".svg": "an SVG path (lines and A arcs with --tolerance)",
    ".csv": "sampled points t,x,y",
    ".png": "the window, rendered offscreen",
    ".tex": "TikZ pictures of the curve and basis plots",
    ".nc": "G-code, lines and arcs within --tolerance",
    ".gcode": "G-code, lines and arcs within --tolerance",
    ".ngc": "G-code, lines and arcs within --tolerance",
}
GCODE = (".nc", ".gcode", ".ngc")


def _default_tolerance(curves) -> float:
    """``1e-4`` of the size of the curves' control points together."""
    import numpy as np

    points = np.concatenate([c.points for c in curves])
    size = float(np.hypot(*(points.max(axis=0) - points.min(axis=0)))) or 1.0
    return 1e-4 * size


def _tolerance(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"tolerance must be a positive number, got {text!r}")
    return value


def add_export_arguments(parser: argparse.ArgumentParser) -> None:
    """``--export OUT`` and ``--tolerance T``."""
    formats = ", ".join(f"{ext} {what}" for ext, what in EXPORT_FORMATS.items())
    parser.add_argument(
        "--export", metavar="OUT", help=f"write FILE's curve to OUT and exit; the format follows the extension: {formats}"
    )
    parser.add_argument(
        "--tolerance",
        metavar="T",
        type=_tolerance,
        help="with --export: the largest distance from the curve, in its units, of the lines and arcs of a "
        ".dxf (LINE and ARC entities; without it the DXF holds the exact spline), a .svg (L and A commands; "
        "without it the exact path or cubics) or G-code, or of the curves of a .tex",
    )


def _fail(message: str) -> int:
    print(f"bspline-editor: {message}", file=sys.stderr)
    return 2


def run_export(args: argparse.Namespace, make_window) -> int:
    """Carry out ``--export``; returns the exit status. ``make_window(args)`` builds the window for a PNG."""
    out = args.export
    ext = os.path.splitext(out)[1].lower()
    if ext not in EXPORT_FORMATS:
        known = ", ".join(EXPORT_FORMATS)
        return _fail(f"cannot export to {out!r}: unknown extension {ext or '(none)'!r}; use one of {known}")
    if args.tolerance is not None and ext not in (".dxf", ".svg", ".tex") + GCODE:
        return _fail(f"--tolerance applies to .dxf, .svg, .tex and G-code exports, not to {ext}")
    if args.render:
        return _fail("--export and --render cannot be used together")
    from . import examples, io
    from .app.render import check_writable
    from .editing.limits import load_editable
    from .io.erbs_export import entry_bspline, with_blend

    if args.file and os.path.splitext(args.file)[1].lower() == ".dxf":
        return _export_drawing(args, ext)
    try:
        if args.file:
            drawing = load_editable(args.file)
            curve, blend = entry_bspline(drawing.entry)  # a blending spline: its cubic B-spline
        else:
            curve = examples.EXAMPLES[getattr(args, "example", None) or "figure-6.7"]()
            drawing, blend = [curve], None
        check_writable(out)
    except io.DocumentError as exc:
        return _fail(str(exc))
    except OSError as exc:
        return _fail(str(exc))
    try:
        if ext == ".png":
            return _export_png(args, make_window)
        if ext == ".dxf":
            summary = with_blend(io.export_dxf(curve, out, arcs_tolerance=args.tolerance), blend).summary()
        elif ext == ".svg":
            summary = with_blend(io.export_svg(curve, out, arcs_tolerance=args.tolerance), blend).summary()
        elif ext == ".tex":
            from .io.tikz import export_tikz

            summary = export_tikz(curve, out, tolerance=args.tolerance).summary()
        elif ext in GCODE:
            from .io.gcode import export_gcode

            curves = [e.curve for e in drawing.curves if e.visible] if hasattr(drawing, "curves") else drawing
            tolerance = args.tolerance or _default_tolerance(curves or [curve])
            summary = export_gcode(drawing, out, tolerance).summary()
        else:
            io.export_points_csv(curve, out)
            summary = "curve points (CSV)"
    except (OSError, ValueError) as exc:
        return _fail(f"cannot export {out!r}: {exc}")
    print(f"wrote {out}: {summary}")
    return 0


def _export_drawing(args, ext: str) -> int:
    """``--export OUT FILE.dxf``: every curve of the DXF file (:func:`bspline_editor.io.read_dxf_drawing`), each
    named by its layer: a .dxf of them all (one layer each), a .svg of one path each, a .csv of a file of one curve."""
    from . import io
    from .app.render import check_writable

    out = args.export
    if ext == ".png":
        return _fail(f"cannot export a DXF drawing to {out!r}: a .png shows an open document; use .svg")
    try:
        drawing = io.read_dxf_drawing(args.file)
        check_writable(out)
    except (io.DocumentError, OSError) as exc:
        return _fail(str(exc))
    named = [(entry.name, entry.curve) for entry in drawing.entries]
    try:
        if ext == ".dxf":
            summary = io.export_dxf_drawing(named, out, arcs_tolerance=args.tolerance).summary()
        elif ext == ".svg":
            summary = io.export_svg_drawing(named, out, arcs_tolerance=args.tolerance).summary()
        elif ext in GCODE:
            from .io.gcode import export_gcode

            tolerance = args.tolerance or _default_tolerance([c for _, c in named])
            summary = export_gcode([c for _, c in named], out, tolerance).summary()
        elif ext == ".tex":
            return _fail(f"cannot export a DXF drawing to {out!r}: a .tex shows one curve; open it and export one")
        elif len(named) == 1:
            io.export_points_csv(named[0][1], out)
            summary = "curve points (CSV)"
        else:
            return _fail(f"cannot export {len(named)} curves to {out!r}: a .csv holds the points of one curve")
    except (OSError, ValueError) as exc:
        return _fail(f"cannot export {out!r}: {exc}")
    notes = "".join(f"; {note}" for note in drawing.notes[:1])
    print(f"wrote {out}: {len(named)} curves of {args.file}: {summary}{notes}")
    return 0


def _export_png(args, make_window) -> int:
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6 import QtWidgets

    from .app.render import DEFAULT_SIZE, render_window

    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    app.setApplicationName("bspline-editor")
    from .app.widgets.settings import throwaway_settings

    window = make_window(args, throwaway_settings())  # the picture: not the user's layout, no recent file
    size = args.size or DEFAULT_SIZE
    render_window(args.export, size, window)  # OSError: caught by run_export
    print(f"wrote {args.export}: the window, {size[0]}x{size[1]} pixels")
    return 0
