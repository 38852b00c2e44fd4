"""Reading JSON values of a document with precise messages: numbers, pairs, the text itself."""

from __future__ import annotations

import json
import math
import re
import sys

from .errors import DocumentError
from .quoting import quote, shorten

__all__ = ["describe", "number", "pair", "parse_json"]


def describe(value) -> str:
    """A short description of a JSON value for a message: ``the string "x"``, ``a list of 3 items``, ..."""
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


def number(value, where: str) -> float:
    """``value`` as a finite float, or a :class:`DocumentError` naming ``where``."""
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        raise DocumentError(f"{where} must be a number, got {describe(value)}")
    try:
        x = float(value)
    except OverflowError:
        raise DocumentError(f"{where} is too large for a floating-point number: {_integer_text(value)}") from None
    if not math.isfinite(x):
        raise DocumentError(f"{where} must be a finite number, got {shorten(repr(value))}")
    return x


def _integer_text(value: int) -> str:
    """An integer too large for a float, for a message: its first digits and how many it has (``str`` of an
    integer of more than ``sys.get_int_max_str_digits()`` digits raises, and a million digits is no message)."""
    digits = len(str(abs(value))) if value.bit_length() < 14_000 else None  # 14 000 bits: about 4200 digits
    if digits is None:
        return f"an integer of about {int(value.bit_length() * math.log10(2)) + 1} digits"
    return f"{str(value)[:20]}… ({digits} digits)"


def pair(value, where: str) -> tuple[float, float]:
    """``value`` as an ``[x, y]`` pair of finite numbers, or a :class:`DocumentError` naming ``where``."""
    if not isinstance(value, list) or len(value) != 2:
        raise DocumentError(f"{where} must be a pair [x, y], got {describe(value)}")
    return number(value[0], f"{where}[0] (x)"), number(value[1], f"{where}[1] (y)")


def _reject_constant(name: str):
    raise DocumentError(f"{name} is not a valid number in a document (numbers must be finite)")


def _unique_keys(pairs):
    """A JSON object's fields, refusing a key given twice: such a document says two things at once."""
    data = {}
    for key, value in pairs:
        if key in data:
            raise DocumentError(
                f'the field "{shorten(key)}" appears twice in one object; a document must give each field once'
            )
        data[key] = value
    return data


class _NumberError(DocumentError):
    """A number of the text that no float or int holds; its message says where it is already."""


def _integers_of(text: str):
    """``parse_int`` for :func:`json.loads`: an integer of more digits than Python converts is refused naming it,
    cut short (:func:`~bspline_editor.io.quoting.quote`: it can have a million digits), and where it is. (A
    decimal number too large for a float is read as infinity, which :func:`number` refuses naming its field.)"""
    limit = sys.get_int_max_str_digits() if hasattr(sys, "get_int_max_str_digits") else 0

    def integer(token: str) -> int:
        if limit and len(token.lstrip("-")) > limit:
            raise _NumberError(
                f"not a valid document: the number {quote(token)} {_locate(text, token)} has more than the "
                f"{limit} digits a number may have"
            )
        return int(token)

    return integer


def _locate(text: str, token: str) -> str:
    """``"at line L, column C"`` of the first place ``token`` stands in ``text``."""
    i = max(0, text.find(token))
    return f"at line {text.count(chr(10), 0, i) + 1}, column {i - (text.rfind(chr(10), 0, i) + 1) + 1}"


def parse_json(text: str):
    """The JSON value of ``text``: no NaN or Infinity, no integer of more digits than Python converts, no key
    twice in one object; problems as :class:`DocumentError`."""
    try:
        return json.loads(
            text, parse_constant=_reject_constant, object_pairs_hook=_unique_keys, parse_int=_integers_of(text)
        )
    except _NumberError:
        raise
    except DocumentError as exc:
        if "appears twice" in str(exc):
            raise
        raise DocumentError(f"{exc} {_locate_constant(text)}") from None  # NaN / Infinity: say where the token is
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


def _locate_constant(text: str) -> str:
    """``"at line L, column C"`` of the first bare NaN/Infinity token outside strings."""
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
