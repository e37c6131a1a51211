"""The benchmarks' common ending: print the Markdown report and, if asked, write it whole."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from underactuated_env.io import atomic_write_text

__all__ = ["emit"]


def emit(lines: Sequence[str], out: Path | None) -> int:
    """Print ``lines`` as one report and write it to ``out`` (atomically: a file is whole or not there);
    returns the exit status, 0."""
    report = "\n".join(lines)
    print(report)
    if out is not None:
        atomic_write_text(out, report)
    return 0
