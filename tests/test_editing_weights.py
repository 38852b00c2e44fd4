"""The weights' rules without a screen: the range, refusals naming the problem, multiplicative steps, a run of
steps as one gesture (one undo step, Esc puts the weight back); the structure changes and the file keep weights."""

import math

import numpy as np
import pytest

from bspline_editor import examples, io
from bspline_editor.document import Document
from bspline_editor.editing import with_degree, with_kind, with_uniform_knots
from bspline_editor.editing.weights import (
    MAX_WEIGHT,
    MIN_WEIGHT,
    STEP_FACTOR,
    WeightChange,
    scaled_weight,
    weight_problem,
    weight_text,
    with_point_weight,
)


def weighted_page_curve():
    c = examples.figure_6_7()
    return c.with_weights(np.linspace(0.5, 3.0, c.n))


def test_the_range_and_what_is_refused():
    for good in (MIN_WEIGHT, 1, 2.5, np.float64(7.0), MAX_WEIGHT):
        assert weight_problem(good) is None
    for bad, words in (
        (0, "between 0.001 and 1000, got 0"),
        (-1.5, "got -1.5"),
        (1e-4, "got 0.0001"),
        (1001, "got 1001"),
        (math.nan, "finite"),
        (math.inf, "finite"),
        ("2", "must be a number, got '2'"),
        (None, "must be a number"),
        (True, "must be a number"),
    ):
        assert words in weight_problem(bad), bad


def test_with_point_weight_changes_one_weight_or_refuses_naming_it():
    c = examples.figure_6_7()
    w = with_point_weight(c, 3, 2.5)
    assert w.rational and w.weights[3] == 2.5 and np.array_equal(np.delete(w.weights, 3), np.ones(9))
    assert np.array_equal(w.points, c.points) and np.array_equal(w.knots, c.knots)
    assert with_point_weight(w, 3, 2.5) is w
    assert with_point_weight(c, 3, 1.0) is c
    with pytest.raises(ValueError, match="weight of p3: a weight must be between"):
        with_point_weight(c, 3, 0.0)
    with pytest.raises(ValueError, match="weight of p4: a weight must be a finite number"):
        with_point_weight(c, 4, math.nan)
    with pytest.raises(ValueError, match="no control point 10"):
        with_point_weight(c, 10, 2.0)


def test_steps_multiply_and_stay_in_range():
    assert scaled_weight(1.0, 1) == STEP_FACTOR
    assert scaled_weight(1.0, -2) == pytest.approx(1 / STEP_FACTOR**2, rel=1e-15)
    assert scaled_weight(2.0, 0.5) == pytest.approx(2.0 * math.sqrt(STEP_FACTOR), rel=1e-15)
    assert scaled_weight(900.0, 5) == MAX_WEIGHT and scaled_weight(0.0011, -5) == MIN_WEIGHT
    assert scaled_weight(1e-9, 1) == MIN_WEIGHT * STEP_FACTOR  # a weight from outside the range comes back in
    assert scaled_weight(1e9, 0) == MAX_WEIGHT
    for steps in (1e6, 1e300, math.inf):
        assert scaled_weight(1.0, steps) == MAX_WEIGHT and scaled_weight(1.0, -steps) == MIN_WEIGHT
    assert weight_text(3, 1.21) == "w\u2083 = 1.21" and weight_text(12, 2 / 3) == "w\u2081\u2082 = 0.6667"


def test_a_run_of_steps_is_one_undo_step_and_esc_puts_it_back():
    doc = Document(examples.figure_6_7())
    start = doc.curve
    run = WeightChange(doc, 4)
    assert doc.gesture is run and run.label == "Weight w4"
    for _ in range(3):
        run.scale(1)
    assert doc.curve.weights[4] == pytest.approx(STEP_FACTOR**3, rel=1e-15) and not doc.can_undo()
    with pytest.raises(ValueError, match="between"):
        run.set(5000)
    assert doc.curve.weights[4] == pytest.approx(STEP_FACTOR**3, rel=1e-15)  # the refusal changed nothing
    run.finish()
    assert doc.undo_label() == "Weight w4" and doc.gesture is None
    doc.undo()
    assert doc.curve is start
    run = WeightChange(doc, 4)
    run.set(0.25)
    doc.gesture.cancel()  # Esc
    assert doc.curve is start and not run.active
    run.set(3.0)  # ignored after the cancel
    assert doc.curve is start
    with pytest.raises(ValueError, match="no control point"):
        WeightChange(doc, 99)


@pytest.mark.parametrize("closed", [False, True])
def test_structure_changes_keep_every_weight(closed):
    c = weighted_page_curve()
    c = with_kind(c, True) if closed else c
    assert np.array_equal(c.weights, weighted_page_curve().weights)
    for e in (with_degree(c, 3), with_degree(c, 1), with_kind(c, not closed), with_uniform_knots(c.with_knots(c.knots))):
        assert e.rational and np.array_equal(e.weights, c.weights) and np.array_equal(e.points, c.points)


def test_equal_weights_other_than_one_are_written_too(tmp_path):
    c = examples.figure_6_7().with_weights(np.full(10, 2.0))
    assert not c.rational  # the same curve as the polynomial one...
    path = tmp_path / "equal.bspline.json"
    io.save(c, path)
    back = io.load(path)
    assert back == c and back.weights.tobytes() == c.weights.tobytes()  # ...but the document keeps the user's weights
    plain = tmp_path / "plain.bspline.json"
    io.save(examples.figure_6_7(), plain)
    assert '"version": 1' in plain.read_text() and "weights" not in plain.read_text()


def test_a_run_back_at_its_first_weight_shows_the_very_curve_it_started_on():
    doc = Document(examples.figure_6_7())
    start = doc.curve
    run = WeightChange(doc, 2)
    run.set(1.7)
    assert doc.curve is not start
    run.set(1.0)
    assert doc.curve is start  # not a copy equal to it: the views that follow by identity stay in step
    run.finish()
    assert not doc.can_undo()
