"""The delay predictor: a compensated delayed loop is the undelayed loop shifted by the action delay."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from numpy.typing import NDArray

from controllers.latency import LatencyCompensated, compensate
from underactuated_env import Underactuated2REnv
from underactuated_env.task import obs_to_state

START = np.array([0.3, 0.5, 0.0, 0.0])  # at rest: the u = 0 steps of an action delay leave it there
GOAL = np.array([1.2, 0.5])


class _PD:
    """A memoryless law of the observation: PD on the base joint plus a term in dq2 (moves both links)."""

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic: bool = False
    ) -> tuple[NDArray[np.float32], Any]:
        x, g = obs_to_state(np.asarray(observation, dtype=np.float64))
        e1 = np.angle(np.exp(1j * (x[..., 0] - g[..., 0])))
        u = -(6.0 * e1 + 3.0 * x[..., 2] + 0.5 * x[..., 3]) / 10.0
        return np.clip(u, -1, 1).astype(np.float32)[..., None], state


def _states(env: Underactuated2REnv, policy: Any, steps: int) -> NDArray[np.float64]:
    obs, _ = env.reset(seed=0, options={"state": START, "goal": GOAL})
    out = [env.state.copy()]
    for _ in range(steps):
        action, _ = policy.predict(obs)
        obs, *_ = env.step(action)
        out.append(env.state.copy())
    return np.array(out)


@pytest.mark.parametrize(("d_o", "d_a"), [(0, 1), (0, 2), (1, 0), (3, 0), (2, 1)])
def test_a_compensated_delayed_loop_is_the_undelayed_loop_shifted_by_the_action_delay(d_o: int, d_a: int) -> None:
    steps = 160
    plain = _states(Underactuated2REnv(), _PD(), steps)
    assert np.ptp(plain[:, 0]) > 0.5 and np.ptp(plain[:, 1]) > 0.1  # both links move
    env = Underactuated2REnv(observation_delay=d_o, action_delay=d_a)
    policy = LatencyCompensated(_PD(), env.K, env.dt, env.u_max, env.max_velocity, d_o, d_a)
    delayed = _states(env, policy, steps + d_a)
    assert np.array_equal(delayed[: d_a + 1], np.repeat(START[None], d_a + 1, axis=0))
    # equal up to the float32 rounding of the observation the prediction starts from
    assert np.max(np.abs(delayed[d_a:] - plain)) < 1e-5


def test_without_compensation_the_delay_changes_the_loop() -> None:
    """The property above is the predictor's doing: the bare law under a 2-step delay goes elsewhere."""
    steps = 160
    plain = _states(Underactuated2REnv(), _PD(), steps)
    bare = _states(Underactuated2REnv(action_delay=2), _PD(), steps + 2)
    assert np.max(np.abs(bare[2:] - plain)) > 1e-2


def test_batched_prediction_equals_single_envs_and_episode_start_clears_the_actions_in_flight() -> None:
    envs = [Underactuated2REnv(observation_delay=1, action_delay=1) for _ in range(3)]
    batched = LatencyCompensated(_PD(), 0.5, 0.025, 10.0, 10.0, 1, 1)
    singles = [LatencyCompensated(_PD(), 0.5, 0.025, 10.0, 10.0, 1, 1) for _ in envs]
    obs = np.array([e.reset(seed=i)[0] for i, e in enumerate(envs)])
    for k in range(60):
        start = np.array([k == 30, False, False])
        if k == 30:  # env 0 starts a new episode
            obs[0] = envs[0].reset(seed=9)[0]
            singles[0].reset()
        a, _ = batched.predict(obs, episode_start=start)
        for j, e in enumerate(envs):
            aj, _ = singles[j].predict(obs[j])
            assert np.array_equal(a[j], aj)
            obs[j] = e.step(a[j])[0]


def test_compensate_reads_the_declared_delays_and_refuses_bad_ones() -> None:
    policy = _PD()
    assert compensate(policy, Underactuated2REnv()) is policy
    wrapped = compensate(policy, Underactuated2REnv(observation_delay=2, action_delay=1))
    assert isinstance(wrapped, LatencyCompensated)
    assert (wrapped.observation_delay, wrapped.action_delay) == (2, 1)
    for bad in ({"observation_delay": -1}, {"action_delay": 1.5}, {"K": True}):
        args: dict[str, Any] = {"K": 0.5, **bad}
        with pytest.raises(ValueError, match=next(iter(bad))):
            LatencyCompensated(policy, dt=0.025, u_max=10.0, max_velocity=10.0, **args)
    with pytest.raises(ValueError, match="observation"):
        wrapped.predict(np.full(10, np.nan))
