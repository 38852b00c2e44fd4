"""The side menu's length of the curve: right at the start, live during a real drag (a few times a second),
right at the release, after undo and after another curve becomes active."""

from __future__ import annotations

from PySide6 import QtCore

from bspline_editor import examples
from bspline_editor.app.drive import drag, viewport_point
from bspline_editor.core import arc_length


def _shown(window) -> float:
    return float(window.side_menu.length_label.text())


def test_the_length_follows_a_drag_live_and_undo(window, qtbot):
    exact = lambda: float(f"{arc_length(window.curve):.6g}")
    assert _shown(window) == exact()
    seen = []

    def during(i):
        if i in (3, 6):  # a few times a second during the drag, without a release
            qtbot.waitUntil(lambda: _shown(window) == exact())
            seen.append(_shown(window))

    start = viewport_point(window.curve_plot, window.curve_view.point_scene_position(4))
    before = _shown(window)
    drag(window.curve_plot, start, start + QtCore.QPoint(40, -60), steps=8, during=during)
    assert len(set(seen)) == 2 and before not in seen
    assert _shown(window) == exact()  # right at the release
    window.document.undo()
    assert _shown(window) == before


def test_the_length_is_the_active_curves(window):
    window.document.add_curve(examples.circle(2.0, (3.0, 0.0)), "circle")
    window.document.activate_curve(1)
    assert _shown(window) == float(f"{arc_length(window.curve):.6g}")
    window.document.activate_curve(0)
    assert _shown(window) == float(f"{arc_length(window.curve):.6g}")


def test_the_same_length_text_is_not_set_again(window, monkeypatch):
    """A move too small to change the six digits shown leaves the label alone (no new text layout)."""
    label = window.side_menu.length_label
    calls = []
    real = label.setText
    monkeypatch.setattr(label, "setText", lambda text: calls.append(text) or real(text))
    shown = label.text()
    curve = window.curve
    window.document.apply(curve.with_point(4, curve.points[4] + [1e-9, 0.0]), "Nudge")
    assert label.text() == shown and calls == []
    window.document.apply(curve.with_point(4, curve.points[4] + [0.5, 0.0]), "Move")
    assert label.text() != shown and len(calls) == 1
