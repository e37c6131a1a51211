"""Observation layout shared by the env, the vector env and every policy.

``obs (..., 10)`` float32, in this order::

    0 cos q1     1 sin q1     2 cos q2     3 sin q2     4 dq1 [rad/s]   5 dq2 [rad/s]
    6 cos q1_goal  7 sin q1_goal  8 cos q2_goal  9 sin q2_goal

Angles enter as (cos, sin) so the observation is continuous on the torus; the goal is a
rest configuration (zero goal velocities). :func:`obs_to_state` inverts the encoding, so
a policy that sees only observations has the full state and goal. The envs clip the two
velocities to the observation space's bound (``max_velocity``); :func:`state_to_obs` does when
given it, and :func:`encode_one` is the same encoding on Python floats (the single env's fast path).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["OBS_DIM", "encode_one", "obs_to_state", "state_to_obs"]

OBS_DIM = 10


def state_to_obs(state: ArrayLike, goal: ArrayLike, max_velocity: float | None = None) -> NDArray[np.float32]:
    """Encode ``state (..., 4)`` (q1, q2, dq1, dq2) and ``goal (..., 2)`` (q1, q2) as ``(..., 10)`` float32.

    With ``max_velocity`` [rad/s] the velocities are clipped to ``[-max_velocity, max_velocity]``.
    """
    s = np.asarray(state, dtype=np.float64)
    g = np.asarray(goal, dtype=np.float64)
    shape = np.broadcast_shapes(s.shape[:-1], g.shape[:-1])
    obs = np.empty((*shape, OBS_DIM), dtype=np.float32)
    s1, c1 = np.sin(s[..., 0]), np.cos(s[..., 0])
    s2, c2 = np.sin(s[..., 1]), np.cos(s[..., 1])
    g1s, g1c = np.sin(g[..., 0]), np.cos(g[..., 0])
    g2s, g2c = np.sin(g[..., 1]), np.cos(g[..., 1])
    obs[..., 0] = c1
    obs[..., 1] = s1
    obs[..., 2] = c2
    obs[..., 3] = s2
    obs[..., 4] = s[..., 2]
    obs[..., 5] = s[..., 3]
    obs[..., 6] = g1c
    obs[..., 7] = g1s
    obs[..., 8] = g2c
    obs[..., 9] = g2s
    if max_velocity is not None:
        np.clip(obs[..., 4:6], -np.float32(max_velocity), np.float32(max_velocity), out=obs[..., 4:6])
    return obs


def encode_one(
    q1: float, q2: float, dq1: float, dq2: float, goal_trig: tuple[float, float, float, float], max_velocity: float
) -> NDArray[np.float32]:
    """:func:`state_to_obs` of one state on Python floats, velocities clipped; ``goal_trig`` is
    ``(cos g1, sin g1, cos g2, sin g2)`` (constant over an episode, so computed once)."""
    v = max_velocity
    return np.array(
        [
            math.cos(q1),
            math.sin(q1),
            math.cos(q2),
            math.sin(q2),
            dq1 if -v <= dq1 <= v else math.copysign(v, dq1),
            dq2 if -v <= dq2 <= v else math.copysign(v, dq2),
            *goal_trig,
        ],
        dtype=np.float32,
    )


def obs_to_state(obs: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Decode observations into ``(state (..., 4), goal (..., 2))``, float64.

    Angles come back in ``[-pi, pi]``. Works on a single observation ``(10,)`` or any
    batch ``(..., 10)``.

    Raises:
        ValueError: if the last axis is not of length 10.
    """
    o = np.asarray(obs, dtype=np.float64)
    if o.ndim == 0 or o.shape[-1] != OBS_DIM:
        raise ValueError(f"observation must have shape (..., {OBS_DIM}), got {o.shape}")
    state = np.stack(
        [
            np.arctan2(o[..., 1], o[..., 0]),
            np.arctan2(o[..., 3], o[..., 2]),
            o[..., 4],
            o[..., 5],
        ],
        axis=-1,
    )
    goal = np.stack([np.arctan2(o[..., 7], o[..., 6]), np.arctan2(o[..., 9], o[..., 8])], axis=-1)
    return state, goal
