"""Delay compensation for model-based policies: predict the state the next action will act on.

An env with ``observation_delay = d_o`` shows at step ``t`` the measurement of ``x[t - d_o]``; with
``action_delay = d_a`` the plant applies at step ``k`` the action issued at ``k - d_a`` (``u = 0``
before). The action issued now first acts on ``x[t + d_a]``. :class:`LatencyCompensated` rolls the
observed state forward over those ``d_o + d_a`` steps with the known model and the actions still in
flight (a Smith predictor), and asks the wrapped policy what to do from the predicted state. With
the nominal plant the prediction is exact up to the observation's float32 rounding, so a delayed
closed loop equals the undelayed one shifted by ``d_a`` steps (``tests/test_latency.py``).

The delays are the env's declared ones (sensor and actuator latencies the designer knows), never
noise realizations; :func:`compensate` reads them from the env.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from controllers.layers import PolicyLayer
from underactuated_env import integrator
from underactuated_env.validation import nonnegative_int

__all__ = ["LatencyCompensated", "compensate"]


class LatencyCompensated(PolicyLayer):
    """``policy`` (SB3 ``predict``, observations ``(10,)`` or ``(n_envs, 10)``) behind a predictor for
    ``observation_delay`` and ``action_delay`` steps on the arm ``K``, ``dt`` [s], ``u_max``
    [rad/s^2], ``max_velocity`` [rad/s]. Keeps the actions it issued, per env index."""

    def __init__(
        self,
        policy: Any,
        K: float,
        dt: float,
        u_max: float,
        max_velocity: float,
        observation_delay: int = 0,
        action_delay: int = 0,
    ) -> None:
        super().__init__(policy, K, dt, u_max, max_velocity)
        self.observation_delay = nonnegative_int("observation_delay", observation_delay, 10_000)
        self.action_delay = nonnegative_int("action_delay", action_delay, 10_000)
        self.keep = self.observation_delay + self.action_delay  # only the last d_o + d_a inputs matter

    def predicted_state(self, j: int, observed: NDArray[np.float64]) -> NDArray[np.float64]:
        """Env ``j``'s state ``(4,)`` when its next action takes effect, from the observed (delayed) one."""
        t, d_o, d_a = self._steps[j], self.observation_delay, self.action_delay
        issued = self._issued[j]
        q1, q2, dq1, dq2 = observed.tolist()
        for k in range(max(0, t - d_o), t + d_a):  # applied at step k: the action issued at k - d_a
            u = issued[k - d_a - (t - len(issued))] if k >= d_a else 0.0
            q1, q2, dq1, dq2 = integrator.step_scalar(q1, q2, dq1, dq2, u, self.K, self.dt)
        return np.array([q1, q2, dq1, dq2])

    def _act(
        self,
        obs: NDArray[np.float64],
        rows: NDArray[np.float64],
        state: Any,
        episode_start: Any,
        deterministic: bool,
    ) -> tuple[NDArray[np.float32], Any]:
        """The wrapped policy's actions from the predicted states."""
        if self.keep == 0:
            return self.policy.predict(
                rows[0] if obs.ndim == 1 else rows,
                state=state,
                episode_start=episode_start,
                deterministic=deterministic,
            )
        x, goal = self.measured(rows)
        states = np.array([self.predicted_state(j, x[j]) for j in range(len(rows))])
        return self._predict_states(obs, states, goal, state, episode_start, deterministic)


def compensate(policy: Any, env: gym.Env[Any, Any]) -> Any:
    """``policy`` behind :class:`LatencyCompensated` for the env's declared delays, or itself if it has none."""
    base: Any = env.unwrapped
    d = getattr(base, "disturbances", None)
    d_o, d_a = (d.observation_delay, d.action_delay) if d is not None else (0, 0)
    if d_o == 0 and d_a == 0:
        return policy
    return LatencyCompensated(policy, base.K, base.dt, base.u_max, base.max_velocity, d_o, d_a)
