"""The real-time controller's fallback: the reference steers where the planner finds no maneuver."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

pytest.importorskip("numba")

import underactuated_env  # noqa: F401  (registers the env ids)
from controllers.mpc.guide import Guide
from controllers.mpc.policy import MPCController
from controllers.three_phase import ThreePhaseController

DT = 0.025


def _episode(K: float, seed: int, seconds: float, guided: bool) -> tuple[bool, float, float]:
    """(velocity-limit stop, largest final error, time of the last step outside 1e-3) of ``MPCController``."""
    env = gym.make("Underactuated2R-v0", K=K, terminate_on_success=False, max_episode_steps=100_000)
    obs, _ = env.reset(seed=seed)
    controller = MPCController(K, DT, 10.0, guided=guided)
    last_out, start = 0.0, True
    for t in range(int(seconds / DT)):
        action, _ = controller.predict(obs, episode_start=np.array([start]))
        start = False
        obs, _, terminated, _, info = env.step(action)
        assert np.all(np.isfinite(obs))
        if np.abs(info["errors"]).max() >= 1e-3:
            last_out = (t + 1) * DT
        if terminated:
            return bool(info["velocity_limit_exceeded"]), float(np.abs(info["errors"]).max()), last_out
    return False, float(np.abs(info["errors"]).max()), last_out


def test_on_a_stiff_arm_the_reference_steers_where_holding_would_hit_the_velocity_limit() -> None:
    # K = 5, episode 60004: the planner finds no maneuver from the start; holding with the full input drives
    # the elbow through the velocity limit within half a second, the reference steers it to the goal
    limit, _, _ = _episode(5.0, 60004, 40.0, guided=False)
    assert limit
    limit, error, settled = _episode(5.0, 60004, 40.0, guided=True)
    assert not limit
    assert error < 1e-3 and settled < 35.0


def test_the_guide_hands_a_row_over_after_its_grace_or_at_once_when_fast_and_back_when_a_plan_flies() -> None:
    built: list[ThreePhaseController] = []

    def make() -> ThreePhaseController:
        built.append(ThreePhaseController(0.5, DT, 10.0))
        return built[-1]

    guide = Guide(make, retry=3, grace=2)
    no, yes = np.array([False, False]), np.array([True, False])
    fast = np.array([False, True])
    assert not guide.begin(2, no).any()
    guide.settle(~no, no, np.array([True, True]), fast)  # both failed: row 1 is fast, row 0 has its grace
    assert list(guide.guided) == [False, True]
    assert not guide.begin(2, no)[0]
    guide.settle(np.array([True, False]), no, yes, no)  # row 0's second failure in a row: handed over
    assert list(guide.guided) == [True, True]
    # at rest at q = (0, 0), the goal at (1, 0.5): the reference's alignment moves the base
    obs = np.tile([1.0, 0.0, 1.0, 0.0, 0.0, 0.0, np.cos(1.0), np.sin(1.0), np.cos(0.5), np.sin(0.5)], (2, 1))
    actions = guide.actions(obs, np.full((2, 1), 0.7, dtype=np.float32))
    assert np.all(actions != 0.7) and len(built) == 2  # the reference's actions, one controller per row
    # row 0 waits retry - 1 = 2 periods before the planner tries again, then a plan flies: it goes back
    assert list(guide.begin(2, no)) == [True, True]
    assert list(guide.begin(2, no)) == [True, False]
    skip = guide.begin(2, no)
    assert not skip[0]
    guide.settle(~skip, yes, no, no)
    assert list(guide.guided) == [False, True]
    guide.begin(2, np.array([False, True]))  # an episode's start hands a row back to the planner
    assert not guide.guided.any()
