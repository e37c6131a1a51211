"""The task: action clipping, errors, velocity limit, success, reward and termination, stated once.

The single env (on Python floats), the native vector env (on arrays ``(N,)``) and the goal env all
call these functions, so the three cannot drift apart. Every rule is plain arithmetic and
comparisons, which Python floats and numpy arrays evaluate identically (IEEE 754), so a sub-env of
the vector env gets the same reward bit for bit as a single env in the same state.

Errors are ``(e1, e2, w1, w2)``: wrapped angle errors ``q - q_goal`` [rad] and the joint velocities
[rad/s] (the goal is at rest). A value ``x`` below may be a float or an array; ``&`` and ``|``
combine bools or boolean arrays alike.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from underactuated_env.dynamics import wrap_angle, wrap_angle_scalar

__all__ = ["Task", "clip_action"]


def clip_action(a: Any) -> Any:
    """The normalized action clipped to ``[-1, 1]`` (a float or an array); ``u = clip_action(a) u_max``."""
    if isinstance(a, float):
        return -1.0 if a < -1.0 else (1.0 if a > 1.0 else a)
    return np.clip(a, -1.0, 1.0)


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
        v = self.max_velocity
        if isinstance(finite, bool):
            return not finite or abs(dq1) > v or abs(dq2) > v
        return ~finite | (np.abs(dq1) > v) | (np.abs(dq2) > v)

    def success(self, e1: Any, e2: Any, w1: Any, w2: Any) -> Any:
        """All four errors inside the tolerances."""
        at, vt = self.angle_tolerance, self.velocity_tolerance
        return (abs(e1) < at) & (abs(e2) < at) & (abs(w1) < vt) & (abs(w2) < vt)

    def reward(self, e1: Any, e2: Any, w1: Any, w2: Any, a: Any, limit: Any, success: Any) -> Any:
        """The step's reward from its errors, its clipped action ``a`` and its limit and success flags."""
        r = -(
            self.angle_weight * (e1 * e1 + e2 * e2)
            + self.velocity_weight * (w1 * w1 + w2 * w2)
            + self.action_weight * (a * a)
        )
        r = r - self.velocity_limit_penalty * limit
        if self.success_bonus:
            r = r + self.success_bonus * success
        return r

    def terminated(self, limit: Any, success: Any) -> Any:
        """Termination: the velocity limit, or success when ``terminate_on_success``."""
        return limit | (success & self.terminate_on_success)
