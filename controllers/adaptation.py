"""Online identification of the coupling constant K for model-based policies (model mismatch).

The elbow's equation is linear in K: ``ddq2 + u = -K (sin(q2) dq1^2 + cos(q2) u)``. Over one control
period of ``dt`` with the input ``u`` held, the trapezoidal rule on two successive measured states gives

    y = dq2[k+1] - dq2[k] + u dt,    phi = dt/2 (s[k] + s[k+1]),    s = sin(q2) dq1^2 + cos(q2) u,

and ``y ~= -K phi`` (error O(dt^3) per period). :class:`CouplingEstimator` keeps the least-squares sums
``sum phi y`` and ``sum phi^2`` per env, so ``K_hat = -sum(phi y) / sum(phi^2)``, and
:class:`AdaptiveCoupling` rebuilds the wrapped model-based policy on ``K_hat`` once enough motion has been
seen (``sum phi^2`` above ``excitation``) and ``K_hat`` differs from the K the policy plans with by more
than ``tolerance`` (relative). The rebuilt policy plans from the current state, as at an episode start.

The estimate is clipped into the env's declared range of K (``plant_K_range``: the designer's uncertainty
about the arm, never the episode's realization); :func:`adapt` reads it and wraps only when it is declared.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from controllers.observations import checked_arm, observation_rows
from underactuated_env.task import obs_to_state
from underactuated_env.validation import positive_finite

__all__ = ["AdaptiveCoupling", "CouplingEstimator", "adapt"]


class CouplingEstimator:
    """Least-squares estimate of K from measured transitions of one env (see the module docstring).

    ``dt`` [s] is the control period; ``K_range (low, high)`` clips the estimate.
    """

    def __init__(self, dt: float, K_range: tuple[float, float]) -> None:
        self.dt = positive_finite("dt", dt)
        low, high = (positive_finite("K_range", k) for k in K_range)
        if low > high:
            raise ValueError(f"K_range must be (low, high) with low <= high, got {K_range!r}")
        self.K_range = (low, high)
        self.phi_y = 0.0
        self.phi_phi = 0.0

    def add(self, before: NDArray[np.float64], u: float, after: NDArray[np.float64]) -> None:
        """One period: ``before``/``after (4,): q1, q2, dq1, dq2`` measured, ``u`` [rad/s^2] held between."""
        s0 = math.sin(before[1]) * before[2] ** 2 + math.cos(before[1]) * u
        s1 = math.sin(after[1]) * after[2] ** 2 + math.cos(after[1]) * u
        phi = 0.5 * self.dt * (s0 + s1)
        y = after[3] - before[3] + u * self.dt
        if math.isfinite(phi) and math.isfinite(y):
            self.phi_y += phi * y
            self.phi_phi += phi * phi

    @property
    def excitation(self) -> float:
        """``sum phi^2`` [rad^2/s^2]: how much the data constrain K."""
        return self.phi_phi

    def estimate(self) -> float | None:
        """``K_hat`` clipped into ``K_range``, or None before any excitation."""
        if self.phi_phi <= 0.0:
            return None
        return float(np.clip(-self.phi_y / self.phi_phi, *self.K_range))


@dataclass
class _Env:
    """One env's identification: its estimator, its policy, the K that policy plans with, the last (state, u)."""

    estimator: CouplingEstimator
    policy: Any
    K: float
    last: tuple[NDArray[np.float64], float] | None = None


class AdaptiveCoupling:
    """A model-based policy rebuilt on the identified K: ``make_policy(K)`` returns an SB3-``predict`` policy.

    ``K`` is the nominal coupling, ``dt`` [s], ``u_max`` [rad/s^2], ``max_velocity`` [rad/s] the env's;
    ``K_range`` the declared uncertainty. Per env index it keeps the last measured state and action, the
    estimator and its own policy (built on the nominal K at each episode start).
    """

    def __init__(
        self,
        make_policy: Callable[[float], Any],
        K: float,
        dt: float,
        u_max: float,
        max_velocity: float,
        K_range: tuple[float, float],
        excitation: float = 0.05,
        tolerance: float = 0.02,
    ) -> None:
        self.make_policy = make_policy
        self.K, self.dt, self.u_max, self.max_velocity = checked_arm(K, dt, u_max, max_velocity)
        self.K_range = CouplingEstimator(dt, K_range).K_range  # validated before anything is kept
        self.excitation = positive_finite("excitation", excitation)
        self.tolerance = positive_finite("tolerance", tolerance)
        self._envs: list[_Env] = []

    def reset(self) -> None:
        """Forget every env's data and policy (start of new episodes)."""
        self._envs = []

    def _fresh(self) -> _Env:
        return _Env(CouplingEstimator(self.dt, self.K_range), self.make_policy(self.K), self.K)

    def planning_K(self, j: int = 0) -> float:
        """The K env ``j``'s policy plans with now."""
        return self._envs[j].K

    def predict(
        self,
        observation: NDArray[Any],
        state: Any = None,
        episode_start: NDArray[Any] | None = None,
        deterministic: bool = False,
    ) -> tuple[NDArray[np.float32], Any]:
        """Actions ``(1,)`` or ``(n_envs, 1)`` in [-1, 1], one env at a time through its own policy."""
        obs, rows, starts = observation_rows(observation, self.max_velocity, episode_start)
        n = len(rows)
        if len(self._envs) != n:
            self._envs = [self._fresh() for _ in range(n)]
        for j in starts:
            self._envs[j] = self._fresh()
        measured, _ = obs_to_state(rows)
        actions = np.empty((n, 1), dtype=np.float32)
        for j in range(n):
            env = self._envs[j]
            if env.last is not None:
                env.estimator.add(*env.last, measured[j])
                K_hat = env.estimator.estimate()
                if (
                    K_hat is not None
                    and env.estimator.excitation >= self.excitation
                    and abs(K_hat - env.K) > self.tolerance * env.K
                ):
                    env.policy, env.K = self.make_policy(K_hat), K_hat
            action, _ = env.policy.predict(rows[j], deterministic=deterministic)
            actions[j] = np.clip(np.asarray(action, dtype=np.float32).reshape(1), -1.0, 1.0)
            env.last = (measured[j].copy(), float(actions[j, 0]) * self.u_max)
        return (actions[0] if obs.ndim == 1 else actions), state


def adapt(make_policy: Callable[[float], Any], env: gym.Env[Any, Any]) -> Any:
    """``make_policy(K)`` behind :class:`AdaptiveCoupling` when ``env`` declares ``plant_K_range``, else itself."""
    base: Any = env.unwrapped
    d = getattr(base, "disturbances", None)
    K_range = getattr(d, "plant_K_range", None) if d is not None else None
    if K_range is None:
        return make_policy(base.K)
    return AdaptiveCoupling(make_policy, base.K, base.dt, base.u_max, base.max_velocity, tuple(K_range))
