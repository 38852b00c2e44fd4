"""The one way the file and fitting benchmarks time a piece of work: the median of a few
runs, with the garbage collector paused so that a collection does not land in one run."""

from __future__ import annotations

import gc
import statistics
import time

__all__ = ["median_ms"]


def median_ms(work, repeats: int) -> float:
    """Median milliseconds of ``work()`` over ``repeats`` runs (at least one), the collector paused."""
    times = []
    enabled = gc.isenabled()
    gc.disable()
    try:
        for _ in range(max(1, int(repeats))):
            start = time.perf_counter()
            work()
            times.append(time.perf_counter() - start)
    finally:
        if enabled:
            gc.enable()
    return 1e3 * statistics.median(times)
