"""The through-points mode's rules without a screen: starting it, re-interpolating, editing the data,
the mode-aware structure changes, the data-point drag as a gesture, and the import's fits."""

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.core import Curve, approximate, greville, interpolate, interpolation, parameters
from bspline_editor.document import Document
from bspline_editor.drawing import Drawing, ThroughPoints
from bspline_editor.editing import drawing_with_degree, drawing_with_kind, drawing_with_uniform_knots
from bspline_editor.editing import through_points as rules
from bspline_editor.editing.imported import ImportChoice, closed_data, import_fit, imported_drawing
from bspline_editor.editing.nearest import dense_parameters, nearest_parameter


def passes_through(drawing, tolerance=1e-9):
    q = drawing.fit.points
    u = parameters(q, drawing.fit.parametrization, drawing.curve.closed)
    size = float(np.max(np.ptp(q, axis=0)))
    return float(np.max(np.hypot(*(drawing.curve.evaluate(u) - q).T))) <= tolerance * size


def curve_distance(a: Curve, b: Curve) -> float:
    """The largest distance from a point of ``a`` to the curve ``b`` (sampled, then refined)."""
    points = a.evaluate(dense_parameters(a, 16))
    return max(nearest_parameter(b, p)[1] for p in points)


def size(curve):
    return float(np.max(np.ptp(curve.points, axis=0)))


@pytest.mark.parametrize("curve", [examples.figure_6_7(), examples.wave(12, 3), examples.wave(9, 3, closed=True), examples.wave(10, 2, closed=True)])
def test_start_keeps_the_shape_and_interpolates_the_greville_points(curve):
    drawing = rules.start(Drawing(curve))
    assert drawing.fit.parametrization == "centripetal"
    assert np.array_equal(drawing.fit.points, curve.evaluate(greville(curve)))
    new = drawing.curve
    assert (new.degree, new.closed, new.n) == (curve.degree, curve.closed, curve.n)
    assert passes_through(drawing)
    assert curve_distance(curve, new) < 0.06 * size(curve)  # the shape hardly changes
    assert curve_distance(new, curve) < 0.06 * size(curve)


def test_start_of_a_degree_one_curve_is_the_same_polygon():
    curve = Curve([[0, 0], [1, 2], [3, 1], [4, 3]], 1)
    drawing = rules.start(Drawing(curve), "chordal")
    assert np.allclose(drawing.fit.points, curve.points, atol=1e-15)
    assert curve_distance(curve, drawing.curve) < 1e-9


def test_refit_changes_parametrization_degree_and_kind_and_keeps_the_background():
    from bspline_editor.drawing import Background

    base = Drawing(examples.wave(10, 3), background=Background("trace.png"))
    drawing = rules.start(base)
    for kind in ("uniform", "chordal", "centripetal"):
        new = rules.refit(drawing, parametrization=kind)
        assert new.fit.parametrization == kind and new.background == base.background
        assert new.curve == interpolate(drawing.fit.points, 3, kind)
    assert drawing_with_degree(drawing, 5).curve == interpolate(drawing.fit.points, 5, "centripetal")
    closed = drawing_with_kind(drawing, True)
    assert closed.curve.closed and closed.curve == interpolate(drawing.fit.points, 3, "centripetal", True)
    assert passes_through(closed) and passes_through(drawing_with_degree(closed, 4))
    with pytest.raises(ValueError, match="uniform knots"):
        drawing_with_uniform_knots(drawing)
    with pytest.raises(ValueError, match="out of range"):
        drawing_with_degree(drawing, 10)


def test_structure_of_a_control_point_drawing_is_unchanged():
    curve = examples.figure_6_7()
    assert drawing_with_degree(Drawing(curve), 3) == Drawing(Curve(curve.points, 3))
    assert drawing_with_kind(Drawing(curve), True) == Drawing(Curve(curve.points, 2, closed=True))
    assert drawing_with_uniform_knots(Drawing(curve.with_knots(np.r_[0, 0, 0, 1, 2.5, 3:9, 8, 8]))).curve == curve


def test_edit_control_points_keeps_the_curve_and_drops_the_data():
    drawing = rules.start(Drawing(examples.figure_6_7()))
    plain = rules.edit_control_points(drawing)
    assert plain.fit is None and plain.curve is drawing.curve


def test_moved_added_deleted_data_points_reinterpolate():
    drawing = rules.start(Drawing(examples.figure_6_7()))
    moved = rules.with_moved_point(drawing, 4, (4.2, 1.0))
    assert list(moved.fit.points[4]) == [4.2, 1.0] and passes_through(moved)
    assert rules.with_moved_point(drawing, 4, drawing.fit.points[4]) is drawing
    # an open curve: after the nearer end
    added, k = rules.with_added_point(drawing, (10.0, 0.0))
    assert k == 10 and added.curve.n == 11 and passes_through(added)
    added, k = rules.with_added_point(drawing, (-1.0, 0.0))
    assert k == 0 and list(added.fit.points[0]) == [-1.0, 0.0]
    deleted = rules.with_deleted_point(drawing, 3)
    assert len(deleted.fit.points) == 9 and passes_through(deleted)
    assert np.array_equal(deleted.fit.points, np.delete(drawing.fit.points, 3, axis=0))


def test_a_closed_curve_takes_a_new_data_point_into_the_nearest_leg():
    square = np.array([[0, 0], [4, 0], [4, 4], [0, 4]], dtype=float)
    drawing = rules.refit(Drawing(Curve(square, 3, closed=True)), square, "chordal")
    added, k = rules.with_added_point(drawing, (4.3, 2.0))  # beside the leg q1 q2
    assert k == 2 and list(added.fit.points[2]) == [4.3, 2.0] and passes_through(added)
    assert rules.added_data_index(square, True, (-0.2, 2.0)) == 4  # the closing leg q3 q0


def test_delete_is_refused_below_d_plus_one_points():
    drawing = rules.refit(Drawing(examples.figure_6_7()), [[0, 0], [1, 1], [2, 0], [3, 1]], degree=3)
    with pytest.raises(ValueError, match="at least 4"):
        rules.with_deleted_point(drawing, 1)


def test_bad_data_are_refused_with_the_reason():
    drawing = rules.start(Drawing(examples.figure_6_7()))
    with pytest.raises(ValueError, match="data points 4 and 5 are equal"):
        rules.with_moved_point(drawing, 4, drawing.fit.points[5])
    with pytest.raises(ValueError, match="out of range"):
        rules.with_moved_point(drawing, 10, (0, 0))
    with pytest.raises(ValueError, match="finite"):
        rules.with_moved_point(drawing, 1, (np.nan, 0))
    with pytest.raises(ValueError, match="no data points"):
        rules.refit(Drawing(examples.figure_6_7()))
    with pytest.raises(ValueError, match="no data points"):
        rules.with_added_point(Drawing(examples.figure_6_7()), (0, 0))


def test_an_unstable_interpolant_is_refused():
    # chordal parameters with q3 one rounding step from q4 at degree 6: the system is nearly singular
    q = np.array([
        [0.9902473119680668, -0.9031178593142654], [0.8053684625060451, -0.9998223130760842],
        [1.94447640999127, -0.4202092735556273], [1.9633545551253149, 0.15011276780486107],
        [1.9633545551253149, 0.15011276780486127], [1.705692240093506, -0.04369047761769437],
        [0.010699834104622497, 0.14505253050692316], [0.24527776333190257, -0.7204759932520662],
        [0.9877240132069699, -2.0934429290756915], [0.43591119181401283, -2.5686619980672436],
        [2.4234210238029332, -4.1678460613251245], [2.986051279009195, -3.2257227837361615],
        [3.363776843049062, -2.043914839382772], [2.36103915592264, -4.3241734416949615],
        [3.1278570448929037, -5.520001606366051],
    ])  # fmt: skip
    try:  # the core either finds the system singular, or solves it and the curve misses its data
        assert interpolation(q, 6, "chordal").max_error > 1e-3
    except ValueError as exc:
        assert "singular" in str(exc)
    with pytest.raises(ValueError, match="too close together"):
        rules.refit(Drawing(Curve(q, 6)), q, "chordal", 6)


def test_an_interpolant_that_swings_far_out_is_refused():
    # chordal parameters, a few points far from a tight cluster, degree 7: the curve swings out
    rng = np.random.default_rng(2)
    q = rng.normal(size=(30, 2)).cumsum(0)
    q[[7, 19, 24]] += rng.normal(size=(3, 2)) * 50
    fit = interpolation(q, 7, "chordal")
    lo, hi = q.min(axis=0), q.max(axis=0)
    swing = np.max(np.maximum(lo - fit.curve.points, fit.curve.points - hi)) / np.max(np.ptp(q, axis=0))
    assert swing > rules.MAX_SWING and fit.max_error < 1e-6  # it interpolates, but wildly
    with pytest.raises(ValueError, match="swing out .* chordal parameters at degree 7"):
        rules.refit(Drawing(Curve(q, 7)), q, "chordal", 7)
    assert rules.refit(Drawing(Curve(q, 7)), q, "centripetal", 3).fit.parametrization == "centripetal"


def test_other_interpolants_and_data_parameters():
    drawing = rules.start(Drawing(examples.figure_6_7()), "chordal")
    others = rules.other_interpolants(drawing)
    assert set(others) == {"uniform", "centripetal"}
    for kind, curve in others.items():
        assert curve == interpolate(drawing.fit.points, 2, kind)
    assert np.array_equal(rules.data_parameters(drawing), interpolation(drawing.fit.points, 2, "chordal").parameters)
    assert rules.data_parameters(Drawing(examples.figure_6_7())).size == 0


def test_the_data_point_drag_is_one_step_and_skips_moves_onto_a_neighbour():
    doc = Document(rules.start(Drawing(examples.figure_6_7())))
    start = doc.drawing
    drag = rules.DataPointDrag(doc, 4, start.fit.points[4])
    assert doc.gesture is drag and drag.label == "Move data point q4"
    drag.move(start.fit.points[4] + (0.1, 0.2))
    good = doc.drawing
    assert passes_through(good) and np.allclose(good.fit.points[4], start.fit.points[4] + (0.1, 0.2))
    drag.move(start.fit.points[5])  # onto q5: chordal... centripetal parameters are impossible
    assert doc.drawing is good and "equal" in drag.problem
    drag.move(start.fit.points[4] + (0.0, 0.3))
    assert drag.problem is None
    drag.finish()
    assert doc.can_undo() and doc.undo() and doc.drawing == start and not doc.can_undo()


def test_esc_cancels_the_data_point_drag():
    doc = Document(rules.start(Drawing(examples.figure_6_7())))
    start = doc.drawing
    drag = rules.DataPointDrag(doc, 2, (0.0, 0.0))
    drag.move((0.5, 0.5))
    assert doc.drawing is not start
    drag.cancel()
    assert doc.drawing is start and not doc.can_undo()
    drag.move((1.0, 1.0))
    assert doc.drawing is start


def test_import_fits():
    a = np.linspace(0.0, 6.0, 120)
    points = np.column_stack([a, np.sin(a)])
    base = Drawing(examples.figure_6_7())
    through = imported_drawing(base, points, ImportChoice("interpolate", 3, "chordal"))
    assert through.fit == ThroughPoints(points, "chordal") and passes_through(through)
    fit = import_fit(points, ImportChoice("tolerance", 3, tolerance=1e-4))
    assert fit.max_error <= 1e-4 and fit.curve.n < len(points)
    assert fit.curve == approximate(points, None, 3, tolerance=1e-4).curve
    approx = imported_drawing(base, points, ImportChoice("tolerance", 3, tolerance=1e-4), fit)
    assert approx.fit is None and approx.curve is fit.curve
    assert import_fit(points, ImportChoice("count", 2, n_control=10)).curve.n == 10
    loop = np.vstack([points[:-1] * (1, 0.1) + (0, 1), points[:1] * (1, 0.1) + (0, 1)])
    assert len(closed_data(loop, True)) == len(loop) - 1 and len(closed_data(loop, False)) == len(loop)
    with pytest.raises(ValueError):
        ImportChoice("spline")
