"""Render ``resources/table.png``: the points table beside the plots, p3 selected in both, snapping on
(the grid drawn) and a pencil sketch under the curve as a tracing image
(``python resources/render_table.py [OUT.png]``, from the repository root).

The window is the editor's own, offscreen; the sketch is drawn here into a temporary PNG.
"""

from __future__ import annotations

import math
import os
import sys
import tempfile

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from PySide6 import QtCore, QtGui, QtWidgets  # noqa: E402

from bspline_editor.app import MainWindow  # noqa: E402
from bspline_editor.app.drive import pause  # noqa: E402
from bspline_editor.app.render import render_window  # noqa: E402
from bspline_editor.app.widgets.settings import throwaway_settings  # noqa: E402

SIZE = (1500, 950)


def sketch(path: str, width: int = 900, height: int = 400) -> None:
    """A pencil line on paper: the kind of drawing an engineer traces."""
    image = QtGui.QImage(width, height, QtGui.QImage.Format.Format_RGB32)
    image.fill(QtGui.QColor(250, 244, 228))
    painter = QtGui.QPainter(image)
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, True)
    painter.setPen(QtGui.QPen(QtGui.QColor(70, 70, 80), 4))
    path_ = QtGui.QPainterPath()
    for k in range(201):
        x = width * k / 200
        y = height * (0.55 - 0.28 * math.sin(2 * math.pi * k / 200 * 2.2) * (0.6 + 0.4 * k / 200))
        path_.lineTo(x, y) if k else path_.moveTo(x, y)
    painter.drawPath(path_)
    painter.end()
    image.save(path)


def main(out: str) -> int:
    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    window = MainWindow(settings=throwaway_settings())  # not the user's settings: the layout of this picture is not kept
    window.resize(*SIZE)
    window.setAttribute(QtCore.Qt.WidgetAttribute.WA_DontShowOnScreen, True)
    window.table_dock.show()
    window.show()
    window.resizeDocks([window.math_dock], [190], QtCore.Qt.Orientation.Vertical)
    app.processEvents()
    with tempfile.TemporaryDirectory() as folder:
        picture = os.path.join(folder, "sketch.png")
        sketch(picture)
        window.background_group.open_image(picture)
        while window.background_group.loading:
            pause(10)
        pause(20)
        window.background_group.x_spin.setValue(-0.2)
        window.background_group.y_spin.setValue(-1.3)
        window.background_group.scale_spin.setValue(0.0105)
        window.background_group.opacity_spin.setValue(0.45)
        window.snap_controls.grid_spin.setValue(0.5)
        window.snap_controls.action.setChecked(True)
        window.edit_gestures.select("point", 3)
        window.side_menu.scroll_area.ensureWidgetVisible(window.background_group)
        app.processEvents()
        render_window(out, SIZE, window)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "table.png")))
