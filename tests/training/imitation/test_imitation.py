"""Demonstrations (training.imitation.collect), behaviour cloning and DAgger (training.imitation.bc)."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import yaml

import underactuated_env
from training.harness.registry import make_policy
from training.imitation import bc as imitation
from training.imitation import collect
from underactuated_env.task import state_to_obs

pytest.importorskip("minari")


@pytest.fixture(scope="module")
def reference_demos(tmp_path_factory: pytest.TempPathFactory) -> tuple[collect.CollectConfig, Path, list]:
    cfg = collect.CollectConfig(policy="reference", episodes=3, seed=20000, horizon=90.0, settled_for=0.5)
    episodes = collect.collect(cfg)
    out = tmp_path_factory.mktemp("datasets")
    return cfg, collect.write_dataset(cfg, episodes, out, "test/reference-v0"), episodes


def test_dataset_holds_the_rollouts_and_replays_on_a_fresh_env(reference_demos: tuple) -> None:
    cfg, path, episodes = reference_demos
    demos = collect.load_demonstrations(path)
    steps = [len(ep.actions) for ep in episodes]
    assert len(demos.actions) == sum(steps) and demos.observations.shape == (sum(steps), 10)
    assert np.bincount(demos.episode).tolist() == steps
    # noiseless: every observation is the encoding of its recorded true state
    env = cfg.make_env()
    goal0 = np.asarray(env.reset(seed=cfg.seed)[1]["goal"])
    first = demos.episode == 0
    np.testing.assert_array_equal(demos.observations[first], state_to_obs(demos.states[first], goal0, 10.0))
    # the recorded actions replayed from the same seed give the recorded observations, step for step
    obs, _ = env.reset(seed=cfg.seed)
    for k, action in enumerate(demos.actions[first]):
        np.testing.assert_array_equal(obs, demos.observations[first][k])
        obs, *_ = env.step(action)
    # the reference settles within 90 s on these seeds: each episode ends settled_for after it settled
    ep = episodes[0]
    assert ep.truncations[-1] and not ep.terminations.any()
    assert np.all(np.abs(underactuated_env.evaluation.goal_errors(ep.states[-20:], goal0)) < collect.SETTLE_TOLERANCE)


def test_writing_refuses_an_existing_dataset_and_leaves_it(reference_demos: tuple) -> None:
    cfg, path, episodes = reference_demos
    before = sorted((p.name, p.stat().st_size) for p in path.rglob("*"))
    with pytest.raises(FileExistsError, match="exists"):
        collect.write_dataset(cfg, episodes[:1], path.parent.parent, "test/reference-v0")
    assert sorted((p.name, p.stat().st_size) for p in path.rglob("*")) == before
    assert not list(path.parent.parent.glob(".collect-*"))  # no staging folder left behind


def test_collect_cli_checks_flags_before_work(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for argv in (
        ["--policy", "nonsense", "--out", str(tmp_path)],
        ["--policy", "zero", "--episodes", "0", "--out", str(tmp_path)],
        ["--policy", "zero", "--horizon", "-1", "--out", str(tmp_path)],
        ["--policy", "zero", "--env-kwargs", "K=-1", "--out", str(tmp_path)],
    ):
        assert collect.main(argv) == 2
    assert "error:" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())
    assert collect.main(["--policy", "zero", "--episodes", "2", "--horizon", "0.5", "--out", str(tmp_path)]) == 0
    demos = collect.load_demonstrations(tmp_path / "underactuated2r" / "zero-v0")
    assert len(demos.actions) == 2 * 20 and not demos.actions.any()


def _linear_expert(obs: np.ndarray) -> np.ndarray:
    """A known policy of the raw observation: a = 0.5 dq1 - 0.3 dq2 + 0.2 sin q2, inside [-1, 1] here."""
    o = np.asarray(obs, dtype=np.float64)
    return np.clip(0.5 * o[..., 4:5] - 0.3 * o[..., 5:6] + 0.2 * o[..., 3:4], -1, 1).astype(np.float32)


def _random_obs(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    states = np.column_stack([rng.uniform(-np.pi, np.pi, (n, 2)), rng.uniform(-1, 1, (n, 2))])
    return state_to_obs(states, rng.uniform(-np.pi, np.pi, (n, 2)))


def test_behaviour_cloning_recovers_a_known_policy() -> None:
    cfg = imitation.BCConfig(dataset="-", out="-", wrapper="none", net=(64, 64))
    model = imitation.make_learner(cfg)
    obs = _random_obs(4000, 0)
    untrained = model.predict(obs, deterministic=True)[0]
    history = imitation.behaviour_clone(
        model, obs, _linear_expert(obs), epochs=60, batch_size=256, learning_rate=3e-3, seed=0
    )
    test = _random_obs(1000, 1)
    error = np.mean((model.predict(test, deterministic=True)[0] - _linear_expert(test)) ** 2)
    assert np.mean((untrained - _linear_expert(obs)) ** 2) > 0.01  # the fit is not there from the start
    assert error < 1e-3
    assert history[-1]["mse"] < history[0]["mse"]


def test_dagger_labels_the_learners_own_states() -> None:
    cfg = imitation.BCConfig(dataset="-", out="-", wrapper="none", net=(32, 32))
    model = imitation.make_learner(cfg)
    env = gym.make("Underactuated2R-v0", max_episode_steps=15, terminate_on_success=False)
    labelled: list[np.ndarray] = []

    def label(obs: np.ndarray) -> np.ndarray:
        labelled.append(obs)
        return _linear_expert(obs)

    start = _random_obs(50, 2)
    obs, act, sizes = imitation.dagger(
        model, env, label, start, _linear_expert(start), rounds=2, episodes_per_round=2, seed=0,
        epochs=3, batch_size=32, learning_rate=1e-3,
    )  # fmt: skip
    assert sizes == [50 + 30, 50 + 60]  # each round adds the 2 x 15 states the learner visited
    # those states are the ones the env produced under the learner: replay round 0's first episode
    obs0, _ = env.reset(seed=0)
    np.testing.assert_array_equal(obs[50], obs0)
    np.testing.assert_array_equal(act[50:], _linear_expert(obs[50:]))
    assert sum(len(b) for b in labelled) == 60


def test_cloned_model_is_an_sb3_model_the_harness_loads(reference_demos: tuple, tmp_path: Path) -> None:
    _, path, _ = reference_demos
    assert imitation.main(["--dataset", str(path), "--out", str(tmp_path / "bc"), "--epochs", "1", "--net", "16"]) == 0
    env = gym.make("Underactuated2R-v0")
    policy = make_policy(f"ppo:{tmp_path / 'bc' / 'model.zip'}", env)  # read through its config's wrapper
    from stable_baselines3 import PPO

    raw = PPO.load(tmp_path / "bc" / "model.zip", device="cpu")
    obs = _random_obs(8, 3)
    seen = underactuated_env.wrappers.goal_relative(obs, 10.0)
    np.testing.assert_array_equal(policy.predict(obs, deterministic=True)[0], raw.predict(seen, deterministic=True)[0])
    assert imitation.main(["--dataset", str(tmp_path), "--out", str(tmp_path / "x")]) == 2  # not a dataset


def test_stateless_expert_answers_from_the_observation_alone() -> None:
    env = gym.make("Underactuated2R-v0")
    obs = np.stack([env.reset(seed=s)[0] for s in range(5)])
    label = imitation.stateless_expert("reference", env)
    first = label(obs)
    assert first.shape == (5, 1) and first.dtype == np.float32
    # each row is what a fresh controller does first from that state ...
    fresh = [make_policy("reference", env).predict(o, episode_start=np.ones(1, dtype=bool))[0] for o in obs]
    np.testing.assert_array_equal(first, np.array(fresh, dtype=np.float32).reshape(5, 1))
    # ... whatever was asked before and in whatever order (no plan survives a call)
    np.testing.assert_array_equal(label(obs[::-1])[::-1], first)
    np.testing.assert_array_equal(label(obs[2:3]), first[2:3])


def test_dagger_from_the_command_line(reference_demos: tuple, tmp_path: Path) -> None:
    _, path, _ = reference_demos
    out = tmp_path / "dagger"
    args = ["--dataset", str(path), "--out", str(out), "--epochs", "1", "--net", "16", "--dagger-rounds", "2"]
    args += ["--expert", "reference", "--dagger-episodes", "1", "--dagger-horizon", "0.5"]
    assert imitation.main(args) == 0
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["method"] == "DAgger" and config["expert"] == "reference"
    # each round adds the 20 states (0.5 s) of one learner episode to the cloned transitions
    assert config["dagger_sizes"] == [config["transitions"] + 20, config["transitions"] + 40]
    bad = ["--dataset", str(path), "--out", str(tmp_path / "x"), "--dagger-rounds", "1"]
    assert imitation.main(bad) == 2  # no expert to label with
    assert not (tmp_path / "x").exists()


def test_fine_tuning_starts_from_the_cloned_policy(reference_demos: tuple, tmp_path: Path) -> None:
    from stable_baselines3 import PPO

    from training.rl import train

    _, path, _ = reference_demos
    bc = tmp_path / "bc" / "model.zip"
    assert imitation.main(["--dataset", str(path), "--out", str(bc.parent), "--epochs", "1", "--net", "16"]) == 0
    wrapper = "underactuated_env.wrappers.GoalRelativeObservation"
    common = ["--algo", "ppo", "--total-timesteps", "64", "--n-envs", "1", "--no-progress-bar"]
    common += ["--eval-freq", "64", "--eval-episodes", "1", "--checkpoint-freq", "64"]
    net = "policy_kwargs=dict(net_arch=dict(pi=[16], vf=[16]))"
    out = tmp_path / "tuned"
    hyper = ["--hyperparams", net, "n_steps=64", "batch_size=64", "n_epochs=1", "learning_rate=1e-12"]
    assert train.main([*common, "--init-from", str(bc), "--env-wrapper", wrapper, "--out", str(out), *hyper]) == 0
    # a learning rate of 1e-12 leaves the start in place: the tuned policy acts as the cloned one
    obs = underactuated_env.wrappers.goal_relative(_random_obs(16, 5), 10.0)
    tuned = PPO.load(out / "model.zip", device="cpu").predict(obs, deterministic=True)[0]
    cloned = PPO.load(bc, device="cpu").predict(obs, deterministic=True)[0]
    np.testing.assert_allclose(tuned, cloned, atol=1e-6)
    assert yaml.safe_load((out / "config.yaml").read_text())["init_from"] == str(bc)
    # refused before anything is written: another wrapper, another network, a missing file
    for extra in (
        ["--init-from", str(bc), "--env-wrapper", "none", "--hyperparams", net],
        ["--init-from", str(bc), "--env-wrapper", wrapper, "--hyperparams", "policy_kwargs=dict(net_arch=[8])"],
        ["--init-from", str(tmp_path / "nope.zip"), "--env-wrapper", wrapper],
    ):
        assert train.main([*common, "--out", str(tmp_path / "bad"), *extra]) == 2
        assert not (tmp_path / "bad").exists()
