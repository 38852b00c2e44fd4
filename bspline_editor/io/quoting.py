"""Readable error messages about files of any size: quoted content cut short, long lists counted.

A message that quotes a line of a file must stay a message: a 5 MB line, or a
list of every entity kind a file holds, would make a message box that takes
seconds to lay out and does not fit the screen. Readers build their messages
with :func:`quote` (a piece of the file, at most :data:`QUOTE_CHARS` characters,
cut with ``…``) and :func:`listing` (at most :data:`LIST_ITEMS` items, then
``and N more``); the window passes every message through :func:`readable`
before it shows it, a last guard on the length of a line and the number of
lines, whatever built the message.
"""

from __future__ import annotations

import re

__all__ = ["LIST_ITEMS", "MESSAGE_LINES", "MESSAGE_LINE_CHARS", "QUOTE_CHARS", "cut_quotes", "listing", "quote", "readable", "shorten"]

#: The most characters of a file's content a message quotes.
QUOTE_CHARS = 80
#: The most items a message lists; the rest are counted.
LIST_ITEMS = 5
#: The most lines, and characters in a line, of a message shown to the user.
MESSAGE_LINES = 12
MESSAGE_LINE_CHARS = 200

ELLIPSIS = "…"


def shorten(text: str, limit: int = QUOTE_CHARS) -> str:
    """``text`` if it has at most ``limit`` characters, else its start and ``…`` (``limit`` characters in all)."""
    text = str(text)
    if len(text) <= limit:
        return text
    return text[: max(0, limit - 1)].rstrip() + ELLIPSIS


def quote(text: str, limit: int = QUOTE_CHARS) -> str:
    """``text`` (a line or a field of a file) quoted for a message, as ``repr`` quotes it, cut to about ``limit``
    characters: ``'1.0, oops, 2.0, …'`` (the quote marks stay, so the reader sees where the quoted part ends)."""
    text = str(text)
    if len(text) <= limit:
        return repr(text)
    cut = text[: max(1, limit - 1)]
    return repr(cut)[:-1] + ELLIPSIS + repr(cut)[-1] + f" ({len(text)} characters)"


#: A piece of a text in double or single quotes (another library's message quoting a file's line).
_QUOTED = re.compile(r"([\"'])(.*?)\1", re.S)


def cut_quotes(text: str, limit: int = QUOTE_CHARS) -> str:
    """``text`` (another library's message) with each quoted piece longer than ``limit`` cut as :func:`quote`
    cuts it (``"abc…" (N characters)``), the words around it kept: ``Invalid group code "xxx…" (1000000
    characters) at line 1773``. What is still longer than ``4 * limit`` keeps its start and its end, where
    such messages say where (``… at line 1773``)."""
    text = str(text)
    if len(text) <= limit:
        return text

    def cut(match: re.Match) -> str:
        mark, inner = match.group(1), match.group(2).rstrip("\r\n")  # a quoted line without its line end
        if len(inner) <= limit:
            return match.group(0)
        return f"{mark}{inner[: limit - 1].rstrip()}{ELLIPSIS}{mark} ({len(inner)} characters)"

    text = _QUOTED.sub(cut, text)
    whole = 4 * limit
    if len(text) > whole:
        text = text[: whole - limit].rstrip() + f" {ELLIPSIS} " + text[-(limit - 3) :].lstrip()
    return text


def listing(items, limit: int = LIST_ITEMS, separator: str = ", ") -> str:
    """The first ``limit`` of ``items`` (strings) joined by ``separator``, then ``and N more`` for the rest."""
    items = [str(item) for item in items]
    if len(items) <= limit:
        return separator.join(items)
    return separator.join(items[:limit]) + f"{separator}and {len(items) - limit} more"


#: A quoted piece longer than a quote may be: its quote mark, the first characters, the rest up to the closing mark.
_LONG_QUOTE = re.compile(r"(['\"])([^'\"\n]{%d})[^'\"\n]+(\1?)" % (QUOTE_CHARS - 1))


def _condensed(line: str, limit: int) -> str:
    """A line longer than ``limit``: each quoted piece in it cut to :data:`QUOTE_CHARS`, a long list in it
    (``a, b, c, …``) cut to its first items and a count of the rest (the closing marks of its last item kept);
    then cut to ``limit`` characters."""
    line = _LONG_QUOTE.sub(lambda m: m.group(1) + m.group(2) + ELLIPSIS + m.group(3), line)
    if len(line) <= limit:
        return line
    parts = line.split(", ")
    if len(parts) > 2 * LIST_ITEMS:
        last = parts[-1]
        closing = last[len(last.rstrip(")]}'\"")) :]
        line = ", ".join(parts[:LIST_ITEMS]) + f", and {len(parts) - LIST_ITEMS} more{closing}"
    return shorten(line, limit)


def readable(message: str, lines: int = MESSAGE_LINES, line_chars: int = MESSAGE_LINE_CHARS) -> str:
    """``message`` as a message box shows it: at most ``lines`` lines (then ``… and N more lines``), each at most
    ``line_chars`` characters: a longer line that holds a long list (``a, b, c, …``) keeps its first
    :data:`LIST_ITEMS` items and counts the rest, and any longer line is cut with ``…``. Short messages come
    back as they are."""
    message = str(message)
    if len(message) <= line_chars and "\n" not in message:
        return message
    parts = message.splitlines() or [""]
    kept = [part if len(part) <= line_chars else _condensed(part, line_chars) for part in parts[:lines]]
    if len(parts) > lines:
        kept[-1] = f"{ELLIPSIS} and {len(parts) - lines + 1} more lines"
    return "\n".join(kept)
