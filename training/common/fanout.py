"""Independent tasks spread over worker processes or a Dask cluster, with their results in task order.

Every evaluation command (``evaluate``, ``leaderboard``, ``robustness``, ``stress``, ``min_time``,
``collect``) cuts its work into :class:`Task` s that carry everything they depend on (the episode indices
and seeds, the policy spec, the env arguments) and hands them to a :class:`Pool`:

- one worker and no scheduler: the tasks run in this process, one after the other (Dask is not imported);
- ``--workers N``: a ``distributed.LocalCluster`` of ``N`` single-threaded worker processes, started for
  the command and closed with it (Ctrl-C, ``kill PID`` and errors included; Dask's workers also exit on
  their own if this process is killed outright);
- ``--scheduler ADDRESS``: an existing Dask cluster of any size, e.g. one that dask-jobqueue runs on Slurm
  or PBS. Its workers must have this package installed; the cluster is left running.

Results come back in task order whatever ran them, so a command's output is identical, bit for bit, on one
worker, two, or a cluster. A worker that dies takes no finished task with it: each result is fetched as
soon as it exists, and Dask re-runs the tasks the worker held elsewhere. A task that raises (or whose
workers keep dying) does not stop the others; once all have ended, :class:`TaskFailures` names every failed
task with its error, beside the results that did finish.

A progress bar (tqdm, on stderr) counts episodes done and failed, with an ETA; it is off with
``--no-progress-bar`` and whenever stderr is not a terminal, so logs stay clean.
"""

from __future__ import annotations

import argparse
import logging
import re
import signal
import threading
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from types import FrameType
from typing import Any, Generic, TypeVar

from training.common import cli, progress

__all__ = [
    "Failure",
    "Group",
    "Options",
    "Pool",
    "Task",
    "TaskFailures",
    "add_arguments",
    "in_process",
    "open_pool",
    "options_from",
]

R = TypeVar("R")

_ADDRESS = re.compile(r"^(?:(tcp|tls|inproc|ucx)://)?[^\s/:]+(?::\d{1,5})?$")
CONNECT_TIMEOUT = 20.0
"""Seconds to wait for a ``--scheduler`` to answer."""


@dataclass(frozen=True)
class Task(Generic[R]):
    """``fn(*args)``, run where a worker is free. ``fn`` must be importable by name (a module-level function).

    ``label`` names the work in a failure report (e.g. ``"seeds 1000-1004"``); ``size`` is what it adds
    to the progress bar (its episodes).
    """

    fn: Callable[..., R]
    args: tuple[Any, ...]
    label: str
    size: int = 1


@dataclass(frozen=True)
class Failure:
    """A task that did not finish: its position in the list given to :meth:`Pool.run`, label and error."""

    index: int
    label: str
    error: str


@dataclass(frozen=True)
class Group(Generic[R]):
    """The outcome of one group of :meth:`Pool.run_groups`: results in task order (``None`` where failed)."""

    results: list[R]
    failures: list[Failure]

    @property
    def errors(self) -> str:
        """The failures as one line (empty if the group is complete)."""
        return "; ".join(f"{f.label}: {f.error}" for f in self.failures)


class TaskFailures(RuntimeError):
    """Some tasks failed. ``failures`` name them; ``results`` holds every result, ``None`` where failed."""

    def __init__(self, desc: str, failures: Sequence[Failure], results: Sequence[Any]) -> None:
        self.failures, self.results = list(failures), list(results)
        shown = "; ".join(f"{f.label}: {f.error}" for f in self.failures[:5])
        more = f"; and {len(self.failures) - 5} more" if len(self.failures) > 5 else ""
        super().__init__(f"{desc}: {len(self.failures)} of {len(self.results)} tasks failed ({shown}{more})")


@dataclass(frozen=True)
class Options:
    """Where tasks run: ``workers`` local processes, or the Dask scheduler at ``scheduler``; with a
    progress bar if ``progress`` and stderr is a terminal."""

    workers: int = 1
    scheduler: str | None = None
    progress: bool = True

    def __post_init__(self) -> None:
        cli.count("--workers", self.workers, cli.MAX_WORKERS)
        if self.scheduler is not None and not _ADDRESS.match(self.scheduler):
            raise ValueError(f"--scheduler must be a Dask address like tcp://host:8786, got {self.scheduler!r}")


def add_arguments(parser: argparse.ArgumentParser, workers: int = 1) -> None:
    """``--workers``, ``--scheduler`` and ``--no-progress-bar`` (read back with :func:`options_from`)."""
    group = parser.add_argument_group("where the episodes run")
    group.add_argument(
        "--workers", type=int, default=workers, help=f"local worker processes (a Dask LocalCluster above 1; {workers})"
    )
    group.add_argument(
        "--scheduler", default=None, metavar="ADDRESS", help="run on the Dask cluster of this scheduler instead"
    )
    progress.add_flag(group)


def options_from(args: argparse.Namespace) -> Options:
    """The :class:`Options` of parsed :func:`add_arguments` flags; raises ``ValueError`` naming a bad one."""
    return Options(workers=args.workers, scheduler=args.scheduler, progress=not args.no_progress_bar)


def _exit_on_signal(signum: int, frame: FrameType | None) -> None:
    raise SystemExit(128 + signum)


class Pool:
    """Runs lists of tasks on what :func:`open_pool` set up; :meth:`run` may be called many times."""

    def __init__(self, options: Options, client: Any = None) -> None:
        self.options, self._client = options, client

    def run(self, tasks: Sequence[Task[R]], desc: str = "episodes") -> list[R]:
        """Every task's result, in the order of ``tasks``.

        Raises:
            TaskFailures: after every task has ended, if any raised or was lost with its workers.
        """
        results: list[Any] = [None] * len(tasks)
        failures: list[Failure] = []
        with progress.bar(desc, sum(t.size for t in tasks), self.options.progress) as advance:
            if self._client is None:
                for i, task in enumerate(tasks):
                    try:
                        results[i] = task.fn(*task.args)
                    except Exception as err:  # reported with the others once every task has run
                        failures.append(Failure(i, task.label, f"{type(err).__name__}: {err}"))
                    advance(task.size, len(failures))
            else:
                self._run_distributed(tasks, results, failures, advance)
        if failures:
            raise TaskFailures(desc, sorted(failures, key=lambda f: f.index), results)
        return results

    def run_groups(self, groups: Sequence[Sequence[Task[R]]], desc: str = "episodes") -> list[Group[R]]:
        """Every group's tasks at once (e.g. one group per evaluation); a :class:`Group` per group, in order,
        whose ``failures`` (indices within the group) say whether it is complete. Never raises
        :class:`TaskFailures`: the complete groups are usable whatever happened to the others."""
        flat = [t for group in groups for t in group]
        try:
            results, failures = self.run(flat, desc), []
        except TaskFailures as err:
            results, failures = err.results, err.failures
        out, start = [], 0
        for group in groups:
            stop = start + len(group)
            mine = [Failure(f.index - start, f.label, f.error) for f in failures if start <= f.index < stop]
            out.append(Group(results[start:stop], mine))
            start = stop
        return out

    def _run_distributed(
        self,
        tasks: Sequence[Task[Any]],
        results: list[Any],
        failures: list[Failure],
        advance: Callable[[int, int], None],
    ) -> None:
        from distributed import as_completed

        client = self._client
        futures = [client.submit(t.fn, *t.args, pure=False) for t in tasks]
        index = {f.key: i for i, f in enumerate(futures)}
        try:
            for future in as_completed(futures):
                i = index[future.key]
                try:
                    results[i] = future.result()
                except Exception as err:  # the task raised, or Dask gave up on it (KilledWorker)
                    failures.append(Failure(i, tasks[i].label, f"{type(err).__name__}: {err}"))
                future.release()  # the result is here now: nothing of it is left on a worker to lose
                advance(tasks[i].size, len(failures))
        except BaseException:
            client.cancel(futures)
            raise


def in_process() -> Pool:
    """A :class:`Pool` that runs tasks in this process without a bar (the library functions' default)."""
    return Pool(Options(progress=False))


@contextmanager
def open_pool(options: Options) -> Iterator[Pool]:
    """A :class:`Pool` for ``options``; a local cluster it starts is closed on leaving, however that happens.

    Raises:
        ValueError: if ``distributed`` is not installed, or no scheduler answers at ``options.scheduler``.
    """
    if options.workers <= 1 and options.scheduler is None:
        yield Pool(options)
        return
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise ValueError(
            "--workers above 1 and --scheduler need Dask: pip install 'underactuated-env[harness]'"
        ) from None
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _exit_on_signal) if main_thread else None
    cluster = None
    try:
        if options.scheduler is not None:
            try:
                client = Client(options.scheduler, timeout=CONNECT_TIMEOUT)
            except OSError as err:
                raise ValueError(f"--scheduler {options.scheduler}: no Dask scheduler answered ({err})") from None
        else:
            cluster = LocalCluster(
                n_workers=options.workers,
                threads_per_worker=1,
                processes=True,
                dashboard_address=":0",
                silence_logs=logging.CRITICAL,
            )
            client = Client(cluster)
        try:
            yield Pool(options, client)
        finally:
            client.close()
    finally:
        if cluster is not None:
            cluster.close()
        if main_thread:
            signal.signal(signal.SIGTERM, previous)
