"""The TikZ export (:mod:`bspline_editor.io.tikz`): read back by a small parser of what it writes, compared with
the curve and its basis functions, and compiled by ``pdflatex`` where TeX is installed (CI installs it)."""

from __future__ import annotations

import re
import shutil
import subprocess

import numpy as np
import pytest
from scipy.spatial import cKDTree

from bspline_editor import examples
from bspline_editor.core import Curve, basis_matrix
from bspline_editor.io.tikz import BASIS_HEIGHT_CM, WIDTH_CM, export_tikz, tikz_document

NUMBER = r"-?\d+(?:\.\d+)?"
POINT = re.compile(rf"\(({NUMBER}),({NUMBER})\)")


def _draws(text: str, style: str) -> list[str]:
    """The paths of the ``\\draw[style...]`` commands, in order."""
    return [m.group(1) for m in re.finditer(rf"\\draw\[{style}[^\]]*\](.*?);", text, re.S)]


def _cubics(path: str) -> np.ndarray:
    """A path of ``(a) .. controls (b) and (c) .. (d)`` pieces as ``(K, 4, 2)``; a bare point starts a subpath."""
    tokens = re.findall(rf"\.\. controls \(({NUMBER}),({NUMBER})\) and \(({NUMBER}),({NUMBER})\) \.\. \(({NUMBER}),({NUMBER})\)|\(({NUMBER}),({NUMBER})\)", path)
    pieces, last = [], None
    for t in tokens:
        if t[0]:
            b, c, d = (np.array([float(t[i]), float(t[i + 1])]) for i in (0, 2, 4))
            pieces.append([last, b, c, d])
            last = d
        else:
            last = np.array([float(t[6]), float(t[7])])
    return np.array(pieces)


def _bezier(q: np.ndarray, u: np.ndarray) -> np.ndarray:
    u = u[:, None]
    return (1 - u) ** 3 * q[0] + 3 * u * (1 - u) ** 2 * q[1] + 3 * u**2 * (1 - u) * q[2] + u**3 * q[3]


def _check_syntax(text: str) -> None:
    """Braces balance, environments nest, and every TikZ command inside a picture ends with ``;``."""
    depth = 0
    for ch in re.sub(r"%.*", "", text):
        depth += {"{": 1, "}": -1}.get(ch, 0)
        assert depth >= 0
    assert depth == 0
    stack = []
    for kind, name in re.findall(r"\\(begin|end)\{(\w+)\}", text):
        if kind == "begin":
            stack.append(name)
        else:
            assert stack.pop() == name
    assert not stack
    for picture in re.findall(r"\\begin\{tikzpicture\}\[.*?\]\n(.*?)\\end\{tikzpicture\}", text, re.S):
        for statement in re.split(r"(?<=;)\n", picture.strip()):
            assert statement.strip().startswith(("\\draw", "\\node")) and statement.strip().endswith(";"), statement


def _page_map(curve: Curve, text: str):
    """The map from the curve's units to the page: the scale the header states and the offset of the control points."""
    scale = float(re.search(r"1 curve unit = ([\d.e+-]+) cm", text).group(1))
    nodes = np.array(
        [[float(x), float(y)] for x, y in re.findall(rf"\\node\[controlpoint\] at \(({NUMBER}),({NUMBER})\)", text)]
    )
    offset = nodes - curve.points * scale
    return scale, offset.mean(axis=0), nodes


@pytest.mark.parametrize("degree, closed", [(2, False), (3, False), (3, True), (1, False)])
def test_a_curve_of_degree_up_to_3_is_written_as_its_own_bezier_pieces(degree, closed):
    curve = Curve(examples.figure_6_7().points, degree, closed=closed)
    text, result = tikz_document(curve)
    _check_syntax(text)
    assert result.exact and result.max_deviation == 0.0
    scale, offset, nodes = _page_map(curve, text)
    assert np.abs(nodes - (curve.points * scale + offset)).max() <= 1e-4  # the pentagons, to the written rounding
    (path,) = _draws(text, "curve")
    if degree == 1:
        vertices = np.array([[float(x), float(y)] for x, y in POINT.findall(path)])
        assert np.abs(vertices - (curve.evaluate(curve.knot_values_in_domain()) * scale + offset)).max() <= 1e-4
        return
    cubics = _cubics(path)
    knots = curve.knot_values_in_domain()
    spans = [(a, b) for a, b in zip(knots[:-1], knots[1:]) if b > a]
    assert len(cubics) == len(spans) == result.count
    u = np.linspace(0, 1, 11)
    for q, (a, b) in zip(cubics, spans):
        on_page = curve.evaluate(a + u * (b - a)) * scale + offset
        assert np.abs(_bezier(q, u) - on_page).max() <= 3e-4  # exact pieces, rounded to 1e-4 cm


@pytest.mark.parametrize("curve", [examples.figure_6_7().with_weight(3, 4.0), Curve(examples.figure_6_7().points, 5)],
                         ids=["rational", "degree 5"])
def test_other_curves_are_cubics_within_the_measured_deviation_the_header_states(curve):
    text, result = tikz_document(curve)
    _check_syntax(text)
    assert not result.exact and 0 < result.max_deviation <= result.tolerance
    stated = float(re.search(r"measured maximum deviation ([\d.e+-]+)", text).group(1))
    assert stated == pytest.approx(result.max_deviation, rel=1e-5)
    scale, offset, _ = _page_map(curve, text)
    cubics = _cubics(_draws(text, "curve")[0])
    drawn = np.concatenate([_bezier(q, np.linspace(0, 1, 40)) for q in cubics])
    lo, hi = curve.domain
    true = curve.evaluate(np.linspace(lo, hi, 400_001)) * scale + offset  # about 5e-5 cm apart
    nearest, _ = cKDTree(true).query(drawn)
    spacing = np.hypot(*np.diff(true, axis=0).T).max()
    assert nearest.max() <= result.max_deviation * scale + 1.5e-4 + spacing


def test_the_drawings_other_curves_are_drawn_behind_in_their_colours_where_they_are():
    page = examples.figure_6_7()
    arc = Curve(page.points[:4] + [1.0, 5.0], 3)
    circle = examples.circle(2.0).with_points(examples.circle(2.0).points + [12.0, -3.0])  # rational: cubics
    text, result = tikz_document(page, others=[(arc, 1), (circle, 4)])
    _check_syntax(text)
    assert result.exact  # the result is the active curve's
    assert "curve 2: exact: 1 cubic Béziers" in text and re.search(r"curve 5: approximated by \d+ cubic", text)
    scale, offset, _ = _page_map(page, text)
    drawn = re.findall(r"\\draw\[othercurve, (curve\d)\](.*?);", text, re.S)
    assert [colour for colour, _ in drawn] == ["curve1", "curve4"]
    assert text.index("othercurve, curve1") < text.index("\\draw[curve]")  # behind the active curve
    for (_, path), curve in zip(drawn, (arc, circle)):
        points = np.concatenate([_bezier(q, np.linspace(0, 1, 40)) for q in _cubics(path)])
        lo, hi = curve.domain
        true = curve.evaluate(np.linspace(lo, hi, 200_001)) * scale + offset
        nearest, _ = cKDTree(true).query(points)
        assert nearest.max() <= 1e-4 * 15 * scale + 3e-4  # within the default 1e-4 of the size, rounded to 1e-4 cm
    everything = np.concatenate([page.points, circle.evaluate(np.linspace(0, 1, 100) * circle.domain[1])])
    width = float(np.ptp(everything, axis=0).max())
    assert scale == pytest.approx(WIDTH_CM / width, rel=0.02)  # one picture, one scale, all of it on the page


def test_the_basis_functions_are_drawn_where_they_are():
    curve = examples.figure_6_7()  # the page's Figure 6.6: degree 2, knots {0,0,0,1,...,7,8,8,8}
    text, _ = tikz_document(curve)
    paths = _draws(text, "basis")
    assert len(paths) == curve.n
    lo, hi = curve.domain
    sx = WIDTH_CM / (hi - lo)
    for i, path in enumerate(paths):
        cubics = _cubics(path)
        u = np.linspace(0, 1, 9)
        drawn = np.concatenate([_bezier(q, u) for q in cubics])
        t = drawn[:, 0] / sx + lo
        values = basis_matrix(curve.knots, curve.degree, np.clip(t, lo, hi))[:, i] * BASIS_HEIGHT_CM
        assert np.abs(drawn[:, 1] - values).max() <= 3e-4
    # the red knot dots: one a knot, a triple knot as a stack of three
    dots = re.findall(rf"\\node\[knotdot\] at \(({NUMBER}),({NUMBER})\)", text)
    assert len(dots) == len(curve.knots)


def test_bad_input_is_refused_and_nothing_is_written(tmp_path):
    with pytest.raises(ValueError, match="expected a Curve"):
        tikz_document("not a curve")
    with pytest.raises(ValueError):
        export_tikz(examples.figure_6_7().with_weight(2, 3.0), tmp_path / "a.tex", tolerance=-1.0)
    assert not (tmp_path / "a.tex").exists()
    with pytest.raises(OSError):
        export_tikz(examples.figure_6_7(), tmp_path / "missing" / "a.tex")


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed (CI installs it)")
@pytest.mark.parametrize(
    "curve",
    [examples.figure_6_7(), Curve(examples.figure_6_7().points * 1000 + 5000, 3, closed=True),
     examples.figure_6_7().with_weight(3, 4.0)],
    ids=["page", "large closed cubic", "rational"],
)
def test_the_file_compiles_with_pdflatex_into_two_pages(tmp_path, curve):
    export_tikz(curve, tmp_path / "figure.tex")
    run = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "figure.tex"],
        cwd=tmp_path, capture_output=True, text=True, timeout=300,
    )
    assert run.returncode == 0, run.stdout[-2000:]
    assert "Output written on figure.pdf (2 pages" in run.stdout
