"""File ▸ Import DXF…: a SPLINE from a CAD file becomes the document's curve.

:class:`DxfImportActions` is a mixin of :class:`~.file_actions.FileActions`. The
file is read by :func:`bspline_editor.io.import_dxf`; with several splines the
user picks one (``ask_dxf_spline``, a small list of degree and control points).
Importing asks about unsaved changes as File ▸ Open does and then replaces the
document in one step (an untitled document: the DXF file is not a
``.bspline.json``). The status bar says what was imported, and how a spline
whose form the file leaves uncertain was read (the import's note). Any problem
shows its message and leaves the open document as it was.
"""

from __future__ import annotations

import os

from PySide6 import QtWidgets

from ... import io
from ...editing.limits import editable_problem
from ..window.menus import add_action

__all__ = ["DxfImportActions", "describe_curve"]

DXF_OPEN_FILTER = "DXF files (*.dxf);;All files (*)"


def describe_curve(index: int, curve) -> str:
    """One line for the chooser: ``"2: degree 3, 12 control points, closed, rational"``."""
    parts = [f"degree {curve.degree}", f"{curve.n} control points", "closed" if curve.closed else "open"]
    if curve.rational:
        parts.append("rational")
    return f"{index + 1}: " + ", ".join(parts)


class DxfImportActions:
    """File ▸ Import DXF… (a mixin of FileActions)."""

    def _add_import_action(self, menu: QtWidgets.QMenu) -> None:
        self.import_dxf_action = add_action(
            menu, self.window, "&Import DXF…", self.import_dxf, (), "Open a SPLINE of a DXF file as the curve"
        )

    # -- hooks (replace in tests and scripts) -------------------------------
    def ask_import_path(self) -> str | None:
        path, _ = QtWidgets.QFileDialog.getOpenFileName(self.window, "Import DXF", self._folder(), DXF_OPEN_FILTER)
        return path or None

    def ask_dxf_spline(self, curves: list) -> int | None:
        """Which of several splines to import (an index into ``curves``), or ``None`` to cancel."""
        items = [describe_curve(i, c) for i, c in enumerate(curves)]
        item, ok = QtWidgets.QInputDialog.getItem(
            self.window, "Import DXF", f"The file has {len(curves)} splines. Import:", items, 0, False
        )
        return items.index(item) if ok and item in items else None

    # -- the action ---------------------------------------------------------
    def import_dxf(self, path: str | None = None) -> bool:
        """Replace the document by a spline of the DXF file ``path`` (asked for when ``None``)."""
        if not self.may_discard_changes("importing a DXF file"):
            return False
        if path is None:
            path = self.ask_import_path()
            if not path:
                return False
        try:
            curves = io.import_dxf(path)
        except io.DocumentError as exc:
            self.show_error("Cannot import DXF", str(exc))
            return False
        index = 0
        if len(curves) > 1:
            index = self.ask_dxf_spline(curves)
            if index is None:
                return False
        curve = curves[index]
        problem = editable_problem(curve)
        if problem:
            self.show_error("Cannot import DXF", f"{path}: spline {index + 1}: {problem}")
            return False
        self.document.replace(curve, None)
        of = f" {index + 1} of {len(curves)}" if len(curves) > 1 else ""
        notes = getattr(curves, "notes", ())  # how an uncertain form was read (io.dxf_read.ImportedSplines)
        note = f". {notes[index]}" if index < len(notes) and notes[index] else ""
        self.show_status(
            f"Imported spline{of} from {os.path.basename(path)}: degree {curve.degree}, {curve.n} control points{note}"
        )
        return True
