"""Smoke tests of the drawing benchmark (``--drag --drawing``): it runs on a small drawing, its drags move
the active curve in the drawing and alone, and its JSON has every figure. No timing is asserted."""

from __future__ import annotations

import json

import numpy as np

from bspline_editor.bench.drawing import drawing_of
from test_bench_drag import bench


def test_the_drawing_bench_runs_and_reports_every_figure():
    result = bench("--drawing", "--json", "--curves", "6", "--n", "12", "--rounds", "1", "--steps", "4")
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert out["curves"] == 6 and out["n"] == 12 and out["steps"] == 4
    assert out["steps_changed"]["drawing_point"] == 4 and out["steps_changed"]["one_point"] == 4
    assert out["steps_changed"]["drawing_knot"] >= 1 and out["steps_changed"]["one_knot"] >= 1
    for key in ("point_drag_ratio", "knot_drag_ratio", "view_step_p95_ms", "view_step_cpu_p95_ms", "whole_view_step_cpu_p95_ms", "open_dxf_s", "open_page_curve_s", "open_ratio"):
        assert out[key] > 0, key


def test_the_drawing_is_a_grid_of_separate_curves_with_the_middle_one_active():
    drawing = drawing_of(20, 10)
    assert len(drawing.curves) == 20 and drawing.active == 10 and len(set(drawing.names)) == 20
    boxes = np.array([[e.curve.points.min(axis=0), e.curve.points.max(axis=0)] for e in drawing.curves])
    left, right = boxes[:-1, 1, 0], boxes[1:, 0, 0]
    same_row = np.arange(19) % 10 != 9
    assert np.all(right[same_row] > left[same_row])  # neighbours in a row do not overlap


def test_bad_options_are_refused():
    for args in (["--curves", "0"], ["--n", "2"], ["--dxf", "/no/such.dxf"]):
        result = bench("--drawing", *args)
        assert result.returncode == 2 and "error" in result.stderr, args


def test_the_sheet_of_din_7200_s_make_up_is_opened_and_dragged_in():
    result = bench("--drawing", "--json", "--sheet", "--curves", "2", "--n", "8", "--rounds", "1", "--steps", "3")
    assert result.returncode == 0, result.stderr
    sheet = json.loads(result.stdout)["sheet"]
    assert sheet["curves"] == 1714 and (sheet["lines"], sheet["splines"], sheet["circles"]) == (1404, 260, 50)
    for key in ("open_s", "open_cpu_s", "point_drag_p95_ms", "point_drag_alone_p95_ms", "point_drag_ratio"):
        assert sheet[key] > 0, key
