"""DXF: a curve as one SPLINE entity (exact) or one LWPOLYLINE (within a tolerance), and SPLINEs read back.

Written and read with ``ezdxf``. The SPLINE entity (DXF Reference, AutoCAD 2012+,
"SPLINE (DXF)") stores group codes 70 flags (1 closed, 2 periodic, 4 rational),
71 degree, 72/73/74 the numbers of knots, control points and fit points,
42 the knot tolerance, 40 knots, 41 weights, 10/20/30 control points and
11/21/31 fit points. The curve is a NURBS curve in the sense of Piegl & Tiller,
*The NURBS Book*, 2nd ed., eq. 4.1: ``n`` control points, ``n + d + 1`` knots, its
domain ``[t_d, t_n]``.

**What is written.** :func:`export_dxf` writes the degree, knots, control points
and (for a rational curve) weights of the *clamped* form of the curve
(:func:`bspline_editor.core.clamping.clamped`), with flag 1 (closed) when the curve
is closed and 4 (rational) when its weights are not all equal, never 2
(periodic). An open curve with clamped knots (every curve the editor makes unless
its knots were typed) is written as it is, bit for bit; a closed curve becomes the
open clamped curve whose first and last control points are its seam point, on the
same domain, exact to rounding (knot insertion, convex combinations only). Any
curve that is not clamped also gets the knots and end points that its clamped
form leaves out, as the entity's XDATA (:mod:`.dxf_knots`).

Why not the unrolled periodic vector with flag 2? ``ezdxf`` evaluates a spline's
parameters right, but its flattening and its path conversion (what its drawing
add-on and the tools built on it draw) walk the whole knot vector, so an unclamped
spline is drawn with extra arcs outside its domain. FreeCAD's importers hand the
knots to OpenCASCADE as a non-periodic curve (the Python one always, the C++ one
unless the flags are exactly 2), and FreeCAD's writer too sets flag 1 for a curve
whose ends meet, 2 only for OCC's own periodic form. A clamped spline is the form
every reader evaluates alike. Read back, it is closed again (below).

The knot tolerance (42) is written as ``10^(e - 16)`` for knots up to ``10^(e+1)``
in magnitude: about the spacing of doubles there, so a reader that compares or
rounds knots to it (``ezdxf`` rounds them to that many decimals) keeps them. Numbers
are written in the shortest form that reads back as the same double (Python's
``repr``), so they read back exactly. Drawing units
are left unset (``$INSUNITS`` 0): coordinates are the curve's own.

**What is read.** :func:`import_dxf` takes every SPLINE of the model space. Control
points, knots and weights are taken exactly (no knots: clamped uniform ones; the
ObjectARX periodic form with ``n + 1`` knots and flag 2 becomes a closed curve). A
clamped spline with flag 1 (closed) whose ends meet becomes the smoothest closed
curve whose clamped form it is
(:func:`bspline_editor.core.clamping.closed_from_clamped`); a closed outline with a
corner where its ends meet gets a ``d``-fold knot there. A curve this module wrote
comes back as itself, its own points, knots and weights bit for bit, from its XDATA
when that still fits the spline (:func:`.dxf_knots.curve_back`). A
spline given only by fit points is interpolated by
:func:`bspline_editor.core.fitting.interpolation` (chordal parameters, closed when
flag 1 is set); its end tangents are not used.
"""

from __future__ import annotations

import io as _io
import math
import os
from pathlib import Path

import numpy as np

from ..core import Curve, clamped_uniform_knots
from ..core.approximation import polyline_within
from ..core.clamping import clamped
from ..core.fitting import interpolation
from ..core.periodic import period_knots
from .dxf_knots import curve_back, write_outer_knots
from .errors import DocumentError
from .export_result import ExportResult
from .files import write_atomic

__all__ = ["MAX_DXF_BYTES", "export_dxf", "import_dxf", "knot_tolerance"]

#: No DXF file larger than this is read (CAD files are larger than documents).
MAX_DXF_BYTES = 64 * 1024 * 1024

CLOSED, PERIODIC, RATIONAL = 1, 2, 4
_BINARY_SENTINEL = b"AutoCAD Binary DXF"


def _ezdxf():
    import ezdxf

    return ezdxf


def knot_tolerance(knots) -> float:
    """``10^(e - 16)`` with ``10^e <= max(1, max |knot|) < 10^(e+1)``: the knots' resolution in doubles."""
    top = max(1.0, float(np.max(np.abs(knots))))
    return 10.0 ** (math.floor(math.log10(top)) - 16)


def _check_curve(curve) -> Curve:
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    return curve


def _new_document():
    doc = _ezdxf().new("R2000", units=0)  # SPLINE needs R2000 (AC1015); units: none, the curve's own
    return doc, doc.modelspace()


def _write(doc, path) -> None:
    stream = _io.StringIO()
    doc.write(stream)
    write_atomic(path, stream.getvalue().encode(doc.output_encoding))


def export_dxf(curve: Curve, path, polyline_tolerance=None) -> ExportResult:
    """Write ``curve`` to the DXF file ``path``, atomically; returns what was written.

    Without ``polyline_tolerance``: one SPLINE entity, the curve itself (see the
    module's docstring). With it: one LWPOLYLINE (closed for a closed curve) whose
    vertices lie on the curve and whose largest distance from it, measured by
    :func:`bspline_editor.core.approximation.polyline_within`, is at most the
    tolerance; the result's ``max_deviation`` is that measurement. ``ValueError``
    for a bad tolerance, ``OSError`` when the file cannot be written.
    """
    curve = _check_curve(curve)
    doc, msp = _new_document()
    path = os.fspath(path)
    if polyline_tolerance is None:
        c = clamped(curve)
        spline = msp.add_spline()
        spline.dxf.degree = c.degree
        spline.dxf.flags = (CLOSED if curve.closed else 0) | (RATIONAL if curve.rational else 0)
        spline.dxf.knot_tolerance = knot_tolerance(c.knots)
        spline.control_points = np.column_stack([c.points, np.zeros(c.n)]).tolist()
        spline.knots = c.knots.tolist()
        if curve.rational:
            spline.weights = c.weights.tolist()
        write_outer_knots(doc, spline, curve)
        _write(doc, path)
        return ExportResult(path, "DXF spline", True, 0.0, None, c.n, f"control points, degree {c.degree}")
    approx = polyline_within(curve, polyline_tolerance)
    msp.add_lwpolyline(approx.points.tolist(), format="xy", close=curve.closed)
    _write(doc, path)
    return ExportResult(
        path, "DXF polyline", False, approx.max_deviation, approx.tolerance, len(approx.points), "vertices"
    )


# -- reading ------------------------------------------------------------------------------


def _check_file(path) -> str:
    """The file's name, after refusing a missing, oversized, empty or truncated file."""
    p = Path(path)
    name = str(p)
    try:
        if not p.exists():
            raise DocumentError(f"{name}: no such file")
        if not p.is_file():
            raise DocumentError(f"{name}: not a file")
        size = p.stat().st_size
        if size > MAX_DXF_BYTES:
            raise DocumentError(
                f"{name}: the file is {size / 1e6:.1f} MB, larger than the {MAX_DXF_BYTES // (1024 * 1024)} MB "
                "a DXF file may have here"
            )
        with open(p, "rb") as f:
            head = f.read(64)
            f.seek(max(0, size - 256))
            tail = f.read()
    except DocumentError:
        raise
    except OSError as exc:
        raise DocumentError(f"{name}: cannot read the file: {exc.strerror or exc}") from None
    if not head.strip():
        raise DocumentError(f"{name}: the file is empty")
    if not head.startswith(_BINARY_SENTINEL):
        blank = b" \t\r\x00\x1a"  # some writers pad the end with NULs or a DOS end-of-file byte
        lines = [line.strip(blank) for line in tail.split(b"\n") if line.strip(blank)]
        if lines[-2:] != [b"0", b"EOF"]:
            raise DocumentError(
                f"{name}: not a complete DXF file: it does not end with the end-of-file marker "
                "(group 0 'EOF'); it may be truncated, or not DXF at all"
            )
    return name


def _read_document(path):
    name = _check_file(path)
    ezdxf = _ezdxf()
    try:
        return name, ezdxf.readfile(path)
    except ezdxf.DXFError as exc:
        raise DocumentError(f"{name}: not a valid DXF file: {exc}") from None
    except OSError as exc:
        raise DocumentError(f"{name}: cannot read the file: {exc.strerror or exc}") from None
    except Exception as exc:  # a third-party parser on any input: whatever it raises is a bad file
        raise DocumentError(f"{name}: not a readable DXF file ({type(exc).__name__}: {exc})") from None


def _planar(name: str, label: str, xyz: np.ndarray, what: str) -> np.ndarray:
    """The ``(m, 2)`` xy coordinates of points that lie in one plane ``z = const``; else ``DocumentError``."""
    if not np.all(np.isfinite(xyz)):
        raise DocumentError(f"{name}: {label}: its {what} are not all finite numbers")
    z = xyz[:, 2]
    extent = float(np.ptp(xyz[:, :2], axis=0).max()) if len(xyz) > 1 else 0.0
    if np.ptp(z) > 1e-9 * max(extent, 1.0):
        raise DocumentError(
            f"{name}: {label} is not a curve in the xy plane: its {what} have z from {z.min():.6g} to {z.max():.6g}"
        )
    return np.ascontiguousarray(xyz[:, :2])


def _from_control_points(name, label, spline, d: int) -> Curve:
    points = _planar(name, label, np.asarray(spline.control_points, dtype=float).reshape(-1, 3), "control points")
    n = len(points)
    knots = np.asarray(spline.knots, dtype=float)
    weights = np.asarray(spline.weights, dtype=float)
    if weights.size and weights.size != n:
        raise DocumentError(f"{name}: {label} has {weights.size} weights for {n} control points")
    w = weights if weights.size else None
    flags = int(spline.dxf.flags)
    if n < d + 1:
        raise DocumentError(f"{name}: {label} has {n} control points, fewer than degree {d} + 1")
    if knots.size == 0:
        return Curve(points, d, clamped_uniform_knots(n, d), weights=w)
    if knots.size == n + 1 and flags & PERIODIC:
        return Curve(points, d, period_knots(knots, d), closed=True, weights=w)
    if knots.size != n + d + 1:
        raise DocumentError(
            f"{name}: {label} has {knots.size} knots, but {n} control points of degree {d} need n + d + 1 = {n + d + 1}"
        )
    # clamped, as we write it: the curve's own knots again from the XDATA, or closed again if the seam is smooth
    return curve_back(Curve(points, d, knots, weights=w), spline, bool(flags & CLOSED))


def _from_fit_points(name, label, spline, d: int) -> Curve:
    points = _planar(name, label, np.asarray(spline.fit_points, dtype=float).reshape(-1, 3), "fit points")
    closed = bool(int(spline.dxf.flags) & CLOSED)
    if closed and len(points) > 1 and np.array_equal(points[0], points[-1]):
        points = points[:-1]
    if len(points) < 2:
        raise DocumentError(f"{name}: {label} has {len(points)} fit point(s); a curve needs at least 2")
    degree = min(d, len(points) - 1)
    return interpolation(points, degree, "chordal", closed=closed).curve


def _spline_curve(name: str, index: int, spline) -> Curve:
    handle = spline.dxf.get("handle", "?")
    label = f"SPLINE {index + 1} (handle {handle})"
    d = int(spline.dxf.get("degree", 3))
    if d < 1:
        raise DocumentError(f"{name}: {label} has degree {d}; a curve needs degree 1 or more")
    try:
        if len(spline.control_points):
            return _from_control_points(name, label, spline, d)
        if len(spline.fit_points):
            return _from_fit_points(name, label, spline, d)
    except ValueError as exc:
        if isinstance(exc, DocumentError):
            raise
        raise DocumentError(f"{name}: {label}: {exc}") from None
    raise DocumentError(f"{name}: {label} has neither control points nor fit points")


def import_dxf(path) -> list[Curve]:
    """Every SPLINE of the model space of the DXF file ``path`` as a :class:`Curve`, in file order.

    Refused with a :class:`DocumentError` naming the problem: a missing or
    unreadable file, one over :data:`MAX_DXF_BYTES`, one that is not DXF or is
    truncated, no SPLINE in the model space, or a spline that is not a valid
    planar curve (wrong numbers of knots or weights, decreasing knots, weights
    not positive, points not in one plane ``z = const``).
    """
    name, doc = _read_document(path)
    msp = doc.modelspace()
    splines = list(msp.query("SPLINE"))
    if not splines:
        found: dict[str, int] = {}
        for entity in msp:
            found[entity.dxftype()] = found.get(entity.dxftype(), 0) + 1
        what = ", ".join(f"{count} {kind}" for kind, count in sorted(found.items())) or "nothing"
        raise DocumentError(f"{name}: no SPLINE entity in the model space (it holds {what})")
    return [_spline_curve(name, i, s) for i, s in enumerate(splines)]
