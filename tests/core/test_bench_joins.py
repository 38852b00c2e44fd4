"""``python -m bspline_editor.bench --joins``: it runs and reports the deviation of both pairs (the speed
itself is the benchmark's to measure, never asserted here)."""

from __future__ import annotations

import json

from bspline_editor.bench.__main__ import main


def test_the_joins_benchmark_reports_both_pairs(capsys):
    assert main(["--joins", "--quick"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert set(result["targets"]) == {"deviation_1000_close_ms", "deviation_1000_apart_ms"}
    for key in result["targets"]:
        assert result[key] > 0 and isinstance(result["meets_targets"][key], bool)
    close, apart = result["found"]["close"], result["found"]["apart"]
    assert 0 <= close["smallest"] < 1e-6 < close["largest"] < 1.0  # the noisy copy crosses the wave
    assert 0 < apart["smallest"] < apart["largest"]
