"""Braking a fast elbow with one push of the base, chosen on the true reduced model (the cycle experts' ``+brake``).

A cycle brakes the elbow through eq. (9) only while the elbow stays in one quadrant of ``q2`` during it. An elbow
spinning at 2 rad/s crosses a quadrant in 0.8 s, less than a 2 s cycle, and the cycle's effect averages out: the
``simulated`` expert then coasts and cycles for the whole episode with the elbow still spinning (a failure mode
measured on the random-goal suites, e.g. seed 1029). The coupling does brake it through the base's motion:
with ``dq1 = 0`` at both ends, ``dq2`` changes by ``-K int sin(q2) dq1 (dq1 + dq2) dt``, so a displacement of
the base while ``sin q2`` keeps one sign, and the alignment that brings the base back, change the elbow's speed
by a share of itself.

:func:`brake_push` tries every push the cycle clone can name (:func:`push`: ``k`` steps of ``+A`` then ``k``
of ``-A``) followed by the exact alignment back to the goal, on the integrator, and returns the
one that leaves the slowest elbow, if it slows it by at least :data:`MIN_GAIN`.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from controllers.alignment import bang_bang_alignment
from underactuated_env import integrator
from underactuated_env.dynamics import wrap_angle

FloatArray = NDArray[np.float64]

__all__ = ["BRAKE_SPEED", "MIN_GAIN", "PUSH_AMPLITUDES", "alignment", "brake_push", "push"]

BRAKE_SPEED = 0.75
"""Elbow speed [rad/s] from which the expert brakes with a push (its cycles target at most 0.5 rad/s)."""
PUSH_AMPLITUDES = (0.25, 0.5, 0.95)
"""Push amplitudes tried, as fractions of ``u_max`` (0.95: the clone's largest amplitude)."""
MIN_GAIN = 0.2
"""A push is taken only if it leaves ``|dq2|`` at most ``(1 - MIN_GAIN)`` of what it was."""


def push(k: int, amplitude: float, sign: float) -> NDArray[np.float32]:
    """A push of the base: ``k`` actions ``sign * amplitude``, then ``k`` of the opposite sign (it ends at rest)."""
    return np.repeat(np.array([sign * amplitude, -sign * amplitude]), k).astype(np.float32)


def alignment(row: FloatArray, u_max: float, dt: float) -> NDArray[np.float32]:
    """The cycle clone's fixed alignment: actions in ``[-1, 1]`` of the fewest-steps exact input that brings the
    base of ``row (4,)`` (goal frame: e1, q2, dq1, dq2) to rest on its goal
    (:func:`controllers.alignment.bang_bang_alignment`)."""
    inputs = bang_bang_alignment(float(wrap_angle(row[0])), float(row[2]), u_max, dt)
    return np.clip(inputs / u_max, -1.0, 1.0).astype(np.float32)


def _fly(states: FloatArray, actions: FloatArray, K: float, dt: float) -> FloatArray:
    """``states (M, 4)`` through ``actions (M, R)`` (in ``[-1, 1]``, times ``u_max`` already applied) of ``dt`` each."""
    if actions.shape[1] == 0:
        return states
    return integrator.step_runs(states, actions, np.full(actions.shape[1], dt), K)


def brake_push(
    row: FloatArray, K: float, dt: float, u_max: float, max_steps: int
) -> tuple[NDArray[np.float32], float] | None:
    """The push (actions in ``[-1, 1]``) that, with the alignment after it, leaves the elbow slowest, and that speed.

    Args:
        row: ``(4,)`` state in the goal's frame: base error e1, q2, dq1, dq2 [rad, rad/s], base aligned.
        K, dt, u_max: the arm (coupling, control period [s], input bound [rad/s^2]).
        max_steps: longest half of a push [steps] (``k`` runs from 2 to it).

    Returns:
        ``(actions (2 k,), |dq2| after push and alignment)``, or None when no push slows ``|dq2|`` by
        :data:`MIN_GAIN` or the elbow is slower than :data:`BRAKE_SPEED`.
    """
    speed = abs(float(row[3]))
    if not speed >= BRAKE_SPEED:
        return None
    best: tuple[NDArray[np.float32], float] | None = None
    for k in range(2, max_steps + 1):
        pushes = [push(k, a, s) for a in PUSH_AMPLITUDES for s in (1.0, -1.0)]
        actions = np.stack(pushes).astype(np.float64) * u_max
        after = _fly(np.tile(row, (len(pushes), 1)), actions, K, dt)
        back = [alignment(s, u_max, dt) for s in after]
        width = max(len(b) for b in back)
        padded = np.zeros((len(back), width))
        for i, b in enumerate(back):
            padded[i, : len(b)] = b
        end = _fly(after, padded * u_max, K, dt)
        left = np.abs(end[:, 3])
        i = int(np.argmin(np.where(np.isfinite(left), left, math.inf)))
        if best is None or left[i] < best[1]:
            best = (pushes[i], float(left[i]))
    if best is None or not best[1] <= (1.0 - MIN_GAIN) * speed:
        return None
    return best
