"""The dense search of the deviation: the grid search and the grouped search find the same nearest sample
as comparing every point with every sample, near the curve, far from it and in between."""

from __future__ import annotations

import numpy as np
import pytest

from bspline_editor import examples
from bspline_editor.core import Curve
from bspline_editor.core.joins.nearest_samples import Samples, nearest_in_groups, nearest_samples


def _brute_distance(points, values):
    d2 = ((points[:, None, :] - values[None, :, :]) ** 2).sum(axis=2)
    return np.sqrt(d2.min(axis=1))


def _distance(points, values, index):
    return np.sqrt(((points - values[index]) ** 2).sum(axis=1))


@pytest.mark.parametrize("spread", [0.0, 0.01, 0.3, 5.0, 400.0])
def test_the_grid_and_the_groups_find_the_nearest_sample(spread):
    rng = np.random.default_rng(7)
    wave = examples.wave(300, 3)
    b = Curve(wave.points + rng.normal(0, 0.05, wave.points.shape), 3, wave.knots)
    samples = Samples(b, 16)
    t = np.sort(rng.uniform(*wave.domain, 40 * 17))
    points = wave.evaluate(t) + rng.normal(0, spread, (len(t), 2))
    exact = _brute_distance(points, samples.values)
    plain = nearest_samples(points, samples)
    assert np.array_equal(_distance(points, samples.values, plain), exact)
    grouped = nearest_in_groups(points.reshape(40, 17, 2), samples)
    assert np.array_equal(_distance(points, samples.values, grouped), exact)


def test_groups_far_apart_and_a_curve_far_away():
    rng = np.random.default_rng(11)
    b = Curve(rng.normal(size=(200, 2)) * 1e-3 + 50, 3)
    samples = Samples(b, 16)
    points = np.concatenate([rng.normal(size=(30 * 5, 2)) * [1000, 1], b.evaluate(np.linspace(*b.domain, 30 * 5))])
    exact = _brute_distance(points, samples.values)
    assert np.array_equal(_distance(points, samples.values, nearest_samples(points, samples)), exact)
    grouped = nearest_in_groups(points.reshape(60, 5, 2), samples)
    assert np.array_equal(_distance(points, samples.values, grouped), exact)


def _brute_index(points, values):
    return ((points[:, None, :] - values[None, :, :]) ** 2).sum(axis=2).argmin(axis=1)


def test_equal_distances_give_the_first_sample_in_the_curves_order():
    # a square's samples are exact binary fractions: points on its axes of symmetry are equally far from
    # pairs of samples, near the square and far from it (where the tree serves them)
    b = Curve([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0], [0.0, 0.0]], 1)
    samples = Samples(b, 16)
    axis = np.linspace(-300.0, 300.0, 1201)
    points = np.concatenate(
        [np.column_stack([np.full_like(axis, 2.0), axis]), np.column_stack([axis, np.full_like(axis, 2.0)])]
    )
    points = np.concatenate([points, points[:, ::-1] * [1.0, -1.0] + [0.0, 4.0]])
    middles = np.arange(0.125, 4.0, 0.25)  # between two samples of an edge, just off it (on the grid)
    for edge in (0.1, 3.9):
        level = np.full_like(middles, edge)
        points = np.concatenate([points, np.column_stack([middles, level]), np.column_stack([level, middles])])
    expected = _brute_index(points, samples.values)
    assert np.array_equal(nearest_samples(points, samples), expected)
    grouped = points[: len(points) // 8 * 8].reshape(-1, 8, 2)
    assert np.array_equal(nearest_in_groups(grouped, samples), expected[: grouped.size // 2])


@pytest.mark.parametrize("offset", [(0.0, 3.0), (0.0, 40.0), (5000.0, -700.0)])
def test_the_tree_finds_the_same_sample_for_points_far_from_the_curve(offset):
    rng = np.random.default_rng(5)
    wave = examples.wave(400, 3)
    samples = Samples(wave, 16)
    t = np.linspace(*wave.domain, 3000)
    points = wave.evaluate(t)[::-1] * [1.0, -1.0] + offset + rng.normal(0, 0.3, (len(t), 2))
    expected = _brute_index(points, samples.values)
    assert np.array_equal(nearest_samples(points, samples), expected)
    assert np.array_equal(nearest_in_groups(points.reshape(-1, 15, 2), samples), expected)
