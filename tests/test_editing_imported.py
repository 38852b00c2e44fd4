"""What File > Import points makes of data points, without Qt: the repeats offered to be dropped, the
fitting error naming the file's lines, and the interpolant of the dialog taken, not solved again."""

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.core import EqualPointsError
from bspline_editor.drawing import Drawing
from bspline_editor.editing import through_points
from bspline_editor.editing.imported import (
    ImportChoice,
    drop_repeats,
    drop_repeats_question,
    fit_problem,
    import_fit,
    imported_drawing,
    repeated_points,
)

DATA = np.array([[0, 0], [1, 1], [1, 1], [1, 1], [2, 0], [3, 1], [3, 1], [4, 0]], dtype=float)
LINES = np.array([2, 3, 4, 6, 7, 8, 9, 10])


def test_the_repeats_are_the_points_equal_to_the_one_before():
    assert repeated_points(DATA).tolist() == [2, 3, 6]
    assert repeated_points(DATA[:1]).tolist() == [] and repeated_points(DATA[[0, 1, 0]]).tolist() == []
    points, lines = drop_repeats(DATA, LINES)
    assert points.tolist() == [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]] and lines.tolist() == [2, 3, 7, 8, 10]


def test_the_question_names_the_first_repeat_s_lines_and_the_count():
    question = drop_repeats_question(DATA, LINES, "p.txt")
    assert question.startswith("Lines 3 and 4 of p.txt hold the same point, (1.0, 1.0), and 2 more lines repeat")
    assert question.endswith("Drop the 3 repeated points and fit?")
    one = drop_repeats_question(DATA[:3], LINES[:3], "p.txt")
    assert "more" not in one and one.endswith("Drop the 1 repeated point and fit?")
    assert drop_repeats_question(DATA[[0, 1, 4]], LINES[[0, 1, 4]], "p.txt") is None


def test_a_fitting_error_names_the_lines_of_the_equal_points():
    with pytest.raises(EqualPointsError) as caught:
        import_fit(DATA, ImportChoice("interpolate", 3, "chordal"))
    exc = caught.value
    named = fit_problem(exc, LINES, "p.txt")
    assert named.startswith("p.txt, lines 3 and 4: data points 1 and 2 are equal, (1.0, 1.0)")
    assert fit_problem(exc, LINES).startswith("lines 3 and 4: data points 1 and 2")
    assert fit_problem(exc) == str(exc) and fit_problem(ValueError("bad"), LINES, "p.txt") == "p.txt: bad"


@pytest.mark.parametrize("closed", [False, True])
def test_the_dialog_s_interpolant_is_taken_not_solved_again(closed, monkeypatch):
    points, _ = drop_repeats(DATA, LINES)
    choice = ImportChoice("interpolate", 3, "centripetal", closed)
    fit = import_fit(points, choice)
    solved = []
    real = through_points.interpolation
    monkeypatch.setattr(through_points, "interpolation", lambda *args: solved.append(1) or real(*args))
    drawing = imported_drawing(Drawing(examples.figure_6_7()), points, choice, fit)
    assert not solved and drawing.curve is fit.curve and np.array_equal(drawing.fit.points, points)
    # a fit of another kind is not taken for one
    other = import_fit(points, ImportChoice("interpolate", 2, "centripetal", closed))
    again = imported_drawing(Drawing(examples.figure_6_7()), points, choice, other)
    assert solved and again.curve == fit.curve
