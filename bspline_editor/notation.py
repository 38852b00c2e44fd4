"""The notation of the texts the editor shows: subscript digits (``p₃``, ``t₁₂``, ``w₀``). No Qt."""

from __future__ import annotations

__all__ = ["SUBSCRIPTS", "subscript"]

#: A ``str.translate`` table from the digits to their subscript forms.
SUBSCRIPTS = str.maketrans("0123456789", "\u2080\u2081\u2082\u2083\u2084\u2085\u2086\u2087\u2088\u2089")


def subscript(i) -> str:
    """``i`` (an integer) in subscript digits: ``subscript(12) == "₁₂"``."""
    return str(int(i)).translate(SUBSCRIPTS)
