"""Row-parallel calls: a batch's rows split over the calling thread and a persistent worker pool.

The native vector env's step after its draws is, row by row, independent work in code that releases the
GIL (the compiled integrator, numba's ``nogil`` loops and the integrator's sin/cos). :func:`split_rows`
runs such a function on contiguous slices of the rows at once: the first slice on the calling thread,
the others on worker threads kept between calls (starting a thread costs tens of microseconds here, a
large share of a step). Each row's result depends on that row only, so the split changes no bit (tested).

The pool belongs to the process that made it: after ``os.fork`` the child starts its own on first use
(the parent's threads do not exist there). Workers are ordinary threads of a
:class:`concurrent.futures.ThreadPoolExecutor`, joined at interpreter exit.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor

__all__ = ["split_rows"]

MAX_WORKERS = 63
"""Worker threads at most (the integrator's own limit is 64 threads, the caller included)."""

_pool: ThreadPoolExecutor | None = None
_pool_pid = -1
_lock = threading.Lock()


def _executor() -> ThreadPoolExecutor:
    """This process's pool, made on first use (and anew in a forked child)."""
    global _pool, _pool_pid
    with _lock:
        if _pool is None or _pool_pid != os.getpid():
            _pool = ThreadPoolExecutor(max_workers=MAX_WORKERS, thread_name_prefix="underactuated_env")
            _pool_pid = os.getpid()
        return _pool


def split_rows(fn: Callable[[int, int], None], n: int, parts: int) -> None:
    """Call ``fn(lo, hi)`` on ``parts`` contiguous slices covering rows ``0..n-1``, at once; return when all end.

    ``parts <= 1`` (or ``n < 2``) is one call ``fn(0, n)`` on this thread. Slices differ in length by one
    row at most. If calls raise, every slice still runs to its end before the first slice's error (in
    row order) is raised, so no worker writes into the caller's arrays after this returns.
    """
    parts = max(1, min(int(parts), n, MAX_WORKERS + 1))
    if parts == 1:
        fn(0, n)
        return
    bounds = [n * k // parts for k in range(parts + 1)]
    pool = _executor()
    futures: list[Future[None]] = [pool.submit(fn, bounds[k], bounds[k + 1]) for k in range(1, parts)]
    error: BaseException | None = None
    try:
        fn(bounds[0], bounds[1])
    except BaseException as exc:  # re-raised below, once the workers are done
        error = exc
    for future in futures:
        failure = future.exception()  # waits for the slice to end
        if error is None and failure is not None:
            error = failure
    if error is not None:
        raise error
