"""Alignment: drive the base joint q1 to its goal with zero velocity (paper Sect. 2.3, phase 1).

The base joint obeys ``ddq1 = u`` exactly, a double integrator, so alignment is a
terminal-control problem for it alone:

* :func:`paper_terminal_law` is the paper's switching law
  ``u = -gamma sign(e + 2 gamma dq1 |dq1|)``. It is time-optimal only for gamma = 1/2
  (the time-optimal switching curve for ``|u| <= gamma`` is ``e = -dq1 |dq1| / (2 gamma)``)
  and, sampled with a zero-order hold, it chatters about its switching curve.
* :func:`bang_bang_alignment` is the discrete-time counterpart: the fewest control periods
  ``N`` (and an input sequence with ``|u| <= u_max``) that land ``q1`` exactly on the goal
  with ``dq1 = 0`` under the env's zero-order hold. The sequence is bang-bang except for at
  most a couple of intermediate values.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["balanced_base_error", "bang_bang_alignment", "continuous_minimum_time", "hold_input", "paper_terminal_law"]


def paper_terminal_law(error: float, velocity: float, gamma: float) -> float:
    """``u = -gamma sign(e + 2 gamma dq1 |dq1|)`` [rad/s^2]; error [rad], velocity [rad/s]."""
    s = error + 2.0 * gamma * velocity * abs(velocity)
    if s == 0.0:
        s = velocity
    return -gamma * math.copysign(1.0, s) if s != 0.0 else 0.0


def hold_input(error: float, velocity: float, dt: float, u_bound: float, gain: float, settle_time: float) -> float:
    """One step of the base's hold: ``u = -(gain / dt) (dq1 + e / settle_time)`` [rad/s^2], clipped to ``u_bound``.

    ``error`` ``e`` [rad], ``velocity`` ``dq1`` [rad/s], ``dt`` [s], ``gain`` in (0, 1] [-], ``settle_time``
    [s]. Under the zero-order hold, ``dq1`` after the step is ``(1 - gain) dq1 - gain e / settle_time`` plus
    what the input noise adds: ``gain = 1`` leaves only the noise of that one step, the least speed variance
    a noisy input allows (the base's speed is what pumps the elbow's momentum, below), and the position
    follows at the slow rate ``1 / settle_time``. A smaller gain reacts less to a noisy speed estimate. The
    elbow follows: ``p = (1 + K cos q2) dq1 + dq2`` obeys ``dp/dt = -K sin q2 dq1 (dq1 + dq2)``, in which the
    input does not appear, so holding ``q1`` and ``dq1`` near still holds ``dq2`` near ``p``.
    """
    u = -gain / dt * (velocity + error / settle_time)
    return -u_bound if u < -u_bound else (u_bound if u > u_bound else u)


def balanced_base_error(e1: Any, z: Any, c: Any) -> Any:
    """The base's error [rad] from where the two joints' errors are equal, for the hold under a drifting elbow.

    ``e1`` the base's error, ``z = e2 + c e1`` the elbow's error once the base is back on its goal (to first
    order, ``c = 1 + K cos q2``; ``z`` drifts at the elbow momentum ``p`` whatever the base does), so holding
    the base at ``e1 = z / (1 + c)`` leaves both errors at ``z / (1 + c)``: the drift leaves the tolerance
    ``1 + c`` times later than with the base held on its goal. Scalars or arrays."""
    return e1 - z / (1.0 + c)


def continuous_minimum_time(error: float, velocity: float, u_max: float) -> float:
    """Minimum time [s] to bring ``(error, velocity)`` of ``ddq = u``, ``|u| <= u_max``, to rest at 0."""
    s = error + velocity * abs(velocity) / (2.0 * u_max)
    sign = 1.0 if s > 0 else -1.0 if s < 0 else (1.0 if velocity > 0 else -1.0)
    # first arc u = -sign*u_max until the switching curve, then u = +sign*u_max to the origin
    root = math.sqrt(max(0.0, sign * error * u_max + 0.5 * velocity * velocity))
    return (sign * velocity + 2.0 * root) / u_max


def _extreme_sequence(total: float, n: int, bound: float, earliest_first: bool) -> NDArray[np.float64]:
    """Inputs in [-bound, bound] summing to ``total`` with the mass pushed to one end of the horizon."""
    x = [-float(bound)] * n
    remaining = total + n * bound
    order = range(n) if earliest_first else range(n - 1, -1, -1)
    for k in order:
        add = min(2.0 * bound, remaining)
        x[k] += add
        remaining -= add
        if remaining <= 0.0:
            break
    return np.array(x)


def bang_bang_alignment(error: float, velocity: float, u_max: float, dt: float) -> NDArray[np.float64]:
    """Fewest-steps input sequence ``(N,)`` [rad/s^2] with ``|u| <= u_max`` bringing q1 to rest on its goal.

    With ``u_k`` held over ``[k dt, (k+1) dt)``, after ``N`` steps
    ``dq1_N = dq1 + dt sum u_k`` and ``e_N = e + N dt dq1 + dt^2 sum (N - k - 1/2) u_k``.
    Both are linear in ``u``; for each ``N`` the reachable values of the second sum, given the
    first, form an interval whose ends are the sequences with the input mass pushed earliest
    or latest. The first ``N`` whose interval holds the required value is time-optimal, and a
    convex combination of the two extreme sequences hits it exactly.

    Args:
        error: ``q1 - q1_goal`` [rad] (already wrapped).
        velocity: ``dq1`` [rad/s].
        u_max: input bound [rad/s^2] (> 0).
        dt: control period [s] (> 0).

    Returns:
        The inputs, empty if already at rest on the goal.
    """
    if error == 0.0 and velocity == 0.0:
        return np.zeros(0)
    t_star = continuous_minimum_time(error, velocity, u_max)
    n = max(1, math.floor(t_star / dt) - 1)
    while True:
        total = -velocity / dt
        if abs(total) <= n * u_max * (1.0 + 1e-12):
            total = min(max(total, -n * u_max), n * u_max)  # np.clip on floats
            c = n - np.arange(n) - 0.5
            target = -(error + n * dt * velocity) / dt**2
            hi = _extreme_sequence(total, n, u_max, earliest_first=True)
            lo = _extreme_sequence(total, n, u_max, earliest_first=False)
            p_hi, p_lo = float(c @ hi), float(c @ lo)
            slack = 1e-9 * max(1.0, abs(target))
            if p_lo - slack <= target <= p_hi + slack:
                lam = 0.0 if p_hi - p_lo < 1e-15 else min(max((target - p_lo) / (p_hi - p_lo), 0.0), 1.0)
                mix = lam * hi + (1.0 - lam) * lo
                return np.minimum(np.maximum(mix, -u_max, out=mix), u_max, out=mix)  # np.clip's bits
        n += 1
