"""MkDocs hooks: the environment page is the env's docstring, and the RL page's leaderboard table is the
committed ``results/leaderboard/leaderboard.md`` (so the docs cannot drift from the code or the results)."""

from __future__ import annotations

import inspect
from pathlib import Path
from typing import Any

PLACEHOLDER = "<!-- env-docstring -->"
LEADERBOARD = "<!-- leaderboard-table -->"
LEADERBOARD_FILE = Path(__file__).resolve().parent.parent / "results" / "leaderboard" / "leaderboard.md"


def leaderboard_table() -> str:
    """The table rows of the committed leaderboard (its heading, preamble and figure links left out)."""
    lines = LEADERBOARD_FILE.read_text().splitlines()
    return "\n".join(line for line in lines if line.startswith("|") or not line.strip())


def on_page_markdown(markdown: str, page: Any, **kwargs: Any) -> str:
    if LEADERBOARD in markdown:
        markdown = markdown.replace(LEADERBOARD, leaderboard_table().strip())
    if PLACEHOLDER not in markdown:
        return markdown
    from underactuated_env import Underactuated2REnv

    doc = inspect.getdoc(Underactuated2REnv)
    if not doc:
        raise ValueError("Underactuated2REnv has no docstring to put on the environment page")
    return markdown.replace(PLACEHOLDER, doc)
