"""The evaluation harness: seeded determinism, success on the reference, clear errors, atomic output."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from training.harness.evaluate import EvalConfig, evaluate, main, parse_key_values


def test_reference_succeeds_on_paper_env_episodes() -> None:
    summary, records = evaluate(EvalConfig(policy="reference", env_id="Underactuated2RPaper-v0", episodes=3, seed=0))
    assert summary["success_rate"] == 1.0
    for r in records:
        assert r.success and r.settling_time is not None and r.settling_time < 140.0
        assert np.all(np.abs(r.final_errors) < 1e-3)
        assert 0 < r.max_abs_u <= 10.0 and r.control_effort > 0


def test_trivial_baselines_fail_and_are_reported() -> None:
    summary, records = evaluate(EvalConfig(policy="zero", episodes=3, seed=0, horizon=20.0))
    assert summary["success_rate"] == 0.0
    assert summary["settling_time_median"] is None
    assert all(r.control_effort == 0.0 and r.max_abs_u == 0.0 for r in records)


@pytest.mark.parametrize("policy", ["random", "reference"])
def test_evaluation_is_seeded_and_deterministic(policy: str) -> None:
    cfg = EvalConfig(policy=policy, episodes=2, seed=7, horizon=15.0, hold=1.0)
    a = evaluate(cfg)
    b = evaluate(cfg)
    assert a == b
    other = evaluate(EvalConfig(policy=policy, episodes=2, seed=8, horizon=15.0, hold=1.0))
    assert [r.goal for r in other[1]] != [r.goal for r in a[1]]


def test_same_episodes_for_every_policy() -> None:
    starts = {
        p: [(r.start, r.goal) for r in evaluate(EvalConfig(policy=p, episodes=3, seed=3, horizon=5.0, hold=1.0))[1]]
        for p in ("zero", "random", "reference")
    }
    assert starts["zero"] == starts["random"] == starts["reference"]


def test_cli_writes_json_and_csv_atomically(tmp_path: Path) -> None:
    out = tmp_path / "sub" / "zero.json"
    assert main(["--policy", "zero", "--episodes", "2", "--horizon", "5", "--hold", "1", "--out", str(out)]) == 0
    payload = json.loads(out.read_text())
    assert payload["summary"]["episodes"] == 2 and len(payload["episodes"]) == 2
    assert payload["config"]["policy"] == "zero"
    csv_lines = out.with_suffix(".csv").read_text().splitlines()
    assert len(csv_lines) == 3 and csv_lines[0].startswith("episode,seed,success")
    assert sorted(p.name for p in out.parent.iterdir()) == ["zero.csv", "zero.json"]  # no temp files left


def _save_ppo(path: Path, env_id: str) -> None:
    import gymnasium as gym
    from stable_baselines3 import PPO

    PPO("MlpPolicy", gym.make(env_id), n_steps=64, batch_size=32, seed=0, device="cpu").save(str(path))


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (lambda p: None, "does not exist"),
        (lambda p: p.write_bytes(b"not a zip at all"), "not a stable-baselines3 zip"),
        (lambda p: _save_ppo(p, "Underactuated2R-v0"), "is a PPO model"),
        (lambda p: _save_ppo(p, "Pendulum-v1"), "observations of shape"),
    ],
)
def test_bad_model_files_fail_before_any_episode(tmp_path: Path, make, match: str, capsys) -> None:  # type: ignore[no-untyped-def]
    model = tmp_path / "model.zip"
    make(model)
    algo = "sac" if match == "is a PPO model" else "ppo"
    out = tmp_path / "out.json"
    code = main(["--policy", f"{algo}:{model}", "--episodes", "1", "--out", str(out)])
    assert code == 2
    assert match in capsys.readouterr().err
    assert not out.exists()


def test_unknown_policy_and_bad_arguments(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["--policy", "lqr", "--out", str(tmp_path / "x.json")]) == 2
    assert "unknown policy" in capsys.readouterr().err
    assert main(["--policy", "zero", "--episodes", "0", "--out", str(tmp_path / "x.json")]) == 2
    assert main(["--policy", "zero", "--env-kwargs", "K=-1", "--out", str(tmp_path / "x.json")]) == 2
    assert "K must be" in capsys.readouterr().err
    assert not (tmp_path / "x.json").exists()


def test_parse_key_values() -> None:
    assert parse_key_values(["K=0.6", "goal=[0, 1]", "render_mode=rgb_array"]) == {
        "K": 0.6,
        "goal": [0, 1],
        "render_mode": "rgb_array",
    }
    with pytest.raises(ValueError, match="key=value"):
        parse_key_values(["K"])


def test_batched_rollout_equals_single_rollouts_for_the_controller() -> None:
    import gymnasium as gym

    from controllers import ThreePhaseController
    from underactuated_env.evaluation import rollout, rollout_batch

    def make() -> gym.Env:
        return gym.make("Underactuated2R-v0", terminate_on_success=False, max_episode_steps=400)

    seeds = [3, 4, 5]
    envs = [make() for _ in seeds]
    batch = rollout_batch(envs, ThreePhaseController.from_env(envs[0], robust=False), seeds)
    for seed, traj in zip(seeds, batch, strict=True):
        env = make()
        single = rollout(env, ThreePhaseController.from_env(env, robust=False), seed=seed)
        np.testing.assert_array_equal(traj.states, single.states)
        np.testing.assert_array_equal(traj.u, single.u)
        np.testing.assert_array_equal(traj.goal, single.goal)


def test_batched_rollout_freezes_envs_that_end_early() -> None:
    import gymnasium as gym

    from training.harness.baselines import ConstantPolicy
    from underactuated_env.evaluation import rollout_batch

    # full acceleration: the base speed passes 10 rad/s after 1 s (40 steps); a 20-step episode ends first
    envs = [gym.make("Underactuated2R-v0", max_episode_steps=k) for k in (20, 400)]
    short, long = rollout_batch(envs, ConstantPolicy(1.0), [0, 1])
    assert len(short.u) == 20 and short.truncated and not short.velocity_limit_exceeded
    assert short.terminated is False
    assert long.velocity_limit_exceeded and long.terminated and len(long.u) < 60


def test_results_do_not_depend_on_the_worker_count() -> None:
    from training.common.fanout import Options, open_pool

    cfg = EvalConfig(policy="random", episodes=6, seed=9, horizon=3.0, hold=1.0, batch_size=2)
    one = evaluate(cfg)
    with open_pool(Options(workers=2, progress=False)) as pool:  # a LocalCluster of two processes
        two = evaluate(cfg, pool)
    assert one == two


def test_evaluate_names_the_episodes_that_failed_and_writes_nothing(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from training.harness import evaluate as module

    real = module.run_episodes

    def flaky(cfg: EvalConfig, episodes: Any) -> Any:
        if 4 in episodes:
            raise RuntimeError("the policy crashed")
        return real(cfg, episodes)

    monkeypatch.setattr(module, "run_episodes", flaky)
    out = tmp_path / "eval.json"
    argv = ["--policy", "zero", "--episodes", "6", "--seed", "100", "--horizon", "3", "--hold", "1"]
    assert module.main([*argv, "--batch-size", "2", "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert "1 of 3 tasks failed (episodes 4-5 (seeds 104-105): RuntimeError: the policy crashed)" in err
    assert not out.exists() and not out.with_suffix(".csv").exists()


def test_the_tolerance_ladder_scores_a_known_error_history() -> None:
    """Errors that shrink by 10x at 10, 20 and 30 s (then stay): each rung settles when its decade starts."""
    from training.harness.evaluate import LADDER, EvalConfig, summarize
    from training.harness.scoring import record_episode
    from underactuated_env.evaluation import Trajectory

    times = np.arange(0.0, 60.0 + 1e-9, 0.5)
    level = np.where(times < 10, 0.5, np.where(times < 20, 0.07, np.where(times < 30, 7e-3, 7e-4)))
    states = np.zeros((len(times), 4))
    states[:, 3] = level * np.where(np.arange(len(times)) % 2, 1.0, -1.0)  # |dq2| = level, sign alternating
    n = len(times) - 1
    traj = Trajectory(times, states, np.zeros(2), np.zeros(n), np.zeros(n), np.zeros(n), False, True, False)
    cfg = EvalConfig(policy="zero", horizon=60.0, hold=10.0)
    record = record_episode(cfg, 0, 0, traj)
    assert record.settling_time_at == {"0.1": 10.0, "0.05": 20.0, "0.01": 20.0, "0.001": 30.0}
    assert record.closest_approach == pytest.approx(7e-4)
    late = record_episode(EvalConfig(policy="zero", horizon=60.0, hold=35.0), 0, 0, traj)  # 0.001 settles too late
    assert late.settling_time_at["0.001"] is None and late.settling_time_at["0.1"] == 10.0
    summary = summarize([record, late])
    assert list(summary["success_rate_at"]) == list(LADDER)
    assert summary["success_rate_at"] == {"0.1": 1.0, "0.05": 1.0, "0.01": 1.0, "0.001": 0.5}
    assert summary["settling_time_median_at"]["0.001"] == 30.0


class _Reached(Exception):
    """Raised in place of the rollout: the command got through argparse and every check before it."""


def _documented_evaluate_commands() -> list[str]:
    """Every ``python -m training.harness.evaluate ...`` in the README, the docs and the training modules' docstrings,
    its continuation lines joined; templates with placeholders left out."""
    root = Path(__file__).resolve().parents[3]
    files = [root / "README.md", *sorted((root / "docs").glob("*.md")), *sorted((root / "training").rglob("*.py"))]
    found = []
    for path in files:
        text = re.sub(r'"\s*\n\s*"', "", path.read_text())  # Python's implicit concatenation
        text = re.sub(r"\s*\\+\n\s*", " ", text).replace("\n", " ")  # continuations; prose wraps commands too
        for match in re.finditer(
            r"python -m training\.harness\.evaluate (--policy [^`\"#]*?)(?=`|\"|#|  | python -m|$)", text
        ):
            command = match.group(1).strip()
            # templates: placeholders ({a,b}, ..., [optional], POLICY, PATH, FILE) left out
            if not re.search(r"[{\[]|\.\.\.|\b[A-Z][A-Z_]{2,}\b", command):
                found.append(command)
    return found


def test_every_documented_evaluate_command_parses_and_passes_the_checks(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import training.harness.evaluate as module

    def reached(*args: object, **kwargs: object) -> None:
        raise _Reached

    monkeypatch.setattr(module, "evaluate", reached)
    monkeypatch.chdir(Path(__file__).resolve().parents[3])  # the --t-star files are the repo's
    commands = _documented_evaluate_commands()
    assert len(commands) >= 8
    for command in commands:
        argv = shlex.split(command)
        argv[argv.index("--out") + 1] = str(tmp_path / "out.json")  # every command must name one
        with pytest.raises(_Reached):
            main(argv)
