"""``offset``: within the tolerance of the exact offset ``C(t) + d N(t)`` both ways, loops trimmed.

The checks here sample on their own: the exact offset at many parameters (``N`` the unit tangent
turned by +90°), its trimmed part (the points at least ``|d|`` from the curve, by a k-d tree of the
curve's samples), and the results densely; distances by scipy's ``cKDTree``. Outlines at large
distances are checked against shapely's buffer of a fine polyline: the offset at ``d`` is the side of
the buffer's boundary to the left (``d > 0``) or right of the curve.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree

from bspline_editor.core import Curve, approximate, offset
from bspline_editor.core.fitting import curve_size
from bspline_editor.examples import circle, figure_6_7, wave
from oracles_core import figure_eight, raises

SAMPLES = 100_000


def dense(curve: Curve, count: int = 30_000) -> np.ndarray:
    return curve.evaluate(np.linspace(*curve.domain, count))


def exact_offset(curve: Curve, d: float, count: int = SAMPLES):
    """The exact offset's points and the curve's points at ``count`` parameters (the knots avoided)."""
    lo, hi = curve.domain
    t = np.linspace(lo, hi, count)
    t = np.clip(t + 1e-9 * (hi - lo), lo, hi)  # just after a knot: the tangent of the span that starts there
    c, v = curve.evaluate(t), curve.evaluate(t, 1)
    n = np.column_stack([-v[:, 1], v[:, 0]]) / np.hypot(v[:, 0], v[:, 1])[:, None]
    return c + d * n, c


def spacing(points: np.ndarray) -> float:
    """The longest step between consecutive points."""
    return float(np.hypot(*np.diff(points, axis=0).T).max())


def to_polyline(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Each point's distance to the polyline through ``polyline``: to the segments at its nearest vertices
    (dense polylines: the nearest point of the polyline is on one of them)."""
    _, near = cKDTree(polyline).query(points, k=3)
    best = np.full(len(points), np.inf)
    for k in near.T:
        for a, b in ((np.maximum(k - 1, 0), k), (k, np.minimum(k + 1, len(polyline) - 1))):
            pa, ab = polyline[a], polyline[b] - polyline[a]
            f = np.clip(np.sum((points - pa) * ab, 1) / np.maximum(np.sum(ab * ab, 1), 1e-300), 0.0, 1.0)
            best = np.minimum(best, np.hypot(*(points - pa - f[:, None] * ab).T))
    return best


def two_way(curve: Curve, d: float, results: list[Curve], extra=None) -> tuple[float, float]:
    """(largest distance from a result's sample to the exact offset, largest distance from a sample of
    the trimmed exact offset to the results). ``extra``: another polyline of the offset (a corner's
    round join) and the curve's points it stands on."""
    o, _ = exact_offset(curve, d)
    polylines = [o] if extra is None else [o, extra[0]]
    r = [dense(x) for x in results]
    forward = max(np.min([to_polyline(p, q) for q in polylines], axis=0).max() for p in r)
    # the trimmed offset: the points of the offset at least |d| from the curve (its samples are dense
    # enough that the nearest one is within 1e-7 of |d| for a point at |d|)
    o, c = exact_offset(curve, d, 20_000)
    far, _ = cKDTree(c).query(o, distance_upper_bound=abs(d) - 1e-9 * curve_size(curve))
    keep = np.isinf(far) if d else np.ones(len(o), dtype=bool)
    outline = o[keep] if extra is None else np.concatenate([o[keep], extra[0]])
    backward = np.min([to_polyline(outline, p) for p in r], axis=0).max()
    return float(forward), float(backward)


@pytest.mark.parametrize("d", [0.3, -0.3, 0.9])
def test_a_circle_offsets_to_a_circle(d):
    r = 2.0
    tol = 1e-5
    (result,) = offset(circle(r, (1.0, -0.5)), d, tol)
    assert result.closed and not result.rational
    radius = np.hypot(*(dense(result, 100_000) - (1.0, -0.5)).T)
    assert np.abs(radius - (r - d)).max() <= tol  # counter-clockwise: to the left is inside
    assert result.n <= 60


def test_a_line_offsets_to_a_parallel_line():
    line = Curve([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [4.0, 4.0]], 3)
    (result,) = offset(line, 0.5, 1e-6)
    p = dense(result)
    # the left of travel along (1, 1) is the side of (-1, 1)
    assert np.abs((p[:, 1] - p[:, 0]) / np.sqrt(2) - 0.5).max() <= 1e-6
    shift = 0.5 * np.array([-1.0, 1.0]) / np.sqrt(2)
    assert np.allclose(result.points[[0, -1]], [shift, [4.0, 4.0] + shift], atol=1e-12)


@pytest.mark.parametrize("d", [0.2, -0.5, 1.0, -1.2])
def test_the_page_curve_at_several_distances_is_within_the_tolerance_both_ways(d):
    curve = figure_6_7()
    tol = 1e-4 * curve_size(curve)
    results = offset(curve, d, tol)
    assert all(not x.rational and x.degree == 3 for x in results)
    forward, backward = two_way(curve, d, results)
    assert forward <= tol and backward <= tol, (forward, backward, tol)


def test_loops_are_trimmed_and_leave_corners():
    curve = figure_6_7()
    d = 0.8  # above the radius of curvature in the troughs: the raw offset loops there
    (result,) = offset(curve, d, 1e-3)
    _, c = exact_offset(curve, d, 20_000)
    distance = cKDTree(c).query(dense(result))[0]
    assert distance.min() >= d - 1e-3  # nothing of a loop is left (a loop's points are nearer than d)
    corners = [k for k in set(result.knots[4:-4]) if np.sum(result.knots == k) == 3]
    assert len(corners) >= 3  # where the loops were cut


def test_the_control_point_count_stays_moderate():
    """At most 4 times the points of the same fitting of the exact offset, untrimmed, at the tolerance."""
    curve = figure_6_7()
    tol = 1e-3
    for d in (0.2, -0.5):
        o, _ = exact_offset(curve, d, 4000)
        reference = approximate(o, degree=3, parametrization="chordal", tolerance=tol).n_control
        assert sum(x.n for x in offset(curve, d, tol)) <= 4 * reference


def test_a_closed_curve_far_inside_matches_shapely_buffer():
    shapely = pytest.importorskip("shapely")
    curve = wave(12, closed=True)  # a wobbly circle, counter-clockwise: positive distances are inside
    tol = 1e-3
    fine = dense(curve, 20_000)
    for d in (2.0, -1.5):
        results = offset(curve, d, tol)
        assert len(results) == 1 and results[0].closed
        outline = np.asarray(shapely.Polygon(fine).buffer(-d, quad_segs=256).exterior.coords)
        ours = dense(results[0], 20_000)
        # the Hausdorff distance of the two polylines (each one's vertices to the other's segments), less
        # what the polylines are off their curves: the buffer's arcs of 256 chords a quarter (1e-5 at a
        # radius of 3), the chords of the samples (far less)
        hausdorff = max(to_polyline(ours, outline).max(), to_polyline(outline, ours).max())
        assert hausdorff <= tol + 1e-5, (d, hausdorff)


def test_a_closed_curve_with_two_lobes_gives_two_outlines():
    a = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
    r = 3.0 + 2.2 * np.cos(2 * a)  # a peanut: narrow in the middle
    curve = Curve(np.column_stack([r * np.cos(a), r * np.sin(a)]), 3, closed=True)
    fine = dense(curve, 20_000)
    waist = np.abs(fine[:, 1])[np.abs(fine[:, 0]) < 0.05].min()  # half the width at the waist
    results = offset(curve, waist + 0.2, 1e-3)
    assert len(results) == 2 and all(x.closed for x in results)
    forward, backward = two_way(curve, waist + 0.2, results)
    assert forward <= 1e-3 and backward <= 1e-3


def test_a_rational_curve_that_is_not_a_circle():
    curve = Curve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.0]], 2, weights=[1.0, 1.6, 0.7, 1.0])
    tol = 1e-4
    results = offset(curve, -0.3, tol)
    forward, backward = two_way(curve, -0.3, results)
    assert forward <= tol and backward <= tol


def test_a_corner_gets_a_round_join_outside_and_a_cut_inside():
    # a clamped polyline (degree 1) turning left by 90 degrees at (1, 0)
    curve = Curve([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], 1)
    (outside,) = offset(curve, -0.2, 1e-4)  # right of travel: round the corner
    assert np.abs(np.hypot(*(dense(outside) - (1.0, 0.0)).T).min() - 0.2) <= 1e-4
    a = np.linspace(-np.pi / 2, 0.0, 20_000)
    join = (1.0, 0.0) + 0.2 * np.column_stack([np.cos(a), np.sin(a)])
    forward, backward = two_way(curve, -0.2, [outside], (join, None))
    assert forward <= 1e-4 and backward <= 1e-4
    (inside,) = offset(curve, 0.2, 1e-4)
    p = dense(inside)
    assert np.abs(p[np.argmin(np.hypot(*(p - (0.8, 0.2)).T))] - (0.8, 0.2)).max() <= 1e-4  # the inner corner


def test_distance_zero_is_the_curve():
    curve = figure_6_7()
    (result,) = offset(curve, 0.0, 1e-4)
    forward, backward = two_way(curve, 0.0, [result])
    assert forward <= 1e-4 and backward <= 1e-4


def test_refusals():
    curve = figure_6_7()
    raises(lambda: offset(curve, 0.5, 0.0), "tolerance", "positive")
    raises(lambda: offset(curve, 0.5, -1e-3), "tolerance", "positive")
    raises(lambda: offset(curve, 0.5, float("nan")), "tolerance")
    raises(lambda: offset(curve, float("nan"), 1e-3), "distance", "finite")
    raises(lambda: offset(curve, float("inf"), 1e-3), "distance", "finite")
    raises(lambda: offset(curve, "0.5", 1e-3), "distance", "number")
    raises(lambda: offset("curve", 0.5, 1e-3), "expected a curve")
    raises(lambda: offset(circle(1.0), 1.5, 1e-4), "leaves nothing", "inner radius")
    raises(lambda: offset(circle(1.0), 1.0, 1e-4), "leaves nothing")
    raises(lambda: offset(Curve([[1.0, 1.0]] * 3, 2), 0.5, 1e-3), "single point")
    broken = Curve([[0, 0], [1, 1], [2, 0], [3, 3], [4, 1], [5, 3]], 2, [0, 0, 0, 1, 1, 1, 2, 2, 2])
    raises(lambda: offset(broken, 0.1, 1e-3), "broken at t = 1")  # a knot of multiplicity d + 1: it jumps


def test_random_curves_give_curves_or_a_clear_refusal():
    """Open and closed, degree 1 to 4, rational or not, repeated knots (a curve that jumps, a span that
    stays at a point), distances up to 0.3 of the size: cubics on the exact offset, or a ValueError."""
    from oracles_core import random_curve

    rng = np.random.default_rng(1)
    for _ in range(100):
        degree = int(rng.integers(1, 5))
        curve = random_curve(rng, degree, int(rng.integers(degree + 2, 14)), bool(rng.random() < 0.4))
        if rng.random() < 0.3:
            curve = curve.with_weights(rng.uniform(0.3, 3.0, curve.n))
        size = curve_size(curve)
        d = float(rng.choice([-1, 1]) * rng.uniform(0.0, 0.3) * size)
        tol = float(10 ** rng.uniform(-4, -2) * size)
        try:
            results = offset(curve, d, tol)
        except ValueError as exc:
            assert "leaves nothing" in str(exc) or "broken at t" in str(exc), str(exc)
            continue
        assert results and all(x.degree == 3 and not x.rational for x in results)


def _hairpin() -> Curve:
    """Along the x axis, round a U-turn at x = 10 and back along y = 1.2 to x = 3: the legs closer than
    twice the distance, the upper one shorter, so the start of the lower leg's inner offset is outside the
    curve's reach while the rest is within it (entered across the round cap at the upper leg's end)."""
    return Curve([(0, 0), (4, 0), (8, 0), (10, 0), (11, 0.6), (10, 1.2), (8, 1.2), (5, 1.2), (3, 1.2)], 3)


def _spiral() -> Curve:
    a = np.linspace(0.0, 5.0 * np.pi, 40)
    r = 1.0 + 0.25 * a  # the turns 1.57 apart
    return Curve(np.column_stack([r * np.cos(a), r * np.sin(a)]), 3)


@pytest.mark.parametrize("curve,d", [(_hairpin(), 1.0), (_hairpin(), 0.8), (_spiral(), 1.0), (_spiral(), -1.0)],
                         ids=["hairpin 1", "hairpin 0.8", "spiral left", "spiral right"])
def test_an_open_curve_that_winds_back_keeps_all_of_its_outline(curve, d):
    """The parts of the offset at ``|d|`` from the curve are all there (the exact offset's points not
    within ``|d|`` of the curve, and shapely's buffer of a fine polyline: every result point on its
    boundary), and nothing nearer than ``|d|`` is kept."""
    shapely = pytest.importorskip("shapely")
    tol = 1e-3
    results = offset(curve, d, tol)
    forward, backward = two_way(curve, d, results)
    assert forward <= tol and backward <= tol, (forward, backward)
    fine = dense(curve, 20_000)
    ours = np.concatenate([dense(r, 20_000) for r in results])
    assert to_polyline(ours, fine).min() >= abs(d) - tol
    boundary = shapely.LineString(fine).buffer(abs(d), quad_segs=256).boundary
    on_boundary = shapely.distance(shapely.points(ours[::20]), boundary)
    assert on_boundary.max() <= tol + 1e-5


def _u_turn() -> Curve:
    """Down an arm at x = -0.5, round a bulb 4 wide and up an arm at x = 0.5: to the left of travel is
    the inside, where the arms are 1 apart."""
    return Curve([(-0.5, 4), (-0.5, 2), (-0.5, 1), (-2, -0.5), (-1, -2.5), (1, -2.5), (2, -0.5), (0.5, 1), (0.5, 2),
                  (0.5, 4)], 3)  # fmt: skip


def _waist() -> Curve:
    a = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
    r = 3.0 + 2.2 * np.cos(2 * a)  # a peanut: its polygon 1.6 wide at the waist
    return Curve(np.column_stack([r * np.cos(a), r * np.sin(a)]), 3, closed=True)


def buffer_side(curve: Curve, d: float, count: int = 40_000, quad_segs: int = 256) -> np.ndarray:
    """Points of the boundary of shapely's buffer of radius ``|d|`` of a fine polyline of the curve, every
    ``|d| / 400``, on the side of the offset at ``d``: to the left of the curve's nearest point when
    ``d > 0`` (an open curve's round caps about its ends left out). The polyline is noded first (split
    where it crosses itself): GEOS's buffer of a line that crosses itself many times can put boundary
    points well inside the buffer (seen on a random closed cubic)."""
    import shapely

    fine = dense(curve, count)
    line = shapely.node(shapely.LineString(np.concatenate([fine, fine[:1]]) if curve.closed else fine))
    boundary = shapely.segmentize(line.buffer(abs(d), quad_segs=quad_segs).boundary, abs(d) / 400)
    p = shapely.get_coordinates(boundary)
    _, k = cKDTree(fine).query(p)
    ahead, behind = (k + 1) % count, (k - 1) % count
    if not curve.closed:
        ahead, behind = np.minimum(k + 1, count - 1), np.maximum(k - 1, 0)
    g = fine[ahead] - fine[behind]
    side = g[:, 0] * (p - fine[k])[:, 1] - g[:, 1] * (p - fine[k])[:, 0]
    keep = side * d > 0
    if not curve.closed:
        keep &= (k > 0) & (k < count - 1)
    return p[keep]


FIGURE_EIGHT = figure_eight()


@pytest.mark.parametrize("curve,d,closed", [(FIGURE_EIGHT, 0.3, [True, False]), (FIGURE_EIGHT, -0.3, [True, False]),
                                            (FIGURE_EIGHT, 0.6, [True, False]), (_u_turn(), 0.7, [True]),
                                            (_waist(), 1.0, [True, True]), (_waist(), -1.0, [True])],
                         ids=["eight left", "eight right", "eight 0.6", "U inside", "waist inside", "waist outside"])
def test_offsets_are_the_side_of_the_buffer_boundary_at_the_distance(curve, d, closed):
    """Trimmed against the whole curve: a figure eight's offset to one side is one lobe's inside
    (closed) and the other lobe's outside up to the notches at the crossing (open: the rest of the
    outline is the offset to the other side); the inside of a U whose arms are nearer than ``2 |d|``
    is the bulb's alone, a closed pocket with a corner where the arms' offsets cross; a narrow waist splits the inside in two. The results and shapely's buffer
    boundary on that side within the tolerance of each other both ways (plus the buffer's arcs'
    error), and the exact offset's trimmed points too."""
    pytest.importorskip("shapely")
    tol = 1e-3
    results = offset(curve, d, tol)
    assert sorted(x.closed for x in results) == sorted(closed)
    ours = np.concatenate([dense(x, 20_000) for x in results])
    fine = dense(curve, 40_000)
    assert to_polyline(ours, np.concatenate([fine, fine[:1]])).min() >= abs(d) - tol  # nothing nearer
    side = buffer_side(curve, d)
    forward = max(to_polyline(dense(x, 20_000), side).max() for x in results)
    backward = np.min([to_polyline(side, dense(x, 20_000)) for x in results], axis=0).max()
    # the buffer's arcs: 256 chords a quarter circle sag 2e-5 |d|; the polyline of the curve far less
    assert forward <= tol + 2e-5 and backward <= tol + 2e-5, (forward, backward)
    forward, backward = two_way(curve, d, results)
    assert forward <= tol and backward <= tol, (forward, backward)


def test_a_figure_eight_far_inside_leaves_only_the_outside_of_the_other_lobe():
    """Beyond the lobes' inner radius to the left only the clockwise lobe's outside is left (open, from
    notch to notch); to the right the other lobe's."""
    for d, lobe in ((1.5, 1.0), (-1.5, -1.0)):
        (result,) = offset(FIGURE_EIGHT, d, 1e-3)
        assert not result.closed
        p = dense(result)
        assert np.all(p[:, 0] * lobe > -1e-9)  # round the lobe on that side from the notches at x = 0


TANGLES = {
    # a short piece of the offset between a cut where it crosses the other side's offset and one where
    # it crosses itself lies within |d| (its only vertices are its ends, on the boundary); a tiny
    # pocket is one span closed on itself
    "short piece": ([(1.8583, 0.3629), (-1.2695, -0.5226), (1.9087, 0.759), (2.7545, -0.7836), (0.3157, 0.5635),
                     (2.0897, -2.1272), (-0.5609, 2.4598), (-2.7416, 1.9362), (-0.5077, 1.9788),
                     (-2.9403, -0.8097)], 0.25, 0.0073),
    # pieces that graze the boundary from inside, less than the tolerance deep
    "grazing": ([(2.54385, 0.88771), (-2.43487, -1.84136), (1.97492, -0.76558), (-1.43938, -2.86009),
                 (1.0513, 0.42199), (2.04237, -1.98162), (1.51377, 1.96241), (1.94473, 1.47819),
                 (-0.3458, -2.71556), (0.86569, -2.84585), (-2.48495, -0.54526)], -0.29082, 0.0069674),
}  # fmt: skip


@pytest.mark.parametrize("name", list(TANGLES))
def test_a_tangle_keeps_only_the_side_of_the_buffer_boundary(name):
    """Random closed cubics that cross themselves many times, against shapely's buffer both ways."""
    pytest.importorskip("shapely")
    points, d, tol = TANGLES[name]
    curve = Curve(points, 3, closed=True)
    results = offset(curve, d, tol)
    fine = dense(curve, 40_000)
    ours = [dense(x, 20_000) for x in results]
    assert to_polyline(np.concatenate(ours), np.concatenate([fine, fine[:1]])).min() >= abs(d) - tol
    side = buffer_side(curve, d)
    assert max(to_polyline(p, side).max() for p in ours) <= tol + 2e-5
    assert np.min([to_polyline(side, p) for p in ours], axis=0).max() <= tol + 2e-5
