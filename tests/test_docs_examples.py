"""The documentation cannot drift: every Python example in README.md and docs/*.md runs and
prints what the text says, and every link between the pages and to the pictures resolves.

The convention: a ```python block is a doctest (``>>>`` lines, each followed by the output
it prints). Blocks that are not meant to run use another fence (```sh, ```json, ```text).
"""

from __future__ import annotations

import doctest
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]

FENCE = re.compile(r"^```(\S*)\s*$")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")


def _blocks(page: Path):
    """``(language, first line number, text)`` of every fenced block of ``page``."""
    blocks, language, start, lines = [], None, 0, []
    for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
        match = FENCE.match(line)
        if language is None:
            if match:
                language, start, lines = match.group(1), number + 1, []
        elif line.strip() == "```":
            blocks.append((language, start, "\n".join(lines) + "\n"))
            language = None
        else:
            lines.append(line)
    assert language is None, f"{page.name}: the block opened before line {start} is never closed"
    return blocks


def _prose(page: Path, code: bool = False) -> str:
    """The page's text outside its fenced blocks, and without its inline code unless ``code``."""
    text, inside = [], False
    for line in page.read_text(encoding="utf-8").splitlines():
        if FENCE.match(line) or (inside and line.strip() == "```"):
            inside = not inside
            continue
        if not inside:
            text.append(line if code else re.sub(r"`[^`]*`", "", line))
    return "\n".join(text)


def _slug(heading: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces as hyphens."""
    text = re.sub(r"[`*]", "", heading.strip()).lower()
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def _anchors(page: Path) -> set[str]:
    return {_slug(m.group(1)) for m in re.finditer(r"^#+ (.+)$", _prose(page, code=True), re.M)}


def test_anchors_are_githubs():
    assert _slug("Files: `bspline_editor.io`") == "files-bspline_editorio"
    assert _slug("Exact numbers: the table, snapping and a tracing image") == (
        "exact-numbers-the-table-snapping-and-a-tracing-image"
    )
    assert _slug("The mathematics at any t") == "the-mathematics-at-any-t"


PYTHON = [(page, line, text) for page in PAGES for language, line, text in _blocks(page) if language == "python"]


def test_the_library_reference_holds_python_examples():
    assert any(page.name == "library.md" for page, _, _ in PYTHON)


@pytest.mark.parametrize(
    "page, line, text", [pytest.param(*block, id=f"{block[0].relative_to(ROOT)}:{block[1]}") for block in PYTHON]
)
def test_every_python_example_prints_what_the_page_says(page, line, text):
    name = f"{page.relative_to(ROOT)}:{line}"
    test = doctest.DocTestParser().get_doctest(text, {"__name__": "__docs__"}, name, str(page), line - 1)
    assert test.examples, f"{name}: a ```python block is a doctest: write >>> lines and their output"
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    report = []
    runner.run(test, out=report.append)
    assert runner.failures == 0, "".join(report)


def test_blocks_that_do_not_run_are_not_marked_python():
    for page in PAGES:
        for language, line, _ in _blocks(page):
            assert language, f"{page.name}:{line}: give the block a language (python runs; sh, json, text do not)"
            assert language == "python" or not language.startswith("py"), (
                f"{page.name}:{line}: ```{language} would not run; use ```python (a doctest)"
            )


def test_every_link_and_picture_resolves():
    broken = []
    for page in PAGES:
        for target in LINK.findall(_prose(page)):
            if re.match(r"[a-z]+:", target):
                continue  # a web address
            path, _, anchor = target.partition("#")
            linked = (page.parent / path).resolve() if path else page
            if not linked.exists():
                broken.append(f"{page.name}: {target} (no such file)")
            elif anchor and linked.suffix == ".md" and anchor not in _anchors(linked):
                broken.append(f"{page.name}: {target} (no such heading)")
    assert not broken, "\n".join(broken)


def test_the_readme_links_every_page_of_the_docs():
    readme = _prose(ROOT / "README.md")
    for page in PAGES[1:]:
        assert f"docs/{page.name}" in readme, f"README.md does not link docs/{page.name}"
