"""Observation transforms for learned agents.

:class:`GoalRelativeObservation` re-expresses the env's observation in the frame of the goal;
:class:`GoalRelativeClockObservation` adds a clock (time since the reset) to it.
The dynamics do not depend on ``q1`` (rotating the whole arm changes nothing), so a policy
only needs the base joint's error; the elbow's absolute angle does matter (the coupling
``K sin q2``, ``K cos q2``). The transform is a pure function of the observation
(:func:`goal_relative`), so an agent trained behind the wrapper is evaluated on the plain
env by applying the same function to what it sees (``training.policies`` does).
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import ArrayLike, NDArray

from underactuated_env.task import obs_to_state

__all__ = [
    "CLOCK_PERIOD",
    "RELATIVE_OBS_DIM",
    "GoalRelativeClockObservation",
    "GoalRelativeObservation",
    "clock_features",
    "goal_relative",
    "load_wrapper",
]

RELATIVE_OBS_DIM = 9


def goal_relative(obs: ArrayLike, max_velocity: float = 10.0) -> NDArray[np.float32]:
    """``(..., 10)`` env observations -> ``(..., 9)`` goal-relative ones, float32.

    Order: ``cos e1, sin e1, cos e2, sin e2, cos q2, sin q2, dq1 / v, dq2 / v, |e| / pi``
    with ``e_i = q_i - q_i_goal`` [rad], ``v = max_velocity`` [rad/s] (velocities scaled to
    [-1, 1]) and ``|e| = sqrt(e1^2 + e2^2)`` of the wrapped errors, scaled to [0, sqrt 2].
    """
    real = isinstance(max_velocity, int | float | np.integer | np.floating) and not isinstance(max_velocity, bool)
    if not (real and 0 < max_velocity < math.inf):
        raise ValueError(f"max_velocity must be a finite number > 0, got {max_velocity!r}")
    state, goal = obs_to_state(obs)
    e1 = state[..., 0] - goal[..., 0]
    e2 = state[..., 1] - goal[..., 1]
    w1 = np.angle(np.exp(1j * e1))
    w2 = np.angle(np.exp(1j * e2))
    out = np.stack(
        [
            np.cos(e1),
            np.sin(e1),
            np.cos(e2),
            np.sin(e2),
            np.cos(state[..., 1]),
            np.sin(state[..., 1]),
            state[..., 2] / max_velocity,
            state[..., 3] / max_velocity,
            np.hypot(w1, w2) / np.pi,
        ],
        axis=-1,
    )
    return out.astype(np.float32)


class GoalRelativeObservation(gym.ObservationWrapper[NDArray[np.float32], NDArray[np.float32], NDArray[np.float32]]):
    """Show the agent :func:`goal_relative` observations ``(9,)`` instead of the env's ``(10,)``."""

    def __init__(self, env: gym.Env[NDArray[np.float32], NDArray[np.float32]]) -> None:
        super().__init__(env)
        self.max_velocity = float(env.unwrapped.max_velocity)  # type: ignore[attr-defined]
        high = np.ones(RELATIVE_OBS_DIM, dtype=np.float32)
        high[-1] = np.sqrt(2.0)
        low = -high
        low[-1] = 0.0
        self.observation_space = spaces.Box(low, high, dtype=np.float32)

    def observation(self, observation: NDArray[np.float32]) -> NDArray[np.float32]:
        return goal_relative(observation, self.max_velocity)

    @staticmethod
    def transform(observation: ArrayLike, env: gym.Env[Any, Any]) -> NDArray[np.float32]:
        """What the wrapper shows for a (batch of) observation(s) of ``env``: for policies on the plain env."""
        return goal_relative(observation, float(env.unwrapped.max_velocity))  # type: ignore[attr-defined]


CLOCK_PERIOD = 1.0
"""Period [s] of :class:`GoalRelativeClockObservation`'s clock (the paper's cycles last 1 s)."""


def clock_features(steps: ArrayLike, dt: float, period: float = CLOCK_PERIOD) -> NDArray[np.float32]:
    """``(..., 2)`` float32: ``sin, cos`` of ``2 pi t / period`` at ``t = steps dt`` [s] since the reset."""
    phase = (2.0 * np.pi / period) * (np.asarray(steps, dtype=np.float64) * dt)
    return np.stack([np.sin(phase), np.cos(phase)], axis=-1).astype(np.float32)


class GoalRelativeClockObservation(GoalRelativeObservation):
    """:func:`goal_relative` observations plus a clock, ``(11,)``: ``sin, cos`` of ``2 pi t / CLOCK_PERIOD``.

    ``t`` [s] is the time since the episode's reset. With it a policy is a time-varying feedback
    ``u(x, t)``. The reason: the arm is not smoothly stabilizable (Brockett's condition fails), so no
    continuous static feedback ``u(x)``, an MLP of the observation among them, drives it to a goal and
    holds it there. Periodic time-varying feedback is the classical way around that obstruction.

    The clock is not a function of the observation: :meth:`transform` takes the steps since each
    reset, which the vector envs (``training.vec_env``) and the harness's policy loader
    (``training.policies``) count themselves.
    """

    uses_steps = True
    """:meth:`transform` takes ``steps`` (time since the reset, in env steps) besides the observation."""

    def __init__(self, env: gym.Env[NDArray[np.float32], NDArray[np.float32]]) -> None:
        super().__init__(env)
        box = self.observation_space
        assert isinstance(box, spaces.Box)
        self.observation_space = spaces.Box(
            np.append(box.low, [-1.0, -1.0]).astype(np.float32),
            np.append(box.high, [1.0, 1.0]).astype(np.float32),
            dtype=np.float32,
        )
        self._steps = 0

    def reset(self, **kwargs: Any) -> tuple[NDArray[np.float32], dict[str, Any]]:
        self._steps = 0
        return super().reset(**kwargs)

    def step(self, action: Any) -> tuple[NDArray[np.float32], Any, bool, bool, dict[str, Any]]:
        self._steps += 1
        return super().step(action)

    def observation(self, observation: NDArray[np.float32]) -> NDArray[np.float32]:
        return self.transform(observation, self.env, self._steps)

    @staticmethod
    def transform(observation: ArrayLike, env: gym.Env[Any, Any], steps: ArrayLike = 0) -> NDArray[np.float32]:
        """What the wrapper shows for (a batch of) observation(s) of ``env`` ``steps`` env steps after the reset."""
        relative = goal_relative(observation, float(env.unwrapped.max_velocity))  # type: ignore[attr-defined]
        clock = clock_features(np.broadcast_to(steps, relative.shape[:-1]), float(env.unwrapped.dt))  # type: ignore[attr-defined]
        return np.concatenate([relative, clock], axis=-1)


def load_wrapper(path: str) -> type[gym.Wrapper[Any, Any, Any, Any]]:
    """The wrapper class at a dotted ``module.Class`` path (rl-baselines3-zoo's ``env_wrapper``).

    Raises:
        ValueError: if the path does not import or is not a ``gymnasium.Wrapper`` subclass.
    """
    import importlib

    module_name, _, name = path.rpartition(".")
    try:
        cls = getattr(importlib.import_module(module_name), name)
    except (ImportError, AttributeError, ValueError) as err:
        raise ValueError(f"env_wrapper {path!r} is not an importable module.Class: {err}") from None
    if not (isinstance(cls, type) and issubclass(cls, gym.Wrapper)):
        raise ValueError(f"env_wrapper {path!r} is not a gymnasium.Wrapper subclass")
    return cls
