"""The fitting benchmark: :func:`~bspline_editor.core.interpolate` of ``10^4`` points.

``interpolate_10k_ms()`` is the median wall time, in milliseconds, of interpolating
``10^4`` data points at degree 3 with centripetal parameters, open (the figure the
bench JSON reports as ``interpolate_10k_ms``); ``interpolate_10k_ms(closed=True)``
the same for a closed curve. The data are a fixed wavy loop, unevenly sampled, so
the parameters and knots are non-uniform. ``python -m bspline_editor.bench.fitting``
prints both as JSON. Pure numpy: no scipy, no Qt.
"""

from __future__ import annotations

import gc
import json
import statistics
import sys
import time

import numpy as np

__all__ = ["data", "interpolate_10k_ms", "run", "main"]


def data(m: int = 10**4, seed: int = 10) -> np.ndarray:
    """``m`` points on the loop ``r(a) = 1 + 0.2 sin 7a``, at sorted random angles (no two equal)."""
    rng = np.random.default_rng(seed)
    angles = np.sort(rng.uniform(0.0, 2.0 * np.pi, m))
    radius = 1.0 + 0.2 * np.sin(7.0 * angles)
    return np.column_stack([radius * np.cos(angles), radius * np.sin(angles)])


def interpolate_10k_ms(closed: bool = False, repeats: int = 7) -> float:
    """Median milliseconds of ``interpolate(data(10^4), 3, "centripetal", closed)`` over ``repeats`` runs."""
    from ..core import interpolate

    points = data()
    interpolate(points, 3, "centripetal", closed)  # warm-up
    times = []
    enabled = gc.isenabled()
    gc.disable()
    try:
        for _ in range(max(1, int(repeats))):
            start = time.perf_counter()
            interpolate(points, 3, "centripetal", closed)
            times.append(time.perf_counter() - start)
    finally:
        if enabled:
            gc.enable()
    return 1e3 * statistics.median(times)


def run(repeats: int = 7) -> dict:
    """``{"interpolate_10k_ms": open, "interpolate_10k_closed_ms": closed}``."""
    return {
        "interpolate_10k_ms": interpolate_10k_ms(False, repeats),
        "interpolate_10k_closed_ms": interpolate_10k_ms(True, repeats),
    }


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    repeats = 3 if "--quick" in argv else 7
    print(json.dumps(run(repeats)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
