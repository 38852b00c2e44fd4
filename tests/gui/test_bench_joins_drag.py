"""Smoke test of the joins drag benchmark: it runs, drags the point next to the first join and reports the
figures of both windows in its JSON. No timing is asserted."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys

import bspline_editor

ROOT = pathlib.Path(bspline_editor.__file__).parent.parent


def test_the_joins_drag_benchmark_runs_and_reports_both_windows():
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen"}
    result = subprocess.run(
        [sys.executable, "-m", "bspline_editor.bench.joins_drag", "--json", "--n", "20", "--steps", "4", "--rounds", "1"],
        capture_output=True, text=True, cwd=ROOT, env=env,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert out["n"] == 20 and out["joins"] == 10 and out["steps"] == 4
    assert out["shown"]["p95_ms"] > 0 and out["off"]["p95_ms"] > 0 and "added_p95_ms" in out
    cpu = out["cpu"]  # the main thread's CPU time a step, beside the wall-clock time
    assert 0 < cpu["shown"]["p95_ms"] <= out["shown"]["p95_ms"] * 1.5 and 0 < cpu["off"]["p95_ms"]
    assert {"added_median_ms", "added_p95_ms"} <= set(cpu)
    assert len(out["labels"]) == 10 and out["labels"][1:] == ["G2"] * 9  # the chain's other joins stay G2
