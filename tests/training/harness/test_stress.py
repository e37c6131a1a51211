"""The stress-matrix command: its near-line goals, its counts and its refusals."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from training.harness import stress


@pytest.mark.parametrize("band", [(1e-4, 1e-3), (1e-3, 1e-2)])
def test_near_line_goals_lie_in_their_band_on_both_sides_of_all_four_lines(band: tuple[float, float]) -> None:
    goals = np.array([stress.near_line_goal(seed, band) for seed in range(400)])
    nearest = np.round(goals / (math.pi / 2)) * (math.pi / 2)
    distance = np.abs(goals - nearest)
    assert np.all((distance >= band[0] * (1 - 1e-9)) & (distance < band[1]))
    lines = {int(k) % 4 for k in np.round(goals / (math.pi / 2))}
    assert lines == {0, 1, 2, 3}
    assert 0.35 < np.mean(goals > nearest) < 0.65
    assert np.all(np.abs(goals) <= math.pi)


def test_row_counts_successes_limits_and_exceptions_and_writes_both_files(tmp_path: Path) -> None:
    """Two short dt = 0.1 episodes of the reference (both settle) and of the zero policy (neither does)."""
    argv = ["--episodes", "2", "--seed", "7000", "--rows", "dt=0.1", "--out", str(tmp_path)]
    assert stress.main(argv) == 0
    data = json.loads((tmp_path / "stress.json").read_text())
    ((row,),) = [run["rows"] for run in data["runs"]]
    assert row["row"]["name"] == "dt=0.1" and row["episodes"] == 2
    assert row["successes"] == 2 and row["velocity_limit_stops"] == 0 and row["exceptions"] == 0
    assert "| dt=0.1 | `reference` | 200 | 2/2" in (tmp_path / "stress.md").read_text()
    zero = stress.run_row("zero", stress.ROWS[-3], 2, 7000)
    assert zero["successes"] == 0 and len(zero["failures"]) == 2
    # a second policy by its own command joins the table; a run of other episodes makes a table of its own
    assert stress.main([*argv, "--policy", "zero"]) == 0
    table = (tmp_path / "stress.md").read_text()
    assert "| dt=0.1 | `zero` | 200 | 0/2" in table and "| dt=0.1 | `reference` | 200 | 2/2" in table
    assert stress.main([argv[0], "3", *argv[2:], "--policy", "random"]) == 0
    table = (tmp_path / "stress.md").read_text()
    assert "| dt=0.1 | `random` | 200 | 0/3" in table and "`zero`" not in table
    assert sorted(p.name for p in (tmp_path / "policies").iterdir()) == ["random.json", "reference.json", "zero.json"]


def test_exceptions_are_counted_per_episode(monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(*args: object, **kwargs: object) -> None:
        raise RuntimeError("planner failed")

    monkeypatch.setattr(stress, "rollout", broken)
    row = stress.run_row("zero", stress.ROWS[-3], 3, 0)
    assert row["exceptions"] == 3 and row["successes"] == 0
    assert row["failures"][0]["exception"] == "RuntimeError: planner failed"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--episodes", "0"], "--episodes"),
        (["--workers", "0"], "--workers"),
        (["--seed", "-1"], "--seed"),
        (["--hold", "nan"], "--hold"),
        (["--policy", "nonsense"], "unknown policy"),
    ],
)
def test_bad_flags_are_refused_before_any_episode(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    assert stress.main([*argv, "--out", str(tmp_path / "out")]) == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "out").exists()
