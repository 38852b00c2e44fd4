"""The joins of a drawing (no Qt): the near pairs of ends against a brute-force search, the joins found and
the continuity at each, against the core's; what the finder keeps between two calls."""

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.core import Curve, continuity, match
from bspline_editor.drawing import CurveEntry, Drawing
from bspline_editor.editing.join_finding import JoinFinder, find_joins, near_pairs


def brute_pairs(points, tolerance):
    m = len(points)
    return [[i, j] for i in range(m) for j in range(i + 1, m) if np.hypot(*(points[i] - points[j])) <= tolerance]


@pytest.mark.parametrize("seed", range(6))
def test_near_pairs_are_the_brute_force_ones(seed):
    rng = np.random.default_rng(seed)
    points = np.round(rng.uniform(0, 4, (60, 2)), 1)  # many equal and near points
    points[rng.integers(0, 60, 10)] = points[0]
    for tolerance in (0.0, 0.1, 0.35):
        assert near_pairs(points, tolerance).tolist() == brute_pairs(points, tolerance)


def test_near_pairs_of_no_or_one_point():
    assert near_pairs(np.zeros((0, 2)), 1.0).shape == (0, 2)
    assert near_pairs(np.zeros((1, 2)), 1.0).shape == (0, 2)


def two_joined(level=2):
    """A cubic b, and a matched to b's start with G``level`` (a's end on b's start)."""
    b = Curve([[4, 0], [5, 1], [6, 0.5], [7, 2], [8, 1]], 3)
    a = match(Curve([[0, 0], [1, 1.5], [2, -0.5], [3, 1], [3.5, 0.2]], 3), "end", b, "start", level)
    return a, b


def test_a_join_made_by_match_reports_the_core_s_continuity():
    a, b = two_joined(2)
    drawing = Drawing(curves=[CurveEntry(a, "A"), CurveEntry(b, "B")])
    (join,) = find_joins(drawing)
    assert (join.a, join.a_end, join.b, join.b_end) == (0, "end", 1, "start")
    assert join.continuity == continuity(a, "end", b, "start")
    assert join.label == "G2" and join.continuity.level == 2
    assert np.allclose(join.point, b.points[0])
    text = join.describe()
    assert "gap" in text and "angle" in text and "curvature difference" in text


def test_the_pair_is_read_as_a_path_end_then_start_whichever_curve_comes_first():
    a, b = two_joined(1)
    (join,) = find_joins(Drawing(curves=[CurveEntry(b, "B"), CurveEntry(a, "A")]))
    assert (join.a, join.a_end, join.b, join.b_end) == (1, "end", 0, "start")
    assert join.continuity.level >= 1


def test_ends_apart_hidden_or_closed_curves_make_no_join():
    a, b = two_joined(2)
    apart = b.with_points(b.points + [0.0, 1e-3])
    assert find_joins(Drawing(curves=[CurveEntry(a, "A"), CurveEntry(apart, "B")])) == []
    assert find_joins(Drawing(curves=[CurveEntry(a, "A"), CurveEntry(b, "B", visible=False)])) == []
    circle = examples.circle()
    assert find_joins(Drawing(curves=[CurveEntry(circle, "C"), CurveEntry(circle.with_points(circle.points * 2), "D")])) == []


def test_three_ends_at_one_point_make_three_joins_and_a_curve_closed_by_hand_joins_itself():
    a, b = two_joined(0)
    c = Curve([[4, 0], [4, -1], [3, -2]], 2)  # starts where b starts
    joins = find_joins(Drawing(curves=[CurveEntry(a, "A"), CurveEntry(b, "B"), CurveEntry(c, "C")]))
    assert sorted((j.a, j.a_end, j.b, j.b_end) for j in joins) == [(0, "end", 1, "start"), (0, "end", 2, "start"), (1, "start", 2, "start")]
    loop = Curve([[0, 0], [2, 0], [2, 2], [0, 2], [0, 0]], 2)
    (join,) = find_joins(Drawing(loop))
    assert (join.a, join.a_end, join.b, join.b_end) == (0, "end", 0, "start")
    assert join.continuity.level == 0 and np.isclose(join.continuity.angle, np.pi / 2)


def test_the_finder_keeps_the_continuity_of_unchanged_curves_and_judges_a_moved_one_anew(monkeypatch):
    import bspline_editor.editing.join_finding as joins_module

    a, b = two_joined(2)
    drawing = Drawing(curves=[CurveEntry(a, "A"), CurveEntry(b, "B")])
    finder = JoinFinder()
    calls = []
    real = joins_module.continuity
    monkeypatch.setattr(joins_module, "continuity", lambda *args: calls.append(args) or real(*args))
    assert [j.label for j in finder.joins(drawing)] == ["G2"]
    assert [j.label for j in finder.joins(drawing)] == ["G2"] and len(calls) == 1  # kept
    # the third control point from a's end moves: G2 is lost, G1 stays
    moved = a.with_point(a.n - 3, a.points[-3] + [0.0, 0.3])
    assert [j.label for j in finder.joins(drawing.with_entry(0, drawing.curves[0].with_curve(moved)))] == ["G1"]
    assert len(calls) == 2


def test_the_ends_of_an_unclamped_curve_are_its_domain_s_ends():
    a = Curve([[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]], 2, knots=[0, 1, 2, 3, 4, 5, 6, 7])
    end = a.evaluate(np.array([a.domain[1]]))[0]
    b = Curve(end + np.array([[0, 0], [1, -1], [2, 0]]), 2)
    (join,) = find_joins(Drawing(curves=[CurveEntry(a, "A"), CurveEntry(b, "B")]))
    assert (join.a, join.a_end, join.b, join.b_end) == (0, "end", 1, "start") and np.allclose(join.point, end)


def _chain(count: int, active: int) -> Drawing:
    """``count`` straight lines end to end (a CAD frame's edges): ``count - 1`` joins, G0 or G1 each."""
    xs = np.arange(count + 1, dtype=float)
    entries = [CurveEntry(Curve([[xs[i], (i % 2) * 0.5], [xs[i + 1], ((i + 1) % 2) * 0.5]], 1), f"Line {i + 1}") for i in range(count)]
    return Drawing(curves=entries, active=active)


def test_with_a_limit_a_drawing_of_more_joins_has_only_the_active_curve_s_judged():
    finder = JoinFinder()
    drawing = _chain(300, 150)
    joins = finder.joins(drawing, limit=200)
    assert finder.candidates == 299
    assert sorted((j.a, j.b) for j in joins) == [(149, 150), (150, 151)]
    assert len(finder.joins(drawing)) == 299  # no limit: every join
    few = _chain(50, 10)
    assert len(finder.joins(few, limit=200)) == 49 and finder.candidates == 49


def test_a_finder_kept_through_changes_of_the_drawing_s_size_finds_what_a_new_one_finds():
    """The candidates kept between calls (within twice the tolerance) give the same joins as a new search
    while a far control point grows and shrinks the drawing, and with it the gap tolerance, past a pair's gap."""
    from bspline_editor.editing.join_finding import GAP_RELATIVE

    line = Curve([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]], 1)
    far = Curve([[0.0, 5.0], [1.0, 5.0], [2.0, 5.0]], 1)
    size = float(np.hypot(2.0, 5.0))
    near = Curve(line.points[-1] + [[1.2 * GAP_RELATIVE * size, 0.0], [1.0, 0.5], [2.0, 0.0]], 1)  # just beyond
    finder = JoinFinder()
    seen = set()
    for y in [5.0, 7.0, 9.0, 6.0, 5.0, 4.0, 12.0, 5.5, 30.0, 5.0]:
        moved = far.with_point(1, [1.0, y])
        drawing = Drawing(curves=[CurveEntry(line, "L"), CurveEntry(near, "N"), CurveEntry(moved, "F")])
        kept = [(j.a, j.a_end, j.b, j.b_end, j.label) for j in finder.joins(drawing)]
        fresh_finder = JoinFinder()
        fresh = [(j.a, j.a_end, j.b, j.b_end, j.label) for j in fresh_finder.joins(drawing)]
        assert kept == fresh and finder.candidates == fresh_finder.candidates
        seen.add(fresh_finder.candidates)
    assert seen == {0, 1}  # the pair's gap was within the tolerance at some sizes and beyond it at others


@pytest.mark.parametrize("seed", range(4))
def test_a_finder_kept_through_one_entry_edits_finds_what_a_new_one_finds(seed):
    """Drawings made from the last one by replacing one entry (as a drag makes them: only that entry is looked at
    again) give the joins and candidates of a new search: points moved, ends moved onto and off other ends,
    curves hidden, shown, closed and opened, other curves made active."""
    from dataclasses import replace

    rng = np.random.default_rng(seed)
    chain = [Curve(np.cumsum(rng.normal(0, 1, (5, 2)), axis=0), 3) for _ in range(6)]
    for k in range(1, 6):  # each curve starts where the one before ends: five joins
        chain[k] = chain[k].with_point(0, chain[k - 1].points[-1])
    drawing = Drawing(curves=[CurveEntry(c, f"C{k}") for k, c in enumerate(chain)])
    finder = JoinFinder()
    seen = set()
    for step in range(60):
        i = int(rng.integers(6))
        entry = drawing.curves[i]
        kind = rng.integers(5)
        if kind == 0:
            new = replace(entry, visible=not entry.visible)
        elif kind == 1:
            new = entry.with_curve(Curve(entry.curve.points, 3, closed=not entry.curve.closed))
        elif kind == 2:
            other = drawing.curves[int(rng.integers(6))].curve
            new = entry.with_curve(entry.curve.with_point(0, other.points[-1]))  # an end onto another's end
        else:
            p = int(rng.integers(entry.curve.n))
            new = entry.with_curve(entry.curve.with_point(p, entry.curve.points[p] + rng.normal(0, 0.3, 2)))
        drawing = drawing.with_entry(i, new)
        if step % 7 == 3:
            drawing = replace(drawing, active=int(rng.integers(6)))
        kept = [(j.a, j.a_end, j.b, j.b_end, j.label) for j in finder.joins(drawing)]
        fresh_finder = JoinFinder()
        fresh = [(j.a, j.a_end, j.b, j.b_end, j.label) for j in fresh_finder.joins(drawing)]
        assert kept == fresh and finder.candidates == fresh_finder.candidates, step
        seen.add(len(fresh))
    assert len(seen) > 2  # joins were made and lost along the way
