"""The small pieces of rich text that the matrix-form panels share: numbers with a
typographic minus, knots written short, subscripts, index offsets, the colours
of ink and rules."""

from __future__ import annotations

from PySide6.QtGui import QColor

__all__ = ["EDGE", "INK", "MINUS", "MUTED", "RULE", "colour_hex", "index_label", "knot", "num", "sub"]

MINUS = "\u2212"
INK = "#222222"
MUTED = "#8a8a8a"
RULE = "#444444"


def num(value: float, decimals: int) -> str:
    """A fixed-width number with a typographic minus (so columns do not jump as t moves)."""
    text = f"{value:.{decimals}f}"
    if text.startswith("-"):
        text = MINUS + text[1:] if float(text) != 0.0 else text[1:]
    return text


def knot(value: float) -> str:
    """A knot value, short: ``2`` rather than ``2.0000``."""
    text = f"{value:.4f}".rstrip("0").rstrip(".")
    if text in ("-0", ""):
        text = "0"
    return text.replace("-", MINUS)


def sub(name: str, index) -> str:
    return f"<i>{name}</i><sub>{index}</sub>"


def index_label(offset: int, name: str = "i") -> str:
    """``i``, ``i-1``, ``i+2`` with the typographic minus."""
    if offset == 0:
        return name
    return f"{name}{MINUS if offset < 0 else '+'}{abs(offset)}"


def colour_hex(colour) -> str:
    if isinstance(colour, QColor):
        return colour.name()
    return QColor(colour).name()


EDGE = f"1px solid {RULE}"
