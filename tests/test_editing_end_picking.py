"""The end a click picks (Join… / Blend… on the plot): the nearest end of a visible open curve within a few
pixels, measured on the screen; closed and hidden curves offer none; coincident ends go to the first listed."""

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.core import Curve
from bspline_editor.drawing import CurveEntry, Drawing
from bspline_editor.editing.end_picking import PICK_PX, TIE_PX, curve_ends, end_near, nearest_end


def line(a, b) -> Curve:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return Curve(np.array([a, (2 * a + b) / 3, (a + 2 * b) / 3, b]), 3)


@pytest.fixture
def drawing() -> Drawing:
    return Drawing(
        curves=[
            CurveEntry(line((0, 0), (10, 0)), "A"),
            CurveEntry(line((10, 0), (20, 5)), "B"),  # its start lies on A's end
            CurveEntry(examples.circle(1.0, center=(0.0, 5.0)), "Ring"),  # closed: no ends
            CurveEntry(line((0, 10), (5, 10)), "Hidden", visible=False),
        ],
        active=0,
    )


def test_the_ends_are_the_visible_open_curves_start_then_end(drawing):
    ends = curve_ends(drawing)
    assert ends.labels == ((0, "start"), (0, "end"), (1, "start"), (1, "end"))
    assert np.allclose(ends.points, [[0, 0], [10, 0], [10, 0], [20, 5]])
    assert ends.point((1, "end")).tolist() == [20.0, 5.0] and ends.point((2, "start")) is None


def test_the_nearest_end_within_the_radius_in_pixels(drawing):
    pixel = (0.01, 0.01)  # 100 pixels a unit
    assert end_near(drawing, (0.05, 0.02), pixel) == (0, "start")  # 5.4 px away
    assert end_near(drawing, (19.95, 5.0), pixel) == (1, "end")
    assert end_near(drawing, (0.0, 0.0 + (PICK_PX + 0.5) * 0.01), pixel) is None  # just beyond the radius
    assert end_near(drawing, (5.0, 0.0), pixel) is None  # on the line, far from its ends
    assert end_near(drawing, (0.0, 10.0), pixel) is None  # the hidden curve's start
    assert end_near(drawing, (0.05, 0.02), (0.001, 0.001)) is None  # zoomed in: now 54 px away


def test_the_axes_scales_count_apart(drawing):
    # 0.05 in x is 50 px at 0.001 units a pixel in x, but 0.05 in y only 1 px at 0.05 a pixel in y
    assert end_near(drawing, (20.0, 5.05), (0.001, 0.05)) == (1, "end")
    assert end_near(drawing, (20.05, 5.0), (0.001, 0.05)) is None


def test_coincident_ends_go_to_the_first_listed(drawing):
    q, pixel = (10.01, 0.01), (0.01, 0.01)
    assert end_near(drawing, q, pixel) == (0, "end")
    assert end_near(drawing, q, pixel, curves=[1, 0]) == (1, "start")  # the other curves listed first
    assert end_near(drawing, q, pixel, curves=[0]) == (0, "end")


def test_only_the_curves_asked_for(drawing):
    assert end_near(drawing, (20.0, 5.0), (0.01, 0.01), curves=[0]) is None
    assert curve_ends(drawing, [2, 3]).labels == ()
    assert nearest_end(curve_ends(drawing, []), (0, 0), (1, 1)) is None


@pytest.mark.parametrize(
    "xy, pixel", [((np.nan, 0), (1, 1)), ((0, 0), (0, 1)), ((0, 0), (np.inf, 1)), ((0, 0, 0), (1, 1)), ((0, 0), (-1, 1))]
)
def test_bad_points_or_pixel_sizes_pick_nothing(drawing, xy, pixel):
    assert end_near(drawing, xy, pixel) is None


def test_the_nearest_of_many_matches_a_brute_force_search():
    rng = np.random.default_rng(7)
    curves = [CurveEntry(line(rng.uniform(0, 10, 2), rng.uniform(0, 10, 2)), f"C{i}") for i in range(40)]
    drawing = Drawing(curves=curves, active=0)
    ends = curve_ends(drawing)
    for q in rng.uniform(0, 10, (200, 2)):
        got = nearest_end(ends, q, (0.02, 0.03), radius_px=40.0)
        d = [np.hypot((c.curve.points[k][0] - q[0]) / 0.02, (c.curve.points[k][1] - q[1]) / 0.03) for c in curves for k in (0, -1)]
        if min(d) > 40.0:
            assert got is None
            continue
        k = 2 * got[0] + ("start", "end").index(got[1])
        first = int(np.flatnonzero(np.array(d) <= min(d) + TIE_PX)[0])  # the nearest, or the first of a near tie
        assert k == first


def test_an_unclamped_curves_ends_are_its_points_at_the_domain_ends():
    p = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0], [6.0, 1.0]])
    curve = Curve(p, 2, np.arange(8.0))  # uniform, not clamped: the ends are not control points
    ends = curve_ends(Drawing(curves=[CurveEntry(curve, "U")], active=0))
    assert np.allclose(ends.points, curve.evaluate(np.array(curve.domain)))
    assert not np.allclose(ends.points[0], p[0])
