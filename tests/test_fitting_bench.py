"""Smoke tests of the fitting benchmark (no timing asserted) and of fitting's imports (numpy only)."""

from __future__ import annotations

import json
import pathlib
import subprocess
import sys

import bspline_editor
from bspline_editor.bench.fitting import data, interpolate_10k_ms, parse_points_1m_ms, points_text

ROOT = pathlib.Path(bspline_editor.__file__).parent.parent


def test_the_benchmark_data_are_ten_thousand_distinct_points():
    points = data()
    assert points.shape == (10**4, 2)
    assert len({tuple(p) for p in points}) == 10**4


def test_interpolate_10k_ms_returns_milliseconds():
    assert interpolate_10k_ms(repeats=1) > 0
    assert interpolate_10k_ms(closed=True, repeats=1) > 0


def test_the_points_file_of_the_benchmark_reads_back_as_its_data():
    from bspline_editor.io import parse_points_text

    assert parse_points_text(points_text(1000)).tolist() == data(1000).tolist()
    assert parse_points_1m_ms(repeats=1, m=1000) > 0


def test_the_module_prints_the_figures_as_json_and_loads_no_scipy_or_qt():
    code = (
        "import sys, json\n"
        "from bspline_editor.bench.fitting import main\n"
        "main(['--quick'])\n"
        "print(json.dumps(sorted(m for m in {k.split('.')[0] for k in sys.modules} "
        "if m in ('scipy', 'PySide6', 'pyqtgraph'))))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    figures, loaded = result.stdout.strip().splitlines()
    out = json.loads(figures)
    assert set(out) == {"interpolate_10k_ms", "interpolate_10k_closed_ms", "parse_points_1m_ms"}
    assert all(isinstance(v, float) and v > 0 for v in out.values())
    assert json.loads(loaded) == []
