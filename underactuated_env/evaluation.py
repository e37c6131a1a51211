"""Rollouts and settling metrics shared by the controller scripts, the harness and the tests.

Any policy with stable-baselines3's ``predict(observation, state, episode_start,
deterministic) -> (action, state)`` can be rolled out; the trajectory keeps the true
state (from ``info["state"]``), not only the observations.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from underactuated_env.dynamics import wrap_angle
from underactuated_env.task import state_to_obs

__all__ = ["Policy", "Trajectory", "goal_errors", "rollout", "rollout_batch", "settling_time"]


class Policy(Protocol):
    """stable-baselines3's policy interface."""

    def predict(
        self,
        observation: Any,
        state: Any = None,
        episode_start: Any = None,
        deterministic: bool = False,
    ) -> tuple[Any, Any]: ...


@dataclass
class Trajectory:
    """One episode. ``times (N+1,)`` [s], ``states (N+1, 4)`` (q1, q2, dq1, dq2), ``goal (2,)`` [rad],
    ``actions (N,)`` normalized, ``u (N,)`` [rad/s^2], ``rewards (N,)``."""

    times: NDArray[np.float64]
    states: NDArray[np.float64]
    goal: NDArray[np.float64]
    actions: NDArray[np.float64]
    u: NDArray[np.float64]
    rewards: NDArray[np.float64]
    terminated: bool
    truncated: bool
    velocity_limit_exceeded: bool

    @property
    def errors(self) -> NDArray[np.float64]:
        """``(N+1, 4)``: wrapped angle errors [rad] and velocities [rad/s]."""
        return goal_errors(self.states, self.goal)


def goal_errors(states: NDArray[np.float64], goal: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(..., 4)`` errors of ``states (..., 4)`` against ``goal (2,)``: e1, e2 [rad], dq1, dq2 [rad/s]."""
    e = np.array(states, dtype=np.float64, copy=True)
    e[..., :2] = wrap_angle(e[..., :2] - goal)
    return e


def settling_time(
    times: NDArray[np.float64],
    errors: NDArray[np.float64],
    angle_tolerance: float = 1e-3,
    velocity_tolerance: float = 1e-3,
) -> float | None:
    """First time [s] from which every sample stays inside the tolerances; None if the last is outside.

    ``errors (N, 4)``: e1, e2 [rad], dq1, dq2 [rad/s]; ``times (N,)`` [s].
    """
    inside = np.all(np.abs(errors[:, :2]) < angle_tolerance, axis=1) & np.all(
        np.abs(errors[:, 2:]) < velocity_tolerance, axis=1
    )
    if not inside[-1]:
        return None
    outside = np.flatnonzero(~inside)
    return float(times[0] if len(outside) == 0 else times[outside[-1] + 1])


def rollout(
    env: gym.Env[Any, Any],
    policy: Policy,
    seed: int | None = None,
    options: dict[str, Any] | None = None,
    max_steps: int | None = None,
    deterministic: bool = True,
    perturb: Callable[[int, NDArray[np.float64]], None] | None = None,
) -> Trajectory:
    """Run one episode of ``policy`` on a single ``env`` until it ends (or ``max_steps``).

    ``perturb(step, state)``, if given, is called after every step with the plant's state
    ``(4,)`` and may change it in place (an impulse, process noise); the policy then sees
    the perturbed state. It is a testing hook on ``env.unwrapped.state``.
    """
    obs, info = env.reset(seed=seed, options=options)
    dt = float(env.unwrapped.dt)  # type: ignore[attr-defined]
    states = [np.asarray(info["state"], dtype=np.float64)]
    actions: list[float] = []
    us: list[float] = []
    rewards: list[float] = []
    policy_state = None
    start = np.ones(1, dtype=bool)
    terminated = truncated = limit = False
    steps = 0
    while max_steps is None or steps < max_steps:
        action, policy_state = policy.predict(obs, state=policy_state, episode_start=start, deterministic=deterministic)
        start = np.zeros(1, dtype=bool)
        action = np.asarray(action, dtype=np.float32).reshape(1)
        obs, reward, terminated, truncated, info = env.step(action)
        if perturb is not None:
            plant = env.unwrapped.state  # type: ignore[attr-defined]
            perturb(steps, plant)
            info["state"] = plant.copy()
            obs = state_to_obs(plant, env.unwrapped.goal)  # type: ignore[attr-defined]
        states.append(np.asarray(info["state"], dtype=np.float64))
        actions.append(float(action[0]))
        us.append(float(info["u"]))
        rewards.append(float(reward))
        limit = bool(info["velocity_limit_exceeded"])
        steps += 1
        if terminated or truncated:
            break
    return Trajectory(
        times=dt * np.arange(len(states), dtype=np.float64),
        states=np.array(states),
        goal=np.asarray(info["goal"], dtype=np.float64),
        actions=np.array(actions),
        u=np.array(us),
        rewards=np.array(rewards),
        terminated=bool(terminated),
        truncated=bool(truncated),
        velocity_limit_exceeded=limit,
    )


def _stack(observations: list[Any]) -> Any:
    if isinstance(observations[0], dict):  # the goal variant's Dict observations
        return {key: np.stack([o[key] for o in observations]) for key in observations[0]}
    return np.stack(observations)


def rollout_batch(
    envs: list[gym.Env[Any, Any]],
    policy: Policy,
    seeds: list[int],
    deterministic: bool = True,
) -> list[Trajectory]:
    """Run one episode per env, all stepped together, with one batched ``predict`` per step.

    Env ``i`` is reset with ``seeds[i]``; the policy sees the batch ``(n, ...)`` with
    ``episode_start`` True on the first step. An env whose episode has ended stays frozen
    (its last observation stays in the batch, its actions are ignored) until all have ended.
    A policy that treats the envs independently (the reference controller) gives each the
    trajectory :func:`rollout` would; a neural network may differ in the last bits of its
    float32 arithmetic between batch sizes.
    """
    if len(envs) != len(seeds) or not envs:
        raise ValueError(f"need one seed per env and at least one env, got {len(envs)} envs, {len(seeds)} seeds")
    n = len(envs)
    observations: list[Any] = []
    states: list[list[NDArray[np.float64]]] = []
    for env, seed in zip(envs, seeds, strict=True):
        obs, info = env.reset(seed=seed)
        observations.append(obs)
        states.append([np.asarray(info["state"], dtype=np.float64)])
    actions: list[list[float]] = [[] for _ in range(n)]
    us: list[list[float]] = [[] for _ in range(n)]
    rewards: list[list[float]] = [[] for _ in range(n)]
    ends: list[tuple[bool, bool, bool, NDArray[np.float64]] | None] = [None] * n
    goals = [np.asarray(env.unwrapped.goal, dtype=np.float64).copy() for env in envs]  # type: ignore[attr-defined]
    policy_state = None
    start = np.ones(n, dtype=bool)
    while any(end is None for end in ends):
        batch_actions, policy_state = policy.predict(
            _stack(observations), state=policy_state, episode_start=start, deterministic=deterministic
        )
        start = np.zeros(n, dtype=bool)
        batch_actions = np.asarray(batch_actions, dtype=np.float32).reshape(n, -1)
        for i, env in enumerate(envs):
            if ends[i] is not None:
                continue
            obs, reward, terminated, truncated, info = env.step(batch_actions[i])
            observations[i] = obs
            states[i].append(np.asarray(info["state"], dtype=np.float64))
            actions[i].append(float(batch_actions[i][0]))
            us[i].append(float(info["u"]))
            rewards[i].append(float(reward))
            if terminated or truncated:
                goal = np.asarray(info["goal"], dtype=np.float64)
                ends[i] = (bool(terminated), bool(truncated), bool(info["velocity_limit_exceeded"]), goal)
    out = []
    for i, env in enumerate(envs):
        end = ends[i]
        assert end is not None
        dt = float(env.unwrapped.dt)  # type: ignore[attr-defined]
        out.append(
            Trajectory(
                times=dt * np.arange(len(states[i]), dtype=np.float64),
                states=np.array(states[i]),
                goal=end[3] if len(actions[i]) else goals[i],
                actions=np.array(actions[i]),
                u=np.array(us[i]),
                rewards=np.array(rewards[i]),
                terminated=end[0],
                truncated=end[1],
                velocity_limit_exceeded=end[2],
            )
        )
    return out
