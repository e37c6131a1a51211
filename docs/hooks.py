"""MkDocs hook: the environment page is the env's docstring (so the docs cannot drift from the code)."""

from __future__ import annotations

import inspect
from typing import Any

PLACEHOLDER = "<!-- env-docstring -->"


def on_page_markdown(markdown: str, page: Any, **kwargs: Any) -> str:
    if PLACEHOLDER not in markdown:
        return markdown
    from underactuated_env import Underactuated2REnv

    doc = inspect.getdoc(Underactuated2REnv)
    if not doc:
        raise ValueError("Underactuated2REnv has no docstring to put on the environment page")
    return markdown.replace(PLACEHOLDER, doc)
