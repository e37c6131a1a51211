"""Goals next to the singular lines ``q2 = +-pi/2``: reached through a substitute goal and a slow slide of q1.

Next to ``q2 = +-pi/2`` a goal's contraction region (the strip between it and the line, see
:func:`.geometry.region_depth`) is as narrow as its distance to the line, and cycles brake in proportion
to ``sin 2 q2``, so the arm would have to enter the strip at about that distance per second: far too
slowly to get there. But on that line ``cos q2 = 0``, where the elbow's momentum
``p = (1 + K cos q2) dq1 + dq2`` obeys ``dp/dt = K^2 sin q2 cos q2 dq1^2 - K sin q2 dq1 p``: a slow motion
of the base leaves ``p`` at zero to first order, and the elbow follows it, ``dq2 = -(1 + K cos q2) dq1``.
So the controller steers to a **substitute goal** ``slide_offset`` farther from the line (an ordinary goal,
with a wide enough region) and shifted in q1 so that sliding the base back to its goal at rest, at the small
input ``slide_input``, carries the elbow onto the true goal (the offset is solved on the true model). What
the slide leaves in ``dq2`` is second order (``K^2 sin q2 cos q2`` times the integral of ``dq1^2``), a few
1e-6 rad/s at the defaults (tests/test_slide.py holds it below 1e-5).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from controllers.alignment import bang_bang_alignment
from controllers.three_phase.config import ControllerConfig
from controllers.three_phase.cycles import CycleModel
from controllers.three_phase.geometry import HALF_PI, approach_side, region_depth

__all__ = ["substitute_goal"]


def substitute_goal(
    goal: NDArray[np.float64], config: ControllerConfig, model: CycleModel
) -> NDArray[np.float64] | None:
    """The substitute ``(q1, q2)`` [rad] for ``goal (2,)`` [rad], or None when the goal needs none.

    None also for a goal exactly on a line (a documented exception) or when the slide cannot be solved.
    """
    g1, g2 = float(goal[0]), float(goal[1])
    if config.slide_depth <= 0.0 or region_depth(g2, approach_side(g2, 0.0)) >= config.slide_depth:
        return None
    line = round(g2 / HALF_PI) * HALF_PI
    if g2 == line:
        return None
    away = math.copysign(1.0, g2 - line)
    c = 1.0 + model.K * math.cos(g2)
    shift = -away * config.slide_offset / c  # the substitute's q1 minus the goal's
    inputs = bang_bang_alignment(shift, 0.0, config.slide_input, model.dt)[None, :]

    def miss(offset: float) -> float:  # where the slide from rest at (shift, g2 + offset) leaves q2, minus g2
        return float(model.simulate(g2 + offset, 0.0, inputs)[0, 1]) - g2

    x0, x1 = away * config.slide_offset, away * config.slide_offset * 1.01
    f0, f1 = miss(x0), miss(x1)
    for _ in range(6):  # secant: the map is nearly the identity
        if f1 == f0:
            break
        x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
        f1 = miss(x1)
        if abs(f1) < 1e-10:
            break
    if not abs(f1) < 1e-7:
        return None
    return np.array([math.remainder(g1 + shift, 2 * math.pi), g2 + x1])
