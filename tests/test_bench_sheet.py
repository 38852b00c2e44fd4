"""The drawing benchmark's stand-in sheet (no Qt): a DXF of DIN 7200's make-up that reads back, as File ▸
Import DXF reads it, as 1 404 lines, 260 cubic splines and 50 closed circles, the same file every time."""

import numpy as np

from bspline_editor import io
from bspline_editor.bench.sheet import CIRCLES, LINES, SPLINES, write_sheet


def test_the_sheet_reads_back_as_its_lines_splines_and_circles(tmp_path):
    path = tmp_path / "sheet.dxf"
    assert write_sheet(str(path)) == LINES + SPLINES + CIRCLES == 1714
    read = io.read_dxf_drawing(str(path))
    curves = [e.curve for e in read.entries]
    assert len(curves) == 1714
    lines = [c for c in curves if c.degree == 1 and c.n == 2]
    closed = [c for c in curves if c.closed or np.allclose(c.points[0], c.points[-1])]
    cubic = [c for c in curves if c.degree == 3 and not c.closed and 6 <= c.n <= 12]
    assert len(lines) == LINES and len(closed) == CIRCLES and len(cubic) == SPLINES


def test_the_sheet_is_the_same_every_time(tmp_path):
    a, b = tmp_path / "a.dxf", tmp_path / "b.dxf"
    write_sheet(str(a))
    write_sheet(str(b))
    first = [e.curve.points for e in io.read_dxf_drawing(str(a)).entries]
    second = [e.curve.points for e in io.read_dxf_drawing(str(b)).entries]
    assert all(np.array_equal(p, q) for p, q in zip(first, second, strict=True))
