"""The random user's rules for the view (see ``random_user.py``).

Wheel zooms to extremes, pans, View > Fit, the splitter between the plots
dragged (to collapse a plot too), window resizes, the mathematics toggles and
the basis derivative shown.
"""

from __future__ import annotations

import math

from PySide6 import QtCore
from PySide6.QtTest import QTest

from bspline_editor.app import drive
from random_rules import NONE, Rules


class ViewRules(Rules):
    """Zoom, pan, fit, splitter, size and the mathematics shown."""

    RULES = (
        ("wheel_zoom", 4),
        ("pan", 3),
        ("fit_keys", 2),
        ("splitter", 2),
        ("resize", 1),
        ("math_toggle", 3),
    )

    def wheel_zoom(self):
        plot = self.window.curve_plot if self.rng.random() < 0.6 else self.window.basis_plot
        notches = int(self.rng.choice([-1, 1])) * int(self.rng.integers(1, 40))
        point = self.user.random_viewport_point(plot)
        for _ in range(abs(notches) // 4 + 1):
            drive.wheel(plot, point, int(math.copysign(4, notches)))
            drive.pause(3)
        box = plot.getPlotItem().getViewBox()
        (x0, x1), _ = box.viewRange()
        return f"{'curve' if plot is self.window.curve_plot else 'basis'} {notches:+d} notches, width {x1 - x0:.3g}"

    def pan(self):
        plot = self.window.curve_plot if self.rng.random() < 0.5 else self.window.basis_plot
        start = self.user.random_viewport_point(plot)
        end = QtCore.QPoint(start.x() + int(self.rng.integers(-400, 400)), start.y() + int(self.rng.integers(-300, 300)))
        self.user.drag(plot, start, end)
        return None

    def fit_keys(self):
        self.user.fit_view()
        return None

    def splitter(self):
        splitter = self.window.splitter
        total = splitter.height()
        self.user.move_splitter(int(self.rng.choice([0, total, int(self.rng.integers(0, max(1, total)))])))
        return f"sizes {splitter.sizes()}"

    def resize(self):
        width, height = int(self.rng.integers(500, 1600)), int(self.rng.integers(380, 1000))
        self.window.resize(width, height)
        drive.pause(20)
        return f"{width}x{height}"

    def math_toggle(self):
        controls = self.window.math_controls
        boxes = [controls.cursor_box, controls.tangent_box, controls.second_box, controls.comb_box, controls.hover_box]
        choice = self.user.pick(len(boxes) + 1)
        if choice == len(boxes):
            controls.derivative_combo.setCurrentIndex(self.user.pick(3))
            return f"basis derivative {controls.derivative_combo.currentIndex()}"
        box = boxes[choice]
        QTest.mouseClick(box, QtCore.Qt.MouseButton.LeftButton, NONE, QtCore.QPoint(6, box.height() // 2))
        return f"{box.text()} -> {box.isChecked()}"
