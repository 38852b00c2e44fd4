"""The local-point drag of a blending spline against the B-spline control-point drag, in one run.

The real window offscreen, the drag benchmark's circle of mouse moves (:mod:`.drag`: each step
the move and a forced repaint of both plots and the knot vector text, or the move and one turn of
the event loop), on blending splines made by Edit ▸ Make blending spline (local cubics,
:meth:`~bspline_editor.core.ErbsCurve.from_curve`) of the page's curve and of ``wave(n, 3)``
for each ``--sizes`` ``n``: a control point of the middle local curve is dragged (or of the nearest local curve
whose point a press takes as a point: the handles' squares cover most points at n = 1000). In the same
rounds the drag benchmark's control-point drag runs on the B-spline ``wave(n, 3)``; the ratios
are ERBS p95 over B-spline p95 at the same ``n``. The windows take turns, ``--rounds`` times.

``python -m bspline_editor.bench --erbs --drag [--json] [--sizes 100,1000] [--steps 200] [--rounds 3]``
(or ``python -m bspline_editor.bench.erbs_drag``). The target is the B-spline drag's: p95 at most
:data:`TARGET_P95_MS` with the forced repaint.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

from .drag import _circle, _settle, _stats, _timed_steps
from .drag import _window as _bspline_window

__all__ = ["TARGET_P95_MS", "main", "run"]

SIZES = (100, 1000)
STEPS = 200
ROUNDS = 3
#: The drag benchmark's target for a control-point drag at n = 1000 (forced repaint), ms.
TARGET_P95_MS = 10.0


def _erbs_window(n: int | None):
    """The window on the page's curve (``n`` is ``None``) or ``wave(n, 3)``, made a blending spline of local cubics."""
    from PySide6 import QtCore

    from .. import examples
    from ..app import MainWindow

    window = MainWindow() if n is None else MainWindow(examples.wave(n, 3))
    window.setAttribute(QtCore.Qt.WidgetAttribute.WA_DontShowOnScreen, True)
    window.resize(1400, 900)
    window.show()
    if not window.erbs_actions.make_erbs(3):
        raise RuntimeError("Make blending spline failed")
    window.erbs_view.fit()
    _settle()
    return window


def _pressed_point(window) -> tuple[int, int, object]:
    """``(j, i, pixel)``: the local point nearest the middle of the curve whose pixel a press takes as a point, not
    as a handle's part (at n = 1000 the handles' squares cover most points within a pixel); point 1 of the middle
    local curve first, then the points of the local curves next to it."""
    from ..app.drive import viewport_point

    view = window.erbs_view
    curves = view.drawn.local_curves
    middle = len(curves) // 2
    order = sorted(range(len(curves)), key=lambda j: abs(j - middle))
    for j in order:
        for i in (1, 2, 0, 3)[: curves[j].n]:
            pixel = viewport_point(window.curve_plot, view.local_point_scene_position(j, i))
            if view.handles.part_at(window.curve_plot.mapToScene(pixel)) is None:
                return j, i, pixel
    return middle, 1, viewport_point(window.curve_plot, view.local_point_scene_position(middle, 1))


def _local_drag(window, event_loop: bool, steps: int):
    """Drag a local point of the middle local curve, or of one near it, along the circle (:func:`_pressed_point`);
    ``changed`` counts the moves that changed the blend. The window's ``bench_dragged`` says what was dragged."""
    from ..editing.erbs_drag import LocalPointDrag

    j, i, start = _pressed_point(window)
    erbs = window.document.drawing.entry.erbs
    lo, hi = erbs.interval(j)
    window.math.set_t(0.5 * (lo + hi))  # the panel's blend uses local curve j: every move changes its numbers
    _settle(15)
    seen = []

    def count(change):
        if change.kind == "preview" and change.drawing.entry.erbs is not change.previous_drawing.entry.erbs:
            seen.append(1)
            gesture = window.erbs_view.gesture
            if isinstance(gesture, LocalPointDrag):
                window.bench_dragged = f"point {gesture.i} of local curve {gesture.j}"
            else:
                window.bench_dragged = f"{type(gesture).__name__} {getattr(gesture, 'kind', '')}".strip()

    window.document.subscribe(count)
    try:
        times, _ = _timed_steps(window, window.curve_plot, start, _circle(steps), event_loop)
    finally:
        window.document.unsubscribe(count)
    _undo_move(window)
    return times, max(0, len(seen) - 2)  # the two untimed moves that start the drag are not counted


def _undo_move(window) -> None:
    """Back to the curve as made, so every round drags the same curve (the release at the press's place
    usually leaves no undo step: the point is back where it was)."""
    if window.document.undo_label().startswith("Move point"):
        window.document.undo()
    _settle(15)


def _point_drag(window, event_loop: bool, steps: int):
    from . import drag

    times, changed = drag._point_drag(window, event_loop, steps)
    _undo_move(window)
    return times, changed


def run(sizes=SIZES, steps: int = STEPS, rounds: int = ROUNDS) -> dict:
    """``{"erbs": {name: figures}, "bspline": {name: figures}}`` with ``name`` ``"page"`` or ``str(n)`` and
    figures ``{"median_ms", "p95_ms", "steps_changed"}`` and the same under ``"event_loop"``; an ERBS curve's also
    ``"dragged"``, what the press took (``"point i of local curve j"``)."""
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6 import QtWidgets

    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication(sys.argv[:1])
    windows = {("erbs", "page"): (_erbs_window(None), _local_drag)}
    for n in sizes:
        windows[("erbs", str(n))] = (_erbs_window(n), _local_drag)
        windows[("bspline", str(n))] = (_bspline_window(n), _point_drag)
    pooled = {}
    for _ in range(rounds):
        for key, (window, drag) in windows.items():
            for event_loop in (False, True):
                times, changed = drag(window, event_loop, steps)
                old = pooled.get((key, event_loop), ([], 0))
                pooled[(key, event_loop)] = (old[0] + times, old[1] + changed)
    dragged = {name: getattr(window, "bench_dragged", "point") for (kind, name), (window, _) in windows.items() if kind == "erbs"}
    for window, _ in windows.values():
        window.document.mark_saved()
        window.close()
        window.deleteLater()
    app.processEvents()
    out = {"erbs": {}, "bspline": {}}
    for ((kind, name), event_loop), (times, changed) in pooled.items():
        median, p95 = _stats(times)
        figures = {"median_ms": round(median, 3), "p95_ms": round(p95, 3), "steps_changed": changed}
        slot = out[kind].setdefault(name, {})
        if kind == "erbs":
            slot["dragged"] = dragged[name]
        if event_loop:
            slot["event_loop"] = figures
        else:
            slot.update(figures)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bspline_editor.bench --erbs --drag", description=__doc__.split("\n\n")[0])
    parser.add_argument("--erbs", action="store_true", help="(accepted for the bench dispatcher)")
    parser.add_argument("--drag", action="store_true", help="(accepted for the bench dispatcher)")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    parser.add_argument("--sizes", default=",".join(map(str, SIZES)), help="wave sizes n, comma-separated")
    parser.add_argument("--steps", type=int, default=STEPS, help=f"mouse-move steps per drag (default {STEPS})")
    parser.add_argument("--rounds", type=int, default=ROUNDS, help=f"times each drag runs (default {ROUNDS})")
    args = parser.parse_args(argv)
    try:
        sizes = tuple(int(v) for v in args.sizes.split(","))
    except ValueError:
        parser.error(f"--sizes must be integers separated by commas, got {args.sizes!r}")
    if any(n < 4 for n in sizes) or args.steps < 1 or args.rounds < 1:
        parser.error("need sizes of at least 4 points, --steps and --rounds of at least 1")
    result = run(sizes, args.steps, args.rounds)
    ratios = {}
    for name in map(str, sizes):
        e, b = result["erbs"][name], result["bspline"][name]
        ratios[name] = {
            "p95": round(e["p95_ms"] / b["p95_ms"], 3),
            "event_loop_p95": round(e["event_loop"]["p95_ms"] / b["event_loop"]["p95_ms"], 3),
        }
    worst = max(r["p95_ms"] for r in result["erbs"].values())
    summary = {
        **result, "erbs_vs_bspline": ratios, "steps": args.steps, "rounds": args.rounds,
        "target_p95_ms": TARGET_P95_MS, "local_point_drag_p95_ms": worst, "meets_target": worst <= TARGET_P95_MS,
    }  # fmt: skip
    if args.json:
        print(json.dumps(summary))
        return 0
    print(f"local-point drag of a blending spline vs control-point drag, {args.steps} steps x {args.rounds} rounds; ms per step")
    print(f"{'curve':>10}  {'forced median':>13}  {'p95':>7}  {'loop median':>11}  {'p95':>7}  {'changed':>7}")
    for kind in ("erbs", "bspline"):
        for name, f in result[kind].items():
            loop = f["event_loop"]
            label = f"{kind} {name}"
            print(f"{label:>10}  {f['median_ms']:>13.2f}  {f['p95_ms']:>7.2f}  {loop['median_ms']:>11.2f}  {loop['p95_ms']:>7.2f}  {f['steps_changed']:>7}")
    for name, r in ratios.items():
        print(f"n = {name}: ERBS / B-spline p95 {r['p95']:.2f} (forced), {r['event_loop_p95']:.2f} (event loop)")
    print(f"worst local-point drag p95 {worst:.2f} ms, target {TARGET_P95_MS:g} ms: {'met' if summary['meets_target'] else 'not met'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
