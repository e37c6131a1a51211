"""The suites as data and the one sampler of their problems, checked against the envs' own resets."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from scipy import stats

from training.harness.baselines import BasePD
from training.harness.suites import (
    DIFFICULTY_LADDER,
    LADDER_STEERING,
    LADDER_TRAVEL,
    NEAR_GOALS,
    RANDOM_GOALS,
    SUITE_GROUPS,
    SUITES,
    draw_problems,
    suite_named,
)
from underactuated_env import Underactuated2REnv
from underactuated_env.dynamics import wrap_angle
from underactuated_env.task import obs_to_state


def _env_problems(suite_kwargs: dict[str, Any], n: int) -> tuple[np.ndarray, np.ndarray]:
    """Starts in the goal's frame and elbow goals from ``n`` resets of the suite's env."""
    env = gym.make(RANDOM_GOALS.env_id, **suite_kwargs)
    rows = []
    for seed in range(n):
        obs, _ = env.reset(seed=seed)
        rows.append(obs)
    state, goal = obs_to_state(np.array(rows, dtype=np.float64))
    state[:, 0] = wrap_angle(state[:, 0] - goal[:, 0])
    return state, goal[:, 1]


@pytest.mark.parametrize(("suite", "near_fraction"), [(RANDOM_GOALS, 0.0), (NEAR_GOALS, 1.0)])
def test_the_sampler_draws_what_the_suites_env_draws(suite: object, near_fraction: float) -> None:
    """Kolmogorov-Smirnov on each coordinate, 1500 draws against 1500 resets (p > 1e-3 each)."""
    x, g2 = draw_problems(np.random.default_rng(0), 1500, near_fraction)
    env_x, env_g2 = _env_problems(suite.env_kwargs, 1500)  # type: ignore[attr-defined]
    for k in range(4):
        if np.ptp(env_x[:, k]) == 0.0:  # at rest: both must be exactly zero
            assert np.all(x[:, k] == 0.0)
            continue
        assert stats.ks_2samp(x[:, k], env_x[:, k]).pvalue > 1e-3, k
    assert stats.ks_2samp(wrap_angle(x[:, 1] - g2), wrap_angle(env_x[:, 1] - env_g2)).pvalue > 1e-3


def test_the_sampler_is_reproducible_and_checks_its_share() -> None:
    a = draw_problems(np.random.default_rng(4), 50, 0.3)
    b = draw_problems(np.random.default_rng(4), 50, 0.3)
    np.testing.assert_array_equal(a[0], b[0])
    with pytest.raises(ValueError, match="near_fraction"):
        draw_problems(np.random.default_rng(0), 5, 1.5)


def test_suites_are_found_by_name_or_slug() -> None:
    assert suite_named("near-goals") is NEAR_GOALS and suite_named("random goals") is RANDOM_GOALS
    assert [s.slug for s in SUITES] == ["random-goals", "paper-goal", "near-goals"]
    with pytest.raises(ValueError, match=r"unknown suite 'far'.*near-goals"):
        suite_named("far")


def test_ladder_goals_lie_their_steering_range_off_the_first_order_line() -> None:
    """L0-L3: the base travels at most LADDER_TRAVEL and the elbow goal lies within the rung's steering range of
    q2 - (1 + K cos q2) a (on it for L0); the offsets fill the range; every rung starts at rest."""
    for k, steering in enumerate(LADDER_STEERING):
        env = gym.make(DIFFICULTY_LADDER[k].env_id, **DIFFICULTY_LADDER[k].env_kwargs)
        offsets = []
        for seed in range(200):
            env.reset(seed=seed)
            base = env.unwrapped
            assert isinstance(base, Underactuated2REnv)
            q1, q2, dq1, dq2 = base.state
            travel = wrap_angle(base.goal[0] - q1)
            offsets.append(wrap_angle(base.goal[1] - (q2 - (1.0 + base.K * np.cos(q2)) * travel)))
            assert abs(travel) <= LADDER_TRAVEL and dq1 == dq2 == 0.0
        offsets_a = np.abs(np.array(offsets))
        if steering == 0.0:
            assert offsets_a.max() < 1e-12
        else:
            assert offsets_a.max() <= steering + 1e-12 and offsets_a.max() > 0.9 * steering
    assert DIFFICULTY_LADDER[-1].env_kwargs == {"init_velocity_range": 0.0}  # L4: goals anywhere
    assert [s.slug for s in SUITE_GROUPS["ladder"]] == [f"ladder-L{k}" for k in range(5)]
    assert suite_named("ladder-L2") is DIFFICULTY_LADDER[2]


@pytest.mark.parametrize(("steering", "drift"), [(0.0, False), (0.2, True)])
def test_a_base_feedback_reaches_the_line_and_never_leaves_it(steering: float, drift: bool) -> None:
    """The physics the ladder rests on: a smooth feedback on the base alone (``pd``) moves the arm along the
    first-order line. With a short travel (0.05 rad, second-order drift ~1e-3) it lands on an L0 goal within
    0.01 rad in the elbow, and misses a goal 0.2 rad off the line by about that offset (it cannot steer)."""
    env = gym.make("Underactuated2R-v0", goal_range=0.05, steering_range=steering, init_velocity_range=0.0)
    assert isinstance(env.unwrapped, Underactuated2REnv)
    policy = BasePD(env.unwrapped.u_max)
    misses, offsets = [], []
    for seed in range(8):
        obs, _ = env.reset(seed=seed)
        base = env.unwrapped
        assert isinstance(base, Underactuated2REnv)
        q1, q2 = base.state[:2]
        travel = wrap_angle(base.goal[0] - q1)
        offsets.append(abs(wrap_angle(base.goal[1] - (q2 - (1.0 + base.K * np.cos(q2)) * travel))))
        for _ in range(600):  # 15 s: the PD (wn = 1 rad/s, critically damped) has long settled
            action, _ = policy.predict(obs)
            obs, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                break
        misses.append(abs(info["errors"][1]))
    misses_a, offsets_a = np.array(misses), np.array(offsets)
    if drift:
        np.testing.assert_allclose(misses_a, offsets_a, atol=0.01)
        assert offsets_a.max() > 0.1
    else:
        assert misses_a.max() < 0.01
