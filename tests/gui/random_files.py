"""The random user's rules for files (see ``random_user.py``).

Image export (PNG or SVG, of one plot or both), save and open again (bit for
bit; the history starts anew), and the exports to CAD: DXF spline, DXF polyline
and SVG path, each read back and compared with every visible curve; the figures for a lecture
(TikZ, construction frames at the cursor).
"""

from __future__ import annotations

import os

import numpy as np

from bspline_editor import io
from random_rules import Rules, same_bits


class FileRules(Rules):
    """Export, save and open."""

    RULES = (
        ("export_image", 1),
        ("save_and_load", 1),
        ("export_cad", 1),
        ("export_figures", 1),
    )

    def export_image(self):
        part = str(self.rng.choice(["both", "basis", "curve"]))
        ext = ".svg" if self.rng.random() < 0.3 else ".png"
        path = os.path.join(self.user.folder, f"export{ext}")
        ok = self.window.file_actions.export_image(path, part, (240, 180))
        if ok:
            assert os.path.getsize(path) > 0
        return f"{part}{ext}: {'written' if ok else 'refused'}"

    def save_and_load(self):
        w = self.window
        path = os.path.join(self.user.folder, "random.bspline.json")
        curve = w.curve
        assert w.file_actions.save_as(path)
        assert same_bits(io.load(path), curve)
        assert w.file_actions.open(path)
        assert same_bits(w.curve, curve)
        self.user.base = w.curve  # opening clears the history
        return f"n = {curve.n}, d = {curve.degree}"

    def export_cad(self):
        """File ▸ Export ▸ DXF spline, DXF polyline and SVG path, the dialogs answered; each file holds every visible
        curve, one layer or path each, and reads back to them (a hidden curve is not there)."""
        import ezdxf
        import xml.etree.ElementTree as ET

        from exchange_checks import curve_fine, distance_to_polyline, svg_chain

        w = self.window
        fa = w.file_actions
        shown = [e for e in w.document.drawing.curves if e.visible]
        name = {"Export DXF spline": "cad.dxf", "Export DXF polyline": "cad-polyline.dxf", "Export SVG path": "cad.svg"}
        paths = {}
        for old in name.values():  # an earlier export's files: what this one writes must not be taken for them
            if os.path.exists(os.path.join(self.user.folder, old)):
                os.remove(os.path.join(self.user.folder, old))
        fa.ask_save_path = lambda caption, suggested, filters: paths.setdefault(caption, os.path.join(self.user.folder, name[caption]))
        fa.ask_polyline_tolerance = lambda suggested: suggested
        fa.export_dxf_action.trigger()
        if not shown:
            assert not os.path.exists(paths["Export DXF spline"]), "a drawing of hidden curves was exported"
            return "every curve hidden: nothing exported"
        back = io.read_dxf_drawing(paths["Export DXF spline"]).curves
        spline = fa.last_export
        assert len(back) == len(shown), "the DXF does not hold every visible curve"
        for entry, read in zip(shown, back):
            curve = entry.curve
            size = float(np.hypot(*np.ptp(curve.points, axis=0))) or 1.0
            t = np.linspace(*curve.domain, 257)
            if entry.erbs is not None:  # a blending spline: a B-spline within the tolerance the export states
                gap = np.hypot(*(read.evaluate(t) - entry.erbs.evaluate(t)).T).max()
                assert gap <= 1.01 * spline.tolerance, f"{entry.name}'s DXF spline is {gap:.3g} off its blend"
                continue
            assert read.domain == curve.domain and np.abs(read.evaluate(t) - curve.evaluate(t)).max() <= 1e-12 * size
        fa.export_dxf_polyline_action.trigger()
        result = fa.last_export
        lines = list(ezdxf.readfile(paths["Export DXF polyline"]).modelspace().query("LWPOLYLINE"))
        assert len(lines) == len(shown) and result.max_deviation <= result.tolerance
        for entry, pl in zip(shown, lines):
            curve = entry.curve
            vertices = np.array([v[:2] for v in pl.get_points()])
            if pl.closed:
                vertices = np.concatenate([vertices, vertices[:1]])
            truth = curve if entry.erbs is None else entry.erbs  # a blending spline: the distance from its blend
            far = distance_to_polyline(truth.evaluate(np.linspace(*curve.domain, 2001)), vertices).max()
            assert far <= 1.001 * result.tolerance, f"{entry.name}'s polyline is {far:.3g} off"
        fa.export_svg_action.trigger()
        svg = fa.last_export
        found = ET.parse(paths["Export SVG path"]).getroot().findall(".//{http://www.w3.org/2000/svg}path")
        assert [p.find("{http://www.w3.org/2000/svg}title").text for p in found] == [e.name for e in shown]
        for entry, element in zip(shown, found):
            curve = entry.curve
            size = float(np.hypot(*np.ptp(curve.points, axis=0))) or 1.0
            ends = np.array([c[-1] for c in svg_chain(element.get("d"))])
            if svg.exact:  # a segment a span, from the Bezier pieces: each ends on the curve's point at a knot
                lo, hi = curve.domain
                at_knots = curve.evaluate(np.unique(curve.knots[(curve.knots >= lo) & (curve.knots <= hi)]))
                gaps = np.hypot(*(ends[:, None, :] - at_knots[None, :, :]).transpose(2, 0, 1)).min(axis=1)
                assert gaps.max() <= 1e-9 * size, f"an exact SVG segment ends {gaps.max():.3g} off the curve's knot points"
            else:  # cubics within the tolerance: their ends lie on the curve
                slack = 1.1 * svg.tolerance
                fine = curve_fine(curve, slack / 10) if entry.erbs is None else entry.erbs.evaluate(np.linspace(*curve.domain, 20001))
                assert distance_to_polyline(ends, fine).max() <= slack
        assert "Exported SVG paths" in w.statusBar().currentMessage()
        return f"{len(shown)} visible curves: polyline deviation {result.max_deviation:.3g}, svg {svg.count} paths"

    def export_figures(self):
        """File ▸ Export ▸ TikZ and Construction frames at the cursor, the dialogs answered; the files read back."""
        import re
        import xml.etree.ElementTree as ET

        w = self.window
        curve = w.curve
        folder = self.user.folder
        w.file_actions.ask_save_path = lambda caption, suggested, filters: os.path.join(
            folder, "lecture.tex" if "TikZ" in caption else "frames.svg"
        )
        assert w.figure_exports.export_tikz()
        with open(os.path.join(folder, "lecture.tex"), encoding="utf-8") as f:
            text = f.read()
        assert text.count("\\begin{tikzpicture}") == 2 and text.count("{") == text.count("}")
        exact = not curve.rational and curve.degree <= 3
        assert ("exact:" in text.splitlines()[1]) == exact
        assert len(re.findall(r"\\node\[controlpoint\]", text)) == curve.n
        construction = str(self.rng.choice(["de Boor", "knot insertion", "degree elevation"]))
        w.figure_exports.ask_frames = lambda: (construction, w.math.t)
        ok = w.figure_exports.export_frames()
        written = w.figure_exports.last_paths
        if ok:
            expected = {"de Boor": curve.degree + 1, "knot insertion": 3, "degree elevation": 2}[construction]
            assert len(written) == expected
            for path in written:
                ET.parse(path)
        assert w.curve is curve
        return f"{construction}: {'written ' + str(len(written)) if ok else 'refused'}"
