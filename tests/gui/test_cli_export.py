"""``bspline-editor --export OUT [--tolerance T] [FILE]`` run as the real command, in a subprocess, with no screen."""

import os
import stat
import subprocess
import sys

import ezdxf
import numpy as np
import pytest
from PySide6 import QtGui

from bspline_editor import examples, io
from bspline_editor.__main__ import build_parser

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(*args, timeout=120, config=None, **kwargs):
    """The command in a child; ``config``: its user settings folder (else the test run's, tests/conftest.py)."""
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    if config is not None:
        env["XDG_CONFIG_HOME"] = str(config)
    env["PYTHONPATH"] = ROOT + os.pathsep + env.get("PYTHONPATH", "")
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return subprocess.run(
        [sys.executable, "-m", "bspline_editor", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        cwd=ROOT,
        **kwargs,
    )


def small_disk(limit=2048):
    """For the child: no file grows past ``limit`` bytes (a full disk; writes past it fail with EFBIG)."""

    def limit_files():
        import resource
        import signal

        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, resource.getrlimit(resource.RLIMIT_FSIZE)[1]))

    return limit_files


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


def test_dxf_lines_and_arcs_with_a_tolerance(tmp_path, document):
    _, doc = document
    out = tmp_path / "wave.dxf"
    result = run("--export", str(out), "--tolerance", "0.001", doc)
    assert result.returncode == 0, result.stderr
    assert "DXF lines and arcs" in result.stdout and "measured deviation" in result.stdout
    msp = ezdxf.readfile(out).modelspace()
    assert list(msp.query("ARC")) and not list(msp.query("SPLINE LWPOLYLINE"))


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


@pytest.mark.parametrize("option", ["--render", "--export"])
def test_a_picture_of_a_file_leaves_the_users_settings_alone(tmp_path, document, option):
    """A PNG drawn from the command line neither reads the user's window layout nor adds the file to
    their recent files: the window that draws it has settings of its own."""
    _, doc = document
    config = tmp_path / "config"
    result = run(option, str(tmp_path / "out.png"), "--size", "640x480", doc, config=config)
    assert result.returncode == 0, result.stderr
    written = [p.read_text() for p in config.rglob("*") if p.is_file()]
    assert not any("recentFiles" in text or "[window]" in text for text in written), written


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
        (["--export", "{tmp}/x.csv", "--tolerance", "0.1"], "--tolerance applies to .dxf, .svg, .tex and G-code"),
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


@pytest.mark.skipif(os.name != "posix", reason="RLIMIT_FSIZE")
@pytest.mark.parametrize("name", ["wave.png", "wave.dxf", "wave.svg"])
def test_a_full_disk_keeps_the_old_file_and_exits_2(tmp_path, document, name):
    _, doc = document
    out = tmp_path / name
    old = bytes(range(256)) * 64
    out.write_bytes(old)
    result = run("--export", str(out), doc, preexec_fn=small_disk(256))
    assert out.read_bytes() == old  # byte for byte
    assert result.returncode == 2, result.stdout
    assert f"cannot export {str(out)!r}" in result.stderr and "the old file is unchanged" in result.stderr
    assert sorted(os.listdir(tmp_path)) == sorted([name, "wave.bspline.json"])  # no temporary file left


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="FIFOs")
@pytest.mark.parametrize("name", ["out.png", "out.dxf", "out.csv"])
def test_a_link_to_a_fifo_is_refused_and_untouched(tmp_path, name):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    link = tmp_path / name
    link.symlink_to(fifo)
    result = run("--export", str(link), timeout=60)
    assert result.returncode == 2
    assert f"it is a symbolic link to {fifo}, a FIFO (named pipe), not a regular file; not replaced" in result.stderr
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and link.is_symlink()
    assert sorted(os.listdir(tmp_path)) == sorted(["pipe", name])


def test_a_250_character_name_is_written(tmp_path):
    out = tmp_path / ("n" * 246 + ".dxf")
    result = run("--export", str(out))
    assert result.returncode == 0, result.stderr
    assert io.import_dxf(out) == [examples.figure_6_7()]
    assert os.listdir(tmp_path) == [out.name]


def test_the_parser_documents_the_formats():
    text = build_parser().format_help()
    for ext in (".dxf", ".svg", ".csv", ".png", "--tolerance"):
        assert ext in text
