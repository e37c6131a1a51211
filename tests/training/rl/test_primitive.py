"""The cycle primitive: one action = one periodic input profile of 1 s (underactuated_env.wrappers.CyclePrimitive)."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

import underactuated_env  # noqa: F401
from training.harness.registry import make_policy
from training.rl.train import main
from underactuated_env.wrappers import (
    CyclePrimitive,
    goal_relative,
    primitive_coefficients,
    primitive_inputs,
    primitive_steps,
)


def test_a_primitive_brings_the_base_to_rest_and_moves_the_elbow() -> None:
    """Over a whole primitive the sines and cosines sum to zero: the constant term alone acts on the base's
    speed (a double integrator), so from any speed the base ends at rest unless the inputs clip."""
    for params, dq1 in (([0.2, 0.3, -0.4], 0.7), ([0.0, 0.5, 0.3], -1.5), ([0.0, 0.0, 0.0], 2.0)):
        env = CyclePrimitive(gym.make("Underactuated2R-v0"))
        env.reset(seed=0, options={"state": [0.1, 0.4, dq1, 0.0], "goal": [0.0, 0.0]})
        assert env.steps_per_action == 40
        _, _, terminated, truncated, info = env.step(np.array(params, dtype=np.float32))
        assert not (terminated or truncated) and info["primitive_steps"] == 40
        assert abs(info["state"][2]) < 1e-6  # the inputs are float32
        assert abs(info["state"][1] - 0.4) > 1e-3  # the elbow did move


def test_the_wrapper_steps_the_env_through_the_primitive_and_sums_its_rewards() -> None:
    """The wrapper equals a plain env stepped by primitive_inputs: same final observation, reward = the sum."""
    params = np.array([0.5, -0.8, 0.7], dtype=np.float32)
    wrapped = CyclePrimitive(gym.make("Underactuated2R-v0"))
    plain = gym.make("Underactuated2R-v0")
    wrapped.reset(seed=3)
    start = plain.reset(seed=3)[0]
    obs, reward, *_ = wrapped.step(params)
    inputs = primitive_inputs(primitive_coefficients(params, start, plain), np.arange(40), 40)
    assert np.max(np.abs(inputs)) == 1.0  # this one clips
    total = 0.0
    for a in inputs:
        raw, r, *_ = plain.step(a)
        total += float(r)
    np.testing.assert_array_equal(obs, goal_relative(raw))
    assert reward == pytest.approx(total, rel=1e-12)


def test_an_episode_that_ends_inside_a_primitive_ends_the_step_there() -> None:
    env = CyclePrimitive(gym.make("Underactuated2R-v0", max_episode_steps=50))
    env.reset(seed=0)
    assert env.step(np.zeros(3, dtype=np.float32))[4]["primitive_steps"] == 40
    _, _, terminated, truncated, info = env.step(np.zeros(3, dtype=np.float32))
    assert truncated and not terminated and info["primitive_steps"] == 10


def test_bad_primitives_and_periods_are_refused_and_change_nothing() -> None:
    env = CyclePrimitive(gym.make("Underactuated2R-v0"))
    env.reset(seed=0)
    before = env.unwrapped.state.copy()  # type: ignore[attr-defined]
    with pytest.raises(ValueError, match="reset"):
        CyclePrimitive(gym.make("Underactuated2R-v0")).step(np.zeros(3, dtype=np.float32))
    for bad in ([0.0, np.nan, 0.0], [0.1, 0.2]):
        with pytest.raises(ValueError, match="3 finite numbers"):
            env.step(np.array(bad, dtype=np.float32))
    np.testing.assert_array_equal(env.unwrapped.state, before)  # type: ignore[attr-defined]
    with pytest.raises(ValueError, match="whole number"):
        primitive_steps(gym.make("Underactuated2R-v0", dt=0.03))


def test_native_vector_env_is_refused_for_a_primitive(tmp_path: Path) -> None:
    args = ["--algo", "ppo", "--vec-env", "native", "--out", str(tmp_path / "x"), "--total-timesteps", "64"]
    assert main([*args, "--env-wrapper", "underactuated_env.wrappers.CyclePrimitive"]) == 2
    assert not (tmp_path / "x").exists()


def test_a_primitive_agent_acts_through_the_harness_as_it_did_in_training(tmp_path: Path) -> None:
    """A PPO trained behind the wrapper, loaded by the harness and run step by step on the plain env, plays the
    primitive the model picks at each 1 s boundary (from the wrapper's view there), and starts afresh on a new
    episode: the plain env ends each primitive where the wrapper's env does, bit for bit."""
    out = tmp_path / "prim"
    args = ["--algo", "ppo", "--total-timesteps", "256", "--seed", "0", "--n-envs", "2", "--out", str(out)]
    args += ["--env-wrapper", "underactuated_env.wrappers.CyclePrimitive", "--eval-freq", "128"]
    args += ["--eval-episodes", "1", "--no-progress-bar", "--env-kwargs", "max_episode_steps=200"]
    assert main([*args, "--hyperparams", "n_steps=64", "batch_size=64", "n_epochs=1"]) == 0
    model = PPO.load(out / "model.zip", device="cpu")
    assert model.action_space.shape == (3,) and model.observation_space.shape == (9,)
    policy = make_policy(f"ppo:{out / 'model.zip'}", gym.make("Underactuated2R-v0"))
    wrapped = CyclePrimitive(gym.make("Underactuated2R-v0"))
    norm = VecNormalize.load(str(out / "vecnormalize.pkl"), DummyVecEnv([lambda: wrapped]))
    plain = gym.make("Underactuated2R-v0")
    state, start = None, np.ones(1, dtype=bool)
    for seed, steps in ((5, 100), (6, 120)):  # the first episode ends inside its third primitive
        obs, seen = plain.reset(seed=seed)[0], wrapped.reset(seed=seed)[0]
        start = np.ones(1, dtype=bool)  # the harness flags the new episode: its primitive starts afresh
        for k in range(steps):
            if k % 40 == 0:
                chosen, _ = model.predict(norm.normalize_obs(seen), deterministic=True)
            action, state = policy.predict(obs[None], state=state, episode_start=start, deterministic=True)
            start = np.zeros(1, dtype=bool)
            obs = plain.step(action[0])[0]
            if k % 40 == 39:
                seen = wrapped.step(chosen)[0]
                np.testing.assert_array_equal(goal_relative(obs), seen)
