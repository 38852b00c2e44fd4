"""``deviation`` of curves with corners (polylines, and a cubic with a knot of full multiplicity, where the
curve is only C0): the nearest point of ``b`` at a corner or across one from the nearest sample, and the
largest or smallest distance at a corner of ``a``, against a brute-force search of 10^5 points of ``a``
(the exact distance to a polyline's segments, or 10^5 samples of each smooth piece of ``b``). The
smallest distance is not checked where it is a crossing narrower than ``a``'s samples (the dips of a
polyline and its copy moved by 1e-3, crossing near each corner)."""

from __future__ import annotations

import numpy as np
import pytest
from test_core_deviation_far import _oracle

from bspline_editor.core import Curve
from bspline_editor.core.joins import deviation, split


def _to_segments(points: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """The exact distance from each point to the polyline through ``vertices`` (closed form per segment)."""
    A, B = vertices[:-1], vertices[1:]
    AB = B - A
    t = np.clip(((points[:, None] - A) * AB).sum(-1) / (AB * AB).sum(-1), 0.0, 1.0)
    foot = A + t[..., None] * AB - points[:, None]
    return np.hypot(foot[..., 0], foot[..., 1]).min(axis=1)


def _zigzag(seed: int, n: int = 14) -> np.ndarray:
    """A polyline that runs on to the right, turning up and down at random (it never comes back near itself)."""
    rng = np.random.default_rng(seed)
    return np.column_stack([np.arange(n, dtype=float) + rng.uniform(-0.2, 0.2, n), rng.uniform(-1, 1, n)])


def _check(a: Curve, b: Curve, near, smallest: bool = True) -> None:
    """``deviation(a, b)`` against ``near(points) -> (distance, how much above the true one it may be)``
    at 10^5 points of ``a``: the largest is at least the farthest of them and at most a step between them
    above it (the distance to ``b`` changes by at most the step), the smallest at most the nearest of them
    (``smallest``), and at both ``b`` has no point nearer than the one reported."""
    dev = deviation(a, b)
    points = a.evaluate(np.linspace(*a.domain, 100_001))
    sampled, sag = near(points)
    step = np.hypot(*np.diff(points, axis=0).T).max()
    assert (sampled - sag).max() <= dev.largest <= sampled.max() + step
    if smallest:
        assert dev.smallest <= sampled.min() + 1e-12
    for d, (t_a, t_b) in ((dev.largest, dev.largest_at), (dev.smallest, dev.smallest_at)):
        point = a.evaluate(np.array([t_a]))
        assert np.hypot(*(point[0] - b.evaluate(np.array([t_b]))[0])) == pytest.approx(d, rel=1e-12, abs=1e-13)
        found, bound = near(point)
        assert d <= found[0] + 1e-12
        # b has no point nearer than the one reported (the sag's bound, from the samples' distance,
        # holds away from b: at the largest, not at a crossing, where the smallest may be)
        assert d < dev.largest or found[0] <= d + bound[0]


#: Where the nearest sample lies on another arm of ``b`` than the nearest point (a point about equidistant
#: from two arms, as at the largest distance, with the nearer arm's samples farther apart than the gap),
#: and the nearer arm is neither beside the sample nor past a corner that ends the sample's knot span:
#: the projection finds the other arm's nearest point and the largest comes out too large. Not solved
#: yet (it needs a search of the nearest steps, not samples).
OTHER_ARM = pytest.mark.xfail(strict=True, reason="the nearest sample on another arm of b")


def _exact(vertices):
    return lambda points: (_to_segments(points, vertices), np.full(len(points), 1e-12))  # rounding


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("shift", [(1e-3, 1e-3), (0.3, -0.05), (-2e-2, 0.4)])
def test_a_polyline_and_its_moved_copy_against_the_exact_distance(seed, shift):
    vertices = _zigzag(seed)
    moved = vertices + shift
    # the copy moved by 1e-3 crosses the polyline near its corners, in dips narrower than a's samples
    _check(Curve(vertices, 1), Curve(moved, 1), _exact(moved), smallest=shift[0] != 1e-3)


@pytest.mark.parametrize(
    "seed, way",
    [(0, "there"), (1, "there"), (2, "there"), (3, "there"), (1, "back"), (2, "back"), (3, "back")]
    + [pytest.param(0, "back", marks=OTHER_ARM)],
)
def test_polylines_with_other_vertices_against_the_exact_distance(seed, way):
    a, other = _zigzag(seed), _zigzag(seed + 10, 9) * [13 / 8, 1.0]
    a, other = (a, other) if way == "there" else (other, a)
    _check(Curve(a, 1), Curve(other, 1), _exact(other))


def _cornered() -> Curve:
    """A cubic of two smooth pieces that meet at a corner (the inner knot 1 three times: C0 only)."""
    points = np.array([[0.0, 0.0], [0.5, 0.6], [1.0, 0.9], [1.6, 1.2], [2.0, 0.5], [2.6, 0.2], [3.2, 0.4]])
    return Curve(points, 3, [0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2])


@pytest.mark.parametrize("shift", [(1e-3, -1e-3), (0.05, 0.2), (0.0, -0.3)])
def test_a_smooth_curve_against_a_cubic_with_a_corner(shift):
    cornered = _cornered()
    smooth = Curve(cornered.points[[0, 1, 2, 4, 5, 6]] + shift, 3)
    _check(smooth, cornered, _oracle(*split(cornered, 1.0)))  # the nearest points at b's corner


@pytest.mark.parametrize("shift", [(1e-3, -1e-3), (0.05, 0.2), (0.0, -0.3)])
def test_a_cubic_with_a_corner_against_a_smooth_curve(shift):
    cornered = _cornered()
    smooth = Curve(cornered.points[[0, 1, 2, 4, 5, 6]] + shift, 3)
    _check(cornered, smooth, _oracle(smooth))  # the largest or the smallest at a's corner
