"""Data points from a text file: one ``x, y`` row per point, for File > Import points.

The format is what spreadsheets, measuring software and hand-written lists give::

    # measured profile
    x; y
    0.0; 0.0
    1.5; 0.7

* the two numbers of a row are separated by a comma, a semicolon, a tab or spaces;
* the first row may be a header (a row without numbers, e.g. ``x,y``); a header
  that names an ``x`` and a ``y`` column picks those columns from rows of its
  width, so the editor's own ``t,x,y`` export reads back as its ``x, y``;
* blank lines and ``#`` comments (a whole line, or the rest of one) are ignored.

Anything else, a row without two numbers, a number that is not finite, fewer than
two points, is refused with a :class:`~bspline_editor.io.DocumentError` naming the
file and the line. Files are read bounded (:func:`.files.read_text`).
"""

from __future__ import annotations

import math
import re

import numpy as np

from .errors import DocumentError
from .files import read_text

__all__ = ["load_points_text", "parse_points_text"]

_SEPARATOR = re.compile(r"\s*[,;\t]\s*|\s+")


def _fields(line: str) -> list[str]:
    return _SEPARATOR.split(line.strip())


def _number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def _header_columns(fields: list[str]) -> tuple[int, int, int] | None:
    """``(x column, y column, row width)`` a header row asks for, or ``None`` if the row is not a header."""
    if any(_number(f) is not None for f in fields):
        return None
    names = [f.strip("\"'").lower() for f in fields]
    if "x" in names and "y" in names:
        return names.index("x"), names.index("y"), len(fields)
    return 0, 1, 2


def parse_points_text(text: str, name: str = "points") -> np.ndarray:
    """The ``(m, 2)`` data points of ``text`` (see the module for the format); ``name`` starts the error messages."""
    columns, width = (0, 1), 2
    header_allowed = True
    rows: list[tuple[float, float]] = []
    for number, raw in enumerate(text.removeprefix("\ufeff").splitlines(), start=1):
        line = raw.split("#", 1)[0].strip().rstrip(",;").strip()  # a spreadsheet's trailing separator too
        if not line:
            continue
        fields = _fields(line)
        if header_allowed:
            header_allowed = False
            header = _header_columns(fields)
            if header is not None:
                x, y, width = header
                columns = (x, y)
                continue
        if len(fields) != width:
            expected = "two numbers x, y" if width == 2 else f"{width} fields, as the header has"
            raise DocumentError(f"{name}, line {number}: expected {expected}, got {line!r}")
        values = [_number(fields[c]) for c in columns]
        for c, v in zip(columns, values):
            if v is None:
                raise DocumentError(f"{name}, line {number}: {fields[c]!r} is not a number (in {line!r})")
            if not math.isfinite(v):
                raise DocumentError(f"{name}, line {number}: {fields[c]!r} is not a finite number")
        rows.append((values[0], values[1]))
    if len(rows) < 2:
        raise DocumentError(f"{name}: a curve needs at least two data points, the file has {len(rows)}")
    points = np.array(rows, dtype=float)
    points.setflags(write=False)
    return points


def load_points_text(path) -> np.ndarray:
    """The data points in the text file at ``path`` (at most :data:`~bspline_editor.io.MAX_BYTES`)."""
    return parse_points_text(read_text(path, what="points file"), str(path))
