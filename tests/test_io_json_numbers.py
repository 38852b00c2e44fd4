"""io/json_values.py: a document with a number of a hundred thousand digits is refused with a short message
that names the file, where the number is, and how long it is."""

import pytest

from bspline_editor import examples, io
from bspline_editor.io.json_values import number


def test_a_document_with_a_100000_digit_integer_names_where_it_is(tmp_path):
    text = io.dumps(examples.figure_6_7())
    first = text.index("[", text.index('"knots"')) + 1
    end = first + len(text[first:].split(",", 1)[0])
    digits = "7" * 100_000
    path = tmp_path / "huge.json"
    path.write_text(text[:first] + digits + text[end:])
    with pytest.raises(io.DocumentError) as caught:
        io.load(path)
    message = str(caught.value)
    line = text.count("\n", 0, first) + 1
    column = first - (text.rfind("\n", 0, first) + 1) + 1
    assert len(message) < 300, message[:300]
    assert message.startswith(f"{path}: not a valid document: the number '7777")
    assert f"({len(digits)} characters) at line {line}, column {column}" in message


def test_an_integer_too_large_for_a_float_is_named_short():
    with pytest.raises(io.DocumentError, match=r"^knots\[2\] is too large for a floating-point number: 10{19}… \(401 digits\)$"):
        number(10**400, "knots[2]")
    with pytest.raises(io.DocumentError, match=r"^knots\[2\] is too large .*: an integer of about 5001 digits$"):
        number(10**5000, "knots[2]")  # str() of it would raise: more digits than Python converts


def test_a_megabyte_key_given_twice_is_named_short():
    key = "k" * 1_000_000
    with pytest.raises(io.DocumentError) as caught:
        io.loads(f'{{"{key}": 1, "{key}": 2}}')
    message = str(caught.value)
    assert len(message) < 200 and message.startswith('the field "kkkk') and "…\" appears twice" in message
