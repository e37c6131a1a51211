"""Figures in the docs and the README come from committed results files, never typed by hand.

A placeholder ``{{ PATH KEY [FORMAT] }}`` is replaced by the value at ``KEY`` of the JSON file ``PATH`` (relative
to the repository): ``KEY`` is a ``/``-separated path into the file (``summary/success_rate_at/0.05``; list
indices are numbers; ``len()`` as the last part gives a length), ``FORMAT`` a Python format spec (``.0%``, ``.1f``,
``,.0f``; default ``g``). ``{{ table PATH }}`` is the first Markdown table of a committed ``.md`` results file,
``{{ file PATH }}`` the whole file, ``{{ tables PATH }}`` every table of it with the text between them.

The MkDocs hook (``docs/hooks.py``) renders every page; ``README.md`` is rendered from ``docs/README.template.md``
by ``python docs/figures.py`` (``tests/test_docs.py`` checks that the committed README is that rendering).
"""

from __future__ import annotations

import functools
import json
import re
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
TEMPLATE = ROOT / "docs" / "README.template.md"
README = ROOT / "README.md"
PLACEHOLDER = re.compile(r"\{\{\s*(?:(table|file|tables)\s+(\S+)|(\S+\.json)\s+(\S+)(?:\s+(\S+))?)\s*\}\}")


@functools.cache
def _load(path: str) -> Any:
    return json.loads((ROOT / path).read_text())


def value(path: str, key: str) -> Any:
    """The value at ``key`` (``a/b/0``) of the JSON file ``path``.

    Raises:
        KeyError: naming the file and the part of the key that is missing.
    """
    node = _load(path)
    for part in key.split("/"):
        if part == "len()":
            node = len(node)
        elif isinstance(node, list):
            node = node[int(part)]
        elif isinstance(node, dict) and part in node:
            node = node[part]
        else:
            raise KeyError(f"{path} has no {part!r} on the way to {key!r}")
    return node


def first_table(text: str) -> str:
    """The first Markdown table of ``text``."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("|"))
    end = next((i for i in range(start, len(lines)) if not lines[i].startswith("|")), len(lines))
    return "\n".join(lines[start:end])


def tables(text: str) -> str:
    """``text`` from its first table on, without its heading line and ``Made by`` line."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("|"))
    return "\n".join(lines[start:]).strip()


def _replace(match: re.Match[str]) -> str:
    kind, md_path, json_path, key, fmt = match.groups()
    if kind is not None:
        text = (ROOT / md_path).read_text()
        inserted = {"table": first_table, "file": str.strip, "tables": tables}[kind](text)
        return _rebase_links(inserted, Path(md_path).parent.as_posix())
    found = value(json_path, key)
    if found is None:
        return "-"
    return format(found, fmt or "g")


def _rebase_links(text: str, folder: str) -> str:
    """Relative Markdown links of a file in ``folder`` made relative to the repository, as the pages see them."""
    return re.sub(r"\]\((?![a-z]+://|/|#)([^)]+)\)", lambda m: f"]({folder}/{m.group(1)})", text)


def render(text: str) -> str:
    """``text`` with every placeholder replaced (see the module docstring)."""
    return PLACEHOLDER.sub(_replace, text)


def main() -> int:
    README.write_text(render(TEMPLATE.read_text()))
    print(f"wrote {README.relative_to(ROOT)} from {TEMPLATE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
