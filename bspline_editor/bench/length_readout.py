"""What the length readouts add to a drag step: the side menu's live length of the curve
(:class:`~bspline_editor.app.window.side_menu.SideMenu`, measured again a few times a second during a
drag) and the status bar's "length to here" (:class:`~bspline_editor.app.window.length_readout.LengthReadout`,
which skips a drag's moves and previews), on the drag benchmark's control-point drag at n = 1000
(:mod:`.drag`: the real window offscreen, real mouse moves, a forced repaint per step).

The time spent in their own code (the slots the window connects: the readout's mouse, cursor and
document slots; the side menu's length slots, its timer's included) is summed over the drag, the
event loop's turns between the steps included (the side menu's timer fires there), and divided by
the steps: that is what they add to a step, measured directly rather than as the difference of two
noisy drags. ``length_readout_drag_step_ms`` is both together (target: at most 0.3 ms a step),
``status_bar_length_drag_step_ms`` and ``side_menu_length_drag_step_ms`` each one's. Those are wall-clock
times (``time.perf_counter``), which on a shared machine include the time other processes took the core;
the ``..._cpu_ms`` twins count this thread's own time only (``time.thread_time``), what the code costs.
``python -m bspline_editor.bench --length`` prints the JSON.
"""

from __future__ import annotations

import json
import os
import sys
import time

__all__ = ["TARGETS", "run", "main"]

#: Milliseconds each measurement should stay under.
TARGETS = {"length_readout_drag_step_ms": 0.3}
N = 1000


class _Clock:
    """Wraps callables, summing the seconds spent in the outermost of them."""

    def __init__(self):
        self.seconds, self.cpu_seconds, self.calls, self._depth = 0.0, 0.0, 0, 0

    def wrap(self, function):
        def timed(*args, **kwargs):
            self._depth += 1
            start, cpu = time.perf_counter(), time.thread_time()
            try:
                return function(*args, **kwargs)
            finally:
                self._depth -= 1
                if not self._depth:
                    self.seconds += time.perf_counter() - start
                    self.cpu_seconds += time.thread_time() - cpu
                    self.calls += 1

        return timed


def _instrument(window) -> tuple[_Clock, _Clock]:
    """Route the status bar readout's slots through one :class:`_Clock` and the side menu's length update
    through another."""
    readout_clock, side_clock = _Clock(), _Clock()
    side, readout = window.side_menu, window.length_readout
    side._follow_length = side_clock.wrap(side._follow_length)  # looked up at each call (the timer's slot too)
    side._update_length = side_clock.wrap(side._update_length)
    scene = window.curve_view.view_box.scene()
    scene.sigMouseMoved.disconnect(readout._mouse_moved)
    scene.sigMouseMoved.connect(readout_clock.wrap(readout._mouse_moved))
    window.math.cursor.sigMoved.disconnect(readout.show_at)
    window.math.cursor.sigMoved.connect(readout_clock.wrap(readout.show_at))
    window.document.unsubscribe(readout._on_change)
    window.document.subscribe(readout_clock.wrap(readout._on_change))
    return readout_clock, side_clock


def run(n: int = N, steps: int = 200, rounds: int = 3) -> dict:
    """The length readouts' milliseconds a drag step at ``n`` control points (see the module), over ``rounds``
    drags of ``steps`` steps: the status bar's, the side menu's and both; and the drag's own step for scale."""
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6 import QtWidgets

    from .drag import _point_drag, _stats, _window

    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    window = _window(n)
    readout_clock, side_clock = _instrument(window)
    times, changed = [], 0
    for _ in range(rounds):
        step_times, moved = _point_drag(window, False, steps)
        times += step_times
        changed += moved
    window.close()
    window.deleteLater()
    app.processEvents()
    per_step = lambda clock: round(1000.0 * clock.seconds / max(len(times), 1), 4)  # noqa: E731
    cpu_per_step = lambda clock: round(1000.0 * clock.cpu_seconds / max(len(times), 1), 4)  # noqa: E731
    median, p95 = _stats(times)
    result = {"length_readout_drag_step_ms": round(per_step(readout_clock) + per_step(side_clock), 4)}
    return {
        **result,
        "status_bar_length_drag_step_ms": per_step(readout_clock),
        "side_menu_length_drag_step_ms": per_step(side_clock),
        "length_readout_drag_step_cpu_ms": round(cpu_per_step(readout_clock) + cpu_per_step(side_clock), 4),
        "status_bar_length_drag_step_cpu_ms": cpu_per_step(readout_clock),
        "side_menu_length_drag_step_cpu_ms": cpu_per_step(side_clock),
        "side_menu_length_updates": side_clock.calls,
        "side_menu_length_update_ms": round(1000.0 * side_clock.seconds / max(side_clock.calls, 1), 3),
        "n": n,
        "steps": len(times),
        "steps_that_moved": changed,
        "drag_step_median_ms": round(median, 3),
        "drag_step_p95_ms": round(p95, 3),
        "targets": TARGETS,
        "meets_targets": {key: bool(result[key] <= limit) for key, limit in TARGETS.items()},
    }


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    print(json.dumps(run(rounds=1 if "--quick" in argv else 3)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
