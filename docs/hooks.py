"""MkDocs hooks: the environment page is the env's docstring, the RL page's leaderboard tables are the
committed ``results/leaderboard/leaderboard.md``, the robustness page's score table is the committed
``results/robustness_benchmark/table.md`` and the reference page's stress matrix the committed
``results/stress/stress.md`` (so the docs cannot drift from the code or the results)."""

from __future__ import annotations

import inspect
from pathlib import Path
from typing import Any

PLACEHOLDER = "<!-- env-docstring -->"
LEADERBOARD = "<!-- leaderboard-table -->"
RESULTS = Path(__file__).resolve().parent.parent / "results"
LEADERBOARD_FILE = RESULTS / "leaderboard" / "leaderboard.md"
ROBUSTNESS = "<!-- robustness-table -->"
ROBUSTNESS_FILE = RESULTS / "robustness_benchmark" / "table.md"
STRESS = "<!-- stress-table -->"
STRESS_FILE = RESULTS / "stress" / "stress.md"


def leaderboard_table() -> str:
    """The committed leaderboard's tables and their captions (its heading, preamble and figure links left out)."""
    lines = LEADERBOARD_FILE.read_text().splitlines()
    skip = ("# ", "Made by", "Success against tolerance")
    return "\n".join(line for line in lines if not line.startswith(skip))


def first_table(path: Path) -> str:
    """The first Markdown table of a committed results file (the robustness scores, the stress matrix)."""
    lines = path.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("|"))
    end = next((i for i in range(start, len(lines)) if not lines[i].startswith("|")), len(lines))
    return "\n".join(lines[start:end])


def on_page_markdown(markdown: str, page: Any, **kwargs: Any) -> str:
    if LEADERBOARD in markdown:
        markdown = markdown.replace(LEADERBOARD, leaderboard_table().strip())
    if ROBUSTNESS in markdown:
        markdown = markdown.replace(ROBUSTNESS, first_table(ROBUSTNESS_FILE))
    if STRESS in markdown:
        markdown = markdown.replace(STRESS, first_table(STRESS_FILE))
    if PLACEHOLDER not in markdown:
        return markdown
    from underactuated_env import Underactuated2REnv

    doc = inspect.getdoc(Underactuated2REnv)
    if not doc:
        raise ValueError("Underactuated2REnv has no docstring to put on the environment page")
    return markdown.replace(PLACEHOLDER, doc)
