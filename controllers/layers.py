"""The layers a model-based policy is run behind, for what the env declares: their common base.

The env declares what a designer would know (``env.unwrapped.disturbances``: delays, noise levels, a range of
K), never the realizations. Each layer reads its part and wraps the policy inside it:

* :class:`controllers.adaptation.AdaptiveCoupling` identifies K (a declared ``plant_K_range``) and the elbow's
  friction, and rebuilds the policy on them;
* :class:`controllers.latency.LatencyCompensated` predicts the state the next action acts on (declared
  ``observation_delay`` / ``action_delay``);
* :class:`controllers.estimation.KalmanFiltered` filters the measured state (declared ``observation_noise``).

:func:`controllers.robust.declared_layers` stacks them in that order (identification inside, the filter
outside).

:class:`PolicyLayer` is their common base: SB3's ``predict`` on ``(10,)`` or ``(n_envs, 10)`` observations, the
inputs each env was issued (``u`` [rad/s^2], the last :attr:`PolicyLayer.keep` of them) and its step count,
both cleared where ``episode_start`` is set, and the hooks a layer fills in.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from controllers.observations import checked_arm, observation_rows
from underactuated_env.task import obs_to_state, state_to_obs

__all__ = ["PolicyLayer"]


class PolicyLayer:
    """A layer around ``policy`` on the arm ``K``, ``dt`` [s], ``u_max`` [rad/s^2], ``max_velocity`` [rad/s].

    Subclasses set :attr:`keep` (how many issued inputs each env remembers) and fill in
    :meth:`_start_env` (an env's episode starts) and :meth:`_act` (the actions from the measured states);
    :meth:`predict` does the checks, the bookkeeping per env index and the recording of what was issued.
    """

    keep: int = 0
    """Issued inputs kept per env (the newest last)."""

    def __init__(self, policy: Any, K: float, dt: float, u_max: float, max_velocity: float) -> None:
        self.policy = policy
        self.K, self.dt, self.u_max, self.max_velocity = checked_arm(K, dt, u_max, max_velocity)
        self._issued: list[list[float]] = []
        """Per env: the inputs [rad/s^2] issued this episode, oldest first (the last :attr:`keep`)."""
        self._steps: list[int] = []
        """Per env: steps taken this episode."""

    def reset(self) -> None:
        """Forget every env (start of new episodes), and reset the wrapped policy."""
        self._issued, self._steps = [], []
        self._resize(0)
        if hasattr(self.policy, "reset"):
            self.policy.reset()

    def _resize(self, n: int) -> None:
        """Per-env state for ``n`` envs, all at an episode's start (subclasses extend it)."""

    def _start_env(self, j: int) -> None:
        """Env ``j``'s episode starts (subclasses extend it; the issued inputs and steps are cleared here)."""
        self._issued[j], self._steps[j] = [], 0

    def _act(
        self,
        obs: NDArray[np.float64],
        rows: NDArray[np.float64],
        state: Any,
        episode_start: Any,
        deterministic: bool,
    ) -> tuple[NDArray[np.float32], Any]:
        """Actions for the checked observations (``obs`` as given, ``rows`` as ``(n, 10)``)."""
        raise NotImplementedError

    def predict(
        self,
        observation: NDArray[Any],
        state: Any = None,
        episode_start: NDArray[Any] | None = None,
        deterministic: bool = False,
    ) -> tuple[NDArray[np.float32], Any]:
        """Actions ``(1,)`` or ``(n_envs, 1)`` in [-1, 1]; ``episode_start`` ``(n_envs,)`` restarts those envs."""
        obs, rows, starts = observation_rows(observation, self.max_velocity, episode_start)
        n = len(rows)
        if len(self._steps) != n:
            self._issued, self._steps = [[] for _ in range(n)], [0] * n
            self._resize(n)
        for j in starts:
            self._start_env(j)
        actions, state = self._act(obs, rows, state, episode_start, deterministic)
        u = np.clip(np.asarray(actions, dtype=np.float64).reshape(n), -1.0, 1.0) * self.u_max
        for j in range(n):
            self._issued[j].append(float(u[j]))
            del self._issued[j][: max(0, len(self._issued[j]) - self.keep)]
            self._steps[j] += 1
        return np.asarray(actions, dtype=np.float32), state

    def _predict_states(
        self,
        obs: NDArray[np.float64],
        states: NDArray[np.float64],
        goal: NDArray[np.float64],
        state: Any,
        episode_start: Any,
        deterministic: bool,
    ) -> tuple[Any, Any]:
        """The wrapped policy's actions from states ``(n, 4)`` and goals ``(n, 2)``, encoded as observations."""
        seen = state_to_obs(states, goal, self.max_velocity).astype(np.float64)
        return self.policy.predict(
            seen[0] if obs.ndim == 1 else seen, state=state, episode_start=episode_start, deterministic=deterministic
        )

    @staticmethod
    def measured(rows: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``(states (n, 4), goals (n, 2))`` decoded from observation rows ``(n, 10)``."""
        return obs_to_state(rows)
