"""The random user's rules for a drawing of many curves (see ``random_user.py``).

Edit ▸ New curve and Duplicate curve (up to a few curves), the dock's Delete,
Up and Down, a click on a row, Tab / Shift+Tab in the curve plot (no undo step), Space on
the current row (hide or show it), a click on another curve's line, and a drag
of the active curve's line (Esc now and then). :func:`check_drawing` checks
after every step that the curve plot draws every visible curve but the active
one, each where it is (its samples are the entry's curve's and its line is
its samples), and that the dock lists the curves with the active row selected.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtGui
from PySide6.QtTest import QTest

from bspline_editor.app import drive
from bspline_editor.app.plots.other_curves import distance_px
from random_rules import NONE, SHIFT, Key, Rules

#: New and Duplicate are skipped beyond this many curves (the run stays fast).
MAX_CURVES = 5
LEFT = QtCore.Qt.MouseButton.LeftButton


def _xy_point(window, xy) -> QtCore.QPoint:
    vb = window.curve_view.view_box
    return window.curve_plot.mapFromScene(vb.mapViewToScene(QtCore.QPointF(float(xy[0]), float(xy[1]))))


def check_drawing(window) -> None:
    drawing = window.document.drawing
    others = window.other_curves
    if window.curve_view.pixel_size() is not None:
        wanted = [e.key for i, e in enumerate(drawing.curves) if i != drawing.active and e.visible]
        assert sorted(others.keys()) == sorted(wanted), "the curve plot does not draw the other visible curves"
        by_key = {e.key: e for e in drawing.curves}
        for key in others.keys():
            sampler = others.sampler_of(key)
            assert sampler.curve is by_key[key].curve, f"{by_key[key].name} is not drawn where it is"
            x, y = others.line(key)
            assert np.array_equal(x, sampler.xy[:, 0]) and np.array_equal(y, sampler.xy[:, 1])
    assert window.curve_view.curve_item.isVisible() == (drawing.entry.visible and drawing.entry.erbs is None)  # a blend: its own layer
    model = window.curves_dock.model
    assert model.rowCount() == len(drawing.curves)
    names = [model.data(model.index(i), QtCore.Qt.ItemDataRole.EditRole) for i in range(model.rowCount())]
    assert names == list(drawing.names), "the Curves dock does not list the drawing's curves"
    assert window.curves_dock.selected_row() == drawing.active


class DrawingRules(Rules):
    """The curves of a drawing."""

    RULES = (
        ("curve_new", 1.5),
        ("curve_duplicate", 1),
        ("curve_delete", 1),
        ("curve_up_down", 0.5),
        ("curve_row_click", 1.5),
        ("curve_tab", 1.5),
        ("curve_hide_toggle", 1),
        ("curve_click_other", 1.5),
        ("curve_line_drag", 1.5),
    )

    def _action(self, name: str) -> None:
        self.window.findChild(QtGui.QAction, name).trigger()
        drive.pause(5)

    def _count(self) -> int:
        return len(self.window.document.drawing.curves)

    def curve_new(self):
        if self._count() >= MAX_CURVES:
            return "no more curves (enough)"
        self._action("newCurveAction")
        return f"{self._count()} curves"

    def curve_duplicate(self):
        if self._count() >= MAX_CURVES or self.user.too_big():
            return "no more curves (enough)"
        self._action("duplicateCurveAction")
        return f"{self._count()} curves"

    def _dock_shown(self) -> bool:
        dock = self.window.curves_dock
        if dock.isHidden():
            dock.toggleViewAction().trigger()
            drive.settle(self.window)
        return dock.isVisible()

    def curve_delete(self):
        if not self._dock_shown():
            return "no dock"
        QTest.mouseClick(self.window.curves_dock.buttons["delete"], LEFT)
        return f"{self._count()} curves"

    def curve_up_down(self):
        if not self._dock_shown():
            return "no dock"
        key = "up" if self.rng.random() < 0.5 else "down"
        QTest.mouseClick(self.window.curves_dock.buttons[key], LEFT)
        return f"{key}: {', '.join(self.window.document.drawing.names)}"

    def curve_row_click(self):
        if not self._dock_shown():
            return "no dock"
        view = self.window.curves_dock.list_view
        row = int(self.rng.integers(self._count()))
        QTest.mouseClick(view.viewport(), LEFT, NONE, view.visualRect(self.window.curves_dock.model.index(row)).center())
        return f"row {row} -> active {self.window.document.drawing.active}"

    def curve_tab(self):
        plot = self.window.curve_plot
        plot.setFocus()
        back = self.rng.random() < 0.4
        doc = self.window.document
        history = (doc.undo_label(), doc.redo_label(), doc.modified, doc.drawing.curves)
        QTest.keyClick(plot, Key.Key_Backtab if back else Key.Key_Tab, SHIFT if back else NONE)
        assert (doc.undo_label(), doc.redo_label(), doc.modified, doc.drawing.curves) == history, "Tab changed more than the active curve"
        return f"active {doc.drawing.active}"

    def curve_hide_toggle(self):
        if not self._dock_shown():
            return "no dock"
        view = self.window.curves_dock.list_view
        view.setFocus()
        QTest.keyClick(view, Key.Key_Space)
        return f"visible {[e.visible for e in self.window.document.drawing.curves]}"

    def curve_click_other(self):
        w = self.window
        keys = w.other_curves.keys()
        if not keys or w.curve_view.pixel_size() is None:
            return "no other curve"
        key = keys[int(self.rng.integers(len(keys)))]
        xy = w.other_curves.sampler_of(key).xy
        x0, x1, y0, y1 = w.curve_view.view_rect()
        inside = np.flatnonzero((xy[:, 0] > x0) & (xy[:, 0] < x1) & (xy[:, 1] > y0) & (xy[:, 1] < y1))
        if not inside.size:
            return "not in view"
        drive.click(w.curve_plot, _xy_point(w, xy[int(self.rng.choice(inside))]))
        return f"active {w.document.drawing.active}"

    def curve_line_drag(self):
        w = self.window
        if w.curve_view.pixel_size() is None or not w.curve_view.curve_item.isVisible():
            return "no line"
        sampler = w.curve_view.sampler
        scale = np.asarray(w.curve_view.view_box.viewPixelSize())
        x0, x1, y0, y1 = w.curve_view.view_rect()
        points = w.curve.points
        for index in self.rng.permutation(len(sampler.xy))[:40]:
            xy = sampler.xy[index]
            if not (x0 < xy[0] < x1 and y0 < xy[1] < y1) or np.hypot(*((points - xy) / scale).T).min() < 20:
                continue
            if distance_px(sampler.xy, sampler.connect, xy, scale) > 1:
                continue
            start = _xy_point(w, xy)
            end = start + QtCore.QPoint(*(int(v) for v in self.rng.integers(-60, 61, size=2)))
            ending = self.user.drag_maybe_escaped(w.curve_plot, start, end, lambda: w.document.drawing, "drawing")
            return f"line drag{ending}"
        return "not in view"


__all__ = ["DrawingRules", "check_drawing"]
