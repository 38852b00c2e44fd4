"""What the join labels and the curvature graph add to a drag: the drag benchmark's point drag (a circle of
mouse moves, each step the move and a forced repaint of the plots) at n = 1000 in a drawing with 10 joins
(the active wave's end and a chain of 10 small cubics, each matched G2 to the one before), the third
control point from the joined end dragged, so the first join's label changes at every move.

Two windows take turns: one with the labels and the curvature graph shown, one with both off.
``python -m bspline_editor.bench.joins_drag [--json] [--n 1000] [--steps 200] [--rounds 3]`` prints the
median and the 95th percentile per step of each and the difference of the p95s (``added_p95_ms``), and the
same of the main thread's CPU time a step (``cpu``: ``time.thread_time``, which what other processes take
from a step on a busy machine does not reach).
"""

from __future__ import annotations

import argparse
import json
import sys

from .drag import _circle, _settle, _stats, _timed_steps
from .window_settings import own_settings

__all__ = ["main", "run"]

JOINS = 10


def _drawing(n: int):
    """The wave of ``n`` points (active) and ``JOINS`` small cubics chained from its end, each matched G2."""
    import numpy as np

    from .. import examples
    from ..core import Curve, match
    from ..drawing import CurveEntry, Drawing

    wave = examples.wave(n, 3)
    curves, previous = [wave], wave
    size = float(np.ptp(wave.points[:, 1])) or 1.0
    for k in range(JOINS):
        end = previous.evaluate(np.array([previous.domain[1]]))[0]
        shape = np.array([[0, 0], [1, 0.6], [2, -0.4], [3, 0.5], [4, 0.1]]) * (0.05 * size)
        curves.append(match(Curve(end + shape, 3), "start", previous, "end", 2))
        previous = curves[-1]
    return Drawing(curves=[CurveEntry(c, f"Curve {i + 1}") for i, c in enumerate(curves)], active=0)


def _window(n: int, shown: bool):
    from PySide6 import QtCore

    from ..app import MainWindow

    own_settings()  # not the user's settings: their layout would change what is timed
    window = MainWindow()
    window.setAttribute(QtCore.Qt.WidgetAttribute.WA_DontShowOnScreen, True)
    window.resize(1400, 900)
    window.show()
    window.document.replace(_drawing(n))
    window.curve_view.fit()
    window.join_labels.set_shown(shown)
    window.curvature_graph.set_shown(shown)
    _settle()
    return window


def _repaint(window) -> None:
    window.curvature_graph.stack.currentWidget().viewport().repaint()
    window.curve_plot.viewport().repaint()
    window.side_menu.knot_text.viewport().repaint()


def _drag(window, steps: int, cpu_times: list):
    """The timed drag; ``cpu_times`` gets each step's CPU time of this thread (``time.thread_time``, from the
    move to the end of the repaint: what other processes take from the step is not in it)."""
    import time

    from ..app import drive
    from . import drag

    index = window.curve.n - 3
    start = drive.viewport_point(window.curve_plot, window.curve_view.point_scene_position(index))
    moved = [0.0]

    def move(*args, **kwargs):
        moved[0] = time.thread_time()
        return real_move(*args, **kwargs)

    def repaint(window):
        _repaint(window)
        cpu_times.append(time.thread_time() - moved[0])

    # the graph's plot is repainted in the basis plot's place; a step's CPU time from its move to its repaint
    (real, drag._repaint), (real_move, drive.move) = (drag._repaint, repaint), (drive.move, move)
    try:
        return _timed_steps(window, window.curve_plot, start, _circle(steps))
    finally:
        drag._repaint, drive.move = real, real_move


def run(n: int = 1000, steps: int = 200, rounds: int = 3) -> dict:
    import os

    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")  # as the other window benchmarks: no screen needed
    from PySide6 import QtWidgets

    _app = QtWidgets.QApplication.instance() or QtWidgets.QApplication(sys.argv[:1])
    windows = {shown: _window(n, shown) for shown in (True, False)}
    times, cpu = {True: [], False: []}, {True: [], False: []}
    labels = []
    for _ in range(rounds):
        for shown, window in windows.items():
            step_times, _changed = _drag(window, steps, cpu[shown])
            times[shown] += step_times
            window.document.undo()
            _settle()
        labels.append(windows[True].join_labels.texts())
    (on_median, on_p95), (off_median, off_p95) = _stats(times[True]), _stats(times[False])
    result = {
        "n": n, "joins": JOINS, "steps": steps, "rounds": rounds,
        "shown": {"median_ms": on_median, "p95_ms": on_p95}, "off": {"median_ms": off_median, "p95_ms": off_p95},
        "added_p95_ms": on_p95 - off_p95,
    }  # fmt: skip
    (cpu_on_median, cpu_on_p95), (cpu_off_median, cpu_off_p95) = _stats(cpu[True]), _stats(cpu[False])
    result["cpu"] = {
        "shown": {"median_ms": cpu_on_median, "p95_ms": cpu_on_p95}, "off": {"median_ms": cpu_off_median, "p95_ms": cpu_off_p95},
        "added_median_ms": cpu_on_median - cpu_off_median, "added_p95_ms": cpu_on_p95 - cpu_off_p95,
    }  # fmt: skip
    result["labels"] = labels[-1]
    for window in windows.values():
        window.document.mark_saved()
        window.close()
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bspline_editor.bench.joins_drag", description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--n", type=int, default=1000)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args(argv)
    result = run(args.n, args.steps, args.rounds)
    if args.json:
        print(json.dumps(result))
    else:
        print(f"point drag at n = {result['n']}, {result['joins']} joins; ms per step")
        for name in ("shown", "off"):
            s = result[name]
            print(f"  labels and graph {name:5}: median {s['median_ms']:.2f}  p95 {s['p95_ms']:.2f}")
        print(f"  added to the p95: {result['added_p95_ms']:.2f} ms")
        cpu = result["cpu"]
        print(f"  main thread's CPU time: added {cpu['added_median_ms']:.2f} ms to the median, {cpu['added_p95_ms']:.2f} ms to the p95")
    return 0


if __name__ == "__main__":
    sys.exit(main())
