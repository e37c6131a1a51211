"""The README and the docs: their figures come from committed results files, and their examples run."""

from __future__ import annotations

import contextlib
import importlib.util
import io
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = sorted((ROOT / "docs").glob("*.md"))

_spec = importlib.util.spec_from_file_location("docs_figures", ROOT / "docs" / "figures.py")
assert _spec is not None and _spec.loader is not None
figures = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(figures)


def test_the_readme_is_its_template_rendered_from_the_results_files() -> None:
    rendered = figures.render(figures.TEMPLATE.read_text())
    assert figures.README.read_text() == rendered, "README.md is stale: run python docs/figures.py"
    assert len(rendered.splitlines()) <= 200


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_placeholder_resolves(page: Path) -> None:
    rendered = figures.render(page.read_text())
    assert "{{" not in rendered


def _prose(text: str) -> str:
    """``text`` without code blocks, inline code and placeholders: what a reader takes as typed figures."""
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    text = figures.PLACEHOLDER.sub("", text)
    return re.sub(r"`[^`]*`", "", text)


@pytest.mark.parametrize("page", [figures.TEMPLATE, *PAGES], ids=lambda p: p.name)
def test_no_measured_figure_is_typed_by_hand(page: Path) -> None:
    """Success rates (``93%``) and measured times (``37.4 s``) come from placeholders, never from the page;
    a confidence level (``95% Wilson interval``) is a setting, not a figure."""
    prose = re.sub(r"\b95% (?=Wilson|stratified|CI|interval|bootstrap)", "", _prose(page.read_text()))
    typed = re.findall(r"\b\d+(?:\.\d+)?\s?%|\b\d+\.\d+ s\b", prose)
    assert not typed, f"{page.name}: figures typed by hand: {typed}"


def test_a_placeholder_for_a_missing_key_names_the_file_and_the_key() -> None:
    with pytest.raises(KeyError, match=r"results/paper/summary.json has no 'nowhere'"):
        figures.render("{{ results/paper/summary.json paper/nowhere .1f }}")


def test_the_readme_example_reaches_the_goal_on_its_delayed_env() -> None:
    code = re.search(r"```python\n(.*?)```", figures.README.read_text(), flags=re.S)
    assert code is not None
    namespace: dict[str, object] = {}
    with contextlib.redirect_stdout(io.StringIO()) as out:
        exec(compile(code.group(1), "README.md", "exec"), namespace)
    info = namespace["info"]
    assert isinstance(info, dict) and info["is_success"], out.getvalue()
