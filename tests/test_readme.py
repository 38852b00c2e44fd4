"""The README's Quick start is what CI runs and what the package installs: keep them in step."""

import importlib
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TEST_COMMAND = 'python -m pip install ".[test]" && python -m pytest'
RUN_COMMAND = "python -m pip install . && bspline-editor"


def _readme() -> str:
    return (ROOT / "README.md").read_text(encoding="utf-8")


def test_readme_names_the_ci_test_command():
    assert TEST_COMMAND in _readme()


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert TEST_COMMAND in ci


def test_readme_names_the_install_and_run_command():
    assert RUN_COMMAND in _readme()


def test_the_run_command_is_the_installed_program():
    pyproject = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    entry = re.search(r'^bspline-editor = "([\w.]+):(\w+)"$', pyproject, re.M)
    assert entry, "pyproject.toml does not install the bspline-editor command"
    module, function = entry.groups()
    assert callable(getattr(importlib.import_module(module), function))


def test_readme_justifies_every_runtime_dependency():
    pyproject = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    block = re.search(r"^dependencies = \[(.*?)^\]", pyproject, re.M | re.S).group(1)
    names = re.findall(r'^\s*"([A-Za-z0-9_.]+)', block, re.M)
    assert names
    section = _readme().split("## Dependencies", 1)[1].split("\n## ", 1)[0]
    for name in names:
        assert f"`{name}`" in section or f"**{name}**" in section, f"the README does not say why {name} is needed"
