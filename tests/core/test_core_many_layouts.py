"""The level of detail of many curves in one view, headless: :class:`ManyLayouts` through pans and zooms.

A drawing of waves on a grid, a big circle (rational) and a long line (one span far
larger than the view when zoomed in: only a window of it is sampled) is followed
through random pans and wheel-like zooms of a 1000 x 800 pixel view. After every
step, every curve's drawn polyline stays within half a pixel of the true curve
(long-double de Boor, :mod:`lod_oracle`) where it reaches the view, and every point
of every true curve in the view lies within half a pixel of the drawn chord that
stands for it (the curve is not cut short at the view's edge). A pan within the
area laid out, and a zoom within the slack, lays nothing out again.
"""

from __future__ import annotations

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.core import Curve, LodSampler
from bspline_editor.core.sampling.many_layouts import (
    PAN_MARGIN,
    REFINE_IN,
    REFINE_OUT,
    ZOOM_IN_SLACK,
    ManyLayouts,
    planned_rect,
    span_boxes,
)
from lod_oracle import LD, chord_errors, sample_parameters, segment_distance, true_points

pytestmark = pytest.mark.filterwarnings("error")

WIDTH, HEIGHT = 1000, 800
DENSE = 1024  # true points per span for the coverage check


def drawing() -> list[Curve]:
    curves = []
    for i in range(9):
        wave = examples.wave(10 + i, 1 + i % 4)
        curves.append(wave.with_points(wave.points + ((i % 3) * 14.0, (i // 3) * 6.0)))
    curves.append(examples.circle(20.0, (18.0, 6.0)))
    curves.append(Curve([(-10.0, -4.0), (50.0, 20.0)], 1))
    return curves


def view_of(cx, cy, width):
    px = width / WIDTH
    return (cx - width / 2, cx + width / 2, cy - HEIGHT * px / 2, cy + HEIGHT * px / 2), (px, px)


def uncovered_px(curve: Curve, sampler: LodSampler, view, pixel) -> float:
    """The largest distance in pixels from a true point of ``curve`` in ``view`` to the drawn chord whose samples
    bracket its parameter (infinite where that chord is not drawn)."""
    x0, x1, y0, y1 = view
    scale = np.array(pixel, dtype=LD)
    knots = curve.knots
    blocks, u = sample_parameters(sampler)
    worst = 0.0
    for b in range(sampler.span_count):
        s = b + curve.degree
        if knots[s + 1] <= knots[s]:
            continue
        uu = np.linspace(0, 1, DENSE, dtype=LD)
        pts = true_points(curve, np.full(DENSE, b), uu)
        inside = (pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
        if not inside.any():
            continue
        pts, uu = pts[inside] / scale, uu[inside]
        sl = sampler.block_samples(b, b + 1)
        us = u[sl]
        if (uu < us[0]).any() or (uu > us[-1]).any():
            return np.inf  # a part in view outside the block's window
        m = np.clip(np.searchsorted(us, uu, "right") - 1, 0, len(us) - 2)
        if not sampler.connect[sl][m].all():
            return np.inf
        xy = sampler.xy[sl].astype(LD) / scale
        worst = max(worst, float(segment_distance(pts, xy[m], xy[m + 1]).max()))
    return worst


def check(layouts: ManyLayouts, view, pixel) -> None:
    for k, sampler in enumerate(layouts.samplers):
        chords = chord_errors(sampler.curve, sampler, view, pixel)
        assert chords.size == 0 or chords.max() <= 0.5, f"curve {k}: a chord {chords.max():.3f} px off its arc"
        gap = uncovered_px(sampler.curve, sampler, view, pixel)
        assert gap <= 0.5, f"curve {k}: a point in view {gap:.3f} px from its chord"


def new_layouts(curves, view, pixel) -> ManyLayouts:
    layouts = ManyLayouts()
    layouts.set_samplers([LodSampler(c) for c in curves], [True] * len(curves))
    assert layouts.follow(view, pixel, range(len(curves))) == list(range(len(curves)))
    return layouts


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_every_curve_stays_within_half_a_pixel_through_pans_and_zooms(seed):
    rng = np.random.default_rng(seed)
    curves = drawing()
    cx, cy, width = 14.0, 6.0, 60.0
    view, pixel = view_of(cx, cy, width)
    layouts = new_layouts(curves, view, pixel)
    check(layouts, view, pixel)
    laid = windowed = 0
    for step in range(16):
        if step < 3 or rng.random() < 0.5:  # zoomed in at first, then a few wheel steps in or out
            factor = 0.4 if step < 3 else float(rng.choice([0.5, 0.64, 0.8, 1.25, 2.0]))
            width = float(np.clip(width * factor, 0.25, 120.0))
        else:  # a pan by up to one and a half views
            cx += float(rng.uniform(-1.5, 1.5)) * width
            cy += float(rng.uniform(-1.5, 1.5)) * width * HEIGHT / WIDTH
        cx, cy = float(np.clip(cx, -12, 45)), float(np.clip(cy, -10, 20))
        view, pixel = view_of(cx, cy, width)
        laid += len(layouts.follow(view, pixel))
        check(layouts, view, pixel)
        if rng.random() < 0.5:  # the view idle for a while: a few layouts refined
            layouts.refine(view, pixel, until=0.0, clock=iter(range(1, 100)).__next__ if rng.random() < 0.5 else lambda: 1.0)
        windowed += sum(int(((s.windows[:, 0] > 0) | (s.windows[:, 1] < 1)).sum()) for s in layouts.samplers)
        check(layouts, view, pixel)
    assert laid > 0 and windowed > 0  # the walk did lay curves out again, and sampled parts of spans


def test_a_pan_within_the_area_laid_out_and_a_small_zoom_lay_out_nothing():
    curves = drawing()
    view, pixel = view_of(14.0, 6.0, 8.0)  # zoomed in: many curves cross the view's edges
    layouts = new_layouts(curves, view, pixel)
    assert not layouts.stale(view, pixel).any()
    x0, x1, y0, y1 = view
    w = x1 - x0
    for dx in (0.1, 0.3, -0.2, PAN_MARGIN * 0.99):
        panned = (x0 + dx * w, x1 + dx * w, y0, y1)
        assert layouts.follow(panned, pixel) == []
        check(layouts, panned, pixel)
    zoomed_in, finer = view_of(14.0, 6.0, 8.0 / (0.99 * ZOOM_IN_SLACK))
    assert layouts.follow(zoomed_in, finer) == []
    # beyond the area laid out, or the slack, the curves in view are laid out again, and only those
    far = (x0 + 2 * w, x1 + 2 * w, y0, y1)
    stale = layouts.stale(far, pixel)
    assert stale.any() and not stale.all()
    assert layouts.stale(*view_of(14.0, 6.0, 8.0 / (1.01 * ZOOM_IN_SLACK))).any()


def test_a_new_or_changed_curve_is_laid_out_and_the_others_keep_theirs():
    curves = drawing()
    view, pixel = view_of(14.0, 6.0, 60.0)
    layouts = new_layouts(curves, view, pixel)
    samplers = list(layouts.samplers)
    moved = curves[2].with_points(curves[2].points + (0.5, 0.5))
    samplers[2].update(moved)
    samplers.append(LodSampler(examples.wave(6)))
    samplers.append(layouts.new_sampler(examples.wave(7, 2), view, pixel))  # laid out for the view already
    fresh = [False] * len(curves) + [True, False]
    fresh[2] = True
    layouts.set_samplers(samplers, fresh)
    assert not layouts.stale(view, pixel)[-1]
    assert layouts.follow(view, pixel, [k for k, f in enumerate(fresh) if f]) == [2, len(curves)]
    check(layouts, view, pixel)


def test_span_boxes_hold_the_spans_and_the_planned_rect_widens_the_view():
    curve = examples.circle(2.0, (1.0, -1.0))
    boxes = span_boxes(curve)
    pts = curve.evaluate(np.linspace(*curve.domain, 400))
    assert boxes.shape == (curve.span_count, 4)
    assert boxes[:, 0].min() <= pts[:, 0].min() and boxes[:, 1].max() >= pts[:, 0].max()
    assert boxes[:, 2].min() <= pts[:, 1].min() and boxes[:, 3].max() >= pts[:, 1].max()
    assert planned_rect((0.0, 2.0, 0.0, 1.0), 0.5) == (-1.0, 3.0, -0.5, 1.5)


def test_a_zoom_within_the_slack_leaves_the_finer_layouts_to_refine_a_few_at_a_time():
    curves = drawing()
    view, pixel = view_of(14.0, 6.0, 30.0)
    layouts = new_layouts(curves, view, pixel)
    assert len(layouts.due(view, pixel)) == 0
    factor = (REFINE_IN + ZOOM_IN_SLACK) / 2
    view, pixel = view_of(14.0, 6.0, 30.0 / factor)
    assert layouts.follow(view, pixel) == []  # still within tolerance
    due = layouts.due(view, pixel)
    assert len(due) > 1 and not layouts.stale(view, pixel).any()
    changed, left = layouts.refine(view, pixel, until=0.0, clock=lambda: 1.0)  # time is up after one
    assert left and len(layouts.due(view, pixel)) == len(due) - 1 and set(changed) <= {int(due[0])}
    changed, left = layouts.refine(view, pixel)
    assert not left and len(layouts.due(view, pixel)) == 0
    check(layouts, view, pixel)
    # zoomed out: the layouts in view have more samples than needed, and are refined too
    view, pixel = view_of(14.0, 6.0, 30.0 / factor * 1.01 * REFINE_OUT)
    assert layouts.follow(view, pixel) == [] and len(layouts.due(view, pixel)) > 0
    before = sum(s.sample_count for s in layouts.samplers)
    layouts.refine(view, pixel)
    assert sum(s.sample_count for s in layouts.samplers) < before
    check(layouts, view, pixel)
