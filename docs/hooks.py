"""MkDocs hooks: every page's figures are inserted from the committed results files (``docs/figures.py``), and
the environment page is the env's docstring, so the docs cannot drift from the code or the results."""

from __future__ import annotations

import importlib.util
import inspect
from pathlib import Path
from typing import Any

ENV_DOCSTRING = "<!-- env-docstring -->"

_spec = importlib.util.spec_from_file_location("docs_figures", Path(__file__).with_name("figures.py"))
assert _spec is not None and _spec.loader is not None
figures = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(figures)


def on_files(files: Any, config: Any) -> Any:
    """The committed figures of ``results/`` join the site, so the pages show them (``![...](results/...)``)."""
    from mkdocs.structure.files import File

    root = Path(__file__).resolve().parent.parent
    for path in sorted((root / "results").rglob("*.png")):
        files.append(File(str(path.relative_to(root)), str(root), config["site_dir"], config["use_directory_urls"]))
    return files


def on_page_markdown(markdown: str, page: Any, **kwargs: Any) -> str:
    markdown = figures.render(markdown)
    if ENV_DOCSTRING not in markdown:
        return markdown
    from underactuated_env import Underactuated2REnv

    doc = inspect.getdoc(Underactuated2REnv)
    if not doc:
        raise ValueError("Underactuated2REnv has no docstring to put on the environment page")
    return markdown.replace(ENV_DOCSTRING, doc)
