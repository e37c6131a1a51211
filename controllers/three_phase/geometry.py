"""Geometry of the elbow angle: quadrants, singular lines ``q2 = k pi/2``, the side a goal is approached from.

Eq. (9) says one cycle at ``q2`` changes ``dq2`` only with the sign of ``sin 2 q2``: the sign flips on
every singular line, so the quadrants of q2 decide what a cycle can do. All angles [rad].
"""

from __future__ import annotations

import math

from underactuated_env import dynamics

__all__ = [
    "HALF_PI",
    "approach_side",
    "distance_to_line",
    "quadrant_bounds",
    "quadrant_index",
    "quadrant_role",
    "region_depth",
]

HALF_PI = 0.5 * math.pi


def quadrant_bounds(q2: float) -> tuple[float, float]:
    """The singular lines k pi/2 just below and above ``q2`` (unwrapped)."""
    k = math.floor(q2 / HALF_PI)
    return k * HALF_PI, (k + 1) * HALF_PI


def distance_to_line(q2: float, v: float) -> float:
    """Distance from ``q2`` to the next singular line in the direction of ``v`` [rad/s]."""
    low, high = quadrant_bounds(q2)
    return (high - q2) if v > 0 else (q2 - low)


def quadrant_index(q2: float) -> int:
    """0..3 for Q1..Q4 (Q1 = [0, pi/2), Q2 = [pi/2, pi), Q3 = [-pi, -pi/2), Q4 = [-pi/2, 0))."""
    return math.floor(dynamics.wrap_angle_scalar(float(q2)) / HALF_PI) % 4


def quadrant_role(q2: float, q2_goal: float, d: int) -> str:
    """Role of q2's quadrant for an approach along d: "R-quad", "Qa", "Qb" or "Qc".

    R-quad holds the contraction region (on the -d side of the goal); moving along d the
    quadrants come in the order Qc, Qb, Qa, R-quad.
    """
    region = quadrant_index(q2_goal - d * 1e-9)
    offset = (quadrant_index(q2) - region) * d % 4
    return ("R-quad", "Qc", "Qb", "Qa")[offset]


def region_depth(q2_goal: float, d: int) -> float:
    """Width of the contraction region: from the goal to the singular line on the side -d.

    The arm approaches from that side, so the region is the part of the goal's quadrant
    there; a goal on a singular line has a whole quadrant.
    """
    tiny = 1e-12
    if d > 0:
        low = math.floor((q2_goal - tiny) / HALF_PI) * HALF_PI
        return q2_goal - low
    high = (math.floor((q2_goal + tiny) / HALF_PI) + 1) * HALF_PI
    return high - q2_goal


def approach_side(q2_goal: float, v: float) -> int:
    """+1: approach the goal from below (dq2 > 0); -1: from above (dq2 < 0).

    With ``sigma = sign(sin 2 q2_goal)`` the goal must be approached from the side ``sigma`` with
    ``sign(dq2) = -sigma`` (a cycle then brakes the approach); on a singular line either side will
    do, and the side the velocity ``v`` already points from is taken.
    """
    s = math.sin(2.0 * q2_goal)
    if abs(s) > 1e-9:
        return -1 if s > 0 else 1
    return 1 if v > 0 else -1
