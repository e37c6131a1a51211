"""The Gymnasium env: API contract, reproducibility, bad input, checkers, registration."""

from __future__ import annotations

import math
import warnings
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env
from underactuated_env import Underactuated2REnv, integrator, obs_to_state, state_to_obs


def make(**kwargs: Any) -> Any:
    """``gym.make`` of the env, typed Any so that tests can read ``env.unwrapped``'s own attributes."""
    return gym.make("Underactuated2R-v0", **kwargs)


def test_make_without_prior_import_string_form() -> None:
    env = gym.make("underactuated_env:Underactuated2R-v0")
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    assert env.spec is not None and env.spec.max_episode_steps == underactuated_env.MAX_EPISODE_STEPS


def test_spaces() -> None:
    env = make()
    assert env.action_space == gym.spaces.Box(-1.0, 1.0, (1,), np.float32)
    space = env.observation_space
    assert isinstance(space, gym.spaces.Box) and space.dtype == np.float32 and space.shape == (10,)
    assert np.all(np.isfinite(space.low)) and np.all(np.isfinite(space.high))


def test_env_checkers_pass_without_warnings() -> None:
    from gymnasium.utils.env_checker import check_env as gym_check
    from stable_baselines3.common.env_checker import check_env as sb3_check

    for env_id in (*underactuated_env.ENV_IDS, underactuated_env.GOAL_ENV_ID):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            gym_check(gym.make(env_id).unwrapped)
            sb3_check(gym.make(env_id).unwrapped, warn=True)


def test_reset_options_fix_state_and_goal() -> None:
    env = make()
    state = [0.1, -0.2, 0.3, -0.4]
    obs, info = env.reset(seed=0, options={"state": state, "goal": [1.0, 2.0]})
    np.testing.assert_array_equal(env.unwrapped.state, state)
    np.testing.assert_array_equal(env.unwrapped.goal, [1.0, 2.0])
    s, g = obs_to_state(obs)
    np.testing.assert_allclose(s, state, atol=1e-6)
    np.testing.assert_allclose(g, [1.0, 2.0], atol=1e-6)
    np.testing.assert_array_equal(info["state"], state)


def test_goal_kwarg_fixes_goal_every_episode() -> None:
    env = make(goal=(0.5, -0.5))
    for seed in range(3):
        env.reset(seed=seed)
        np.testing.assert_allclose(env.unwrapped.goal, [0.5, -0.5])


def test_default_reset_distributions() -> None:
    env = make(init_velocity_range=0.3)
    states, goals = [], []
    env.reset(seed=0)
    for _ in range(400):
        env.reset()
        states.append(env.unwrapped.state.copy())
        goals.append(env.unwrapped.goal.copy())
    s, g = np.array(states), np.array(goals)
    assert np.all(np.abs(s[:, 2:]) <= 0.3) and np.abs(s[:, 2:]).max() > 0.25
    assert np.all(np.abs(s[:, :2]) <= np.pi) and np.abs(s[:, :2]).max() > 3.0
    assert np.all(np.abs(g) <= np.pi) and g.std(axis=0).min() > 1.5  # U[-pi, pi) has std 1.81


def test_paper_variant_settings() -> None:
    env: Any = gym.make("Underactuated2RPaper-v0")
    env.reset(seed=0)
    assert env.unwrapped.K == pytest.approx(0.5)
    np.testing.assert_allclose(env.unwrapped.goal, [0.0, math.pi / 4])


def test_exposed_attributes_and_kwargs() -> None:
    env = make(K=0.8, dt=0.05, u_max=3.0)
    u = env.unwrapped
    assert (u.K, u.dt, u.u_max) == (pytest.approx(0.8), 0.05, 3.0)
    assert u.state.shape == (4,) and u.goal.shape == (2,)


def test_step_follows_dynamics_and_scales_action() -> None:
    env = make(K=0.7, u_max=4.0)
    env.reset(seed=0, options={"state": [0.2, 0.3, 0.1, -0.1], "goal": [0.0, 0.0]})
    start = env.unwrapped.state.copy()
    _, _, _, _, info = env.step(np.array([0.5], dtype=np.float32))
    expected = integrator.step(start, 2.0, 0.7, env.unwrapped.dt)
    np.testing.assert_allclose(env.unwrapped.state, expected, atol=1e-12)
    assert info["u"] == pytest.approx(2.0)


def test_out_of_range_action_is_clipped() -> None:
    a, b = make(), make()
    for env in (a, b):
        env.reset(seed=1)
    a.step(np.array([5.0], dtype=np.float32))
    b.step(np.array([1.0], dtype=np.float32))
    np.testing.assert_array_equal(a.unwrapped.state, b.unwrapped.state)


def test_reward_and_info() -> None:
    env = make(angle_weight=2.0, velocity_weight=0.5, action_weight=0.1)
    env.reset(seed=0, options={"state": [0.0, 0.0, 0.0, 0.0], "goal": [0.0, 0.0]})
    _, reward, terminated, truncated, info = env.step(np.array([1.0], dtype=np.float32))
    e = info["errors"]
    assert reward == pytest.approx(-(2.0 * (e[0] ** 2 + e[1] ** 2) + 0.5 * (e[2] ** 2 + e[3] ** 2) + 0.1))
    assert set(info) >= {"is_success", "state", "goal", "errors", "velocity_limit_exceeded"}
    assert not terminated and not truncated


def test_success_terminates_within_tolerance() -> None:
    env = make(angle_tolerance=0.01, velocity_tolerance=0.01)
    env.reset(seed=0, options={"state": [1.0, 0.5, 0.0, 0.0], "goal": [1.0 + 0.005, 0.5 - 0.005]})
    _, _, terminated, _, info = env.step(np.zeros(1, dtype=np.float32))
    assert terminated and info["is_success"]
    env = make(angle_tolerance=0.01, velocity_tolerance=0.01, terminate_on_success=False)
    env.reset(seed=0, options={"state": [1.0, 0.5, 0.0, 0.0], "goal": [1.0, 0.5]})
    _, _, terminated, _, info = env.step(np.zeros(1, dtype=np.float32))
    assert info["is_success"] and not terminated


def test_truncation_only_by_time_limit() -> None:
    env = gym.make("Underactuated2R-v0", max_episode_steps=5)
    env.reset(seed=0, options={"state": [0.0, 1.0, 0.0, 0.0], "goal": [2.0, 2.0]})
    for i in range(5):
        _, _, terminated, truncated, _ = env.step(np.zeros(1, dtype=np.float32))
        assert not terminated
        assert truncated == (i == 4)


def test_same_seed_same_actions_identical_trajectories() -> None:
    def rollout(seed: int) -> np.ndarray:
        env = make()
        env.reset(seed=seed)
        env.action_space.seed(seed)
        out = []
        for _ in range(200):
            obs, *_ = env.step(env.action_space.sample())
            out.append(obs)
        return np.array(out)

    np.testing.assert_array_equal(rollout(7), rollout(7))
    assert not np.array_equal(rollout(7), rollout(8))


def test_obs_to_state_batched_and_single() -> None:
    rng = np.random.default_rng(0)
    states = np.concatenate([rng.uniform(-np.pi, np.pi, (20, 2)), rng.uniform(-5, 5, (20, 2))], axis=1)
    goals = rng.uniform(-np.pi, np.pi, (20, 2))
    obs = state_to_obs(states, goals)
    s, g = obs_to_state(obs)
    assert s.shape == (20, 4) and g.shape == (20, 2)
    np.testing.assert_allclose(s, states, atol=1e-6)
    np.testing.assert_allclose(g, goals, atol=1e-6)
    s1, _ = obs_to_state(obs[3])
    np.testing.assert_array_equal(s1, s[3])
    with pytest.raises(ValueError, match="shape"):
        obs_to_state(np.zeros(9))


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    ("action", "match"),
    [
        (np.array([np.nan], dtype=np.float32), "NaN"),
        (np.array([np.inf], dtype=np.float32), "NaN or inf"),
        (np.zeros(2, dtype=np.float32), "shape"),
        (np.zeros((1, 1), dtype=np.float32), "shape"),
    ],
)
def test_bad_action_raises_and_leaves_state_untouched(action: np.ndarray, match: str) -> None:
    env = Underactuated2REnv()
    env.reset(seed=0)
    before = env.state.copy()
    with pytest.raises(ValueError, match=match):
        env.step(action)
    np.testing.assert_array_equal(env.state, before)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"K": 0.0},
        {"K": -1.0},
        {"K": float("nan")},
        {"dt": 0.0},
        {"dt": float("inf")},
        {"u_max": -2.0},
        {"u_max": float("nan")},
        {"max_velocity": 0.0},
        {"goal": [0.0]},
        {"goal": [0.0, float("nan")]},
        {"render_mode": "ascii"},
        {"init_velocity_range": 20.0},
    ],
)
def test_bad_constructor_arguments_raise(kwargs: dict[str, object]) -> None:
    name = next(iter(kwargs))
    with pytest.raises(ValueError, match=name):
        Underactuated2REnv(**kwargs)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "options",
    [
        {"state": [0.0, 0.0, 0.0]},
        {"state": [0.0, 0.0, 0.0, float("nan")]},
        {"goal": [0.0, 0.0, 0.0]},
        {"goal": [float("inf"), 0.0]},
        {"state": [0.0, 0.0, 100.0, 0.0]},
        {"start": [0.0, 0.0, 0.0, 0.0]},
    ],
)
def test_bad_reset_options_raise(options: dict[str, object]) -> None:
    env = Underactuated2REnv()
    with pytest.raises(ValueError, match=r"options|state|goal|start"):
        env.reset(seed=0, options=options)


def test_velocity_blow_up_ends_episode_without_nan() -> None:
    env = make(max_velocity=2.0)
    obs, _ = env.reset(seed=0, options={"state": [0.0, 1.0, 1.9, 0.0], "goal": [0.0, 0.0]})
    for _ in range(200):
        obs, reward, terminated, _, info = env.step(np.ones(1, dtype=np.float32))
        assert np.all(np.isfinite(obs)) and math.isfinite(reward)
        assert env.observation_space.contains(obs)
        if terminated:
            break
    assert terminated and info["velocity_limit_exceeded"] and not info["is_success"]
    assert reward < -1000.0 + 1.0  # the penalty: ending early never pays


def test_random_actions_never_produce_nan() -> None:
    env = make()
    env.reset(seed=3)
    env.action_space.seed(3)
    for _ in range(3000):
        obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        assert np.all(np.isfinite(obs)) and math.isfinite(reward)
        if terminated or truncated:
            env.reset()
