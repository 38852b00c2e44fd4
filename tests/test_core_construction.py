"""The constructions as a whole (:mod:`bspline_editor.core.construction`): the names ``bspline_editor.core``
exports, and the coming ``Curve.weights`` picked up by every construction.
"""

from __future__ import annotations

import numpy as np
import pytest

import bspline_editor.core as core
from bspline_editor.core import bezier_pieces, blossom, corner_cutting, de_boor
from oracles_construction import WeightedCurve, make_case


def test_core_exports_the_constructions():
    for name in ("de_boor", "de_boor_construction", "blossom", "blossom_arguments", "format_blossom",
                 "bezier_pieces", "bezier_segments", "corner_cutting"):
        assert name in core.__all__ and callable(getattr(core, name))


@pytest.mark.parametrize("closed", [False, True])
def test_curve_weights_are_used_when_the_curve_has_them(closed):
    """The coming ``Curve.weights`` is picked up without the keyword; ``weights=`` overrides it."""
    rng, base, w = make_case(4800 + closed, 3, closed, True)
    curve = WeightedCurve(base.points, 3, base.knots, closed, weights=w)
    plain = WeightedCurve(base.points, 3, base.knots, closed)
    t = rng.uniform(*base.domain)
    for a, b in zip(de_boor(curve, t)[1], de_boor(base, t, weights=w)[1]):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(de_boor(plain, t)[1], de_boor(base, t)[1]):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(de_boor(curve, t, weights=np.ones(base.n))[1], de_boor(base, t)[1]):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(bezier_pieces(curve).points, bezier_pieces(base, weights=w).points)
    np.testing.assert_array_equal(blossom(curve, [t] * 3, de_boor(base, t)[0]), blossom(base, [t] * 3, de_boor(base, t)[0], weights=w))
    np.testing.assert_array_equal(corner_cutting(curve, t).new_points, corner_cutting(base, t, weights=w).new_points)


def test_construction_modules_are_small_and_gathered():
    """One purpose a module (house rule: none over about 400 lines); ``core.construction`` gathers the names."""
    import pathlib

    from bspline_editor.core import construction

    folder = pathlib.Path(core.__file__).parent
    for name in ("de_boor", "blossom", "bezier", "corner_cutting", "homogeneous", "construction", "matrix_form"):
        assert len((folder / f"{name}.py").read_text(encoding="utf-8").splitlines()) <= 400, name
    for name in construction.__all__:
        assert getattr(construction, name) is getattr(core, name)
