"""Goal-conditioned variant with dict observations, for stable-baselines3's ``HerReplayBuffer``.

    env = gym.make("Underactuated2RGoal-v0", angle_tolerance=0.05, velocity_tolerance=0.05)

Same dynamics, starts, goals, termination and ``info`` as ``Underactuated2R-v0``; only the
observation and the reward differ:

| key | shape | content |
|-----|-------|---------|
| ``observation`` | (10,) | the base env's observation |
| ``achieved_goal`` | (6,) | cos q1, sin q1, cos q2, sin q2, dq1, dq2 |
| ``desired_goal`` | (6,) | cos q1_goal, sin q1_goal, cos q2_goal, sin q2_goal, 0, 0 |

Reward: sparse, ``compute_reward(achieved_goal, desired_goal, info)`` is 0 where the goal is
reached within ``angle_tolerance`` [rad] and ``velocity_tolerance`` [rad/s] and -1 elsewhere
(batched over leading axes, as HER relabelling needs), minus ``velocity_limit_penalty`` where
``info["velocity_limit_exceeded"]`` (ending an episode early must not pay).
"""

from __future__ import annotations

from typing import Any, SupportsFloat

import numpy as np
from gymnasium import spaces
from numpy.typing import ArrayLike, NDArray

from underactuated_env.env import Underactuated2REnv

__all__ = ["Underactuated2RGoalEnv"]


def _goals(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """``value`` as float64 ``(..., 6)`` of finite real numbers, or ``ValueError`` naming it."""
    raw = np.asarray(value)
    if raw.dtype.kind not in "iuf":
        raise ValueError(f"{name} must hold real numbers, got dtype {raw.dtype}")
    if raw.ndim == 0 or raw.shape[-1] != 6:
        raise ValueError(f"{name} must have shape (..., 6), got {raw.shape}")
    out = raw.astype(np.float64)
    if not np.all(np.isfinite(out)):
        raise ValueError(f"{name} contains NaN or inf")
    return out


class Underactuated2RGoalEnv(Underactuated2REnv):
    """:class:`Underactuated2REnv` with a ``Dict`` observation and a sparse goal reward."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        base = self.observation_space
        v = self.max_velocity
        goal_high = np.array([1, 1, 1, 1, v, v], dtype=np.float32)
        self.observation_space = spaces.Dict(  # type: ignore[assignment]
            {
                "observation": base,
                "achieved_goal": spaces.Box(-goal_high, goal_high, dtype=np.float32),
                "desired_goal": spaces.Box(-goal_high, goal_high, dtype=np.float32),
            }
        )

    def _dict_obs(self, obs: NDArray[np.float32]) -> dict[str, NDArray[np.float32]]:
        achieved = obs[:6].copy()
        desired = np.zeros(6, dtype=np.float32)
        desired[:4] = obs[6:10]
        return {"observation": obs, "achieved_goal": achieved, "desired_goal": desired}

    def compute_reward(self, achieved_goal: ArrayLike, desired_goal: ArrayLike, info: Any) -> NDArray[np.float32]:
        """0 where the goal is reached within the tolerances, -1 elsewhere; ``(...)`` for ``(..., 6)`` inputs."""
        a = _goals("achieved_goal", achieved_goal)
        d = _goals("desired_goal", desired_goal)
        if a.shape != d.shape:
            raise ValueError(f"achieved_goal and desired_goal must have one shape, got {a.shape} and {d.shape}")
        e1 = np.arctan2(a[..., 1] * d[..., 0] - a[..., 0] * d[..., 1], a[..., 0] * d[..., 0] + a[..., 1] * d[..., 1])
        e2 = np.arctan2(a[..., 3] * d[..., 2] - a[..., 2] * d[..., 3], a[..., 2] * d[..., 2] + a[..., 3] * d[..., 3])
        reached = self.task.success(e1, e2, a[..., 4] - d[..., 4], a[..., 5] - d[..., 5])
        limit = np.zeros(reached.shape, dtype=bool)
        if info is not None:
            infos = [info] if isinstance(info, dict) else list(np.asarray(info, dtype=object).reshape(-1))
            if len(infos) != reached.size or not all(isinstance(i, dict) for i in infos):
                raise ValueError(f"info must be one dict per goal ({reached.size}), got {len(infos)} entries")
            limit = np.array([bool(i.get("velocity_limit_exceeded", False)) for i in infos]).reshape(reached.shape)
        reward = self.task.sparse_reward(reached, limit)
        return reward.astype(np.float32)

    def reset(self, **kwargs: Any) -> tuple[dict[str, NDArray[np.float32]], dict[str, Any]]:  # type: ignore[override]
        obs, info = super().reset(**kwargs)
        return self._dict_obs(obs), info

    def step(  # type: ignore[override]
        self, action: ArrayLike
    ) -> tuple[dict[str, NDArray[np.float32]], SupportsFloat, bool, bool, dict[str, Any]]:
        obs, _, terminated, truncated, info = super().step(action)
        d = self._dict_obs(obs)
        reward = float(self.compute_reward(d["achieved_goal"], d["desired_goal"], info))
        return d, reward, terminated, truncated, info
