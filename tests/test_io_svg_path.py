"""io/svg_path.py: the SVG path, parsed back by svgpathtools, is the curve: exactly (to 1e-9) for polynomial
curves of degree 1 to 3, within the tolerance (measured independently) otherwise; a standalone file with the
curve alone, y up, a fitted viewBox and the measured deviation in its metadata."""

import xml.etree.ElementTree as ET

import numpy as np
import pytest
import svgpathtools
from hypothesis import given, settings
from hypothesis import strategies as st

from bspline_editor import examples, io
from bspline_editor.core import bezier_pieces
from bspline_editor.io.svg_path import METADATA_NAMESPACE
from exchange_checks import curve_to_chain, random_curve, size_of, svg_chain, svg_path_data

SVG = "{http://www.w3.org/2000/svg}"
SEGMENT = {1: svgpathtools.Line, 2: svgpathtools.QuadraticBezier, 3: svgpathtools.CubicBezier}


def written(curve, tmp_path, **options):
    path = tmp_path / "curve.svg"
    result = io.export_svg(curve, path, **options)
    text = path.read_text(encoding="utf-8")
    return result, text, ET.fromstring(text)


def metadata(root):
    return root.find(f"{SVG}metadata").find(f"{{{METADATA_NAMESPACE}}}export").attrib


@pytest.mark.parametrize("degree", [1, 2, 3])
@pytest.mark.parametrize("closed", [False, True])
def test_degrees_up_to_3_are_exact(tmp_path, degree, closed):
    curve = random_curve(np.random.default_rng(degree + 10 * closed), degree, closed, rational=False, extra=6)
    result, text, root = written(curve, tmp_path)
    assert result.exact and result.max_deviation == 0.0 and result.tolerance is None
    d = svg_path_data(text)
    assert set(d.replace("Z", "").split()) & set("LQC") == {"LQC"[degree - 1]}
    path = svgpathtools.parse_path(d)
    pieces = bezier_pieces(curve)
    segments = [s for s in path if not (isinstance(s, svgpathtools.Line) and s.start == s.end)]
    assert len(segments) == len(pieces.spans) == result.count
    assert all(isinstance(s, SEGMENT[degree]) for s in segments)
    u = np.linspace(0.0, 1.0, 101)
    tol = 1e-9 * max(1.0, size_of(curve))
    for seg, a, b in zip(segments, pieces.left, pieces.right):
        z = np.array([seg.point(x) for x in u])
        assert np.abs(np.column_stack([z.real, z.imag]) - curve.evaluate(a + u * (b - a))).max() <= tol
    assert d.endswith("Z") == closed
    assert metadata(root)["exact"] == "true"


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), degree=st.integers(1, 7), closed=st.booleans(), rational=st.booleans())
def test_the_path_is_the_curve_within_the_tolerance(tmp_path_factory, seed, degree, closed, rational):
    curve = random_curve(np.random.default_rng(seed), degree, closed, rational)
    result, text, root = written(curve, tmp_path_factory.mktemp("svg"))
    exact = degree <= 3 and not curve.rational
    tol = 1e-4 * size_of(curve)  # the default
    assert result.exact == exact
    if not exact:
        assert result.tolerance == pytest.approx(tol) and 0.0 < result.max_deviation <= result.tolerance
        meta = metadata(root)
        assert float(meta["max-deviation"]) == result.max_deviation and float(meta["tolerance"]) == result.tolerance
        assert f"{result.max_deviation:.6g}" in root.find(f"{SVG}desc").text
    chain = svg_chain(svg_path_data(text))
    assert curve_to_chain(curve, chain, tol / 100) <= (1.02 * tol if not exact else 1e-9 * size_of(curve) + 2 * tol / 100)


def test_a_tolerance_is_met_and_reported(tmp_path):
    ring = examples.circle(3.0)  # rational: cubics
    counts = []
    for tol in (1e-2, 1e-6):
        result, text, _ = written(ring, tmp_path, tolerance=tol)
        assert result.max_deviation <= tol and result.tolerance == tol
        chain = svg_chain(svg_path_data(text))
        assert curve_to_chain(ring, chain, tol / 100) <= 1.02 * tol
        ends = np.array([c[-1] for c in chain])  # the cubics' ends lie on the circle
        assert np.abs(np.hypot(*ends.T) - 3.0).max() < 1e-14
        counts.append(result.count)
    assert counts[0] < counts[1]


def test_standalone_with_y_up_and_a_fitted_view_box(tmp_path):
    curve = examples.figure_6_7()
    _, text, root = written(curve, tmp_path)
    assert root.tag == f"{SVG}svg"
    x, y, w, h = (float(v) for v in root.get("viewBox").split())
    assert root.get("width") == f"{root.get('viewBox').split()[2]}mm"
    (group,) = root.findall(f"{SVG}g")
    assert group.get("transform") == "scale(1 -1)"
    assert [child.tag for child in group] == [f"{SVG}path"]  # the curve alone: no axes, no grid, no text
    points = curve.evaluate(np.linspace(*curve.domain, 2001)) * [1, -1]  # as drawn: y flipped
    assert np.all(points >= [x, y]) and np.all(points <= [x + w, y + h])
    lo, hi = points.min(axis=0), points.max(axis=0)
    margin = 0.05 * size_of(curve)
    assert np.allclose([x, y, x + w, y + h], [*(lo - margin), *(hi + margin)], atol=1e-3 * size_of(curve))
    assert svgpathtools.svg2paths(str(tmp_path / "curve.svg"))[0]  # svgpathtools reads the file itself


def test_control_polygon_in_its_own_group(tmp_path):
    for curve, shape in ((examples.figure_6_7(), "polyline"), (examples.circle(1.0), "polygon")):
        _, _, root = written(curve, tmp_path, control_polygon=True)
        group = root.find(f"{SVG}g").find(f"{SVG}g[@id='control-polygon']")
        polygon = group.find(f"{SVG}{shape}")
        pts = np.array([[float(v) for v in p.split(",")] for p in polygon.get("points").split()])
        assert np.array_equal(pts, curve.points)
        circles = group.find(f"{SVG}g[@id='control-points']").findall(f"{SVG}circle")
        assert np.array_equal([[float(c.get("cx")), float(c.get("cy"))] for c in circles], curve.points)
        x, y, w, h = (float(v) for v in root.get("viewBox").split())
        flipped = curve.points * [1, -1]
        assert np.all(flipped >= [x, y]) and np.all(flipped <= [x + w, y + h])


def test_bad_tolerance_writes_nothing(tmp_path):
    path = tmp_path / "keep.svg"
    path.write_text("old")
    with pytest.raises(ValueError, match="tolerance"):
        io.export_svg(examples.circle(1.0), path, tolerance=-1.0)
    assert path.read_text() == "old"
    with pytest.raises(OSError):
        io.export_svg(examples.circle(1.0), tmp_path / "missing" / "x.svg")
