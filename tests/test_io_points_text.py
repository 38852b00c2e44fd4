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
    monkeypatch.setattr(io.points_text, "MAX_POINTS_BYTES", 16)
    with pytest.raises(DocumentError, match="larger than"):
        load_points_text(big)


def test_a_points_file_may_be_larger_than_a_document(tmp_path, monkeypatch):
    # a points file has its own limit, far above a document's: 10^6 points of full precision fit in it
    assert io.points_text.MAX_POINTS_BYTES >= 64 * 1024 * 1024 > io.MAX_BYTES
    path = tmp_path / "many.txt"
    path.write_text("0.125,0.25\n1.5,2.5\n" * 8)
    monkeypatch.setattr(io.files, "MAX_BYTES", 16)
    assert len(load_points_text(path)) == 16
    monkeypatch.setattr(io.points_text, "MAX_POINTS_BYTES", 1024 * 1024)
    path.write_text("0.125,0.25\n" * 100_000)
    with pytest.raises(DocumentError, match=r"many.txt: the file is 1\.1 MB, larger than the 1 MB a points file"):
        load_points_text(path)


@pytest.mark.parametrize(
    "text, expected",
    [
        # a header with units, split at its commas only
        ("Point,X [mm],Y [mm],Z [mm]\n1,10.0,0.0,0.0\n2,11.5,0.5,0.0\n", [[10.0, 0.0], [11.5, 0.5]]),
        ("Point;X [mm];Y [mm];Z [mm]\n1;10,0000;0,0000;0,0000\n2;11,5000;0,5000;0,0000\n", [[10.0, 0.0], [11.5, 0.5]]),
        ("nr\ty (m)\tx (m)\n1\t0.5\t2\n2\t1.5\t3\n", [[2.0, 0.5], [3.0, 1.5]]),
        # three columns x y z without a header: x and y
        ("10 0 0\n11 1 0.5\n12 2 1\n", [[10.0, 0.0], [11.0, 1.0], [12.0, 2.0]]),
        ("10,0,0\n11,1,0.5\n", [[10.0, 0.0], [11.0, 1.0]]),
        # quoted numbers
        ('"x","y"\n"1.5","2"\n"3","-4e1"\n', [[1.5, 2.0], [3.0, -40.0]]),
        ("'1.5' '2'\n'3' '4'\n", [[1.5, 2.0], [3.0, 4.0]]),
        # decimal commas: with semicolons, tabs, spaces, quoted in a comma-separated row
        ("10,0000;0,0000\n11,5000;-0,5000\n", [[10.0, 0.0], [11.5, -0.5]]),
        ("10,5\t0,25\n11\t1\n", [[10.5, 0.25], [11.0, 1.0]]),
        ("1,5 2,5\n3,5 4,5\n", [[1.5, 2.5], [3.5, 4.5]]),
        ('"1,5","2,5"\n"3","4"\n', [[1.5, 2.5], [3.0, 4.0]]),
    ],
)
def test_headers_with_units_xyz_rows_quotes_and_decimal_commas(text, expected):
    assert parse_points_text(text).tolist() == expected


@pytest.mark.parametrize(
    "text, line, what",
    [
        ("0 0 0\n1 1\n", 2, "expected three numbers x, y, z"),
        ("1 2 3 4\n5 6 7 8\n", 1, r"expected two numbers x, y \(or three: x, y, z\)"),
        ("Point;X [mm];Y [mm]\n1;0,0;0,0\n2;1,0\n", 3, "expected 3 fields, as the header has"),
        ("10,0;0,0\n1,2,3;4\n", 2, "'1,2,3' is not a number"),
        ("x,y\n0,0\n" + "1,1\n" * 9000 + "2,zwei\n" + "3,3\n" * 9000, 9003, "'zwei' is not a number"),
    ],
)
def test_the_new_rows_are_refused_naming_the_line_too(text, line, what):
    with pytest.raises(DocumentError, match=f"pts.txt, line {line}: .*{what}"):
        parse_points_text(text, "pts.txt")


def test_every_point_keeps_its_line_number():
    rows = io.parse_points_rows("# profile\nx;y\n0;0\n\n1;1  # one\n# gap\n2;2\n", "p.txt")
    assert rows.points.tolist() == [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]
    assert rows.lines.tolist() == [3, 5, 7] and rows.name == "p.txt"
    assert not rows.lines.flags.writeable
    irregular = "0,0\n" + "1;1\n" * 5000 + "2,2\n\n3,3\n"  # read in chunks and row by row
    assert io.parse_points_rows(irregular).lines.tolist() == list(range(1, 5003)) + [5004]


REGULAR = [
    "0,0\n1.5,2\n-3e2,4\n",
    "x, y\n0, 0\n1.5, 2\n\n# c\n-3e2, 4 # d\n",
    "t,x,y\n0,1,2\n0.5,3,4\n",
    "10,0000;0,0000\n11,5000;0,5000\n",
    "Point;X [mm];Y [mm];Z [mm]\n1;10,0;0,0;0,0\n2;11,5;1;0\n",
    '"1.5";"2"\n"3";4\n',
    "0\t0\n1,5\t2\n",
    "1 2 3\n4 5 6\n",
    "0,0\nnan,1\n",
    "0;0\n1;x\n",
    "0 0\n1 ,2\n",
    "0,0\n  \n1,1\n",
]


@pytest.mark.parametrize("text", REGULAR)
def test_the_one_pass_reads_what_the_row_by_row_read_reads(text, monkeypatch):
    def read(text):
        try:
            rows = io.parse_points_rows(text, "f")
            return rows.points.tolist(), rows.lines.tolist()
        except DocumentError as exc:
            return str(exc)

    fast = read(text)
    monkeypatch.setattr(io.points_text, "_regular", lambda *args: None)
    assert read(text) == fast


def _refusal(path) -> str:
    with pytest.raises(DocumentError) as caught:
        load_points_text(path)
    return str(caught.value)


@pytest.mark.parametrize(
    "row, what",
    [
        ("1.5, " * 1_000_000 + "2", "expected two numbers x, y"),  # a 5 MB row of a million fields
        ("7, " + "9q" * 2_500_000, "is not a number"),  # a 5 MB field
        ("7 " + "8" * 5_000_000 + "z", "is not a number"),  # a 5 MB field in a blank-separated row
    ],
)
def test_a_5_mb_line_is_quoted_short_with_its_length(tmp_path, row, what):
    path = tmp_path / "long.txt"
    path.write_text(f"0,0\n1,1\n{row}\n3,3\n")
    message = _refusal(path)
    assert len(message) < 400, message[:400]
    assert message.startswith(f"{path}, line 3: ") and what in message
    assert f"({len(row)} characters)" in message  # the quoted line says how long it is
    assert "…'" in message  # the quote is cut and closed


def test_a_long_first_row_is_quoted_short(tmp_path):
    path = tmp_path / "first.txt"
    row = "1 2 " * 1_250_000 + "3"
    path.write_text(f"# points\n{row}\n")
    message = _refusal(path)
    assert len(message) < 300 and f"{path}, line 2: expected two numbers" in message
    assert f"({len(row)} characters)" in message
