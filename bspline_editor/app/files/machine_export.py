"""File ▸ Export ▸ For the machine…: the drawing's visible curves as lines and circular arcs within a
tolerance, as G-code, as a DXF of LINE and ARC entities or as an SVG of ``L`` and ``A`` commands.

:class:`MachineExports` adds ``export_machine_action`` to the Export submenu. The format and
its options are asked in one dialog (:class:`MachineDialog`: the format; the tolerance in
drawing units, suggested as 1e-4 of the active curve's size; for G-code the feed, a safe
height (off for a laser) and the units). The files are written by
:mod:`bspline_editor.io.gcode`, :func:`bspline_editor.io.export_dxf_drawing` and
:func:`bspline_editor.io.export_svg_drawing` (one layer / path per curve), all through
:func:`bspline_editor.io.arc_segments.curve_segments`, which measures the largest distance of
the curve's dense samples from the segments written; the status bar shows the tolerance next
to that measured deviation. It receives the File menu's host (:class:`.host.FileHost`) and
nothing else; the questions go through hooks that tests replace: the host's ``ask_save_path``
and :meth:`MachineExports.ask_machine_options`.
"""

from __future__ import annotations

from typing import NamedTuple

from PySide6 import QtWidgets

from ... import io
from ...io.gcode import UNITS, export_gcode
from ..widgets.boxes import ok_cancel_buttons
from ..widgets.menus import add_action
from ..widgets.number_box import NumberBox
from .curve_export import suggested_tolerance
from .host import FileHost

__all__ = ["FORMATS", "MachineDialog", "MachineExports", "MachineOptions"]

#: The formats: key -> (the dialog's label, the file extension, the save dialog's filters).
FORMATS = {
    "gcode": ("G-code (G1/G2/G3 moves)", ".nc", "G-code (*.nc *.gcode *.ngc);;All files (*)"),
    "dxf": ("DXF lines and arcs (LINE, ARC)", ".dxf", "DXF files (*.dxf);;All files (*)"),
    "svg": ("SVG lines and arcs (L, A)", ".svg", "SVG files (*.svg);;All files (*)"),
}


class MachineOptions(NamedTuple):
    """What is written: ``format`` (a key of :data:`FORMATS`), the ``tolerance`` in drawing units, and for
    G-code the ``feed``, ``safe_z`` (``None``: a laser, no Z moves) and ``units``."""

    format: str
    tolerance: float
    feed: float = 600.0
    safe_z: float | None = 5.0
    units: str = "mm"


class MachineDialog(QtWidgets.QDialog):
    """The format, the tolerance, and the G-code's feed, safe height (or none, for a laser) and units."""

    def __init__(self, parent, tolerance: float):
        super().__init__(parent)
        self.setWindowTitle("Export for the machine")

        def box(name, what, lo, hi, value, step):
            b = NumberBox()
            b.setObjectName(name)
            b.what = what
            b.setRange(lo, hi)
            b.setValue(value)
            b.setSingleStep(step)
            return b

        self.format = QtWidgets.QComboBox(objectName="machineFormat")
        for key, (label, _, _) in FORMATS.items():
            self.format.addItem(label, key)
        self.tolerance = box("machineTolerance", "Tolerance", 1e-9, 1e6, tolerance, tolerance)
        self.feed = box("gcodeFeed", "Feed", 1e-6, 1e7, 600.0, 100.0)
        self.safe_z = box("gcodeSafeZ", "Safe height", 1e-6, 1e5, 5.0, 1.0)
        self.use_z = QtWidgets.QCheckBox("Lift between contours (a mill; off for a laser)", objectName="gcodeUseZ")
        self.use_z.setChecked(True)
        self.use_z.toggled.connect(lambda _: self._enable())
        self.units = QtWidgets.QComboBox(objectName="gcodeUnits")
        self.units.addItems(list(UNITS))
        form = QtWidgets.QFormLayout(self)
        form.addRow("Format:", self.format)
        form.addRow("Largest distance from the curves (drawing units):", self.tolerance)
        form.addRow("Feed (units a minute):", self.feed)
        form.addRow(self.use_z)
        form.addRow("Safe height:", self.safe_z)
        form.addRow("Units:", self.units)
        buttons = ok_cancel_buttons(self)
        form.addRow(buttons)
        self.format.currentIndexChanged.connect(lambda _: self._enable())
        self._enable()

    def _enable(self) -> None:
        """The feed, height and units are the G-code's: off for the other formats."""
        gcode = self.format.currentData() == "gcode"
        for widget in (self.feed, self.use_z, self.units):
            widget.setEnabled(gcode)
        self.safe_z.setEnabled(gcode and self.use_z.isChecked())

    def options(self) -> MachineOptions:
        return MachineOptions(
            self.format.currentData(), self.tolerance.value(), self.feed.value(),
            self.safe_z.value() if self.use_z.isChecked() else None, self.units.currentText(),
        )


class MachineExports:
    """File ▸ Export ▸ For the machine… on ``host``'s document: every visible curve of the drawing."""

    def __init__(self, host: FileHost):
        self.host = host
        #: What the last export wrote (a :class:`~bspline_editor.io.gcode.GcodeResult` or an ExportResult).
        self.last_export = None

    def add_to(self, menu: QtWidgets.QMenu, parent: QtWidgets.QWidget) -> None:
        self.export_machine_action = add_action(
            menu, parent, "For the &machine (lines and arcs)…", self.export_for_machine, (),
            "Save the visible curves as lines and arcs within a tolerance: G-code, a DXF of LINEs and ARCs or an SVG",
        )

    def ask_machine_options(self) -> MachineOptions | None:
        """The format and its options, asked for (``None``: cancelled)."""
        dialog = MachineDialog(self.host.window, suggested_tolerance(self.host.document.curve))
        if dialog.exec() != QtWidgets.QDialog.DialogCode.Accepted:
            return None
        return dialog.options()

    def _write(self, options: MachineOptions, path: str):
        """Write the visible curves; the result, and what the status bar says it holds."""
        drawing = self.host.document.drawing
        if options.format == "gcode":
            r = export_gcode(drawing, path, options.tolerance, feed=options.feed, safe_z=options.safe_z, units=options.units)
            return r, f"G-code, {r.contours} contours, {r.segments} moves ({r.arcs} arcs)"
        named = [(entry.name, entry.curve) for entry in drawing.curves if entry.visible]
        if not named:
            raise ValueError("there is no visible curve to write")
        write = io.export_dxf_drawing if options.format == "dxf" else io.export_svg_drawing
        r = write(named, path, arcs_tolerance=options.tolerance)
        return r, f"{r.kind}, {r.count} {r.items}"

    def export_for_machine(self, path: str | None = None, options: MachineOptions | None = None) -> bool:
        """Write the drawing's visible curves in ``options.format``; False if cancelled or it failed (the
        message says why)."""
        if options is None:
            options = self.ask_machine_options()
            if options is None:
                return False
        if options.format not in FORMATS:
            self.host.show_error("Cannot export", f"unknown format {options.format!r}: one of {', '.join(FORMATS)}")
            return False
        label, extension, filters = FORMATS[options.format]
        path = self.host.export_path(f"Export {label}", extension, filters, path)
        if not path:
            return False
        document = self.host.document
        if document.in_gesture:
            document.end_gesture()
        try:
            result, what = self._write(options, path)
        except (OSError, ValueError) as exc:
            self.host.show_error(f"Cannot export {label}", f"{path}: {exc}")
            return False
        self.last_export = result
        self.host.show_status(
            f"Exported {what} to {path}: tolerance {result.tolerance:.3g}, measured deviation {result.max_deviation:.3g}"
        )
        return True
