"""During a drag the curve plot plans again only the blocks a move reached: the result is the full plan."""

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.core import LodSampler
from bspline_editor.core.level_of_detail import curve_plan


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("zoom", [1.0, 50.0, 1e5])
def test_planning_the_moved_blocks_again_gives_the_whole_plan(closed, zoom):
    rng = np.random.default_rng(7)
    curve = examples.wave(60, 3, closed=closed)
    p = curve.points
    centre = p[20]
    half = 0.5 * np.ptp(p[:, 0]) / zoom
    view = (centre[0] - half, centre[0] + half, centre[1] - half / 2, centre[1] + half / 2)
    pixel = (2 * half / 1200, half / 600)
    sampler = LodSampler(curve)
    plan = curve_plan(curve, view, pixel)
    for _ in range(12):
        i = int(rng.integers(curve.n))
        moved = curve.with_point(i, curve.points[i] + rng.normal(scale=0.3, size=2))
        lo, hi = sampler.update(moved)
        step = curve_plan(moved, view, pixel, previous=plan, blocks=(lo, hi))
        whole = curve_plan(moved, view, pixel)
        for name in ("counts", "windows", "inner", "visible", "drawn"):
            np.testing.assert_array_equal(getattr(step, name), getattr(whole, name), err_msg=name)
        curve, plan = moved, step


def test_without_a_previous_plan_every_block_is_planned():
    curve = examples.wave(12, 3)
    view, pixel = (-1, 12, -3, 3), (13 / 1200, 6 / 600)
    full = curve_plan(curve, view, pixel)
    assert np.array_equal(curve_plan(curve, view, pixel, blocks=(2, 4)).counts, full.counts)
