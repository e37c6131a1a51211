"""Worker processes that end with the command that started them.

The evaluation commands spread episodes over a ``ProcessPoolExecutor`` (spawn, not fork: a forked child
of a process running torch's threads can hang). :func:`worker_pool` makes sure no worker outlives its
parent: SIGTERM (``kill PID``) and SIGINT end the parent with the usual exit code after terminating the
workers, and on Linux each worker also asks the kernel to send it SIGTERM when its parent dies, so even
``kill -9`` of the parent leaves no orphan.
"""

from __future__ import annotations

import contextlib
import ctypes
import multiprocessing
import signal
import sys
import threading
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager
from types import FrameType

__all__ = ["worker_pool"]

_PR_SET_PDEATHSIG = 1


def _die_with_parent() -> None:
    """Worker initializer: on Linux, SIGTERM this process when its parent exits (a no-op elsewhere)."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):  # no prctl: the SIGTERM handler still holds
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)


def _exit_on_signal(signum: int, frame: FrameType | None) -> None:
    raise SystemExit(128 + signum)


@contextmanager
def worker_pool(workers: int) -> Iterator[ProcessPoolExecutor]:
    """A spawn-context pool of ``workers`` processes, terminated (not waited for) if the body is interrupted."""
    pool = ProcessPoolExecutor(
        max_workers=workers, mp_context=multiprocessing.get_context("spawn"), initializer=_die_with_parent
    )
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _exit_on_signal) if main_thread else None
    try:
        yield pool
    except BaseException:
        for process in list(getattr(pool, "_processes", {}).values()):
            process.terminate()
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    else:
        pool.shutdown(wait=True)
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, previous)
