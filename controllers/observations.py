"""Checks every controller's ``predict`` applies to its inputs (one rule for all of them).

Observations are ``(10,)`` or ``(n_envs, 10)`` in the layout of :mod:`underactuated_env.task`.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from underactuated_env.params import MAX_K
from underactuated_env.task import OBS_DIM
from underactuated_env.validation import positive_finite

__all__ = ["checked_arm", "checked_observation", "episode_starts", "observation_limit", "observation_rows"]


def checked_arm(K: Any, dt: Any, u_max: Any, max_velocity: Any) -> tuple[float, float, float, float]:
    """``(K, dt, u_max, max_velocity)`` as floats, each a finite number > 0 and ``K <= MAX_K`` (as the env).

    Raises:
        ValueError: naming the first argument that is not.
    """
    K = positive_finite("K", K)
    if K > MAX_K:
        raise ValueError(f"K must be at most {MAX_K:g} (the largest an arm realizes), got {K!r}")
    return K, positive_finite("dt", dt), positive_finite("u_max", u_max), positive_finite("max_velocity", max_velocity)


def observation_limit(max_velocity: float) -> float:
    """The largest velocity an observation may hold [rad/s]: the bound, plus float32 rounding."""
    return max_velocity * (1.0 + 1e-6)


def checked_observation(observation: Any, max_velocity: float) -> NDArray[np.float64]:
    """``observation`` as float64 ``(10,)`` or ``(n, 10)``.

    Raises:
        ValueError: unless it holds real, finite numbers of that shape inside the observation space
            (velocities within ``max_velocity`` [rad/s], cosines and sines within [-1, 1]).
    """
    raw = np.asarray(observation)
    if raw.dtype.kind not in "iuf":
        raise ValueError(f"observation must hold real numbers, got dtype {raw.dtype}")
    obs = raw.astype(np.float64)
    if obs.shape != (OBS_DIM,) and (obs.ndim != 2 or obs.shape[1] != OBS_DIM):
        raise ValueError(f"observation must have shape ({OBS_DIM},) or (n_envs, {OBS_DIM}), got {obs.shape}")
    if not np.all(np.isfinite(obs)):
        raise ValueError("observation contains NaN or inf")
    if np.any(np.abs(obs[..., 4:6]) > observation_limit(max_velocity)):
        raise ValueError(f"observation velocities exceed max_velocity={max_velocity}")
    if np.any(np.abs(obs[..., [0, 1, 2, 3, 6, 7, 8, 9]]) > 1.0 + 1e-6):
        raise ValueError("observation cosines and sines must lie in [-1, 1]")
    return obs


def episode_starts(episode_start: Any, n: int) -> list[int]:
    """The envs whose episode starts: ``episode_start`` must be ``n`` booleans (or 0/1)."""
    flags = np.asarray(episode_start)
    if flags.shape not in ((n,), (n, 1)) and not (n == 1 and flags.shape == ()):
        raise ValueError(f"episode_start must have one entry per env ({n}), got shape {flags.shape}")
    if flags.dtype.kind not in "biu" or (flags.dtype.kind != "b" and not np.isin(flags, (0, 1)).all()):
        raise ValueError(f"episode_start must be booleans (or 0/1), got {episode_start!r}")
    return np.flatnonzero(flags.reshape(-1)).tolist()


def observation_rows(
    observation: Any, max_velocity: float, episode_start: Any
) -> tuple[NDArray[np.float64], NDArray[np.float64], list[int]]:
    """The checks and reshaping every batched ``predict`` starts with.

    Returns ``(obs, rows, starts)``: the checked observation as given (``(10,)`` or ``(n, 10)``), the same as
    ``rows (n, 10)``, and the indices of the envs whose episode starts (none when ``episode_start`` is None).
    """
    obs = checked_observation(observation, max_velocity)
    rows = obs.reshape(-1, obs.shape[-1])
    starts = episode_starts(episode_start, len(rows)) if episode_start is not None else []
    return obs, rows, starts
