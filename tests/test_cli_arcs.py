"""``bspline-editor --export OUT.dxf|OUT.svg --tolerance T FILE`` run as the real command: lines and arcs
within ``T`` of the curve (DXF LINE/ARC entities read back by ezdxf, SVG ``L``/``A`` commands read back by
svgpathtools), for a document and for a DXF drawing; without ``--tolerance`` the exact spline and path."""

from __future__ import annotations

import re

import ezdxf
import numpy as np
import svgpathtools
from test_cli_machine import run
from test_io_arcs_out import _within_both_ways

from bspline_editor import examples, io
from bspline_editor.core import Curve


def _dxf_points(entities) -> np.ndarray:
    points = []
    for e in entities:
        if e.dxftype() == "LINE":
            points.append(np.linspace(e.dxf.start.vec2, e.dxf.end.vec2, 50))
        else:
            points.append([v.vec2 for v in e.flattening(1e-6)])
    return np.concatenate([np.asarray(p, dtype=float) for p in points])


def _svg_points(d: str) -> np.ndarray:
    path = svgpathtools.parse_path(d)
    return np.array([[p.real, p.imag] for seg in path for p in (seg.point(u) for u in np.linspace(0, 1, 60))])


def test_dxf_with_a_tolerance_is_lines_and_arcs_within_it(tmp_path):
    curve = Curve(examples.figure_6_7().points, 3, closed=True)
    doc = tmp_path / "closed.bspline.json"
    io.save(curve, doc)
    out = tmp_path / "closed.dxf"
    done = run("--export", str(out), "--tolerance", "0.001", str(doc))
    assert done.returncode == 0, done.stderr
    assert "DXF lines and arcs" in done.stdout and "measured deviation" in done.stdout
    msp = ezdxf.readfile(out).modelspace()
    entities = list(msp.query("LINE ARC"))
    assert entities and list(msp.query("ARC")) and not list(msp.query("SPLINE LWPOLYLINE"))
    _within_both_ways(curve, _dxf_points(entities), 1e-3)


def test_svg_with_a_tolerance_is_lines_and_arcs_within_it(tmp_path):
    curve = examples.figure_6_7()
    out = tmp_path / "page.svg"
    done = run("--export", str(out), "--tolerance", "0.001")
    assert done.returncode == 0, done.stderr
    assert "lines and arcs" in done.stdout
    d = re.search(r' d="([^"]*)"', out.read_text(encoding="utf-8")).group(1)
    assert " A " in f" {d} " and " C " not in f" {d} "
    _within_both_ways(curve, _svg_points(d), 1e-3)


def test_a_dxf_drawing_with_a_tolerance_to_dxf_and_svg_arcs(tmp_path):
    curves = [("a", examples.figure_6_7()), ("b", examples.circle(2.0, (12, 0)))]
    dxf = tmp_path / "two.dxf"
    io.export_dxf_drawing(curves, dxf)
    out_dxf, out_svg = tmp_path / "arcs.dxf", tmp_path / "arcs.svg"
    done = run("--export", str(out_dxf), "--tolerance", "0.001", str(dxf))
    assert done.returncode == 0, done.stderr
    msp = ezdxf.readfile(out_dxf).modelspace()
    assert not list(msp.query("SPLINE LWPOLYLINE"))
    for name, curve in curves:
        _within_both_ways(curve, _dxf_points(msp.query(f'LINE ARC[layer=="{name}"]')), 1e-3)
    done = run("--export", str(out_svg), "--tolerance", "0.001", str(dxf))
    assert done.returncode == 0, done.stderr
    paths = re.findall(r' d="([^"]*)"', out_svg.read_text(encoding="utf-8"))
    assert len(paths) == 2
    for (_, curve), d in zip(curves, paths):
        assert " A " in f" {d} " and " C " not in f" {d} "
        _within_both_ways(curve, _svg_points(d), 1e-3)


def test_without_a_tolerance_the_exact_spline_and_path(tmp_path):
    out_dxf, out_svg = tmp_path / "page.dxf", tmp_path / "page.svg"
    assert run("--export", str(out_dxf)).returncode == 0
    msp = ezdxf.readfile(out_dxf).modelspace()
    assert len(msp.query("SPLINE")) == 1 and not list(msp.query("LINE ARC"))
    assert run("--export", str(out_svg)).returncode == 0
    d = re.search(r' d="([^"]*)"', out_svg.read_text(encoding="utf-8")).group(1)
    assert " Q " in f" {d} " and " A " not in f" {d} "  # the quadratic page curve, exact
