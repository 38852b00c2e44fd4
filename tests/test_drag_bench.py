"""Smoke test of the drag benchmark's through-points drag: a few steps, no timing asserted."""

from bspline_editor.bench import drag


def test_the_through_points_drag_reinterpolates_at_every_step(qtbot):
    results = drag.run(sizes=(drag.THROUGH_N,), steps=6)
    row = results[drag.THROUGH_N]
    for key in ("through", "through_event_loop"):
        median, p95, changed = row[key]
        assert 0 < median <= p95 and changed == 6  # every move gave a new interpolant
