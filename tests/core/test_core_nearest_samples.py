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
