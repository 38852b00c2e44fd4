"""Typed numbers of the tables without a screen: every refusal rule names the row and the rule, and
the curve stays; an accepted knot on a closed curve moves its periodic copies as a drag does."""

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.editing.knot_drag import drag_knot
from bspline_editor.editing.limits import MAX_COORDINATE
from bspline_editor.editing.typed_values import (
    MAX_WEIGHT,
    MIN_WEIGHT,
    TypedValueError,
    number_text,
    parse_number,
    typed_knot,
    typed_point_value,
)


@pytest.mark.parametrize("text, value", [("1.25", 1.25), (" -3e-2 ", -0.03), ("1,5", 1.5), (2, 2.0), (0.5, 0.5), ("7", 7.0)])
def test_parse_number_takes_numbers(text, value):
    assert parse_number(text) == value


@pytest.mark.parametrize("text, words", [("abc", "not a number"), ("", "empty"), ("nan", "finite"), ("inf", "finite"),
                                         ("-inf", "finite"), ("1,2,3", "not a number"), (True, "not a number"), ("1e999", "finite")])
def test_parse_number_refuses_what_is_not_a_finite_number(text, words):
    with pytest.raises(ValueError, match=words):
        parse_number(text)


@pytest.mark.parametrize("text", ["1,234.5", "1.234,5", "1.000.000,25"])
def test_a_number_with_both_separators_is_refused_with_how_to_write_it(text):
    with pytest.raises(ValueError, match="not a number: write it with one decimal point and no thousands separator"):
        parse_number(text)


def test_parse_number_refuses_underscores_and_keeps_every_digit():
    with pytest.raises(ValueError, match="not a number"):
        parse_number("1_5")  # Python's float() would read 15
    assert parse_number("0,123456789012345678") == 0.123456789012345678
    assert parse_number("1.23456") == 1.23456


def test_number_text_is_the_tables_text_and_reads_back():
    assert [number_text(v) for v in (0.25, 1e-6, 0.1 + 0.2, 1234567.5, -2.0)] == ["0.25", "1e-06", "0.3", "1234567.5", "-2"]
    for value in (0.25, 1e-6, 123.456, -7.125):
        assert parse_number(number_text(value)) == value


def test_a_typed_coordinate_and_weight():
    c = examples.figure_6_7()
    x = typed_point_value(c, 3, "x", "1.25")
    assert x.points[3, 0] == 1.25 and x.points[3, 1] == c.points[3, 1]
    assert np.array_equal(np.delete(x.points, 3, axis=0), np.delete(c.points, 3, axis=0))
    y = typed_point_value(c, 3, "y", "-0.5")
    assert tuple(y.points[3]) == (c.points[3, 0], -0.5)
    w = typed_point_value(c, 3, "w", "2")
    assert w.weights[3] == 2.0 and w.rational
    assert typed_point_value(c, 3, "x", repr(float(c.points[3, 0]))) is c  # the same value: no change


@pytest.mark.parametrize(
    "column, text, words",
    [
        ("x", "abc", "p₃ x: 'abc' is not a number"),
        ("y", "nan", "p₃ y: nan is not a finite number"),
        ("x", "2e12", "p₃ x = 2e\\+12 is beyond ±1e\\+12"),
        ("y", "-1e13", "beyond"),
        ("w", "0", "p₃ w = 0: a weight must be positive"),
        ("w", "-1", "must be positive"),
        ("w", "0.0001", "at least 0.001"),
        ("w", "5000", "at most 1000"),
        ("w", "inf", "finite"),
    ],
)
def test_typed_point_refusals_name_the_row_and_the_rule(column, text, words):
    c = examples.figure_6_7()
    with pytest.raises(TypedValueError, match=words):
        typed_point_value(c, 3, column, text)


def test_the_limits_themselves_are_taken():
    c = examples.figure_6_7()
    assert typed_point_value(c, 0, "x", repr(MAX_COORDINATE)).points[0, 0] == MAX_COORDINATE
    assert typed_point_value(c, 0, "w", repr(MIN_WEIGHT)).weights[0] == MIN_WEIGHT
    assert typed_point_value(c, 0, "w", repr(MAX_WEIGHT)).weights[0] == MAX_WEIGHT


def test_a_typed_knot_moves_that_knot_only():
    c = examples.figure_6_7()  # {0,0,0,1,...,7,8,8,8}, degree 2
    new = typed_knot(c, 5, "3.5")
    assert new.knots[5] == 3.5 and np.array_equal(np.delete(new.knots, 5), np.delete(c.knots, 5))
    assert typed_knot(c, 5, "4").knots[5] == 4.0  # onto a neighbour: a double knot (d = 2)
    assert typed_knot(c, 5, "3") is c


@pytest.mark.parametrize(
    "index, text, words",
    [
        (5, "x", "t₅: 'x' is not a number"),
        (5, "nan", "t₅: nan is not a finite number"),
        (5, "4.5", "t₅ = 4.5: knots stay in order, t₅ must lie between t₄ = 2 and t₆ = 4"),
        (5, "1", "between t₄ = 2 and t₆ = 4"),
        (0, "0.5", "t₀ is an end knot of an open curve"),
        (2, "0.1", "t₂ is an end knot"),
        (12, "9", "t₁₂ is an end knot"),
        (5, "2.0000000000000004", "too close to t₄"),
    ],
)
def test_typed_knot_refusals_name_the_knot_and_the_rule(index, text, words):
    c = examples.figure_6_7()
    with pytest.raises(TypedValueError, match=words):
        typed_knot(c, index, text)


def test_a_typed_knot_may_not_make_a_stack_beyond_the_degree():
    c = typed_knot(examples.figure_6_7(), 5, "4")  # t_5 = t_6 = 4: multiplicity 2 = d
    with pytest.raises(TypedValueError, match="t₄ = 4: t₅ = 4 already has multiplicity 2; inside the domain a knot repeats at most d = 2"):
        typed_knot(c, 4, "4")
    assert typed_knot(c, 4, "3.5").knots[4] == 3.5  # short of it is fine


def test_a_typed_knot_beyond_the_coordinate_limit():
    c = examples.wave(6, 2)
    c = c.with_knots(np.concatenate([c.knots[:-3], [2e12] * 3]))
    with pytest.raises(TypedValueError, match="beyond"):
        typed_knot(c, 3, "1.5e12")


def test_a_typed_knot_on_a_closed_curve_moves_its_periodic_copies_like_a_drag():
    c = examples.wave(8, 2, closed=True)
    n = c.n
    new = typed_knot(c, 4, "2.4")
    assert new.knots[4] == 2.4
    assert new.knots[4 + n] == pytest.approx(2.4 + c.period)
    assert np.allclose(new.knots[n:] - new.knots[:-n], new.period)
    assert np.array_equal(new.knots, drag_knot(c, 4, 2.4).knots)  # the drag's rules, exactly
    lo, hi = new.domain
    assert np.allclose(new.evaluate([lo]), new.evaluate([hi]))
    copy = typed_knot(c, 0, "-1.5")  # a knot left of the domain: its copy t_8 moves too
    assert copy.knots[0] == -1.5 and copy.knots[8] == pytest.approx(-1.5 + c.period)
    with pytest.raises(TypedValueError, match="between"):
        typed_knot(c, 4, "3.5")
