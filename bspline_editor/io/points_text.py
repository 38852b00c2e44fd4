"""Data points from a text file: one ``x, y`` row per point, for File > Import points.

The format is what spreadsheets, measuring software, CAD point lists (``.xyz``)
and hand-written lists give::

    # measured profile
    Point;X [mm];Y [mm];Z [mm]
    1;0,0000;0,0000;0,0000
    2;1,5000;0,7000;0,0000

* the numbers of a row are separated by a semicolon, a tab, a comma or spaces
  (a row with a semicolon is split at its semicolons, else one with a tab at its
  tabs, else one with a comma at its commas, else at its spaces); a number may
  be quoted (``"1.5"``);
* a number is read as a typed table value is (:func:`~bspline_editor.typed_numbers.parse_number`):
  a single comma without a dot is the decimal point (``10,0000;0,0000``, or
  ``1,5 2,5`` separated by spaces);
* the first row may be a header (a row without numbers, e.g. ``x,y``); a header
  that names an ``x`` and a ``y`` column (units after the name are allowed:
  ``X [mm]``, ``y (m)``) picks those columns from rows of its width, so the
  editor's own ``t,x,y`` export reads back as its ``x, y``;
* without such a header a row holds ``x, y`` or ``x, y, z`` (the ``z`` is not
  used: the editor draws in the plane), as many as the first row has;
* blank lines and ``#`` comments (a whole line, or the rest of one) are ignored,
  and so is a spreadsheet's separator at the end of a row.

Anything else, a row of another width, a field that is not a number, a number
that is not finite, fewer than two points, is refused with a
:class:`~bspline_editor.io.DocumentError` naming the file and the line. Every point
keeps the number of the line it came from (:class:`PointRows`), so later messages
can name the line too. Files are read bounded (:data:`MAX_POINTS_BYTES`).

A regular file (every row split the same way) is read in one vectorised pass
(:func:`numpy.loadtxt`); only a file that pass does not take whole is read row by
row, which finds the line a message has to name. Both read the same numbers.
"""

from __future__ import annotations

import csv
import re
import warnings
from dataclasses import dataclass

import numpy as np

from .errors import DocumentError
from .files import read_text
from .quoting import quote
from ..typed_numbers import parse_number

__all__ = [
    "MAX_POINTS_BYTES",
    "PointRows",
    "load_points_rows",
    "load_points_text",
    "parse_points_rows",
    "parse_points_text",
]

#: No points file larger than this is read: 10^6 points of full-precision ``x, y, z`` fit in it.
MAX_POINTS_BYTES = 100 * 1024 * 1024

_UNIT = re.compile(r"\s*(\[.*\]|\(.*\))\s*$")  # "X [mm]", "y (m)"


@dataclass(frozen=True)
class PointRows:
    """The data points of a file, ``points`` (``(m, 2)``, read-only), and ``lines``, the
    (1-based) line of the file each point came from; ``name`` names the file."""

    points: np.ndarray
    lines: np.ndarray
    name: str = "points"

    def __post_init__(self):
        for array in (self.points, self.lines):
            array.setflags(write=False)

    def __reduce__(self):  # read-only again when it comes back from a worker process
        return PointRows, (self.points, self.lines, self.name)


def _is_number(text: str) -> bool:
    try:
        parse_number(text)
    except ValueError as exc:
        return "finite" in str(exc)  # inf and nan are numbers, refused later with their line
    return True


def _content(raw: str) -> str:
    """A line without its comment, surrounding blanks and a trailing separator."""
    return raw.split("#", 1)[0].strip().rstrip(",;").strip()


def _delimiter(line: str) -> str | None:
    for d in (";", "\t", ","):
        if d in line:
            return d
    return None


def _unquoted(field: str) -> str:
    return field.strip().strip("\"'").strip()


def _fields(line: str) -> list[str]:
    """The fields of a content line (see the module for the separators)."""
    d = _delimiter(line)
    if d is None:
        return [_unquoted(f) for f in line.split()]
    split = next(csv.reader([line], delimiter=d, skipinitialspace=True)) if '"' in line else line.split(d)
    fields = [_unquoted(f) for f in split]
    if d == "," and any(len(f.split()) > 1 for f in fields):
        tokens = [_unquoted(f) for f in line.split()]
        if all(_is_number(t) for t in tokens):  # "1,5 2,5": spaces between numbers with decimal commas
            return tokens
    return fields


def _header_columns(fields: list[str]) -> tuple[tuple[int, int], int | None] | None:
    """``((x column, y column), row width)`` a header row asks for (width ``None``: as the first row
    has), or ``None`` if the row is not a header."""
    if any(_is_number(f) for f in fields):
        return None
    names = [_UNIT.sub("", f).strip().lower() for f in fields]
    if "x" in names and "y" in names:
        return (names.index("x"), names.index("y")), len(fields)
    return (0, 1), None


@dataclass(frozen=True)
class _Layout:
    """How the rows of a file read: the ``columns`` of x and y, the ``width`` of a row (from the
    ``header``, else the first row), and the first row's ``delimiter`` (``None``: spaces)."""

    columns: tuple[int, int]
    width: int
    header: bool
    delimiter: str | None

    def expected(self) -> str:
        if self.header:
            return f"{self.width} fields, as the header has"
        return "two numbers x, y" if self.width == 2 else "three numbers x, y, z, as the first row has"


#: Rows read in one pass at a time, once the whole file did not read in one.
CHUNK = 4096

_FOREIGN = {";": "", "\t": ";", ",": ";\t", None: ",;\t"}  # a row with one of these splits otherwise


def _regular(lines: list[str], start: int, stop: int, layout: _Layout):
    """``(points, line numbers)`` of ``lines[start:stop]`` read in one pass, or ``None`` where that pass
    might read a row otherwise than :func:`_per_line` does (the caller then reads those rows one by one)."""
    body = "\n".join(lines[start:stop])
    if any(c in body for c in _FOREIGN[layout.delimiter]) or "'" in body:
        return None
    rows = lines[start:stop]
    if layout.delimiter != "," and "," in body:
        rows = body.replace(",", ".").split("\n")  # decimal commas: no other comma can be in a field here
    options = {"quotechar": '"'} if layout.delimiter is not None else {}
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "input contained no data": rows of comments only
            table = np.loadtxt(rows, dtype=float, delimiter=layout.delimiter, comments="#", ndmin=2, **options)
    except (ValueError, TypeError):
        return None
    if table.shape[0] == 0:
        table = np.empty((0, layout.width))
    if table.shape[1] != layout.width:
        return None
    points = table[:, list(layout.columns)]
    if not np.isfinite(points).all():
        return None
    m = len(points)
    if m == stop - start:
        numbers = np.arange(start + 1, stop + 1)
    else:
        numbers = np.array([start + 1 + i for i, raw in enumerate(lines[start:stop]) if _content(raw)], dtype=np.int64)
        if len(numbers) != m:
            return None
    return np.ascontiguousarray(points), numbers


def _field_reason(fields: list[str], layout: _Layout, exc: ValueError) -> str:
    """Why a field of a row is not a number, as :func:`parse_number` says it, the field quoted short (a field
    can be megabytes long: :func:`~bspline_editor.io.quoting.quote`)."""
    reason = str(exc)
    for c in layout.columns:
        shown = repr(fields[c].strip())
        if reason.startswith(shown):
            return quote(fields[c].strip()) + reason[len(shown) :]
    return reason


def _per_line(lines: list[str], start: int, stop: int, layout: _Layout, name: str):
    """``(points, line numbers)`` of ``lines[start:stop]``, row by row; a bad row is refused naming its line."""
    number_of = parse_number
    rows: list[tuple[float, float]] = []
    numbers: list[int] = []
    for number in range(start + 1, stop + 1):
        line = _content(lines[number - 1])
        if not line:
            continue
        fields = _fields(line)
        if len(fields) != layout.width:
            raise DocumentError(f"{name}, line {number}: expected {layout.expected()}, got {quote(line)}")
        try:
            rows.append(tuple(number_of(fields[c]) for c in layout.columns))
        except ValueError as exc:
            raise DocumentError(f"{name}, line {number}: {_field_reason(fields, layout, exc)} (in {quote(line)})") from None
        numbers.append(number)
    return np.array(rows, dtype=float).reshape(-1, 2), np.array(numbers, dtype=np.int64)


def _layout(lines: list[str], name: str) -> tuple[_Layout, int] | None:
    """The layout of the file's rows and the index of its first row after a header (``None``: no rows)."""
    content = (i for i, raw in enumerate(lines) if _content(raw))
    first = next(content, None)
    if first is None:
        return None
    columns, width, start = (0, 1), None, first
    head = _header_columns(_fields(_content(lines[first])))
    if head is not None:
        (columns, width), start = head, first + 1
        first = next(content, None)
        if first is None:
            return None
    line = _content(lines[first])
    header = width is not None
    if not header:
        width = len(_fields(line))
        if width not in (2, 3):
            expected = "two numbers x, y (or three: x, y, z)"
            raise DocumentError(f"{name}, line {first + 1}: expected {expected}, got {quote(line)}")
    return _Layout(columns, width, header, _delimiter(line)), start


def parse_points_rows(text: str, name: str = "points") -> PointRows:
    """The data points of ``text`` with their line numbers (see the module for the format); ``name``
    starts the error messages."""
    lines = text.removeprefix("\ufeff").splitlines()
    found = _layout(lines, name)
    points, numbers = np.empty((0, 2)), np.empty(0, dtype=np.int64)
    if found is not None:
        layout, start = found
        whole = _regular(lines, start, len(lines), layout)
        if whole is None:  # in chunks, and row by row only the chunks that need it
            parts = [
                _regular(lines, a, min(a + CHUNK, len(lines)), layout)
                or _per_line(lines, a, min(a + CHUNK, len(lines)), layout, name)
                for a in range(start, len(lines), CHUNK)
            ]
            whole = (np.concatenate([p for p, _ in parts]), np.concatenate([n for _, n in parts]))
        points, numbers = whole
    if len(points) < 2:
        raise DocumentError(f"{name}: a curve needs at least two data points, the file has {len(points)}")
    return PointRows(points, numbers, name)


def parse_points_text(text: str, name: str = "points") -> np.ndarray:
    """The ``(m, 2)`` data points of ``text`` (:func:`parse_points_rows` without the line numbers)."""
    return parse_points_rows(text, name).points


def load_points_rows(path) -> PointRows:
    """The data points in the text file at ``path`` (at most :data:`MAX_POINTS_BYTES`), with their line numbers."""
    return parse_points_rows(read_text(path, what="points file", max_bytes=MAX_POINTS_BYTES), str(path))


def load_points_text(path) -> np.ndarray:
    """The data points in the text file at ``path`` (:func:`load_points_rows` without the line numbers)."""
    return load_points_rows(path).points
