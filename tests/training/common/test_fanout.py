"""The fan-out of the evaluation commands (training.common.fanout): task order, failures, worker deaths,
the Dask cluster by address, the progress bar."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Any

import cloudpickle
import pytest

from training.common import fanout
from training.common.fanout import Options, Pool, Task, TaskFailures, open_pool
from training.harness.evaluate import EvalConfig, episode_tasks, evaluate

cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the workers need not import this test file


def _die_once(marker: str, value: int) -> int:
    """Kill the worker that runs it the first time (leaving ``marker``); return ``value`` the next."""
    if not os.path.exists(marker):
        Path(marker).write_text(str(os.getpid()))
        os._exit(1)
    return value


def _die_always() -> None:
    os._exit(1)


def test_results_come_back_in_task_order_and_a_failure_is_named_after_the_others_ran() -> None:
    tasks = [Task(divmod, (7, d), f"divisor {d}") for d in (2, 0, 3)]
    with pytest.raises(TaskFailures, match=r"1 of 3 tasks failed \(divisor 0: ZeroDivisionError") as caught:
        Pool(Options()).run(tasks)
    assert caught.value.results == [(3, 1), None, (2, 1)]
    assert [(f.index, f.label) for f in caught.value.failures] == [(1, "divisor 0")]


def test_groups_are_complete_or_carry_their_own_failures() -> None:
    groups = [[Task(divmod, (7, 2), "a")], [Task(divmod, (1, 1), "b"), Task(divmod, (1, 0), "c")]]
    first, second = Pool(Options()).run_groups(groups)
    assert first.results == [(3, 1)] and not first.failures
    assert second.results == [(1, 0), None] and [(f.index, f.label) for f in second.failures] == [(1, "c")]
    assert second.errors.startswith("c: ZeroDivisionError")


@pytest.mark.parametrize(
    ("options", "match"),
    [
        ({"workers": 0}, "--workers must be an int between 1 and"),
        ({"scheduler": "tcp://host:port:8786"}, "--scheduler must be a Dask address"),
        ({"scheduler": "http ://x"}, "--scheduler must be a Dask address"),
    ],
)
def test_bad_options_are_refused_by_flag(options: dict[str, Any], match: str) -> None:
    with pytest.raises(ValueError, match=match):
        Options(**options)


def test_a_scheduler_that_does_not_answer_is_named(monkeypatch: pytest.MonkeyPatch) -> None:
    import socket

    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    monkeypatch.setattr(fanout, "CONNECT_TIMEOUT", 1.0)
    answer = rf"--scheduler tcp://127.0.0.1:{port}: no Dask scheduler answered"
    with pytest.raises(ValueError, match=answer), open_pool(Options(scheduler=f"tcp://127.0.0.1:{port}")):
        pass


def test_a_cluster_by_address_gives_the_results_of_one_process_bit_for_bit(dask_cluster: Any) -> None:
    cfg = EvalConfig(policy="random", episodes=6, seed=9, horizon=3.0, hold=1.0, batch_size=2)
    here = evaluate(cfg)
    with open_pool(Options(scheduler=dask_cluster.scheduler_address, progress=False)) as pool:
        there = evaluate(cfg, pool)
        pids = pool.run([Task(os.getpid, (), f"pid {k}") for k in range(8)])
    assert here == there
    assert os.getpid() not in pids


def test_a_worker_that_dies_loses_no_finished_episode(dask_cluster: Any, tmp_path: Path) -> None:
    """A task kills its worker mid-run: Dask re-runs what that worker held elsewhere, and every episode
    comes back as one process computes it."""
    cfg = EvalConfig(policy="random", episodes=8, seed=40, horizon=4.0, hold=1.0, batch_size=2)
    tasks: list[Task[Any]] = list(episode_tasks(cfg))
    marker = tmp_path / "killed"
    tasks.insert(2, Task(_die_once, (str(marker), 17), "the worker killer"))
    with open_pool(Options(scheduler=dask_cluster.scheduler_address, progress=False)) as pool:
        results = pool.run(tasks)
    assert marker.exists(), "no worker was killed"
    assert results.pop(2) == 17
    assert results == Pool(Options()).run(episode_tasks(cfg))


def test_a_task_whose_workers_keep_dying_is_reported_and_the_others_finish(dask_cluster: Any) -> None:
    cfg = EvalConfig(policy="zero", episodes=4, seed=3, horizon=2.0, hold=1.0, batch_size=2)
    tasks: list[Task[Any]] = [*episode_tasks(cfg), Task(_die_always, (), "the doomed task")]
    options = Options(scheduler=dask_cluster.scheduler_address, progress=False)
    with open_pool(options) as pool, pytest.raises(TaskFailures, match="the doomed task: KilledWorker") as caught:
        pool.run(tasks)
    expected = Pool(Options()).run(episode_tasks(cfg))
    failed = {f.index for f in caught.value.failures}
    assert 2 in failed
    assert all(caught.value.results[i] == expected[i] for i in range(2) if i not in failed)
