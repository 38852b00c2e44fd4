"""Render ``resources/drawing.png``: a drawing of several curves — the page's curve (active), its kerf
offsets on both sides, a second curve joined to its end with G2 (the join's label), and a circle — with
the Curves dock and the curvature graph in the basis plot's place
(``python resources/render_drawing.py [OUT.png]``, from the repository root).

The window is the editor's own, offscreen; the curves are made with the library (``offset``, ``match``).
"""

from __future__ import annotations

import os
import sys

import numpy as np

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from PySide6 import QtCore, QtWidgets  # noqa: E402

from bspline_editor import examples  # noqa: E402
from bspline_editor.app import MainWindow  # noqa: E402
from bspline_editor.app.drive import settle  # noqa: E402
from bspline_editor.app.render import render_window  # noqa: E402
from bspline_editor.app.widgets.settings import throwaway_settings  # noqa: E402
from bspline_editor.core import Curve, match, offset  # noqa: E402
from bspline_editor.drawing import CurveEntry, Drawing  # noqa: E402

SIZE = (1500, 950)


def drawing() -> Drawing:
    page = examples.figure_6_7()
    (left,) = offset(page, 0.25, 1e-3)
    (right,) = offset(page, -0.25, 1e-3)
    end = page.points[-1]
    tail = Curve(end + [[0.5, -0.6], [1.5, -1.4], [2.6, -0.9], [3.4, 0.4], [3.9, 1.6]], 3)
    tail = match(tail, "start", page, "end", 2)  # its start meets the page's curve's end with G2
    ring = examples.circle(0.8, center=(float(end[0]) + 1.6, float(end[1]) - 2.4))
    entries = [
        CurveEntry(page, "Profile"),
        CurveEntry(left, "Profile offset +0.25"),
        CurveEntry(right, "Profile offset -0.25"),
        CurveEntry(tail, "Tail (G2)"),
        CurveEntry(ring, "Hole"),
    ]
    return Drawing(curves=entries, active=0)


def main(out: str) -> int:
    _app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])  # kept alive while it draws
    window = MainWindow(settings=throwaway_settings())  # not the user's settings: the layout of this picture is not kept
    window.resize(*SIZE)
    window.setAttribute(QtCore.Qt.WidgetAttribute.WA_DontShowOnScreen, True)
    window.show()
    window.document.replace(drawing())
    window.curves_dock.show()
    window.curvature_graph.toggle.setChecked(True)
    window.resizeDocks([window.math_dock], [150], QtCore.Qt.Orientation.Vertical)
    window.curves_dock.setMaximumWidth(340)  # (a picture: the plots get the room)
    settle(window)
    points = np.concatenate([entry.curve.points for entry in window.document.drawing.curves])
    (x0, y0), (x1, y1) = points.min(axis=0), points.max(axis=0)
    window.curve_view.view_box.setRange(xRange=(x0, x1), yRange=(y0, y1), padding=0.04)  # the whole drawing
    settle(window)
    render_window(out, SIZE, window)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "drawing.png")))
