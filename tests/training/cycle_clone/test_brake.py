"""The push that brakes a fast elbow (``training.cycle_clone.brake``), checked on the env itself."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import underactuated_env  # noqa: F401
from training.cycle_clone import expert as clone_expert
from training.cycle_clone.brake import BRAKE_SPEED, MIN_GAIN, brake_push, push
from training.cycle_clone.network import DT, K_DEFAULT, U_MAX
from training.harness.registry import make_policy


def _fly_on_the_env(start: np.ndarray, goal: np.ndarray, actions: np.ndarray) -> np.ndarray:
    """The single env from ``start`` (absolute angles) through ``actions``; its last state."""
    env = gym.make("Underactuated2R-v0", terminate_on_success=False, max_episode_steps=10_000)
    env.reset(seed=0, options={"state": start, "goal": goal})
    for a in actions:
        _, _, terminated, _, info = env.step(np.array([a], dtype=np.float32))
        assert not terminated
    return np.asarray(info["state"])


def test_a_push_ends_with_the_base_at_rest_displaced() -> None:
    seg = push(7, 0.5, -1.0)
    assert seg.dtype == np.float32 and seg.shape == (14,)
    assert np.all(seg[:7] == -0.5) and np.all(seg[7:] == 0.5)
    end = _fly_on_the_env(np.array([0.0, 1.0, 0.0, 0.0]), np.array([0.0, 1.0]), seg)
    assert end[2] == pytest.approx(0.0, abs=1e-6)  # float32 actions: the two halves cancel to rounding
    assert end[0] == pytest.approx(-0.5 * U_MAX * (7 * DT) ** 2, rel=1e-6)


@pytest.mark.parametrize(("q2", "dq2"), [(2.0, 2.3), (-2.25, -1.6), (2.5, 0.9)])
def test_the_chosen_push_and_the_alignment_after_it_brake_the_elbow_on_the_env(q2: float, dq2: float) -> None:
    """What brake_push promises (|dq2| after push and alignment, at most 1 - MIN_GAIN of before), flown by the env."""
    row = np.array([0.0, q2, 0.0, dq2])
    found = brake_push(row, K_DEFAULT, DT, U_MAX, clone_expert.MAX_M)
    assert found is not None
    seg, left = found
    parsed = clone_expert.parse_segment(seg)
    assert parsed is not None and parsed[0] == 2.0  # a push
    assert left <= (1.0 - MIN_GAIN) * abs(dq2)
    goal = np.array([0.3, 0.0])
    start = np.array([goal[0], q2, 0.0, dq2])
    after = _fly_on_the_env(start, goal, seg)
    back = clone_expert.base_alignment(np.array([after[0] - goal[0], after[1], after[2], after[3]]))
    end = _fly_on_the_env(after, goal, back)
    assert abs(end[3]) == pytest.approx(left, abs=1e-6)
    assert clone_expert.aligned(np.array([[end[0] - goal[0], end[1], end[2], end[3]]]))[0]


def test_no_push_for_a_slow_elbow_or_where_none_brakes_enough() -> None:
    assert brake_push(np.array([0.0, 0.7, 0.0, 0.99 * BRAKE_SPEED]), K_DEFAULT, DT, U_MAX, clone_expert.MAX_M) is None
    assert brake_push(np.array([0.0, 0.7, 0.0, np.nan]), K_DEFAULT, DT, U_MAX, clone_expert.MAX_M) is None
    assert brake_push(np.array([0.0, 0.0, 0.0, 2.3]), K_DEFAULT, DT, U_MAX, clone_expert.MAX_M) is None  # cos q2 = 1


def test_the_braking_expert_labels_a_push_where_the_plain_one_does_not() -> None:
    x = np.array([[0.0, 2.0, 0.0, 2.3]])
    braking = clone_expert.CycleExpert("simulated", brake=True)(x, np.array([0.0]))[0]
    plain = clone_expert.CycleExpert("simulated")(x, np.array([0.0]))[0]
    parsed = clone_expert.parse_segment(braking)
    assert parsed is not None and parsed[0] == 2.0
    assert not np.array_equal(braking, plain)


def test_expert_options_are_parsed_and_bad_ones_refused() -> None:
    env = gym.make("Underactuated2R-v0")
    both = make_policy("cycleexpert:simulated+brake+memory", env).planner
    assert both.brake and isinstance(both.memory, clone_expert.GoalCrossings)
    assert not make_policy("cycleexpert:simulated+memory", env).planner.brake
    for bad in ("simulated+fast", "simulated+brake+brake", "sim+brake"):
        with pytest.raises(ValueError, match="expert must be one of"):
            make_policy(f"cycleexpert:{bad}", env)
