"""The task: observation encoding, action clipping, errors, velocity limit, success, reward and termination.

The single env (on Python floats), the native vector env (on arrays ``(N,)``) and the goal env all
call these functions, so the three cannot drift apart. Every rule is plain arithmetic and
comparisons, which Python floats and numpy arrays evaluate identically (IEEE 754), so a sub-env of
the vector env gets the same reward bit for bit as a single env in the same state.

Errors are ``(e1, e2, w1, w2)``: wrapped angle errors ``q - q_goal`` [rad] and the joint velocities
[rad/s] (the goal is at rest). A value ``x`` below may be a float or an array; ``&`` and ``|``
combine bools or boolean arrays alike.

Observation: ``obs (..., 10)`` float32, in this order::

    0 cos q1     1 sin q1     2 cos q2     3 sin q2     4 dq1 [rad/s]   5 dq2 [rad/s]
    6 cos q1_goal  7 sin q1_goal  8 cos q2_goal  9 sin q2_goal

Angles enter as (cos, sin) so the observation is continuous on the torus; the goal is a
rest configuration (zero goal velocities). :func:`obs_to_state` inverts the encoding, so
a policy that sees only observations has the full state and goal. The envs clip the two
velocities to the observation space's bound (``max_velocity``); :func:`state_to_obs` does when
given it, and :func:`encode_one` is the same encoding on Python floats (the single env's fast path).
Sines and cosines come from :func:`underactuated_env.integrator.sincos` (the integrator's libm), on
floats and arrays alike.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from underactuated_env.dynamics import wrap_angle, wrap_angle_scalar
from underactuated_env.integrator import sincos, sincos_scalar

__all__ = [
    "OBS_DIM",
    "Task",
    "clip_action",
    "encode_one",
    "goal_to_obs",
    "obs_to_state",
    "reward_rule",
    "scale_start_and_goal",
    "state_to_obs",
    "success_rule",
    "terminated_rule",
    "velocity_limit_rule",
]


OBS_DIM = 10


def state_to_obs(state: ArrayLike, goal: ArrayLike, max_velocity: float | None = None) -> NDArray[np.float32]:
    """Encode ``state (..., 4)`` (q1, q2, dq1, dq2) and ``goal (..., 2)`` (q1, q2) as ``(..., 10)`` float32.

    With ``max_velocity`` [rad/s] the velocities are clipped to ``[-max_velocity, max_velocity]``.
    """
    s = np.asarray(state, dtype=np.float64)
    g = np.asarray(goal, dtype=np.float64)
    shape = np.broadcast_shapes(s.shape[:-1], g.shape[:-1])
    obs = np.empty((*shape, OBS_DIM), dtype=np.float32)
    s1, c1 = sincos(s[..., 0])
    s2, c2 = sincos(s[..., 1])
    obs[..., 0] = c1
    obs[..., 1] = s1
    obs[..., 2] = c2
    obs[..., 3] = s2
    # clipped before the cast to float32 (which would overflow beyond 3.4e38); rounding is monotone, so the
    # float32 value stays within float32(max_velocity), the observation space's bound
    obs[..., 4:6] = s[..., 2:4] if max_velocity is None else np.clip(s[..., 2:4], -max_velocity, max_velocity)
    obs[..., 6:] = goal_to_obs(g)
    return obs


def goal_to_obs(goal: ArrayLike) -> NDArray[np.float32]:
    """The goal's columns 6-9 of the observation, ``(..., 4)`` float32: cos g1, sin g1, cos g2, sin g2.

    ``goal (..., 2)``: q1, q2 [rad]. Fixed over an episode, so the vector env keeps them.
    """
    g = np.asarray(goal, dtype=np.float64)
    sn, cs = sincos(g)
    out = np.empty((*g.shape[:-1], 4), dtype=np.float32)
    out[..., 0] = cs[..., 0]
    out[..., 1] = sn[..., 0]
    out[..., 2] = cs[..., 1]
    out[..., 3] = sn[..., 1]
    return out


def encode_one(
    q1: float, q2: float, dq1: float, dq2: float, goal_trig: tuple[float, float, float, float], max_velocity: float
) -> NDArray[np.float32]:
    """:func:`state_to_obs` of one state on Python floats, velocities clipped; ``goal_trig`` is
    ``(cos g1, sin g1, cos g2, sin g2)`` (constant over an episode, so computed once)."""
    v = max_velocity
    s1, c1 = sincos_scalar(q1)
    s2, c2 = sincos_scalar(q2)
    return np.array(
        [
            c1,
            s1,
            c2,
            s2,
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


def scale_start_and_goal(
    r: Sequence[Any],
    init_velocity_range: float,
    goal_range: float | None,
    fixed_goal: NDArray[np.float64] | None,
    steering_range: float | None = None,
    K: float = 1.0,
) -> tuple[Any, Any, Any, Any, Any, Any]:
    """Start and goal ``(q1, q2, dq1, dq2, g1, g2)`` from uniform draws ``r`` in [0, 1) (floats or arrays).

    Angles uniform on [-pi, pi), velocities on [-v, v] with ``v = init_velocity_range`` [rad/s]; the goal
    uniform too, or within ``goal_range`` [rad] of the start angles, or ``fixed_goal``. ``r`` holds 4
    draws with a fixed goal, else 6. ``Generator.uniform(low, high)`` is ``low + (high - low) * random()``,
    one double each: drawing the doubles at once and scaling them here gives the same numbers, bit for
    bit (tested), at a fraction of the cost, and the vector env scales many sub-envs' draws at once.

    With ``goal_range`` and ``steering_range`` [rad] (the difficulty ladder), the base travels ``a ~
    U[-goal_range, goal_range]`` and the elbow's goal lies ``U[-steering_range, steering_range]`` off where
    that travel drags it at first order, ``q2 - (1 + K cos q2) a``: at rest the linearization moves the two
    joints only along that line (``ddq2 = -(1 + K cos q2) ddq1``), so the offset is the part of the elbow's
    travel that only steering (the base's cycles) produces. ``K`` is the arm's coupling.
    """
    pi, v = math.pi, init_velocity_range
    q1 = -pi + (pi - -pi) * r[0]
    q2 = -pi + (pi - -pi) * r[1]
    dq1 = -v + (v - -v) * r[2]
    dq2 = -v + (v - -v) * r[3]
    if fixed_goal is not None:
        g1, g2 = fixed_goal.tolist()
    elif goal_range is None:
        g1 = -pi + (pi - -pi) * r[4]
        g2 = -pi + (pi - -pi) * r[5]
    elif steering_range is None:
        g1 = q1 + (-goal_range + (goal_range - -goal_range) * r[4])
        g2 = q2 + (-goal_range + (goal_range - -goal_range) * r[5])
    else:
        travel = -goal_range + (goal_range - -goal_range) * r[4]
        cos_q2 = sincos_scalar(q2)[1] if isinstance(q2, float) else sincos(q2)[1]
        g1 = q1 + travel
        g2 = q2 - (1.0 + K * cos_q2) * travel + (-steering_range + (steering_range - -steering_range) * r[5])
    return q1, q2, dq1, dq2, g1, g2


def clip_action(a: Any) -> Any:
    """The normalized action clipped to ``[-1, 1]`` (a float, or a numpy or JAX array);
    ``u = clip_action(a) u_max``."""
    if isinstance(a, float):
        return -1.0 if a < -1.0 else (1.0 if a > 1.0 else a)
    return np.clip(a, -1.0, 1.0) if isinstance(a, np.ndarray | np.generic) else a.clip(-1.0, 1.0)


# --------------------------------------------------------------------------- the rules
# Each rule below is the only statement of its rule. They use nothing but arithmetic, comparisons, ``abs``
# and ``&``/``|``/``^`` on bools, so one function serves Python floats (the single env), numpy arrays (the
# vector env without numba, the goal env) and the compiled loop of :mod:`underactuated_env.vector_kernel`,
# which numba builds from these very functions.


def velocity_limit_rule(finite: Any, dq1: Any, dq2: Any, max_velocity: Any) -> Any:
    """A non-finite next state (``finite`` false) or a joint speed above ``max_velocity`` [rad/s]."""
    return (finite ^ True) | (abs(dq1) > max_velocity) | (abs(dq2) > max_velocity)


def success_rule(e1: Any, e2: Any, w1: Any, w2: Any, angle_tolerance: Any, velocity_tolerance: Any) -> Any:
    """Both angle errors below ``angle_tolerance`` [rad] and both velocities below ``velocity_tolerance``."""
    return (
        (abs(e1) < angle_tolerance)
        & (abs(e2) < angle_tolerance)
        & (abs(w1) < velocity_tolerance)
        & (abs(w2) < velocity_tolerance)
    )


def reward_rule(
    e1: Any,
    e2: Any,
    w1: Any,
    w2: Any,
    a: Any,
    limit: Any,
    success: Any,
    angle_weight: float,
    velocity_weight: float,
    action_weight: float,
    velocity_limit_penalty: float,
    success_bonus: float,
) -> Any:
    """``-(angle_weight (e1^2 + e2^2) + velocity_weight (w1^2 + w2^2) + action_weight a^2)``, minus
    ``velocity_limit_penalty`` where ``limit``, plus ``success_bonus`` where ``success``."""
    r = -(angle_weight * (e1 * e1 + e2 * e2) + velocity_weight * (w1 * w1 + w2 * w2) + action_weight * (a * a))
    return r - velocity_limit_penalty * limit + success_bonus * success


def terminated_rule(limit: Any, success: Any, terminate_on_success: bool) -> Any:
    """The velocity limit, or success when ``terminate_on_success``."""
    return limit | (success & terminate_on_success)


@dataclass(frozen=True)
class Task:
    """The reward and episode-end rules of ``Underactuated2R`` (validated by the env that builds it).

    Reward per step: ``-(angle_weight (e1^2 + e2^2) + velocity_weight (w1^2 + w2^2) + action_weight a^2)``,
    minus ``velocity_limit_penalty`` on the step that exceeds the velocity bound, plus
    ``success_bonus`` on a step inside the tolerances. An episode terminates on the velocity limit,
    and on success when ``terminate_on_success``.
    """

    max_velocity: float
    """Joint speed bound [rad/s]; beyond it (or on a non-finite state) the episode ends."""
    angle_tolerance: float
    """Success: both ``|e1|, |e2|`` below it [rad]."""
    velocity_tolerance: float
    """Success: both ``|w1|, |w2|`` below it [rad/s]."""
    terminate_on_success: bool
    angle_weight: float
    velocity_weight: float
    action_weight: float
    velocity_limit_penalty: float
    success_bonus: float

    def angle_errors(self, q1: Any, q2: Any, g1: Any, g2: Any) -> tuple[Any, Any]:
        """Wrapped angle errors ``q - g`` [rad] in ``[-pi, pi)``."""
        if isinstance(q1, float):
            return wrap_angle_scalar(q1 - g1), wrap_angle_scalar(q2 - g2)
        return wrap_angle(q1 - g1), wrap_angle(q2 - g2)

    def velocity_limit(self, finite: Any, dq1: Any, dq2: Any) -> Any:
        """Whether a step ends on the velocity limit: a non-finite next state or ``|dq| > max_velocity``."""
        return velocity_limit_rule(finite, dq1, dq2, self.max_velocity)

    def success(self, e1: Any, e2: Any, w1: Any, w2: Any) -> Any:
        """All four errors inside the tolerances."""
        return success_rule(e1, e2, w1, w2, self.angle_tolerance, self.velocity_tolerance)

    def reward(self, e1: Any, e2: Any, w1: Any, w2: Any, a: Any, limit: Any, success: Any) -> Any:
        """The step's reward from its errors, its clipped action ``a`` and its limit and success flags."""
        return reward_rule(e1, e2, w1, w2, a, limit, success, *self.reward_weights)

    @property
    def reward_weights(self) -> tuple[float, float, float, float, float]:
        """``(angle_weight, velocity_weight, action_weight, velocity_limit_penalty, success_bonus)``."""
        return (
            self.angle_weight,
            self.velocity_weight,
            self.action_weight,
            self.velocity_limit_penalty,
            self.success_bonus,
        )

    def terminated(self, limit: Any, success: Any) -> Any:
        """Termination: the velocity limit, or success when ``terminate_on_success``."""
        return terminated_rule(limit, success, self.terminate_on_success)

    def sparse_reward(self, reached: Any, limit: Any) -> Any:
        """The goal variant's reward: 0 where the goal is reached, -1 elsewhere, minus the limit penalty."""
        return (np.asarray(reached, dtype=np.float64) - 1.0) - self.velocity_limit_penalty * np.asarray(limit)
