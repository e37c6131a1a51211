"""The vector env's step after the integrator, compiled by numba from the task's own rules (optional).

After :func:`underactuated_env.integrator.step` the native vector env has some fifty elementwise
operations left per step (finite check, velocity limit, angle wrapping, errors, success, reward,
termination, observation). As numpy calls they cost several times the integrator at large N, each
one a pass over memory. Here they run as one loop over the sub-envs, which numba compiles from the
functions the single env calls on floats: :func:`underactuated_env.task.velocity_limit_rule`,
:func:`~underactuated_env.task.success_rule`, :func:`~underactuated_env.task.reward_rule`,
:func:`~underactuated_env.task.terminated_rule` and :func:`underactuated_env.dynamics.wrap_angle_scalar`.
No rule is written here, so a sub-env's reward, flags, state and observation equal the single env's
bit for bit (tested, as is the numpy path the vector env takes without numba).

numba is optional (``pip install "underactuated-env[fast]"``; the ``rl`` and ``dev`` extras include it);
:data:`AVAILABLE` tells whether it is in use. ``UNDERACTUATED_ENV_NO_KERNELS=1`` before the import
turns it off together with the compiled integrator. Compiled code is cached next to this file (or in
numba's user cache when that is read-only), so only the first import on a machine pays the compile, and
again after the rules' own files change (:func:`drop_stale_cache`).
"""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np
from numpy.typing import NDArray

from underactuated_env import dynamics as _dynamics_module
from underactuated_env import task as _task_module
from underactuated_env.dynamics import wrap_angle_scalar
from underactuated_env.task import reward_rule, success_rule, terminated_rule, velocity_limit_rule

__all__ = ["AVAILABLE", "advance", "angles", "drop_stale_cache", "encode"]

_numba: Any
try:
    import numba as _numba
except ImportError:  # pragma: no cover - numba is an optional extra
    _numba = None
if os.environ.get("UNDERACTUATED_ENV_NO_KERNELS"):
    _numba = None

AVAILABLE: bool = _numba is not None
"""Whether the compiled loop is in use (numba importable and not turned off)."""


def _advance(
    nxt: NDArray[np.float64],
    state: NDArray[np.float64],
    goal: NDArray[np.float64],
    a: NDArray[np.float64],
    frozen: NDArray[np.bool_],
    max_velocity: float,
    angle_tolerance: float,
    velocity_tolerance: float,
    terminate_on_success: bool,
    weights: tuple[float, float, float, float, float],
    errors: NDArray[np.float64],
    reward: NDArray[np.float64],
    limit: NDArray[np.bool_],
    success: NDArray[np.bool_],
    terminated: NDArray[np.bool_],
) -> None:
    """Take the integrator's result ``nxt (N, 4)`` into ``state (N, 4)`` and score the step, in place.

    A row of ``nxt`` that is finite and not ``frozen`` (a sub-env due for its autoreset) becomes the
    row's state, angles wrapped; the others keep their state. Then, from the state and ``goal (N, 2)``
    and the clipped action ``a (N,)``: ``errors (N, 4)`` (e1, e2, w1, w2), ``reward``, ``limit``,
    ``success`` and ``terminated`` ``(N,)``. ``weights`` is :attr:`Task.reward_weights`.
    """
    aw, vw, acw, penalty, bonus = weights
    n = nxt.shape[0]
    for i in range(n):
        q1, q2, dq1, dq2 = nxt[i, 0], nxt[i, 1], nxt[i, 2], nxt[i, 3]
        finite = math.isfinite(q1) and math.isfinite(q2) and math.isfinite(dq1) and math.isfinite(dq2)
        lim = _limit(finite, dq1, dq2, max_velocity)
        if finite and not frozen[i]:
            state[i, 0] = _wrap(q1)
            state[i, 1] = _wrap(q2)
            state[i, 2] = dq1
            state[i, 3] = dq2
        e1 = _wrap(state[i, 0] - goal[i, 0])
        e2 = _wrap(state[i, 1] - goal[i, 1])
        w1, w2 = state[i, 2], state[i, 3]
        ok = _success(e1, e2, w1, w2, angle_tolerance, velocity_tolerance)
        errors[i, 0], errors[i, 1], errors[i, 2], errors[i, 3] = e1, e2, w1, w2
        reward[i] = _reward(e1, e2, w1, w2, a[i], lim, ok, aw, vw, acw, penalty, bonus)
        limit[i] = lim
        success[i] = ok
        terminated[i] = _terminated(lim, ok, terminate_on_success)


def _encode(
    sin: NDArray[np.float64],
    cos: NDArray[np.float64],
    state: NDArray[np.float64],
    goal_obs: NDArray[np.float32],
    max_velocity: float,
    obs: NDArray[np.float32],
) -> None:
    """Fill ``obs (N, 10)`` as :func:`underactuated_env.task.state_to_obs` does.

    ``sin``/``cos (2N,)`` are those of ``q1`` of every row, then ``q2``; ``goal_obs (N, 4)`` is the goal's
    columns 6-9 of the observation, which stay fixed over an episode.
    """
    n = state.shape[0]
    v = max_velocity
    for i in range(n):
        obs[i, 0] = cos[i]
        obs[i, 1] = sin[i]
        obs[i, 2] = cos[n + i]
        obs[i, 3] = sin[n + i]
        obs[i, 4] = min(max(state[i, 2], -v), v)
        obs[i, 5] = min(max(state[i, 3], -v), v)
        for k in range(4):
            obs[i, 6 + k] = goal_obs[i, k]


def _angles(state: NDArray[np.float64], out: NDArray[np.float64]) -> None:
    """``out (2N,)`` = ``q1`` of every row of ``state (N, 4)``, then ``q2``: one contiguous ``sincos`` input."""
    n = state.shape[0]
    for i in range(n):
        out[i] = state[i, 0]
        out[n + i] = state[i, 1]


def drop_stale_cache(dispatcher: Any, sources: tuple[str, ...]) -> bool:
    """Empty ``dispatcher``'s on-disk cache if a file in ``sources`` changed after it was written; True if so.

    numba checks a cached loop against its own file only (here ``vector_kernel.py``), but :func:`advance`
    inlines rules from ``task.py`` and ``dynamics.py``: after an edit there (an editable install, a new
    reward), the cache would keep the old rule and the vector env would part from the single env. Uses
    numba's ``Cache.flush``; where its cache does not look as expected, nothing is done.
    """
    try:
        index = dispatcher._cache._cache_file._index_path
        written = os.stat(index).st_mtime
    except (AttributeError, OSError):  # nothing cached yet, or another numba layout
        return False
    if max(os.stat(path).st_mtime for path in sources) <= written:
        return False
    try:
        dispatcher._cache.flush()
    except OSError:  # a cache it may read but not rewrite: compile without any cache
        from numba.core.caching import NullCache

        dispatcher._cache = NullCache()
    return True


if _numba is not None:
    _inline = _numba.njit(inline="always", cache=True)
    _wrap = _inline(wrap_angle_scalar)
    _limit = _inline(velocity_limit_rule)
    _success = _inline(success_rule)
    _reward = _inline(reward_rule)
    _terminated = _inline(terminated_rule)
    advance = _numba.njit(cache=True, nogil=True)(_advance)
    drop_stale_cache(advance, (_task_module.__file__, _dynamics_module.__file__))
    encode = _numba.njit(cache=True, nogil=True)(_encode)
    angles = _numba.njit(cache=True, nogil=True)(_angles)
else:  # the vector env takes its numpy path; these names stay importable for the docs
    advance = _advance
    encode = _encode
    angles = _angles
