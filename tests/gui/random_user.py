"""A random user of the real window: seeded, replayable, with the invariants checked after every step.

:class:`RandomUser` picks rules at random (by weight) and performs each with real
mouse and keyboard events on the plots' viewports and the widgets: drags of
knots and points (small, onto a neighbour, past the ends, far outside the view,
Esc mid-drag), clicks, double-clicks, Ctrl+clicks, Delete, the degree typed or
stepped, closed, uniform knots, insertion, elevation, runs of undo and redo,
wheel zooms to extremes, pans, splitter moves (collapse included), window
resizes, the mathematics toggles, the wheel over the side menu (it scrolls, and
no box without the focus changes), image export, save and load, the exports to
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
weight labels, the basis kind, the circle example; and large imports
(``random_imports.py``): File ▸ Import DXF… of many splines finished, and
imports cancelled in their progress dialog; and a drawing of many curves
(``random_drawing.py``): curves added, duplicated, deleted, reordered, hidden,
made active by a row, by Tab and by a click on their line, and moved whole; and the joins
(``random_joins.py``): Edit ▸ Join…, Blend…, Merge with… and Split at cursor, and their undo; and blending
splines (``random_erbs.py``): Edit ▸ Make blending spline, a local point dragged, α, β, γ, λ typed, Make B-spline.

After every step :meth:`RandomUser.check` asserts that nothing raised and
nothing warned, that the curve is valid and within the editor's limits, that
the views show the document's curve, that the drawn curve lies on the true
curve within a pixel wherever it is on screen, that a construction shown is the
curve's at the cursor and ends at C(t), in the through-points mode
that the curve passes through its data points, and that the tables, the grid
and the tracing image show the document, and that a blending spline is drawn where it is with
the panel's numbers the core's. At the end
:meth:`RandomUser.check_history` undoes all the way back (the first curve, bit
for bit) and redoes all the way (the last one). A failure names the seed, the
step and the last steps taken, so that ``BSPLINE_RANDOM_SEED`` replays it.

The rules live in families by what they touch, each a :class:`random_rules.Rules`
with its table of names and weights: the mouse on the plots
(``random_gestures.py``), the structure and the history (``random_structure.py``),
the view (``random_view.py``), files (``random_files.py``), and the four above.
:class:`RandomUser` runs them, checks the invariants and offers the helpers they
share (``pick_visible``, ``drag``, ``drag_end``, ``fit_view``, ...). A later
feature adds a family at the end of the list in :meth:`RandomUser.__post_init__`.
"""

from __future__ import annotations

import gc
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from PySide6 import QtCore
from PySide6.QtTest import QTest

from bspline_editor.app import drive
from bspline_editor.core import Curve
from bspline_editor.editing.limits import editable_problem
from plot_checks import drawn_curve_error_px
from random_construction import ConstructionRules, check_construction
from random_drawing import DrawingRules, check_drawing
from random_erbs import ErbsRules, check_erbs
from random_files import FileRules
from random_gestures import GestureRules
from random_imports import ImportRules
from random_joins import JoinRules
from random_precise import PreciseRules, check_precise
from random_rules import MAX_DEGREE, MAX_POINTS, NONE, Key, same_bits
from random_structure import StructureRules
from random_through_points import ThroughPointsRules, check_through_points
from random_view import ViewRules
from random_weights import WeightRules, check_weights

__all__ = ["MAX_DEGREE", "MAX_POINTS", "RandomUser", "RunFailure", "same_bits"]


#: What Qt's offscreen platform says of itself (not a fault of ours): not counted as warnings.
QT_PLATFORM_NOTES = ("This plugin does not support",)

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
        self.base = self.window.curve  # the active curve after the last replace: where undo leads (see ``base``)
        w = self.window
        w.edit_actions.ask_knot_value = lambda lo, hi, suggested: self._knot_answer(lo, hi)
        w.file_actions.ask_save_changes = lambda doing: "discard"
        w.file_actions.show_error = lambda title, message: self.note(f"error shown: {title}: {message[:80]}")
        # the order of the families fixes the sequence a seed replays: append, never reorder
        self.gestures = GestureRules.register(self)
        for family in (
            StructureRules, ViewRules, FileRules, ThroughPointsRules, ConstructionRules, PreciseRules, WeightRules, ImportRules,
            DrawingRules, JoinRules, ErbsRules,
        ):  # fmt: skip
            family.register(self)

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
            f"replay: BSPLINE_RANDOM_SEED={self.seed} BSPLINE_RANDOM_STEPS={i + 1} python -m pytest tests/gui/test_random_use.py\n"
            f"last steps:\n{tail}"
        )

    def note(self, text: str) -> None:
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
        check_drawing(w)
        check_erbs(w)

    @staticmethod
    def _weights(curve) -> dict:
        return {"weights": curve.weights}  # all ones, equal, or a rational curve's: the curve keeps them all

    def check_drawn_curve(self, tolerance_px: float = 1.0) -> None:
        """The drawn polyline lies on the true curve within ``tolerance_px`` where it is on screen."""
        worst = drawn_curve_error_px(self.window)
        assert worst <= tolerance_px, f"the drawn curve is {worst:.3g} px off the true curve"

    @property
    def base(self) -> Curve:
        """The active curve after the last replace (a new, opened or loaded document): what undo all the way back
        gives at the place in the list that curve had (making a curve active is no undo step, so undo all the way
        leaves active the curve the first edit found active)."""
        return self._base

    @base.setter
    def base(self, curve: Curve) -> None:
        self._base, self._base_at = curve, self.window.document.drawing.active

    def check_history(self) -> None:
        """Undo all the way: the first curve, bit for bit; redo all the way: the last one."""
        doc = self.window.document
        while doc.redo():  # a run that ended with undos: the last curve is at the end of the redo stack
            pass
        last = doc.curve
        steps = 0
        while doc.undo():
            steps += 1
        assert same_bits(doc.drawing.curves[self._base_at].curve, self.base), "undo all the way does not give the first curve"
        while doc.redo():
            steps -= 1
        assert steps == 0 and same_bits(doc.curve, last), "redo all the way does not give the last curve"

    # -- helpers, for the rule families ------------------------------------------------
    def fit_view(self) -> None:
        """View > Fit both plots (Ctrl+0, and the basis plot's menu entry, which has no shortcut)."""
        self.key(Key.Key_0, QtCore.Qt.KeyboardModifier.ControlModifier)
        self.window.view_menu.actions()[1].trigger()
        drive.pause(5)

    def pick(self, n: int) -> int:
        return int(self.rng.integers(n))

    def in_viewport(self, plot, point: QtCore.QPoint | None) -> bool:
        if point is None:
            return False
        rect = plot.viewport().rect()
        return rect.adjusted(4, 4, -4, -4).contains(point)

    def point_on_screen(self, index: int) -> QtCore.QPoint | None:
        view = self.window.curve_view
        if view.pixel_size() is None or index >= len(view.point_markers):
            return None  # a collapsed plot: nothing to grab
        return drive.viewport_point(self.window.curve_plot, view.point_scene_position(index))

    def knot_on_screen(self, index: int) -> QtCore.QPoint | None:
        view = self.window.basis_view
        if view.pixel_size() is None or index >= len(view.knot_dots):
            return None
        return drive.viewport_point(self.window.basis_plot, view.knot_scene_position(index))

    def visible(self, positions, plot) -> np.ndarray:
        """Indices of ``positions`` (viewport points or None) that a user can reach on screen."""
        return np.array([i for i, p in enumerate(positions) if self.in_viewport(plot, p)], dtype=int)

    def pick_visible(self, kind: str) -> tuple[int | None, QtCore.QPoint | None]:
        """A control point (``"point"``) or a knot dot (``"knot"``) on screen; if none is, the user fits the view first."""
        w = self.window
        for attempt in range(2):
            if kind == "point":
                plot, positions = w.curve_plot, [self.point_on_screen(i) for i in range(w.curve.n)]
            else:
                plot, positions = w.basis_plot, [self.knot_on_screen(i) for i in range(len(w.curve.knots))]
            visible = self.visible(positions, plot)
            if visible.size:
                index = int(self.rng.choice(visible))
                return index, positions[index]
            if attempt == 0:
                if plot.viewport().height() < 20:
                    self.note("drag the splitter back first")
                    self.move_splitter(self.window.splitter.height() // 2)
                self.note("fit the view first")
                self.fit_view()
        return None, None

    def random_viewport_point(self, plot) -> QtCore.QPoint:
        rect = plot.viewport().rect()
        return QtCore.QPoint(int(self.rng.integers(5, max(6, rect.width() - 5))), int(self.rng.integers(5, max(6, rect.height() - 5))))

    def drag(self, plot, start: QtCore.QPoint, end: QtCore.QPoint, escape_at: int | None = None, steps: int = 5) -> bool:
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

    def drag_maybe_escaped(self, plot, start: QtCore.QPoint, end: QtCore.QPoint, state: Callable[[], object], what: str) -> str:
        """A drag from ``start`` to ``end``, with Esc after a random move one time in seven or so; Esc must leave
        ``state()`` (the curve, the drawing) as it was. Returns the note's ending: `` esc``, and whether Esc
        came before the drag began."""
        escape = int(self.rng.integers(1, 5)) if self.rng.random() < 0.15 else None
        before = state()
        escaped = self.drag(plot, start, end, escape)
        if escaped:
            assert state() is before, f"Esc did not put the {what} back"
        return (" esc" if escape else "") + (" (before the drag began)" if escape and not escaped else "")

    def key(self, key, modifiers=NONE) -> None:
        QTest.keyClick(self.window.curve_plot, key, modifiers)
        drive.pause(5)

    def _knot_answer(self, lo: float, hi: float):
        if self.rng.random() < 0.15:
            return None  # the user cancels the dialog
        return float(lo + (hi - lo) * self.rng.random())

    def too_big(self) -> bool:
        c = self.window.curve
        return c.n >= MAX_POINTS or len(c.knots) >= MAX_POINTS + 2 * MAX_DEGREE

    def drag_end(self, start: QtCore.QPoint, neighbour: QtCore.QPoint | None, horizontal: bool) -> tuple[QtCore.QPoint, str]:
        """Where a drag from ``start`` ends: a small move, onto ``neighbour``, past the ends or far outside the view."""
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

    def move_splitter(self, target: int) -> None:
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
