"""The drag benchmark (issue 3, item 11): the real window offscreen, 200 mouse-move
steps of a control-point drag and of a knot drag for n = 10, 100 and 1000
control points, degree 3, and of a data-point drag in the through-points mode
on 100 data points (each move re-interpolates all of them). A step's cost is everything a user waits for: the
mouse event, the model update, the plot update and a forced repaint of both
plots and of the side menu's knot vector text (one paint per step, as the event
loop does per frame; Qt's own queued repaint of the same state and deferred
work of other parts run untimed between steps). A second set of figures times
the move plus one turn of the event loop instead, everything included.

``python -m bspline_editor.bench --drag [--json]`` (or ``python -m
bspline_editor.bench.drag``) prints median and 95th percentile per step; with
``--json`` one JSON object with ``point_drag_p95_ms``, ``knot_drag_p95_ms`` (n =
1000), ``knot_drag_growth`` (knot drag p95 at n = 1000 over n = 10) and
``through_drag_p95_ms`` (the data-point drag, ``through_n`` = 100 data points), and the
same under ``event_loop``: steps timed as the move plus one turn of the event
loop, in which Qt paints only what changed and deferred work of other parts of
the window (e.g. the matrix-form panel) runs.

``--construction [PARTS]`` runs the drags with the constructions of the matrix
form shown (PARTS, comma-separated, of ``de_boor`` (the default: de Boor's
construction, all levels), ``bezier`` (the Bézier polygons), ``blossom`` (the
blossom labels), or ``all``), the cursor in a span the drag reaches, so that
the construction changes at every move; ``--degree D`` (default 3) and
``--sizes 10,1000`` choose the curves. The JSON names them (``construction``,
``degree``). Compare a run with and without ``--construction`` for the cost
the constructions add per move.

``--table`` shows the points and knots table dock during the drags, with the
dragged point's (or knot's) row in view, so that its row repaints at every
move; the forced repaint then includes the table. Compare a run with and
without ``--table`` for the cost the table adds per move.

``--rational`` also drags the same curves with weights (random, 0.5 to 2, their
labels shown) in the same rounds, and adds ``rational`` (the same figures) and
``rational_vs_nonrational`` (the p95 ratios at the largest n) to the JSON.

Every window is made first; then they take turns, ``--rounds`` times (default
3), and a figure is over the steps of all rounds: the machine's speed drifts
over minutes, and taking turns makes every size and curve see it alike.

Between steps the benchmark waits (untimed) 12 ms, because pyqtgraph drops
mouse moves closer than 10 ms.
For the knot drag the basis plot shows about 20 spans around the knot, as a
user zoomed in to grab one knot among a thousand would; the curve plot shows
the whole curve.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

from .table_cells import TableCells

__all__ = ["main", "run"]

SIZES = (10, 100, 1000)
DEGREE = 3
STEPS = 200
#: The constructions ``--construction`` can show.
CONSTRUCTION_PARTS = ("de_boor", "bezier", "blossom")
#: The through-points drag runs on this many data points (when it is one of the sizes).
THROUGH_N = 100
#: Each window runs its drags this many times, the windows taking turns.
ROUNDS = 3


def _curve(n: int, degree: int = DEGREE, rational: bool = False):
    """The benchmark's curve: a wave of ``n`` points, with ``rational`` random weights 0.5 to 2 (seeded)."""
    import numpy as np

    from .. import examples

    curve = examples.wave(n, degree)
    return curve.with_weights(np.random.default_rng(n).uniform(0.5, 2.0, n)) if rational else curve


def _window(n: int, degree: int = DEGREE, construction=(), rational: bool = False, table: bool = False):
    from PySide6 import QtCore

    from ..app import MainWindow

    window = MainWindow(_curve(n, degree, rational))
    window.setAttribute(QtCore.Qt.WidgetAttribute.WA_DontShowOnScreen, True)
    window.resize(1400, 900)
    window.show()
    layer = window.math
    for part, show in (("de_boor", layer.set_de_boor_shown), ("bezier", layer.set_bezier_shown), ("blossom", layer.set_blossom_shown)):
        if part in construction:
            show(True)
    window.table_dock.setVisible(table)
    if table:
        window._bench_table_rows = TableCells(window)
    _settle()
    return window


def _cursor_in_span(window, span: int) -> None:
    """Put the parameter cursor in the middle of span ``span`` (with or without a construction shown, for a fair comparison)."""
    k = window.curve.knots
    span = min(max(span, window.curve.degree), len(window.curve.coefficients) - 1)
    window.math.set_t(0.5 * (float(k[span]) + float(k[span + 1])))
    _settle(15)


def _settle(ms: float = 30.0) -> None:
    from ..app.drive import pause

    pause(ms)


def _repaint(window) -> None:
    """Repaint now what a drag changes: both plots, the side menu's knot vector text and, when the
    table is shown, the cells of it that changed."""
    window.basis_plot.viewport().repaint()
    window.curve_plot.viewport().repaint()
    window.side_menu.knot_text.viewport().repaint()
    rows = getattr(window, "_bench_table_rows", None)
    if rows is not None and window.table_dock.isVisible():
        rows.repaint()


def _timed_steps(window, widget, start, offsets, event_loop=False):
    """Press at ``start``, then one timed step per offset; release.

    A step is the move and a forced repaint, or with ``event_loop`` the move and
    one turn of the event loop (Qt paints what changed and runs deferred work).
    """
    from PySide6 import QtCore, QtWidgets

    from ..app import drive

    app = QtWidgets.QApplication.instance()
    times, changed = [], 0
    drive.press(widget, start)
    _settle(15)
    # the first moves start pyqtgraph's drag; they are not timed
    for dx in (3, 6):
        drive.move(widget, QtCore.QPoint(start.x() + dx, start.y()))
        _settle(15)
    for dx, dy in offsets:
        # untimed: Qt's own queued repaint of what the forced one already drew, other
        # events (the view may replay the last mouse move: wait 12 ms after them)
        app.processEvents()
        last = time.perf_counter()
        while time.perf_counter() - last < 0.012:
            time.sleep(0.0005)
        before = window.curve
        t0 = time.perf_counter()
        drive.move(widget, QtCore.QPoint(start.x() + dx, start.y() + dy))
        if event_loop:
            app.processEvents()
        else:
            _repaint(window)
        times.append(time.perf_counter() - t0)
        changed += window.curve is not before
    drive.release(widget, start)
    _settle(15)
    return times, changed


def _point_drag(window, event_loop=False, steps=STEPS):
    from ..app.drive import viewport_point

    n = window.curve.n
    index = n // 2
    _cursor_in_span(window, index + 1)  # p_index is one of c_{i-d} .. c_i: every move changes the construction
    window.table_dock.show_row("point", index)  # (hidden: nothing to see)
    start = viewport_point(window.curve_plot, window.curve_view.point_scene_position(index))
    return _timed_steps(window, window.curve_plot, start, _circle(steps), event_loop)


def _through_drag(window, event_loop=False, steps=STEPS):
    """A data-point drag in the through-points mode (switched on before): the same circle of moves."""
    from ..app.drive import viewport_point

    markers = window.through_points.items.data_markers
    start = viewport_point(window.curve_plot, markers.scene_position(len(markers) // 2))
    return _timed_steps(window, window.curve_plot, start, _circle(steps), event_loop)


def _knot_drag(window, event_loop=False, steps=STEPS):
    from ..app.drive import viewport_point

    curve = window.curve
    d = curve.degree
    index = (len(curve.knots)) // 2
    k = curve.knots
    _cursor_in_span(window, index - 1)  # the span left of t_index: its construction uses t_index
    window.table_dock.show_row("knot", index)
    view = window.basis_view
    lo, hi = float(k[max(d, index - 10)]), float(k[min(len(k) - d - 1, index + 10)])
    view.view_box.setRange(xRange=(lo, hi), padding=0.0)
    _settle()
    start = viewport_point(window.basis_plot, view.knot_scene_position(index))
    spacing_px = (k[index + 1] - k[index]) / view.view_box.viewPixelSize()[0]
    amplitude = max(4, int(0.35 * spacing_px) // 2 * 2)  # even: the 2-px zigzag never repeats a position
    offsets = [(6 + _triangle(i, amplitude, 2), 0) for i in range(steps)]
    return _timed_steps(window, window.basis_plot, start, offsets, event_loop)


def _circle(steps: int) -> list[tuple[int, int]]:
    """Pixel offsets on a circle of radius 30 around (6, 0), 40 steps a turn."""
    turn = [2 * math.pi * i / 40 for i in range(steps)]
    return [(round(6 + 30 * math.cos(a)), round(30 * math.sin(a))) for a in turn]


def _triangle(i: int, amplitude: int, step: int) -> int:
    """A zigzag -amplitude .. amplitude in ``step`` pixel steps: every step moves the mouse."""
    phase = (i * step) % (4 * amplitude)
    return phase if phase <= amplitude else (2 * amplitude - phase if phase <= 3 * amplitude else phase - 4 * amplitude)


def _stats(times):
    import numpy as np

    ms = np.asarray(times) * 1000.0
    return float(np.median(ms)), float(np.percentile(ms, 95))


def run(
    sizes=SIZES, degree: int = DEGREE, construction=(), steps: int = STEPS, rational=False, table: bool = False,
    rounds: int = ROUNDS,
) -> dict:
    """Run both drags for each ``n``, forced and through the event loop (``construction``: parts shown, see
    :data:`CONSTRUCTION_PARTS`; ``rational``: on the curve with weights, or ``"both"``: on both; ``table``: the
    table dock shown).

    Every window is made first; then ``rounds`` times each window runs each of its drags once, the sizes
    (and the two curves of a size) taking turns, so that every figure samples the machine's changing
    speed alike; a figure's median and p95 are over the steps of all rounds.

    Returns ``{n: {"point": (median, p95, changed), "knot": ..., "point_event_loop": ..., "knot_event_loop": ...}}``;
    for ``n = THROUGH_N`` (without weights) also ``"through"`` and ``"through_event_loop"``, the data-point drag
    in a window of its own in the through-points mode. For ``"both"``: ``{False: that, True: that}``.
    """
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6 import QtWidgets

    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    kinds = (False, True) if rational == "both" else (bool(rational),)
    drags = (("point", _point_drag), ("knot", _knot_drag))
    windows = {(n, kind): (_window(n, degree, construction, kind, table), drags) for n in sizes for kind in kinds}
    if THROUGH_N in sizes and False in kinds:
        window = _window(THROUGH_N, degree, construction, False, table)
        window.curve_view.fit()
        assert window.through_points.set_mode(True)
        _settle()
        windows[(THROUGH_N, "through")] = (window, (("through", _through_drag),))
    pooled = {}  # (n, kind, key) -> (step times, steps that changed the curve)
    for _ in range(rounds):
        for (n, kind), (window, its_drags) in windows.items():
            for key, drag in its_drags:
                for suffix, event_loop in (("", False), ("_event_loop", True)):
                    times, changed = drag(window, event_loop, steps)
                    slot = (n, kind is True, key + suffix)  # the through window's figures go with the plain curve's
                    before = pooled.get(slot, ([], 0))
                    pooled[slot] = (before[0] + times, before[1] + changed)
    for window, _ in windows.values():
        window.close()
        window.deleteLater()
    app.processEvents()
    both = {kind: {} for kind in kinds}
    for (n, kind, key), (times, changed) in pooled.items():
        both[kind].setdefault(n, {})[key] = (*_stats(times), changed)
    return both if rational == "both" else both[kinds[0]]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bspline_editor.bench --drag", description=__doc__.split("\n\n")[0])
    parser.add_argument("--drag", action="store_true", help="(accepted for the bench dispatcher)")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    parser.add_argument(
        "--construction", nargs="?", const="de_boor", default="", metavar="PARTS",
        help="show the constructions during the drags: de_boor (default), bezier, blossom, comma-separated, or all",
    )  # fmt: skip
    parser.add_argument("--table", action="store_true", help="show the points and knots table dock during the drags")
    parser.add_argument("--degree", type=int, default=DEGREE, help=f"degree of the curves (default {DEGREE})")
    parser.add_argument("--sizes", default=",".join(map(str, SIZES)), help="numbers of control points, comma-separated")
    parser.add_argument("--steps", type=int, default=STEPS, help=f"mouse-move steps per drag (default {STEPS})")
    parser.add_argument(
        "--rounds", type=int, default=ROUNDS, help=f"times each drag runs, the windows taking turns (default {ROUNDS})"
    )
    parser.add_argument(
        "--rational", action="store_true", help="also drag a rational curve (random weights) and compare the p95s"
    )
    args = parser.parse_args(argv)
    parts = _construction_parts(parser, args.construction)
    try:
        sizes = tuple(int(v) for v in args.sizes.split(","))
    except ValueError:
        parser.error(f"--sizes must be integers separated by commas, got {args.sizes!r}")
    if args.degree < 1 or any(n <= args.degree for n in sizes):
        parser.error(f"need degree >= 1 and more than degree control points, got degree {args.degree}, sizes {sizes}")
    if args.steps < 1:
        parser.error(f"--steps must be at least 1, got {args.steps}")
    if args.rounds < 1:
        parser.error(f"--rounds must be at least 1, got {args.rounds}")
    degree, steps = args.degree, args.steps
    both = run(sizes, degree, parts, steps, "both" if args.rational else False, args.table, args.rounds)
    both = both if args.rational else {False: both}
    results = both[False]
    big, small = max(results), min(results)

    def section(suffix, results=results):
        through = results.get(THROUGH_N, {}).get("through" + suffix)
        return {
            **(
                {"through_drag_p95_ms": round(through[1], 3), "through_drag_median_ms": round(through[0], 3),
                 "through_steps_changed": through[2]}
                if through else {}
            ),  # fmt: skip
            "point_drag_p95_ms": round(results[big]["point" + suffix][1], 3),
            "knot_drag_p95_ms": round(results[big]["knot" + suffix][1], 3),
            "knot_drag_growth": round(results[big]["knot" + suffix][1] / results[small]["knot" + suffix][1], 3),
            "per_n": {
                str(n): {
                    "point_drag_median_ms": round(r["point" + suffix][0], 3),
                    "point_drag_p95_ms": round(r["point" + suffix][1], 3),
                    "knot_drag_median_ms": round(r["knot" + suffix][0], 3),
                    "knot_drag_p95_ms": round(r["knot" + suffix][1], 3),
                    "point_steps_changed": r["point" + suffix][2],
                    "knot_steps_changed": r["knot" + suffix][2],
                }
                for n, r in results.items()
            },
        }

    summary = {
        **section(""), "steps": steps, "rounds": args.rounds, "degree": degree, "construction": list(parts),
        "through_n": THROUGH_N, "table": args.table,
        "event_loop": section("_event_loop"),
    }  # fmt: skip
    if args.rational:
        weighted = both[True]
        summary["rational"] = {**section("", weighted), "event_loop": section("_event_loop", weighted)}
        summary["rational_vs_nonrational"] = _ratios(results[big], weighted[big])
    if args.json:
        print(json.dumps(summary))
        return 0
    shown = ", ".join(parts) if parts else "none"
    table = ", table shown" if args.table else ""
    print(f"drag benchmark: {steps} mouse-move steps per drag, degree {degree}, constructions shown: {shown}{table}; ms per step")
    for suffix, title in (("", "move + forced repaint of both plots and the knot vector text"),
                          ("_event_loop", "move + one event-loop turn (Qt paints what changed, deferred work runs)")):
        print(f"\n{title}")
        print(f"{'n':>6}  {'point median':>12}  {'point p95':>9}  {'knot median':>11}  {'knot p95':>8}")
        for n, r in results.items():
            p, k = r["point" + suffix], r["knot" + suffix]
            print(f"{n:>6}  {p[0]:>12.2f}  {p[1]:>9.2f}  {k[0]:>11.2f}  {k[1]:>8.2f}")
        part = summary if not suffix else summary["event_loop"]
        print(f"knot drag growth (p95 at n={big} / n={small}): {part['knot_drag_growth']:.2f}")
        changed = [(n, r["point" + suffix][2], r["knot" + suffix][2]) for n, r in results.items()]
        print("steps that changed the curve (point, knot): " + ", ".join(f"n={n}: {p}, {k}" for n, p, k in changed))
        if "through_drag_p95_ms" in part:
            print(
                f"through-points drag, {THROUGH_N} data points: median {part['through_drag_median_ms']:.2f}, "
                f"p95 {part['through_drag_p95_ms']:.2f} ({part['through_steps_changed']} steps changed the curve)"
            )
    if args.rational:
        print(f"\nthe same drags on the curve with weights (n={big}: p95 ms, and its ratio to the curve without)")
        ratios = summary["rational_vs_nonrational"]
        for suffix, part, title in (("", ratios, "forced repaint"), ("_event_loop", ratios["event_loop"], "event loop")):
            r = both[True][big]
            print(f"  {title:>14}: point {r['point' + suffix][1]:.2f} ({part['point_drag_p95']:.2f}x), "
                  f"knot {r['knot' + suffix][1]:.2f} ({part['knot_drag_p95']:.2f}x)")  # fmt: skip
    return 0


def _ratios(plain: dict, weighted: dict) -> dict:
    """The p95 of each drag on the rational curve over that on the curve without weights."""

    def ratio(key):
        return round(weighted[key][1] / plain[key][1], 3)

    out = {"point_drag_p95": ratio("point"), "knot_drag_p95": ratio("knot")}
    out["event_loop"] = {"point_drag_p95": ratio("point_event_loop"), "knot_drag_p95": ratio("knot_event_loop")}
    return out


def _construction_parts(parser, text: str) -> tuple[str, ...]:
    """``"de_boor,blossom"`` -> ``("de_boor", "blossom")``; ``"all"`` -> every part; ``""`` -> none."""
    if not text:
        return ()
    if text == "all":
        return CONSTRUCTION_PARTS
    parts = tuple(p.strip() for p in text.split(",") if p.strip())
    unknown = [p for p in parts if p not in CONSTRUCTION_PARTS]
    if unknown:
        parser.error(f"unknown construction part {unknown[0]!r}: use {', '.join(CONSTRUCTION_PARTS)} or all")
    return parts


if __name__ == "__main__":
    sys.exit(main())
