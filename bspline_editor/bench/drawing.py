"""The drawing benchmark: the window with a drawing of many curves, side by side with one curve, in one run.

``python -m bspline_editor.bench --drag --drawing [--json]`` (or ``--drawing`` alone) measures:

- **the drags in a drawing**: a control-point drag and a knot drag of the active curve in a drawing
  of ``--curves`` (100) curves of ``--n`` (100) points, and the same drags in a window of that one
  curve; the two windows take turns (``--rounds``), and the figure is the ratio of the p95s (the
  inactive curves are still during a drag: they should cost nothing);
- **pan and zoom of the drawing**: each step sets the plot's range (a pan by a tenth of the view, or a
  zoom by 1.25 in or out, as a wheel step does) and forces the curve plot's repaint; median and p95 over
  the steps, of the time and of the main thread's CPU time, the active curve fitted to the view at first,
  then the same steps with the whole drawing in view at first;
- **opening a DXF of the drawing's curves to the first paint**, against opening the page's curve: a new
  window made, the file read and imported (:func:`bspline_editor.io.read_dxf_drawing`, as File ▸
  Import DXF does, without its background thread) and both plots painted; the ratio and the
  difference in seconds. With ``--dxf PATH`` a real drawing is opened the same way too (e.g. QCAD's
  DIN 7200 template), with its time and curve count;
- with ``--sheet``, **a sheet of DIN 7200's make-up** (:mod:`.sheet`: 1 404 lines, 260 splines, 50
  circles, written by ezdxf, a stand-in for the template, which is not on this machine) opened to
  its first paint, and a point drag of its largest spline against that spline alone.

The drags are the ones of :mod:`.drag` (the same 200 steps on a circle, a forced repaint per step).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time

from .drag import _knot_drag, _point_drag, _settle, _stats
from .window_settings import own_settings

__all__ = ["main", "run"]

CURVES = 100
N = 100
ROUNDS = 2
STEPS = 200
VIEW_STEPS = 120


def drawing_of(count: int, n: int, degree: int = 3):
    """``count`` wave curves of ``n`` points on a grid (rows of ten), the middle one active."""
    import numpy as np

    from .. import examples
    from ..drawing import CurveEntry, Drawing

    wave = examples.wave(n, degree)
    lo, hi = wave.points.min(axis=0), wave.points.max(axis=0)
    step = (hi - lo) * 1.15
    entries = []
    for i in range(count):
        shift = np.array([(i % 10) * step[0], (i // 10) * step[1]])
        entries.append(CurveEntry(wave.with_points(wave.points + shift), f"Curve {i + 1}"))
    return Drawing(curves=entries, active=count // 2)


def _window(state, size=(1400, 900)):
    from PySide6 import QtCore

    from ..app import MainWindow

    own_settings()  # not the user's settings: their layout would change what is timed
    window = MainWindow()
    window.setAttribute(QtCore.Qt.WidgetAttribute.WA_DontShowOnScreen, True)
    window.resize(*size)
    window.show()
    window.document.replace(state)
    window.curve_view.fit()
    _settle()
    return window


def _view_steps(window, steps: int = VIEW_STEPS, whole: bool = False) -> tuple[list[float], list[float]]:
    """Pan and zoom steps of the curve plot, each timed with a forced repaint of the curve plot: the seconds
    each took, and the main thread's CPU seconds (``time.thread_time``: what a loaded machine does not add).
    The view is fitted to the active curve at first, or with ``whole`` to the whole drawing."""
    box = window.curve_view.view_box
    window.curve_view.fit(window.document.drawing.curves if whole else None)
    _settle()
    times, cpu = [], []
    for i in range(steps):
        (x0, x1), (y0, y1) = box.viewRange()
        w, h = x1 - x0, y1 - y0
        kind = i % 4
        if kind < 2:  # a wheel step in, then one out again, about the view's centre
            f = 0.8 if kind == 0 else 1.25
            cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
            rng = ((cx - 0.5 * w * f, cx + 0.5 * w * f), (cy - 0.5 * h * f, cy + 0.5 * h * f))
        else:  # a pan by a tenth of the view, right and back
            dx = 0.1 * w * (1 if kind == 2 else -1)
            rng = ((x0 + dx, x1 + dx), (y0, y1))
        _settle(12)
        t0, c0 = time.perf_counter(), time.thread_time()
        box.setRange(xRange=rng[0], yRange=rng[1], padding=0.0)
        window.curve_plot.viewport().repaint()
        times.append(time.perf_counter() - t0)
        cpu.append(time.thread_time() - c0)
    return times, cpu


def _open(state_or_path) -> tuple[float, int]:
    """Seconds from a new window to its first paint with ``state_or_path`` (a curve, or a DXF file read and
    imported as a drawing)."""
    from PySide6 import QtWidgets

    from .. import io
    from ..app import MainWindow
    from ..drawing import CurveEntry, Drawing

    app = QtWidgets.QApplication.instance()
    t0 = time.perf_counter()
    own_settings()  # not the user's settings: their layout would change what is timed
    window = MainWindow()
    window.resize(1400, 900)
    window.show()
    if isinstance(state_or_path, str):
        read = io.read_dxf_drawing(state_or_path)
        window.document.replace(Drawing(curves=[CurveEntry(e.curve, e.name) for e in read.entries], active=0))
        window.curve_view.fit()
    else:
        window.document.replace(state_or_path)
    app.processEvents()
    window.basis_plot.viewport().repaint()
    window.curve_plot.viewport().repaint()
    seconds = time.perf_counter() - t0
    count = len(window.document.drawing.curves)
    window.close()
    window.deleteLater()
    app.processEvents()
    return seconds, count


def run(
    curves: int = CURVES, n: int = N, rounds: int = ROUNDS, steps: int = STEPS, dxf: str | None = None, sheet: bool = False
) -> dict:
    """The figures of the module docstring, as a dict (milliseconds, seconds and ratios)."""
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6 import QtWidgets

    from .. import io

    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    drawing = drawing_of(curves, n)
    many, one = _window(drawing), _window(drawing.curve)
    pooled, changed = {}, {}
    for _ in range(rounds):
        for name, window in (("drawing", many), ("one", one)):
            for key, drag in (("point", _point_drag), ("knot", _knot_drag)):
                times, moved = drag(window, False, steps)
                pooled.setdefault((name, key), []).extend(times)
                changed[(name, key)] = changed.get((name, key), 0) + moved
    view, view_cpu = _view_steps(many, VIEW_STEPS * rounds)
    whole, whole_cpu = _view_steps(many, VIEW_STEPS * rounds, whole=True)
    for window in (many, one):
        window.close()
        window.deleteLater()
    app.processEvents()
    stats = {k: _stats(v) for k, v in pooled.items()}
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "drawing.dxf")
        io.export_dxf_drawing([(e.name, e.curve) for e in drawing.curves], path)
        opened = [(_open(path)[0], _open(drawing.curve)[0]) for _ in range(rounds)]
    dxf_s = min(a for a, _ in opened)
    page_s = min(b for _, b in opened)
    out = {
        "curves": curves, "n": n, "steps": steps, "rounds": rounds,
        "point_drag_p95_ms": round(stats[("drawing", "point")][1], 3),
        "point_drag_one_curve_p95_ms": round(stats[("one", "point")][1], 3),
        "point_drag_ratio": round(stats[("drawing", "point")][1] / stats[("one", "point")][1], 3),
        "knot_drag_p95_ms": round(stats[("drawing", "knot")][1], 3),
        "knot_drag_one_curve_p95_ms": round(stats[("one", "knot")][1], 3),
        "knot_drag_ratio": round(stats[("drawing", "knot")][1] / stats[("one", "knot")][1], 3),
        "steps_changed": {f"{name}_{key}": count for (name, key), count in changed.items()},
        "view_step_median_ms": round(_stats(view)[0], 3),
        "view_step_p95_ms": round(_stats(view)[1], 3),
        "view_step_cpu_median_ms": round(_stats(view_cpu)[0], 3),
        "view_step_cpu_p95_ms": round(_stats(view_cpu)[1], 3),
        "whole_view_step_median_ms": round(_stats(whole)[0], 3),
        "whole_view_step_p95_ms": round(_stats(whole)[1], 3),
        "whole_view_step_cpu_median_ms": round(_stats(whole_cpu)[0], 3),
        "whole_view_step_cpu_p95_ms": round(_stats(whole_cpu)[1], 3),
        "open_dxf_s": round(dxf_s, 3),
        "open_page_curve_s": round(page_s, 3),
        "open_ratio": round(dxf_s / page_s, 3),
        "open_extra_s": round(dxf_s - page_s, 3),
    }  # fmt: skip
    if dxf:
        seconds, count = min((_open(dxf) for _ in range(rounds)), key=lambda r: r[0])
        out["dxf"] = {"path": os.path.basename(dxf), "curves": count, "open_s": round(seconds, 3)}
    if sheet:
        out["sheet"] = _sheet_figures(rounds, steps)
    return out


def _sheet_figures(rounds: int, steps: int) -> dict:
    """The sheet opened to its first paint (the fastest of ``rounds``, wall and process CPU seconds) and the
    point drag of its largest spline against that spline alone (p95s and their ratio)."""
    from .. import io
    from ..drawing import CurveEntry, Drawing
    from .sheet import CIRCLES, LINES, SPLINES, write_sheet

    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "din7200-like.dxf")
        write_sheet(path)
        opened = []
        for _ in range(rounds):
            cpu = time.process_time()
            seconds, count = _open(path)
            opened.append((seconds, time.process_time() - cpu, count))
        read = io.read_dxf_drawing(path)
    entries = [CurveEntry(e.curve, e.name) for e in read.entries]
    largest = max(range(len(entries)), key=lambda i: entries[i].curve.n)
    drawing = Drawing(curves=entries, active=largest)
    many, one = _window(drawing), _window(entries[largest].curve)
    times = {"sheet": [], "alone": []}
    for _ in range(rounds):
        for name, window in (("sheet", many), ("alone", one)):
            times[name] += _point_drag(window, False, steps)[0]
    for window in (many, one):
        window.document.mark_saved()
        window.close()
        window.deleteLater()
    seconds, cpu, count = min(opened)
    sheet_p95, alone_p95 = _stats(times["sheet"])[1], _stats(times["alone"])[1]
    return {
        "curves": count, "lines": LINES, "splines": SPLINES, "circles": CIRCLES,
        "open_s": round(seconds, 3), "open_cpu_s": round(cpu, 3),
        "point_drag_p95_ms": round(sheet_p95, 3), "point_drag_alone_p95_ms": round(alone_p95, 3),
        "point_drag_ratio": round(sheet_p95 / alone_p95, 3),
    }  # fmt: skip


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bspline_editor.bench --drag --drawing", description=__doc__.split("\n\n")[0])
    parser.add_argument("--drag", action="store_true", help="(accepted for the bench dispatcher)")
    parser.add_argument("--drawing", action="store_true", help="(accepted for the bench dispatcher)")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of lines")
    parser.add_argument("--curves", type=int, default=CURVES, help=f"curves in the drawing (default {CURVES})")
    parser.add_argument("--n", type=int, default=N, help=f"control points of each curve (default {N})")
    parser.add_argument("--rounds", type=int, default=ROUNDS, help=f"turns of the two windows (default {ROUNDS})")
    parser.add_argument("--steps", type=int, default=STEPS, help=f"mouse-move steps per drag (default {STEPS})")
    parser.add_argument("--dxf", default=None, help="also open this DXF drawing (e.g. QCAD's DIN 7200 template)")
    parser.add_argument("--sheet", action="store_true", help="also open and drag in a sheet of DIN 7200's make-up")
    args = parser.parse_args(argv)
    if args.curves < 1 or args.n < 4 or args.rounds < 1 or args.steps < 1:
        parser.error("need --curves >= 1, --n >= 4, --rounds >= 1 and --steps >= 1")
    if args.dxf and not os.path.isfile(args.dxf):
        parser.error(f"no such file: {args.dxf}")
    out = run(args.curves, args.n, args.rounds, args.steps, args.dxf, args.sheet)
    if args.json:
        print(json.dumps(out))
        return 0
    print(f"drawing of {out['curves']} curves x {out['n']} points, side by side with one curve ({out['rounds']} rounds)")
    for key in ("point", "knot"):
        print(f"  {key} drag p95: {out[key + '_drag_p95_ms']:.2f} ms in the drawing, "
              f"{out[key + '_drag_one_curve_p95_ms']:.2f} ms alone: {out[key + '_drag_ratio']:.2f}x")  # fmt: skip
    print(f"  pan and zoom step: median {out['view_step_median_ms']:.2f} ms, p95 {out['view_step_p95_ms']:.2f} ms "
          f"(the main thread's CPU: median {out['view_step_cpu_median_ms']:.2f} ms, p95 {out['view_step_cpu_p95_ms']:.2f} ms)")  # fmt: skip
    print(f"  the same, the whole drawing in view: median {out['whole_view_step_median_ms']:.2f} ms, p95 "
          f"{out['whole_view_step_p95_ms']:.2f} ms (CPU: median {out['whole_view_step_cpu_median_ms']:.2f} ms, "
          f"p95 {out['whole_view_step_cpu_p95_ms']:.2f} ms)")  # fmt: skip
    print(f"  open to first paint: the DXF of the drawing {out['open_dxf_s']:.3f} s, the page's curve "
          f"{out['open_page_curve_s']:.3f} s ({out['open_ratio']:.2f}x, +{out['open_extra_s']:.3f} s)")  # fmt: skip
    if "dxf" in out:
        d = out["dxf"]
        print(f"  {d['path']}: {d['curves']} curves, open to first paint {d['open_s']:.3f} s")
    if "sheet" in out:
        d = out["sheet"]
        print(f"  a sheet of DIN 7200's make-up, {d['curves']} curves: open to first paint {d['open_s']:.3f} s "
              f"(CPU {d['open_cpu_s']:.3f} s); point drag p95 {d['point_drag_p95_ms']:.2f} ms, alone "
              f"{d['point_drag_alone_p95_ms']:.2f} ms: {d['point_drag_ratio']:.2f}x")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
