"""Progress bars for the long commands: tqdm on stderr, shown only on a terminal.

Every command that can run longer than a few seconds takes ``--no-progress-bar`` (:func:`add_flag`); off a
terminal (CI, ``> log``, ``nohup``) there is no bar whatever the flag, so logs hold only the results.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

__all__ = ["add_flag", "bar", "on_terminal"]


def add_flag(parser: argparse.ArgumentParser | argparse._ArgumentGroup) -> None:
    """``--no-progress-bar`` (read as ``args.no_progress_bar``)."""
    parser.add_argument("--no-progress-bar", action="store_true", help="no progress bar (there is none off a terminal)")


def on_terminal(wanted: bool = True) -> bool:
    """Whether to show a bar: ``wanted`` and stderr is a terminal."""
    return wanted and sys.stderr.isatty()


@contextmanager
def bar(desc: str, total: int, wanted: bool = True, unit: str = "ep") -> Iterator[Callable[[int, int], None]]:
    """``advance(done, failed)`` moving a bar of ``total`` ``unit`` s with an ETA and the failures so far;
    a no-op unless :func:`on_terminal` (or without tqdm, which the harness and rl extras install)."""
    if not on_terminal(wanted):
        yield lambda done, failed: None
        return
    try:
        from tqdm import tqdm
    except ImportError:
        yield lambda done, failed: None
        return
    shown = tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, dynamic_ncols=True, leave=True)

    def advance(done: int, failed: int = 0) -> None:
        shown.update(done)
        if failed:
            shown.set_postfix(failed=failed, refresh=False)

    try:
        yield advance
    finally:
        shown.close()
