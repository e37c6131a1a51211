"""Training commands: a tiny-budget run per algorithm, save/load round trip, clear errors."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import yaml
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

import underactuated_env
from training.harness.evaluate import EvalConfig, evaluate
from training.harness.registry import make_policy
from training.rl.algorithms import algorithm_class, saved_algorithm
from training.rl.train import ALGOS, load_defaults, main


@pytest.mark.parametrize("algo", ALGOS)
def test_tiny_training_run_writes_everything_and_reloads(algo: str, tmp_path: Path) -> None:
    out = tmp_path / algo
    extra = (
        ["--hyperparams", "n_steps=64", "batch_size=64", "n_epochs=1"]
        if algo in ("ppo", "recurrentppo")
        else ["--hyperparams", "learning_starts=50", "batch_size=32"]
    )
    args = [
        "--algo",
        algo,
        "--total-timesteps",
        "256",
        "--seed",
        "3",
        "--out",
        str(out),
        "--n-envs",
        "2" if algo in ("ppo", "recurrentppo") else "1",
    ]
    args += ["--eval-freq", "128", "--eval-episodes", "1", "--checkpoint-freq", "128", "--no-progress-bar"]
    args += ["--env-kwargs", "max_episode_steps=40", *extra]
    assert main(args) == 0
    assert (out / "model.zip").is_file() and (out / "config.yaml").is_file()
    assert (out / "eval" / "evaluations.npz").is_file() and list((out / "checkpoints").glob("*.zip"))
    assert list((out / "tb").iterdir())
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert saved_algorithm(out / "model.zip") == algo
    assert config["algo"] == algo and config["seed"] == 3 and config["total_timesteps"] == 256
    assert (out / "vecnormalize.pkl").is_file() == bool(config["normalize"])
    # round trip: the harness's loader gives what SB3's own load (and the saved normalization) gives
    env = gym.make("Underactuated2R-v0")
    policy = make_policy(f"{algo}:{out / 'model.zip'}", env)
    obs = np.stack([env.reset(seed=s)[0] for s in range(5)])
    model = algorithm_class(algo).load(out / "model.zip", device="cpu")
    x: Any = obs
    if config["normalize"]:
        x = VecNormalize.load(str(out / "vecnormalize.pkl"), DummyVecEnv([lambda: env])).normalize_obs(obs)
    expected, _ = model.predict(x, deterministic=True)
    actions, _ = policy.predict(obs, deterministic=True)
    np.testing.assert_allclose(actions, expected, rtol=0, atol=1e-6)
    assert np.all(np.abs(actions) <= 1.0)
    # and the harness evaluates it, deterministically
    cfg = EvalConfig(policy=f"{algo}:{out / 'model.zip'}", episodes=2, seed=0, horizon=5.0, hold=1.0)
    assert evaluate(cfg) == evaluate(cfg)


def test_defaults_exist_for_every_algo_and_env() -> None:
    for algo in ALGOS:
        for env_id in underactuated_env.ENV_IDS:
            assert "policy" in load_defaults(algo, env_id)


def test_bad_arguments_fail_clearly(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["--algo", "ppo", "--env-id", "Nope-v9", "--total-timesteps", "10", "--out", str(tmp_path)]) == 2
    assert "Nope" in capsys.readouterr().err
    assert main(["--algo", "ppo", "--total-timesteps", "0", "--out", str(tmp_path)]) == 2
    assert main(["--algo", "ppo", "--total-timesteps", "10", "--env-kwargs", "K", "--out", str(tmp_path)]) == 2
    assert not (tmp_path / "model.zip").exists()


def test_her_on_the_goal_variant(tmp_path: Path) -> None:
    out = tmp_path / "her"
    args = ["--algo", "sac", "--env-id", "Underactuated2RGoal-v0", "--total-timesteps", "300", "--seed", "0"]
    args += ["--out", str(out), "--eval-freq", "1000", "--eval-episodes", "1", "--no-progress-bar"]
    args += ["--env-kwargs", "max_episode_steps=50", "--hyperparams", "learning_starts=120", "batch_size=32"]
    assert main(args) == 0
    from stable_baselines3 import HerReplayBuffer

    env = gym.make("Underactuated2RGoal-v0")
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["hyperparams"]["replay_buffer_class"] == "HerReplayBuffer"
    trained = SAC.load(out / "model.zip", env=env, device="cpu")  # HER needs the env to load
    assert trained.replay_buffer_class is HerReplayBuffer  # what was trained, not only what was written
    policy = make_policy(f"sac:{out / 'model.zip'}", env)
    obs, _ = env.reset(seed=0)
    action, _ = policy.predict(obs, deterministic=True)
    assert env.action_space.contains(np.asarray(action, dtype=np.float32))
    with pytest.raises(ValueError, match=r"does not fit this env|observations of shape"):
        make_policy(f"sac:{out / 'model.zip'}", gym.make("Underactuated2R-v0"))


def test_goal_variant_reward_and_episodes() -> None:
    goal_env = gym.make("Underactuated2RGoal-v0", angle_tolerance=0.1, velocity_tolerance=0.1)
    base_env = gym.make("Underactuated2R-v0")
    g_obs, _ = goal_env.reset(seed=4)
    b_obs, _ = base_env.reset(seed=4)
    np.testing.assert_array_equal(g_obs["observation"], b_obs)  # same episodes
    u: Any = goal_env.unwrapped
    achieved = np.array([[1, 0, 1, 0, 0, 0], [1, 0, np.cos(0.2), np.sin(0.2), 0, 0], [1, 0, 1, 0, 0.5, 0]])
    desired = np.tile([1.0, 0, 1, 0, 0, 0], (3, 1))
    np.testing.assert_array_equal(u.compute_reward(achieved, desired, None), [0.0, -1.0, -1.0])
    _, reward, *_ = goal_env.step(np.zeros(1, dtype=np.float32))
    assert reward in (0.0, -1.0)


def test_benchmark_suites_pick_up_committed_agents(tmp_path: Path) -> None:
    """Configurations with at least three seeds are on the leaderboard, on the env each was trained on;
    single runs and two-seed configurations are not (and are listed as such)."""
    from training.harness.leaderboard import committed_agents, single_runs, suite_policies
    from training.harness.suites import SUITES

    def run(folder: Path, env_id: str | None) -> None:
        folder.mkdir(parents=True)
        (folder / "model.zip").write_bytes(b"")
        if env_id is not None:
            (folder / "config.yaml").write_text(f"env_id: {env_id}\n")

    for k in range(3):
        run(tmp_path / "ppo" / "random" / f"seed-{k}", "Underactuated2R-v0")
        run(tmp_path / "sac" / "her" / f"seed-{k}", "Underactuated2RGoal-v0")
        run(tmp_path / "td3" / "Underactuated2RPaper-v0" / f"seed-{k}", None)  # env id from the run's name
    run(tmp_path / "ppo" / "curriculum", "Underactuated2R-v0")  # one run
    for k in range(2):
        run(tmp_path / "ppo" / "pair" / f"seed-{k}", "Underactuated2R-v0")  # two seeds
    for k in range(3):  # a learned planner of the default arm (model.pt): on every suite
        (tmp_path / "cycleclone" / "paper" / f"seed-{k}").mkdir(parents=True)
        (tmp_path / "cycleclone" / "paper" / f"seed-{k}" / "model.pt").write_bytes(b"")
    (tmp_path / "chunk" / "seed-0").mkdir(parents=True)  # a single run of one: not looked for
    (tmp_path / "chunk" / "seed-0" / "model.pt").write_bytes(b"")
    assert len(committed_agents(tmp_path)) == 12
    assert single_runs(tmp_path) == [tmp_path / "ppo" / "curriculum", tmp_path / "ppo" / "pair"]
    by_suite = {suite.name: suite_policies(suite, tmp_path) for suite in SUITES}
    random_goals = dict(by_suite["random goals"])
    assert list(random_goals)[:8] == ["reference", "optimal", "arcs", "mpc", "paper", "pd", "zero", "random"]
    assert random_goals[f"ppo:{tmp_path}/ppo/random/seed-2/model.zip"] == "Underactuated2R-v0"
    assert random_goals[f"sac:{tmp_path}/sac/her/seed-0/model.zip"] == "Underactuated2RGoal-v0"
    assert not any("curriculum" in spec or "pair" in spec for spec in random_goals)
    assert f"td3:{tmp_path}/td3/Underactuated2RPaper-v0/seed-1/model.zip" in dict(by_suite["paper goal"])
    for suite in SUITES:
        assert dict(by_suite[suite.name])[f"cycleclone:{tmp_path}/cycleclone/paper/seed-2/model.pt"] == suite.env_id
    assert len(by_suite["near goals"]) == len(by_suite["random goals"])


def test_leaderboard_writes_one_json_per_suite_and_policy_and_one_tidy_csv(tmp_path: Path) -> None:
    import csv

    from training.harness.leaderboard import main as leaderboard
    from training.harness.leaderboard_report import COLUMNS
    from training.harness.suites import SUITES

    out = tmp_path / "board"
    (tmp_path / "no-agents").mkdir()  # an empty agents folder: baselines only
    argv = ["--episodes", "1", "--horizon", "12", "--agents", str(tmp_path / "no-agents"), "--out", str(out)]
    assert leaderboard([*argv, "--workers", "1", "--policies", "reference", "paper", "zero", "random"]) == 0
    before = (out / "random-goals" / "reference.json").read_text()
    assert leaderboard([*argv, "--workers", "1", "--policies", "zero"]) == 0  # reruns zero, keeps the others
    assert (out / "random-goals" / "reference.json").read_text() == before
    rows = list(csv.DictReader((out / "leaderboard.csv").open()))
    assert len(rows) == len(SUITES) * 4 and list(rows[0]) == list(COLUMNS)
    assert [r["policy"] for r in rows[:4]] == ["reference", "paper", "zero", "random"]
    for row in rows:
        suite = next(s for s in SUITES if s.name == row["suite"])
        record = yaml.safe_load((out / suite.slug / f"{row['policy']}.json").read_text())  # JSON is YAML
        assert record["config"]["policy"] == row["spec"] and record["config"]["env_kwargs"] == suite.env_kwargs
        assert float(row["success_rate"]) == record["summary"]["success_rate"]
    text = (out / "leaderboard.md").read_text()
    assert "| random goals | `reference` |" in text
    ladder = record["summary"]["success_rate_at"]  # the last row's: its ladder cell quotes the file
    line = next(x for x in text.splitlines() if x.startswith(f"| {row['suite']} | `{row['policy']}` |"))
    assert " / ".join(f"{ladder[r]:.0%}" for r in ("0.1", "0.05", "0.01", "0.001")) in line
    for suite in SUITES:  # a success-against-tolerance figure per suite, linked from the table
        assert (out / suite.slug / "success_vs_tolerance.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"({suite.slug}/success_vs_tolerance.png)" in text
    with pytest.raises(SystemExit):  # argparse's usage error, nothing written
        leaderboard(["--episodes", "0", "--out", str(tmp_path / "other")])
    with pytest.raises(SystemExit):
        leaderboard([*argv[:-1], str(tmp_path / "other"), "--policies", "nosuch"])
    assert not (tmp_path / "other").exists()


def test_training_asks_sb3_for_the_steps_it_really_takes(tmp_path: Path) -> None:
    """PPO stops at the first whole rollout past the total; the run asks for exactly that many, so the
    progress bar's total (SB3's ``_total_timesteps``) is the number of steps taken."""
    out = tmp_path / "ppo"
    args = ["--algo", "ppo", "--total-timesteps", "100", "--n-envs", "1", "--out", str(out), "--no-progress-bar"]
    assert main([*args, "--hyperparams", "n_steps=64", "batch_size=32", "n_epochs=1"]) == 0
    model = PPO.load(out / "model.zip", device="cpu")
    assert model.num_timesteps == 128 and model._total_timesteps == 128
    assert yaml.safe_load((out / "config.yaml").read_text())["total_timesteps"] == 100  # what was asked, as given


def test_several_seeds_train_into_seed_folders_that_the_leaderboard_groups(tmp_path: Path) -> None:
    from training.harness.leaderboard import committed_agents, policy_name
    from training.harness.leaderboard_report import grouped_rows, seed_groups
    from training.harness.suites import SUITES

    out = tmp_path / "agents" / "ppo" / "tiny"
    args = ["--algo", "ppo", "--total-timesteps", "64", "--n-envs", "1", "--out", str(out), "--no-progress-bar"]
    assert main([*args, "--seeds", "4", "7", "--hyperparams", "n_steps=64", "batch_size=32", "n_epochs=1"]) == 0
    for k in (4, 7):
        assert yaml.safe_load((out / f"seed-{k}" / "config.yaml").read_text())["seed"] == k
        cost = json.loads((out / f"seed-{k}" / "training.json").read_text())
        assert cost["env_steps"] == 64 and 0 < cost["seconds"] < 600  # one rollout of 64 steps
    found = committed_agents(tmp_path / "agents", min_seeds=2)
    assert committed_agents(tmp_path / "agents") == []  # two seeds are not enough for the leaderboard
    assert [(algo, path.parent.name) for algo, _, path in found] == [("ppo", "seed-4"), ("ppo", "seed-7")]
    names = [policy_name(f"{algo}:{path}") for algo, _, path in found]
    assert names == ["ppo-tiny-seed-4", "ppo-tiny-seed-7"]
    assert seed_groups([*names, "ppo-other", "reference"]) == {"ppo-tiny": names}
    # three seeds with known success rates: at n = 3 the IQM trims nothing (the mean), and the bootstrap
    # interval over seeds spans the runs' range; one column per tolerance, coarsest first
    rates = [(1.0, 0.9, 0.4, 0.2), (1.0, 0.5, 0.4, 0.4), (0.7, 0.7, 0.7, 0.9)]
    summaries = [{"success_rate_at": dict(zip(("0.1", "0.05", "0.01", "0.001"), r, strict=True))} for r in rates]
    stored: list[Any] = [
        (SUITES[0], f"ppo-tiny-seed-{k}", {"policy": f"ppo:{out}/seed-{k}/model.zip"}, s)
        for k, s in zip((4, 7, 9), summaries, strict=True)
    ]
    (row,) = grouped_rows(stored)
    assert row.startswith(f"| {SUITES[0].name} | `ppo-tiny` | end-to-end | 3 | 64 steps, ")  # seed 4's cost
    assert row.endswith("| 90% [70%, 100%] | 70% [50%, 90%] | 50% [40%, 70%] | 50% [20%, 90%] |")
    assert main([*args, "--seeds", "1", "1"]) == 2  # repeated seeds are refused


def tiny_native_run(out: Path, wrapper: str, steps: int, seed: int, n_envs: int) -> int:
    """``training.rl.train`` of a tiny PPO on the native vector env behind ``underactuated_env.wrappers.<wrapper>``."""
    args = ["--algo", "ppo", "--total-timesteps", str(steps), "--seed", str(seed), "--n-envs", str(n_envs)]
    args += ["--vec-env", "native", "--out", str(out), "--eval-freq", str(steps // 2), "--eval-episodes", "1"]
    args += ["--no-progress-bar", "--env-wrapper", f"underactuated_env.wrappers.{wrapper}"]
    args += ["--env-kwargs", "max_episode_steps=20", "--hyperparams", "n_steps=64", "batch_size=64", "n_epochs=1"]
    return main(args)


def test_native_vector_env_training_shows_the_wrapper_and_reloads(tmp_path: Path) -> None:
    """``--vec-env native``: one native vector env behind the wrapper's transform; the saved model then acts
    through the harness on plain single envs as SB3's own load of it does."""
    from underactuated_env.wrappers import GoalRelativeObservation, goal_relative

    out = tmp_path / "native"
    assert tiny_native_run(out, "GoalRelativeObservation", steps=1024, seed=1, n_envs=16) == 0
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["vec_env"] == "native" and config["n_envs"] == 16
    model = PPO.load(out / "model.zip", device="cpu")
    assert model.num_timesteps == 1024 and model.observation_space.shape == (9,)
    env = gym.make("Underactuated2R-v0")
    obs = np.stack([env.reset(seed=s)[0] for s in range(4)])
    x = VecNormalize.load(str(out / "vecnormalize.pkl"), DummyVecEnv([lambda: GoalRelativeObservation(env)]))
    expected, _ = model.predict(x.normalize_obs(goal_relative(obs)), deterministic=True)
    actions, _ = make_policy(f"ppo:{out / 'model.zip'}", env).predict(obs, deterministic=True)
    np.testing.assert_allclose(actions, expected, rtol=0, atol=1e-6)


def test_native_training_env_transforms_every_observation_and_monitors_episodes() -> None:
    from training.rl.vec_env import NativeVecEnv, native_training_env
    from underactuated_env.wrappers import GoalRelativeObservation, goal_relative

    kwargs = {"max_episode_steps": 3, "init_velocity_range": 0.1}
    venv = native_training_env(4, 7, kwargs, GoalRelativeObservation)
    plain = NativeVecEnv(4, seed=7, max_episode_steps=3, init_velocity_range=0.1)
    assert venv.observation_space.shape == (9,) and kwargs == {"max_episode_steps": 3, "init_velocity_range": 0.1}
    np.testing.assert_array_equal(venv.reset(), goal_relative(np.asarray(plain.reset())))
    actions = np.random.default_rng(0).uniform(-1, 1, (3, 4, 1)).astype(np.float32)
    for k, a in enumerate(actions):
        obs, rewards, dones, infos = venv.step(a)
        p_obs, p_rewards, p_dones, p_infos = plain.step(a)
        np.testing.assert_array_equal(dones, p_dones)
        np.testing.assert_array_equal(obs, goal_relative(np.asarray(p_obs)))
        np.testing.assert_array_equal(rewards, p_rewards)
        if k == 2:  # the time limit: every sub-env ends, with its episode's return and length
            assert dones.all()
            for info, p_info in zip(infos, p_infos, strict=True):
                assert info["episode"]["l"] == 3
                shown = goal_relative(p_info["terminal_observation"])
                np.testing.assert_array_equal(info["terminal_observation"], shown)
    assert venv.get_attr("init_velocity_range") == [0.1] * 4


def test_native_vector_env_refuses_what_it_cannot_simulate(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    base = ["--algo", "ppo", "--total-timesteps", "64", "--vec-env", "native", "--out", str(tmp_path / "x")]
    assert main([*base, "--env-id", "Underactuated2RPaper-v0"]) == 2
    assert "--vec-env native" in capsys.readouterr().err
    assert main([*base, "--disturbance-mix", "robustness"]) == 2
    assert "--disturbance-mix" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_clock_wrapper_counts_time_the_same_on_single_and_native_envs() -> None:
    """The clock reads 2 pi t / period from each reset: on a single env, and on the native training env through
    terminations, time limits and SB3's resets (a sub-env ends at 3 steps, its next episode starts at 0)."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from training.rl.vec_env import native_training_env
    from underactuated_env.wrappers import CLOCK_PERIOD, GoalRelativeClockObservation

    env = GoalRelativeClockObservation(gym.make("Underactuated2R-v0"))
    assert env.observation_space.shape == (11,) and env.observation_space.contains(env.reset(seed=0)[0])
    for k in range(1, 5):
        obs = env.step(np.array([0.3], dtype=np.float32))[0]
        phase = 2 * np.pi * k * env.unwrapped.dt / CLOCK_PERIOD  # type: ignore[attr-defined]
        np.testing.assert_allclose(obs[-2:], [np.sin(phase), np.cos(phase)], atol=1e-7)
    np.testing.assert_allclose(env.reset(seed=1)[0][-2:], [0.0, 1.0])

    kwargs: dict[str, Any] = {"max_episode_steps": 3, "max_velocity": 1.0}  # some also end on the velocity limit
    venv = native_training_env(6, 5, kwargs, GoalRelativeClockObservation)

    def single(i: int) -> Any:
        return lambda: GoalRelativeClockObservation(gym.make("Underactuated2R-v0", **kwargs))

    ref = DummyVecEnv([single(i) for i in range(6)])
    ref.seed(5)
    np.testing.assert_array_equal(np.asarray(venv.reset()), np.asarray(ref.reset()))
    actions = np.random.default_rng(1).uniform(-1, 1, (10, 6, 1)).astype(np.float32)
    ended = 0
    for a in actions:
        v_obs, _, dones, infos = venv.step(a)
        r_obs, _, r_dones, r_infos = ref.step(a)
        np.testing.assert_array_equal(dones, r_dones)
        np.testing.assert_allclose(np.asarray(v_obs), np.asarray(r_obs), atol=1e-6)
        for info, r_info in zip(infos, r_infos, strict=True):
            if "terminal_observation" in r_info:
                np.testing.assert_allclose(info["terminal_observation"], r_info["terminal_observation"], atol=1e-6)
                ended += 1
    assert ended >= 12


def test_a_clocked_agent_acts_through_the_harness_with_the_time_it_trained_with(tmp_path: Path) -> None:
    """Trained behind the clock, the model is loaded by the harness, which counts each episode's steps in the
    policy state: its actions equal the model's own on the wrapper's observations, step by step."""
    from underactuated_env.wrappers import GoalRelativeClockObservation

    out = tmp_path / "clock"
    assert tiny_native_run(out, "GoalRelativeClockObservation", steps=512, seed=2, n_envs=8) == 0
    model = PPO.load(out / "model.zip", device="cpu")
    assert model.observation_space.shape == (11,)
    policy = make_policy(f"ppo:{out / 'model.zip'}", gym.make("Underactuated2R-v0"))
    plain = gym.make("Underactuated2R-v0")
    wrapped = GoalRelativeClockObservation(gym.make("Underactuated2R-v0"))
    norm = VecNormalize.load(str(out / "vecnormalize.pkl"), DummyVecEnv([lambda: wrapped]))
    obs, seen = plain.reset(seed=3)[0], wrapped.reset(seed=3)[0]
    state, start = None, np.ones(1, dtype=bool)
    for _ in range(30):
        action, state = policy.predict(obs[None], state=state, episode_start=start, deterministic=True)
        expected, _ = model.predict(norm.normalize_obs(seen[None]), deterministic=True)
        np.testing.assert_allclose(action, expected, rtol=0, atol=1e-6)
        start = np.zeros(1, dtype=bool)
        obs, seen = plain.step(action[0])[0], wrapped.step(action[0])[0]
    # a new episode: the harness flags its start and the clock starts again from zero
    obs, seen = plain.reset(seed=4)[0], wrapped.reset(seed=4)[0]
    action, state = policy.predict(obs[None], state=state, episode_start=np.ones(1, dtype=bool), deterministic=True)
    np.testing.assert_allclose(action, model.predict(norm.normalize_obs(seen[None]), deterministic=True)[0], atol=1e-6)
