"""The random user's rules for blending splines (see ``random_user.py``): Edit ▸ Make blending spline (the local
degree answered at random, cancelled now and then), a drag of a local control point (Esc now and then), α, β, γ or
λ typed into the side menu (now and then out of range or no number), Edit ▸ Make B-spline (a random tolerance),
and now and then the step undone at once.

After a drag only the dragged local curve changed and the blend changed only on the two spans around its knot,
bit for bit elsewhere; Make B-spline's curve lies within the tolerance; an undo right after gives the drawing back
bit for bit. After every step (:func:`check_erbs`) a blending spline is drawn where it is: the blend's samples on
the curve, every local point where it is, ``C(t)`` and the matrix panel's numbers the core's at the cursor.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtGui
from PySide6.QtTest import QTest

from bspline_editor.app import drive
from bspline_editor.app.plots.erbs_view import SPAN_SAMPLES
from bspline_editor.core import ErbsCurve
from bspline_editor.core.erbs.blend_at import erbs_blend_at
from random_rules import Key, Rules
from test_editing_joins import same_bits

#: Make blending spline is tried on curves of at most this many control points (the run stays fast).
MAX_ERBS_POINTS = 80


def _samples_t(erbs) -> np.ndarray:
    """The parameters of the blend's drawn samples, span by span (as the ERBS layer samples it)."""
    k = erbs.domain_knots
    t = k[:-1, None] + np.linspace(0.0, 1.0, SPAN_SAMPLES)[None, :] * np.diff(k)[:, None]
    t[:, -1] = k[1:]
    return t.reshape(-1)


def check_erbs(window) -> None:
    """A blending spline (the active curve, shown) is drawn where it is, and the panel shows the core's numbers."""
    entry = window.document.drawing.entry
    erbs = entry.erbs
    panel = window.math_panel
    if erbs is None:
        assert panel.blend is None, "the panel shows a blend for a B-spline"
        return
    view = window.erbs_view
    if entry.visible:
        assert view.shown and view.drawn is erbs, "the ERBS layer does not draw the document's blending spline"
        drawn = view.blend_samples().reshape(-1, 2)
        true = erbs.evaluate(_samples_t(erbs))
        size = max(float(np.ptp(true, axis=0).max()), 1e-300)
        assert np.abs(drawn - true).max() <= 1e-9 * size, "the drawn blend is not on the blending spline"
        box = window.curve_view.view_box
        pixel = window.curve_view.pixel_size()
        for j in () if pixel is None else {0, len(erbs.local_curves) // 2, len(erbs.local_curves) - 1}:
            for i, p in enumerate(erbs.local_curves[j].points):
                q = box.mapSceneToView(view.local_point_scene_position(j, i))
                assert np.allclose((q.x(), q.y()), p, rtol=1e-9, atol=1e-9 * size), f"local point {i} of {j} drawn elsewhere"
    if window.math.cursor_shown:
        t = window.math.t
        at = panel.blend
        assert at is not None, "the panel does not show the blending spline's blend"
        want = erbs_blend_at(erbs, t)
        assert at.t == want.t and at.local_indices == want.local_indices and at.basis == want.basis
        assert np.array_equal(at.point, want.point) and np.array_equal(at.left_point, want.left_point)
        assert np.array_equal(window.math.marker.point, want.point), "C(t) is not on the blend"


class ErbsRules(Rules):
    """Make blending spline, drag a local point, α/β/γ/λ, Make B-spline, and their undo."""

    RULES = (
        ("make_blending_spline", 0.8),
        ("drag_local_point", 1.5),
        ("erbs_parameter", 0.8),
        ("make_b_spline", 0.5),
    )

    def __init__(self, user):
        super().__init__(user)
        actions = self.window.erbs_actions
        actions.ask_local_degree = lambda suggested: None if self.rng.random() < 0.125 else int(self.rng.integers(1, 6))
        actions.ask_tolerance = self._tolerance
        self.undo_chance = 0.33

    def _tolerance(self, suggested: float):
        if self.rng.random() < 0.125:
            return None
        self.tolerance = float(suggested * 10 ** self.rng.uniform(-1.0, 2.0))
        return self.tolerance

    def _erbs(self):
        return self.window.document.drawing.entry.erbs

    def _made_first(self):
        """The active blending spline, made first (Make blending spline, not undone) when the curve is a B-spline."""
        erbs = self._erbs()
        if erbs is None and self.window.curve.n <= MAX_ERBS_POINTS:
            undo, self.undo_chance = self.undo_chance, 0.0
            try:
                self.user.note("make a blending spline first: " + self.make_blending_spline())
            finally:
                self.undo_chance = undo
            erbs = self._erbs()
        return erbs

    def _maybe_undo(self, before, note: str) -> str:
        """Undo at once one time in three: the drawing comes back bit for bit."""
        doc = self.window.document
        if self.rng.random() >= self.undo_chance:
            return note
        self.window.edit_actions.undo_action.trigger()
        drive.pause(5)
        assert same_bits(doc.drawing, before), "undo does not give the drawing back bit for bit"
        assert doc.drawing.entry.erbs is before.entry.erbs, "undo does not give the blending spline back"
        return note + " undone"

    def _trigger(self, name: str):
        w = self.window
        doc = w.document
        act = w.findChild(QtGui.QAction, name)
        if not act.isEnabled():
            return None, None
        before, label = doc.drawing, doc.undo_label()
        act.trigger()
        drive.pause(5)
        if doc.drawing is before:
            assert doc.undo_label() == label, "a refused or cancelled step added an undo step"
        return before, doc.drawing

    def make_blending_spline(self):
        w = self.window
        if self._erbs() is None and w.curve.n > MAX_ERBS_POINTS:
            return "no blending spline (the curve is big)"
        before, after = self._trigger("makeErbsAction")
        if before is None:
            return "already a blending spline"
        if after is before:
            return f"cancelled or refused: {w.statusBar().currentMessage()[:60]}"
        erbs = after.entry.erbs
        degree = erbs.local_curves[0].degree
        assert erbs == ErbsCurve.from_curve(before.entry.curve, degree), "not the blending spline of the curve"
        assert w.document.undo_label() == "Make blending spline"
        return self._maybe_undo(before, f"{len(erbs.local_curves)} local curves of degree {degree}")

    def drag_local_point(self):
        w = self.window
        erbs = self._made_first()
        if erbs is None or not w.erbs_view.shown:
            return "no blending spline shown"
        plot = w.curve_plot
        owners = [(j, i) for j, c in enumerate(erbs.local_curves) for i in range(c.n)]
        for attempt in range(2):
            spots = [drive.viewport_point(plot, w.erbs_view.local_point_scene_position(j, i)) for j, i in owners]
            visible = self.user.visible(spots, plot)
            if visible.size or attempt:
                break
            w.erbs_view.fit()
            self.user.note("fit the blend first")
        if not visible.size:
            return "no local point in view"
        pick = int(self.rng.choice(visible))
        start = spots[pick]
        end, kind = self.user.drag_end(start, spots[int(self.rng.choice(visible))], horizontal=False)
        before = w.document.drawing
        note = self.user.drag_maybe_escaped(plot, start, end, lambda: w.document.drawing, "blending spline")
        after = self._erbs()
        if after is erbs or after == erbs:
            return f"local point {owners[pick]} {kind}: nothing moved{note}"
        assert after is not None and len(after.local_curves) == len(erbs.local_curves)
        changed = [j for j, (a, b) in enumerate(zip(erbs.local_curves, after.local_curves)) if a != b]
        assert len(changed) == 1, f"a local point drag changed the local curves {changed}"
        j = changed[0]
        t = _samples_t(erbs)
        s = erbs.spans(t)
        right = (s + 1) % len(erbs.local_curves) if erbs.closed else s + 1
        outside = (s != j) & (right != j)
        assert np.array_equal(after.evaluate(t[outside]), erbs.evaluate(t[outside])), "the blend changed beyond two spans"
        assert w.document.undo_label().startswith("Move point")
        return self._maybe_undo(before, f"local point {owners[pick]} {kind}{note}")

    def erbs_parameter(self):
        w = self.window
        erbs = self._made_first()
        if erbs is None:
            return "no blending spline"
        key = str(self.rng.choice(["alpha", "beta", "gamma", "lam"]))
        box = w.erbs_parameters.boxes[key]
        if self.rng.random() < 0.15:
            text = str(self.rng.choice(["0", "-1", "1000", "abc", ""]))
        else:
            low = {"alpha": 0.5, "beta": 0.2, "gamma": 0.0, "lam": 0.2}[key]
            high = {"alpha": 3.0, "beta": 5.0, "gamma": 3.0, "lam": 0.8}[key]
            text = f"{self.rng.uniform(low, high):.3f}"
        before, label = w.document.drawing, w.document.undo_label()
        box.setFocus()
        drive.pause(5)
        box.selectAll()
        QTest.keyClicks(box, text)
        QTest.keyClick(box, Key.Key_Return)
        drive.pause(5)
        after = self._erbs()
        assert after is not None, "a parameter made the blending spline a B-spline"
        for name, spin in w.erbs_parameters.boxes.items():
            assert spin.value() == after.parameters[name], f"the {name} box shows {spin.value()}, B has {after.parameters[name]}"
        assert after.local_curves == erbs.local_curves and np.array_equal(after.knots, erbs.knots)
        note = f"{key}: typed {text!r} -> {after.parameters[key]:.4g}"
        if w.document.drawing is before:
            assert w.document.undo_label() == label, "a refused or unchanged value added an undo step"
            return note + " (no change)"
        assert w.document.undo_label().startswith("Set ")
        return self._maybe_undo(before, note)

    def make_b_spline(self):
        w = self.window
        erbs = self._erbs()
        self.tolerance = None
        before, after = self._trigger("makeBsplineAction")
        if before is None:
            return "no blending spline"
        if after is before:
            return f"cancelled or refused: {w.statusBar().currentMessage()[:60]}"
        assert after.entry.erbs is None and self.tolerance is not None
        t = np.linspace(*erbs.domain, 2001)
        gap = float(np.hypot(*(after.entry.curve.evaluate(t) - erbs.evaluate(t)).T).max())
        assert gap <= 1.01 * self.tolerance, f"Make B-spline strays {gap:.3g} > the tolerance {self.tolerance:.3g}"
        return self._maybe_undo(before, f"tolerance {self.tolerance:.3g}, {after.entry.curve.n} points")


__all__ = ["ErbsRules", "check_erbs"]
