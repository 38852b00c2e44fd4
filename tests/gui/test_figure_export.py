"""File ▸ Export ▸ TikZ… and Construction frames… in the window: the files written from the menu, read back;
a refused request shows a message and writes nothing."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import pytest

from bspline_editor.core import de_boor_construction


def _menu_action(window, text: str):
    for action in window.file_actions.export_menu.actions():
        if action.text().replace("&", "") == text:
            return action
    raise AssertionError(f"no {text!r} in File ▸ Export: {[a.text() for a in window.file_actions.export_menu.actions()]}")


def test_tikz_from_the_export_menu(window, tmp_path):
    target = tmp_path / "lecture"
    window.file_actions.ask_save_path = lambda caption, suggested, filters: str(target)
    _menu_action(window, "TikZ (LaTeX)…").trigger()
    text = (tmp_path / "lecture.tex").read_text(encoding="utf-8")
    assert text.count("\\begin{tikzpicture}") == 2 and "\\end{document}" in text
    assert "open degree 2, 10 control points" in text
    assert "Exported TikZ, exact" in window.statusBar().currentMessage()


def test_tikz_draws_the_other_shown_curves_of_the_drawing_too(window, tmp_path):
    document = window.document
    document.duplicate_curve(0, offset=(0.0, 4.0))
    document.duplicate_curve(0, offset=(0.0, -4.0))
    document.show_curve(2, False)  # hidden: not on the slide either
    document.activate_curve(0)
    target = tmp_path / "drawing"
    window.file_actions.ask_save_path = lambda caption, suggested, filters: str(target)
    _menu_action(window, "TikZ (LaTeX)…").trigger()
    text = (tmp_path / "drawing.tex").read_text(encoding="utf-8")
    assert re.findall(r"\\draw\[othercurve, (curve\d)\]", text) == ["curve1"]  # curve 2, in its colour in the editor
    assert "curve 2: exact" in text and "curve 3" not in text


def test_construction_frames_at_the_cursor_as_svgs_and_as_one_pdf(window, tmp_path):
    t = window.math.t
    window.figure_exports.ask_frames = lambda: ("de Boor", window.math.t)
    window.file_actions.ask_save_path = lambda caption, suggested, filters: str(tmp_path / "steps.svg")
    _menu_action(window, "Construction frames…").trigger()
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["steps-01.svg", "steps-02.svg", "steps-03.svg"]
    last = ET.parse(tmp_path / "steps-03.svg").getroot()
    c = de_boor_construction(window.curve, t)
    cx = [float(e.get("cx")) for e in last.iter("{http://www.w3.org/2000/svg}circle")]
    assert min(abs(x - c.levels[-1][0][0]) for x in cx) < 1e-9

    window.file_actions.ask_save_path = lambda caption, suggested, filters: str(tmp_path / "steps.pdf")
    window.figure_exports.ask_frames = lambda: ("knot insertion", 4.5)
    assert window.figure_exports.export_frames()
    pdf = (tmp_path / "steps.pdf").read_bytes()
    assert pdf.startswith(b"%PDF") and len(re.findall(rb"/Type\s*/Page\b", pdf)) == 3


@pytest.mark.parametrize("construction, t", [("de Boor", 1e9), ("degree elevation", None)])
def test_a_refused_request_names_the_problem_and_writes_nothing(window, tmp_path, construction, t):
    errors = []
    window.file_actions.show_error = lambda title, message: errors.append(message)
    folder = tmp_path / "missing" if construction == "degree elevation" else tmp_path
    window.file_actions.ask_save_path = lambda caption, suggested, filters: str(folder / "f.svg")
    before = window.document.curve
    assert not window.figure_exports.export_frames(construction=construction, t=t)
    assert len(errors) == 1
    assert ("outside the curve's domain" in errors[0]) if t else ("does not exist" in errors[0])
    assert list(tmp_path.iterdir()) == []
    assert window.document.curve is before
