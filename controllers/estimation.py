"""State estimation for model-based policies: a Kalman filter on the measured state with the known input.

An env with ``observation_noise = s_o`` shows ``q1, q2, dq1, dq2`` plus independent Gaussian noise of
std ``s_o`` [rad, rad/s]; with ``actuator_noise = s_a`` the plant applies ``u + n``, ``n ~ N(0, s_a^2)``
[rad/s^2], held over the step. :class:`KalmanFiltered` keeps, per env index, an estimate of the state
and its covariance:

* predict: the estimate is stepped with the reduced model (:func:`underactuated_env.integrator.step_scalar`)
  and the input that acted, the covariance with the model linearized as two double integrators and the
  input noise entering through ``G = (dt^2/2, -c dt^2/2, dt, -c dt)``, ``c = 1 + K cos q2``: one noise,
  both joints. Along ``G`` the elbow's momentum ``p = c dq1 + dq2`` does not move, so the filter
  averages ``p`` (and ``q2 + c q1``) over many steps while it follows the base's random walk;
* update: the standard Kalman correction with all four coordinates measured (angles wrapped).

The wrapped policy sees the estimate, encoded as an observation. The noise levels are the env's
declared ones (the designer's sensor and actuator specification), never their realizations;
:func:`estimate` reads them. With delays declared too, the filter runs on the delayed measurements
(the input that acted between two of them is the one issued ``observation_delay + action_delay``
steps earlier) and the latency predictor (:mod:`controllers.latency`) is applied inside it.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from controllers.layers import PolicyLayer
from underactuated_env import integrator
from underactuated_env.dynamics import wrap_angle_scalar
from underactuated_env.validation import nonnegative_finite, nonnegative_int, positive_finite

__all__ = ["KalmanFiltered", "estimate"]

_VELOCITY_FLOOR = 1e-12
"""Process-noise variance [rad^2/s^2] per step added on each velocity, for what the linearization leaves out."""


class KalmanFiltered(PolicyLayer):
    """``policy`` (SB3 ``predict``, observations ``(10,)`` or ``(n_envs, 10)``) fed the filtered state.

    Args:
        policy: the policy to feed.
        K, dt, u_max, max_velocity: the arm (coupling, control period [s], input bound [rad/s^2],
            velocity bound [rad/s]).
        observation_noise: declared std of the measurement noise [rad, rad/s] (> 0).
        actuator_noise: declared std of the input noise [rad/s^2].
        input_floor: the filter assumes at least this input noise [rad/s^2], so that it keeps
            listening to the measurements when none is declared.
        observation_delay, action_delay: the env's declared delays [steps]: at step ``t`` the
            measurement is of the state at ``max(0, t - observation_delay)``, and the input that took it
            there from the one before was issued ``observation_delay + action_delay`` steps earlier
            (zero before the first).
    """

    def __init__(
        self,
        policy: Any,
        K: float,
        dt: float,
        u_max: float,
        max_velocity: float,
        observation_noise: float,
        actuator_noise: float = 0.0,
        input_floor: float = 0.01,
        observation_delay: int = 0,
        action_delay: int = 0,
    ) -> None:
        super().__init__(policy, K, dt, u_max, max_velocity)
        self.observation_noise = positive_finite("observation_noise", observation_noise)
        self.actuator_noise = nonnegative_finite("actuator_noise", actuator_noise)
        self.input_std = max(self.actuator_noise, nonnegative_finite("input_floor", input_floor))
        self.observation_delay = nonnegative_int("observation_delay", observation_delay, 10_000)
        self.action_delay = nonnegative_int("action_delay", action_delay, 10_000)
        self.delay = self.observation_delay + self.action_delay
        self.keep = self.delay + 1  # the input that acted between two measurements, and the ones in flight
        self._R = np.eye(4) * self.observation_noise**2
        self._F = np.eye(4)
        self._F[0, 2] = self._F[1, 3] = self.dt
        self._x: list[NDArray[np.float64] | None] = []
        self._P: list[NDArray[np.float64]] = []

    def _resize(self, n: int) -> None:
        self._x, self._P = [None] * n, [self._R.copy() for _ in range(n)]

    def _start_env(self, j: int) -> None:
        super()._start_env(j)
        self._x[j] = None

    def update(self, j: int, measured: NDArray[np.float64]) -> NDArray[np.float64]:
        """Env ``j``'s estimate ``(4,)`` after the measurement ``measured (4,)`` (q1, q2, dq1, dq2)."""
        x = self._x[j]
        if x is None:  # first measurement of the episode: take it as it is
            self._x[j], self._P[j] = measured.copy(), self._R.copy()
            return measured.copy()
        if self._steps[j] <= self.observation_delay:  # still the start's measurement: nothing moved
            prior, P = x, self._P[j]
            return self._correct(j, prior, P, measured)
        issued = self._issued[j]
        u = issued[-1 - self.delay] if len(issued) > self.delay else 0.0
        a, b, c1, d = x.tolist()
        q1, q2, dq1, dq2 = integrator.step_scalar(a, b, c1, d, u, self.K, self.dt)
        prior = np.array([q1, q2, dq1, dq2])
        c = 1.0 + self.K * math.cos(q2)
        h = self.dt
        g = np.array([0.5 * h * h, -0.5 * c * h * h, h, -c * h])
        P = self._F @ self._P[j] @ self._F.T + np.outer(g, g) * self.input_std**2
        P[2, 2] += _VELOCITY_FLOOR
        P[3, 3] += _VELOCITY_FLOOR
        return self._correct(j, prior, P, measured)

    def _correct(
        self, j: int, prior: NDArray[np.float64], P: NDArray[np.float64], measured: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """The Kalman update of env ``j`` from ``prior (4,)`` with covariance ``P (4, 4)``."""
        innovation = measured - prior
        innovation[0] = wrap_angle_scalar(float(innovation[0]))
        innovation[1] = wrap_angle_scalar(float(innovation[1]))
        gain = np.linalg.solve((P + self._R).T, P.T).T  # P (P + R)^-1
        estimate = prior + gain @ innovation
        self._P[j] = (np.eye(4) - gain) @ P
        self._x[j] = estimate
        return estimate.copy()

    def _act(
        self,
        obs: NDArray[np.float64],
        rows: NDArray[np.float64],
        state: Any,
        episode_start: Any,
        deterministic: bool,
    ) -> tuple[NDArray[np.float32], Any]:
        """The wrapped policy's actions from the filtered states."""
        measured, goal = self.measured(rows)
        estimates = np.array([self.update(j, measured[j]) for j in range(len(rows))])
        return self._predict_states(obs, estimates, goal, state, episode_start, deterministic)


def estimate(policy: Any, env: gym.Env[Any, Any]) -> Any:
    """``policy`` behind :class:`KalmanFiltered` for the env's declared observation noise, or itself if none."""
    base: Any = env.unwrapped
    d = getattr(base, "disturbances", None)
    if d is None or d.observation_noise == 0:
        return policy
    return KalmanFiltered(
        policy,
        base.K,
        base.dt,
        base.u_max,
        base.max_velocity,
        d.observation_noise,
        d.actuator_noise,
        observation_delay=d.observation_delay,
        action_delay=d.action_delay,
    )
