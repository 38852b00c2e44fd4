"""A random user of the real window: seeded, replayable, with the invariants checked after every step.

:class:`RandomUser` picks rules at random (by weight) and performs each with real
mouse and keyboard events on the plots' viewports and the widgets: drags of
knots and points (small, onto a neighbour, past the ends, far outside the view,
Esc mid-drag), clicks, double-clicks, Ctrl+clicks, Delete, the degree typed or
stepped, closed, uniform knots, insertion, elevation, runs of undo and redo,
wheel zooms to extremes, pans, splitter moves (collapse included), window
resizes, the mathematics toggles, image export, save and load, the exports to
CAD (DXF spline, DXF polyline, SVG path) read back to the curve; the
construction's rules (``random_construction.py``): de Boor's construction, the
Bézier polygons and the blossom labels toggled, the levels shown, Animate t
started and stopped; the through-points mode's rules (``random_through_points.py``): the mode, data-point
drags, adding and deleting data points, the parametrization, the comparison,
importing a points file; precise input (``random_precise.py``): table cells
typed (good and bad text), rows selected, snapping toggled and drags with it
on, Shift-drags, a background image set, moved and cleared; and the weights'
rules (``random_weights.py``): weights typed into ``weightSpin`` (bad ones too)
or stepped by its arrows, Alt + wheel over a point (Esc now and then), the
weight labels, the basis kind, the circle example.

After every step :meth:`RandomUser.check` asserts that nothing raised and
nothing warned, that the curve is valid and within the editor's limits, that
the views show the document's curve, that the drawn curve lies on the true
curve within a pixel wherever it is on screen, that a construction shown is the
curve's at the cursor and ends at C(t), in the through-points mode
that the curve passes through its data points, and that the tables, the grid
and the tracing image show the document. At the end
:meth:`RandomUser.check_history` undoes all the way back (the first curve, bit
for bit) and redoes all the way (the last one). A failure names the seed, the
step and the last steps taken, so that ``BSPLINE_RANDOM_SEED`` replays it.

Later features add their rules with :meth:`RandomUser.rule`.
"""

from __future__ import annotations

import gc
import math
import os
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from PySide6 import QtCore
from PySide6.QtTest import QTest

from bspline_editor import io
from bspline_editor.app import drive
from bspline_editor.core import Curve
from bspline_editor.editing.limits import editable_problem
from plot_checks import drawn_curve_error_px
from random_construction import add_construction_rules, check_construction
from random_precise import add_precise_rules, check_precise
from random_through_points import add_through_points_rules, check_through_points
from random_weights import add_weight_rules, check_weights

CTRL = QtCore.Qt.KeyboardModifier.ControlModifier
SHIFT = QtCore.Qt.KeyboardModifier.ShiftModifier
NONE = QtCore.Qt.KeyboardModifier.NoModifier
Key = QtCore.Qt.Key

#: What Qt's offscreen platform says of itself (not a fault of ours): not counted as warnings.
QT_PLATFORM_NOTES = ("This plugin does not support",)

#: Rules that would make the curve grow are skipped beyond these (the run stays fast).
MAX_POINTS = 160
MAX_DEGREE = 7


def same_bits(a: Curve, b: Curve) -> bool:
    """Equal to the last bit: degree, kind, points and knots (and weights where curves have them)."""
    parts = ("points", "knots", "weights")
    return (
        a.degree == b.degree
        and a.closed == b.closed
        and all(
            np.asarray(getattr(a, p)).tobytes() == np.asarray(getattr(b, p)).tobytes()
            for p in parts
            if hasattr(a, p) and hasattr(b, p)
        )
    )


@dataclass
class Rule:
    name: str
    weight: float
    run: Callable[[], str | None]


@dataclass
class Step:
    index: int
    rule: str
    detail: str = ""


class RunFailure(AssertionError):
    pass


@dataclass
class RandomUser:
    """Random real input on ``window``; ``seed`` makes it replayable; files go to ``folder``."""

    window: object
    qtbot: object
    seed: int
    folder: str
    log: list = field(default_factory=list)

    def __post_init__(self):
        self.rng = np.random.default_rng(self.seed)
        self.rules: list[Rule] = []
        self.counts: dict[str, int] = {}
        self.qt_messages: list[str] = []  # Qt's warnings during a step (see _qt_message)
        self._previous_handler = None
        self.base = self.window.curve  # the curve after the last replace: where undo leads
        w = self.window
        w.edit_actions.ask_knot_value = lambda lo, hi, suggested: self._knot_answer(lo, hi)
        w.file_actions.ask_save_changes = lambda doing: "discard"
        w.file_actions.show_error = lambda title, message: self._note(f"error shown: {title}: {message[:80]}")
        for name, weight in (
            ("point_drag", 10),
            ("knot_drag", 10),
            ("cursor_drag", 2),
            ("click_select", 4),
            ("click_empty", 2),
            ("double_click_axis", 3),
            ("double_click_knot", 1),
            ("double_click_curve", 3),
            ("ctrl_click_add", 3),
            ("delete_selected", 3),
            ("degree_typed", 2),
            ("degree_arrows", 2),
            ("closed_toggle", 2),
            ("uniform_knots", 1),
            ("insert_knot_keys", 2),
            ("elevate_keys", 1),
            ("undo_run", 5),
            ("redo_run", 3),
            ("wheel_zoom", 4),
            ("pan", 3),
            ("fit_keys", 2),
            ("splitter", 2),
            ("resize", 1),
            ("math_toggle", 3),
            ("export_image", 1),
            ("save_and_load", 1),
            ("export_cad", 1),
        ):
            self.rule(name, weight, getattr(self, f"_{name}"))
        add_through_points_rules(self)
        add_construction_rules(self)
        add_precise_rules(self)
        add_weight_rules(self)

    # -- running ----------------------------------------------------------------
    def rule(self, name: str, weight: float, run: Callable[[], str | None]) -> None:
        """Add a rule: ``run()`` does one user action with real events; it returns a note (or None)."""
        self.rules.append(Rule(name, float(weight), run))

    @property
    def idle_steps(self) -> int:
        """Steps that found nothing to act on (e.g. no point on screen even after fitting)."""
        return sum(1 for s in self.log if s.detail.startswith(("no ", "not in view")))

    def run(self, steps: int) -> dict:
        """``steps`` random steps, each followed by :meth:`check`; then :meth:`check_history`. Returns the counts."""
        weights = np.array([r.weight for r in self.rules])
        weights = weights / weights.sum()
        previous = QtCore.qInstallMessageHandler(self._qt_message)
        self._previous_handler = previous
        try:
            self._run(steps, weights)
        finally:
            QtCore.qInstallMessageHandler(previous)
        return dict(self.counts)

    def _qt_message(self, kind, context, message: str) -> None:
        """Qt's warnings count as failures (a painter not active, a bad geometry), but for the offscreen
        platform's own notes."""
        if kind != QtCore.QtMsgType.QtDebugMsg and not message.startswith(QT_PLATFORM_NOTES):
            self.qt_messages.append(message)
        if self._previous_handler is not None:
            self._previous_handler(kind, context, message)

    def _run(self, steps: int, weights: np.ndarray) -> None:
        for i in range(steps):
            if i % 50 == 49:
                gc.collect()  # between steps, with nothing of Qt on the stack (see conftest)
            rule = self.rules[int(self.rng.choice(len(self.rules), p=weights))]
            self.log.append(Step(i, rule.name))
            self._guarded(i, rule.name, rule.run)
            self.counts[rule.name] = self.counts.get(rule.name, 0) + 1
        self._guarded(steps, "check_history", self.check_history)

    def _guarded(self, i: int, name: str, run) -> None:
        try:
            with self.qtbot.capture_exceptions() as raised:
                note = run()
                if note:
                    self.log[-1].detail = note
                drive.pause(5)
            if raised:
                kind, value, _ = raised[0]
                raise RunFailure(f"{kind.__name__} in a Qt handler: {value}")
            if self.qt_messages:
                messages, self.qt_messages = self.qt_messages, []
                raise RunFailure(f"Qt warned: {messages[0]!r} ({len(messages)} messages)")
            if name != "check_history":
                self.check()
        except Exception as exc:
            raise RunFailure(self._report(i, name, exc)) from exc

    def _report(self, i: int, name: str, exc: Exception) -> str:
        tail = "\n".join(f"  {s.index:5d} {s.rule:<20} {s.detail}" for s in self.log[-15:])
        return (
            f"random use failed at step {i} ({name}) with seed {self.seed}: {type(exc).__name__}: {exc}\n"
            f"replay: BSPLINE_RANDOM_SEED={self.seed} BSPLINE_RANDOM_STEPS={i + 1} python -m pytest tests/test_random_use.py\n"
            f"last steps:\n{tail}"
        )

    def _note(self, text: str) -> None:
        if self.log:
            self.log[-1].detail = (self.log[-1].detail + "; " + text).strip("; ")

    # -- invariants -------------------------------------------------------------
    def check(self) -> None:
        w = self.window
        doc = w.document
        curve = doc.curve
        assert doc.gesture is None, "a drag is still going on after its release"
        again = Curve(curve.points, curve.degree, curve.knots, curve.closed, **self._weights(curve))
        assert again == curve, "the curve does not validate"
        assert editable_problem(curve) is None, editable_problem(curve)
        assert w.side_menu.degree_spin.value() == curve.degree
        assert w.side_menu.n_label.text() == str(curve.n)
        for view in (w.basis_view, w.curve_view):
            if view.pixel_size() is not None:
                assert view.shows(curve), f"{type(view).__name__} does not show the document's curve"
        self.check_drawn_curve()
        check_through_points(w)
        check_construction(w)
        check_precise(w)
        check_weights(w)

    @staticmethod
    def _weights(curve) -> dict:
        return {"weights": curve.weights}  # all ones, equal, or a rational curve's: the curve keeps them all

    def check_drawn_curve(self, tolerance_px: float = 1.0) -> None:
        """The drawn polyline lies on the true curve within ``tolerance_px`` where it is on screen."""
        worst = drawn_curve_error_px(self.window)
        assert worst <= tolerance_px, f"the drawn curve is {worst:.3g} px off the true curve"

    def check_history(self) -> None:
        """Undo all the way: the first curve, bit for bit; redo all the way: the last one."""
        doc = self.window.document
        while doc.redo():  # a run that ended with undos: the last curve is at the end of the redo stack
            pass
        last = doc.curve
        steps = 0
        while doc.undo():
            steps += 1
        assert same_bits(doc.curve, self.base), "undo all the way does not give the first curve"
        while doc.redo():
            steps -= 1
        assert steps == 0 and same_bits(doc.curve, last), "redo all the way does not give the last curve"

    # -- helpers ----------------------------------------------------------------------
    def _pick(self, n: int) -> int:
        return int(self.rng.integers(n))

    def _in_viewport(self, plot, point: QtCore.QPoint | None) -> bool:
        if point is None:
            return False
        rect = plot.viewport().rect()
        return rect.adjusted(4, 4, -4, -4).contains(point)

    def _point_on_screen(self, index: int) -> QtCore.QPoint | None:
        view = self.window.curve_view
        if view.pixel_size() is None or index >= len(view.point_markers):
            return None  # a collapsed plot: nothing to grab
        return drive.viewport_point(self.window.curve_plot, view.point_scene_position(index))

    def _knot_on_screen(self, index: int) -> QtCore.QPoint | None:
        view = self.window.basis_view
        if view.pixel_size() is None or index >= len(view.knot_dots):
            return None
        return drive.viewport_point(self.window.basis_plot, view.knot_scene_position(index))

    def _visible(self, positions, plot) -> np.ndarray:
        """Indices of ``positions`` (viewport points or None) that a user can reach on screen."""
        return np.array([i for i, p in enumerate(positions) if self._in_viewport(plot, p)], dtype=int)

    def _pick_visible(self, kind: str) -> tuple[int | None, QtCore.QPoint | None]:
        """A control point (``"point"``) or a knot dot (``"knot"``) on screen; if none is, the user fits the view first."""
        w = self.window
        for attempt in range(2):
            if kind == "point":
                plot, positions = w.curve_plot, [self._point_on_screen(i) for i in range(w.curve.n)]
            else:
                plot, positions = w.basis_plot, [self._knot_on_screen(i) for i in range(len(w.curve.knots))]
            visible = self._visible(positions, plot)
            if visible.size:
                index = int(self.rng.choice(visible))
                return index, positions[index]
            if attempt == 0:
                if plot.viewport().height() < 20:
                    self._note("drag the splitter back first")
                    self._move_splitter(self.window.splitter.height() // 2)
                self._note("fit the view first")
                self._fit_keys()
        return None, None

    def _random_viewport_point(self, plot) -> QtCore.QPoint:
        rect = plot.viewport().rect()
        return QtCore.QPoint(int(self.rng.integers(5, max(6, rect.width() - 5))), int(self.rng.integers(5, max(6, rect.height() - 5))))

    def _drag(self, plot, start: QtCore.QPoint, end: QtCore.QPoint, escape_at: int | None = None, steps: int = 5) -> bool:
        """Press, ``steps`` moves, release; Esc after move ``escape_at``. True if Esc met a drag in progress."""
        escaped = False
        drive.press(plot, start)
        drive.pause(12)
        for i in range(1, steps + 1):
            f = i / steps
            drive.move(plot, QtCore.QPoint(round(start.x() + (end.x() - start.x()) * f), round(start.y() + (end.y() - start.y()) * f)))
            drive.pause(12)
            if escape_at == i:
                escaped = self.window.document.gesture is not None
                QTest.keyClick(self.window, Key.Key_Escape)
                drive.pause(5)
        drive.release(plot, end)
        drive.pause(12)
        return escaped

    def _key(self, key, modifiers=NONE) -> None:
        QTest.keyClick(self.window.curve_plot, key, modifiers)
        drive.pause(5)

    def _knot_answer(self, lo: float, hi: float):
        if self.rng.random() < 0.15:
            return None  # the user cancels the dialog
        return float(lo + (hi - lo) * self.rng.random())

    def _too_big(self) -> bool:
        c = self.window.curve
        return c.n >= MAX_POINTS or len(c.knots) >= MAX_POINTS + 2 * MAX_DEGREE

    # -- rules: drags --------------------------------------------------------------------
    def _drag_end(self, start: QtCore.QPoint, neighbour: QtCore.QPoint | None, horizontal: bool) -> tuple[QtCore.QPoint, str]:
        kind = self.rng.choice(["small", "neighbour", "past", "far"])
        if kind == "small":
            d = self.rng.integers(-25, 26, size=2)
        elif kind == "neighbour" and neighbour is not None:
            d = np.array([neighbour.x() - start.x(), neighbour.y() - start.y()])
        elif kind == "past":
            d = np.array([int(self.rng.choice([-1, 1])) * int(self.rng.integers(300, 1500)), int(self.rng.integers(-200, 200))])
        else:
            d = self.rng.integers(-4000, 4000, size=2)
        if horizontal:
            d[1] = int(self.rng.integers(-30, 30))  # a knot drag ignores the vertical
        return QtCore.QPoint(start.x() + int(d[0]), start.y() + int(d[1])), str(kind)

    def _point_drag(self):
        w = self.window
        index, start = self._pick_visible("point")
        if index is None:
            return "no point on screen"
        other = self._point_on_screen((index + 1) % w.curve.n)
        end, kind = self._drag_end(start, other, horizontal=False)
        escape = int(self.rng.integers(1, 5)) if self.rng.random() < 0.15 else None
        before = w.curve
        escaped = self._drag(w.curve_plot, start, end, escape)
        self._note(f"p{index} {kind}{' esc' if escape else ''}{' (before the drag began)' if escape and not escaped else ''}")
        if escaped:
            assert w.curve is before, "Esc did not put the point back"
        return None

    def _knot_drag(self):
        w = self.window
        knots = w.curve.knots
        index, start = self._pick_visible("knot")
        if index is None:
            return "no knot on screen"
        neighbour = self._knot_on_screen(min(len(knots) - 1, index + 1)) if self.rng.random() < 0.5 else self._knot_on_screen(max(0, index - 1))
        end, kind = self._drag_end(start, neighbour, horizontal=True)
        escape = int(self.rng.integers(1, 5)) if self.rng.random() < 0.15 else None
        before = w.curve
        escaped = self._drag(w.basis_plot, start, end, escape)
        self._note(f"t{index} {kind}{' esc' if escape else ''}{' (before the drag began)' if escape and not escaped else ''}")
        if escaped:
            assert w.curve is before, "Esc did not put the knot back"
        return None

    def _cursor_drag(self):
        w = self.window
        box = w.basis_view.view_box
        scene = box.mapViewToScene(QtCore.QPointF(w.math.t, 0.6))
        start = drive.viewport_point(w.basis_plot, scene)
        if not self._in_viewport(w.basis_plot, start):
            return "cursor not in view"
        end = QtCore.QPoint(start.x() + int(self.rng.integers(-300, 300)), start.y())
        self._drag(w.basis_plot, start, end)
        return f"t = {w.math.t:.4g}"

    # -- rules: clicks ------------------------------------------------------------------------
    def _click_select(self):
        w = self.window
        if self.rng.random() < 0.5:
            index, point = self._pick_visible("point")
            if index is None:
                return "no point on screen"
            drive.click(w.curve_plot, point)
            return f"point {index} -> {w.edit_gestures.selection}"
        index, point = self._pick_visible("knot")
        if index is None:
            return "no knot on screen"
        drive.click(w.basis_plot, point)
        return f"knot {index} -> {w.edit_gestures.selection}"

    def _click_empty(self):
        plot = self.window.curve_plot if self.rng.random() < 0.5 else self.window.basis_plot
        drive.click(plot, self._random_viewport_point(plot))
        return f"selection {self.window.edit_gestures.selection}"

    def _double_click_axis(self):
        if self._too_big():
            return "too big"
        w = self.window
        box = w.basis_view.view_box
        (t0, t1), _ = box.viewRange()
        t = t0 + (t1 - t0) * self.rng.random()
        point = drive.viewport_point(w.basis_plot, box.mapViewToScene(QtCore.QPointF(t, 0.0)))
        drive.double_click(w.basis_plot, point)
        return f"t ~ {t:.4g}, n = {w.curve.n}"

    def _double_click_knot(self):
        if self._too_big():
            return "too big"
        w = self.window
        index, point = self._pick_visible("knot")
        if index is None:
            return "no knot on screen"
        drive.double_click(w.basis_plot, point)
        return f"knot {index}, n = {w.curve.n}"

    def _double_click_curve(self):
        if self._too_big():
            return "too big"
        w = self.window
        if w.curve_view.pixel_size() is None:
            return "no curve plot"
        sampler = w.curve_view.sampler
        k = self._pick(len(sampler.t))
        xy = sampler.xy[k]
        point = drive.viewport_point(w.curve_plot, w.curve_view.view_box.mapViewToScene(QtCore.QPointF(*xy)))
        if not self._in_viewport(w.curve_plot, point):
            return "not in view"
        near = float(sampler.t[k])
        drive.double_click(w.curve_plot, point)
        return f"near t = {near:.4g}, n = {w.curve.n}"

    def _ctrl_click_add(self):
        if self._too_big():
            return "too big"
        plot = self.window.curve_plot
        drive.click(plot, self._random_viewport_point(plot), modifiers=CTRL)
        return f"n = {self.window.curve.n}"

    def _delete_selected(self):
        self._key(Key.Key_Delete)
        return self.window.statusBar().currentMessage()[:60]

    # -- rules: structure ---------------------------------------------------------------
    def _degree_typed(self):
        spin = self.window.side_menu.degree_spin
        value = int(self.rng.integers(spin.minimum(), min(spin.maximum(), MAX_DEGREE) + 1))
        spin.setFocus()
        spin.selectAll()
        QTest.keyClicks(spin, str(value))
        QTest.keyClick(spin, Key.Key_Return)
        drive.pause(5)
        return f"typed {value} -> d = {self.window.curve.degree}"

    def _degree_arrows(self):
        spin = self.window.side_menu.degree_spin
        up = self.rng.random() < 0.5 and spin.value() < MAX_DEGREE
        spin.setFocus()
        QTest.keyClick(spin, Key.Key_Up if up else Key.Key_Down)
        drive.pause(5)
        return f"d = {self.window.curve.degree}"

    def _closed_toggle(self):
        box = self.window.side_menu.closed_toggle
        QTest.mouseClick(box, QtCore.Qt.MouseButton.LeftButton, NONE, QtCore.QPoint(6, box.height() // 2))
        return f"closed = {self.window.curve.closed}"

    def _uniform_knots(self):
        QTest.mouseClick(self.window.side_menu.uniform_button, QtCore.Qt.MouseButton.LeftButton)
        return None

    def _insert_knot_keys(self):
        if self._too_big():
            return "too big"
        self._key(Key.Key_K, CTRL)
        return f"n = {self.window.curve.n}"

    def _elevate_keys(self):
        c = self.window.curve
        if c.degree >= MAX_DEGREE or self._too_big() or c.n > MAX_POINTS // 2:
            return "skipped"
        self._key(Key.Key_D, CTRL | SHIFT)
        return f"d = {self.window.curve.degree}, n = {self.window.curve.n}"

    # -- rules: history ------------------------------------------------------------------
    def _undo_run(self):
        k = int(self.rng.integers(1, 6))
        for _ in range(k):
            self._key(Key.Key_Z, CTRL)
        return f"{k} x undo"

    def _redo_run(self):
        k = int(self.rng.integers(1, 6))
        for _ in range(k):
            self._key(Key.Key_Z, CTRL | SHIFT)
        return f"{k} x redo"

    # -- rules: the view ------------------------------------------------------------------
    def _wheel_zoom(self):
        plot = self.window.curve_plot if self.rng.random() < 0.6 else self.window.basis_plot
        notches = int(self.rng.choice([-1, 1])) * int(self.rng.integers(1, 40))
        point = self._random_viewport_point(plot)
        for _ in range(abs(notches) // 4 + 1):
            drive.wheel(plot, point, int(math.copysign(4, notches)))
            drive.pause(3)
        box = plot.getPlotItem().getViewBox()
        (x0, x1), _ = box.viewRange()
        return f"{'curve' if plot is self.window.curve_plot else 'basis'} {notches:+d} notches, width {x1 - x0:.3g}"

    def _pan(self):
        plot = self.window.curve_plot if self.rng.random() < 0.5 else self.window.basis_plot
        start = self._random_viewport_point(plot)
        end = QtCore.QPoint(start.x() + int(self.rng.integers(-400, 400)), start.y() + int(self.rng.integers(-300, 300)))
        self._drag(plot, start, end)
        return None

    def _fit_keys(self):
        self._key(Key.Key_0, CTRL)
        self.window.view_menu.actions()[1].trigger()  # View > Fit basis functions (no shortcut)
        drive.pause(5)
        return None

    def _splitter(self):
        splitter = self.window.splitter
        total = splitter.height()
        self._move_splitter(int(self.rng.choice([0, total, int(self.rng.integers(0, max(1, total)))])))
        return f"sizes {splitter.sizes()}"

    def _move_splitter(self, target: int) -> None:
        """Drag the handle between the plots to ``target`` pixels from the splitter's top, with the mouse."""
        splitter = self.window.splitter
        handle = splitter.handle(1)
        start = QtCore.QPoint(handle.width() // 2, handle.height() // 2)
        delta = target - handle.y()
        QTest.mousePress(handle, QtCore.Qt.MouseButton.LeftButton, NONE, start)
        drive.pause(10)
        for f in (0.3, 0.7, 1.0):
            QTest.mouseMove(handle, QtCore.QPoint(start.x(), start.y() + int(delta * f)))
            drive.pause(10)
        QTest.mouseRelease(handle, QtCore.Qt.MouseButton.LeftButton, NONE, QtCore.QPoint(start.x(), start.y() + delta))
        drive.pause(15)

    def _resize(self):
        width, height = int(self.rng.integers(500, 1600)), int(self.rng.integers(380, 1000))
        self.window.resize(width, height)
        drive.pause(20)
        return f"{width}x{height}"

    def _math_toggle(self):
        controls = self.window.math_controls
        boxes = [controls.cursor_box, controls.tangent_box, controls.second_box, controls.comb_box, controls.hover_box]
        choice = self._pick(len(boxes) + 1)
        if choice == len(boxes):
            controls.derivative_combo.setCurrentIndex(self._pick(3))
            return f"basis derivative {controls.derivative_combo.currentIndex()}"
        box = boxes[choice]
        QTest.mouseClick(box, QtCore.Qt.MouseButton.LeftButton, NONE, QtCore.QPoint(6, box.height() // 2))
        return f"{box.text()} -> {box.isChecked()}"

    # -- rules: files -------------------------------------------------------------------------
    def _export_image(self):
        part = str(self.rng.choice(["both", "basis", "curve"]))
        ext = ".svg" if self.rng.random() < 0.3 else ".png"
        path = os.path.join(self.folder, f"export{ext}")
        ok = self.window.file_actions.export_image(path, part, (240, 180))
        if ok:
            assert os.path.getsize(path) > 0
        return f"{part}{ext}: {'written' if ok else 'refused'}"

    def _save_and_load(self):
        w = self.window
        path = os.path.join(self.folder, "random.bspline.json")
        curve = w.curve
        assert w.file_actions.save_as(path)
        assert same_bits(io.load(path), curve)
        assert w.file_actions.open(path)
        assert same_bits(w.curve, curve)
        self.base = w.curve  # opening clears the history
        return f"n = {curve.n}, d = {curve.degree}"

    def _export_cad(self):
        """File ▸ Export ▸ DXF spline, DXF polyline and SVG path, the dialogs answered; each file reads back to the curve."""
        from exchange_checks import curve_fine, distance_to_polyline, svg_chain, svg_path_data

        w = self.window
        fa = w.file_actions
        curve = w.curve
        size = float(np.hypot(*np.ptp(curve.points, axis=0))) or 1.0
        name = {"Export DXF spline": "cad.dxf", "Export DXF polyline": "cad-polyline.dxf", "Export SVG path": "cad.svg"}
        paths = {}
        fa.ask_save_path = lambda caption, suggested, filters: paths.setdefault(caption, os.path.join(self.folder, name[caption]))
        fa.ask_polyline_tolerance = lambda suggested: suggested
        fa.export_dxf_action.trigger()
        (back,) = io.import_dxf(paths["Export DXF spline"])
        t = np.linspace(*curve.domain, 257)
        assert back.domain == curve.domain and np.abs(back.evaluate(t) - curve.evaluate(t)).max() <= 1e-12 * size
        fa.export_dxf_polyline_action.trigger()
        result = fa.last_export
        import ezdxf

        (pl,) = ezdxf.readfile(paths["Export DXF polyline"]).modelspace().query("LWPOLYLINE")
        vertices = np.array(list(pl.vertices()))
        if pl.closed:
            vertices = np.concatenate([vertices, vertices[:1]])
        assert result.max_deviation <= result.tolerance
        assert distance_to_polyline(curve.evaluate(np.linspace(*curve.domain, 2001)), vertices).max() <= 1.001 * result.tolerance
        fa.export_svg_action.trigger()
        svg = fa.last_export
        with open(paths["Export SVG path"], encoding="utf-8") as f:
            chain = svg_chain(svg_path_data(f.read()))
        ends = np.array([c[-1] for c in chain])
        if svg.exact:  # a segment a span, from the Bezier pieces: each ends on the curve's point at a knot
            lo, hi = curve.domain
            at_knots = curve.evaluate(np.unique(curve.knots[(curve.knots >= lo) & (curve.knots <= hi)]))
            gaps = np.hypot(*(ends[:, None, :] - at_knots[None, :, :]).transpose(2, 0, 1)).min(axis=1)
            assert gaps.max() <= 1e-9 * size, f"an exact SVG segment ends {gaps.max():.3g} off the curve's knot points"
        else:  # cubics within the tolerance: their ends lie on the curve
            slack = 1.1 * svg.tolerance
            assert distance_to_polyline(ends, curve_fine(curve, slack / 10)).max() <= slack
        assert "Exported SVG path" in w.statusBar().currentMessage()
        return f"d = {curve.degree}, n = {curve.n}: polyline {result.count} vertices, svg {svg.count} segments"
