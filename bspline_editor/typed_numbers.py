"""The one rule for a number a person types, everywhere: the tables, the side menu's number
boxes and the files of points. A single comma stands for the decimal point when there
is no dot, so ``1,5`` and ``1.5`` are both 1.5 whatever the locale, and every digit
typed is kept. Below every other room of the program: it imports none of them."""

from __future__ import annotations

import math
import numbers

__all__ = ["number_text", "parse_number"]


def parse_number(text) -> float:
    """``text`` as a finite float; ``ValueError`` saying what is wrong.

    Takes a number (from a spin-box editor) or text with surrounding blanks; a
    single comma stands for the decimal point when there is no dot. The same
    rule reads the side menu's number boxes (:mod:`bspline_editor.app.widgets.number_box`),
    whatever the locale: ``1,5`` and ``1.5`` are both 1.5 everywhere.
    """
    if isinstance(text, bool):
        raise ValueError(f"{text!r} is not a number")
    if isinstance(text, numbers.Real):
        value = float(text)
    else:
        raw = str(text).strip()
        if not raw:
            raise ValueError("the cell is empty: type a number")
        candidate = raw.replace(",", ".") if raw.count(",") == 1 and "." not in raw else raw
        if "_" in candidate:  # Python's float() reads 1_5 as 15: not a number anyone types
            raise ValueError(f"{raw!r} is not a number")
        try:
            value = float(candidate)
        except ValueError:
            if "," in raw and "." in raw:
                raise ValueError(
                    f"{raw!r} is not a number: write it with one decimal point and no thousands separator, "
                    "e.g. 1234.5 or 1234,5"
                ) from None
            raise ValueError(f"{raw!r} is not a number") from None
    if not math.isfinite(value):
        raise ValueError(f"{value} is not a finite number")
    return value


def number_text(value: float) -> str:
    """How a number is shown for typing over: up to 12 significant digits, a dot for the decimal point."""
    return f"{float(value):.12g}"
