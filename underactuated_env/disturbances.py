"""Disturbances of the single env: model mismatch, actuator and sensor noise, delays, impulses, friction.

:class:`Disturbances` is the validated configuration (all off by default); :class:`DisturbedPlant`
is one episode of the disturbed plant: what was drawn at reset (the plant's K, the impulse times) and
the delay lines. Everything random comes from the env's generator, in a fixed order, so
``reset(seed=...)`` reproduces an episode. Units: K [-], u [rad/s^2], angles [rad], velocities
[rad/s], friction [1/s], delays [steps], times [s].
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from underactuated_env import dynamics, integrator
from underactuated_env.params import ArmParameters
from underactuated_env.validation import finite_vector, nonnegative_finite, nonnegative_int

__all__ = ["Disturbances", "DisturbedPlant"]

Obs = NDArray[np.float32]

MAX_DELAY = 10_000
"""Longest observation or action delay [steps] (250 s at the default period)."""
MAX_IMPULSES = 10_000
"""Most impulses per episode."""


@dataclass(frozen=True)
class Disturbances:
    """The env's disturbance arguments (see its docstring's Disturbances table), validated."""

    plant_K_range: tuple[float, float] | None = None
    actuator_noise: float = 0.0
    observation_noise: float = 0.0
    observation_delay: int = 0
    action_delay: int = 0
    impulse_count: int = 0
    impulse_magnitude: float = 0.0
    impulse_window: tuple[float, float] = (5.0, 30.0)
    elbow_friction: float = 0.0

    @classmethod
    def validated(
        cls,
        plant_K_range: Sequence[float] | None = None,
        actuator_noise: float = 0.0,
        observation_noise: float = 0.0,
        observation_delay: int = 0,
        action_delay: int = 0,
        impulse_count: int = 0,
        impulse_magnitude: float = 0.0,
        impulse_window: Sequence[float] = (5.0, 30.0),
        elbow_friction: float = 0.0,
    ) -> Disturbances:
        """The configuration from the env's keyword arguments; ``ValueError`` naming a bad one."""
        k_range = None
        if plant_K_range is not None:
            low, high = finite_vector("plant_K_range", plant_K_range, 2).tolist()
            if not 0 < low <= high:
                raise ValueError(f"plant_K_range must be (low, high) with 0 < low <= high, got {plant_K_range!r}")
            k_range = (low, high)
        start, end = finite_vector("impulse_window", impulse_window, 2).tolist()
        if not 0 <= start <= end:
            raise ValueError(f"impulse_window must be (start, end) [s] with 0 <= start <= end, got {impulse_window!r}")
        return cls(
            plant_K_range=k_range,
            actuator_noise=nonnegative_finite("actuator_noise", actuator_noise),
            observation_noise=nonnegative_finite("observation_noise", observation_noise),
            observation_delay=nonnegative_int("observation_delay", observation_delay, MAX_DELAY),
            action_delay=nonnegative_int("action_delay", action_delay, MAX_DELAY),
            impulse_count=nonnegative_int("impulse_count", impulse_count, MAX_IMPULSES),
            impulse_magnitude=nonnegative_finite("impulse_magnitude", impulse_magnitude),
            impulse_window=(start, end),
            elbow_friction=nonnegative_finite("elbow_friction", elbow_friction),
        )

    @property
    def active(self) -> bool:
        """Whether any disturbance is on."""
        return bool(
            self.plant_K_range is not None
            or self.actuator_noise
            or self.observation_noise
            or self.observation_delay
            or self.action_delay
            or (self.impulse_count and self.impulse_magnitude)
            or self.elbow_friction
        )


class DisturbedPlant:
    """One episode of the disturbed plant for an env with arm ``params`` and control period ``dt`` [s]."""

    def __init__(self, config: Disturbances, params: ArmParameters, dt: float) -> None:
        self.config = config
        self.dt = dt
        self.nominal = params
        self.params = params
        """The plant's arm this episode (another K under ``plant_K_range``)."""
        self.impulse_schedule: dict[int, float] = {}
        """Step number -> dq2 kick [rad/s], applied at the end of that step."""
        self._observations: deque[Obs] = deque()
        self._actions: deque[float] = deque()

    @property
    def K(self) -> float:
        """The plant's K this episode."""
        return self.params.K

    def reset(self, rng: np.random.Generator, obs: Obs, measure: Callable[[Obs], Obs]) -> Obs:
        """Draw the episode's plant K and impulses, then the first measurement; returns the first observation."""
        c = self.config
        self.params = self.nominal
        if c.plant_K_range is not None:
            self.params = ArmParameters.from_K(float(rng.uniform(*c.plant_K_range)))
        self.impulse_schedule = {}
        if c.impulse_count and c.impulse_magnitude:
            times = rng.uniform(*c.impulse_window, size=c.impulse_count)
            signs = rng.choice((-1.0, 1.0), size=c.impulse_count)
            for t, sign in zip(times.tolist(), signs.tolist(), strict=True):
                k = max(1, round(t / self.dt))  # applied at the end of step k
                self.impulse_schedule[k] = self.impulse_schedule.get(k, 0.0) + sign * c.impulse_magnitude
        obs = measure(obs)
        self._observations = deque([obs] * (c.observation_delay + 1), maxlen=c.observation_delay + 1)
        self._actions = deque([0.0] * c.action_delay, maxlen=c.action_delay + 1)
        return obs.copy()

    def step(
        self, rng: np.random.Generator, t: int, u: float, q1: float, q2: float, dq1: float, dq2: float
    ) -> tuple[float, float, tuple[float, float, float, float]]:
        """Step ``t`` -> ``t + 1`` with commanded ``u``: delayed, noisy input; plant K; friction; impulse.

        Returns the applied ``u``, the torque realizing it [N m] and the next state.
        """
        c = self.config
        self._actions.append(u)
        u = self._actions.popleft()  # the command from action_delay steps ago (0 before)
        if c.actuator_noise:
            u += float(rng.normal(0.0, c.actuator_noise))
        friction = c.elbow_friction
        tau = dynamics.linearizing_torque_scalar(q2, dq1, dq2, u, self.params, friction)
        nq1, nq2, ndq1, ndq2 = integrator.step_scalar(q1, q2, dq1, dq2, u, self.K, self.dt, friction)
        ndq2 += self.impulse_schedule.get(t + 1, 0.0)
        return u, tau, (nq1, nq2, ndq1, ndq2)

    def observe(self, measurement: Obs) -> Obs:
        """Queue this step's measurement; the observation is the one from ``observation_delay`` steps ago."""
        self._observations.append(measurement)
        return self._observations[0].copy()
