"""The running length (:class:`bspline_editor.core.machining.CurveLength`): after any sequence of edits it is
the length of the curve measured from scratch, measuring again only the pieces a moved point reaches."""

from __future__ import annotations

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.core import Curve, arc_length
from bspline_editor.core.machining import CurveLength


@pytest.mark.parametrize(
    "curve",
    [examples.wave(60, 3), examples.wave(40, 2, closed=True), examples.figure_6_7().with_weight(3, 2.0)],
    ids=["open cubic", "closed quadratic", "rational"],
)
def test_after_edits_the_length_is_the_curve_length(curve):
    rng = np.random.default_rng(1)
    length = CurveLength(curve)
    assert length.total == pytest.approx(arc_length(curve), rel=1e-13)
    for step in range(40):
        j = int(rng.integers(curve.n))
        kind = step % 4
        if kind == 3 and curve.rational:
            curve = curve.with_weight(j, float(rng.uniform(0.5, 2.0)))
        elif kind == 2:  # a knot moves: everything is measured again
            knots = curve.knots.copy()
            inner = np.arange(curve.degree + 1, len(knots) - curve.degree - 1)
            if len(inner) and not curve.closed:
                i = int(rng.choice(inner))
                knots[i] = 0.5 * (knots[i - 1] + knots[i + 1])
                curve = curve.with_knots(knots)
        else:
            curve = curve.with_point(j, curve.points[j] + rng.normal(0, 0.2, 2))
        length = length.updated(curve)
        assert length.total == pytest.approx(arc_length(curve), rel=1e-12)
    lo, hi = curve.domain
    t = lo + 0.37 * (hi - lo)
    assert length.up_to(t) == pytest.approx(arc_length(curve, lo, t), rel=1e-12)


def test_a_point_move_measures_only_the_pieces_it_reaches():
    curve = examples.wave(200, 3)
    length = CurveLength(curve)
    moved = length.updated(curve.with_point(100, curve.points[100] + [0.0, 0.5]))
    changed = np.flatnonzero(moved.pieces != length.pieces)
    assert 0 < len(changed) <= curve.degree + 1
    assert np.array_equal(moved.pieces[:90], length.pieces[:90])  # the rest kept bit for bit


def test_a_new_layout_is_measured_whole():
    curve = Curve(examples.figure_6_7().points, 3)
    length = CurveLength(examples.figure_6_7()).updated(curve)
    assert length.total == pytest.approx(arc_length(curve), rel=1e-13)


@pytest.mark.parametrize("curve", [examples.wave(300, 3), examples.wave(300, 2, closed=True)], ids=["open", "closed"])
def test_an_update_builds_and_measures_only_the_reached_pieces(curve, monkeypatch):
    from bspline_editor.core.machining import running_length

    length = CurveLength(curve)
    seen = []
    real = running_length.length_partition
    monkeypatch.setattr(running_length, "length_partition", lambda speed, t0, t1: seen.append(len(speed.left)) or real(speed, t0, t1))
    for j in (0, 150, curve.n - 1):
        moved = curve.with_point(j, curve.points[j] + [0.3, -0.2])
        updated = length.updated(moved)
        assert updated.total == pytest.approx(arc_length(moved), rel=1e-12)
    assert seen and max(seen) <= curve.degree + 1  # the Bézier pieces of the reached spans only, not all 300
