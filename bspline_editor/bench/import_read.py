"""The import benchmark: does the window keep answering while a large file is read?

A DXF file of ``--splines`` SPLINE entities of ``--points`` control points each
(degree 3, clamped uniform knots; the default 8000 of 100 is about 60 MB, near
the largest a DXF file may be here) is written (fast: text built directly, not
with ``ezdxf``), then imported with File ▸ Import DXF… in the real window
(offscreen), its questions answered by code. While the worker thread reads, a
10 ms timer on the GUI thread asks the curve plot to repaint and records the
time between its turns: the longest gap is the longest the window did not
answer. The same is measured for the same time without an import (the
machine's own noise), and, with ``--text M``, for File ▸ Import points… of a
text file of ``M`` points (the import dialog answered with Cancel, so only the
read is timed).

``python -m bspline_editor.bench --import [--splines N] [--points M] [--text M] [--json]``
prints the time of the read and the longest, 99th-percentile and median gaps
between event-loop turns (target: the longest under 100 ms).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time

import numpy as np

from .window_settings import own_settings

__all__ = ["main", "write_big_dxf", "write_points_text"]

TICK_MS = 10


def write_big_dxf(path: str, splines: int, points: int, degree: int = 3, seed: int = 1) -> int:
    """Write ``splines`` SPLINE entities of ``points`` control points (random walks); returns the file's size."""
    rng = np.random.default_rng(seed)
    knots = np.concatenate([np.zeros(degree), np.linspace(0.0, 1.0, points - degree + 1), np.ones(degree)])
    knot_text = "".join(f"40\n{k!r}\n" for k in knots.tolist())
    head = f"100\nAcDbEntity\n8\n0\n100\nAcDbSpline\n70\n8\n71\n{degree}\n72\n{len(knots)}\n73\n{points}\n74\n0\n"
    with open(path, "w", encoding="ascii") as f:
        f.write("0\nSECTION\n2\nHEADER\n9\n$ACADVER\n1\nAC1015\n0\nENDSEC\n0\nSECTION\n2\nENTITIES\n")
        for s in range(splines):
            xy = np.cumsum(rng.normal(size=(points, 2)), axis=0) + [s % 100 * 20.0, s // 100 * 20.0]
            body = "".join(f"10\n{x!r}\n20\n{y!r}\n30\n0.0\n" for x, y in xy.tolist())
            f.write(f"0\nSPLINE\n5\n{s + 256:X}\n{head}{knot_text}{body}")
        f.write("0\nENDSEC\n0\nEOF\n")
    return os.path.getsize(path)


def write_points_text(path: str, m: int, seed: int = 2) -> int:
    """Write ``m`` points ``x,y`` (a noisy circle of radius 900, whole numbers: 10^6 points stay under the
    10 MB a points file may have), one a line; returns the file's size."""
    rng = np.random.default_rng(seed)
    a = np.sort(rng.uniform(0.0, 2 * np.pi, m))
    xy = np.column_stack([np.cos(a), np.sin(a)]) * (900.0 + rng.uniform(-30.0, 30.0, (m, 1)))
    np.savetxt(path, xy, fmt="%.0f", delimiter=",", header="x,y", comments="")
    return os.path.getsize(path)


def _gaps_while(app, window, busy, start) -> tuple[float, np.ndarray]:
    """Run the event loop from ``start()`` until ``busy()`` is False; (seconds taken, gaps in ms between ticks)."""
    from PySide6 import QtCore

    gaps: list[float] = []
    last = [0.0]
    loop = QtCore.QEventLoop()

    def tick():
        now = time.perf_counter()
        gaps.append(now - last[0])
        last[0] = now
        window.curve_plot.viewport().update()
        if not busy():
            loop.quit()

    timer = QtCore.QTimer()
    timer.timeout.connect(tick)
    timer.start(TICK_MS)
    t0 = last[0] = time.perf_counter()
    start()
    loop.exec()
    timer.stop()
    return time.perf_counter() - t0, np.array(gaps[1:] or [0.0]) * 1000.0


def _figures(seconds: float, gaps: np.ndarray) -> dict:
    return {
        "seconds": round(seconds, 3),
        "max_gap_ms": round(float(gaps.max()), 1),
        "p99_gap_ms": round(float(np.percentile(gaps, 99)), 1),
        "median_gap_ms": round(float(np.median(gaps)), 1),
        "turns": int(gaps.size),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bspline_editor.bench --import", description=__doc__.split("\n\n")[0])
    parser.add_argument("--splines", type=int, default=8000)
    parser.add_argument("--points", type=int, default=100)
    parser.add_argument("--text", type=int, default=0, help="also import a text file of this many points")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6 import QtWidgets

    from ..app import MainWindow
    from ..app.drive import settle

    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([])
    own_settings()  # not the user's settings: their layout would change what is timed
    window = MainWindow(None)
    window.resize(1200, 800)
    window.show()
    settle(window)
    fa = window.file_actions
    fa.ask_save_changes = lambda doing: "discard"
    errors = []
    fa.show_error = lambda title, message: errors.append(f"{title}: {message[:200]}")
    fa.points_import.ask_import = lambda points, name: None
    result: dict = {}
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "big.dxf")
        t = time.perf_counter()
        size = write_big_dxf(path, args.splines, args.points)
        result["dxf"] = {"bytes": size, "splines": args.splines, "points": args.points, "written_s": round(time.perf_counter() - t, 2)}
        seconds, gaps = _gaps_while(app, window, lambda: fa.reader.busy, lambda: fa.import_dxf(path, wait=False))
        result["dxf"].update(_figures(seconds, gaps))
        result["dxf"]["imported"] = window.curve.n == args.points
        idle_s = min(seconds, 5.0)
        end = time.perf_counter() + idle_s
        seconds, gaps = _gaps_while(app, window, lambda: time.perf_counter() < end, lambda: None)
        result["idle"] = _figures(seconds, gaps)
        if args.text:
            text = os.path.join(folder, "points.txt")
            size = write_points_text(text, args.text)
            seconds, gaps = _gaps_while(
                app, window, lambda: fa.reader.busy, lambda: fa.points_import.run(text, wait=False)
            )
            result["text"] = {"bytes": size, "points": args.text, **_figures(seconds, gaps)}
    result["errors"] = errors
    window.close()
    if args.json:
        print(json.dumps(result))
        return 0
    for name, r in result.items():
        if name == "errors":
            continue
        what = f"{r['bytes'] / 1e6:.1f} MB" if "bytes" in r else "no import"
        print(
            f"{name:5} {what:>9}: {r['seconds']:7.2f} s, event-loop gaps max {r['max_gap_ms']:.1f} ms,"
            f" p99 {r['p99_gap_ms']:.1f} ms, median {r['median_gap_ms']:.1f} ms ({r['turns']} turns)"
        )
    for e in errors:
        print("error:", e)
    return 0


if __name__ == "__main__":
    sys.exit(main())
