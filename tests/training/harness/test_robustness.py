"""The robustness benchmark command: every category builds a disturbed env, scores, incremental tables."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import gymnasium as gym
import pytest

import underactuated_env  # noqa: F401
from training.harness.robustness import CATEGORIES, main, score


def test_every_category_level_builds_a_disturbed_env() -> None:
    for category in CATEGORIES:
        assert len(category.levels) >= 3
        assert list(category.levels) == sorted(category.levels)
        for level in category.levels:
            env: Any = gym.make("Underactuated2R-v0", **category.kwargs(level))
            assert env.unwrapped.disturbed, (category.name, level)
            env.reset(seed=0)
            env.close()


def test_score_is_the_mean_coarse_success_over_disturbed_levels() -> None:
    levels = [{"success_rate_coarse": x} for x in (1.0, 0.5, 0.0)]
    assert score(levels) == pytest.approx(0.5)


def test_runs_are_stored_per_policy_and_tables_merge_them(tmp_path: Path) -> None:
    common = ["--episodes", "1", "--horizon", "12", "--hold", "2", "--categories", "impulse", "action_delay"]
    common += ["--out", str(tmp_path), "--workers", "1"]
    assert main(["--policies", "zero", *common]) == 0
    assert main(["--policies", "reference", *common]) == 0
    stored = sorted(p.name for p in (tmp_path / "policies").iterdir())
    assert stored == ["reference.json", "zero.json"]
    table = (tmp_path / "table.md").read_text()
    assert "| `reference` |" in table and "| `zero` |" in table
    assert table.index("`reference`") < table.index("`zero`")  # baselines in a fixed order
    assert (tmp_path / "impulse.png").stat().st_size > 0 and (tmp_path / "action_delay.png").stat().st_size > 0
    results = json.loads((tmp_path / "results.json").read_text())
    assert set(results["scores"]) == {"reference", "zero"}
    for spec in ("reference", "zero"):  # the score is the mean coarse success over the category's levels
        levels = results["results"]["categories"]["impulse"][spec]
        assert results["scores"][spec]["impulse"] == pytest.approx(
            sum(level["success_rate_coarse"] for level in levels) / len(levels)
        )
    assert results["scores"]["zero"]["impulse"] == 0.0
    # a run with other episodes is kept apart: it does not mix into the table of these
    assert main(["--policies", "random", *common[:-4], "--out", str(tmp_path), "--workers", "1", "--seed", "7"]) == 0
    table = (tmp_path / "table.md").read_text()
    assert "| `random` |" in table and "| `zero` |" not in table


def test_bad_policy_fails_before_running(tmp_path: Path) -> None:
    assert main(["--policies", "ppo:/no/such/model.zip", "--out", str(tmp_path), "--episodes", "1"]) == 2
    assert not (tmp_path / "policies").exists()


def test_a_suite_shapes_every_levels_episodes(tmp_path: Path) -> None:
    """``--suite ladder-L0``: every level draws the rung's starts and goals, where the base's PD law (which moves
    the arm along the first-order line only) settles at 0.1, as it never does on random goals; the file records
    the suite."""
    common = ["--episodes", "3", "--horizon", "12", "--hold", "2", "--categories", "action_delay", "--workers", "1"]
    assert main(["--policies", "pd", "--suite", "ladder-L0", "--out", str(tmp_path), *common]) == 0
    record = json.loads((tmp_path / "policies" / "pd.json").read_text())
    assert record["meta"]["suite"] == "ladder-L0"
    assert "on ladder-L0" in (tmp_path / "table.md").read_text()
    other = tmp_path / "other"
    assert main(["--policies", "pd", "--out", str(other), *common]) == 0
    ladder, random_goals = (json.loads((p / "policies" / "pd.json").read_text()) for p in (tmp_path, other))
    for run, rate in ((ladder, 1.0), (random_goals, 0.0)):
        for summary in [run["nominal"], *run["categories"]["action_delay"]]:
            assert summary["success_rate_at"]["0.1"] == rate
    assert main(["--policies", "pd", "--suite", "paper-goal", "--out", str(tmp_path), *common]) == 2


def test_t_star_gives_every_level_settle_over_t_star_and_a_wrong_file_is_refused(tmp_path: Path) -> None:
    # a stand-in for training.harness.min_time's file, one T* for both episodes: median(s_i / T) = median(s_i) / T
    t_star = {2000: 2.5, 2001: 2.5}
    path = tmp_path / "t_star.json"
    config = {"env_id": "Underactuated2R-v0", "env_kwargs": {}, "episodes": 2, "seed": 2000}
    path.write_text(json.dumps({"config": config, "episodes": [{"seed": s, "t_star": t} for s, t in t_star.items()]}))
    common = ["--episodes", "2", "--horizon", "20", "--hold", "2", "--categories", "action_delay", "--workers", "1"]
    out, plain = tmp_path / "board", tmp_path / "plain"
    assert main(["--policies", "mpc", *common, "--out", str(out), "--t-star", str(path)]) == 0
    assert main(["--policies", "mpc", *common, "--out", str(plain)]) == 0
    stored = json.loads((out / "policies" / "mpc.json").read_text())
    without = json.loads((plain / "policies" / "mpc.json").read_text())
    pairs = zip([stored["nominal"], *stored["categories"]["action_delay"]],
                [without["nominal"], *without["categories"]["action_delay"]], strict=True)  # fmt: skip
    for summary, bare in pairs:
        assert summary["successes"] >= 1
        assert summary["settle_over_t_star_median"] == pytest.approx(summary["settling_time_median"] / 2.5, rel=1e-12)
        assert bare["settle_over_t_star_median"] is None  # no file, no ratio; otherwise the same rollouts
        assert {k: v for k, v in summary.items() if "t_star" not in k} == {
            k: v for k, v in bare.items() if "t_star" not in k
        }
    assert f"({stored['nominal']['settle_over_t_star_median']:.1f} T*)" in (out / "table.md").read_text()
    # made for near goals: refused before anything runs, nothing written
    config["env_kwargs"] = {"goal_range": 0.3, "init_velocity_range": 0.0}
    path.write_text(json.dumps({"config": config, "episodes": [{"seed": s, "t_star": t} for s, t in t_star.items()]}))
    assert main(["--policies", "mpc", *common, "--out", str(tmp_path / "other"), "--t-star", str(path)]) == 2
    assert not (tmp_path / "other").exists()
