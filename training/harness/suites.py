"""The benchmark's suites, as data, and the one sampler of their problems that trainers draw from.

A suite is an env id and the env arguments that shape its starts and goals; its seeded episodes are what
every policy is scored on (:mod:`training.harness.leaderboard`). Trainers that draw problems themselves,
without an env (the cycle clone's DAgger loop), draw them with :func:`draw_problems`, which follows the
same distributions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from underactuated_env.dynamics import wrap_angle

__all__ = [
    "BASELINES",
    "DIFFICULTY_LADDER",
    "LADDER_STEERING",
    "LADDER_TRAVEL",
    "NEAR_GOALS",
    "PAPER_GOAL",
    "RANDOM_GOALS",
    "SUITES",
    "SUITE_GROUPS",
    "Suite",
    "draw_problems",
    "suite_named",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Suite:
    """A set of seeded episodes: an env id and the kwargs that shape its starts and goals."""

    name: str
    env_id: str
    env_kwargs: dict[str, Any] = field(default_factory=dict)

    @property
    def slug(self) -> str:
        """The suite's folder name: ``random-goals``, ``paper-goal``, ``near-goals``."""
        return self.name.replace(" ", "-")


RANDOM_GOALS = Suite("random goals", "Underactuated2R-v0")
"""The task: angles uniform on [-pi, pi), speeds uniform within the env's ``init_velocity_range`` (0.5 rad/s),
goals anywhere."""
PAPER_GOAL = Suite("paper goal", "Underactuated2RPaper-v0")
"""The paper's Sect. 4.3 arm (K = 0.5) and fixed goal q1 = 0, q2 = pi/4 rad, from random starts."""
NEAR_GOALS = Suite("near goals", "Underactuated2R-v0", {"goal_range": 0.3, "init_velocity_range": 0.0})
"""Goals within 0.3 rad of a start at rest: the easy end, where learned agents can show what they learned."""
SUITES = (RANDOM_GOALS, PAPER_GOAL, NEAR_GOALS)
"""The benchmark's suites, in table order."""

LADDER_TRAVEL = 0.2
"""[rad]: the base's largest travel on rungs L0-L3 of the difficulty ladder."""
LADDER_STEERING = (0.0, 0.1, 0.3, 1.0)
"""[rad]: the elbow goal's largest offset from the first-order line on rungs L0-L3."""
DIFFICULTY_LADDER = (
    *(
        Suite(
            f"ladder L{k}",
            "Underactuated2R-v0",
            {"goal_range": LADDER_TRAVEL, "steering_range": steering, "init_velocity_range": 0.0},
        )
        for k, steering in enumerate(LADDER_STEERING)
    ),
    Suite("ladder L4", "Underactuated2R-v0", {"init_velocity_range": 0.0}),
)
"""The difficulty ladder: starts at rest, graded by how much of the elbow's travel only steering can produce.

At rest the linearization moves the joints only along ``dq2 = -(1 + K cos q2) dq1`` (its controllability
matrix has rank 2): a base travel ``a`` drags the elbow by ``-(1 + K cos q2) a`` at first order, so a goal on
that line asks for first-order control only, and every radian off it must come from the base's cycles
(second order, the Lie bracket; eq. 9 of the paper). Rungs L0-L3 draw the base's travel within
:data:`LADDER_TRAVEL` and the elbow goal within 0, 0.1, 0.3 and 1 rad of the line (the env's
``steering_range``); L4 draws goals anywhere. "Goal elbow = start's elbow" would not be the easy end: it
is ``(1 + K cos q2) a`` off the line. A smooth feedback on the base alone (``pd``) reaches most L0 goals
(what is left is the second-order drift of the travel) and no goal farther off the line than the tolerance."""
SUITE_GROUPS = {"benchmark": SUITES, "ladder": DIFFICULTY_LADDER}
"""The leaderboard's tables (``--suites``): the benchmark's suites and the difficulty ladder."""

BASELINES = ("reference", "optimal", "arcs", "mpc", "paper", "pd", "zero", "random")
"""The registered policies every suite runs (table order), beside the committed agents."""

_RANDOM_SPEED = 0.5
"""``init_velocity_range`` [rad/s] of the random-goals suite (the env's default)."""


def suite_named(name: str) -> Suite:
    """The suite called ``name`` (its name or slug).

    Raises:
        ValueError: naming the suites there are.
    """
    every = SUITES + DIFFICULTY_LADDER
    for suite in every:
        if name in (suite.name, suite.slug):
            return suite
    raise ValueError(f"unknown suite {name!r}: expected one of {', '.join(s.slug for s in every)}")


def draw_problems(rng: np.random.Generator, n: int, near_fraction: float = 0.0) -> tuple[FloatArray, FloatArray]:
    """``n`` problems as the suites draw them: starts in the goal's frame ``(n, 4)`` (``e1, q2, dq1, dq2``
    [rad, rad/s], ``e1`` the base's error) and elbow goals ``(n,)`` [rad].

    Each problem is from :data:`NEAR_GOALS` with probability ``near_fraction`` (both errors within its
    ``goal_range`` of a start at rest), else from :data:`RANDOM_GOALS` (angles uniform, speeds within 0.5 rad/s).
    """
    if not 0.0 <= near_fraction <= 1.0:
        raise ValueError(f"near_fraction must lie in [0, 1], got {near_fraction!r}")
    near_range = float(NEAR_GOALS.env_kwargs["goal_range"])
    near = rng.random(n) < near_fraction
    q2 = rng.uniform(-math.pi, math.pi, n)
    off = rng.uniform(-near_range, near_range, (n, 2))
    e1 = np.where(near, -off[:, 0], rng.uniform(-math.pi, math.pi, n))
    g2 = np.where(near, wrap_angle(q2 + off[:, 1]), rng.uniform(-math.pi, math.pi, n))
    v = np.where(near[:, None], 0.0, rng.uniform(-_RANDOM_SPEED, _RANDOM_SPEED, (n, 2)))
    return np.stack([e1, q2, v[:, 0], v[:, 1]], -1), g2
