"""Flag checks shared by the command-line tools: each returns the clean value or raises ``ValueError``
naming the flag, its value and what is allowed, before any work starts or any file is written."""

from __future__ import annotations

import json
import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = [
    "MAX_EPISODES",
    "MAX_SEED",
    "MAX_WORKERS",
    "count",
    "distinct_outputs",
    "existing_folder",
    "parse_key_values",
    "positive",
    "seed",
    "writable_file",
    "writable_folder",
]

MAX_EPISODES = 1_000_000
"""Most episodes one command runs."""
MAX_WORKERS = 256
"""Most worker processes one command starts."""
MAX_SEED = 2**32 - 1
"""Largest seed: numpy's legacy and Python's generators, which SB3 seeds too, take 32-bit seeds."""


def count(flag: str, value: int, maximum: int) -> int:
    """``value`` if ``1 <= value <= maximum``."""
    if not 1 <= value <= maximum:
        raise ValueError(f"{flag} must be an int between 1 and {maximum}, got {value}")
    return value


def seed(flag: str, value: int, span: int = 1) -> int:
    """``value`` if the seeds ``value .. value + span - 1`` all lie in ``[0, MAX_SEED]``."""
    if not 0 <= value <= MAX_SEED - max(0, span - 1):
        raise ValueError(f"{flag} must be an int between 0 and {MAX_SEED - max(0, span - 1)}, got {value}")
    return value


def positive(flag: str, value: float) -> float:
    """``value`` if it is a finite number > 0."""
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{flag} must be a finite number > 0, got {value}")
    return value


def _creatable(flag: str, path: Path) -> None:
    """The nearest existing ancestor of ``path`` is a folder this process may write into."""
    parent = path.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise ValueError(f"{flag} {path}: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise ValueError(f"{flag} {path}: the folder {parent} is not writable")


def writable_file(flag: str, path: Path, suffixes: Sequence[str] = ()) -> Path:
    """``path`` if a file can be written there (not a folder; ending in one of ``suffixes``, if given)."""
    if suffixes and path.suffix not in suffixes:
        raise ValueError(f"{flag} must name a {' or '.join(suffixes)} file, got {path}")
    if path.is_dir():
        raise ValueError(f"{flag} {path} is a folder; name a file")
    if path.exists() and not os.access(path, os.W_OK):
        raise ValueError(f"{flag} {path} exists and is not writable")
    _creatable(flag, path)
    return path


def writable_folder(flag: str, path: Path) -> Path:
    """``path`` if it is, or can be made, a folder this process may write into."""
    if path.exists():
        if not path.is_dir():
            raise ValueError(f"{flag} {path} is a file; name a folder")
        if not os.access(path, os.W_OK | os.X_OK):
            raise ValueError(f"{flag} {path} is not writable")
        return path
    _creatable(flag, path)
    return path


def existing_folder(flag: str, path: Path) -> Path:
    """``path`` if it is an existing folder."""
    if not path.is_dir():
        raise ValueError(f"{flag} {path} is not a folder" if path.exists() else f"{flag} {path} does not exist")
    return path


def distinct_outputs(paths: Sequence[Path]) -> None:
    """Refuse two outputs that resolve to the same file."""
    seen: dict[Path, Path] = {}
    for p in paths:
        key = p.resolve()
        if key in seen:
            raise ValueError(f"two outputs would share the file {p} ({seen[key]} and {p})")
        seen[key] = p


def parse_key_values(items: Sequence[str]) -> dict[str, Any]:
    """``["K=0.5", "goal=[0,1]", "flag=False"]`` -> ``{"K": 0.5, "goal": [0, 1], "flag": False}``.

    Values are parsed as JSON when possible; ``true``/``false`` in any case are booleans (so
    ``terminate_on_success=False`` is ``False``, not the string); anything else stays a string.
    """
    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ValueError(f"expected key=value, got {item!r}")
        if value.strip().lower() in ("true", "false"):
            out[key] = value.strip().lower() == "true"
            continue
        try:
            out[key] = json.loads(value)
        except json.JSONDecodeError:
            out[key] = value
    return out
