"""underactuated_env.parallel: row slices on a persistent pool, errors after every slice, a pool per process."""

from __future__ import annotations

import multiprocessing
import threading
import time

import pytest

from underactuated_env.parallel import split_rows


@pytest.mark.parametrize(("n", "parts"), [(10, 3), (7, 7), (5, 9), (1, 4), (0, 2), (100, 1)])
def test_slices_cover_every_row_once(n: int, parts: int) -> None:
    calls: list[tuple[int, int, int]] = []
    lock = threading.Lock()

    def record(lo: int, hi: int) -> None:
        with lock:
            calls.append((lo, hi, threading.get_ident()))

    split_rows(record, n, parts)
    rows = sorted(r for lo, hi, _ in calls for r in range(lo, hi))
    assert rows == list(range(n))
    lengths = [hi - lo for lo, hi, _ in calls]
    assert max(lengths) - min(lengths) <= 1
    assert len(calls) == max(1, min(parts, n))
    first = min(calls)
    assert first[2] == threading.get_ident()  # the first slice runs on the caller


def test_an_error_is_raised_after_every_slice_ends() -> None:
    done: list[int] = []

    def work(lo: int, hi: int) -> None:
        if lo > 0 and hi == 8:
            raise ArithmeticError(f"slice {lo}..{hi}")
        time.sleep(0.05)  # the caller's slice and the other worker's end after the error
        done.append(lo)

    with pytest.raises(ArithmeticError, match=r"slice 6\.\.8"):
        split_rows(work, 8, 4)
    assert sorted(done) == [0, 2, 4]


def test_the_callers_error_comes_first() -> None:
    def work(lo: int, hi: int) -> None:
        raise KeyError(lo)

    with pytest.raises(KeyError) as raised:
        split_rows(work, 6, 3)
    assert raised.value.args == (0,)


def _split_in_child(queue: multiprocessing.Queue) -> None:
    seen: set[int] = set()
    split_rows(lambda lo, hi: seen.add(threading.get_ident()), 4, 2)
    queue.put(len(seen))


def test_a_forked_child_gets_its_own_pool() -> None:
    """The parent's workers do not exist after fork; the child's first call must not wait for them."""
    split_rows(lambda lo, hi: None, 4, 2)  # the parent's pool, with an idle worker
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    child = context.Process(target=_split_in_child, args=(queue,))
    child.start()
    child.join(timeout=30)
    if child.is_alive():
        child.kill()
        child.join()
        pytest.fail("split_rows hung in a forked child")
    assert child.exitcode == 0
    assert queue.get(timeout=5) == 2
