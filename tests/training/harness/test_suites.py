"""The suites as data and the one sampler of their problems, checked against the envs' own resets."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from scipy import stats

import underactuated_env  # noqa: F401
from training.harness.suites import NEAR_GOALS, RANDOM_GOALS, SUITES, draw_problems, suite_named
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
