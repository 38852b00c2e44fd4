"""Render ``resources/g2_join.png``: two cubics joined with G2 by the editor's own Edit ▸ Join… (the active
curve's end moved onto the other curve's start; its last three control points moved, the other curve
stayed), the join's label in the curve plot and the curvature graph κ(t) of the active curve in the
basis plot's place (``python resources/render_g2_join.py [OUT.png]``, from the repository root).

The window is the editor's own, offscreen, with settings of its own (a throwaway file, not the user's).
"""

from __future__ import annotations

import os
import sys
import tempfile

import numpy as np

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from PySide6 import QtCore, QtWidgets  # noqa: E402

from bspline_editor.app import MainWindow  # noqa: E402
from bspline_editor.app.drive import settle  # noqa: E402
from bspline_editor.app.edit.join_dialogs import JoinChoice  # noqa: E402
from bspline_editor.app.render import render_window  # noqa: E402
from bspline_editor.core import Curve, continuity  # noqa: E402
from bspline_editor.drawing import CurveEntry, Drawing  # noqa: E402

SIZE = (1500, 950)


def drawing() -> Drawing:
    """An arch (active) whose end stops short of a wave's start, the gap and the bend both to be mended."""
    arch = Curve([[0.0, 0.0], [1.0, 2.2], [2.6, 3.0], [4.2, 2.4], [5.2, 1.0], [5.8, 0.2]], 3)
    wave = Curve([[6.1, -0.2], [6.7, -1.0], [7.6, -1.9], [8.8, -2.2], [10.0, -1.2], [11.2, 0.2]], 3)
    return Drawing(curves=[CurveEntry(arch, "Arch"), CurveEntry(wave, "Wave")], active=0)


def main(out: str) -> int:
    _app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])  # kept alive while it draws
    settings = QtCore.QSettings(os.path.join(tempfile.mkdtemp(), "settings.ini"), QtCore.QSettings.Format.IniFormat)
    window = MainWindow(settings=settings)  # not the user's settings: the layout of this picture is not kept
    window.resize(*SIZE)
    window.setAttribute(QtCore.Qt.WidgetAttribute.WA_DontShowOnScreen, True)
    window.show()
    window.document.replace(drawing())
    if not window.join_actions.join(JoinChoice(1, "end", "start", 2, "active")):  # Edit ▸ Join…, G2, the arch moves
        print(window.statusBar().currentMessage(), file=sys.stderr)
        return 1
    d = window.document.drawing
    reached = continuity(d.curves[0].curve, "end", d.curves[1].curve, "start")
    print(f"joined: {reached}")
    window.findChild(QtWidgets.QCheckBox, "curvatureGraphToggle").setChecked(True)
    window.join_labels.toggle.setChecked(True)
    window.resizeDocks([window.math_dock], [150], QtCore.Qt.Orientation.Vertical)
    settle(window)
    points = np.concatenate([entry.curve.points for entry in d.curves])
    (x0, y0), (x1, y1) = points.min(axis=0), points.max(axis=0)
    window.curve_view.view_box.setRange(xRange=(x0, x1), yRange=(y0, y1), padding=0.06)  # both curves
    settle(window)
    render_window(out, SIZE, window)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "g2_join.png")))
