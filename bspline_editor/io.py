"""Documents on disk: the ``.bspline.json`` format, atomic saving, CSV export.

A document is one JSON object::

    {"format": "bspline-editor", "version": 1,
     "degree": 2, "closed": false,
     "knots": [0, 0, 0, 1, ...],
     "points": [[0.0, 0.0], [1.0, 2.2], ...]}

Numbers are written with ``repr`` (what :mod:`json` does), which reads back to
the same float bit for bit. :func:`load` refuses anything that is not a valid
document with a :class:`DocumentError` saying what is wrong and where.
:func:`save` and :func:`export_points_csv` write a temporary file in the target's
folder, flush it to disk and then rename it over the target, so a crash never
leaves a half-written file: the old one stays until the new one is complete.
"""

from __future__ import annotations

import io as _io
import json
import math
import os
import tempfile
from pathlib import Path

import numpy as np

from .core import Curve, sample_parameters  # sample_parameters: re-exported, public here too

__all__ = [
    "DocumentError",
    "EXTENSION",
    "FORMAT",
    "VERSION",
    "MAX_BYTES",
    "dumps",
    "loads",
    "save",
    "load",
    "export_points_csv",
    "sample_parameters",
    "curve_to_dict",
    "curve_from_dict",
]

EXTENSION = ".bspline.json"
FORMAT = "bspline-editor"
VERSION = 1
MAX_BYTES = 10 * 1024 * 1024
_FIELDS = ("format", "version", "degree", "closed", "knots", "points")


class DocumentError(ValueError):
    """A file that is not a valid bspline-editor document; the message says what and where."""


# --------------------------------------------------------------------------
# curve <-> JSON data
# --------------------------------------------------------------------------
def curve_to_dict(curve: Curve) -> dict:
    """The document object for ``curve`` (plain Python floats, lists and bools)."""
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    knots = [float(x) for x in curve.knots]
    points = [[float(x), float(y)] for x, y in curve.points]
    for name, values in (("knots", knots), ("points", [v for p in points for v in p])):
        bad = [v for v in values if not math.isfinite(v)]
        if bad:
            raise ValueError(f"cannot save a curve with a non-finite number in {name}: {bad[0]}")
    return {
        "format": FORMAT,
        "version": VERSION,
        "degree": int(curve.degree),
        "closed": bool(curve.closed),
        "knots": knots,
        "points": points,
    }


def dumps(curve: Curve) -> str:
    """The document text for ``curve``: indented JSON, one point per line, ending in a newline."""
    data = curve_to_dict(curve)
    head = {k: data[k] for k in ("format", "version", "degree", "closed")}
    lines = ["{"]
    for key, value in head.items():
        lines.append(f"  {json.dumps(key)}: {json.dumps(value, allow_nan=False)},")
    lines.append(f'  "knots": {json.dumps(data["knots"], allow_nan=False)},')
    lines.append('  "points": [')
    pts = [f"    {json.dumps(p, allow_nan=False)}" for p in data["points"]]
    lines.append(",\n".join(pts))
    lines.append("  ]")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _reject_constant(name: str):
    raise DocumentError(f"{name} is not a valid number in a document (numbers must be finite)")


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _number(value, where: str) -> float:
    if not _is_number(value):
        raise DocumentError(f"{where} must be a number, got {_describe(value)}")
    try:
        x = float(value)
    except OverflowError:
        raise DocumentError(f"{where} is too large for a floating-point number: {str(value)[:20]}...") from None
    if not math.isfinite(x):
        raise DocumentError(f"{where} must be a finite number, got {value!r}")
    return x


def _describe(value) -> str:
    if isinstance(value, bool):
        return f"the boolean {json.dumps(value)}"
    if value is None:
        return "null"
    if isinstance(value, str):
        text = value if len(value) <= 40 else value[:37] + "..."
        return f"the string {json.dumps(text)}"
    if isinstance(value, list):
        return f"a list of {len(value)} items"
    if isinstance(value, dict):
        return "an object"
    return repr(value)


def curve_from_dict(data) -> Curve:
    """Check a parsed document object and build its :class:`Curve`, or raise :class:`DocumentError`."""
    if not isinstance(data, dict):
        raise DocumentError(f"the document must be a JSON object {{...}}, got {_describe(data)}")
    if "format" not in data:
        raise DocumentError('missing field "format" (expected "bspline-editor"): this is not a bspline-editor document')
    if data["format"] != FORMAT:
        raise DocumentError(f'field "format" must be "{FORMAT}", got {_describe(data["format"])}')
    if "version" not in data:
        raise DocumentError('missing field "version"')
    version = data["version"]
    if not isinstance(version, int) or isinstance(version, bool):
        raise DocumentError(f'field "version" must be an integer, got {_describe(version)}')
    if version > VERSION:
        raise DocumentError(
            f"the document has version {version}, newer than this program reads (version {VERSION}); "
            "please update bspline-editor"
        )
    if version < 1:
        raise DocumentError(f'field "version" must be 1, got {version}')
    for key in _FIELDS:
        if key not in data:
            raise DocumentError(f'missing field "{key}"')
    degree = data["degree"]
    if not isinstance(degree, int) or isinstance(degree, bool):
        raise DocumentError(f'field "degree" must be an integer, got {_describe(degree)}')
    if degree < 1:
        raise DocumentError(f'field "degree" must be at least 1, got {degree}')
    closed = data["closed"]
    if not isinstance(closed, bool):
        raise DocumentError(f'field "closed" must be true or false, got {_describe(closed)}')

    knots_raw = data["knots"]
    if not isinstance(knots_raw, list):
        raise DocumentError(f'field "knots" must be a list of numbers, got {_describe(knots_raw)}')
    knots = [_number(v, f"knots[{i}]") for i, v in enumerate(knots_raw)]
    points_raw = data["points"]
    if not isinstance(points_raw, list):
        raise DocumentError(f'field "points" must be a list of [x, y] pairs, got {_describe(points_raw)}')
    points = []
    for i, p in enumerate(points_raw):
        if not isinstance(p, list) or len(p) != 2:
            raise DocumentError(f"points[{i}] must be a pair [x, y], got {_describe(p)}")
        points.append((_number(p[0], f"points[{i}][0] (x)"), _number(p[1], f"points[{i}][1] (y)")))

    n = len(points)
    if n < degree + 1:
        kind = "closed " if closed else ""
        raise DocumentError(
            f'too few points: a {kind}degree-{degree} curve needs at least {degree + 1}, "points" has {n}'
        )
    expected = n + 2 * degree + 1 if closed else n + degree + 1
    if len(knots) != expected:
        kind = "closed" if closed else "open"
        raise DocumentError(
            f'wrong number of knots: an {kind} degree-{degree} curve with {n} points needs {expected}, '
            f'"knots" has {len(knots)}'
        )
    for i in range(1, len(knots)):
        if knots[i] < knots[i - 1]:
            raise DocumentError(f"knots must not decrease, but knots[{i}] = {knots[i]!r} < knots[{i - 1}] = {knots[i - 1]!r}")
    try:
        return Curve(np.array(points, dtype=float).reshape(n, 2), degree, np.array(knots, dtype=float), closed)
    except ValueError as exc:
        raise DocumentError(f"not a valid curve: {exc}") from None


def loads(text: str) -> Curve:
    """The curve of a document given as text, or :class:`DocumentError`."""
    if not isinstance(text, str):
        raise DocumentError(f"a document is text, got {type(text).__name__}")
    try:
        data = json.loads(text, parse_constant=_reject_constant)
    except DocumentError as exc:  # NaN / Infinity: say where the token is
        raise DocumentError(f"{exc} {_locate_constant(text)}") from None
    except json.JSONDecodeError as exc:
        if exc.pos >= len(text.rstrip()):
            raise DocumentError(
                f"the text ends too early at line {exc.lineno}, column {exc.colno} (truncated file?): {exc.msg}"
            ) from None
        raise DocumentError(f"not valid JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}") from None
    except RecursionError:
        raise DocumentError("not a document: the JSON is nested too deeply") from None
    except ValueError as exc:  # e.g. an integer with more digits than Python converts
        raise DocumentError(f"not a valid document: {exc}") from None
    return curve_from_dict(data)


def _locate_constant(text: str) -> str:
    """``"at line L, column C"`` of the first bare NaN/Infinity token outside strings."""
    import re

    in_string = False
    i = 0
    pattern = re.compile(r"-?(NaN|Infinity)")
    while i < len(text):
        ch = text[i]
        if in_string:
            if ch == "\\":
                i += 2
                continue
            if ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        else:
            m = pattern.match(text, i)
            if m:
                line = text.count("\n", 0, i) + 1
                col = i - (text.rfind("\n", 0, i) + 1) + 1
                return f"(at line {line}, column {col})"
        i += 1
    return ""


# --------------------------------------------------------------------------
# files
# --------------------------------------------------------------------------
def load(path) -> Curve:
    """Read the document at ``path``; any problem is a :class:`DocumentError` naming the file."""
    path = Path(path)
    name = str(path)
    try:
        if not path.exists():
            raise DocumentError(f"{name}: no such file")
        if not path.is_file():
            raise DocumentError(f"{name}: not a file")
        size = path.stat().st_size
        if size > MAX_BYTES:
            raise DocumentError(
                f"{name}: the file is {size / 1e6:.1f} MB, larger than the {MAX_BYTES // (1024 * 1024)} MB "
                "a document may have"
            )
        with open(path, "rb") as f:
            raw = f.read(MAX_BYTES + 1)
    except DocumentError:
        raise
    except OSError as exc:
        raise DocumentError(f"{name}: cannot read the file: {exc.strerror or exc}") from None
    if len(raw) > MAX_BYTES:
        raise DocumentError(f"{name}: the file is larger than the {MAX_BYTES // (1024 * 1024)} MB a document may have")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise DocumentError(f"{name}: not UTF-8 text (bad byte at offset {exc.start})") from None
    if not text.strip():
        raise DocumentError(f"{name}: the file is empty")
    try:
        return loads(text)
    except DocumentError as exc:
        raise DocumentError(f"{name}: {exc}") from None


def _new_file_mode(path: Path) -> int:
    """The permissions the file should end with: the old file's, else ``0o666`` less the umask."""
    try:
        return path.stat().st_mode & 0o777
    except OSError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


def _write_atomic(path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder and ``os.replace``.

    The temporary file is flushed and ``fsync``-ed before the rename, and removed
    if anything fails, so ``path`` is always either the old or the new file.
    """
    path = Path(os.path.realpath(path))  # through a symbolic link: replace the file it points to
    folder = path.parent
    mode = _new_file_mode(path)
    tmp = None
    try:
        with tempfile.NamedTemporaryFile(
            "w", encoding="utf-8", newline="\n", dir=folder, prefix=f".{path.name}.", suffix=".tmp", delete=False
        ) as f:
            tmp = f.name
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        try:
            os.chmod(tmp, mode)
        except OSError:  # pragma: no cover - e.g. a file system without permissions
            pass
        os.replace(tmp, path)
        tmp = None
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass


def save(curve: Curve, path) -> None:
    """Write ``curve`` as a document to ``path``, atomically (the old file survives any failure).

    Raises ``ValueError`` for a curve with non-finite numbers and ``OSError``
    when the folder cannot be written.
    """
    _write_atomic(path, dumps(curve))


def export_points_csv(curve: Curve, path, samples_per_span: int = 32) -> None:
    """Write sampled curve points as CSV (header ``t,x,y``), atomically.

    ``samples_per_span`` parameters per non-empty span of the domain, evenly
    spaced, the span's left end included and the domain's right end added once.
    Numbers are written with ``repr``, so they read back exactly.
    """
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    if isinstance(samples_per_span, bool) or not isinstance(samples_per_span, int) or samples_per_span < 1:
        raise ValueError(f"samples_per_span must be an integer >= 1, got {samples_per_span!r}")
    t = sample_parameters(curve, samples_per_span)
    xy = curve.evaluate(t)
    out = _io.StringIO()
    out.write("t,x,y\n")
    for ti, (x, y) in zip(t.tolist(), xy.tolist()):
        out.write(f"{ti!r},{x!r},{y!r}\n")
    _write_atomic(path, out.getvalue())
