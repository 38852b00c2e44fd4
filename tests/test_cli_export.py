"""``bspline-editor --export OUT [--tolerance T] [FILE]`` run as the real command, in a subprocess, with no screen."""

import os
import subprocess
import sys

import ezdxf
import numpy as np
import pytest
from PySide6 import QtGui

from bspline_editor import examples, io
from bspline_editor.__main__ import build_parser

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(*args, timeout=120):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    env["PYTHONPATH"] = ROOT + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run(
        [sys.executable, "-m", "bspline_editor", *args], capture_output=True, text=True, timeout=timeout, env=env, cwd=ROOT
    )


@pytest.fixture
def document(tmp_path):
    curve = examples.wave(9, 3, closed=True)
    path = tmp_path / "wave.bspline.json"
    io.save(curve, path)
    return curve, str(path)


def test_dxf_spline(tmp_path, document):
    curve, doc = document
    out = tmp_path / "wave.dxf"
    result = run("--export", str(out), doc)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith(f"wrote {out}: DXF spline, exact")
    (back,) = io.import_dxf(out)
    t = np.linspace(*curve.domain, 501)
    assert np.abs(back.evaluate(t) - curve.evaluate(t)).max() < 1e-12


def test_dxf_polyline_with_a_tolerance(tmp_path, document):
    _, doc = document
    out = tmp_path / "wave.dxf"
    result = run("--export", str(out), "--tolerance", "0.001", doc)
    assert result.returncode == 0, result.stderr
    assert "DXF polyline" in result.stdout and "measured deviation" in result.stdout
    (pl,) = ezdxf.readfile(out).modelspace().query("LWPOLYLINE")
    assert pl.closed


def test_svg_and_csv(tmp_path, document):
    _, doc = document
    svg, csv = tmp_path / "wave.svg", tmp_path / "wave.csv"
    assert run("--export", str(svg), "--tolerance", "1e-5", doc).returncode == 0
    assert "<path" in svg.read_text(encoding="utf-8")
    result = run("--export", str(csv), doc)
    assert result.returncode == 0 and csv.read_text().startswith("t,x,y\n")


def test_png_is_the_window_rendered_offscreen(tmp_path, document):
    _, doc = document
    out = tmp_path / "wave.png"
    result = run("--export", str(out), "--size", "640x480", doc)
    assert result.returncode == 0, result.stderr
    image = QtGui.QImage(str(out))
    assert (image.width(), image.height()) == (640, 480)


def test_without_a_file_the_example_is_exported(tmp_path):
    out = tmp_path / "page.dxf"
    assert run("--export", str(out)).returncode == 0
    assert io.import_dxf(out) == [examples.figure_6_7()]


@pytest.mark.parametrize(
    "args,message",
    [
        (["--export", "{tmp}/x.txt"], "unknown extension '.txt'"),
        (["--export", "{tmp}/x"], "unknown extension '(none)'"),
        (["--export", "{tmp}/missing/x.dxf"], "does not exist"),
        (["--export", "{tmp}"], "unknown extension"),
        (["--export", "{tmp}/x.dxf", "{tmp}/nope.bspline.json"], "no such file"),
        (["--export", "{tmp}/x.dxf", "{tmp}/bad.bspline.json"], "bad.bspline.json"),
        (["--export", "{tmp}/x.csv", "--tolerance", "0.1"], "--tolerance applies to .dxf and .svg"),
        (["--export", "{tmp}/x.dxf", "--tolerance", "0"], "tolerance must be a positive number"),
        (["--export", "{tmp}/x.dxf", "--render", "{tmp}/y.png"], "cannot be used together"),
        (["--tolerance", "0.1"], "--tolerance needs --export"),
    ],
)
def test_bad_input_exits_2_with_a_message(tmp_path, args, message):
    (tmp_path / "bad.bspline.json").write_text("{not json")
    result = run(*[a.format(tmp=tmp_path) for a in args])
    assert result.returncode == 2
    assert message in result.stderr
    assert not any(name.startswith("x") for name in os.listdir(tmp_path))  # nothing written


def test_an_unwritable_output_exits_2(tmp_path):
    (tmp_path / "taken.svg").mkdir()  # a folder where the file should go: unwritable even for root
    result = run("--export", str(tmp_path / "taken.svg"))
    assert result.returncode == 2 and "it is a directory" in result.stderr


def test_the_parser_documents_the_formats():
    text = build_parser().format_help()
    for ext in (".dxf", ".svg", ".csv", ".png", "--tolerance"):
        assert ext in text
