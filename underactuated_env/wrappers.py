"""Observation transforms and an action primitive for learned agents.

:class:`GoalRelativeObservation` re-expresses the env's observation in the frame of the goal;
:class:`GoalRelativeClockObservation` adds a clock (time since the reset) to it;
:class:`CyclePrimitive` lets an agent choose one periodic input profile per cycle instead of one input per step.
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
    "PRIMITIVE_PERIOD",
    "RELATIVE_OBS_DIM",
    "CyclePrimitive",
    "GoalRelativeClockObservation",
    "GoalRelativeObservation",
    "clock_features",
    "goal_relative",
    "load_wrapper",
    "primitive_coefficients",
    "primitive_inputs",
    "primitive_steps",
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
    reset, which the vector envs (``training.rl.vec_env``) and the harness's policy loader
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


PRIMITIVE_PERIOD = 1.0
"""Length [s] of one :class:`CyclePrimitive` action (the paper's cycles last 1 s)."""


def primitive_steps(env: gym.Env[Any, Any]) -> int:
    """Env steps in one primitive (:data:`PRIMITIVE_PERIOD`) on ``env``.

    Raises:
        ValueError: unless :data:`PRIMITIVE_PERIOD` is a whole number (>= 1) of the env's control periods.
    """
    dt = float(env.unwrapped.dt)  # type: ignore[attr-defined]
    m = round(PRIMITIVE_PERIOD / dt)
    if m < 1 or abs(m * dt - PRIMITIVE_PERIOD) > 1e-9 * PRIMITIVE_PERIOD:
        raise ValueError(f"a primitive of {PRIMITIVE_PERIOD} s is not a whole number of the env's {dt} s periods")
    return int(m)


def primitive_coefficients(params: ArrayLike, observation: ArrayLike, env: gym.Env[Any, Any]) -> NDArray[np.float64]:
    """The profile ``(..., 4)``, ``b, d, c1, c2``, of primitives ``params (..., 3)`` begun at observations (..., 10).

    ``d, c1, c2`` are the params clipped to [-1, 1]; ``b = -dq1 / (u_max PRIMITIVE_PERIOD)`` (``dq1`` as the
    observation shows it) is the constant input that brings the base to rest by the primitive's end.
    """
    p = np.clip(np.asarray(params, dtype=np.float64), -1.0, 1.0)
    obs = np.asarray(observation, dtype=np.float32)
    u_max = float(env.unwrapped.u_max)  # type: ignore[attr-defined]
    b = -obs[..., 4].astype(np.float64) / (u_max * PRIMITIVE_PERIOD)
    return np.concatenate([b[..., None], p], axis=-1)


def primitive_inputs(coefficients: ArrayLike, k: ArrayLike, m: int) -> NDArray[np.float32]:
    """Normalized inputs at steps ``k (...)`` of ``m`` of primitives with :func:`primitive_coefficients` ``(..., 4)``.

    ``a_k = clip(b + d sin(2 pi k / m) + c1 cos(2 pi k / m) + c2 cos(4 pi k / m), -1, 1)``, float32 ``(..., 1)``
    (the env's input is ``u = a u_max``). Over a whole primitive the sines and cosines sum to zero, so unless
    the inputs clip the base ends at rest; ``d`` moves it (by about ``d u_max T^2 / (2 pi)`` rad) and the two
    cosines are cycles of the base, which move the elbow in the directions no single input reaches.
    """
    c = np.asarray(coefficients, dtype=np.float64)
    phase = (2.0 * np.pi / m) * np.asarray(k, dtype=np.float64)
    a = c[..., 0] + c[..., 1] * np.sin(phase) + c[..., 2] * np.cos(phase) + c[..., 3] * np.cos(2.0 * phase)
    return np.clip(a, -1.0, 1.0).astype(np.float32)[..., None]


class CyclePrimitive(gym.Wrapper[NDArray[np.float32], NDArray[np.float32], NDArray[np.float32], NDArray[np.float32]]):
    """One action = one primitive: :func:`primitive_inputs` over :data:`PRIMITIVE_PERIOD` (40 env steps at 25 ms).

    Action ``(3,)`` in [-1, 1]: ``d, c1, c2``; observation: :func:`goal_relative` ``(9,)`` after the
    primitive. The reward is the sum of the env's rewards over the primitive's steps; an episode that
    ends inside a primitive ends the step there (``info["primitive_steps"]`` tells how many were taken).
    The agent decides once a cycle, so a time-varying feedback of period 1 s is the only kind it can
    express, and its exploration noise, held over a cycle, is a cycle of the base (the motion a
    continuous static feedback cannot make use of: the arm is not smoothly stabilizable).

    The harness runs an agent trained behind it on the plain env, step by step, with the same inputs
    (``training.policies.PrimitivePolicy``): :meth:`transform` is what it shows the agent.
    """

    acts_per_cycle = True
    """An action of this wrapper lasts :func:`primitive_steps` env steps (``training.policies`` reads it)."""

    def __init__(self, env: gym.Env[NDArray[np.float32], NDArray[np.float32]]) -> None:
        super().__init__(env)
        self.steps_per_action = primitive_steps(env)
        self.max_velocity = float(env.unwrapped.max_velocity)  # type: ignore[attr-defined]
        self.observation_space = GoalRelativeObservation(env).observation_space
        self.action_space = spaces.Box(-1.0, 1.0, (3,), dtype=np.float32)
        self._start: NDArray[np.float32] | None = None  # the env's observation where the next primitive starts

    def reset(self, **kwargs: Any) -> tuple[NDArray[np.float32], dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self._start = obs
        return goal_relative(obs, self.max_velocity), info

    def step(self, action: Any) -> tuple[NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        params = np.asarray(action, dtype=np.float64)
        if params.shape != (3,) or not np.all(np.isfinite(params)):
            raise ValueError(f"a primitive is 3 finite numbers (d, c1, c2), got {action!r}")
        if self._start is None:
            raise ValueError("reset the env before the first step")
        m = self.steps_per_action
        inputs = primitive_inputs(primitive_coefficients(params, self._start, self.env), np.arange(m), m)
        total = 0.0
        for k in range(m):
            obs, reward, terminated, truncated, info = self.env.step(inputs[k])
            total += float(reward)
            if terminated or truncated:
                break
        self._start = obs
        info = dict(info, primitive_steps=k + 1)
        return goal_relative(obs, self.max_velocity), total, terminated, truncated, info

    transform = staticmethod(GoalRelativeObservation.transform)
    """What the wrapper shows for (a batch of) observation(s) of ``env`` at a primitive's start."""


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
