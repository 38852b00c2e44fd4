"""The fitting benchmark: :func:`~bspline_editor.core.interpolate` of ``10^4`` points, and
reading a points file of ``10^6``.

``interpolate_10k_ms()`` is the median wall time, in milliseconds, of interpolating
``10^4`` data points at degree 3 with centripetal parameters, open (the figure the
bench JSON reports as ``interpolate_10k_ms``); ``interpolate_10k_ms(closed=True)``
the same for a closed curve. The data are a fixed wavy loop, unevenly sampled, so
the parameters and knots are non-uniform.

``parse_points_1m_ms()`` is the median wall time of reading a text file of ``10^6``
``x, y`` rows (a header, numbers in full precision, 40 MB) with
:func:`~bspline_editor.io.load_points_rows`, as File > Import points reads it: the
target is well under 5 s. Measured on the development machine (2 cores shared with
other work at a load of 8, numpy 2.4): 3.0 to 3.2 s wall time and 1.0 s of CPU time,
where the row-by-row read it replaces took 19.5 s wall and 6.4 s CPU under the same
load.

``python -m bspline_editor.bench.fitting`` prints the three as JSON. Pure numpy: no
scipy, no Qt.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile

import numpy as np

from .timing import median_ms

__all__ = ["data", "interpolate_10k_ms", "parse_points_1m_ms", "points_text", "run", "main"]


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
    return median_ms(lambda: interpolate(points, 3, "centripetal", closed), repeats)


def points_text(m: int = 10**6) -> str:
    """A points file of :func:`data` ``(m)``: the header ``x, y`` and one ``x, y`` row per point, in full precision."""
    return "x, y\n" + "".join(f"{x!r}, {y!r}\n" for x, y in data(m).tolist())


def parse_points_1m_ms(repeats: int = 3, m: int = 10**6) -> float:
    """Median milliseconds of :func:`~bspline_editor.io.load_points_rows` of a file of ``m`` rows."""
    from ..io import load_points_rows

    folder = tempfile.mkdtemp(prefix="bspline-bench-")
    path = os.path.join(folder, "points.txt")
    try:
        with open(path, "w", encoding="utf-8") as f:
            f.write(points_text(m))
        if len(load_points_rows(path).points) != m:  # the work is what it should be
            raise AssertionError(f"the file of {m} rows did not read as {m} points")
        return median_ms(lambda: load_points_rows(path), repeats)
    finally:
        os.unlink(path)
        os.rmdir(folder)


def run(repeats: int = 7) -> dict:
    """``{"interpolate_10k_ms": open, "interpolate_10k_closed_ms": closed, "parse_points_1m_ms": read}``."""
    return {
        "interpolate_10k_ms": interpolate_10k_ms(False, repeats),
        "interpolate_10k_closed_ms": interpolate_10k_ms(True, repeats),
        "parse_points_1m_ms": parse_points_1m_ms(1 if repeats < 7 else 3),
    }


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    repeats = 3 if "--quick" in argv else 7
    print(json.dumps(run(repeats)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
