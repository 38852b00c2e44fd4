"""The joins benchmark: :func:`~bspline_editor.core.joins.deviation` between two curves of 1000 control
points (target at most 50 ms): :func:`~bspline_editor.examples.wave` ``(1000)`` and the same wave with its
control points moved at random (``0.05``, seed 3: close everywhere, crossing often), and the wave and
itself turned upside down and moved (apart, their nearest points far along).

``python -m bspline_editor.bench.joins [--quick]`` (or ``python -m bspline_editor.bench --joins``) prints
them as JSON with the largest and smallest distances found. Medians of a few runs (:func:`.timing.median_ms`).
Pure numpy.
"""

from __future__ import annotations

import json
import sys

from .timing import median_ms

__all__ = ["TARGETS", "pairs", "run", "main"]

#: Milliseconds each measurement should stay under.
TARGETS = {"deviation_1000_close_ms": 50.0, "deviation_1000_apart_ms": 50.0}


def pairs() -> dict:
    """The two pairs of 1000-point cubic curves, by name (``close``, ``apart``)."""
    import numpy as np

    from ..core import Curve
    from ..examples import wave

    a = wave(1000, 3)
    rng = np.random.default_rng(3)
    close = Curve(a.points + rng.normal(0, 0.05, a.points.shape), 3, a.knots)
    apart = Curve(a.points[::-1] * [1, -1] + [3, 2], 3)
    return {"close": (a, close), "apart": (a, apart)}


def run(repeats: int = 7) -> dict:
    """The median milliseconds of each pair's deviation, its largest and smallest distance, the targets and
    whether they are met."""
    from ..core.joins import deviation

    result, found = {}, {}
    for name, (a, b) in pairs().items():
        dev = deviation(a, b)  # warm-up: both curves' pieces
        result[f"deviation_1000_{name}_ms"] = round(median_ms(lambda a=a, b=b: deviation(a, b), repeats), 3)
        found[name] = {"largest": dev.largest, "smallest": dev.smallest}
    return {
        **result,
        "found": found,
        "targets": TARGETS,
        "meets_targets": {key: bool(result[key] <= limit) for key, limit in TARGETS.items()},
    }


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    print(json.dumps(run(3 if "--quick" in argv else 7)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
