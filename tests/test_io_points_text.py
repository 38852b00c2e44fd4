"""Data points from text files (File > Import points): separators, header, comments, and errors naming the line."""

import numpy as np
import pytest

from bspline_editor import io
from bspline_editor.io import DocumentError, load_points_text, parse_points_text


@pytest.mark.parametrize(
    "text",
    [
        "0,0\n1.5,2\n-3e2,4\n",
        "0;0\n1.5;2\n-3e2;4\n",
        "0\t0\n1.5\t2\n-3e2\t4\n",
        "0 0\n  1.5   2  \n-3e2 4\n",
        "x, y\n0, 0\n1.5, 2\n-3e2, 4\n",
        "# a measured profile\n\nX;Y\n0;0  # origin\n\n1.5;2\n# skipped\n-3e2;4;\n",
        "\ufeff0,0\r\n1.5,2\r\n-3e2,4\r\n",
    ],
)
def test_the_separators_a_header_blank_lines_and_comments(text):
    points = parse_points_text(text)
    assert points.tolist() == [[0.0, 0.0], [1.5, 2.0], [-300.0, 4.0]]
    assert not points.flags.writeable


def test_a_header_naming_x_and_y_picks_those_columns(tmp_path):
    curve_csv = tmp_path / "curve.csv"
    from bspline_editor import examples

    io.export_points_csv(examples.figure_6_7(), curve_csv, samples_per_span=4)
    points = load_points_text(curve_csv)
    rows = np.loadtxt(curve_csv, delimiter=",", skiprows=1)
    assert np.array_equal(points, rows[:, 1:])
    assert parse_points_text("y,x\n1,2\n3,4\n").tolist() == [[2.0, 1.0], [4.0, 3.0]]


@pytest.mark.parametrize(
    "text, line, what",
    [
        ("0,0\n1\n2,2\n", 2, "expected two numbers x, y"),
        ("0,0\n1,2,3\n", 2, "expected two numbers x, y"),
        ("x,y\n0,0\n1,b\n", 3, "'b' is not a number"),
        ("0,0\n\n# c\n1,inf\n", 4, "not a finite number"),
        ("0,0\nnan,1\n", 2, "not a finite number"),
        ("t,x,y\n0,1,2\n1,2\n", 3, "expected 3 fields"),
        ("0,0\nx,y\n", 2, "'x' is not a number"),
    ],
)
def test_a_malformed_file_is_refused_naming_the_line(text, line, what):
    with pytest.raises(DocumentError, match=f"pts.txt, line {line}: .*{what}"):
        parse_points_text(text, "pts.txt")


def test_too_few_points_an_empty_a_missing_and_a_huge_file(tmp_path, monkeypatch):
    with pytest.raises(DocumentError, match="at least two data points, the file has 1"):
        parse_points_text("# one\n1,2\n", "one.txt")
    empty = tmp_path / "empty.txt"
    empty.write_text("  \n")
    with pytest.raises(DocumentError, match="empty"):
        load_points_text(empty)
    with pytest.raises(DocumentError, match="no such file"):
        load_points_text(tmp_path / "missing.txt")
    big = tmp_path / "big.txt"
    big.write_text("0,0\n1,1\n" * 10)
    monkeypatch.setattr(io.files, "MAX_BYTES", 16)
    with pytest.raises(DocumentError, match="larger than"):
        load_points_text(big)
