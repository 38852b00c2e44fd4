"""Smoke test of the blending spline's drag benchmark (``python -m bspline_editor.bench --erbs --drag``): it runs,
drags a local point of each blending spline and a control point of each B-spline, every move changes the curve, and
the JSON holds the figures and the ratios. No timing is asserted."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys

import bspline_editor

ROOT = pathlib.Path(bspline_editor.__file__).parent.parent


def test_the_erbs_drag_benchmark_runs_and_reports_both_drags():
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen"}
    result = subprocess.run(
        [sys.executable, "-m", "bspline_editor.bench", "--erbs", "--drag", "--json", "--sizes", "20", "--steps", "4",
         "--rounds", "2"],
        capture_output=True, text=True, cwd=ROOT, env=env,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert set(out["erbs"]) == {"page", "20"} and set(out["bspline"]) == {"20"}
    for figures in (*out["erbs"].values(), *out["bspline"].values()):
        assert figures["p95_ms"] > 0 and figures["event_loop"]["p95_ms"] > 0
        assert figures["steps_changed"] == 2 * 4 and figures["event_loop"]["steps_changed"] == 2 * 4
    assert all(figures["dragged"].startswith("point ") for figures in out["erbs"].values())  # a local point, no handle
    assert out["erbs_vs_bspline"]["20"]["p95"] > 0 and out["target_p95_ms"] == 10.0
    assert out["local_point_drag_p95_ms"] == max(f["p95_ms"] for f in out["erbs"].values())
