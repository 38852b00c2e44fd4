"""``deviation`` of curves far apart (their nearest points far along, found on the tree of boxes), against
a brute-force search of 10^5 samples of ``b`` (scipy's k-d tree as the oracle); and the refinement's
brackets that stop early (when they cannot reach the best) change nothing."""

from __future__ import annotations

import importlib

import numpy as np
import pytest
from scipy.spatial import cKDTree

from bspline_editor import examples
from bspline_editor.core import Curve
from bspline_editor.core.joins import deviation

module = importlib.import_module("bspline_editor.core.joins.deviation")


def _oracle(*curves):
    """The distance from each point to the nearest of 10^5 points of each of ``curves`` (``b``, or its
    smooth pieces), and how much above the distance to them it may be: the sag of the spacing ``h``,
    ``h^2 / 8 (1 / d + kappa)``."""
    samples, h_max, kappa = [], 0.0, 0.0
    for b in curves:
        B = b.evaluate(np.linspace(*b.domain, 100_001))
        step = np.diff(B, axis=0)
        h = np.hypot(*step.T)
        turn = np.abs(np.angle(np.exp(1j * np.diff(np.arctan2(step[:, 1], step[:, 0])))))
        kappa = max(kappa, (turn / np.minimum(h[1:], h[:-1])).max())  # the largest curvature, from the turning angles
        samples.append(B)
        h_max = max(h_max, h.max())
    tree = cKDTree(np.concatenate(samples))

    def near(points):
        d = tree.query(points)[0]
        return d, h_max**2 / 8 * (1 / d + 2 * kappa) + 1e-12

    return near


def _far_pairs():
    wave = examples.wave(120, 3)
    upside_down = Curve(wave.points[::-1] * [1, -1] + [3, 2], 3)
    lifted = Curve(wave.points + [0.0, 30.0], 3)
    ring = examples.wave(60, 3, closed=True)
    return {
        "upside down": (wave, upside_down),
        "lifted": (wave, lifted),
        "ring and circle": (ring, examples.circle(40.0, (3.0, -2.0))),
        "circle and ring": (examples.circle(40.0, (3.0, -2.0)), ring),
    }


@pytest.mark.parametrize("name", list(_far_pairs()))
def test_curves_far_apart_against_a_brute_force_search(name):
    a, b = _far_pairs()[name]
    dev = deviation(a, b)
    near = _oracle(b)
    sampled, sag = near(a.evaluate(np.linspace(*a.domain, 20_001)))
    # no point of a's 2 * 10^4 is farther from b than the largest, or nearer than the smallest
    assert dev.largest >= (sampled - sag).max() and dev.smallest <= sampled.min()
    for d, (t_a, t_b) in ((dev.largest, dev.largest_at), (dev.smallest, dev.smallest_at)):
        point = a.evaluate(np.array([t_a]))
        assert np.hypot(*(point[0] - b.evaluate(np.array([t_b]))[0])) == pytest.approx(d, rel=1e-12)
        found, bound = near(point)  # and b has no point nearer to a(t_a) than b(t_b)
        assert d <= found[0] <= d + bound[0]


def _pairs():
    rng = np.random.default_rng(8)
    wave = examples.wave(200, 3)
    noisy = Curve(wave.points + rng.normal(0, 0.05, wave.points.shape), 3, wave.knots)
    walk = Curve(np.cumsum(rng.normal(size=(40, 2)), axis=0), 2)
    other = Curve(np.cumsum(rng.normal(size=(30, 2)), axis=0) + [1.0, -2.0], 3, closed=True)
    return [(wave, noisy), *_far_pairs().values(), (walk, other), (other, walk)]


@pytest.mark.parametrize("index", range(len(_pairs())))
def test_the_brackets_that_stop_early_change_nothing(monkeypatch, index):
    a, b = _pairs()[index]
    pruned = deviation(a, b)
    monkeypatch.setattr(module, "_speed_bound", lambda curve: np.inf)  # every bracket refined to the end
    assert deviation(a, b) == pruned


def test_the_speed_bound_bounds_the_speed():
    rng = np.random.default_rng(2)
    knots = np.r_[np.zeros(4), np.sort(rng.uniform(0, 7, 26)), np.full(4, 7.0)]
    for curve in (examples.wave(50, 3), Curve(rng.normal(size=(30, 2)), 3, knots), examples.wave(20, 2, closed=True)):
        t = np.linspace(*curve.domain, 100_001)
        speed = np.hypot(*curve.evaluate(t, 1).T)
        assert speed.max() <= module._speed_bound(curve) <= 1.5 * speed.max()
    assert module._speed_bound(examples.circle()) == np.inf  # rational: no bound, nothing stops early
