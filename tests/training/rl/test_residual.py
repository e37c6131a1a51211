"""Residual RL (training.rl.residual): the expert plus a correction, its vector env, its training and loading."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import yaml

import underactuated_env  # noqa: F401
from training.harness.evaluate import EvalConfig, evaluate
from training.harness.registry import make_policy
from training.harness.robustness import CATEGORIES
from training.rl.residual import (
    RESIDUAL_OBS_DIM,
    ResidualPolicy,
    ResidualVecEnv,
    parse_residual,
    residual_features,
    robustness_mix,
)
from training.rl.train import main
from underactuated_env.wrappers import goal_relative


class Constant:
    """An 'agent' that always answers ``value`` (and records what it was shown)."""

    def __init__(self, value: float) -> None:
        self.value = value
        self.seen: list[np.ndarray] = []

    def predict(self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False):  # type: ignore[no-untyped-def]
        obs = np.asarray(observation)
        self.seen.append(obs.copy())
        return np.full((obs.shape[0], 1), self.value, dtype=np.float32), state


def _actions(policy: Any, seed: int, steps: int) -> np.ndarray:
    env = gym.make("Underactuated2R-v0")
    obs, _ = env.reset(seed=seed)
    state, start, out = None, np.ones(1, dtype=bool), []
    for _ in range(steps):
        action, state = policy.predict(obs, state=state, episode_start=start, deterministic=True)
        start = np.zeros(1, dtype=bool)
        out.append(np.asarray(action, dtype=np.float32).reshape(1))
        obs, *_ = env.step(out[-1])
    return np.array(out)


def test_zero_correction_is_the_expert_and_a_correction_is_scaled_and_clipped() -> None:
    env = gym.make("Underactuated2R-v0")
    expert_alone = _actions(make_policy("reference", env), seed=11, steps=300)
    zero = ResidualPolicy(make_policy("reference", env), Constant(0.0), scale=0.1, max_velocity=10.0)
    np.testing.assert_array_equal(_actions(zero, seed=11, steps=300), expert_alone)
    # a saturated correction of +5 counts as +1: 0.25 above the expert's action, clipped to [-1, 1]
    agent = Constant(5.0)
    pushed = ResidualPolicy(make_policy("reference", env), agent, scale=0.25, max_velocity=10.0)
    obs, _ = env.reset(seed=11)
    expert_action, _ = make_policy("reference", env).predict(obs, episode_start=np.ones(1, dtype=bool))
    action, _ = pushed.predict(obs, episode_start=np.ones(1, dtype=bool))
    assert action.shape == np.asarray(expert_action).shape
    assert action[0] == pytest.approx(min(1.0, float(expert_action[0]) + 0.25), abs=1e-6)
    # the agent saw the goal-relative observation and the expert's action
    shown = agent.seen[-1]
    assert shown.shape == (1, RESIDUAL_OBS_DIM)
    np.testing.assert_allclose(shown[0, :-1], goal_relative(obs[None], 10.0)[0], atol=1e-7)
    assert shown[0, -1] == pytest.approx(float(expert_action[0]))


def test_vec_env_applies_expert_plus_scaled_correction() -> None:
    from stable_baselines3.common.vec_env import DummyVecEnv

    make = [lambda: gym.make("Underactuated2R-v0")] * 2
    venv = ResidualVecEnv(DummyVecEnv(make), "reference", scale=0.2, penalty=3.0)
    plain = DummyVecEnv(make)  # the same episodes without the agent, for the rewards
    venv.seed(5)
    plain.seed(5)
    obs = np.asarray(venv.reset())
    plain.reset()
    assert obs.shape == (2, RESIDUAL_OBS_DIM) and venv.observation_space.contains(obs[0])
    for correction in (0.5, -1.0, 3.0):
        expert = obs[:, -1].copy()  # the expert's action for the observation shown
        step_obs, rewards, _, infos = venv.step(np.full((2, 1), correction, dtype=np.float32))
        obs = np.asarray(step_obs)
        applied = np.array([info["u"] for info in infos]) / 10.0
        total = np.clip(expert + 0.2 * np.clip(correction, -1, 1), -1, 1)
        np.testing.assert_allclose(applied, total, atol=1e-6)
        # the agent's reward is the env's for the same action, less 3 x its squared (clipped) correction
        _, env_rewards, _, _ = plain.step(total.reshape(2, 1).astype(np.float32))
        np.testing.assert_allclose(rewards, env_rewards - 3.0 * min(1.0, correction**2), rtol=1e-6)


def test_robustness_mix_is_each_category_at_its_middle_level() -> None:
    mix = robustness_mix()
    assert mix[0] == {} and len(mix) == 1 + len(CATEGORIES)
    for kwargs, cat in zip(mix[1:], CATEGORIES, strict=True):
        assert kwargs == cat.kwargs(cat.levels[1])


def test_features_shape_and_bad_residual_specs() -> None:
    obs = np.stack([gym.make("Underactuated2R-v0").reset(seed=s)[0] for s in range(3)])
    f = residual_features(obs, np.array([[0.1], [0.2], [0.3]]), 10.0)
    assert f.shape == (3, RESIDUAL_OBS_DIM) and f.dtype == np.float32
    np.testing.assert_allclose(f[:, -1], [0.1, 0.2, 0.3], rtol=1e-6)
    assert parse_residual("reference") == {"expert": "reference", "scale": 0.1, "penalty": 1.0}
    assert parse_residual("paper:0.5") == {"expert": "paper", "scale": 0.5, "penalty": 1.0}
    assert parse_residual("paper:0.5:0") == {"expert": "paper", "scale": 0.5, "penalty": 0.0}
    bad_specs = (
        ("ppo:0.1", "expert"),
        ("reference:0", "(0, 1]"),
        ("reference:x", "number"),
        ("reference:1:-1", ">= 0"),
    )
    for bad, words in (*bad_specs, ("reference:1:1:1", "EXPERT")):
        with pytest.raises(ValueError, match=words.replace("(", r"\(").replace("]", r"\]")):
            parse_residual(bad)


def test_residual_training_run_loads_as_the_expert_plus_the_agent(tmp_path: Path) -> None:
    from stable_baselines3 import PPO

    out = tmp_path / "residual"
    args = ["--algo", "ppo", "--residual", "reference:0.1", "--disturbance-mix", "robustness"]
    args += ["--total-timesteps", "128", "--seed", "1", "--out", str(out), "--n-envs", "8"]
    args += ["--eval-freq", "128", "--eval-episodes", "1", "--checkpoint-freq", "128", "--no-progress-bar"]
    args += ["--env-kwargs", "max_episode_steps=40", "--hyperparams", "n_steps=16", "batch_size=64", "n_epochs=1"]
    assert main(args) == 0
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["residual"] == {"expert": "reference", "scale": 0.1, "penalty": 1.0}
    assert config["normalize"] is False
    env = gym.make("Underactuated2R-v0")
    policy = make_policy(f"ppo:{out / 'model.zip'}", env)
    assert isinstance(policy, ResidualPolicy)
    agent = PPO.load(out / "model.zip", device="cpu")
    obs, _ = env.reset(seed=4)
    start = np.ones(1, dtype=bool)
    expert_action, _ = make_policy("reference", env).predict(obs, episode_start=start)
    correction, _ = agent.predict(residual_features(obs, expert_action, 10.0), deterministic=True)
    action, _ = policy.predict(obs, episode_start=start, deterministic=True)
    expected = np.clip(expert_action + 0.1 * np.clip(correction.reshape(1), -1, 1), -1, 1)
    np.testing.assert_allclose(action, expected, atol=1e-6)
    cfg = EvalConfig(policy=f"ppo:{out / 'model.zip'}", episodes=2, seed=0, horizon=5.0, hold=1.0)
    assert evaluate(cfg) == evaluate(cfg)


def test_an_untrained_residual_agent_corrects_nothing() -> None:
    from stable_baselines3 import PPO, SAC

    from training.rl.residual import start_as_expert

    obs = np.stack([gym.make("Underactuated2R-v0").reset(seed=s)[0] for s in range(4)])
    features = residual_features(obs, np.full((4, 1), 0.3), 10.0)
    env = gym.make("Underactuated2R-v0")
    assert (features.shape[1],) == env.observation_space.shape  # so a model built on env takes them
    for model in (PPO("MlpPolicy", env, device="cpu"), SAC("MlpPolicy", env, device="cpu")):
        before, _ = model.predict(features, deterministic=True)
        assert np.abs(before).max() > 1e-4  # a fresh network's mean is not 0 ...
        start_as_expert(model)
        after, _ = model.predict(features, deterministic=True)
        np.testing.assert_array_equal(after, np.zeros_like(after))  # ... after start_as_expert it is


def test_residual_refuses_a_wrapper(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    args = ["--algo", "ppo", "--residual", "reference", "--total-timesteps", "64", "--out", str(tmp_path / "r")]
    args += ["--env-wrapper", "underactuated_env.wrappers.GoalRelativeObservation"]
    assert main(args) == 2
    assert "--residual" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


def test_bias_probe_scores_like_the_harness_and_refuses_bad_input(capsys) -> None:  # type: ignore[no-untyped-def]
    from training.rl.residual import bias_probe
    from training.rl.residual import main as probe_main

    rates = bias_probe("reference", [0.0, 0.5], episodes=2, seed=10010, horizon=60.0)
    summary, _ = evaluate(EvalConfig(policy="reference", episodes=2, seed=10010, horizon=60.0, hold=10.0))
    assert rates[0.0] == summary["success_rate_coarse"]  # no bias: the harness's coarse success
    assert rates[0.5] == 0.0  # +5 rad/s^2 on every action: the base runs away
    assert probe_main(["--bias", "2"]) == 2 and "[-1, 1]" in capsys.readouterr().err
    assert probe_main(["--horizon", "5"]) == 2
