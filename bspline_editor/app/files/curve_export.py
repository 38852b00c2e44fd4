"""File ▸ Export: the drawing to CAD, laser cutters and vector editors (DXF splines, DXF polylines, SVG paths).

:class:`CurveExportActions` is a mixin of :class:`~.file_actions.FileActions`: it
fills the Export submenu (with today's image and CSV exports, whose actions stay
``export_image_action`` and ``export_points_action``) and adds the actions
``export_dxf_action``, ``export_dxf_polyline_action`` and ``export_svg_action``.
These three write every visible curve of the drawing, in the drawing's order (a
hidden curve is left out; with every curve hidden nothing is written and a message
says so): the DXF exports each curve on a layer named after it
(:func:`bspline_editor.io.export_dxf_drawing`), the SVG export one ``<path>`` per
curve with its name as ``id`` (:func:`bspline_editor.io.export_svg_drawing`). The
status bar says what was written and, for an approximation, the measured deviation. A blending spline (an ERBS curve) is
written as its cubic B-spline approximation, never exact, the deviation stated
(:mod:`bspline_editor.io.erbs_export`). The questions go through hooks that
tests replace: ``ask_save_path`` (of FileActions) and ``ask_polyline_tolerance``.
"""

from __future__ import annotations

import math
from pathlib import Path

from PySide6 import QtWidgets

from ... import io
from ...core.fitting.approximation import curve_size
from ..widgets.menus import add_action

__all__ = ["CurveExportActions", "DXF_FILTER", "SVG_FILTER", "suggested_tolerance"]

DXF_FILTER = "DXF files (*.dxf);;All files (*)"
SVG_FILTER = "SVG files (*.svg);;All files (*)"


def suggested_tolerance(*curves) -> float:
    """``1e-4`` of the size of the largest of ``curves``, rounded down to one significant digit (e.g. ``0.0009``)."""
    value = 1e-4 * max(curve_size(curve) for curve in curves)
    exponent = math.floor(math.log10(value))
    return math.floor(value / 10.0**exponent) * 10.0**exponent


class CurveExportActions:
    """The Export submenu's actions and the curve exports (a mixin of FileActions).
    It uses only what :class:`.host.FileHost` declares of the object it is part of."""

    #: The :class:`~bspline_editor.io.ExportResult` of the last DXF or SVG export (``None`` before one).
    last_export = None

    def _build_export_menu(self, menu: QtWidgets.QMenu) -> None:
        window = self.window

        def action(text, slot, shortcuts=(), tip=""):
            return add_action(menu, window, text, slot, shortcuts, tip)

        self.export_image_action = action(
            "&Image…", self.export_image, ["Ctrl+E"], "Save the plots as a PNG (any size) or SVG image"
        )
        self.export_points_action = action(
            "Curve &points (CSV)…", self.export_points, ["Ctrl+Shift+E"], "Save sampled points t, x, y of the curve as CSV"
        )
        menu.addSeparator()
        self.export_dxf_action = action(
            "&DXF spline…", self.export_dxf, (), "Save every visible curve as an exact DXF SPLINE (degree, knots, control points, weights), each on a layer named after it"
        )
        self.export_dxf_polyline_action = action(
            "DXF p&olyline…", self.export_dxf_polyline, (), "Save every visible curve as a DXF LWPOLYLINE within a tolerance you choose, each on a layer named after it"
        )
        self.export_svg_action = action(
            "&SVG path…", self.export_svg, (), "Save every visible curve as an SVG path with its name as id (exact up to degree 3)"
        )

    # -- hooks (replace in tests and scripts) -------------------------------
    def ask_polyline_tolerance(self, suggested: float) -> float | None:
        """The largest distance the polyline may have from the curve, or ``None`` to cancel."""
        text, ok = QtWidgets.QInputDialog.getText(
            self.window,
            "Export DXF polyline",
            "Largest distance from the curve (in the curve's units):",
            text=f"{suggested:g}",
        )
        if not ok:
            return None
        try:
            value = float(text)
        except ValueError:
            value = float("nan")
        if not (math.isfinite(value) and value > 0):
            self.show_error("Cannot export DXF polyline", f"the tolerance must be a positive number, got {text!r}")
            return None
        return value

    # -- actions ------------------------------------------------------------
    def export_path(self, caption: str, extension: str, filters: str, path: str | None = None) -> str | None:
        """``path``, or one asked for (``extension`` added when the name has none); ``None``: cancelled."""
        if path is not None:
            return path
        path = self.ask_save_path(caption, self.suggested_path(extension), filters)
        if path and not Path(path).suffix:
            path += extension
        return path or None

    def visible_curves(self) -> list:
        """The visible curves of the drawing as pairs ``(name, curve)``, in the drawing's order; a blending spline
        as its :class:`~bspline_editor.core.ErbsCurve` (the writers approximate it and state the deviation)."""
        return [(entry.name, entry.curve if entry.erbs is None else entry.erbs) for entry in self.document.drawing.curves if entry.visible]

    def _run_export(self, title: str, write, path: str) -> bool:
        if self.document.in_gesture:
            self.document.end_gesture()
        curves = self.visible_curves()
        if not curves:
            self.show_error(title, f"{path}: every curve is hidden; show one in the Curves dock to export it")
            return False
        try:
            result = write(curves, path)
        except (OSError, ValueError) as exc:
            self.show_error(title, f"{path}: {exc}")
            return False
        self.last_export = result
        self.show_status(f"Exported {result.summary()} to {path}")
        return True

    def export_dxf(self, path: str | None = None) -> bool:
        """Export every visible curve as an exact DXF SPLINE on a layer of its own; False if cancelled or it failed."""
        path = self.export_path("Export DXF spline", ".dxf", DXF_FILTER, path)
        return bool(path) and self._run_export("Cannot export DXF", io.export_dxf_drawing, path)

    def export_dxf_polyline(self, path: str | None = None, tolerance: float | None = None) -> bool:
        """Export every visible curve as a DXF LWPOLYLINE within ``tolerance`` (asked for when ``None``)."""
        if tolerance is None:
            # the size of a blending spline is its B-spline approximation's (the entry's curve)
            curves = [entry.curve for entry in self.document.drawing.curves if entry.visible] or [self.document.curve]
            tolerance = self.ask_polyline_tolerance(suggested_tolerance(*curves))
            if tolerance is None:
                return False
        path = self.export_path("Export DXF polyline", ".dxf", DXF_FILTER, path)
        return bool(path) and self._run_export(
            "Cannot export DXF polyline", lambda c, p: io.export_dxf_drawing(c, p, polyline_tolerance=tolerance), path
        )

    def export_svg(self, path: str | None = None, tolerance: float | None = None) -> bool:
        """Export every visible curve as an SVG path (cubics within ``tolerance`` where it cannot be exact)."""
        path = self.export_path("Export SVG path", ".svg", SVG_FILTER, path)
        return bool(path) and self._run_export("Cannot export SVG", lambda c, p: io.export_svg_drawing(c, p, tolerance), path)
