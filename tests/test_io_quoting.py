"""io.quoting: quoted file content cut short, long lists counted, any message cut to a box that fits."""

from bspline_editor.io.quoting import (
    LIST_ITEMS,
    MESSAGE_LINE_CHARS,
    MESSAGE_LINES,
    QUOTE_CHARS,
    cut_quotes,
    listing,
    quote,
    readable,
    shorten,
)


def test_a_short_quote_is_repr_and_a_long_one_is_cut_with_its_length():
    assert quote("1.0; two") == "'1.0; two'"
    long = "2.5 " * 1_000_000
    q = quote(long)
    assert q.startswith("'2.5 2.5") and "…'" in q and q.endswith(f"({len(long)} characters)")
    assert len(q) < QUOTE_CHARS + 30


def test_a_list_names_a_few_and_counts_the_rest():
    assert listing(["a", "b"]) == "a, b"
    assert listing([f"1 KIND{i}" for i in range(3000)]) == "1 KIND0, 1 KIND1, 1 KIND2, 1 KIND3, 1 KIND4, and 2995 more"
    assert listing(range(LIST_ITEMS)) == "0, 1, 2, 3, 4"


def test_shorten_keeps_short_text_and_cuts_long_text_to_the_limit():
    assert shorten("abc", 5) == "abc"
    assert shorten("x" * 100, 10) == "x" * 9 + "…"


def test_a_readable_message_has_few_short_lines():
    assert readable("f.txt, line 3: 'x' is not a number") == "f.txt, line 3: 'x' is not a number"
    many = readable("\n".join(f"line {i}" for i in range(1000)))
    assert len(many.splitlines()) == MESSAGE_LINES and many.endswith("… and 989 more lines")
    huge = readable("f.txt, line 4: expected two numbers x, y, got " + repr("1.0, " * 1_000_000))
    assert len(huge) <= MESSAGE_LINE_CHARS and "line 4" in huge
    assert "'1.0, 1.0," in huge and "…'" in huge  # the quoted line, cut, its closing mark kept
    kinds = readable("f.dxf: no SPLINE entity (it holds " + ", ".join(f"1 K{i}" for i in range(500)) + ")")
    assert kinds == "f.dxf: no SPLINE entity (it holds 1 K0, 1 K1, 1 K2, 1 K3, 1 K4, and 495 more)"
    assert all(len(line) <= MESSAGE_LINE_CHARS for line in readable(("y" * 10_000 + "\n") * 5).splitlines())


def test_cut_quotes_cuts_each_long_quoted_piece_and_keeps_the_words_around():
    assert cut_quotes('Invalid group code "abc" at line 3') == 'Invalid group code "abc" at line 3'
    line = "7" * 10 + "x" * 1_000_000
    cut = cut_quotes(f'Invalid group code "{line}\n" at line 1773.')
    assert cut == f'Invalid group code "{line[: QUOTE_CHARS - 1]}…" ({len(line)} characters) at line 1773.'
    plain = cut_quotes("z" * 10_000 + " at line 5")
    assert len(plain) <= 4 * QUOTE_CHARS and plain.endswith(" at line 5") and "…" in plain
