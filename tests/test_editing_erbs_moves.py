"""The rules of a blending spline's whole-local-curve and knot drags, and their gestures, without a screen:
a local curve moved, turned or scaled about its knot point changes the blend on its two spans only (bit for bit
elsewhere); a dragged knot stays between its neighbours and the local curves' own domains follow their intervals;
each drag is one undo step and Esc puts it back."""

import math

import numpy as np
import pytest

from bspline_editor.core import Curve, ErbsCurve
from bspline_editor.core.erbs.approximation import bspline_of_erbs
from bspline_editor.document import Document
from bspline_editor.editing.erbs_drag import ErbsKnotDrag, LocalCurveDrag
from bspline_editor.editing.erbs_moves import (
    KNOT_GAP, erbs_knot_range, knot_point, knot_points, local_curve_transform, moved_erbs_knot, transformed_local_curve,
)  # fmt: skip
from bspline_editor.examples import figure_6_7


@pytest.fixture
def erbs():
    return ErbsCurve.from_curve(figure_6_7(), 3)


def blend_document(erbs):
    document = Document(figure_6_7())
    drawing = document.drawing
    document.apply_drawing(drawing.with_entry(drawing.active, drawing.entry.with_erbs(erbs, bspline_of_erbs(erbs).curve)), "Make")
    return document


def _span_grid(erbs, per_span=101):
    k = erbs.domain_knots
    w = np.linspace(0.0, 1.0, per_span)
    return k[:-1, None] + w[None, :] * np.diff(k)[:, None]  # (spans, per_span)


@pytest.mark.parametrize("kind, mouse", [("move", (1.5, -0.5)), ("turn", (0.2, 2.0)), ("scale", (3.0, 1.0))])
def test_a_local_curve_drag_changes_the_blend_on_its_two_spans_only(erbs, kind, mouse):
    j = 4
    centre = knot_point(erbs, j)
    press = centre + (1.0, 0.0)
    M, b = local_curve_transform(kind, centre, press, mouse)
    new = transformed_local_curve(erbs, j, M, b)
    assert all(a is c for i, (a, c) in enumerate(zip(erbs.local_curves, new.local_curves)) if i != j)
    assert np.allclose(new.local_curves[j].points, erbs.local_curves[j].points @ M.T + b, rtol=0, atol=1e-13)
    t = _span_grid(erbs)
    before, after = erbs.evaluate(t.reshape(-1)).reshape(*t.shape, 2), new.evaluate(t.reshape(-1)).reshape(*t.shape, 2)
    changed = [s for s in range(len(t)) if not np.array_equal(before[s], after[s])]
    assert changed == [j - 1, j]  # the spans [t_{k-1}, t_k] and [t_k, t_{k+1}] around local curve j's knot
    # the knot point: carried by a move, kept by a turn or a scaling
    expected = centre + (np.asarray(mouse) - press) if kind == "move" else centre
    assert np.allclose(knot_point(new, j), expected, atol=1e-12)
    if kind == "move":
        assert np.array_equal(new.local_curves[j].points, erbs.local_curves[j].points + (np.asarray(mouse) - press))


def test_a_turn_turns_the_tangent_and_a_scaling_scales_it(erbs):
    j = 3
    centre = knot_point(erbs, j)
    press = centre + (2.0, 0.0)
    turned = transformed_local_curve(erbs, j, *local_curve_transform("turn", centre, press, centre + (0.0, 5.0)))
    scaled = transformed_local_curve(erbs, j, *local_curve_transform("scale", centre, press, centre + (-3.0, 0.0)))
    _, tangent = knot_points(erbs)
    _, turned_tangent = knot_points(turned)
    _, scaled_tangent = knot_points(scaled)
    x, y = tangent[j]
    assert np.allclose(turned_tangent[j], (-y, x), atol=1e-12)  # a quarter turn
    assert np.allclose(scaled_tangent[j], 1.5 * tangent[j], atol=1e-12)


def test_a_turn_or_scaling_grabbed_at_the_centre_and_bad_input_change_nothing(erbs):
    c = knot_point(erbs, 2)
    for kind in ("turn", "scale"):
        M, b = local_curve_transform(kind, c, c, c + 1.0)
        assert np.array_equal(M, np.eye(2)) and not b.any()
    with pytest.raises(ValueError, match="one of move, turn, scale"):
        local_curve_transform("shear", c, c, c)
    with pytest.raises(ValueError, match="beyond"):
        transformed_local_curve(erbs, 2, np.eye(2), (1e13, 0.0))


def test_a_knot_stays_between_its_neighbours_and_the_ends_stay(erbs):
    k = erbs.domain_knots
    lo, hi = erbs_knot_range(erbs, 3)
    gap = KNOT_GAP * (k[4] - k[2])
    assert (lo, hi) == (k[2] + gap, k[4] - gap)
    assert moved_erbs_knot(erbs, 3, -100.0).domain_knots[3] == lo
    assert moved_erbs_knot(erbs, 3, 100.0).domain_knots[3] == hi
    assert moved_erbs_knot(erbs, 3, k[3]) is erbs
    for end in (0, len(k) - 1):
        with pytest.raises(ValueError, match="end of the domain"):
            erbs_knot_range(erbs, end)
    with pytest.raises(ValueError, match="out of range"):
        erbs_knot_range(erbs, len(k))
    with pytest.raises(ValueError, match="finite"):
        moved_erbs_knot(erbs, 3, math.nan)


def test_a_moved_knot_remaps_the_neighbours_affinely_and_keeps_their_drawings(erbs):
    k = 4
    t_k = erbs.domain_knots[k]
    new = moved_erbs_knot(erbs, k, t_k + 0.3 * (erbs.domain_knots[k + 1] - t_k))
    assert new.domain_knots[k] != t_k
    for j, (a, b) in enumerate(zip(erbs.local_curves, new.local_curves)):
        assert new.local_curves[j].domain == new.interval(j)  # every local curve on its interval
        assert np.array_equal(a.points, b.points)  # no control point moves
        if j in (k - 1, k + 1):
            s = np.linspace(0.0, 1.0, 11)
            old_u = a.domain[0] + s * (a.domain[1] - a.domain[0])
            new_u = b.domain[0] + s * (b.domain[1] - b.domain[0])
            assert np.allclose(a.evaluate(old_u), b.evaluate(new_u), atol=1e-12)  # the same drawing, re-mapped
        else:
            assert a is b
    # the blend passes through the local curve at the moved knot, at its new place
    assert np.allclose(new.evaluate([new.domain_knots[k]])[0], new.local_curves[k].evaluate([new.domain_knots[k]])[0], atol=1e-12)
    # it changes on the four spans [t_{k-2}, t_{k+2}] only
    t = _span_grid(erbs)
    outside = (t <= erbs.domain_knots[k - 2]) | (t >= erbs.domain_knots[k + 2])
    assert np.array_equal(new.evaluate(t[outside]), erbs.evaluate(t[outside]))


def test_a_closed_blending_spline_keeps_its_outer_knots_periodic():
    loop = Curve(np.array([[0, 0], [2, -1], [4, 0], [4, 3], [1, 4], [-1, 2]], float), 3, closed=True)
    erbs = ErbsCurve.from_curve(loop, 2)
    n = len(erbs.domain_knots)
    for k in (1, n - 2):
        new = moved_erbs_knot(erbs, k, erbs.domain_knots[k] + 0.2)
        knots, period = new.knots, new.period
        assert period == erbs.period
        assert np.isclose(knots[0], knots[n - 1] - period, rtol=0, atol=1e-12)
        assert np.isclose(knots[n + 1], knots[2] + period, rtol=0, atol=1e-12)
        assert all(c.domain == new.interval(j) for j, c in enumerate(new.local_curves))


def test_the_gestures_are_one_undo_step_each_and_esc_puts_them_back(erbs):
    document = blend_document(erbs)
    before = document.drawing
    centre = knot_point(erbs, 5)
    gesture = LocalCurveDrag(document, 5, "turn", centre + (1.0, 0.0))
    for step in range(1, 6):
        gesture.move(centre + (1.0, 0.2 * step))
    assert document.in_gesture and document.drawing.entry.erbs.local_curves[5] is not erbs.local_curves[5]
    assert math.isclose(gesture.angle, math.degrees(math.atan2(1.0, 1.0)), abs_tol=1e-9) and math.isclose(gesture.factor, 1.0)
    gesture.finish()
    assert document.undo_label() == "Turn local curve 5"
    entry = document.drawing.entry
    t = np.linspace(*erbs.domain, 1001)
    assert np.hypot(*(entry.curve.evaluate(t) - entry.erbs.evaluate(t)).T).max() < 1e-4  # the B-spline followed
    document.undo()
    assert document.drawing == before
    gesture = ErbsKnotDrag(document, 2, erbs.domain_knots[2])
    gesture.move(erbs.domain_knots[2] + 0.1)
    assert document.drawing.entry.erbs.domain_knots[2] == erbs.domain_knots[2] + 0.1
    gesture.cancel()
    gesture.move(erbs.domain_knots[2] + 0.2)  # later moves of a cancelled drag do nothing
    assert document.drawing is before and not document.in_gesture
    gesture = ErbsKnotDrag(document, 2, erbs.domain_knots[2])
    gesture.move(erbs.domain_knots[2] + 0.1)
    gesture.finish()
    assert document.undo_label() == "Move knot 2 of the blending spline"
    assert np.array_equal(document.drawing.entry.curve.domain, erbs.domain)
    with pytest.raises(ValueError, match="end of the domain"):
        ErbsKnotDrag(document, 0, 0.0)
    assert not document.in_gesture


@pytest.mark.parametrize("j", [0, 3, 5])
def test_a_closed_blending_spline_changes_on_two_spans_round_the_wrap_too(j):
    loop = Curve(np.array([[0, 0], [2, -1], [4, 0], [4, 3], [1, 4], [-1, 2]], float), 3, closed=True)
    erbs = ErbsCurve.from_curve(loop, 3)
    count = len(erbs.local_curves)
    centre = knot_point(erbs, j)
    new = transformed_local_curve(erbs, j, *local_curve_transform("scale", centre, centre + (1, 0), centre + (1.7, 0)))
    t = _span_grid(erbs)
    before, after = erbs.evaluate(t.reshape(-1)).reshape(*t.shape, 2), new.evaluate(t.reshape(-1)).reshape(*t.shape, 2)
    changed = {s for s in range(len(t)) if not np.array_equal(before[s], after[s])}
    assert changed == {(j - 1) % count, j}  # local curve 0 also ends the last span
    assert np.allclose(knot_point(new, j), centre, atol=1e-12)
