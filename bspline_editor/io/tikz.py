"""TikZ: the curve plot and the basis plot as a LaTeX file, for slides and lecture notes.

The file compiles on its own with ``pdflatex`` (it needs only the ``tikz`` and
``geometry`` packages, which every TeX installation has): page 1 is the curve plot of
the page's Figure 6.7 (the curve, the thin black control polygon, the control points as
black pentagons, red markers at the knots), page 2 the basis plot of Figure 6.6 (each
basis function in its colour, the knots as red dots on the t axis, a multiple knot as
a stack of dots). Each ``tikzpicture`` can be copied into a document of one's own that
loads TikZ and its ``shapes.geometric`` library.

The curve is written as TikZ Bézier pieces, ``(p0) .. controls (p1) and (p2) .. (p3)``:

- a polynomial curve of degree ``d <= 3`` exactly, span by span (its Bézier form,
  :func:`bspline_editor.core.bezier_pieces`, Piegl & Tiller A5.6); a quadratic piece is
  raised to the cubic that is the same curve (degree elevation, Piegl & Tiller eq. 5.36),
  a linear one is a straight ``--``;
- a rational curve or a higher degree by :func:`bspline_editor.core.fitting.approximation.cubics_within`,
  within ``tolerance`` (default ``1e-4`` of the curve's size); the *measured* largest
  distance is written in the file's header and returned.

The basis functions of degree ``d <= 3`` are exact too: on a span ``[a, b]`` the graph
``(t, N(t))`` of a polynomial piece is the Bézier curve with the points
``(a + k (b - a) / d, z_k)``, ``z_k`` the piece's Bézier ordinates (:class:`bspline_editor.core.curve.pieces.BasisPieces`).
Rational basis functions and higher degrees are drawn as polylines of
:data:`BASIS_SAMPLES` points a span, as the header says.

Coordinates are written in centimetres on the page, rounded to 10^-4 cm (1 µm): the
curve plot is scaled to fit :data:`WIDTH_CM` wide and at most :data:`WIDTH_CM` high,
with one scale for x and y (the curve keeps its shape); the header states the scale.
TeX's arithmetic holds about five decimals, and large CAD coordinates would overflow it
if written in the curve's own units.
"""

from __future__ import annotations

import os
from dataclasses import replace

import numpy as np

from ..colours import BASIS_COLOURS, CURVE_PALETTE, KNOT_RED, function_colours
from ..core import Curve, basis_matrix, bezier_pieces, sample_parameters
from ..core.fitting.approximation import cubics_within, curve_size
from .export_result import ExportResult
from .files import write_atomic

__all__ = ["BASIS_SAMPLES", "DEFAULT_RELATIVE_TOLERANCE", "WIDTH_CM", "export_tikz", "tikz_document"]

#: The width of both plots on the page, in centimetres.
WIDTH_CM = 12.0
#: The height of the basis plot's unit (``N = 1``), in centimetres.
BASIS_HEIGHT_CM = 4.0
#: The default tolerance of the cubic approximation, as a fraction of the curve's size.
DEFAULT_RELATIVE_TOLERANCE = 1e-4
#: Points a span of a basis function drawn as a polyline (rational, or degree above 3).
BASIS_SAMPLES = 48
#: One page a picture, as large as the picture and a margin (what the ``standalone`` class does,
#: which a basic TeX installation lacks): the picture is boxed, measured and shipped out.
_PAGE_MACRO = r"""\newlength{\figuremargin}\setlength{\figuremargin}{5mm}
\newsavebox{\figurebox}
\newenvironment{figurepage}{\begin{lrbox}{\figurebox}}{\end{lrbox}%
  \pdfpagewidth=\dimexpr\wd\figurebox+2\figuremargin\relax
  \pdfpageheight=\dimexpr\ht\figurebox+\dp\figurebox+2\figuremargin\relax
  \hoffset=-1in \voffset=-1in
  \shipout\vbox{\vskip\figuremargin\hbox{\hskip\figuremargin\usebox{\figurebox}}\vskip\figuremargin}}"""


def _cm(value: float) -> str:
    text = f"{value:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _xy(point) -> str:
    return f"({_cm(point[0])},{_cm(point[1])})"


def _label(value: float) -> str:
    return f"{value:.6g}".replace("e+0", "e").replace("e-0", "e-")


def _cubic_from(piece: np.ndarray) -> np.ndarray:
    """The cubic Bézier points of a piece of degree 1 to 3 (degree elevation, Piegl & Tiller eq. 5.36)."""
    d = len(piece) - 1
    if d == 3:
        return piece
    if d == 2:
        p0, p1, p2 = piece
        return np.array([p0, p0 + 2.0 / 3.0 * (p1 - p0), p2 + 2.0 / 3.0 * (p1 - p2), p2])
    p0, p1 = piece
    return np.array([p0, p0 + (p1 - p0) / 3.0, p0 + 2.0 * (p1 - p0) / 3.0, p1])


def _bezier_path(pieces: np.ndarray, lines: bool, close: bool) -> str:
    """A TikZ path through Bézier pieces ``(S, m, 2)`` already on the page: ``--`` for lines, else cubics.

    A piece that does not start where the previous one ended starts a new subpath."""
    parts = []
    previous = None
    for piece in pieces:
        if previous is None or np.max(np.abs(piece[0] - previous)) > 5e-5:
            parts.append(_xy(piece[0]))
        if lines:
            parts.append(f"-- {_xy(piece[-1])}")
        else:
            c = _cubic_from(piece)
            parts.append(f".. controls {_xy(c[1])} and {_xy(c[2])} .. {_xy(c[3])}")
        previous = piece[-1]
    if close:
        parts.append("-- cycle")
    return "\n    ".join(parts)


def _curve_pieces(curve: Curve, tolerance) -> tuple[np.ndarray, bool, ExportResult]:
    """The curve's Bézier pieces in its own units, whether they are lines, and what they are."""
    if not curve.rational and curve.degree <= 3:
        pieces = bezier_pieces(curve).points
        items = {1: "line segments", 2: "quadratic Béziers (as cubics)", 3: "cubic Béziers"}[curve.degree]
        return pieces, curve.degree == 1, ExportResult("", "TikZ", True, 0.0, None, len(pieces), items)
    tol = DEFAULT_RELATIVE_TOLERANCE * curve_size(curve) if tolerance is None else tolerance
    approx = cubics_within(curve, tol)
    result = ExportResult("", "TikZ", False, approx.max_deviation, approx.tolerance, len(approx.points), "cubic Béziers")
    return approx.points, False, result


def _colour_definitions() -> str:
    lines = [f"\\definecolor{{basis{i}}}{{RGB}}{{{r},{g},{b}}}" for i, (r, g, b) in enumerate(BASIS_COLOURS)]
    lines += [f"\\definecolor{{curve{i}}}{{RGB}}{{{r},{g},{b}}}" for i, (r, g, b) in enumerate(CURVE_PALETTE)]
    r, g, b = KNOT_RED
    lines.append(f"\\definecolor{{knotred}}{{RGB}}{{{r},{g},{b}}}")
    return "\n".join(lines)


def _extent(curve: Curve) -> np.ndarray:
    return np.concatenate([curve.evaluate(sample_parameters(curve, 64)), curve.points])


def _curve_picture(curve: Curve, pieces: np.ndarray, lines: bool, others=()) -> tuple[str, float]:
    """The curve plot's ``tikzpicture`` and the scale (cm per curve unit); ``others``: ``(pieces, lines,
    colour index, curve)`` of the drawing's other curves, drawn first, thin, in their colours."""
    extent = np.concatenate([_extent(curve)] + [_extent(other[3]) for other in others])
    lo, hi = extent.min(axis=0), extent.max(axis=0)
    size = float(max(hi[0] - lo[0], hi[1] - lo[1]))
    scale = WIDTH_CM / size if size > 0 else 1.0

    def page(p):
        return (np.asarray(p, dtype=float) - lo) * scale

    def path(pieces, straight):
        return _bezier_path(page(pieces.reshape(-1, 2)).reshape(pieces.shape), straight, False)

    polygon = " -- ".join(_xy(p) for p in page(curve.points)) + (" -- cycle" if curve.closed else "")
    drawn_others = "".join(
        f"  \\draw[othercurve, curve{k}] {path(q, straight)};\n"
        for q, straight, k, _ in others
    )
    points = "\n".join(f"  \\node[controlpoint] at {_xy(p)} {{}};" for p in page(curve.points))
    knots = "\n".join(f"  \\node[knotmarker] at {_xy(p)} {{}};" for p in page(curve.knot_points()))
    body = (
        "\\begin{tikzpicture}[\n"
        "    curve/.style={line width=0.6pt, line join=round, line cap=round},\n"
        "    polygon/.style={line width=0.3pt},\n"
        "    controlpoint/.style={regular polygon, regular polygon sides=5, fill=black, inner sep=0pt, minimum size=5pt},\n"
        "    othercurve/.style={line width=0.4pt, line join=round, line cap=round},\n"
        "    knotmarker/.style={circle, fill=knotred, inner sep=0pt, minimum size=3pt}]\n"
        f"{drawn_others}"
        f"  \\draw[polygon] {polygon};\n"
        f"  \\draw[curve] {path(pieces, lines)};\n"
        f"{points}\n{knots}\n"
        "\\end{tikzpicture}"
    )
    return body, scale


def _basis_graphs(curve: Curve) -> list[tuple[int, np.ndarray, bool]]:
    """Each basis function's graph on the page: ``(function index, Bézier pieces or a polyline, is a polyline)``."""
    lo, hi = curve.domain
    d, n = curve.degree, curve.n
    sx = WIDTH_CM / (hi - lo) if hi > lo else 1.0

    def page(t, y):
        return np.stack([(np.asarray(t) - lo) * sx, np.asarray(y) * BASIS_HEIGHT_CM], axis=-1)

    graphs = []
    if curve.rational or d > 3:
        spans = [(a, b) for a, b in zip(curve.knot_values_in_domain()[:-1], curve.knot_values_in_domain()[1:]) if b > a]
        t = np.concatenate([np.linspace(a, b, BASIS_SAMPLES) for a, b in spans])
        values = basis_matrix(curve.knots, d, t)
        if curve.rational:
            w = curve.coefficient_weights
            values = values * w / (values @ w)[:, None]
        for i in range(n):
            column = values[:, i::n].sum(axis=1)  # a closed curve's wrapped coefficients are the same point
            support = np.flatnonzero(column > 0)
            if len(support):
                graphs.append((i, page(t[support[0] : support[-1] + 1], column[support[0] : support[-1] + 1]), True))
        return graphs
    bp = curve.basis_pieces
    Z = bp.bezier(0)  # (S, d+1 ordinates, d+1 functions)
    k = np.arange(d + 1) / d if d else np.zeros(1)
    pieces: dict[int, list[np.ndarray]] = {}
    for b in np.flatnonzero(~bp.empty):
        t = bp.left[b] + bp.width[b] * k
        for col in range(d + 1):
            pieces.setdefault(int(bp.window_start[b] + col) % n, []).append(page(t, Z[b, :, col]))
    return [(i, np.array(p), False) for i, p in sorted(pieces.items())]


def _basis_picture(curve: Curve) -> str:
    lo, hi = curve.domain
    d = curve.degree
    sx = WIDTH_CM / (hi - lo) if hi > lo else 1.0
    colours = function_colours(curve.n, d, curve.closed)
    lines = []
    for i, graph, polyline in _basis_graphs(curve):
        colour = f"basis{int(colours[i]) % len(BASIS_COLOURS)}"
        if polyline:
            path = " -- ".join(_xy(p) for p in graph)
        elif d == 0:
            path = " ".join(f"{_xy((p[0][0], p[0][1]))} -- {_xy((p[0][0] + 0, p[0][1]))}" for p in graph)
        else:
            path = _bezier_path(graph, d == 1, False)
        lines.append(f"  \\draw[basis, {colour}] {path};")
    values, counts = np.unique(curve.knots[(curve.knots >= lo) & (curve.knots <= hi)], return_counts=True)
    ticks, dots = [], []
    for v, m in zip(values.tolist(), counts.tolist()):
        x = (v - lo) * sx
        ticks.append(f"  \\draw[axis] ({_cm(x)},0) -- ({_cm(x)},-0.1) node[below, font=\\scriptsize] {{${_label(v)}$}};")
        dots.extend(f"  \\node[knotdot] at ({_cm(x)},{_cm(0.12 * j)}) {{}};" for j in range(m))
    top = _cm(BASIS_HEIGHT_CM)
    return (
        "\\begin{tikzpicture}[\n"
        "    basis/.style={line width=0.6pt, line join=round},\n"
        "    axis/.style={line width=0.3pt},\n"
        "    knotdot/.style={circle, fill=knotred, inner sep=0pt, minimum size=3pt}]\n"
        f"  \\draw[axis] (0,0) -- ({_cm(WIDTH_CM)},0) node[right, font=\\scriptsize] {{$t$}};\n"
        f"  \\draw[axis] (0,0) -- (0,{top});\n"
        f"  \\draw[axis] (0,{top}) -- (-0.1,{top}) node[left, font=\\scriptsize] {{$1$}};\n"
        + "\n".join(ticks + lines + dots)
        + "\n\\end{tikzpicture}"
    )


def _how(result: ExportResult) -> str:
    if result.exact:
        return f"exact: {result.count} {result.items}, the curve's own spans"
    return (
        f"approximated by {result.count} cubic Béziers, measured maximum deviation "
        f"{result.max_deviation:.6g} (tolerance {result.tolerance:.6g}) in the curve's units"
    )


def tikz_document(curve: Curve, tolerance=None, *, basis: bool = True, others=()) -> tuple[str, ExportResult]:
    """The LaTeX text of :func:`export_tikz` and what it holds (the result's ``path`` is empty)."""
    for item in (curve, *(other for other, _ in others)):
        if not isinstance(item, Curve):
            raise ValueError(f"expected a Curve, got {type(item).__name__}")
    pieces, lines, result = _curve_pieces(curve, tolerance)
    drawn_others, notes = [], []
    for other, index in others:
        q, straight, other_result = _curve_pieces(other, None)  # each within its own size's default tolerance
        drawn_others.append((q, straight, int(index) % len(CURVE_PALETTE), other))
        notes.append(f"%   curve {int(index) + 1}: {_how(other_result)}.\n")
    picture, scale = _curve_picture(curve, pieces, lines, drawn_others)
    kind = "closed" if curve.closed else "open"
    rational = "rational " if curve.rational else ""
    how = _how(result)
    basis_how = (
        f"polylines of {BASIS_SAMPLES} points a span" if curve.rational or curve.degree > 3 else "exact Bézier pieces"
    )
    pages = [picture] + ([_basis_picture(curve)] if basis else [])
    text = (
        f"% B-spline curve: {kind} {rational}degree {curve.degree}, {curve.n} control points.\n"
        f"% Page 1, the curve plot: {how}; 1 curve unit = {scale:.6g} cm.\n"
        + (f"% Behind it the drawing's other shown curves ({len(others)}), thin, in their colours:\n" if others else "")
        + "".join(notes)
        + (f"% Page 2, the basis functions: {basis_how}.\n" if basis else "")
        + "% Written by bspline-editor; compiles with pdflatex. Each page is as large as its picture.\n"
        "\\documentclass{article}\n"
        "\\usepackage{tikz}\n"
        "\\usetikzlibrary{shapes.geometric}\n"
        f"{_colour_definitions()}\n"
        f"{_PAGE_MACRO}\n"
        "\\begin{document}\n"
        + "".join(f"\\begin{{figurepage}}\n{page}\n\\end{{figurepage}}\n" for page in pages)
        + "\\end{document}\n"
    )
    return text, result


def export_tikz(curve: Curve, path, tolerance=None, *, basis: bool = True, others=()) -> ExportResult:
    """Write the curve plot (and with ``basis`` the basis plot) as a LaTeX file at ``path``, atomically.

    ``others``: ``(curve, index)`` pairs, the drawing's other shown curves and their indices in it, drawn
    behind ``curve`` as thin lines in the colours the editor gives them (each exact or within
    ``1e-4`` of its size, as ``curve``), one picture for all at one scale. See the module's
    docstring for what is exact and what is approximated. ``ValueError`` for a bad tolerance,
    ``OSError`` when the file cannot be written.
    """
    text, result = tikz_document(curve, tolerance, basis=basis, others=others)
    path = os.fspath(path)
    write_atomic(path, text)
    return replace(result, path=path)
