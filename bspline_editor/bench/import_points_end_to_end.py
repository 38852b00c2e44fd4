"""The end-to-end benchmark of File ▸ Import points… on a large file: from the menu to the first paint.

A text file of ``--points`` points (default 10^6: a noisy circle of whole
numbers, :func:`.import_read.write_points_text`) is imported in the real window
(offscreen), as a user would: repeated points dropped, the Import points
dialog's proposal accepted with OK as soon as the dialog shows its measured fit.
Timed, from the start: the read (until the first question), the dialog's first
fit (from the dialog's opening until its fit is shown), the import (from OK
until the document changed and the import ended), the first paint after it
(:func:`~bspline_editor.app.drive.settle`: both plots painted and their layout
final), and a repaint of the curve plot after a pan (the imported dots at their
level of detail). A 10 ms timer on the GUI thread records the gaps between
turns of the event loop throughout: the longest is the longest the window did
not answer. CPU seconds are given beside wall seconds (the machine may be
shared): this process's, and the reading process's.

``python -m bspline_editor.bench --import-points [--points M] [--json]``
(target: under 5 s from the menu to the first paint, the longest gap under 100 ms).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import sys
import tempfile
import time

import numpy as np

from .import_read import TICK_MS, write_points_text
from .window_settings import own_settings

__all__ = ["main"]


def _cpu() -> tuple[float, float]:
    """CPU seconds of this process and of its ended children (the reading process)."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime, children.ru_utime + children.ru_stime


def run(points: int) -> dict:
    """Import a file of ``points`` points in a new window; the figures (seconds, milliseconds) as a dict."""
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6 import QtCore, QtWidgets

    from ..app import MainWindow
    from ..app.drive import settle
    from ..app.files.import_dialog import ImportPointsDialog

    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([])  # noqa: F841 - kept alive for the window
    own_settings()  # not the user's settings: their layout would change what is timed
    window = MainWindow(None)
    window.resize(1200, 800)
    window.show()
    settle(window)
    fa = window.file_actions
    imp = fa.points_import
    fa.ask_save_changes = lambda doing: "discard"
    errors: list[str] = []
    fa.show_error = lambda title, message: errors.append(f"{title}: {message[:200]}")
    marks: dict[str, float] = {}
    mark = lambda name: marks.setdefault(name, time.perf_counter())
    imp.ask_drop_repeats = lambda question: bool(mark("read")) or True
    asking = imp.ask_import

    def accept_when_fitted():
        dialog = QtWidgets.QApplication.activeModalWidget()
        if isinstance(dialog, ImportPointsDialog) and dialog.fit is not None:
            mark("fitted")
            marks["control_points"] = dialog.fit.n_control
            dialog.ok_button.click()
        else:
            QtCore.QTimer.singleShot(5, accept_when_fitted)

    def ask_import(pts, name):
        mark("read")
        mark("dialog")
        QtCore.QTimer.singleShot(0, accept_when_fitted)
        choice = asking(pts, name)
        mark("accepted")
        return choice

    imp.ask_import = ask_import
    window.document.subscribe(lambda change: mark("changed"))

    gaps: list[float] = []
    long_gaps: list[tuple[float, float]] = []  # (gap, when it ended): gaps over 50 ms, to find what stopped the loop
    last = [0.0]

    def tick():
        now = time.perf_counter()
        gaps.append(now - last[0])
        if gaps[-1] > 0.05:
            long_gaps.append((gaps[-1], now))
        last[0] = now

    timer = QtCore.QTimer()
    timer.timeout.connect(tick)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "points.txt")
        size = write_points_text(path, points)
        cpu0 = _cpu()
        timer.start(TICK_MS)
        t0 = last[0] = time.perf_counter()
        imported = imp.run(path, wait=True)
        mark("imported")
        settle(window)
        mark("painted")
        cpu1 = _cpu()
        vb = window.curve_view.view_box
        (x0, x1), _ = vb.viewRange()
        vb.translateBy(x=(x1 - x0) * 0.01)
        t = time.perf_counter()
        window.curve_plot.viewport().repaint()
        repaint_ms = (time.perf_counter() - t) * 1000.0
        timer.stop()
    gap = np.array(gaps[1:] or [0.0]) * 1000.0
    since = lambda a, b: round(marks[b] - marks[a], 3) if a in marks and b in marks else None
    marks["start"] = t0
    result = {
        "points": points,
        "bytes": size,
        "imported": bool(imported),
        "control_points": marks.get("control_points"),
        "read_s": since("start", "read"),
        "dialog_first_fit_s": since("dialog", "fitted"),
        "import_s": since("accepted", "imported"),
        "first_paint_s": since("imported", "painted"),
        "total_s": since("start", "painted"),
        "cpu_s": round(cpu1[0] - cpu0[0], 2),
        "reader_cpu_s": round(cpu1[1] - cpu0[1], 2),
        "repaint_after_pan_ms": round(repaint_ms, 1),
        "drawn_dots": int(len(imp.overlay.drawn)),
        "max_gap_ms": round(float(gap.max()), 1),
        "p99_gap_ms": round(float(np.percentile(gap, 99)), 1),
        "turns": int(gap.size),
        "long_gaps_ms_at_s": [(round(g * 1000.0), round(t - t0, 2)) for g, t in long_gaps],
        "marks_s": {k: round(v - t0, 2) for k, v in marks.items() if k not in ("start", "control_points")},
        "errors": errors,
    }
    window.close()
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bspline_editor.bench --import-points", description=__doc__.split("\n\n")[0])
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    result = run(args.points)
    if args.json:
        print(json.dumps(result))
        return 0
    for key, value in result.items():
        print(f"{key:22} {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
