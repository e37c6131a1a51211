"""The leaderboard's ``--t-star``: settle / T* on every evaluation of a suite, stored ones re-scored, not re-run."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from training.harness.leaderboard import main as leaderboard

EPISODES, SEED, HORIZON = 2, 1000, 20.0
T_STAR = {1000: 2.0, 1001: 4.0}
"""A stand-in for ``training.harness.min_time``'s output [s]: the test checks the arithmetic and the plumbing."""


def _t_star_file(path: Path, env_id: str = "Underactuated2R-v0", env_kwargs: dict[str, object] | None = None) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    episodes = [{"seed": seed, "t_star": t} for seed, t in T_STAR.items()]
    config = {"env_id": env_id, "env_kwargs": env_kwargs or {}, "episodes": EPISODES, "seed": SEED}
    path.write_text(json.dumps({"config": config, "episodes": episodes}))


@pytest.fixture(scope="module")
def board(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[str]]:
    """A leaderboard of ``mpc`` alone (it settles in seconds), made without T*."""
    root = tmp_path_factory.mktemp("board")
    (root / "no-agents").mkdir()
    argv = ["--episodes", str(EPISODES), "--seed", str(SEED), "--horizon", f"{HORIZON:g}", "--workers", "1"]
    argv += ["--agents", str(root / "no-agents")]
    assert leaderboard([*argv, "--out", str(root / "plain"), "--policies", "mpc"]) == 0
    return root, argv


def test_stored_evaluations_get_settle_over_t_star_without_a_rerun(board: tuple[Path, list[str]]) -> None:
    root, argv = board
    folder = root / "t_star"
    _t_star_file(folder / "random-goals.json")
    plain = root / "plain"
    before = {p: p.read_bytes() for p in plain.rglob("*.json")}
    assert leaderboard([*argv, "--out", str(plain), "--no-run", "--t-star", str(folder)]) == 0
    data = json.loads((plain / "random-goals" / "mpc.json").read_text())
    old = json.loads(before[plain / "random-goals" / "mpc.json"])
    assert data["config"]["t_star_file"] == str(folder / "random-goals.json")
    ratios = []
    for new, was in zip(data["episodes"], old["episodes"], strict=True):
        assert new["settling_time"] == was["settling_time"] is not None  # the same rollouts: nothing re-run
        assert new["t_star"] == T_STAR[new["seed"]]
        assert new["settle_over_t_star"] == pytest.approx(new["settling_time"] / T_STAR[new["seed"]], rel=1e-12)
        ratios.append(new["settle_over_t_star"])
    assert data["summary"]["settle_over_t_star_median"] == pytest.approx(sum(ratios) / 2, rel=1e-12)
    coarse = [e["settling_time_at"]["0.05"] / T_STAR[e["seed"]] for e in data["episodes"]]
    assert data["summary"]["settle_over_t_star_median_at"]["0.05"] == pytest.approx(sum(coarse) / 2, rel=1e-12)
    assert {k: v for k, v in data["summary"].items() if "t_star" not in k} == {
        k: v for k, v in old["summary"].items() if "t_star" not in k
    }  # the rest of the summary is the stored one
    for suite in ("near-goals", "paper-goal"):  # no T* file for them: untouched
        assert (plain / suite / "mpc.json").read_bytes() == before[plain / suite / "mpc.json"]
    line = next(
        x for x in (plain / "leaderboard.md").read_text().splitlines() if x.startswith("| random goals | `mpc`")
    )
    summary = data["summary"]
    assert (
        f"| {summary['settle_over_t_star_median']:.2f} / {summary['settle_over_t_star_median_at']['0.05']:.2f} |"
        in line
    )
    assert "--t-star" in (plain / "leaderboard.md").read_text()  # the command that makes the table again


def test_a_fresh_run_with_t_star_equals_the_re_scored_one(board: tuple[Path, list[str]]) -> None:
    root, argv = board
    folder = root / "t_star_fresh"
    _t_star_file(folder / "random-goals.json")
    rescored, fresh = root / "rescored", root / "fresh"
    assert leaderboard([*argv, "--out", str(rescored), "--policies", "mpc"]) == 0
    assert leaderboard([*argv, "--out", str(rescored), "--no-run", "--t-star", str(folder)]) == 0
    assert leaderboard([*argv, "--out", str(fresh), "--policies", "mpc", "--t-star", str(folder)]) == 0
    a = json.loads((rescored / "random-goals" / "mpc.json").read_text())
    b = json.loads((fresh / "random-goals" / "mpc.json").read_text())
    assert a == b


def test_a_t_star_file_for_another_suite_is_refused_before_anything_runs(
    board: tuple[Path, list[str]], capsys: pytest.CaptureFixture[str]
) -> None:
    root, argv = board
    folder = root / "t_star_wrong"
    _t_star_file(folder / "random-goals.json", env_kwargs={"goal_range": 0.3, "init_velocity_range": 0.0})
    out = root / "wrong"
    with pytest.raises(SystemExit):
        leaderboard([*argv, "--out", str(out), "--policies", "mpc", "--t-star", str(folder)])
    assert "random-goals.json was made for Underactuated2R-v0" in capsys.readouterr().err
    assert not out.exists()
    with pytest.raises(SystemExit):  # a folder that is not there
        leaderboard([*argv, "--out", str(out), "--t-star", str(root / "nowhere")])
    assert not out.exists()


def test_load_t_star_takes_the_goal_variant_and_refuses_the_paper_suite(tmp_path: Path) -> None:
    from training.harness.evaluate import EvalConfig, episodes_of, load_t_star

    assert episodes_of("Underactuated2RGoal-v0") == "Underactuated2R-v0"
    assert episodes_of("Underactuated2RPaper-v0") == "Underactuated2RPaper-v0"
    path = tmp_path / "random-goals.json"
    _t_star_file(path)
    goal = EvalConfig("zero", "Underactuated2RGoal-v0", EPISODES, SEED)
    assert load_t_star(path, goal) == T_STAR
    with pytest.raises(ValueError, match="was made for Underactuated2R-v0"):
        load_t_star(path, EvalConfig("zero", "Underactuated2RPaper-v0", EPISODES, SEED))
