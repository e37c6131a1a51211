"""Every evaluation command gives the same results here, on ``--workers 2`` (a LocalCluster it starts) and on
a Dask cluster reached by ``--scheduler ADDRESS``; and none leaves a worker behind when it is stopped."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from training.common.fanout import Options, open_pool


def _without(record: Any, keys: set[str]) -> Any:
    """``record`` with every ``keys`` entry removed at any depth (wall times, commands)."""
    if isinstance(record, dict):
        return {k: _without(v, keys) for k, v in record.items() if k not in keys}
    if isinstance(record, list):
        return [_without(v, keys) for v in record]
    return record


def test_a_leaderboard_slice_is_identical_on_one_worker_two_and_a_cluster(tmp_path: Path, dask_cluster: Any) -> None:
    from training.harness.leaderboard import main as leaderboard

    (tmp_path / "no-agents").mkdir()
    base = ["--episodes", "3", "--horizon", "12", "--agents", str(tmp_path / "no-agents")]
    base += ["--policies", "reference", "zero", "random", "--no-progress-bar"]
    runs = {
        "one": ["--workers", "1"],
        "two": ["--workers", "2"],
        "cluster": ["--scheduler", dask_cluster.scheduler_address],
    }
    for name, flags in runs.items():
        assert leaderboard([*base, *flags, "--out", str(tmp_path / name)]) == 0
    files = sorted(p.relative_to(tmp_path / "one") for p in (tmp_path / "one").rglob("*.json"))
    assert len(files) == 10  # 3 suites x 3 policies, and the aggregate report
    for name in ("two", "cluster"):
        assert sorted(p.relative_to(tmp_path / name) for p in (tmp_path / name).rglob("*.json")) == files
        for f in files:
            assert (tmp_path / name / f).read_bytes() == (tmp_path / "one" / f).read_bytes(), f"{name}: {f}"
        assert (tmp_path / name / "leaderboard.csv").read_bytes() == (tmp_path / "one" / "leaderboard.csv").read_bytes()


def test_robustness_on_a_cluster_matches_one_process(tmp_path: Path, dask_cluster: Any) -> None:
    from training.harness.robustness import main as robustness

    base = ["--episodes", "2", "--horizon", "12", "--hold", "1", "--categories", "impulse", "action_delay"]
    base += ["--policies", "zero", "reference", "--no-progress-bar"]
    assert robustness([*base, "--workers", "1", "--out", str(tmp_path / "one")]) == 0
    assert robustness([*base, "--scheduler", dask_cluster.scheduler_address, "--out", str(tmp_path / "two")]) == 0
    for name in ("zero.json", "reference.json"):
        one, two = (json.loads((tmp_path / d / "policies" / name).read_text()) for d in ("one", "two"))
        assert _without(one, {"command"}) == _without(two, {"command"})


def test_stress_min_time_and_collect_on_a_cluster_match_one_process(dask_cluster: Any) -> None:
    from training.harness import min_time, stress
    from training.imitation.collect import CollectConfig, collect

    row = stress.ROWS[-1]  # near-line goals
    starts = {"durations": (2.0,), "profiles": ("sin2", "neg-sin2")}
    cfg = CollectConfig(policy="reference", episodes=3, seed=5, horizon=4.0, settled_for=1.0)
    with open_pool(Options(scheduler=dask_cluster.scheduler_address, progress=False)) as pool:
        rows = [stress.run_row("reference", row, 2, 11, hold=1.0, pool=p) for p in (None, pool)]
        t_star = [
            min_time.min_times("Underactuated2R-v0", 2, 7, {"max_velocity": 10.0}, p, starts) for p in (None, pool)
        ]
        demos = [collect(cfg, p) for p in (None, pool)]
    assert _without(rows[0], {"seconds"}) == _without(rows[1], {"seconds"})
    seconds = {"seconds", "seconds_per_episode_median", "seconds_per_episode_p90", "seconds_total"}
    assert _without(t_star[0], seconds) == _without(t_star[1], seconds)
    assert all(r["t_star"] is not None for r in t_star[0]["episodes"])
    assert [d.seed for d in demos[0]] == [d.seed for d in demos[1]] == [5, 6, 7]
    for here, there in zip(*demos, strict=True):
        np.testing.assert_array_equal(here.actions, there.actions)
        np.testing.assert_array_equal(here.states, there.states)


@pytest.mark.slow
@pytest.mark.parametrize("stop", [signal.SIGTERM, signal.SIGINT])
def test_stopping_an_evaluation_leaves_no_worker_behind(tmp_path: Path, stop: int) -> None:
    """``kill PID`` (SIGTERM) or Ctrl-C (SIGINT) of a ``--workers 2`` evaluation: every worker process ends,
    and no results file is written."""
    out = tmp_path / "eval.json"
    argv = ["--policy", "reference", "--episodes", "200", "--horizon", "200", "--workers", "2", "--out", str(out)]
    # as from a shell: SIGINT at its default disposition (a SIG_IGN the test process may have inherited or been
    # left with would pass to the child, and Python then installs no KeyboardInterrupt at all)
    parent = subprocess.Popen(
        [sys.executable, "-m", "training.harness.evaluate", *argv],
        stderr=subprocess.DEVNULL,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )

    def descendants(pid: int) -> list[int]:
        found: list[int] = []
        tasks = Path(f"/proc/{pid}/task")
        for task in tasks.iterdir() if tasks.exists() else []:
            for child in (task / "children").read_text().split():
                found += [int(child), *descendants(int(child))]
        return found

    def workers() -> list[int]:
        out = []
        for pid in descendants(parent.pid):
            try:
                if "spawn_main" in Path(f"/proc/{pid}/cmdline").read_text():
                    out.append(pid)
            except OSError:
                pass
        return out

    deadline = time.monotonic() + 60
    started: list[int] = []
    while time.monotonic() < deadline and len(started) < 2:
        started = workers()
        time.sleep(0.2)
    assert len(started) >= 2, "the workers did not start"
    time.sleep(2.0)  # the workers are running episodes
    parent.send_signal(stop)
    assert parent.wait(timeout=180) != 0  # the cluster shuts down in seconds; a loaded machine takes longer
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and any(Path(f"/proc/{pid}").exists() for pid in started):
        time.sleep(0.2)
    alive = [pid for pid in started if Path(f"/proc/{pid}").exists()]
    assert not alive, f"workers {alive} outlived their parent"
    assert not out.exists()
