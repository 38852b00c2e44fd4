"""The random user's rules and invariant for precise input (see ``random_user.py``): the tables,
snapping, Shift-drags and the tracing image.

Rules, each with real input on the widgets and plots: type into a cell of the
points or knots table through its editor (good text, and bad text that must
change nothing), click a row, toggle View ▸ Snap to grid and type a grid
spacing, drag a point or a knot with snapping on (the point lands on the grid),
Shift-drag a point (one coordinate stays), set a background image (now and then
a file that is not an image) and change its placement, clear it.

The invariant: the tables show the document's curve (their rows, and the row
selected is the plots' selection), the grid is drawn only while snapping is on,
and the image item shows the document's background.
"""

from __future__ import annotations

import os

import numpy as np
from PySide6 import QtCore, QtGui, QtWidgets
from PySide6.QtTest import QTest

from bspline_editor.app import drive
from bspline_editor.editing.knot_drag import knot_range
from random_rules import Rules
from bspline_editor.editing.limits import MAX_COORDINATE

Key = QtCore.Qt.Key
LEFT = QtCore.Qt.MouseButton.LeftButton
NONE = QtCore.Qt.KeyboardModifier.NoModifier
SHIFT = QtCore.Qt.KeyboardModifier.ShiftModifier
EDIT = QtCore.Qt.ItemDataRole.EditRole

BAD_TEXT = ("abc", "", "nan", "inf", "-inf", "1e13", "-5e12", "1,2,3", "0x", "--1")
BAD_WEIGHT = ("0", "-1", "1e-5", "2000", "nan")


def check_precise(window) -> None:
    """The invariant, after every step."""
    doc = window.document
    curve = doc.curve
    dock = window.table_dock
    points, knots = dock.points_model, dock.knots_model
    assert points.curve is curve and knots.curve is curve, "the tables do not show the document's curve"
    assert points.rowCount() == curve.n and knots.rowCount() == len(curve.knots)
    selection = window.edit_gestures.selection
    for kind, view in (("point", dock.points_table), ("knot", dock.knots_table)):
        rows = [r.row() for r in view.selectionModel().selectedRows()]
        if selection is not None and selection[0] == kind:
            assert rows == [selection[1]], f"the {kind} table selects {rows}, the plots {selection}"
        else:
            assert rows == [], f"the {kind} table selects {rows}, the plots {selection}"
    snap = window.snap_controls
    assert snap.grid.isVisible() == snap.action.isChecked(), "the grid is drawn while snapping is off, or not while on"
    group = window.background_group
    background = doc.background
    assert group.item.isVisible() == (background is not None)
    if background is not None and group.state == "shown":
        rect = group.item.data_rect()
        loaded = group.item.loaded
        assert loaded.path == background.path
        assert (rect.left(), rect.top()) == (background.x, background.y)
        assert rect.width() == loaded.width * background.scale
        assert group.item.opacity() == background.opacity


def _on_step(value: float, step: float) -> bool:
    """``value`` is a multiple of ``step`` to rounding (of a large value, a few of its last bits)."""
    tolerance = max(1e-6, 8 * float(np.spacing(abs(value))) / step)
    return abs(value / step - round(value / step)) < tolerance


class PreciseRules(Rules):
    """The table, snapping and the tracing image."""

    RULES = (
        ("table_edit", 6),
        ("table_select", 3),
        ("snap_toggle", 2),
        ("snap_drag", 4),
        ("shift_drag", 3),
        ("background_set", 1),
        ("background_adjust", 2),
        ("background_clear", 1),
    )

    def __init__(self, user):
        super().__init__(user)
        self.image = os.path.join(user.folder, "trace.png")
        self.not_image = os.path.join(user.folder, "notes.png")
        picture = QtGui.QImage(30, 18, QtGui.QImage.Format.Format_RGB32)
        picture.fill(QtGui.QColor(200, 220, 255))
        assert picture.save(self.image)
        with open(self.not_image, "w", encoding="utf-8") as f:
            f.write("not an image")
        self._chosen = self.image
        self.window.file_actions.ask_background_path = lambda: self._chosen

    # -- helpers ------------------------------------------------------------------
    def _show_table(self) -> None:
        dock = self.window.table_dock
        if not dock.isVisible():
            dock.toggleViewAction().trigger()
            drive.pause(10)

    def _type(self, view, index, text: str) -> str:
        """Type ``text`` into the cell's editor and press Enter (the model's setData if no editor opened)."""
        view.scrollTo(index)
        view.setFocus()
        view.setCurrentIndex(index)
        if not view.model().flags(index) & QtCore.Qt.ItemFlag.ItemIsEditable:  # a fixed knot: the model refuses it
            view.model().setData(index, text, EDIT)
            return "setData"
        view.edit(index)
        drive.pause(5)
        editor = QtWidgets.QApplication.focusWidget()
        if not isinstance(editor, QtWidgets.QLineEdit):
            view.model().setData(index, text, EDIT)
            return "setData"
        editor.selectAll()
        if text:
            QTest.keyClicks(editor, text)
        else:
            QTest.keyClick(editor, Key.Key_Delete)
        QTest.keyClick(editor, Key.Key_Return)
        drive.pause(5)
        return "typed"

    def _good_knot(self, curve, j):
        try:
            rules = knot_range(curve, j)
        except ValueError:
            return None
        if not rules.lo < rules.hi:
            return None
        return rules.lo + (rules.hi - rules.lo) * (0.1 + 0.8 * self.rng.random())

    # -- the tables ---------------------------------------------------------------
    def table_edit(self):
        self._show_table()
        w = self.window
        dock = w.table_dock
        curve = w.curve
        before = curve
        if self.rng.random() < 0.6:
            view = dock.points_table
            row = int(self.rng.integers(curve.n))
            column = str(self.rng.choice(["x", "y", "w"]))
            good = self.rng.random() < 0.6
            if good:
                value = float(self.rng.uniform(0.2, 5.0)) if column == "w" else float(curve.points[row, "xy".index(column)] + self.rng.normal(0, 0.5))
                text = repr(value)
            else:
                text = str(self.rng.choice(BAD_WEIGHT if column == "w" and self.rng.random() < 0.5 else BAD_TEXT))
            dock.tabs.setCurrentWidget(view)
            how = self._type(view, view.model().index(row, view.model().column(column)), text)
            name = f"p{row} {column}"
        else:
            view = dock.knots_table
            row = int(self.rng.integers(len(curve.knots)))
            value = self._good_knot(curve, row)
            good = value is not None and self.rng.random() < 0.6
            if good:
                text = repr(value)
            elif value is not None and self.rng.random() < 0.5:  # beyond a neighbour: the order rule
                text = repr(float(curve.knots[min(row + 1, len(curve.knots) - 1)]) + 1.0)
                good = None  # refused unless the neighbour is the domain's end of a closed curve's copy: not checked
            else:
                text = str(self.rng.choice(BAD_TEXT))
                good = False
            dock.tabs.setCurrentWidget(view)
            how = self._type(view, view.model().index(row, 1), text)
            name = f"t{row}"
        if good is False:
            assert w.curve is before, f"bad text {text!r} for {name} changed the curve"
            assert w.statusBar().currentMessage(), "a refusal without a message"
        elif good:
            assert w.curve is before or w.document.undo_label().startswith("Edit "), "an accepted edit is not an undo step"
        return f"{name} <- {text!r} ({how}): {'refused' if w.curve is before else 'taken'}"

    def table_select(self):
        self._show_table()
        w = self.window
        dock = w.table_dock
        kind = "point" if self.rng.random() < 0.6 else "knot"
        view = dock.table(kind)
        dock.tabs.setCurrentWidget(view)
        rows = view.model().rowCount()
        if rows == 0:
            return "no rows"
        row = int(self.rng.integers(rows))
        index = view.model().index(row, 1)
        view.scrollTo(index)
        drive.pause(5)
        QTest.mouseClick(view.viewport(), LEFT, NONE, view.visualRect(index).center())
        drive.pause(5)
        assert w.edit_gestures.selection == (kind, row), f"row {row} selected {w.edit_gestures.selection}"
        return f"{kind} row {row}"

    # -- snapping -----------------------------------------------------------------
    def snap_toggle(self):
        w = self.window
        snap = w.snap_controls
        if self.rng.random() < 0.4:
            spin = snap.grid_spin if self.rng.random() < 0.5 else snap.knot_step_spin
            value = float(self.rng.choice([0.001, 0.05, 0.1, 0.25, 0.5, 1.0, 2.0]))
            spin.setFocus()
            spin.selectAll()
            QTest.keyClicks(spin, f"{value:g}")
            QTest.keyClick(spin, Key.Key_Return)
            drive.pause(5)
        snap.action.trigger()
        drive.pause(5)
        return f"snapping {'on' if snap.on else 'off'}, grid {snap.grid_spin.value():g}, step {snap.knot_step_spin.value():g}"

    def _point_drag(self, spread: int, modifiers=NONE):
        """Drag a control point on screen by up to ``spread`` pixels; ``(index, curve before, rows moved)``.

        The rows moved are those of the point grabbed (the top one of overlapping markers), if any.
        """
        w = self.window
        if w.document.fit is not None:
            return None, "no control points to drag in the through-points mode", []
        if w.document.drawing.entry.erbs is not None:
            return None, "a blending spline: its B-spline's control points are not shown to drag", []
        index, start = self.user.pick_visible("point")
        if index is None:
            return None, "no point on screen", []
        before = w.curve
        end = QtCore.QPoint(start.x() + int(self.rng.integers(-spread, spread + 1)), start.y() + int(self.rng.integers(-spread, spread + 1)))
        drive.drag(w.curve_plot, start, end, steps=5, wait_ms=12, modifiers=modifiers)
        moved = np.flatnonzero(np.any(w.curve.points != before.points, axis=1)) if w.curve.n == before.n else []
        return index, before, moved

    def snap_drag(self):
        snap = self.window.snap_controls
        if not snap.on:
            snap.action.trigger()
        if self.rng.random() < 0.4:
            self.user.gestures.knot_drag()
            return f"knot drag on step {snap.knot_step_spin.value():g}"
        index, before, moved = self._point_drag(120)
        if index is None:
            return before
        step = snap.grid_spin.value()
        for i in moved:
            x, y = self.window.curve.points[i]
            for v in (x, y):
                assert abs(v) == MAX_COORDINATE or _on_step(v, step), f"p{i} = ({x!r}, {y!r}) is off the grid {step}"
        return f"p{index}: moved {list(map(int, moved))}"

    def shift_drag(self):
        index, before, moved = self._point_drag(150, SHIFT)
        if index is None:
            return before
        for i in moved:
            a, b = before.points[i], self.window.curve.points[i]
            assert a[0] == b[0] or a[1] == b[1], f"a Shift-drag moved p{i} both ways: {a} -> {b}"
        return f"p{index}: moved {list(map(int, moved))}"

    # -- the tracing image ----------------------------------------------------------
    def _wait_loaded(self) -> None:
        self.user.qtbot.waitUntil(lambda: not self.window.background_group.loading, timeout=10000)
        drive.pause(5)

    def background_set(self):
        w = self.window
        self._chosen = self.not_image if self.rng.random() < 0.2 else self.image
        before = w.document.background
        w.file_actions.background_action.trigger()
        self._wait_loaded()
        if self._chosen == self.not_image:
            assert w.document.background == before, "a file that is not an image became the background"
            return "not an image: refused"
        return f"background {w.document.background}"

    def background_adjust(self):
        group = self.window.background_group
        if self.window.document.background is None:
            return "no background"
        spin = [group.x_spin, group.y_spin, group.scale_spin, group.opacity_spin][int(self.rng.integers(4))]
        spin.setFocus()
        QTest.keyClick(spin, Key.Key_Up if self.rng.random() < 0.5 else Key.Key_Down)
        drive.pause(5)
        return f"{spin.objectName()} = {spin.value():g}"

    def background_clear(self):
        button = self.window.background_group.clear_button
        QTest.mouseClick(button, LEFT)
        drive.pause(5)
        assert self.window.document.background is None
        return "cleared"
