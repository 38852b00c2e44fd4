"""The document format, ``.bspline.json``: one JSON object per drawing.

Version 1 (a plain B-spline)::

    {"format": "bspline-editor", "version": 1,
     "degree": 2, "closed": false,
     "knots": [0, 0, 0, 1, ...],
     "points": [[0.0, 0.0], [1.0, 2.2], ...]}

Version 2 adds optional fields, each written only when it has something to say:

* ``"weights"``: ``[w_0, ..., w_{n-1}]``, positive, one per point (written unless all are 1);
* ``"fit"``: ``{"points": [[x, y], ...], "parametrization": "centripetal"}``, the data
  points of the "through points" mode (the curve is still stored, so it comes
  back bit for bit);
* ``"background"``: ``{"path": "trace.png", "x": 0, "y": 0, "scale": 0.01, "opacity": 0.5}``,
  the tracing image, its path relative to the document's folder.

A drawing with none of them is written as version 1, exactly as before, so
older files and older readers keep working; both versions load. Numbers are
written with ``repr`` (what :mod:`json` does), which reads back to the same
float bit for bit. :func:`loads_drawing` refuses anything that is not a valid
document with a :class:`DocumentError` saying what is wrong and where.
"""

from __future__ import annotations

import json
import math
import os

import numpy as np

from ..core import Curve
from ..drawing import PARAMETRIZATIONS, Background, Drawing, ThroughPoints
from .errors import DocumentError
from .files import read_text, write_atomic
from .json_values import describe, number, pair, parse_json

__all__ = [
    "EXTENSION",
    "FORMAT",
    "VERSION",
    "curve_from_dict",
    "curve_to_dict",
    "drawing_from_dict",
    "drawing_to_dict",
    "dumps",
    "dumps_drawing",
    "load",
    "load_drawing",
    "loads",
    "loads_drawing",
    "save",
    "save_drawing",
]

EXTENSION = ".bspline.json"
FORMAT = "bspline-editor"
#: The newest version this program reads and writes.
VERSION = 2
_FIELDS = ("format", "version", "degree", "closed", "knots", "points")
_V2_FIELDS = ("weights", "fit", "background")


# --------------------------------------------------------------------------
# drawing -> JSON data
# --------------------------------------------------------------------------
def _finite_list(values, name: str) -> list:
    out = [float(v) for v in np.asarray(values, dtype=float).reshape(-1)]
    bad = [v for v in out if not math.isfinite(v)]
    if bad:
        raise ValueError(f"cannot save a curve with a non-finite number in {name}: {bad[0]}")
    return out


def _weights_of(curve: Curve):
    """The curve's weights unless they are all 1 (then ``None``: the file stays version 1).

    Equal weights other than 1 (the user gave every point weight 2) draw the
    polynomial curve, but they are the user's and are written, so that a saved
    and reopened document is the same document.
    """
    weights = getattr(curve, "weights", None)
    return weights if weights is not None and bool(np.any(weights != 1.0)) else None


def curve_to_dict(curve: Curve) -> dict:
    """The document object for ``curve`` (plain Python floats, lists and bools); version 2 only if it has weights."""
    return drawing_to_dict(_curve_drawing(curve))


def drawing_to_dict(drawing: Drawing, folder: str | None = None) -> dict:
    """The document object for ``drawing``; a background's path is written relative to ``folder`` when given."""
    curve = drawing.curve
    knots = _finite_list(curve.knots, "knots")
    flat = _finite_list(curve.points, "points")
    data = {
        "format": FORMAT,
        "version": 1,
        "degree": int(curve.degree),
        "closed": bool(curve.closed),
        "knots": knots,
        "points": [[flat[2 * i], flat[2 * i + 1]] for i in range(len(flat) // 2)],
    }
    weights = _weights_of(curve)
    if weights is not None:
        data["weights"] = _finite_list(weights, "weights")
    if drawing.fit is not None:
        p = _finite_list(drawing.fit.points, "fit points")
        data["fit"] = {"points": [[p[2 * i], p[2 * i + 1]] for i in range(len(p) // 2)], "parametrization": drawing.fit.parametrization}
    if drawing.background is not None:
        b = drawing.background
        path = b.path
        if folder is not None and os.path.isabs(path):
            try:
                path = os.path.relpath(path, folder)
            except ValueError:  # another drive (Windows): keep it absolute
                pass
        data["background"] = {"path": path.replace(os.sep, "/"), "x": b.x, "y": b.y, "scale": b.scale, "opacity": b.opacity}
    if any(key in data for key in _V2_FIELDS):
        data["version"] = 2
    return data


def _curve_drawing(curve) -> Drawing:
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    return Drawing(curve)


def dumps(curve: Curve) -> str:
    """The document text for ``curve``."""
    return dumps_drawing(_curve_drawing(curve))


def dumps_drawing(drawing: Drawing, folder: str | None = None) -> str:
    """The document text for ``drawing``: indented JSON, one point per line, ending in a newline."""
    data = drawing_to_dict(drawing, folder)
    lines = ["{"]
    for key in ("format", "version", "degree", "closed"):
        lines.append(f"  {json.dumps(key)}: {json.dumps(data[key], allow_nan=False)},")
    lines.append(f'  "knots": {json.dumps(data["knots"], allow_nan=False)},')
    if "weights" in data:
        lines.append(f'  "weights": {json.dumps(data["weights"], allow_nan=False)},')
    for key in ("fit", "background"):
        if key in data:
            lines.append(f"  {json.dumps(key)}: {json.dumps(data[key], allow_nan=False)},")
    lines.append('  "points": [')
    lines.append(",\n".join(f"    {json.dumps(p, allow_nan=False)}" for p in data["points"]))
    lines.append("  ]")
    lines.append("}")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------
# JSON data -> drawing
# --------------------------------------------------------------------------
def _version(data) -> int:
    if not isinstance(data, dict):
        raise DocumentError(f"the document must be a JSON object {{...}}, got {describe(data)}")
    if "format" not in data:
        raise DocumentError('missing field "format" (expected "bspline-editor"): this is not a bspline-editor document')
    if data["format"] != FORMAT:
        raise DocumentError(f'field "format" must be "{FORMAT}", got {describe(data["format"])}')
    if "version" not in data:
        raise DocumentError('missing field "version"')
    version = data["version"]
    if not isinstance(version, int) or isinstance(version, bool):
        raise DocumentError(f'field "version" must be an integer, got {describe(version)}')
    if version > VERSION:
        raise DocumentError(
            f"the document has version {version}, newer than this program reads (version {VERSION}); "
            "please update bspline-editor"
        )
    if version < 1:
        raise DocumentError(f'field "version" must be 1 or 2, got {version}')
    if version == 1:
        extra = [key for key in _V2_FIELDS if key in data]
        if extra:
            raise DocumentError(f'field "{extra[0]}" belongs to version 2 documents, but this one says version 1')
    return version


def _structure(data) -> tuple[int, bool]:
    for key in _FIELDS:
        if key not in data:
            raise DocumentError(f'missing field "{key}"')
    degree = data["degree"]
    if not isinstance(degree, int) or isinstance(degree, bool):
        raise DocumentError(f'field "degree" must be an integer, got {describe(degree)}')
    if degree < 1:
        raise DocumentError(f'field "degree" must be at least 1, got {degree}')
    closed = data["closed"]
    if not isinstance(closed, bool):
        raise DocumentError(f'field "closed" must be true or false, got {describe(closed)}')
    return degree, closed


def _points(raw, name: str) -> list:
    if not isinstance(raw, list):
        raise DocumentError(f'field "{name}" must be a list of [x, y] pairs, got {describe(raw)}')
    return [pair(p, f"{name}[{i}]") for i, p in enumerate(raw)]


def _weights(raw, n: int):
    if not isinstance(raw, list):
        raise DocumentError(f'field "weights" must be a list of numbers, got {describe(raw)}')
    if len(raw) != n:
        raise DocumentError(f'field "weights" must have one weight per point: {n} points, "weights" has {len(raw)}')
    weights = [number(v, f"weights[{i}]") for i, v in enumerate(raw)]
    for i, w in enumerate(weights):
        if not w > 0:
            raise DocumentError(f"weights[{i}] = {w!r} must be positive (a weight of 0 or less has no meaning)")
    return weights


def curve_from_dict(data) -> Curve:
    """Check a parsed document object and build its :class:`Curve`, or raise :class:`DocumentError`."""
    _version(data)
    degree, closed = _structure(data)
    knots_raw = data["knots"]
    if not isinstance(knots_raw, list):
        raise DocumentError(f'field "knots" must be a list of numbers, got {describe(knots_raw)}')
    knots = [number(v, f"knots[{i}]") for i, v in enumerate(knots_raw)]
    points = _points(data["points"], "points")
    n = len(points)
    weights = _weights(data["weights"], n) if "weights" in data else None
    if n < degree + 1:
        kind = "closed " if closed else ""
        raise DocumentError(f'too few points: a {kind}degree-{degree} curve needs at least {degree + 1}, "points" has {n}')
    expected = n + 2 * degree + 1 if closed else n + degree + 1
    if len(knots) != expected:
        kind = "a closed" if closed else "an open"
        raise DocumentError(
            f'wrong number of knots: {kind} degree-{degree} curve with {n} points needs {expected}, "knots" has {len(knots)}'
        )
    for i in range(1, len(knots)):
        if knots[i] < knots[i - 1]:
            raise DocumentError(f"knots must not decrease, but knots[{i}] = {knots[i]!r} < knots[{i - 1}] = {knots[i - 1]!r}")
    extra = {} if weights is None else {"weights": np.array(weights)}
    try:
        return Curve(np.array(points, dtype=float).reshape(n, 2), degree, np.array(knots, dtype=float), closed, **extra)
    except (ValueError, TypeError) as exc:
        raise DocumentError(f"not a valid curve: {exc}") from None


def _fit(raw) -> ThroughPoints:
    if not isinstance(raw, dict):
        raise DocumentError(f'field "fit" must be an object {{"points": ..., "parametrization": ...}}, got {describe(raw)}')
    for key in ("points", "parametrization"):
        if key not in raw:
            raise DocumentError(f'missing field "fit.{key}"')
    points = _points(raw["points"], "fit.points")
    if len(points) < 2:
        raise DocumentError(f'field "fit.points" needs at least 2 data points, has {len(points)}')
    kind = raw["parametrization"]
    if kind not in PARAMETRIZATIONS:
        raise DocumentError(f'field "fit.parametrization" must be one of {", ".join(PARAMETRIZATIONS)}, got {describe(kind)}')
    return ThroughPoints(np.array(points, dtype=float).reshape(-1, 2), kind)


def _background(raw, folder: str | None) -> Background:
    if not isinstance(raw, dict):
        raise DocumentError(f'field "background" must be an object, got {describe(raw)}')
    if "path" not in raw:
        raise DocumentError('missing field "background.path"')
    path = raw["path"]
    if not isinstance(path, str) or not path:
        raise DocumentError(f'field "background.path" must be a file name, got {describe(path)}')
    path = path.replace("/", os.sep)
    if folder is not None and not os.path.isabs(path):
        path = os.path.normpath(os.path.join(folder, path))
    values = {key: number(raw[key], f"background.{key}") for key in ("x", "y", "scale", "opacity") if key in raw}
    try:
        return Background(path, **values)
    except ValueError as exc:
        raise DocumentError(f'field "background": {exc}') from None


def drawing_from_dict(data, folder: str | None = None) -> Drawing:
    """Check a parsed document object and build its :class:`~bspline_editor.drawing.Drawing`.

    A background's relative path is taken relative to ``folder`` (the document's).
    """
    curve = curve_from_dict(data)
    fit = _fit(data["fit"]) if "fit" in data else None
    background = _background(data["background"], folder) if "background" in data else None
    return Drawing(curve, fit, background)


def loads_drawing(text: str, folder: str | None = None) -> Drawing:
    """The drawing of a document given as text, or :class:`DocumentError`."""
    if not isinstance(text, str):
        raise DocumentError(f"a document is text, got {type(text).__name__}")
    return drawing_from_dict(parse_json(text), folder)


def loads(text: str) -> Curve:
    """The curve of a document given as text, or :class:`DocumentError`."""
    return loads_drawing(text).curve


# --------------------------------------------------------------------------
# files
# --------------------------------------------------------------------------
def load_drawing(path) -> Drawing:
    """Read the document at ``path``; any problem is a :class:`DocumentError` naming the file."""
    text = read_text(path)
    try:
        return loads_drawing(text, os.path.dirname(os.path.abspath(path)))
    except DocumentError as exc:
        raise DocumentError(f"{path}: {exc}") from None


def load(path) -> Curve:
    """The curve of the document at ``path`` (see :func:`load_drawing`)."""
    return load_drawing(path).curve


def save_drawing(drawing: Drawing, path) -> None:
    """Write ``drawing`` as a document to ``path``, atomically (the old file survives any failure).

    Raises ``ValueError`` for a curve with non-finite numbers and ``OSError``
    when the folder cannot be written.
    """
    write_atomic(path, dumps_drawing(drawing, os.path.dirname(os.path.abspath(path))))


def save(curve: Curve, path) -> None:
    """Write ``curve`` as a document to ``path``, atomically."""
    save_drawing(_curve_drawing(curve), path)
